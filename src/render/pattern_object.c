/*
 * pattern_object: POV-Ray's object pattern, 1 inside its object and 0
 * outside, by the object's own inside test (built once when the scene is
 * read, scene/tracer.h); a list pattern of two entries, outside first.
 */
#include "cscene.h"

#include "render/pattern_kinds.h"
#include "scene/tracer.h"

static cs_real object(const struct sc_pattern *pat, struct vec3 p)
{
	return sc_inside_test(pat->inside, p) ? 1 : 0;
}

const struct pattern_kind object_pattern = { .value = object };
