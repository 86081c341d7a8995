/*
 * beams_store.c: the eye pass's side of volumetric caustics (beams.h): a
 * BVH over the beams' bounds per medium chart, and the beam x beam 1D
 * estimator (Jarosz et al. 2011) along a camera ray.  A beam's tube is a
 * gaussian across it, of covariance LP_SIGMA_PER_SPACING^2 sum a a^T
 * over its half-axes a (interpolated along it), truncated at SPLAT_CUTOFF
 * standard deviations; a camera ray at angle theta to the beam crosses
 * it along a line at distance d from its axis, and integrating the
 * gaussian along that line leaves the 1D gaussian of variance n^T C n
 * (n the unit common normal of beam and ray) at d, over sin theta.
 * Under mpirun the beams travel between ranks as bytes (bm_list_write).
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <string.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "base/table.h"
#include "render/beams.h"
#include "render/caustics_pass.h"
#include "render/splat.h"
#include "render/wavefront.h"

/* Beams per BVH leaf at most. */
#define LEAF_SIZE 4
/* Traversal stack: a midpoint split halves its centres' extent, so a
 * path is at most some 150 float halvings plus log2 n fallbacks deep. */
#define STACK_SIZE 512
/* A camera ray closer to parallel with a beam than this sine runs along
 * it, where the 1D estimator's 1 / sin theta fails; it is left out. */
#define MIN_SINE 1e-2
/* The mass of a 1D gaussian within SPLAT_CUTOFF = 3 sigma: erf(3/sqrt 2) */
#define CUTOFF_MASS 0.99730020393674

struct node {
	float lo[3], hi[3];
	uint32_t first, count;	/* count 0: children first and first + 1 */
};

struct chart_tree {
	const struct sc_interior *chart;
	uint32_t root;
};

struct bm_store {
	struct bm_beam *v;
	size_t n;
	struct node *nodes;
	size_t nnodes, cap_nodes;
	struct chart_tree *charts;
	size_t ncharts;
	struct aabb *box;	/* per beam, while building */
};

/* --------------------------------------------------------------- build */

static struct vec3 get(const float a[3])
{
	return v3((cs_real)a[0], (cs_real)a[1], (cs_real)a[2]);
}

static double axes_sigma(const float ax[3][3])
{
	double s2 = 0;
	for (int i = 0; i < 3; i++)
		s2 += v3_dot(get(ax[i]), get(ax[i]));
	return LP_SIGMA_PER_SPACING * sqrt(s2);
}

static struct aabb beam_box(const struct bm_beam *b)
{
	struct vec3 p0 = get(b->org);
	struct vec3 p1 = v3_madd(p0, get(b->dir), (cs_real)b->len);
	double r0 = SPLAT_CUTOFF * fmax(axes_sigma(b->axis0), (double)b->min_sigma[0]);
	double r1 = SPLAT_CUTOFF * fmax(axes_sigma(b->axis1), (double)b->min_sigma[1]);
	return aabb_union(aabb_around(p0, r0), aabb_around(p1, r1));
}

static struct vec3 centre(const struct aabb *a)
{
	return v3_scale(v3_add(a->lo, a->hi), 0.5);
}

static void swap_beams(struct bm_store *s, size_t i, size_t j)
{
	struct bm_beam t = s->v[i];
	struct aabb a = s->box[i];
	s->v[i] = s->v[j];
	s->v[j] = t;
	s->box[i] = s->box[j];
	s->box[j] = a;
}

static uint32_t new_node(struct bm_store *s)
{
	CS_GROW(s->nodes, s->cap_nodes, s->nnodes + 1);
	memset(&s->nodes[s->nnodes], 0, sizeof *s->nodes);
	return (uint32_t)s->nnodes++;
}

/* Splits [a, b) at the middle of its centres' bounds on their widest
 * axis (half the beams each way when that leaves one side empty). */
static size_t split(struct bm_store *s, size_t a, size_t b)
{
	struct aabb c = aabb_empty();
	for (size_t i = a; i < b; i++)
		c = aabb_add_point(c, centre(&s->box[i]));
	struct vec3 ext = v3_sub(c.hi, c.lo);
	int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
	double mid = 0.5 * (v3_get(c.lo, axis) + v3_get(c.hi, axis));
	size_t m = a;
	for (size_t i = a; i < b; i++)
		if (v3_get(centre(&s->box[i]), axis) < mid)
			swap_beams(s, i, m++);
	return m == a || m == b ? a + (b - a) / 2 : m;
}

static void build_node(struct bm_store *s, uint32_t at, size_t a, size_t b)
{
	struct aabb box = aabb_empty();
	for (size_t i = a; i < b; i++)
		box = aabb_union(box, s->box[i]);
	for (int k = 0; k < 3; k++) {
		s->nodes[at].lo[k] = (float)v3_get(box.lo, k);
		s->nodes[at].hi[k] = (float)v3_get(box.hi, k);
	}
	if (b - a <= LEAF_SIZE) {
		s->nodes[at].first = (uint32_t)a;
		s->nodes[at].count = (uint32_t)(b - a);
		return;
	}
	size_t m = split(s, a, b);
	uint32_t l = new_node(s);
	new_node(s);
	s->nodes[at].first = l;
	s->nodes[at].count = 0;
	build_node(s, l, a, m);
	build_node(s, l + 1, m, b);
}

struct bm_store *bm_store_build(struct bm_list *l, double power_scale)
{
	if (!l->n) {
		bm_list_fini(l);
		return NULL;
	}
	struct bm_store *s = cs_calloc(1, sizeof *s);
	/* the charts in the order first met, each's beams in their order */
	size_t cap = 0;
	for (size_t i = 0; i < l->n; i++) {
		size_t c = 0;
		while (c < s->ncharts && s->charts[c].chart != l->v[i].chart)
			c++;
		if (c == s->ncharts) {
			CS_GROW(s->charts, cap, c + 1);
			s->charts[s->ncharts++] = (struct chart_tree){
				l->v[i].chart, 0 };
		}
	}
	s->v = cs_malloc(l->n * sizeof *s->v);
	s->box = cs_malloc(l->n * sizeof *s->box);
	size_t *from = cs_calloc(s->ncharts + 1, sizeof *from);
	for (size_t c = 0; c < s->ncharts; c++) {
		from[c] = s->n;
		for (size_t i = 0; i < l->n; i++)
			if (l->v[i].chart == s->charts[c].chart) {
				s->box[s->n] = beam_box(&l->v[i]);
				s->v[s->n] = l->v[i];
				for (int k = 0; k < 3; k++)
					s->v[s->n].power[k] *= (float)power_scale;
				s->n++;
			}
	}
	from[s->ncharts] = s->n;
	for (size_t c = 0; c < s->ncharts; c++) {
		s->charts[c].root = new_node(s);
		build_node(s, s->charts[c].root, from[c], from[c + 1]);
	}
	cs_free(from);
	cs_free(s->box);
	s->box = NULL;
	bm_list_fini(l);
	return s;
}

void bm_store_free(struct bm_store *s)
{
	if (!s)
		return;
	cs_free(s->v);
	cs_free(s->nodes);
	cs_free(s->charts);
	cs_free(s);
}

size_t bm_store_count(const struct bm_store *s)
{
	return s ? s->n : 0;
}

size_t bm_store_bytes(const struct bm_store *s)
{
	if (!s)
		return 0;
	return sizeof *s + s->n * sizeof *s->v + s->nnodes * sizeof *s->nodes +
	       s->ncharts * sizeof *s->charts;
}

const struct bm_store *bm_store_of(const struct caustic_maps *m)
{
	return m ? m->beams : NULL;
}

/* -------------------------------------------------------------- gather */

struct query {
	struct vec3 org, dir, inv;
	cs_real depth;
	bm_visit_fn *fn;
	void *ctx;
};

static bool slab(const struct query *q, const struct node *n)
{
	double t0 = 0, t1 = q->depth;
	for (int k = 0; k < 3; k++) {
		double o = v3_get(q->org, k), inv = v3_get(q->inv, k);
		double a = ((double)n->lo[k] - o) * inv;
		double b = ((double)n->hi[k] - o) * inv;
		if (a > b) {
			double t = a; a = b; b = t;
		}
		t0 = a > t0 ? a : t0;	/* NaN (0 * inf) keeps t0 */
		t1 = b < t1 ? b : t1;
		if (t0 > t1)
			return false;
	}
	return true;
}

/* The 1D kernel's variance across the ray at fraction f along b, for
 * unit common normal n. */
static double kernel_variance(const struct bm_beam *b, double f, struct vec3 n)
{
	const double k2 = LP_SIGMA_PER_SPACING * LP_SIGMA_PER_SPACING;
	double var = 0;
	for (int i = 0; i < 3; i++) {
		struct vec3 a = v3_add(v3_scale(get(b->axis0[i]), 1 - f),
				       v3_scale(get(b->axis1[i]), f));
		double an = v3_dot(a, n);
		var += k2 * an * an;
	}
	double lo = (1 - f) * (double)b->min_sigma[0] +
		    f * (double)b->min_sigma[1];
	return fmax(var, lo * lo);
}

static void visit_beam(const struct query *q, const struct bm_beam *b)
{
	struct vec3 bd = get(b->dir), r = v3_sub(q->org, get(b->org));
	struct vec3 c = v3_cross(bd, q->dir);
	double sine = v3_length(c);
	if (!(sine > MIN_SINE))
		return;
	double cb = v3_dot(bd, q->dir), d = v3_dot(bd, r), e = v3_dot(q->dir, r);
	double s = (d - cb * e) / (sine * sine);	/* along the beam */
	double t = s * cb - e;				/* along the ray */
	if (!(s >= 0 && s <= (double)b->len && t >= 0 && t <= q->depth))
		return;
	struct vec3 n = v3_scale(c, 1 / sine);
	double dist = v3_dot(r, n);
	double var = kernel_variance(b, b->len > 0 ? s / (double)b->len : 0, n);
	double q2 = dist * dist / var;
	if (!(q2 <= SPLAT_CUTOFF * SPLAT_CUTOFF))
		return;
	double kernel = exp(-0.5 * q2) /
			(sqrt(2 * CS_PI * var) * sine * CUTOFF_MASS);
	struct bm_crossing x = { t, bd, { 0, 0, 0 } };
	for (int k = 0; k < 3; k++)
		x.flux[k] = (double)b->power[k] * exp(-(double)b->decay[k] * s) *
			    kernel;
	q->fn(q->ctx, &x);
}

void bm_gather(const struct bm_store *s, const struct sc_interior *chart,
	       struct vec3 org, struct vec3 dir, cs_real depth,
	       bm_visit_fn *fn, void *ctx)
{
	if (!s)
		return;
	size_t c = 0;
	while (c < s->ncharts && s->charts[c].chart != chart)
		c++;
	if (c == s->ncharts)
		return;
	struct query q = { org, dir, v3(1 / dir.x, 1 / dir.y, 1 / dir.z),
			   depth, fn, ctx };
	uint32_t stack[STACK_SIZE];
	int n = 0;
	stack[n++] = s->charts[c].root;
	while (n) {
		const struct node *nd = &s->nodes[stack[--n]];
		if (!slab(&q, nd))
			continue;
		if (nd->count) {
			for (uint32_t i = 0; i < nd->count; i++)
				visit_beam(&q, &s->v[nd->first + i]);
			continue;
		}
		assert(n + 2 <= STACK_SIZE);
		stack[n++] = nd->first + 1;
		stack[n++] = nd->first;
	}
}

/* ------------------------------------------------------ beams as bytes */

struct bm_names {
	const struct sc_interior **v;	/* number i + 1: v[i]; 0: none */
	size_t n, cap;
	struct table index;	/* hash_mix64 of the address -> i */
};

static uint64_t address_hash(const struct sc_interior *in)
{
	return hash_mix64((uint64_t)(uintptr_t)in);
}

static void name_object(struct bm_names *nm, const struct sc_object *o)
{
	if (o->interior &&
	    table_insert(&nm->index, address_hash(o->interior), NULL, NULL,
			 (uint32_t)nm->n) == TABLE_NONE) {
		CS_GROW(nm->v, nm->cap, nm->n + 1);
		nm->v[nm->n++] = o->interior;
	}
	if (o->kind >= OBJ_UNION)
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			name_object(nm, o->u.csg.children[i]);
	if (o->clip)
		name_object(nm, o->clip);
}

struct bm_names *bm_names_new(const struct sc_scene *s)
{
	struct bm_names *nm = cs_calloc(1, sizeof *nm);
	table_init(&nm->index);
	for (size_t i = 0; i < s->nobjects; i++)
		name_object(nm, s->objects[i]);
	return nm;
}

void bm_names_free(struct bm_names *nm)
{
	if (!nm)
		return;
	cs_free(nm->v);
	table_fini(&nm->index);
	cs_free(nm);
}

/* A beam as bytes: its medium's number, then the beam with no pointer. */
struct beam_bytes {
	uint64_t medium;
	struct bm_beam b;
};

size_t bm_list_bytes(const struct bm_list *l)
{
	return l->n * sizeof(struct beam_bytes);
}

void bm_list_write(const struct bm_list *l, const struct bm_names *nm,
		   void *out)
{
	char *at = out;
	for (size_t i = 0; i < l->n; i++) {
		struct beam_bytes x = { 0, l->v[i] };
		x.b.chart = NULL;
		if (l->v[i].chart) {
			uint32_t k = table_find(&nm->index,
						address_hash(l->v[i].chart),
						NULL, NULL);
			assert(k != TABLE_NONE);	/* every medium is named */
			x.medium = (uint64_t)k + 1;
		}
		memcpy(at, &x, sizeof x);
		at += sizeof x;
	}
}

const void *bm_list_read(struct bm_list *l, const struct bm_names *nm,
			 const void *in, size_t n)
{
	const char *at = in;
	CS_GROW(l->v, l->cap, l->n + n);
	for (size_t i = 0; i < n; i++) {
		struct beam_bytes x;
		memcpy(&x, at, sizeof x);
		at += sizeof x;
		assert(x.medium <= nm->n);
		x.b.chart = x.medium ? nm->v[x.medium - 1] : NULL;
		l->v[l->n++] = x.b;
	}
	return at;
}
