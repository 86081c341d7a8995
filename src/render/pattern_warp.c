/*
 * pattern_warp: POV-Ray 3.7's warp { } blocks at a pattern-space point,
 * applied as its Warp_EPoint applies them: the last written first, each
 * after undoing the transforms written after it.  turbulence displaces by
 * the noise's turbulence vector; repeat folds one axis into blocks of its
 * width (mirrored by flip in odd blocks, shifted by offset per block);
 * the mapping warps cylindrical, spherical and toroidal wrap space about
 * the y axis into the angle in turns (x), height or latitude (y) and the
 * distance (z), and planar flattens it onto z = offset; orientation other
 * than z turns the result as POV-Ray's formula does; black_hole draws
 * points near a centre toward it.  Pure functions.
 */
#include "cscene.h"

#include <math.h>

#include "render/noise.h"
#include "render/pattern.h"

/* POV-Ray's COORDINATE_LIMIT: warped points are clamped to it */
#define COORDINATE_LIMIT 1.0e17

/* The angle about y from +x towards +z in turns, POV-Ray's acos form. */
static cs_real turns(cs_real x, cs_real z, cs_real len)
{
	cs_real theta = z == 0 ? (x > 0 ? 0 : CS_PI) : acos(x / len);
	if (z < 0)
		theta = 2 * CS_PI - theta;
	return theta / (2 * CS_PI);
}

static cs_real distance_weight(cs_real len, cs_real dist_exp)
{
	return dist_exp == 1 ? len : dist_exp != 0 ? pow(len, dist_exp) : 1;
}

/* A mapping warp's result <x, y, z> turned by its orientation o. */
static struct vec3 orient(struct vec3 o, struct vec3 p)
{
	if (o.x == 0 && o.y == 0 && o.z == 1)
		return p;
	return v3(o.x * p.z + o.y * p.x + o.z * p.x,
		  o.x * p.y - o.y * p.z + o.z * p.y,
		  -o.x * p.x + o.y * p.y + o.z * p.z);
}

static struct vec3 cylindrical(const struct sc_warp *w, struct vec3 p)
{
	cs_real len = sqrt(p.x * p.x + p.z * p.z);
	if (len == 0)
		return p;
	cs_real u = turns(p.x, p.z, len) * distance_weight(len, w->dist_exp);
	return orient(w->orientation, v3(u, p.y, len));
}

static struct vec3 spherical(const struct sc_warp *w, struct vec3 p)
{
	cs_real dist = v3_length(p);
	if (dist == 0)
		return p;
	struct vec3 n = v3_scale(p, 1 / dist);
	cs_real lat = 0.5 + asin(fmax(-1.0, fmin(1.0, n.y))) / CS_PI;
	cs_real len = sqrt(n.x * n.x + n.z * n.z);
	cs_real u = len == 0 ? 0 : turns(n.x, n.z, len);
	cs_real k = distance_weight(dist, w->dist_exp);
	return orient(w->orientation, v3(u * k, lat * k, dist));
}

static struct vec3 toroidal(const struct sc_warp *w, struct vec3 p)
{
	cs_real len = sqrt(p.x * p.x + p.z * p.z);
	if (len == 0)
		return p;
	cs_real u = turns(p.x, p.z, len);
	cs_real x = len - w->major_radius;
	cs_real tube = sqrt(x * x + p.y * p.y);
	cs_real phi = tube == 0 ? 0 : acos(fmax(-1.0, fmin(1.0, -x / tube)));
	if (p.y > 0)
		phi = 2 * CS_PI - phi;
	phi /= 2 * CS_PI;
	cs_real k = distance_weight(tube, w->dist_exp);
	return orient(w->orientation, v3(u * k, phi * k, tube));
}

static struct vec3 repeat(const struct sc_warp *w, struct vec3 p)
{
	cs_real c[3] = { p.x, p.y, p.z };
	/* POV-Ray keeps the block number in single precision */
	cs_real block = (double)(float)floor(c[w->axis] / w->width);
	c[w->axis] -= block * w->width;
	if ((long)block & 1) {
		c[0] *= w->flip.x, c[1] *= w->flip.y, c[2] *= w->flip.z;
		if (v3_get(w->flip, w->axis) < 0)
			c[w->axis] += w->width;
	}
	return v3_madd(v3(c[0], c[1], c[2]), w->offset, block);
}

/* POV-Ray's EPSILON, below which a black hole's repeat axis is none */
#define BLACK_HOLE_EPSILON 1e-10

/* black_hole: points within radius of the centre (of the copy in the
 * point's block when repeated, moved by the turbulence's random amounts)
 * are drawn toward it, by ((radius - d) / radius)^falloff * strength of
 * their offset, at most all of it; pushed away when inverse.  The random
 * numbers are POV-Ray's (WarpRands: the pattern random table) at the
 * block's Hash3d. */
static struct vec3 black_hole(const struct sc_warp *w, struct vec3 p)
{
	struct vec3 centre = w->centre;
	if (w->repeated) {
		const cs_real *pc = &p.x;
		const cs_real *sp = &w->spacing.x;
		cs_real block[3] = { 0, 0, 0 };
		for (int a = 0; a < 3; a++)
			if (sp[a] >= BLACK_HOLE_EPSILON)
				block[a] = (int)floor(pc[a] / sp[a]);
		if (w->turbulence.x != 0 || w->turbulence.y != 0 ||
		    w->turbulence.z != 0) {
			int seed = noise_hash3d(v3(block[0], block[1],
						   block[2]));
			centre.x += noise_pattern_rand(seed) * w->turbulence.x;
			centre.y += noise_pattern_rand(seed + 1) *
				    w->turbulence.y;
			centre.z += noise_pattern_rand(seed + 2) *
				    w->turbulence.z;
		}
		centre = v3_add(centre, v3(sp[0] * block[0], sp[1] * block[1],
					   sp[2] * block[2]));
	}
	struct vec3 delta = v3_sub(p, centre);
	cs_real len = v3_length(delta);
	if (len >= w->radius || w->type != 0)
		return p;
	cs_real k = pow((w->radius - len) / w->radius, w->falloff) *
		    w->strength;
	if (k > 1)
		k = 1;
	return v3_madd(p, delta, w->inverse ? -k : k);
}

static struct vec3 warp_one(const struct sc_warp *w, struct vec3 p)
{
	switch (w->kind) {
	case WARP_TURBULENCE:
		return v3_add(p, v3_mul(noise_dturbulence(p, w->octaves,
							  w->omega, w->lambda),
					w->turbulence));
	case WARP_REPEAT:	return repeat(w, p);
	case WARP_CYLINDRICAL:	return cylindrical(w, p);
	case WARP_SPHERICAL:	return spherical(w, p);
	case WARP_TOROIDAL:	return toroidal(w, p);
	case WARP_PLANAR:
		return orient(w->orientation, v3(p.x, p.y, w->dist_exp));
	case WARP_BLACK_HOLE:	return black_hole(w, p);
	}
	return p;
}

static cs_real clamp_coordinate(cs_real v)
{
	return fmax(-COORDINATE_LIMIT, fmin(COORDINATE_LIMIT, v));
}

struct vec3 pattern_warps(const struct sc_pattern *pat, struct vec3 p)
{
	if (!pat->nwarps)
		return p;
	for (size_t i = pat->nwarps; i-- > 0;) {
		p = warp_one(&pat->warps[i], p);
		p = xf_point(&pat->warps[i].inner.inv, p);
	}
	return v3(clamp_coordinate(p.x), clamp_coordinate(p.y),
		  clamp_coordinate(p.z));
}
