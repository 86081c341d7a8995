/*
 * pattern_warp: POV-Ray 3.7's warp { } blocks at a pattern-space point,
 * applied as its Warp_EPoint applies them: the last written first, each
 * after undoing the transforms written after it.  turbulence displaces by
 * the noise's turbulence vector; repeat folds one axis into blocks of its
 * width (mirrored by flip in odd blocks, shifted by offset per block);
 * the mapping warps cylindrical, spherical and toroidal wrap space about
 * the y axis into the angle in turns (x), height or latitude (y) and the
 * distance (z), and planar flattens it onto z = offset; orientation other
 * than z turns the result as POV-Ray's formula does.  Pure functions.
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
