/*
 * pattern_geometric: POV-Ray 3.7's patterns given by a formula of the
 * point alone: planar (1 at the x-z plane, falling to 0 at |y| = 1),
 * spherical (1 at the origin, 0 from radius 1 on), quilted (a cushion in
 * each unit cube, shaped by control0 and control1) and spiral1, arms
 * winding out about the z axis.  Compared with POV-Ray's renders of the
 * same files in tests/cli/povray_patterns.sh.
 */
#include "cscene.h"

#include <math.h>

#include "render/pattern_kinds.h"

static cs_real planar(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat;
	return 1 - fmin(1.0, fabs(p.y));
}

static cs_real spherical(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat;
	return 1 - fmin(1.0, v3_length(p));
}

static cs_real cylindrical(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat;
	return 1 - fmin(1.0, sqrt(p.x * p.x + p.z * p.z));
}

static cs_real boxed(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat;
	return 1 - fmin(1.0, fmax(fabs(p.x), fmax(fabs(p.y), fabs(p.z))));
}

/* The cubic Bezier from 0 to 1 with inner control values c0 and c1. */
static cs_real quilt_cubic(cs_real t, cs_real c0, cs_real c1)
{
	cs_real s = 1 - t;
	return 3 * s * s * t * c0 + 3 * s * t * t * c1 + t * t * t;
}

static cs_real quilted(const struct sc_pattern *pat, struct vec3 p)
{
	struct vec3 v = v3(p.x - floor(p.x) - 0.5, p.y - floor(p.y) - 0.5,
			   p.z - floor(p.z) - 0.5);
	cs_real t = quilt_cubic(v3_length(v), pat->control0, pat->control1);
	/* the sum over 3 * sqrt(3) / 2, which POV-Ray's values show */
	return (fabs(v.x * t) + fabs(v.y * t) + fabs(v.z * t)) /
	       (1.5 * sqrt(3.0));
}

/* The angle about z in turns from -y, counter-clockwise. */
static cs_real turns(struct vec3 p, cs_real rad)
{
	return rad == 0 ? 0 : atan2(p.y, p.x) / (2 * CS_PI) + 0.25;
}

/* spiral1's value: z plus the distance from the z axis plus arms times
 * the angle about z in turns, counted from -y (found from POV-Ray's
 * renders, to which it is exact), plus turbulence as marble adds it.
 * POV-Ray 3.7 also warps the point by the same turbulence first (its
 * warp skips marble, wood and agate only), and so does cscene. */
static cs_real spiral1(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real rad = sqrt(p.x * p.x + p.y * p.y);
	cs_real v = p.z + rad + pat->arms * turns(p, rad);
	if (pat->turbulence.x != 0)
		v += pat->turbulence.x * pattern_turbulence(pat, p);
	return v - floor(v);
}

const struct pattern_kind planar_pattern = { .value = planar };
const struct pattern_kind spherical_pattern = { .value = spherical };
const struct pattern_kind cylindrical_pattern = { .value = cylindrical };
const struct pattern_kind boxed_pattern = { .value = boxed };
const struct pattern_kind quilted_pattern = { .value = quilted };
const struct pattern_kind spiral1_pattern = { .value = spiral1 };
