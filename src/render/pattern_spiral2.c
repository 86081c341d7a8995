/*
 * pattern_spiral2: POV-Ray's spiral2, two spirals about z crossing: the
 * triangle wave of the distance from the z axis plus the triangle wave of
 * spiral1's value (z plus that distance plus arms times the angle about z
 * in turns, from -y counter-clockwise), POV-Ray's spiral2_pattern.  The
 * triangle wave the spirals take by default is applied after, by the
 * wave modifiers, as for every pattern.
 */
#include "cscene.h"

#include <math.h>

#include "render/pattern_kinds.h"

/* POV-Ray's Triangle_Wave: 0 at the integers, 1 half way. */
static cs_real triangle(cs_real v)
{
	cs_real f = v - floor(v);
	return f >= 0.5 ? 2 * (1 - f) : 2 * f;
}

static cs_real spiral2(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real rad = sqrt(p.x * p.x + p.y * p.y);
	cs_real turns = rad == 0 ? 0 : atan2(p.y, p.x) / (2 * CS_PI) + 0.25;
	return triangle(rad) + triangle(p.z + rad + pat->arms * turns);
}

const struct pattern_kind spiral2_pattern = { .value = spiral2 };
