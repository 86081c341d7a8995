/*
 * vec: 3-vectors and the handful of operations every stage uses, inline so the
 * hot paths (intersection, shading) pay nothing for them.  Coordinates follow
 * POV-Ray: left-handed, y up.
 */
#ifndef CSCENE_VEC_H
#define CSCENE_VEC_H

#include "cscene.h"

#include <math.h>

struct vec2 {
	cs_real x, y;
};

struct vec3 {
	cs_real x, y, z;
};

/* fmax and fmin as C99 and glibc define them, NaNs and the sign of zero
 * included (x when the two are equal, the other one when one is NaN), but
 * inline: the library calls cost more than the comparison they make. */
static inline cs_real cs_fmax(cs_real x, cs_real y)
{
	return x >= y || isnan(y) ? x : y;
}
static inline cs_real cs_fmin(cs_real x, cs_real y)
{
	return x <= y || isnan(y) ? x : y;
}

static inline struct vec3 v3(cs_real x, cs_real y, cs_real z)
{
	return (struct vec3){ x, y, z };
}
static inline struct vec3 v3_add(struct vec3 a, struct vec3 b)
{
	return v3(a.x + b.x, a.y + b.y, a.z + b.z);
}
static inline struct vec3 v3_sub(struct vec3 a, struct vec3 b)
{
	return v3(a.x - b.x, a.y - b.y, a.z - b.z);
}
static inline struct vec3 v3_mul(struct vec3 a, struct vec3 b)
{
	return v3(a.x * b.x, a.y * b.y, a.z * b.z);
}
static inline struct vec3 v3_scale(struct vec3 a, cs_real s)
{
	return v3(a.x * s, a.y * s, a.z * s);
}
/* a + b*s */
static inline struct vec3 v3_madd(struct vec3 a, struct vec3 b, cs_real s)
{
	return v3(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s);
}
static inline struct vec3 v3_neg(struct vec3 a)
{
	return v3(-a.x, -a.y, -a.z);
}
static inline cs_real v3_dot(struct vec3 a, struct vec3 b)
{
	return a.x * b.x + a.y * b.y + a.z * b.z;
}
static inline struct vec3 v3_cross(struct vec3 a, struct vec3 b)
{
	return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z,
		  a.x * b.y - a.y * b.x);
}
static inline cs_real v3_length(struct vec3 a)
{
	return sqrt(v3_dot(a, a));
}
/* Unit vector along a; the zero vector stays zero (no NaN). */
static inline struct vec3 v3_normalize(struct vec3 a)
{
	cs_real len = v3_length(a);
	return len > 0 ? v3_scale(a, 1 / len) : a;
}
static inline cs_real v3_max_abs(struct vec3 a)
{
	return cs_fmax(fabs(a.x), cs_fmax(fabs(a.y), fabs(a.z)));
}
static inline struct vec3 v3_min(struct vec3 a, struct vec3 b)
{
	return v3(cs_fmin(a.x, b.x), cs_fmin(a.y, b.y), cs_fmin(a.z, b.z));
}
static inline struct vec3 v3_max(struct vec3 a, struct vec3 b)
{
	return v3(cs_fmax(a.x, b.x), cs_fmax(a.y, b.y), cs_fmax(a.z, b.z));
}
static inline cs_real v3_get(struct vec3 a, int axis)
{
	return axis == 0 ? a.x : axis == 1 ? a.y : a.z;
}

/* An axis-aligned box; empty when lo > hi on any axis. */
struct aabb {
	struct vec3 lo, hi;
};

static inline struct aabb aabb_empty(void)
{
	const cs_real inf = (cs_real)INFINITY;
	return (struct aabb){ v3(inf, inf, inf), v3(-inf, -inf, -inf) };
}
static inline struct aabb aabb_union(struct aabb a, struct aabb b)
{
	return (struct aabb){ v3_min(a.lo, b.lo), v3_max(a.hi, b.hi) };
}
static inline struct aabb aabb_add_point(struct aabb a, struct vec3 p)
{
	return (struct aabb){ v3_min(a.lo, p), v3_max(a.hi, p) };
}
/* The cube of half side r about c: the box of a ball. */
static inline struct aabb aabb_around(struct vec3 c, cs_real r)
{
	struct vec3 d = v3(r, r, r);
	return (struct aabb){ v3_sub(c, d), v3_add(c, d) };
}

#endif
