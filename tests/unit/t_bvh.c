/*
 * t_bvh: the BVH against brute force (every stored item tested with the
 * same exact triangle test) on random and degenerate triangle soups, mixed
 * with opaque items answered by a callback: the same hit and the same t on
 * 10^4 random rays.  The invariants: every item in exactly one leaf, every
 * child's bounds inside its parent's, every leaf's bounds around its items.
 * Boxes never cull a hit, even for rays from far away aimed at corners,
 * and each ray's box constants keep the bounds that guarantee it.
 * A tree built on several threads is the one built on one, byte for byte.
 * Sphere items, which the leaves test themselves, hit where the sphere
 * shape's test does, to the bit.
 * Both instances of the traversal (SSE2 and, where the processor has it,
 * AVX2) are checked, and their triangle block tests lane by lane against
 * the scalar watertight test, to the bit.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "accel/bvh.h"
#include "base/alloc.h"

#define TEST_SEED 0x9e3779b97f4a7c15ull
#include "test_random.h"

#define assert_near(a, b, tol) \
	assert_true(fabs((double)(a) - (double)(b)) <= (tol))


static struct vec3 rnd_point(double size)
{
	return v3(rnd_in(-size, size), rnd_in(-size, size), rnd_in(-size, size));
}

static void set_corner(float *c, struct vec3 p)
{
	c[0] = (float)p.x, c[1] = (float)p.y, c[2] = (float)p.z;
}

static void make_tri(struct bvh_tri *t, struct vec3 a, struct vec3 b,
		     struct vec3 c, uint32_t id)
{
	set_corner(t->v0, a);
	set_corner(t->v1, b);
	set_corner(t->v2, c);
	t->id = id;
}

/* Opaque items for the callback: spheres, brute-forced the same way. */
struct ball {
	struct vec3 c;
	double r;
};

struct balls {
	struct ball *b;
	size_t n;
	size_t calls;
};

static bool ball_hit(const struct ball *b, const struct bvh_ray *r, double *t)
{
	struct vec3 f = v3_sub(r->org, b->c);
	double a = v3_dot(r->dir, r->dir), h = v3_dot(f, r->dir);
	double c = v3_dot(f, f) - b->r * b->r, disc = h * h - a * c;
	if (disc < 0)
		return false;
	double s = sqrt(disc), t0 = (-h - s) / a, t1 = (-h + s) / a;
	if (t0 > r->tmin && t0 < r->tmax)
		*t = t0;
	else if (t1 > r->tmin && t1 < r->tmax)
		*t = t1;
	else
		return false;
	return true;
}

static bool ball_callback(void *ctx, uint32_t id, struct bvh_ray *r)
{
	struct balls *bs = ctx;
	double t;
	bs->calls++;
	if (!ball_hit(&bs->b[id & BVH_ID_MASK], r, &t))
		return false;
	bvh_ray_set_tmax(r, t);
	return true;
}

/* Closest hit over all items: the reference. */
static bool brute_force(const struct bvh *b, struct balls *bs,
			struct bvh_ray *r, struct bvh_hit *best)
{
	bool found = false;
	for (size_t i = 0; i < b->nblocks * BVH_BLOCK; i++) {
		struct bvh_tri item;
		const struct bvh_tri *t = &item;
		bvh_item(b, (uint32_t)i, &item);
		struct bvh_hit h;
		if (t->id == BVH_EMPTY)
			continue;
		if (t->id & BVH_ITEM_OTHER) {
			double tt;
			if (ball_hit(&bs->b[t->id & BVH_ID_MASK], r, &tt)) {
				h.t = tt, h.id = t->id;
				*best = h;
				bvh_ray_set_tmax(r, tt);
				found = true;
			}
		} else if (bvh_tri_intersect(r, t, &h)) {
			*best = h;
			bvh_ray_set_tmax(r, h.t);
			found = true;
		}
	}
	return found;
}

/* Every item in exactly one leaf, inside its leaf's box; every node's
 * boxes inside the box its parent keeps for it. */
static void check_invariants(const struct bvh *b)
{
	uint8_t *seen = cs_calloc(b->nblocks * BVH_BLOCK + 1, 1);
	struct frame {
		uint32_t node;
		float lo[3], hi[3];
	} *stack = cs_malloc(sizeof *stack * (b->nnodes + 1));
	int sp = 0;
	stack[sp++] = (struct frame){ 0, { -INFINITY, -INFINITY, -INFINITY },
				      { INFINITY, INFINITY, INFINITY } };
	size_t leaf_items = 0, visited = 0;
	while (sp > 0) {
		struct frame f = stack[--sp];
		const struct bvh_node *n = &b->nodes[f.node];
		visited++;
		for (int k = 0; k < BVH_WIDTH; k++) {
			if (n->lo[0][k] > n->hi[0][k])
				continue;	/* an empty slot */
			for (int a = 0; a < 3; a++) {
				assert_true(n->lo[a][k] >= f.lo[a]);
				assert_true(n->hi[a][k] <= f.hi[a]);
			}
			if (n->count[k] == 0) {
				assert_true(n->child[k] < b->nnodes);
				struct frame c = { n->child[k], { 0 }, { 0 } };
				for (int a = 0; a < 3; a++)
					c.lo[a] = n->lo[a][k], c.hi[a] = n->hi[a][k];
				stack[sp++] = c;
				continue;
			}
			uint32_t items = n->count[k] & BVH_COUNT_MASK;
			uint32_t nblk = (items + BVH_BLOCK - 1) / BVH_BLOCK;
			assert_true(n->child[k] + nblk <= b->nblocks);
			assert_true(items <= BVH_LEAF_MAX);
			for (uint32_t i = 0; i < nblk * BVH_BLOCK; i++) {
				uint32_t item = n->child[k] * BVH_BLOCK + i;
				struct bvh_tri tri;
				const struct bvh_tri *t = &tri;
				bvh_item(b, item, &tri);
				assert_int_equal(t->id == BVH_EMPTY, i >= items);
				if (i >= items)
					continue;
				if (t->id & (BVH_ITEM_OTHER | BVH_NO_SHADOW))
					assert_true(n->count[k] & BVH_LEAF_MIXED);
				assert_int_equal(seen[item], 0);
				seen[item] = 1;
				leaf_items++;
				if (t->id & BVH_ITEM_OTHER)
					continue;
				const float *c[3] = { t->v0, t->v1, t->v2 };
				for (int j = 0; j < 3; j++)
					for (int a = 0; a < 3; a++)
						assert_true(c[j][a] >= n->lo[a][k] &&
							    c[j][a] <= n->hi[a][k]);
			}
		}
	}
	assert_int_equal(leaf_items, b->nitems);
	assert_int_equal(visited, b->nnodes);	/* a tree: each node once */
	cs_free(stack);
	cs_free(seen);
}

/* The occluder cache changes no answer: with the cache the last rays
 * left, the whole ray and its first half (which misses the hit, if any)
 * are occluded exactly when bvh_occluded says. */
static void check_cached(const struct bvh *b, struct balls *bs,
			 struct vec3 org, struct vec3 d, bool g2,
			 const struct bvh_hit *h2, uint32_t *cache)
{
	cs_real ends[2] = { HUGE_VAL, g2 ? 0.5 * h2->t : HUGE_VAL };
	for (int i = 0; i < 2; i++) {
		struct bvh_ray r, rc;
		bvh_ray_init(&r, org, d, 0, ends[i]);
		bvh_ray_init(&rc, org, d, 0, ends[i]);
		bool want = bvh_occluded(b, &r, ball_callback, bs);
		assert_int_equal(bvh_occluded_cached(b, &rc, ball_callback, bs,
						     cache), want);
		assert_true(*cache == BVH_EMPTY || *cache < b->nblocks);
	}
}

/* The occluder cache of the BVH being checked (run_soup empties it). */
static uint32_t occluder_cache = BVH_EMPTY;

static void check_against(const struct bvh *b, struct balls *bs,
			  struct vec3 org, struct vec3 d, bool g2,
			  const struct bvh_hit *h2)
{
	check_cached(b, bs, org, d, g2, h2, &occluder_cache);
	struct bvh_ray r1;
	struct bvh_hit h1 = { 0 };
	bvh_ray_init(&r1, org, d, 0, HUGE_VAL);
	bool g1 = bvh_intersect(b, &r1, &h1, ball_callback, bs);
	assert_int_equal(g1, g2);
	if (!g1)
		return;
	assert_near(h1.t, h2->t, 1e-6 * fabs(h2->t));
	if (h1.id != h2->id)	/* two items at one t: both genuine */
		assert_near(h1.t, h2->t, 1e-12 * fabs(h2->t));
	struct bvh_ray r3;
	bvh_ray_init(&r3, org, d, 0, HUGE_VAL);
	assert_true(bvh_occluded(b, &r3, ball_callback, bs));
}

/* 10^4 random rays: the BVH and brute force agree on the hit and t, with
 * both instances of the traversal (AVX2 where there is one, and SSE2). */
static void compare_with_brute_force(const struct bvh *b, struct balls *bs,
				     double size, int rays)
{
	int hits = 0;
	for (int i = 0; i < rays; i++) {
		struct vec3 org = rnd_point(2 * size);
		struct vec3 d = v3_sub(rnd_point(size), org);
		if (i % 4 == 0)		/* some rays along the axes */
			d = v3(i % 8 ? 0 : 1, 0, i % 8 ? 1 : 0);
		struct bvh_ray r2;
		struct bvh_hit h2 = { 0 };
		bvh_ray_init(&r2, org, d, 0, HUGE_VAL);
		bool g2 = brute_force(b, bs, &r2, &h2);
		hits += g2;
		check_against(b, bs, org, d, g2, &h2);
		bvh_use_avx2(false);
		check_against(b, bs, org, d, g2, &h2);
		bvh_use_avx2(true);
	}
	assert_true(hits > 0);
}

/* geom/sphere.c's sphere_roots and choice of root, copied: the test the
 * BVH's sphere items must repeat to the bit. */
static bool sphere_exact(const struct ball *b, const struct bvh_ray *r,
			 double *t)
{
	struct vec3 f = v3_sub(r->org, b->c), d = r->dir;
	double a = v3_dot(d, d);
	if (!(a > 0))
		return false;
	double h = -v3_dot(f, d);
	struct vec3 l = v3_madd(f, d, h / a);
	double discr = a * (b->r * b->r - v3_dot(l, l));
	if (discr < 0)
		return false;
	double q = h + copysign(sqrt(discr), h);
	double c = v3_dot(f, f) - b->r * b->r;
	double ta = q / a, tb = q != 0 ? c / q : 0;
	double t0 = fmin(ta, tb), t1 = fmax(ta, tb);
	if (t0 > r->tmin && t0 < r->tmax)
		*t = t0;
	else if (t1 > r->tmin && t1 < r->tmax)
		*t = t1;
	else
		return false;
	return true;
}

static bool sphere_callback(void *ctx, uint32_t id, struct bvh_ray *r)
{
	struct balls *bs = ctx;
	double t;
	bs->calls++;
	if (!sphere_exact(&bs->b[id & BVH_ID_MASK], r, &t))
		return false;
	bvh_ray_set_tmax(r, t);
	return true;
}

/* Sphere items (bvh_build_spheres) against the same balls through the
 * callback: the same hits, the same t to the bit, the same occlusion,
 * with rays from outside, from inside and along the axes, on both
 * traversals; every other ball stays a callback item, so that leaves mix
 * the two, and the callback is asked only about those. */
static void t_sphere_items(void **state)
{
	(void)state;
	enum { N = 400 };
	struct ball balls[N];
	struct aabb boxes[N];
	uint32_t ids[N];
	struct bvh_sphere spheres[N];
	for (int i = 0; i < N; i++) {
		balls[i] = (struct ball){ rnd_point(10), rnd_in(0.05, 1.5) };
		struct vec3 e = v3(balls[i].r, balls[i].r, balls[i].r);
		boxes[i] = (struct aabb){ v3_sub(balls[i].c, e), v3_add(balls[i].c, e) };
		ids[i] = (uint32_t)i | BVH_ITEM_OTHER;
		spheres[i] = (struct bvh_sphere){ balls[i].c, i % 2 ? balls[i].r : 0 };
	}
	struct balls bs = { balls, N, 0 };
	struct bvh *ref = bvh_build(NULL, 0, boxes, ids, N);
	struct bvh *b = bvh_build_spheres(NULL, 0, boxes, ids, spheres, N);
	assert_non_null(b->spheres);
	check_invariants(b);
	int hits = 0;
	for (int i = 0; i < 20000; i++) {
		struct vec3 org = i % 3 ? rnd_point(20) : balls[i % N].c;
		struct vec3 d = v3_sub(rnd_point(10), org);
		if (i % 5 == 0)
			d = v3(0, i % 10 ? 0 : -2, i % 10 ? 3 : 0);
		for (int avx = 0; avx < 2; avx++) {
			bvh_use_avx2(avx);
			struct bvh_ray r1, r2;
			struct bvh_hit h1 = { 0 }, h2 = { 0 };
			bvh_ray_init(&r1, org, d, 0, HUGE_VAL);
			bvh_ray_init(&r2, org, d, 0, HUGE_VAL);
			bool g1 = bvh_intersect(ref, &r1, &h1, sphere_callback, &bs);
			bool g2 = bvh_intersect(b, &r2, &h2, sphere_callback, &bs);
			assert_int_equal(g1, g2);
			hits += g1;
			if (g1) {
				assert_true(h1.t == h2.t);
				assert_int_equal(h1.id, h2.id);
				assert_int_equal(h1.item, h2.item);
			}
			cs_real end = g1 ? 0.5 * h1.t : HUGE_VAL;
			bvh_ray_init(&r1, org, d, 0, end);
			bvh_ray_init(&r2, org, d, 0, end);
			assert_int_equal(bvh_occluded(ref, &r1, sphere_callback, &bs),
					 bvh_occluded(b, &r2, sphere_callback, &bs));
		}
	}
	bvh_use_avx2(true);
	assert_true(hits > 1000);
	/* with every ball a sphere item, the callback is never asked */
	for (int i = 0; i < N; i++)
		spheres[i].radius = balls[i].r;
	bvh_free(b);
	b = bvh_build_spheres(NULL, 0, boxes, ids, spheres, N);
	bs.calls = 0;
	for (int i = 0; i < 1000; i++) {
		struct bvh_ray r;
		struct bvh_hit h;
		bvh_ray_init(&r, rnd_point(20), rnd_point(1), 0, HUGE_VAL);
		bvh_intersect(b, &r, &h, sphere_callback, &bs);
		bvh_ray_init(&r, rnd_point(20), rnd_point(1), 0, HUGE_VAL);
		bvh_occluded(b, &r, sphere_callback, &bs);
	}
	assert_int_equal(bs.calls, 0);
	bvh_free(b);
	bvh_free(ref);
}

static void run_soup(struct bvh_tri *tris, size_t n, struct balls *bs,
		     double size)
{
	struct aabb *boxes = cs_malloc(sizeof *boxes * (bs->n + 1));
	uint32_t *ids = cs_malloc(sizeof *ids * (bs->n + 1));
	for (size_t i = 0; i < bs->n; i++) {
		struct vec3 e = v3(bs->b[i].r, bs->b[i].r, bs->b[i].r);
		boxes[i] = (struct aabb){ v3_sub(bs->b[i].c, e), v3_add(bs->b[i].c, e) };
		ids[i] = (uint32_t)i | BVH_ITEM_OTHER;
	}
	struct bvh *b = bvh_build(tris, n, boxes, ids, bs->n);
	assert_int_equal(b->nitems, n + bs->n);
	assert_true(b->nblocks * BVH_BLOCK >= b->nitems);
	check_invariants(b);
	occluder_cache = BVH_EMPTY;
	compare_with_brute_force(b, bs, size, 10000);
	bvh_free(b);
	cs_free(boxes);
	cs_free(ids);
}

static void t_random_soup(void **state)
{
	(void)state;
	size_t n = 1000;
	struct bvh_tri *t = cs_malloc(sizeof *t * n);
	for (size_t i = 0; i < n; i++) {
		struct vec3 c = rnd_point(10);
		make_tri(&t[i], v3_add(c, rnd_point(1)), v3_add(c, rnd_point(1)),
			 v3_add(c, rnd_point(1)), (uint32_t)i);
	}
	struct ball balls[20];
	for (int i = 0; i < 20; i++)
		balls[i] = (struct ball){ rnd_point(10), rnd_in(0.2, 2) };
	struct balls bs = { balls, 20, 0 };
	run_soup(t, n, &bs, 10);
	cs_free(t);
}

/* The tree is the same whatever the threads that build it: the nodes and
 * the blocks of a large soup built on 1, 2 and 3 threads, byte for byte. */
static void t_parallel_build_same(void **state)
{
	(void)state;
	size_t n = 200000;
	struct bvh_tri *t = cs_malloc(sizeof *t * n);
	for (size_t i = 0; i < n; i++) {
		struct vec3 c = rnd_point(100);
		make_tri(&t[i], v3_add(c, rnd_point(1)), v3_add(c, rnd_point(1)),
			 v3_add(c, rnd_point(1)), (uint32_t)i);
	}
	struct bvh *one = bvh_build(t, n, NULL, NULL, 0);
	for (int threads = 2; threads <= 3; threads++) {
		bvh_build_threads(threads);
		struct bvh *b = bvh_build(t, n, NULL, NULL, 0);
		assert_int_equal(b->nnodes, one->nnodes);
		assert_int_equal(b->nblocks, one->nblocks);
		assert_int_equal(b->nbinary, one->nbinary);
		assert_int_equal(b->depth, one->depth);
		assert_memory_equal(b->nodes, one->nodes, sizeof *b->nodes * b->nnodes);
		assert_memory_equal(b->blocks, one->blocks,
				    sizeof *b->blocks * b->nblocks);
		check_invariants(b);
		bvh_free(b);
	}
	bvh_build_threads(1);
	bvh_free(one);
	cs_free(t);
}

static void t_degenerate_soups(void **state)
{
	(void)state;
	size_t n = 600;
	struct bvh_tri *t = cs_malloc(sizeof *t * n);
	struct balls none = { NULL, 0, 0 };
	/* zero area: collinear corners, and some with two equal corners */
	for (size_t i = 0; i < n; i++) {
		struct vec3 a = rnd_point(5), d = rnd_point(1);
		struct vec3 b = i % 2 ? v3_add(a, d) : a;
		make_tri(&t[i], a, b, v3_add(a, v3_scale(d, 2)), (uint32_t)i);
	}
	struct bvh *b = bvh_build(t, n, NULL, NULL, 0);
	check_invariants(b);
	bvh_free(b);
	/* coplanar and overlapping: all in z = 0 */
	for (size_t i = 0; i < n; i++)
		make_tri(&t[i], v3(rnd_in(-5, 5), rnd_in(-5, 5), 0),
			 v3(rnd_in(-5, 5), rnd_in(-5, 5), 0),
			 v3(rnd_in(-5, 5), rnd_in(-5, 5), 0), (uint32_t)i);
	run_soup(t, n, &none, 5);
	/* all at one point */
	for (size_t i = 0; i < n; i++)
		make_tri(&t[i], v3(1, 2, 3), v3(1, 2, 3), v3(1, 2, 3), (uint32_t)i);
	b = bvh_build(t, n, NULL, NULL, 0);
	check_invariants(b);
	assert_true(b->depth < 64);
	struct bvh_ray r;
	struct bvh_hit h;
	bvh_ray_init(&r, v3(0, 0, 0), v3(1, 2, 3), 0, HUGE_VAL);
	assert_false(bvh_intersect(b, &r, &h, NULL, NULL));
	bvh_free(b);
	/* one point with many small ones around it: a deep, lopsided tree */
	for (size_t i = 0; i < n; i++) {
		double s = pow(0.5, (double)(i % 60));
		struct vec3 c = v3(s, s, s);
		make_tri(&t[i], c, v3_add(c, v3(s * 0.1, 0, 0)),
			 v3_add(c, v3(0, s * 0.1, 0)), (uint32_t)i);
	}
	run_soup(t, n, &none, 1);
	cs_free(t);
}

static void t_empty_and_single(void **state)
{
	(void)state;
	struct bvh *b = bvh_build(NULL, 0, NULL, NULL, 0);
	struct bvh_ray r;
	struct bvh_hit h;
	bvh_ray_init(&r, v3(0, 0, 0), v3(1, 0, 0), 0, HUGE_VAL);
	assert_false(bvh_intersect(b, &r, &h, NULL, NULL));
	assert_false(bvh_occluded(b, &r, NULL, NULL));
	bvh_free(b);
	struct bvh_tri t;
	make_tri(&t, v3(1, -1, -1), v3(1, 1, -1), v3(1, 0, 1), 7);
	b = bvh_build(&t, 1, NULL, NULL, 0);
	bvh_ray_init(&r, v3(0, 0, 0), v3(2, 0, 0), 0, HUGE_VAL);
	assert_true(bvh_intersect(b, &r, &h, NULL, NULL));
	assert_near(h.t, 0.5, 1e-15);
	assert_int_equal(h.id, 7);
	/* tmax before the triangle, and tmin beyond it */
	bvh_ray_init(&r, v3(0, 0, 0), v3(2, 0, 0), 0, 0.5);
	assert_false(bvh_intersect(b, &r, &h, NULL, NULL));
	bvh_ray_init(&r, v3(0, 0, 0), v3(2, 0, 0), 0.5, 10);
	assert_false(bvh_intersect(b, &r, &h, NULL, NULL));
	bvh_free(b);
}

/* ----------------------------------------- SIMD block tests vs scalar */

struct lane_counts {
	long hits, simd_hits, edge_lanes;
};

/* Every block, by the SIMD test in use, against bvh_tri_intersect lane by
 * lane: the same lanes hit, with the same t, u, v to the bit. */
static void check_blocks(const struct bvh *b, const struct bvh_ray *r,
			 struct lane_counts *n)
{
	for (uint32_t blk = 0; blk < b->nblocks; blk++) {
		struct bvh_hit hits[BVH_BLOCK];
		unsigned edge;
		unsigned mask = bvh_block_hits(b, blk, r, hits, &edge);
		n->edge_lanes += __builtin_popcount(edge);
		for (uint32_t k = 0; k < BVH_BLOCK; k++) {
			struct bvh_tri t;
			struct bvh_hit h;
			bvh_item(b, blk * BVH_BLOCK + k, &t);
			bool want = t.id != BVH_EMPTY && bvh_tri_intersect(r, &t, &h);
			assert_int_equal((mask >> k) & 1, want);
			if (!want)
				continue;
			n->hits++;
			n->simd_hits += !((edge >> k) & 1);
			assert_memory_equal(&hits[k].t, &h.t, sizeof h.t);
			assert_memory_equal(&hits[k].u, &h.u, sizeof h.u);
			assert_memory_equal(&hits[k].v, &h.v, sizeof h.v);
			assert_int_equal(hits[k].id, t.id);
			assert_int_equal(hits[k].item, blk * BVH_BLOCK + k);
		}
	}
}

static void check_both_paths(const struct bvh *b, struct vec3 org,
			     struct vec3 dir, struct lane_counts *n)
{
	struct bvh_ray r;
	bvh_ray_init(&r, org, dir, 0, HUGE_VAL);
	check_blocks(b, &r, n);
	bvh_use_avx2(false);
	check_blocks(b, &r, n);
	bvh_use_avx2(true);
}

static struct vec3 corner(const float *c)
{
	return v3((double)c[0], (double)c[1], (double)c[2]);
}

/* A ray at a point of triangle t: a corner (mode 0), a point of an edge
 * (1), inside (2), or grazing it: along its plane, tilted out of it by
 * 1e-9, 1e-5 or not at all (3). */
static void aim_at(const struct bvh_tri *t, int mode, struct vec3 *org,
		   struct vec3 *dir)
{
	struct vec3 a = corner(t->v0), b = corner(t->v1), c = corner(t->v2);
	double w0 = mode == 0 ? 1 : rnd(), w1 = mode == 0 ? 0 : rnd() * (1 - w0);
	if (mode == 1)
		w1 = 1 - w0;
	struct vec3 p = v3_add(v3_add(v3_scale(a, w0), v3_scale(b, w1)),
			       v3_scale(c, 1 - w0 - w1));
	*dir = rnd_unit();
	if (mode == 3) {
		struct vec3 nrm = v3_cross(v3_sub(b, a), v3_sub(c, a));
		double nn = v3_dot(nrm, nrm);
		if (nn > 0) {
			struct vec3 in = v3_sub(*dir, v3_scale(nrm, v3_dot(*dir, nrm) / nn));
			double tilt[] = { 0, 1e-9, 1e-5 };
			*dir = v3_add(in, v3_scale(nrm, tilt[(int)(rnd() * 3)] / sqrt(nn)));
		}
	}
	*org = v3_sub(p, v3_scale(*dir, rnd_in(0.5, 20)));
}

static void compare_blocks(const struct bvh_tri *t, size_t n, double size,
			   int rays, struct lane_counts *cnt)
{
	struct bvh *b = bvh_build(t, n, NULL, NULL, 0);
	for (int i = 0; i < rays; i++) {
		struct vec3 org, dir;
		if (i % 5 == 4) {
			org = rnd_point(2 * size);
			dir = v3_sub(rnd_point(size), org);
		} else {
			aim_at(&t[(size_t)(rnd() * (double)n)], i % 5 % 4, &org, &dir);
		}
		check_both_paths(b, org, dir, cnt);
	}
	bvh_free(b);
}

/* The SIMD triangle tests (SSE2 and AVX2) against the scalar one, lane by
 * lane: random triangles, and a mesh on an integer grid whose shared
 * edges and corners give exact zeros of the edge functions; random rays,
 * rays at corners, edges and insides, and rays grazing the planes. */
static void t_block_tests_match_scalar(void **state)
{
	(void)state;
	size_t n = 400;
	struct bvh_tri *t = cs_malloc(sizeof *t * 2 * n);
	struct lane_counts cnt = { 0 };
	for (size_t i = 0; i < n; i++) {
		struct vec3 c = rnd_point(10);
		make_tri(&t[i], v3_add(c, rnd_point(1)), v3_add(c, rnd_point(1)),
			 v3_add(c, rnd_point(1)), (uint32_t)i);
	}
	compare_blocks(t, n, 10, 3000, &cnt);
	/* a 20 x 10 grid of squares, two triangles each, in z = 3 */
	size_t m = 0;
	for (int y = 0; y < 10; y++)
		for (int x = 0; x < 20; x++) {
			struct vec3 p00 = v3(x, y, 3), p10 = v3(x + 1, y, 3);
			struct vec3 p01 = v3(x, y + 1, 3), p11 = v3(x + 1, y + 1, 3);
			make_tri(&t[m], p00, p10, p11, (uint32_t)m);
			m++;
			make_tri(&t[m], p00, p11, p01, (uint32_t)m);
			m++;
		}
	compare_blocks(t, m, 10, 3000, &cnt);
	assert_true(cnt.hits > 1000);
	assert_true(cnt.edge_lanes > 100);
#if defined(__SSE2__)
	assert_true(cnt.simd_hits > 1000);
#endif
	cs_free(t);
}

/* No box culls a hit: rays from far away through the corners and edges
 * of tiny triangles far from the origin, where float rounding of the ray
 * is larger than the triangles. */
static void t_conservative_boxes(void **state)
{
	(void)state;
	size_t n = 500;
	struct bvh_tri *t = cs_malloc(sizeof *t * n);
	struct vec3 base = v3(1e5, -3e4, 7e4);
	for (size_t i = 0; i < n; i++) {
		struct vec3 c = v3_add(base, rnd_point(1));
		make_tri(&t[i], c, v3_add(c, rnd_point(1e-2)),
			 v3_add(c, rnd_point(1e-2)), (uint32_t)i);
	}
	struct bvh *b = bvh_build(t, n, NULL, NULL, 0);
	int missed = 0;
	for (int i = 0; i < 20000; i++) {
		struct bvh_tri item;
		const struct bvh_tri *tr = &item;
		bvh_item(b, (uint32_t)((size_t)i % (b->nblocks * BVH_BLOCK)), &item);
		if (item.id == BVH_EMPTY)
			continue;
		double w0 = rnd(), w1 = i % 3 == 0 ? 0 : rnd() * (1 - w0);
		if (i % 7 == 0)
			w0 = 1, w1 = 0;	/* a corner */
		struct vec3 a = corner(tr->v0), bb = corner(tr->v1);
		struct vec3 c = corner(tr->v2);
		struct vec3 p = v3_add(v3_add(v3_scale(a, w0), v3_scale(bb, w1)),
				       v3_scale(c, 1 - w0 - w1));
		struct vec3 org = v3_add(p, v3_scale(rnd_point(1), 1e6));
		struct bvh_ray r1, r2;
		struct bvh_hit h1, h2;
		bvh_ray_init(&r1, org, v3_sub(p, org), 0, HUGE_VAL);
		bvh_ray_init(&r2, org, v3_sub(p, org), 0, HUGE_VAL);
		bool g2 = false;
		for (size_t k = 0; k < b->nblocks * BVH_BLOCK; k++) {
			struct bvh_tri t2;
			bvh_item(b, (uint32_t)k, &t2);
			if (t2.id != BVH_EMPTY && bvh_tri_intersect(&r2, &t2, &h2)) {
				bvh_ray_set_tmax(&r2, h2.t);
				g2 = true;
			}
		}
		bool g1 = bvh_intersect(b, &r1, &h1, NULL, NULL);
		if (g1 != g2 || (g1 && h1.t != h2.t))
			missed++;
	}
	assert_int_equal(missed, 0);
	bvh_free(b);
	cs_free(t);
}

/* The ray's box constants obey the bounds the traversal's proof needs:
 * the far reciprocal at least (1 + 5u) |1/d| (u = 2^-24; Ize's bound with
 * the near distance erring up by (1 + u)^3 and the far one down by
 * (1 - u)^2), the rounded origins on the right side of the origin within
 * one float, the near planes the lo ones when d >= 0, and Woop's axes a
 * permutation with kz the largest component, odd when d[kz] < 0. */
static void t_ray_setup(void **state)
{
	(void)state;
	const long double u = 0x1p-24L, need = 1 + 5 * u;
	for (int i = 0; i < 20000; i++) {
		double scale = i % 4 == 0 ? 1e5 : 1;
		struct vec3 org = rnd_point(scale), dir = rnd_point(1);
		if (i % 5 == 0)
			dir = v3(i % 10 ? 0 : -0.0, dir.y, dir.z);
		struct bvh_ray r;
		bvh_ray_init(&r, org, dir, 0, HUGE_VAL);
		const double o[3] = { org.x, org.y, org.z };
		const double d[3] = { dir.x, dir.y, dir.z };
		for (int a = 0; a < 3; a++) {
			double da = fabs(d[a]) < 1e-30 ? copysign(1e-30, d[a]) : d[a];
			long double inv = 1.0L / (long double)da;
			assert_true(fabsl((long double)r.rcp_far[a]) >= fabsl(inv) * need);
			assert_true(fabsl((long double)r.rcp_far[a]) <=
				    fabsl(inv) * (1 + 11 * u));
			assert_true(fabsl((long double)r.rcp[a] - inv) <=
				    fabsl(inv) * u * (1 + 1e-6L));
			/* lo the largest float not above o, hi the smallest not
			 * below it */
			bool neg = signbit(da) != 0;
			float hi = neg ? r.far_org[a] : r.near_org[a];
			float lo = neg ? r.near_org[a] : r.far_org[a];
			assert_true((double)lo <= o[a] && o[a] <= (double)hi);
			assert_true((double)nextafterf(lo, INFINITY) > o[a]);
			assert_true((double)nextafterf(hi, -INFINITY) < o[a]);
			size_t row = sizeof(float[BVH_WIDTH]) * (size_t)a;
			size_t lo_off = offsetof(struct bvh_node, lo) + row;
			size_t hi_off = offsetof(struct bvh_node, hi) + row;
			assert_int_equal(r.near_off[a], neg ? hi_off : lo_off);
			assert_int_equal(r.far_off[a], neg ? lo_off : hi_off);
		}
		assert_int_equal(1 << r.kx | 1 << r.ky | 1 << r.kz, 7);
		for (int a = 0; a < 3; a++)
			assert_true(fabs(d[r.kz]) >= fabs(d[a]));
		bool even = r.kx == (r.kz + 1) % 3;
		assert_true(even == !(d[r.kz] < 0));
	}
}

static void t_no_shadow_items(void **state)
{
	(void)state;
	struct bvh_tri t[2];
	make_tri(&t[0], v3(1, -1, -1), v3(1, 1, -1), v3(1, 0, 1),
		 0 | BVH_NO_SHADOW);
	make_tri(&t[1], v3(2, -1, -1), v3(2, 1, -1), v3(2, 0, 1), 1);
	struct bvh *b = bvh_build(t, 2, NULL, NULL, 0);
	struct bvh_ray r;
	struct bvh_hit h;
	bvh_ray_init(&r, v3(0, 0, 0), v3(1, 0, 0), 0, 1.5);
	assert_false(bvh_occluded(b, &r, NULL, NULL));
	assert_true(bvh_intersect(b, &r, &h, NULL, NULL));
	bvh_ray_init(&r, v3(0, 0, 0), v3(1, 0, 0), 0, 3);
	assert_true(bvh_occluded(b, &r, NULL, NULL));
	bvh_free(b);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_random_soup),
		cmocka_unit_test(t_sphere_items),
		cmocka_unit_test(t_parallel_build_same),
		cmocka_unit_test(t_degenerate_soups),
		cmocka_unit_test(t_empty_and_single),
		cmocka_unit_test(t_conservative_boxes),
		cmocka_unit_test(t_block_tests_match_scalar),
		cmocka_unit_test(t_ray_setup),
		cmocka_unit_test(t_no_shadow_items),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
