/*
 * viewgrid.c: the view texel level from the camera, and per-block bins of
 * point deposits (base/table on a hash of chart, level and texel).
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "base/table.h"
#include "render/viewgrid.h"
#include "scene/query.h"

/* Texel coordinates beyond this are refused: they must fit int32. */
#define COORD_LIMIT 1.0e9

void vg_view_init(struct vg_view *v, const struct sc_camera *cam, int width,
		  int height)
{
	double w = width > 0 ? width : 1, h = height > 0 ? height : 1;
	double d = v3_length(cam->direction);
	/* the geometric mean of the pixel's sides: an oblique view stretches
	 * its footprint on the receiver along one of them, and a film whose
	 * right and up do not fit its aspect has unequal ones */
	double side = sqrt(v3_length(cam->right) / w * (v3_length(cam->up) / h));
	v->ortho = cam->kind == CAM_ORTHOGRAPHIC;
	v->location = cam->location;
	v->axis = d > 0 ? v3_scale(cam->direction, 1 / d) : v3(0, 0, 1);
	/* a perspective pixel spans side / d per unit of depth on the axis,
	 * and no less off it (the image plane is flat) */
	v->pixel = v->ortho ? side : d > 0 ? side / d : 0;
	v->unit = 1;
	v->near = 0;
}

void vg_view_near(struct vg_view *v, const struct casters *c)
{
	struct aabb b = aabb_empty();
	for (size_t i = 0; i < c->nbounds; i++)
		if (isfinite(c->bounds[i].radius))
			b = aabb_union(b, aabb_around(c->bounds[i].centre,
						 c->bounds[i].radius));
	if (sc_bounds_finite(b))
		v->near = VG_NEAR_PER_RADIUS * 0.5 * v3_length(v3_sub(b.hi, b.lo));
}

double vg_texel(const struct vg_view *v, int level)
{
	return ldexp(v->unit, level);
}

double vg_pixel_at(const struct vg_view *v, struct vec3 p)
{
	if (v->ortho)
		return v->pixel;
	/* behind the camera nothing is seen: the distance still gives a
	 * sensible grain */
	double depth = fabs(v3_dot(v3_sub(p, v->location), v->axis));
	return v->pixel * fmax(fmax(depth, v->near), 1e-300);
}

int vg_level(const struct vg_view *v, struct vec3 p)
{
	double pixel = vg_pixel_at(v, p) * VG_PIXEL_FRACTION / v->unit;
	if (!(pixel > 0) || !isfinite(pixel))
		return pixel > 0 ? VG_LEVEL_MAX : VG_LEVEL_MIN;
	/* unit 2^k <= pixel < unit 2^(k + 1), ties moved off exact powers of
	 * two: every point at the casters' depth (a plane: pixel is the unit)
	 * would get either level as a rounding falls, and a scaled scene must
	 * get the same levels (caustics_maps.c floor_level) */
	double k = floor(log2(pixel) + 1e-6);
	return k < VG_LEVEL_MIN ? VG_LEVEL_MIN : k > VG_LEVEL_MAX ? VG_LEVEL_MAX : (int)k;
}

static uint64_t bin_hash(const struct vg_bin *k)
{
	return hash_mix64(k->chart ^ ((uint64_t)(uint32_t)k->x << 32 |
				      (uint32_t)k->y) * HASH_GOLDEN64 ^
			  (uint64_t)(uint32_t)k->level * 0xc2b2ae3d27d4eb4fu);
}

/* A bin sought: its chart, texel and level, and the bins to look in. */
struct bin_key {
	const struct vg_bins *b;
	struct vg_bin k;
};

static bool bin_is(const void *key, uint32_t value)
{
	const struct bin_key *q = key;
	const struct vg_bin *e = &q->b->bins[value];
	return e->chart == q->k.chart && e->x == q->k.x && e->y == q->k.y &&
	       e->level == q->k.level;
}

static void add_one(struct vg_bins *b, uint64_t chart, int32_t x, int32_t y,
		    int32_t level, double w, const double power[3])
{
	if (w <= 0)
		return;
	struct bin_key key = { b, { chart, x, y, level, { 0, 0, 0 } } };
	uint32_t i = table_insert(&b->index, bin_hash(&key.k), bin_is, &key,
				  (uint32_t)b->n);
	if (i == TABLE_NONE) {
		CS_GROW(b->bins, b->cap, b->n + 1);
		b->bins[b->n] = key.k;
		i = (uint32_t)b->n++;
	}
	float *p = b->bins[i].power;
	for (int c = 0; c < 3; c++)
		p[c] += (float)(w * power[c]);
}

bool vg_bins_add(struct vg_bins *b, uint64_t chart, int level, double side,
		 double u, double v, const double power[3])
{
	double inv = 1 / side;
	double fx = u * inv - 0.5, fy = v * inv - 0.5;
	if (!(fabs(fx) < COORD_LIMIT && fabs(fy) < COORD_LIMIT))
		return false;
	double x0 = floor(fx), y0 = floor(fy);
	double wx = fx - x0, wy = fy - y0;
	int32_t x = (int32_t)x0, y = (int32_t)y0;
	add_one(b, chart, x, y, level, (1 - wx) * (1 - wy), power);
	add_one(b, chart, x + 1, y, level, wx * (1 - wy), power);
	add_one(b, chart, x, y + 1, level, (1 - wx) * wy, power);
	add_one(b, chart, x + 1, y + 1, level, wx * wy, power);
	return true;
}

void vg_bins_reset(struct vg_bins *b)
{
	b->n = 0;
	table_clear(&b->index);
}

void vg_bins_fini(struct vg_bins *b)
{
	cs_free(b->bins);
	table_fini(&b->index);
	memset(b, 0, sizeof *b);
}
