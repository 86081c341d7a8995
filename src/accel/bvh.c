/*
 * bvh.c: building the BVH.
 *
 * Build: binned SAH (Wald, On fast Construction of SAH-based Bounding
 * Volume Hierarchies, IRT 2007).  Each node's items are binned by centroid
 * into BIN_COUNT bins on all three axes in one pass; the split between bins
 * that minimises TRAVERSAL_COST + INTERSECT_COST * (A_left B_left +
 * A_right B_right) / A wins, B counting leaf blocks of BVH_BLOCK items (a
 * block costs one SIMD test however full it is), unless a leaf of up to
 * BVH_LEAF_MAX items (INTERSECT_COST B) is cheaper; a leaf's items go into
 * consecutive blocks.  Items are partitioned in place, so the final item
 * order is leaf order.  A range with no usable split (all centroids in one
 * point) is halved by count, as is every node below MAX_DEPTH, which keeps
 * the traversal stack bounded.  On several threads (bvh_build_threads) the
 * top of the tree is built first and its subtrees side by side; a range's
 * split depends on its items alone, so the tree is the same.
 *
 * The binary tree (32-byte nodes) is then flattened BVH_WIDTH-wide: a node
 * takes its children, and opens the child with the largest box again until
 * it has BVH_WIDTH of them (the usual collapse of a binary SAH tree).
 * Sphere items get their centre and radius in a block array beside the
 * leaf blocks (bvh_build_spheres).
 * Traversal is in bvh_trace.c.
 */
#include "cscene.h"

#include <assert.h>
#include <float.h>
#include <math.h>
#include <string.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "accel/bvh.h"
#include "base/alloc.h"
#include "base/parallel.h"

#define BIN_COUNT 16
/* A wide node visit costs about two leaf blocks (measured): with it SAH
 * keeps ranges of up to two blocks as leaves. */
#define TRAVERSAL_COST 2.0f
#define INTERSECT_COST 1.0f
#define MAX_DEPTH 60		/* below: split by count */
#define STACK_SIZE 256		/* build tasks pending at most */

/* ------------------------------------------------------------- build */

/* A binary node, 32 bytes: inner (count 0) has children first, first + 1. */
struct bin_node {
	float lo[3];
	uint32_t first;
	float hi[3];
	uint32_t count;
};

struct build_item {
	float lo[3];
	uint32_t src;		/* index into tris, or ntris + box index */
	float hi[3];
	float pad;
};

struct fbox {
	float lo[3], hi[3];
};

struct build_task {
	uint32_t node, begin, end;
	int depth;
	struct fbox box, cent;	/* bounds of the items and of their centroids */
};

/* The next float towards +inf (sign +1) or -inf (-1), for finite f;
 * nextafterf without the library call (it runs once per closer hit). */
static float next_float(float f, int sign)
{
	uint32_t u;
	memcpy(&u, &f, sizeof u);
	if ((u & 0x7fffffffu) == 0)
		u = sign > 0 ? 1 : 0x80000001u;
	else if ((f > 0) == (sign > 0))
		u++;
	else
		u--;
	memcpy(&f, &u, sizeof f);
	return f;
}

/* x rounded to a float not above it, and not below it. */
static float down(double x)
{
	float f = (float)x;
	return (double)f > x && isfinite(f) ? next_float(f, -1) : f;
}

static float up(double x)
{
	float f = (float)x;
	return (double)f < x && isfinite(f) ? next_float(f, 1) : f;
}

static float fmin2(float a, float b)
{
	return a < b ? a : b;
}

static float fmax2(float a, float b)
{
	return a > b ? a : b;
}

static void fbox_empty(struct fbox *b)
{
	for (int a = 0; a < 3; a++)
		b->lo[a] = INFINITY, b->hi[a] = -INFINITY;
}

static void fbox_grow(struct fbox *b, const float *lo, const float *hi)
{
	for (int a = 0; a < 3; a++) {
		b->lo[a] = fmin2(lo[a], b->lo[a]);
		b->hi[a] = fmax2(hi[a], b->hi[a]);
	}
}

/* Half the surface area; 0 for an empty box. */
static float fbox_area(const struct fbox *b)
{
	float dx = b->hi[0] - b->lo[0], dy = b->hi[1] - b->lo[1];
	float dz = b->hi[2] - b->lo[2];
	if (!(dx >= 0 && dy >= 0 && dz >= 0))
		return 0;
	return dx * dy + dy * dz + dz * dx;
}

static void item_from_tri(struct build_item *it, const struct bvh_tri *t,
			  uint32_t src)
{
	for (int a = 0; a < 3; a++) {
		it->lo[a] = fmin2(t->v0[a], fmin2(t->v1[a], t->v2[a]));
		it->hi[a] = fmax2(t->v0[a], fmax2(t->v1[a], t->v2[a]));
	}
	it->src = src;
	it->pad = 0;
}

static void item_from_box(struct build_item *it, const struct aabb *b,
			  uint32_t src)
{
	for (int a = 0; a < 3; a++) {
		it->lo[a] = down(v3_get(b->lo, a));
		it->hi[a] = up(v3_get(b->hi, a));
	}
	it->src = src;
	it->pad = 0;
}

struct bins {
	struct fbox box[3][BIN_COUNT];
	uint32_t count[3][BIN_COUNT];
	float cmin[3], scale[3];
};

/* Bin index of a doubled centroid c on axis a. */
static int bin_index(const struct bins *bn, float c, int a)
{
	int k = (int)((c - bn->cmin[a]) * bn->scale[a]);
	return k < 0 ? 0 : k >= BIN_COUNT ? BIN_COUNT - 1 : k;
}

static void bins_init(struct bins *bn, const struct fbox *cent)
{
	for (int a = 0; a < 3; a++) {
		float ext = cent->hi[a] - cent->lo[a];
		bn->cmin[a] = cent->lo[a];
		bn->scale[a] = ext > 0 ? (float)BIN_COUNT * (1 - 1e-6f) / ext : 0;
		for (int k = 0; k < BIN_COUNT; k++) {
			fbox_empty(&bn->box[a][k]);
			bn->count[a][k] = 0;
		}
	}
}

#if defined(__SSE2__)
/* Bins as SSE boxes; items alternate between two copies so that runs of
 * items in one bin do not wait on each other's stores. */
struct sse_bins {
	__m128 lo[2][3][BIN_COUNT], hi[2][3][BIN_COUNT];
	uint32_t count[2][3][BIN_COUNT];
};

static inline __attribute__((always_inline)) void
bin_one(struct sse_bins *sb, int copy, __m128 lo, __m128 hi, __m128 cmin,
	__m128 scale, __m128 top)
{
	__m128 f = _mm_mul_ps(_mm_sub_ps(_mm_add_ps(lo, hi), cmin), scale);
	f = _mm_min_ps(_mm_max_ps(f, _mm_setzero_ps()), top);
	int k[4];
	_mm_storeu_si128((__m128i *)(void *)k, _mm_cvttps_epi32(f));
	for (int a = 0; a < 3; a++) {
		sb->lo[copy][a][k[a]] = _mm_min_ps(sb->lo[copy][a][k[a]], lo);
		sb->hi[copy][a][k[a]] = _mm_max_ps(sb->hi[copy][a][k[a]], hi);
		sb->count[copy][a][k[a]]++;
	}
}

/* One pass over the items, all three axes (centroids are lo + hi). */
static void bin_items(struct bins *bn, const struct build_item *items,
		      uint32_t begin, uint32_t end)
{
	__m128 cmin = _mm_setr_ps(bn->cmin[0], bn->cmin[1], bn->cmin[2], 0);
	__m128 scale = _mm_setr_ps(bn->scale[0], bn->scale[1], bn->scale[2], 0);
	__m128 top = _mm_set1_ps((float)(BIN_COUNT - 1));
	struct sse_bins sb;
	int copies = end - begin >= 64 ? 2 : 1;
	for (int c = 0; c < copies; c++)
		for (int a = 0; a < 3; a++)
			for (int k = 0; k < BIN_COUNT; k++) {
				sb.lo[c][a][k] = _mm_set1_ps(INFINITY);
				sb.hi[c][a][k] = _mm_set1_ps(-INFINITY);
				sb.count[c][a][k] = 0;
			}
	uint32_t i = begin;
	if (copies == 2)
		for (; i + 1 < end; i += 2) {
			bin_one(&sb, 0, _mm_loadu_ps(items[i].lo),
				_mm_loadu_ps(items[i].hi), cmin, scale, top);
			bin_one(&sb, 1, _mm_loadu_ps(items[i + 1].lo),
				_mm_loadu_ps(items[i + 1].hi), cmin, scale, top);
		}
	for (; i < end; i++)
		bin_one(&sb, 0, _mm_loadu_ps(items[i].lo), _mm_loadu_ps(items[i].hi),
			cmin, scale, top);
	for (int c = 0; c < copies; c++)
		for (int a = 0; a < 3; a++)
			for (int k = 0; k < BIN_COUNT; k++) {
				float l[4], h[4];
				_mm_storeu_ps(l, sb.lo[c][a][k]);
				_mm_storeu_ps(h, sb.hi[c][a][k]);
				fbox_grow(&bn->box[a][k], l, h);
				bn->count[a][k] += sb.count[c][a][k];
			}
}
#else
static void bin_items(struct bins *bn, const struct build_item *items,
		      uint32_t begin, uint32_t end)
{
	for (uint32_t i = begin; i < end; i++)
		for (int a = 0; a < 3; a++) {
			int k = bin_index(bn, items[i].lo[a] + items[i].hi[a], a);
			fbox_grow(&bn->box[a][k], items[i].lo, items[i].hi);
			bn->count[a][k]++;
		}
}
#endif

/* Leaf blocks needed for n items. */
static float blocks(uint32_t n)
{
	return (float)((n + BVH_BLOCK - 1) / BVH_BLOCK);
}

struct split {
	int axis, bin;		/* left: bins 0..bin */
	float cost;		/* A_l N_l + A_r N_r */
};

static struct split best_split(const struct bins *bn)
{
	struct split best = { 0, -1, INFINITY };
	for (int a = 0; a < 3; a++) {
		if (!(bn->scale[a] > 0))
			continue;
		float right_area[BIN_COUNT];
		uint32_t right_count[BIN_COUNT];
		struct fbox acc;
		fbox_empty(&acc);
		uint32_t n = 0;
		for (int k = BIN_COUNT - 1; k > 0; k--) {
			fbox_grow(&acc, bn->box[a][k].lo, bn->box[a][k].hi);
			n += bn->count[a][k];
			right_area[k] = fbox_area(&acc);
			right_count[k] = n;
		}
		fbox_empty(&acc);
		n = 0;
		for (int k = 0; k < BIN_COUNT - 1; k++) {
			fbox_grow(&acc, bn->box[a][k].lo, bn->box[a][k].hi);
			n += bn->count[a][k];
			if (n == 0 || right_count[k + 1] == 0)
				continue;
			float cost = fbox_area(&acc) * blocks(n) +
				     right_area[k + 1] * blocks(right_count[k + 1]);
			if (cost < best.cost)
				best = (struct split){ a, k, cost };
		}
	}
	return best;
}

static void bounds_of(const struct build_item *items, uint32_t begin,
		      uint32_t end, struct fbox *box, struct fbox *cent)
{
	fbox_empty(box);
	fbox_empty(cent);
	for (uint32_t i = begin; i < end; i++) {
		float c[3];
		for (int a = 0; a < 3; a++)
			c[a] = items[i].lo[a] + items[i].hi[a];
		fbox_grow(box, items[i].lo, items[i].hi);
		fbox_grow(cent, c, c);
	}
}

/* The bounds of one side of a partition: items and centroids. */
struct side_bounds {
#if defined(__SSE2__)
	__m128 lo, hi, clo, chi;
#else
	struct fbox box, cent;
#endif
};

static void side_init(struct side_bounds *b)
{
#if defined(__SSE2__)
	b->lo = b->clo = _mm_set1_ps(INFINITY);
	b->hi = b->chi = _mm_set1_ps(-INFINITY);
#else
	fbox_empty(&b->box);
	fbox_empty(&b->cent);
#endif
}

static inline void side_add(struct side_bounds *b, const struct build_item *it)
{
#if defined(__SSE2__)
	__m128 lo = _mm_loadu_ps(it->lo), hi = _mm_loadu_ps(it->hi);
	__m128 c = _mm_add_ps(lo, hi);
	b->lo = _mm_min_ps(b->lo, lo);
	b->hi = _mm_max_ps(b->hi, hi);
	b->clo = _mm_min_ps(b->clo, c);
	b->chi = _mm_max_ps(b->chi, c);
#else
	float c[3];
	for (int a = 0; a < 3; a++)
		c[a] = it->lo[a] + it->hi[a];
	fbox_grow(&b->box, it->lo, it->hi);
	fbox_grow(&b->cent, c, c);
#endif
}

static void side_get(const struct side_bounds *b, struct fbox out[2])
{
#if defined(__SSE2__)
	float v[4][4];
	_mm_storeu_ps(v[0], b->lo);
	_mm_storeu_ps(v[1], b->hi);
	_mm_storeu_ps(v[2], b->clo);
	_mm_storeu_ps(v[3], b->chi);
	for (int a = 0; a < 3; a++) {
		out[0].lo[a] = v[0][a], out[0].hi[a] = v[1][a];
		out[1].lo[a] = v[2][a], out[1].hi[a] = v[3][a];
	}
#else
	out[0] = b->box;
	out[1] = b->cent;
#endif
}

/* Partitions the task's items so that the left side is bins 0..s.bin,
 * bounding each side (items and centroids) on the way; returns where the
 * right side starts. */
static uint32_t partition(struct build_item *items, struct build_task *t,
			  const struct bins *bn, struct split s,
			  struct fbox side[2][2])
{
	struct side_bounds left, right;
	side_init(&left);
	side_init(&right);
	uint32_t i = t->begin, j = t->end;
	while (i < j) {
		float c = items[i].lo[s.axis] + items[i].hi[s.axis];
		if (bin_index(bn, c, s.axis) <= s.bin) {
			side_add(&left, &items[i]);
			i++;
		} else {
			struct build_item it = items[i];
			items[i] = items[--j];
			items[j] = it;
			side_add(&right, &it);
		}
	}
	side_get(&left, side[0]);
	side_get(&right, side[1]);
	return i;
}

/* Where to split the task's range, or its end when it becomes a leaf;
 * side[k] gets the bounds (items, centroids) of each side. */
static uint32_t choose_split(struct build_item *items, struct build_task *t,
			     struct fbox side[2][2])
{
	uint32_t n = t->end - t->begin, half = t->begin + n / 2;
	/* a split costs TRAVERSAL_COST at least: no binning needed to see
	 * that a leaf this cheap wins */
	if (n <= BVH_LEAF_MAX && INTERSECT_COST * blocks(n) <= TRAVERSAL_COST)
		return t->end;
	struct bins bn;
	struct split best = { 0, -1, INFINITY };
	if (t->depth < MAX_DEPTH) {
		bins_init(&bn, &t->cent);
		bin_items(&bn, items, t->begin, t->end);
		best = best_split(&bn);
	}
	if (n <= BVH_LEAF_MAX) {
		float area = fbox_area(&t->box);
		float split_cost = TRAVERSAL_COST +
			(area > 0 ? INTERSECT_COST * best.cost / area : 0);
		if (best.bin < 0 || INTERSECT_COST * blocks(n) <= split_cost)
			return t->end;
	}
	if (best.bin >= 0)
		return partition(items, t, &bn, best, side);
	bounds_of(items, t->begin, half, &side[0][0], &side[0][1]);
	bounds_of(items, half, t->end, &side[1][0], &side[1][1]);
	return half;
}

/* Whether no coordinate of box in lies outside box out: every node's box
 * holds its children's and its leaf items' (a NaN, which the bounds
 * ignore, is not outside). */
static bool fbox_holds(const struct fbox *out, const float *lo,
		       const float *hi)
{
	for (int a = 0; a < 3; a++)
		if (lo[a] < out->lo[a] || hi[a] > out->hi[a])
			return false;
	return true;
}

static bool leaf_holds_items(const struct fbox *box,
			     const struct build_item *items, uint32_t begin,
			     uint32_t end)
{
	for (uint32_t i = begin; i < end; i++)
		if (!fbox_holds(box, items[i].lo, items[i].hi))
			return false;
	return true;
}

static void set_box(struct bin_node *nd, const struct fbox *b)
{
	for (int a = 0; a < 3; a++)
		nd->lo[a] = b->lo[a], nd->hi[a] = b->hi[a];
}

/* One builder of (part of) the binary tree: where its nodes go, the next
 * free one, and the deepest leaf it made. */
struct builder {
	struct bin_node *nodes;
	struct build_item *items;
	size_t next;
	int depth;
};

/* Tasks put off for later (build_binary's subtrees). */
struct task_list {
	struct build_task *v;
	size_t n, cap;
};

/* Runs the tasks on stack[0, sp) and those they make, depth first: each
 * becomes a leaf or two new tasks whose nodes are the next two.  A task
 * of fewer than defer items (0: none) is not run but appended to out. */
static void run_tasks(struct builder *bd, struct build_task *stack, size_t sp,
		      uint32_t defer, struct task_list *out)
{
	while (sp > 0) {
		struct build_task t = stack[--sp];
		if (defer && t.end - t.begin < defer) {
			CS_GROW(out->v, out->cap, out->n + 1);
			out->v[out->n++] = t;
			continue;
		}
		struct bin_node *nd = &bd->nodes[t.node];
		set_box(nd, &t.box);
		if (t.depth > bd->depth)
			bd->depth = t.depth;
		struct fbox side[2][2];
		uint32_t mid = choose_split(bd->items, &t, side);
		if (mid == t.end || mid == t.begin) {
			assert(leaf_holds_items(&t.box, bd->items, t.begin, t.end));
			nd->first = t.begin;
			nd->count = t.end - t.begin;
			continue;
		}
		uint32_t next = (uint32_t)bd->next;
		nd->first = next;
		nd->count = 0;
		struct build_task l = { .node = next, .begin = t.begin,
					.end = mid, .depth = t.depth + 1 };
		struct build_task r = { .node = next + 1, .begin = mid,
					.end = t.end, .depth = t.depth + 1 };
		l.box = side[0][0], l.cent = side[0][1];
		r.box = side[1][0], r.cent = side[1][1];
		assert(fbox_holds(&t.box, l.box.lo, l.box.hi) &&
		       fbox_holds(&t.box, r.box.lo, r.box.hi));
		assert(sp + 2 <= 2 * STACK_SIZE);
		stack[sp++] = r;
		stack[sp++] = l;
		bd->next += 2;
	}
}

/* The subtrees parallel_build hands out: their tasks, and where each one's
 * nodes start (a subtree of n items has at most 2 n - 2 below its root). */
struct subtrees {
	struct bin_node *nodes;
	struct build_item *items;
	const struct build_task *tasks;
	const size_t *base;
	size_t *made;		/* nodes each made */
	int *depth;
};

static void subtree_job(void *ctx, size_t job, int worker)
{
	(void)worker;
	struct subtrees *st = ctx;
	struct build_task *stack = cs_malloc(sizeof *stack * 2 * STACK_SIZE);
	struct builder bd = { st->nodes, st->items, st->base[job], 0 };
	stack[0] = st->tasks[job];
	run_tasks(&bd, stack, 1, 0, NULL);
	st->made[job] = bd.next - st->base[job];
	st->depth[job] = bd.depth;
	cs_free(stack);
}

/* Threads for bvh_build (bvh_build_threads). */
static int build_threads = 1;

void bvh_build_threads(int threads)
{
	build_threads = threads > 1 ? threads : 1;
}

/* A subtree is handed to a thread when it has fewer items than the
 * whole over SUBTREES_PER_THREAD times the threads (enough subtrees that
 * uneven ones even out), and not fewer than SUBTREE_MIN. */
#define SUBTREES_PER_THREAD 8
#define SUBTREE_MIN 4096u

/* The binary tree over items[0, n) into *nodes (2 n of them, grown when
 * the subtrees' room needs more); returns its node count.  The top of the
 * tree is built first, then its subtrees side by side, each in nodes of
 * its own; a task's split depends on its items alone, so the tree is the
 * one a single thread builds, whatever the threads (only the nodes'
 * numbers differ, which the flattening does not keep). */
static size_t build_binary(struct bin_node **nodes, struct build_item *items,
			   uint32_t n, int *depth)
{
	struct build_task *stack = cs_malloc(sizeof *stack * 2 * STACK_SIZE);
	struct build_task root = { .node = 0, .begin = 0, .end = n };
	bounds_of(items, 0, n, &root.box, &root.cent);
	stack[0] = root;
	struct builder bd = { *nodes, items, 1, 0 };
	uint32_t defer = n / ((uint32_t)build_threads * SUBTREES_PER_THREAD);
	if (build_threads == 1 || defer < SUBTREE_MIN) {
		run_tasks(&bd, stack, 1, 0, NULL);
		cs_free(stack);
		*depth = bd.depth;
		return bd.next;
	}
	struct task_list subs = { NULL, 0, 0 };
	run_tasks(&bd, stack, 1, defer, &subs);
	cs_free(stack);
	const struct build_task *sub = subs.v;
	size_t nsub = subs.n;
	size_t *base = cs_malloc(sizeof *base * (nsub + 1));
	size_t *made = cs_malloc(sizeof *made * (nsub + 1));
	int *depths = cs_malloc(sizeof *depths * (nsub + 1));
	size_t room = bd.next;
	for (size_t i = 0; i < nsub; i++) {
		base[i] = room;
		room += 2 * (size_t)(sub[i].end - sub[i].begin);
	}
	if (room > 2 * (size_t)n)
		*nodes = cs_realloc(*nodes, sizeof **nodes * room);
	struct subtrees st = { *nodes, items, sub, base, made, depths };
	struct parallel par = { .threads = build_threads };
	parallel_for(&par, nsub, subtree_job, &st);
	size_t total = bd.next;
	*depth = bd.depth;
	for (size_t i = 0; i < nsub; i++) {
		total += made[i];
		if (depths[i] > *depth)
			*depth = depths[i];
	}
	cs_free(base);
	cs_free(made);
	cs_free(depths);
	cs_free(subs.v);
	return total;
}

/* ------------------------------------------------------ flattening */

/* What the flattening reads: the binary tree and the items in leaf order,
 * with where their triangles and ids came from. */
struct flat_src {
	const struct bin_node *nodes;
	const struct build_item *items;
	const struct bvh_tri *tris;
	size_t ntris;
	const uint32_t *box_ids;
	const struct bvh_sphere *spheres;	/* by box, or NULL */
};

static void clear_slot(struct bvh_node *w, int k)
{
	for (int a = 0; a < 3; a++) {
		w->lo[a][k] = INFINITY;
		w->hi[a][k] = -INFINITY;
	}
	w->child[k] = 0;
	w->count[k] = 0;
}

static float bin_area(const struct bin_node *b)
{
	struct fbox f;
	memcpy(f.lo, b->lo, sizeof f.lo);
	memcpy(f.hi, b->hi, sizeof f.hi);
	return fbox_area(&f);
}

/* Up to BVH_WIDTH descendants of inner node b: its children, then the
 * largest inner one opened again while there is room. */
static int gather(const struct bin_node *nodes, const struct bin_node *b,
		  struct bin_node *out)
{
	int n = 2;
	out[0] = nodes[b->first];
	out[1] = nodes[b->first + 1];
	while (n < BVH_WIDTH) {
		int best = -1;
		float best_area = -1;
		for (int k = 0; k < n; k++)
			if (out[k].count == 0 && bin_area(&out[k]) > best_area)
				best = k, best_area = bin_area(&out[k]);
		if (best < 0)
			break;
		struct bin_node open = out[best];
		out[best] = nodes[open.first];
		out[n++] = nodes[open.first + 1];
	}
	return n;
}

static void set_sphere(struct bvh_sphere_block *sb, uint32_t k,
		       const struct bvh_sphere *sp)
{
	assert(sp->radius >= 0);
	sb->c[0][k] = sp->centre.x;
	sb->c[1][k] = sp->centre.y;
	sb->c[2][k] = sp->centre.z;
	sb->radius[k] = sp->radius;
}

/* The items of binary leaf l into new consecutive blocks, packed;
 * returns the first one's index and sets *mixed when some item is not a
 * plain triangle that casts shadows. */
static uint32_t make_blocks(struct bvh *b, const struct flat_src *src,
			    const struct bin_node *l, bool *mixed)
{
	*mixed = false;
	uint32_t first = (uint32_t)b->nblocks;
	uint32_t nblk = (l->count + BVH_BLOCK - 1) / BVH_BLOCK;
	for (uint32_t j = 0; j < nblk; j++) {
		struct bvh_sphere_block *sb = b->spheres ?
			&b->spheres[b->nblocks] : NULL;
		struct bvh_block *blk = &b->blocks[b->nblocks++];
		memset(blk, 0, sizeof *blk);
		if (sb)
			memset(sb, 0, sizeof *sb);
		for (uint32_t k = 0; k < BVH_BLOCK; k++) {
			uint32_t at = j * BVH_BLOCK + k;
			blk->id[k] = BVH_EMPTY;
			if (at >= l->count)
				continue;
			const struct build_item *it = &src->items[l->first + at];
			uint32_t i = it->src;
			if (i >= src->ntris) {	/* its box, for the leaf's test */
				blk->id[k] = src->box_ids[i - src->ntris];
				for (int a = 0; a < 3; a++) {
					blk->v[0][a][k] = it->lo[a];
					blk->v[1][a][k] = it->hi[a];
				}
				if (sb)
					set_sphere(sb, k, &src->spheres[i - src->ntris]);
				*mixed = true;
				continue;
			}
			const struct bvh_tri *t = &src->tris[i];
			*mixed |= (t->id & (BVH_ITEM_OTHER | BVH_NO_SHADOW)) != 0;
			const float *c[3] = { t->v0, t->v1, t->v2 };
			for (int v = 0; v < 3; v++)
				for (int a = 0; a < 3; a++)
					blk->v[v][a][k] = c[v][a];
			blk->id[k] = t->id;
		}
	}
	return first;
}

static void set_slot(struct bvh_node *w, int k, const struct bin_node *l)
{
	for (int a = 0; a < 3; a++) {
		w->lo[a][k] = l->lo[a];
		w->hi[a][k] = l->hi[a];
	}
	w->count[k] = l->count;
}

/* Flattens inner binary node nb into wide node at; returns the next free
 * wide index. */
static size_t flatten(struct bvh *b, const struct flat_src *src,
		      const struct bin_node *nb, size_t at, size_t next)
{
	struct bin_node kids[BVH_WIDTH];
	int n = gather(src->nodes, nb, kids);
	struct bvh_node *w = &b->nodes[at];
	for (int k = n; k < BVH_WIDTH; k++)
		clear_slot(w, k);
	for (int k = 0; k < n; k++) {
		set_slot(w, k, &kids[k]);
		if (kids[k].count > 0) {
			bool mixed;
			w->child[k] = make_blocks(b, src, &kids[k], &mixed);
			w->count[k] |= mixed ? BVH_LEAF_MIXED : 0;
		} else {
			w->child[k] = (uint32_t)next++;
		}
	}
	for (int k = 0; k < n; k++)
		if (kids[k].count == 0)
			next = flatten(b, src, &kids[k], w->child[k], next);
	return next;
}

/* n elements of size bytes aligned to a cache line; *alloc to free. */
static void *alloc_aligned(size_t n, size_t size, void **alloc)
{
	*alloc = cs_malloc(n * size + 64);
	cs_advise_huge(*alloc, n * size + 64);
	uintptr_t p = ((uintptr_t)*alloc + 63) & ~(uintptr_t)63;
	return (void *)p;
}

static void flatten_tree(struct bvh *b, const struct flat_src *src,
			 size_t nbin)
{
	/* at most one wide node per inner binary node, and as many blocks
	 * per leaf as BVH_LEAF_MAX items fill */
	size_t leaf_blocks = (BVH_LEAF_MAX + BVH_BLOCK - 1) / BVH_BLOCK;
	b->nodes = alloc_aligned(nbin / 2 + 1, sizeof *b->nodes, &b->nodes_alloc);
	size_t nblk = (nbin / 2 + 1) * leaf_blocks;
	if (nblk > b->nitems + 1)
		nblk = b->nitems + 1;	/* a block holds one item at least */
	b->blocks = alloc_aligned(nblk, sizeof *b->blocks, &b->blocks_alloc);
	if (src->spheres)
		b->spheres = alloc_aligned(nblk, sizeof *b->spheres,
					   &b->spheres_alloc);
	b->nnodes = 1;
	for (int k = 0; k < BVH_WIDTH; k++)
		clear_slot(&b->nodes[0], k);
	if (nbin == 0)
		return;		/* no items: an empty root */
	if (src->nodes[0].count == 0) {
		b->nnodes = flatten(b, src, &src->nodes[0], 0, 1);
		return;
	}
	bool mixed;
	set_slot(&b->nodes[0], 0, &src->nodes[0]);
	b->nodes[0].child[0] = make_blocks(b, src, &src->nodes[0], &mixed);
	b->nodes[0].count[0] |= mixed ? BVH_LEAF_MIXED : 0;
}

struct bvh *bvh_build(const struct bvh_tri *tris, size_t ntris,
		      const struct aabb *boxes, const uint32_t *box_ids,
		      size_t nboxes)
{
	return bvh_build_spheres(tris, ntris, boxes, box_ids, NULL, nboxes);
}

/* Whether some box is a sphere. */
static bool any_sphere(const struct bvh_sphere *spheres, size_t n)
{
	for (size_t i = 0; spheres && i < n; i++)
		if (spheres[i].radius > 0)
			return true;
	return false;
}

struct bvh *bvh_build_spheres(const struct bvh_tri *tris, size_t ntris,
			      const struct aabb *boxes, const uint32_t *box_ids,
			      const struct bvh_sphere *spheres, size_t nboxes)
{
	struct bvh *b = cs_calloc(1, sizeof *b);
	size_t n = ntris + nboxes;
	b->nitems = n;
	struct build_item *items = cs_malloc(sizeof *items * (n ? n : 1));
	cs_advise_huge(items, sizeof *items * n);
	for (size_t i = 0; i < ntris; i++)
		item_from_tri(&items[i], &tris[i], (uint32_t)i);
	for (size_t i = 0; i < nboxes; i++)
		item_from_box(&items[ntris + i], &boxes[i], (uint32_t)(ntris + i));
	struct bin_node *nodes = cs_malloc(sizeof *nodes * 2 * (n ? n : 1));
	cs_advise_huge(nodes, sizeof *nodes * 2 * n);
	if (n > 0)
		b->nbinary = build_binary(&nodes, items, (uint32_t)n, &b->depth);
	struct flat_src src = { nodes, items, tris, ntris, box_ids,
				any_sphere(spheres, nboxes) ? spheres : NULL };
	flatten_tree(b, &src, b->nbinary);
	cs_free(nodes);
	cs_free(items);
	return b;
}

void bvh_free(struct bvh *b)
{
	if (!b)
		return;
	cs_free(b->nodes_alloc);
	cs_free(b->blocks_alloc);
	cs_free(b->spheres_alloc);
	cs_free(b);
}

size_t bvh_bytes(const struct bvh *b)
{
	return b->nnodes * sizeof *b->nodes + b->nblocks * sizeof *b->blocks +
	       (b->spheres ? b->nblocks * sizeof *b->spheres : 0);
}

void bvh_item(const struct bvh *b, uint32_t item, struct bvh_tri *out)
{
	const struct bvh_block *blk = &b->blocks[item / BVH_BLOCK];
	uint32_t k = item % BVH_BLOCK;
	float *c[3] = { out->v0, out->v1, out->v2 };
	for (int j = 0; j < 3; j++)
		for (int a = 0; a < 3; a++)
			c[j][a] = blk->v[j][a][k];
	out->id = blk->id[k];
}

void bvh_tri_corners(const struct bvh_tri *t, struct vec3 v[3])
{
	const float *c[3] = { t->v0, t->v1, t->v2 };
	for (int k = 0; k < 3; k++)
		v[k] = v3((cs_real)c[k][0], (cs_real)c[k][1], (cs_real)c[k][2]);
}
