/*
 * viewgrid.c: the view texel level from the camera, and per-block bins of
 * point deposits (base/table on a hash of chart, level and texel), the
 * finer ones spread by their pixel's tent when the block ends.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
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

/* The bin of key k in b, made (zero) if new. */
static float *bin_power(struct vg_bins *b, const struct vg_bin *k)
{
	struct bin_key key = { b, *k };
	uint32_t i = table_insert(&b->index, bin_hash(k), bin_is, &key,
				  (uint32_t)b->n);
	if (i == TABLE_NONE) {
		CS_GROW(b->bins, b->cap, b->n + 1);
		b->bins[b->n] = *k;
		memset(b->bins[b->n].power, 0, sizeof k->power);
		i = (uint32_t)b->n++;
	}
	return b->bins[i].power;
}

/* A finer deposit sought: its bin's key and its spread. */
struct fine_key {
	const struct vg_bins *b;
	struct vg_bin k;
	int32_t spread;
};

static bool fine_is(const void *key, uint32_t value)
{
	const struct fine_key *q = key;
	const struct vg_fine *e = &q->b->fine[value];
	return e->spread == q->spread && e->bin.chart == q->k.chart &&
	       e->bin.x == q->k.x && e->bin.y == q->k.y &&
	       e->bin.level == q->k.level;
}

/* The finer deposit of key k and this spread, made (zero) if new: kept
 * apart by spread, which the points of one texel may not share (their
 * pixels differ a little). */
static float *fine_power(struct vg_bins *b, const struct vg_bin *k,
			 int32_t spread)
{
	struct fine_key key = { b, *k, spread };
	uint32_t i = table_insert(&b->fine_index,
				  bin_hash(k) ^ (uint64_t)spread * HASH_GOLDEN64,
				  fine_is, &key, (uint32_t)b->nfine);
	if (i == TABLE_NONE) {
		CS_GROW(b->fine, b->cap_fine, b->nfine + 1);
		b->fine[b->nfine] = (struct vg_fine){ *k, spread };
		memset(b->fine[b->nfine].bin.power, 0, sizeof k->power);
		i = (uint32_t)b->nfine++;
	}
	return b->fine[i].bin.power;
}

static void add_one(struct vg_bins *b, uint64_t chart, int32_t x, int32_t y,
		    int32_t level, int32_t spread, double w,
		    const double power[3])
{
	if (w <= 0)
		return;
	struct vg_bin k = { chart, x, y, level, { 0, 0, 0 } };
	float *p = spread ? fine_power(b, &k, spread) : bin_power(b, &k);
	for (int c = 0; c < 3; c++)
		p[c] += (float)(w * power[c]);
}

/* Power into the four texels of level l around texel coordinates (fx,
 * fy) (centres at integers). */
static void bilinear(struct vg_bins *b, uint64_t chart, int32_t l,
		     int32_t spread, double fx, double fy, const double power[3])
{
	double x0 = floor(fx), y0 = floor(fy);
	double wx = fx - x0, wy = fy - y0;
	int32_t x = (int32_t)x0, y = (int32_t)y0;
	add_one(b, chart, x, y, l, spread, (1 - wx) * (1 - wy), power);
	add_one(b, chart, x + 1, y, l, spread, wx * (1 - wy), power);
	add_one(b, chart, x, y + 1, l, spread, (1 - wx) * wy, power);
	add_one(b, chart, x + 1, y + 1, l, spread, wx * wy, power);
}

int vg_finer(const struct vg_view *v, struct vec3 p, int level, double reach,
	     int *spread)
{
	double side = vg_texel(v, level);
	double corner = VG_CORNER_REACH * vg_pixel_at(v, p);
	int k = 0;
	while (k < VG_FINER_MAX && level - k > VG_LEVEL_MIN &&
	       reach <= 0.5 * ldexp(side, -(k + 1)) &&
	       ldexp(side, -(k + 1)) * VG_SPREAD_MAX >= corner)
		k++;
	double m = corner / ldexp(side, -k);
	*spread = k == 0 ? 0 : m < 1 ? 1 : (int)lround(m);
	return k;
}

bool vg_bins_add(struct vg_bins *b, uint64_t chart, int level, int finer,
		 int spread, double side, double u, double v,
		 const double power[3])
{
	assert(finer >= 0 && level - finer >= VG_LEVEL_MIN);
	assert(!(chart & (VG_FOCI_CHART | VG_REACH_CHART)));
	assert(spread >= 0 && spread <= VG_SPREAD_MAX && (spread > 0) == (finer > 0));
	double inv = ldexp(1 / side, finer);
	double fx = u * inv - 0.5, fy = v * inv - 0.5;
	if (!(fabs(fx) < COORD_LIMIT && fabs(fy) < COORD_LIMIT))
		return false;
	bilinear(b, chart, level - finer, spread, fx, fy, power);
	if (finer)	/* its view texels' share, to compare */
		bilinear(b, chart | VG_REACH_CHART, level, 0, u / side - 0.5,
			 v / side - 0.5, power);
	return true;
}

/* The tent of half-width n texels, (n - |d|) / n^2 at offset d: its
 * samples sum to one, so the spread keeps the power. */
void vg_bins_finish(struct vg_bins *b)
{
	for (size_t i = 0; i < b->nfine; i++) {
		const struct vg_fine *f = &b->fine[i];
		int32_t n = f->spread;
		double n4 = (double)n * n * n * n;
		for (int32_t dy = 1 - n; dy < n; dy++)
			for (int32_t dx = 1 - n; dx < n; dx++) {
				double w = (n - abs(dx)) * (n - abs(dy)) / n4;
				struct vg_bin k = f->bin;
				k.chart |= VG_FOCI_CHART;
				k.x += dx;
				k.y += dy;
				float *p = bin_power(b, &k);
				for (int c = 0; c < 3; c++)
					p[c] += (float)(w * (double)f->bin.power[c]);
			}
	}
	b->nfine = 0;
	table_clear(&b->fine_index);
}

void vg_bins_reset(struct vg_bins *b)
{
	b->n = 0;
	table_clear(&b->index);
	b->nfine = 0;
	table_clear(&b->fine_index);
}

void vg_bins_fini(struct vg_bins *b)
{
	cs_free(b->bins);
	table_fini(&b->index);
	cs_free(b->fine);
	table_fini(&b->fine_index);
	memset(b, 0, sizeof *b);
}
