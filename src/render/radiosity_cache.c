/*
 * radiosity_cache.c: the records and lookup of radiosity_cache.h.  A
 * record's weight follows POV-Ray 3.7 (radiosity.cpp AverageNearBlock):
 * the error of using record i at point x with normal n is
 *     e = |x - x_i| / R_i + 2 sqrt(1 - n . n_i)
 * (Ward et al.'s translation and rotation terms, with R_i drawn toward
 * the nearest hit when x lies in its direction); a record counts when
 * e < error_bound and it does not lie in front of x, with weight
 * 1 - e / error_bound, or its pseudo-sigmoid for the final top level.
 * Its prediction adds the rotational gradient (Ward and Heckbert 1992):
 * E_i + (n_i x n) . grad_r.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "render/radiosity_cache.h"

/* Grid levels: cell width 2^l for l in [LEVEL_MIN, LEVEL_MIN + 63] */
#define LEVEL_MIN (-32)
#define LEVEL_COUNT 64
/* Bits of each cell coordinate in a key; coordinates wrap, which only
 * puts far records in one cell (their distances still decide) */
#define COORD_BITS 17
#define COORD_MASK ((1ULL << COORD_BITS) - 1)
/* Closer than this, a record's direction to x is unknown (POV-Ray's
 * AVG_NEAR_EPSILON) */
#define NEAR_EPSILON 1e-6
/* A record this little in front of x still counts, fading to nothing
 * (POV-Ray's IN_FRONT_LIMIT) */
#define IN_FRONT_LIMIT (-0.05)
/* Weights below this are floating-point dust (POV-Ray's RAD_EPSILON) */
#define WEIGHT_EPSILON 1e-3
/* Records below the top level are filed this much smaller than their
 * reach (POV-Ray's octreeOverfillFactor) */
#define DEEP_OVERFILL 8
/* Cell coordinates are clamped here before conversion */
#define COORD_LIMIT 4.0e18

void rcache_init(struct rcache *c)
{
	*c = (struct rcache){ 0 };
	table_init(&c->cells);
}

void rcache_fini(struct rcache *c)
{
	cs_free(c->rec);
	table_fini(&c->cells);
	*c = (struct rcache){ 0 };
}

void rcache_clear(struct rcache *c)
{
	c->n = 0;
	table_clear(&c->cells);
	for (int d = 0; d < RCACHE_MAX_DEPTH; d++)
		c->levels[d] = 0;
}

/* The level whose cells are at least 2 reach wide: ceil(log2(2 reach)). */
static int level_of(cs_real reach)
{
	int e;
	cs_real m = frexp(2 * reach, &e);
	int l = m == 0.5 ? e - 1 : e;
	return l < LEVEL_MIN ? LEVEL_MIN
	       : l >= LEVEL_MIN + LEVEL_COUNT ? LEVEL_MIN + LEVEL_COUNT - 1 : l;
}

static int64_t cell_coord(cs_real x, int level)
{
	cs_real f = floor(ldexp(x, -level));
	return (int64_t)fmax(-COORD_LIMIT, fmin(COORD_LIMIT, f));
}

static uint64_t cell_key(int depth, int level, int64_t ix, int64_t iy,
			 int64_t iz)
{
	uint64_t k = (uint64_t)depth;
	k = k << 6 | (uint64_t)(level - LEVEL_MIN);
	k = k << COORD_BITS | ((uint64_t)ix & COORD_MASK);
	k = k << COORD_BITS | ((uint64_t)iy & COORD_MASK);
	k = k << COORD_BITS | ((uint64_t)iz & COORD_MASK);
	return hash_mix64(k);
}

void rcache_add(struct rcache *c, const struct rcache_record *r)
{
	assert(r->depth >= 0 && r->depth < RCACHE_MAX_DEPTH);
	assert(r->reach > 0 && isfinite(r->reach));
	assert(c->n < TABLE_NONE - 1);
	if (c->n == c->cap) {
		c->cap = c->cap ? 2 * c->cap : 256;
		c->rec = cs_realloc(c->rec, c->cap * sizeof *c->rec);
	}
	uint32_t id = (uint32_t)c->n++;
	c->rec[id] = *r;
	int l = level_of(r->depth == 0 ? r->reach : r->reach / DEEP_OVERFILL);
	c->levels[r->depth] |= 1ULL << (l - LEVEL_MIN);
	uint64_t key = cell_key(r->depth, l, cell_coord(r->p.x, l),
				cell_coord(r->p.y, l), cell_coord(r->p.z, l));
	uint32_t head = table_insert(&c->cells, key, NULL, NULL, id);
	c->rec[id].next = head;
	if (head != TABLE_NONE)
		table_probe(&c->cells, key, NULL, NULL)->value = id;
}

void rcache_append(struct rcache *c, const struct rcache *from)
{
	for (size_t i = 0; i < from->n; i++)
		rcache_add(c, &from->rec[i]);
}

/* POV-Ray's weight for error e of bound eb: linear, or a pseudo-sigmoid
 * that is flat at both ends so that records fade in and out smoothly. */
static cs_real weight_of(cs_real e, cs_real eb, bool smooth)
{
	cs_real t = e / eb;
	if (!smooth)
		return 1 - t;
	return t < 0.5 ? 1 - 2 * t * t : 2 * (1 - t) * (1 - t);
}

/* The record's radiance at normal n: its value plus the rotational
 * gradient's change, kept from turning a positive channel negative. */
static struct col3 prediction(const struct rcache_record *r, struct vec3 n)
{
	struct vec3 axis = v3_cross(r->n, n);
	cs_real base[3] = { r->radiance.r, r->radiance.g, r->radiance.b };
	cs_real out[3];
	for (int k = 0; k < 3; k++) {
		cs_real v = base[k] + v3_dot(axis, r->grad_r[k]);
		out[k] = base[k] > 0 && v < 0 ? 0 : v;
	}
	return col3(out[0], out[1], out[2]);
}

/* What record r adds at q: its weight, 0 where it does not apply. */
static cs_real record_weight(const struct rcache_record *r,
			     const struct rcache_query *q)
{
	cs_real eb = q->error_bound;
	struct vec3 delta = v3_sub(q->p, r->p);
	cs_real d2 = v3_dot(delta, delta);
	cs_real quick = r->mean_dist * eb;
	if (!(d2 < quick * quick))
		return 0;
	cs_real dist = sqrt(d2), ri = r->mean_dist;
	struct vec3 u = { 0, 0, 0 };
	bool apart = dist > NEAR_EPSILON;
	if (apart) {
		u = v3_scale(delta, 1 / dist);
		cs_real c = v3_dot(r->to_nearest, u);
		if (c > 0)
			ri = c * r->nearest_dist + (1 - c) * ri;
	}
	if (!(dist < ri * eb))
		return 0;
	cs_real e = dist / ri + 2 * sqrt(fabs(1 - v3_dot(q->n, r->n)));
	if (!(e < eb))
		return 0;
	cs_real in_front = 1;
	if (apart) {
		struct vec3 half = v3_add(q->n, r->n);
		cs_real len = v3_length(half);
		if (!(len > NEAR_EPSILON))
			return 0;
		in_front = v3_dot(u, half) / len;
	}
	if (!(in_front > IN_FRONT_LIMIT))
		return 0;
	cs_real w = weight_of(e, eb, q->smooth);
	if (in_front <= 0)
		w *= 1 - in_front / IN_FRONT_LIMIT;
	return w > WEIGHT_EPSILON ? w : 0;
}

static void lookup_cell(const struct rcache *c, uint64_t key,
			const struct rcache_query *q, struct rcache_sum *sum)
{
	for (uint32_t id = table_find(&c->cells, key, NULL, NULL);
	     id != TABLE_NONE; id = c->rec[id].next) {
		const struct rcache_record *r = &c->rec[id];
		if (r->depth != q->depth)
			continue;
		cs_real w = record_weight(r, q);
		if (w > 0) {
			sum->weighted = col3_add(sum->weighted,
				col3_scale(prediction(r, q->n), w));
			sum->weight += w;
		}
	}
}

/* The 2 x 2 x 2 cells of level l nearest to p: on each axis p's own and
 * the neighbour on the side of p's nearer face. */
static void lookup_level(const struct rcache *c, int l,
			 const struct rcache_query *q, struct rcache_sum *sum)
{
	cs_real x[3] = { q->p.x, q->p.y, q->p.z };
	int64_t lo[3];
	for (int a = 0; a < 3; a++) {
		cs_real f = ldexp(x[a], -l);
		int64_t i = cell_coord(x[a], l);
		lo[a] = f - floor(f) < 0.5 ? i - 1 : i;
	}
	for (int k = 0; k < 8; k++)
		lookup_cell(c, cell_key(q->depth, l, lo[0] + (k & 1),
					lo[1] + (k >> 1 & 1), lo[2] + (k >> 2)),
			    q, sum);
}

void rcache_lookup(const struct rcache *c, const struct rcache_query *q,
		   struct rcache_sum *sum)
{
	assert(q->depth >= 0 && q->depth < RCACHE_MAX_DEPTH);
	if (c->n == 0)
		return;
	for (uint64_t m = c->levels[q->depth]; m; m &= m - 1)
		lookup_level(c, __builtin_ctzll(m) + LEVEL_MIN, q, sum);
}
