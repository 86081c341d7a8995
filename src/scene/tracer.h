/*
 * tracer: rays against one object while the scene is still being read,
 * for POV-Ray's trace(Object, A, B), and its inside(Object, P).  The
 * evaluator (lang) asks; the
 * world of shapes that answers lives in accel, a later stage, so the
 * functions are declared here and defined in accel/tracer.c, as
 * geom/kinds.c defines scene/kind.h's sc_kind_of.
 */
#ifndef CSCENE_TRACER_H
#define CSCENE_TRACER_H

#include "cscene.h"

#include "base/vec.h"
#include "scene/scene.h"

struct sc_tracer;

/* A tracer of o (baked, in the scene arena, which must outlive it). */
struct sc_tracer *sc_tracer_new(const struct sc_object *o);
/* The first hit of the ray from org along dir (t > 0): its point and
 * unit normal (the surface's, outward, as POV-Ray's trace gives it);
 * false when it misses. */
bool sc_tracer_hit(const struct sc_tracer *t, struct vec3 org,
		   struct vec3 dir, struct vec3 *p, struct vec3 *n);
void sc_tracer_free(struct sc_tracer *t);

/* Whether world point p is inside o (baked), by o's own inside test. */
bool sc_object_inside(const struct sc_object *o, struct vec3 p);

#endif
