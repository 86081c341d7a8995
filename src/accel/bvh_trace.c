/*
 * bvh_trace.c: rays through the BVH built by bvh.c.
 *
 * Closest hit visits a node's children nearest first and skips stacked
 * ones beyond the closest hit so far; any hit stops at the first.  Boxes
 * are tested in float, conservatively: the float origin is rounded away
 * from each slab plane and the far planes' distances use the reciprocal
 * scaled by ROBUST_SCALE, rounded away from zero (Ize, Robust BVH Ray
 * Traversal, JCGT 2013: the near distance errs up by (1 + u)^3 at most,
 * the far one down by (1 - u)^2, so 1 + 5u would do; ROBUST_SCALE is 1 + 8u,
 * u = 2^-24), so no box culls a hit of the exact test.  The
 * triangles of a leaf are tested exactly, in double, all lanes at once
 * (Woop, Benthin and Wald's watertight test, the same operations as
 * bvh_tri_intersect, so the same results to the bit).
 *
 * The box and triangle tests exist twice: with SSE2 (any x86-64), and
 * with AVX2 where the processor has it (eight boxes or four triangles per
 * instruction), chosen once at run time.  The traversal itself is written
 * once and instantiated for each.
 */
#include "cscene.h"

#include <assert.h>
#include <float.h>
#include <math.h>
#include <string.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define HAVE_AVX2_PATH 1
#else
#define HAVE_AVX2_PATH 0
#endif

#include "accel/bvh.h"

#define ROBUST_SCALE (1.0f + 4 * FLT_EPSILON)
/* The wide tree is no deeper than the binary one (MAX_DEPTH + 32 levels
 * at most, see bvh.c) and each level pushes at most BVH_WIDTH - 1. */
#define STACK_SIZE ((BVH_WIDTH - 1) * 96)

/* ------------------------------------------------------------- rays */

/* f moved by one float towards +inf (step +1) or -inf (step -1) when
 * move is set.  Integer arithmetic on the bits, without branches: the
 * signs of the rays' coordinates are random, and a branch on them would
 * mispredict half the time.  (f is never -0 moving up or +0 moving down:
 * those round from values of the other sign.) */
static float nudge(float f, bool move, int step)
{
	uint32_t u;
	memcpy(&u, &f, sizeof u);
	/* a negative f moves the other way: step negated by its sign mask */
	uint32_t sign = (uint32_t)-(int32_t)(u >> 31);
	uint32_t away = ((uint32_t)step ^ sign) - sign;
	u += away & (uint32_t)-(int32_t)move;
	memcpy(&f, &u, sizeof f);
	return f;
}

/* x rounded to a float not above it, and not below it. */
static float down(double x)
{
	float f = (float)x;
	return nudge(f, (double)f > x, -1);
}

static float up(double x)
{
	float f = (float)x;
	return nudge(f, (double)f < x, 1);
}

void bvh_ray_set_tmax(struct bvh_ray *r, cs_real tmax)
{
	r->tmax = tmax;
	r->ftmax = up(tmax);
}

/* Byte offset in a node of row a of the lo (hi false) or hi planes. */
static uint32_t row_offset(int a, bool hi)
{
	size_t row = hi ? offsetof(struct bvh_node, hi) :
		offsetof(struct bvh_node, lo);
	return (uint32_t)(row + sizeof(float[BVH_WIDTH]) * (size_t)a);
}

#if !defined(__SSE2__)	/* the scalar ray set-up; init_axes below does it in lanes */
/* x rounded to a float not nearer zero. */
static float away(double x)
{
	float f = (float)x;
	uint32_t u;
	memcpy(&u, &f, sizeof u);
	u += fabs((double)f) < fabs(x);
	memcpy(&f, &u, sizeof f);
	return f;
}

/* a when c, else b, without a branch. */
static float pick(bool c, float a, float b)
{
	uint32_t ua, ub, m = (uint32_t)-(int32_t)c;
	memcpy(&ua, &a, sizeof ua);
	memcpy(&ub, &b, sizeof ub);
	ua = (ua & m) | (ub & ~m);
	memcpy(&a, &ua, sizeof a);
	return a;
}

/* The box part of the ray for axis a: reciprocal, rounded origins and
 * rows.  Written without branches (the signs are random). */
static inline __attribute__((always_inline)) void
init_axis(struct bvh_ray *r, int a, cs_real o, cs_real d, cs_real *inv)
{
	/* a zero component gets a huge finite reciprocal, which keeps NaN
	 * (0 * inf) out of the slab distances */
	cs_real da = fabs(d) < 1e-30 ? copysign(1e-30, d) : d;
	*inv = 1 / da;
	r->rcp[a] = (float)*inv;
	r->rcp_far[a] = away(*inv * (cs_real)ROBUST_SCALE);
	/* lo planes pair with the high origin, hi planes with the low one:
	 * each distance errs long (the sign is taken from da so as not to
	 * wait for the division) */
	float f = (float)o;
	float lo = nudge(f, (double)f > o, -1), hi = nudge(f, (double)f < o, 1);
	bool neg = signbit(da) != 0;
	r->near_org[a] = pick(neg, lo, hi);
	r->far_org[a] = pick(neg, hi, lo);
	r->near_off[a] = row_offset(a, neg);
	r->far_off[a] = row_offset(a, !neg);
}
#endif

#if defined(__SSE2__)
/* nudge on four lanes, moving those whose mask is set. */
static inline __m128 nudge4(__m128 f, __m128 move, int step)
{
	__m128i u = _mm_castps_si128(f);
	__m128i sign = _mm_srai_epi32(u, 31);
	__m128i away = _mm_sub_epi32(_mm_xor_si128(_mm_set1_epi32(step), sign),
				     sign);
	return _mm_castsi128_ps(_mm_add_epi32(u, _mm_and_si128(away,
						_mm_castps_si128(move))));
}

/* Doubles xy and z (its low lane) as four floats x, y, z, 0. */
static inline __m128 floats4(__m128d xy, __m128d z)
{
	return _mm_movelh_ps(_mm_cvtpd_ps(xy), _mm_cvtpd_ps(z));
}

/* The 64-bit masks of lanes x, y and z as four 32-bit ones. */
static inline __m128 masks4(__m128d xy, __m128d z)
{
	return _mm_shuffle_ps(_mm_castpd_ps(xy), _mm_castpd_ps(z),
			      _MM_SHUFFLE(2, 0, 2, 0));
}

/* init_axis for the three axes at once, the same operations lane by lane
 * (so the same bits); inv gets the reciprocals. */
static inline void init_axes(struct bvh_ray *r, struct vec3 o, struct vec3 d,
			     double inv[4])
{
	const __m128d sign = _mm_set1_pd(-0.0), tiny = _mm_set1_pd(1e-30);
	const __m128d one = _mm_set1_pd(1);
	/* from the scalars (a wide load of what was stored narrow would
	 * wait for the stores) */
	__m128d dv[2] = { _mm_set_pd(d.y, d.x), _mm_set_sd(d.z) };
	__m128d ov[2] = { _mm_set_pd(o.y, o.x), _mm_set_sd(o.z) };
	__m128d iv[2], far[2], ob[2][2], fb[2];
	for (int i = 0; i < 2; i++) {
		__m128d small = _mm_cmplt_pd(_mm_andnot_pd(sign, dv[i]), tiny);
		__m128d clamped = _mm_or_pd(_mm_and_pd(sign, dv[i]), tiny);
		__m128d da = _mm_or_pd(_mm_and_pd(small, clamped),
				       _mm_andnot_pd(small, dv[i]));
		iv[i] = _mm_div_pd(one, da);
		far[i] = _mm_mul_pd(iv[i], _mm_set1_pd((cs_real)ROBUST_SCALE));
	}
	_mm_storeu_pd(inv, iv[0]);
	_mm_storeu_pd(inv + 2, iv[1]);
	_mm_storeu_ps(r->rcp, floats4(iv[0], iv[1]));
	/* away: one float further from zero where rounding came nearer */
	__m128 ff = floats4(far[0], far[1]);
	for (int i = 0; i < 2; i++)
		fb[i] = _mm_cmplt_pd(_mm_andnot_pd(sign, _mm_cvtps_pd(
			i ? _mm_movehl_ps(ff, ff) : ff)), _mm_andnot_pd(sign, far[i]));
	_mm_storeu_ps(r->rcp_far, _mm_castsi128_ps(_mm_sub_epi32(
		_mm_castps_si128(ff), _mm_castps_si128(masks4(fb[0], fb[1])))));
	/* the origin rounded down (lo) and up (hi) */
	__m128 f = floats4(ov[0], ov[1]);
	for (int i = 0; i < 2; i++) {
		__m128d back = _mm_cvtps_pd(i ? _mm_movehl_ps(f, f) : f);
		ob[0][i] = _mm_cmpgt_pd(back, ov[i]);
		ob[1][i] = _mm_cmplt_pd(back, ov[i]);
	}
	__m128 lo = nudge4(f, masks4(ob[0][0], ob[0][1]), -1);
	__m128 hi = nudge4(f, masks4(ob[1][0], ob[1][1]), 1);
	/* the sign of d is da's: the high halves' sign bits */
	__m128 neg = _mm_castsi128_ps(_mm_srai_epi32(_mm_castps_si128(
		_mm_shuffle_ps(_mm_castpd_ps(dv[0]), _mm_castpd_ps(dv[1]),
			       _MM_SHUFFLE(3, 1, 3, 1))), 31));
	_mm_storeu_ps(r->near_org, _mm_or_ps(_mm_and_ps(neg, lo),
					     _mm_andnot_ps(neg, hi)));
	_mm_storeu_ps(r->far_org, _mm_or_ps(_mm_and_ps(neg, hi),
					    _mm_andnot_ps(neg, lo)));
	int negs = _mm_movemask_ps(neg);
	for (int a = 0; a < 3; a++) {
		r->near_off[a] = row_offset(a, negs >> a & 1);
		r->far_off[a] = row_offset(a, !(negs >> a & 1));
	}
}
#else
static inline void init_axes(struct bvh_ray *r, struct vec3 o, struct vec3 d,
			     double inv[4])
{
	init_axis(r, 0, o.x, d.x, &inv[0]);
	init_axis(r, 1, o.y, d.y, &inv[1]);
	init_axis(r, 2, o.z, d.z, &inv[2]);
}
#endif

/* A ray the float box tests cannot take (a coordinate beyond float's
 * range, a NaN, a direction whose reciprocal would round to 0) gives NaN
 * slab distances, which min/max turn into hits of every slot, the empty
 * ones (child 0, the root) too: the traversal would loop until it overran
 * its stack.  bvh_ray_init makes such a ray one that hits nothing. */
static bool ray_fits(struct vec3 o, struct vec3 d)
{
	return fabs(o.x) <= (double)FLT_MAX && fabs(o.y) <= (double)FLT_MAX &&
	       fabs(o.z) <= (double)FLT_MAX && fabs(d.x) <= 1e30 &&
	       fabs(d.y) <= 1e30 && fabs(d.z) <= 1e30;
}

void bvh_ray_init(struct bvh_ray *r, struct vec3 org, struct vec3 dir,
		  cs_real tmin, cs_real tmax)
{
	if (!ray_fits(org, dir)) {
		org = v3(0, 0, 0), dir = v3(0, 0, 1);
		tmin = 0, tmax = -1;
	}
	r->org = org;
	r->dir = dir;
	r->tmin = tmin;
	r->ftmin = down(tmin);
	bvh_ray_set_tmax(r, tmax);
	cs_real inv[4];
	init_axes(r, org, dir, inv);
	const cs_real d[3] = { dir.x, dir.y, dir.z }, o[3] = { org.x, org.y, org.z };
	cs_real ax = fabs(d[0]), ay = fabs(d[1]), az = fabs(d[2]);
	/* the axis of the largest component, in arithmetic (no branch) */
	int xy = ax > ay;
	cs_real mxy = xy ? ax : ay;
	int kz = 2 - (mxy > az) * (1 + xy);
	/* kx, ky the other two axes, swapped when d[kz] < 0 (Woop) */
	int kx = (kz + 1) % 3, ky = (kz + 2) % 3;
	int swap = (kx ^ ky) & -(d[kz] < 0);
	kx ^= swap, ky ^= swap;
	r->kx = kx, r->ky = ky, r->kz = kz;
	/* the shear of every triangle test of this ray: any rounding here
	 * is the same for all triangles, so it costs no watertightness */
	r->sz = d[kz] != 0 ? inv[kz] : 0;
	r->sx = d[kx] * r->sz;
	r->sy = d[ky] * r->sz;
	r->ox = o[kx], r->oy = o[ky], r->oz = o[kz];
}

/* ------------------------------------------------------- triangles */

bool bvh_tri_intersect(const struct bvh_ray *r, const struct bvh_tri *t,
		       struct bvh_hit *h)
{
	int kx = r->kx, ky = r->ky, kz = r->kz;
	cs_real az = (cs_real)t->v0[kz] - r->oz, bz = (cs_real)t->v1[kz] - r->oz;
	cs_real cz = (cs_real)t->v2[kz] - r->oz;
	cs_real ax = ((cs_real)t->v0[kx] - r->ox) - r->sx * az;
	cs_real ay = ((cs_real)t->v0[ky] - r->oy) - r->sy * az;
	cs_real bx = ((cs_real)t->v1[kx] - r->ox) - r->sx * bz;
	cs_real by = ((cs_real)t->v1[ky] - r->oy) - r->sy * bz;
	cs_real cx = ((cs_real)t->v2[kx] - r->ox) - r->sx * cz;
	cs_real cy = ((cs_real)t->v2[ky] - r->oy) - r->sy * cz;
	cs_real U = cx * by - cy * bx, V = ax * cy - ay * cx;
	cs_real W = bx * ay - by * ax;
	if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0))
		return false;
	if (U == 0 || V == 0 || W == 0) {
		/* on an edge in double: decide it in long double (Woop) */
		U = (cs_real)((long double)cx * (long double)by -
			      (long double)cy * (long double)bx);
		V = (cs_real)((long double)ax * (long double)cy -
			      (long double)ay * (long double)cx);
		W = (cs_real)((long double)bx * (long double)ay -
			      (long double)by * (long double)ax);
		if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0))
			return false;
	}
	cs_real det = U + V + W;
	if (det == 0)
		return false;
	cs_real tt = r->sz * (U * az + V * bz + W * cz) / det;
	if (!(tt > r->tmin && tt < r->tmax))
		return false;
	h->t = tt;
	h->u = V / det;
	h->v = W / det;
	h->id = t->id;
	return true;
}

/* What a block test returns per lane: t, and V, W, det for the
 * barycentrics of the hit lane. */
struct block_result {
	double t[BVH_BLOCK], V[BVH_BLOCK], W[BVH_BLOCK], det[BVH_BLOCK];
};

/* The signature of a block test: the lanes (of those asked) hit in (tmin,
 * tmax), and in *edge those with a zero edge function, which the scalar
 * test settles. */
typedef unsigned block_test_fn(const struct bvh_block *blk,
			       const struct bvh_ray *r, unsigned lanes,
			       struct block_result *out, unsigned *edge);

/* What a sphere test returns: the sphere lanes of those asked, and each
 * one's roots t0 <= t1 (valid in the lanes the test returns). */
struct sphere_result {
	double t0[BVH_BLOCK], t1[BVH_BLOCK];
	unsigned spheres;
};

/* The signature of a sphere test: the lanes (of those asked) that hold a
 * sphere whose surface the ray's line meets. */
typedef unsigned sphere_test_fn(const struct bvh_sphere_block *sb,
				const struct bvh_ray *r, unsigned lanes,
				struct sphere_result *out);

/* Offsets of the node's slab planes for this ray, and the constants the
 * SSE box test keeps in registers. */
struct box_ray {
#if defined(__SSE2__)
	__m128 rcp[3], rcp_far[3], near_org[3], far_org[3], tmin, tmax;
#endif
	struct bvh_ray *r;
};

typedef unsigned node_test_fn(const struct bvh_node *n,
			      const struct box_ray *w, float *tnear);

static const float *plane(const struct bvh_node *n, size_t off)
{
	return (const float *)(const void *)((const char *)n + off);
}

/* Lane masks of the first count lanes of blk: triangles and others,
 * leaving out those flagged skip. */
static void lane_kinds(const struct bvh_block *blk, uint32_t count,
		       uint32_t skip, unsigned *tris, unsigned *others)
{
	*tris = *others = 0;
	for (uint32_t k = 0; k < count; k++) {
		uint32_t id = blk->id[k];
		if (id & skip)
			continue;
		if (id & BVH_ITEM_OTHER)
			*others |= 1u << k;
		else
			*tris |= 1u << k;
	}
}

/* ----------------------------------------------------- SSE2 tests */

#if defined(__SSE2__)
/* The distances to the near or far planes of axis a of boxes g..g + 3. */
#define SLAB4(n, g, w, side, a, rcp) _mm_mul_ps(_mm_sub_ps(_mm_load_ps( \
	plane(n, (w)->r->side##_off[a]) + (g)), (w)->side##_org[a]), (w)->rcp[a])

static inline __attribute__((always_inline)) unsigned
node_hits_sse(const struct bvh_node *n, const struct box_ray *w, float *tnear)
{
	unsigned mask = 0;
	for (int g = 0; g < BVH_WIDTH; g += 4) {
		/* as a tree, which shortens the chain of dependent steps */
		__m128 tn = _mm_max_ps(_mm_max_ps(SLAB4(n, g, w, near, 0, rcp),
						  SLAB4(n, g, w, near, 1, rcp)),
				       _mm_max_ps(SLAB4(n, g, w, near, 2, rcp), w->tmin));
		__m128 tf = _mm_min_ps(_mm_min_ps(SLAB4(n, g, w, far, 0, rcp_far),
						  SLAB4(n, g, w, far, 1, rcp_far)),
				       _mm_min_ps(SLAB4(n, g, w, far, 2, rcp_far),
						  w->tmax));
		_mm_store_ps(tnear + g, tn);
		mask |= (unsigned)_mm_movemask_ps(_mm_cmple_ps(tn, tf)) << g;
	}
	return mask;
}

/* Corner c's coordinate k of lanes g, g + 1, in double. */
#define CORNER2(blk, c, k, g) _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64( \
	(const __m128i *)(const void *)&(blk)->v[c][k][g])))

static inline __attribute__((always_inline)) unsigned
block_hits_sse(const struct bvh_block *blk, const struct bvh_ray *r,
	       unsigned lanes, struct block_result *out, unsigned *edge)
{
	unsigned hits = 0;
	const __m128d zero = _mm_setzero_pd();
	const __m128d ox = _mm_set1_pd(r->ox), oy = _mm_set1_pd(r->oy);
	const __m128d oz = _mm_set1_pd(r->oz), sx = _mm_set1_pd(r->sx);
	const __m128d sy = _mm_set1_pd(r->sy), sz = _mm_set1_pd(r->sz);
	*edge = 0;
	for (int g = 0; g < BVH_BLOCK; g += 2) {
		unsigned active = lanes >> g & 3;
		if (!active)
			continue;
		__m128d az = _mm_sub_pd(CORNER2(blk, 0, r->kz, g), oz);
		__m128d bz = _mm_sub_pd(CORNER2(blk, 1, r->kz, g), oz);
		__m128d cz = _mm_sub_pd(CORNER2(blk, 2, r->kz, g), oz);
		__m128d ax = _mm_sub_pd(_mm_sub_pd(CORNER2(blk, 0, r->kx, g), ox),
					_mm_mul_pd(sx, az));
		__m128d ay = _mm_sub_pd(_mm_sub_pd(CORNER2(blk, 0, r->ky, g), oy),
					_mm_mul_pd(sy, az));
		__m128d bx = _mm_sub_pd(_mm_sub_pd(CORNER2(blk, 1, r->kx, g), ox),
					_mm_mul_pd(sx, bz));
		__m128d by = _mm_sub_pd(_mm_sub_pd(CORNER2(blk, 1, r->ky, g), oy),
					_mm_mul_pd(sy, bz));
		__m128d cx = _mm_sub_pd(_mm_sub_pd(CORNER2(blk, 2, r->kx, g), ox),
					_mm_mul_pd(sx, cz));
		__m128d cy = _mm_sub_pd(_mm_sub_pd(CORNER2(blk, 2, r->ky, g), oy),
					_mm_mul_pd(sy, cz));
		__m128d U = _mm_sub_pd(_mm_mul_pd(cx, by), _mm_mul_pd(cy, bx));
		__m128d V = _mm_sub_pd(_mm_mul_pd(ax, cy), _mm_mul_pd(ay, cx));
		__m128d W = _mm_sub_pd(_mm_mul_pd(bx, ay), _mm_mul_pd(by, ax));
		__m128d neg = _mm_or_pd(_mm_or_pd(_mm_cmplt_pd(U, zero),
						  _mm_cmplt_pd(V, zero)),
					_mm_cmplt_pd(W, zero));
		__m128d pos = _mm_or_pd(_mm_or_pd(_mm_cmpgt_pd(U, zero),
						  _mm_cmpgt_pd(V, zero)),
					_mm_cmpgt_pd(W, zero));
		__m128d on_edge = _mm_or_pd(_mm_or_pd(_mm_cmpeq_pd(U, zero),
						      _mm_cmpeq_pd(V, zero)),
					    _mm_cmpeq_pd(W, zero));
		unsigned mixed = (unsigned)_mm_movemask_pd(_mm_and_pd(neg, pos));
		if (!(active & ~mixed))
			continue;	/* the ray passes both by */
		__m128d det = _mm_add_pd(_mm_add_pd(U, V), W);
		__m128d T = _mm_mul_pd(sz, _mm_add_pd(_mm_add_pd(_mm_mul_pd(U, az),
								 _mm_mul_pd(V, bz)),
						      _mm_mul_pd(W, cz)));
		__m128d t = _mm_div_pd(T, det);
		__m128d ok = _mm_and_pd(_mm_cmpgt_pd(t, _mm_set1_pd(r->tmin)),
					_mm_cmplt_pd(t, _mm_set1_pd(r->tmax)));
		ok = _mm_and_pd(ok, _mm_cmpneq_pd(det, zero));
		unsigned e = (unsigned)_mm_movemask_pd(on_edge) & ~mixed;
		unsigned h = (unsigned)_mm_movemask_pd(ok) & ~mixed & ~e;
		*edge |= (e & active) << g;
		hits |= (h & active) << g;
		_mm_storeu_pd(&out->t[g], t);
		_mm_storeu_pd(&out->V[g], V);
		_mm_storeu_pd(&out->W[g], W);
		_mm_storeu_pd(&out->det[g], det);
	}
	return hits;
}
#undef CORNER2

/* The roots of lanes g, g + 1 of a sphere block, by geom/sphere.c's
 * sphere_roots (Haines et al., RTG ch. 7) operation for operation, so
 * that a sphere item hits where the shape does, to the bit: f = o - c,
 * b = -f.d, l = f + d b/a, discr = a (r^2 - l.l), q = b + sign(b)
 * sqrt(discr), roots q/a and c/q (0 when q is 0). */
static inline __attribute__((always_inline)) unsigned
sphere_pair_sse(const struct bvh_sphere_block *sb, const struct bvh_ray *r,
		int g, double a, struct sphere_result *out)
{
	const __m128d zero = _mm_setzero_pd(), sign = _mm_set1_pd(-0.0);
	const __m128d dx = _mm_set1_pd(r->dir.x), dy = _mm_set1_pd(r->dir.y);
	const __m128d dz = _mm_set1_pd(r->dir.z), va = _mm_set1_pd(a);
	__m128d rad = _mm_loadu_pd(&sb->radius[g]);
	__m128d fx = _mm_sub_pd(_mm_set1_pd(r->org.x), _mm_loadu_pd(&sb->c[0][g]));
	__m128d fy = _mm_sub_pd(_mm_set1_pd(r->org.y), _mm_loadu_pd(&sb->c[1][g]));
	__m128d fz = _mm_sub_pd(_mm_set1_pd(r->org.z), _mm_loadu_pd(&sb->c[2][g]));
	__m128d b = _mm_xor_pd(sign, _mm_add_pd(_mm_add_pd(_mm_mul_pd(fx, dx),
							   _mm_mul_pd(fy, dy)),
						_mm_mul_pd(fz, dz)));
	__m128d s = _mm_div_pd(b, va);
	__m128d lx = _mm_add_pd(fx, _mm_mul_pd(dx, s));
	__m128d ly = _mm_add_pd(fy, _mm_mul_pd(dy, s));
	__m128d lz = _mm_add_pd(fz, _mm_mul_pd(dz, s));
	__m128d ll = _mm_add_pd(_mm_add_pd(_mm_mul_pd(lx, lx), _mm_mul_pd(ly, ly)),
				_mm_mul_pd(lz, lz));
	__m128d r2 = _mm_mul_pd(rad, rad);
	__m128d discr = _mm_mul_pd(va, _mm_sub_pd(r2, ll));
	unsigned met = (unsigned)_mm_movemask_pd(_mm_cmpnlt_pd(discr, zero));
	__m128d q = _mm_add_pd(b, _mm_or_pd(_mm_andnot_pd(sign, _mm_sqrt_pd(discr)),
					    _mm_and_pd(sign, b)));
	__m128d ff = _mm_add_pd(_mm_add_pd(_mm_mul_pd(fx, fx), _mm_mul_pd(fy, fy)),
				_mm_mul_pd(fz, fz));
	__m128d c = _mm_sub_pd(ff, r2);
	__m128d ta = _mm_div_pd(q, va);
	__m128d tb = _mm_and_pd(_mm_cmpneq_pd(q, zero), _mm_div_pd(c, q));
	_mm_storeu_pd(&out->t0[g], _mm_min_pd(ta, tb));
	_mm_storeu_pd(&out->t1[g], _mm_max_pd(ta, tb));
	return met << g;
}

static inline __attribute__((always_inline)) unsigned
sphere_hits_sse(const struct bvh_sphere_block *sb, const struct bvh_ray *r,
		unsigned lanes, struct sphere_result *out)
{
	unsigned spheres = 0;
	for (int k = 0; k < BVH_BLOCK; k++)
		spheres |= (unsigned)(sb->radius[k] > 0) << k;
	out->spheres = spheres &= lanes;
	struct vec3 d = r->dir;
	double a = d.x * d.x + d.y * d.y + d.z * d.z;
	if (!spheres || !(a > 0))
		return 0;
	unsigned met = 0;
	for (int g = 0; g < BVH_BLOCK; g += 2)
		if (spheres >> g & 3)
			met |= sphere_pair_sse(sb, r, g, a, out);
	return met & spheres;
}

#else

static inline __attribute__((always_inline)) unsigned
node_hits_sse(const struct bvh_node *n, const struct box_ray *w, float *tnear)
{
	const struct bvh_ray *r = w->r;
	unsigned mask = 0;
	for (int k = 0; k < BVH_WIDTH; k++) {
		float tn = r->ftmin, tf = r->ftmax;
		for (int a = 0; a < 3; a++) {
			float pn = plane(n, w->r->near_off[a])[k];
			float pf = plane(n, w->r->far_off[a])[k];
			float dn = (pn - r->near_org[a]) * r->rcp[a];
			float df = (pf - r->far_org[a]) * r->rcp_far[a];
			tn = dn > tn ? dn : tn;
			tf = df < tf ? df : tf;
		}
		tnear[k] = tn;
		mask |= (unsigned)(tn <= tf) << k;
	}
	return mask;
}

/* Without SIMD every lane goes to the scalar test. */
static inline __attribute__((always_inline)) unsigned
block_hits_sse(const struct bvh_block *blk, const struct bvh_ray *r,
	       unsigned lanes, struct block_result *out, unsigned *edge)
{
	(void)blk, (void)r, (void)out;
	*edge = lanes;
	return 0;
}

/* Without SIMD, the same operations one lane at a time. */
static inline __attribute__((always_inline)) unsigned
sphere_hits_sse(const struct bvh_sphere_block *sb, const struct bvh_ray *r,
		unsigned lanes, struct sphere_result *out)
{
	struct vec3 d = r->dir;
	double a = d.x * d.x + d.y * d.y + d.z * d.z;
	unsigned met = 0;
	out->spheres = 0;
	for (int k = 0; k < BVH_BLOCK; k++) {
		if (!(lanes >> k & 1) || !(sb->radius[k] > 0))
			continue;
		out->spheres |= 1u << k;
		struct vec3 f = v3(r->org.x - sb->c[0][k], r->org.y - sb->c[1][k],
				   r->org.z - sb->c[2][k]);
		double rad = sb->radius[k];
		double b = -v3_dot(f, d);
		struct vec3 l = v3_madd(f, d, b / a);
		double discr = a * (rad * rad - v3_dot(l, l));
		if (!(a > 0) || discr < 0)
			continue;
		double q = b + copysign(sqrt(discr), b);
		double c = v3_dot(f, f) - rad * rad;
		double ta = q / a, tb = q != 0 ? c / q : 0;
		out->t0[k] = ta < tb ? ta : tb;
		out->t1[k] = ta < tb ? tb : ta;
		met |= 1u << k;
	}
	return met;
}
#endif

/* ----------------------------------------------------- AVX2 tests */

#if HAVE_AVX2_PATH
/* The distances to the near or far planes of axis a of all eight boxes. */
#define SLAB8(n, r, side, a, rcp) _mm256_mul_ps(_mm256_sub_ps( \
	_mm256_load_ps(plane(n, (r)->side##_off[a])), \
	_mm256_broadcast_ss(&(r)->side##_org[a])), _mm256_broadcast_ss(&(r)->rcp[a]))

__attribute__((target("avx2"), always_inline)) static inline unsigned
node_hits_avx2(const struct bvh_node *n, const struct box_ray *w,
	       float *tnear)
{
	const struct bvh_ray *r = w->r;
	/* as a tree, which shortens the chain of dependent steps */
	__m256 tn = _mm256_max_ps(_mm256_max_ps(SLAB8(n, r, near, 0, rcp),
						SLAB8(n, r, near, 1, rcp)),
				  _mm256_max_ps(SLAB8(n, r, near, 2, rcp),
						_mm256_broadcast_ss(&r->ftmin)));
	__m256 tf = _mm256_min_ps(_mm256_min_ps(SLAB8(n, r, far, 0, rcp_far),
						SLAB8(n, r, far, 1, rcp_far)),
				  _mm256_min_ps(SLAB8(n, r, far, 2, rcp_far),
						_mm256_broadcast_ss(&r->ftmax)));
	_mm256_store_ps(tnear, tn);
	return (unsigned)_mm256_movemask_ps(_mm256_cmp_ps(tn, tf, _CMP_LE_OQ));
}

#define CORNER4(blk, c, k) _mm256_cvtps_pd(_mm_load_ps(&(blk)->v[c][k][0]))

__attribute__((target("avx2"), always_inline)) static inline unsigned
block_hits_avx2(const struct bvh_block *blk, const struct bvh_ray *r,
		unsigned lanes, struct block_result *out, unsigned *edge)
{
	const __m256d zero = _mm256_setzero_pd();
	const __m256d ox = _mm256_set1_pd(r->ox), oy = _mm256_set1_pd(r->oy);
	const __m256d oz = _mm256_set1_pd(r->oz), sx = _mm256_set1_pd(r->sx);
	const __m256d sy = _mm256_set1_pd(r->sy), sz = _mm256_set1_pd(r->sz);
	__m256d az = _mm256_sub_pd(CORNER4(blk, 0, r->kz), oz);
	__m256d bz = _mm256_sub_pd(CORNER4(blk, 1, r->kz), oz);
	__m256d cz = _mm256_sub_pd(CORNER4(blk, 2, r->kz), oz);
	__m256d ax = _mm256_sub_pd(_mm256_sub_pd(CORNER4(blk, 0, r->kx), ox),
				   _mm256_mul_pd(sx, az));
	__m256d ay = _mm256_sub_pd(_mm256_sub_pd(CORNER4(blk, 0, r->ky), oy),
				   _mm256_mul_pd(sy, az));
	__m256d bx = _mm256_sub_pd(_mm256_sub_pd(CORNER4(blk, 1, r->kx), ox),
				   _mm256_mul_pd(sx, bz));
	__m256d by = _mm256_sub_pd(_mm256_sub_pd(CORNER4(blk, 1, r->ky), oy),
				   _mm256_mul_pd(sy, bz));
	__m256d cx = _mm256_sub_pd(_mm256_sub_pd(CORNER4(blk, 2, r->kx), ox),
				   _mm256_mul_pd(sx, cz));
	__m256d cy = _mm256_sub_pd(_mm256_sub_pd(CORNER4(blk, 2, r->ky), oy),
				   _mm256_mul_pd(sy, cz));
	__m256d U = _mm256_sub_pd(_mm256_mul_pd(cx, by), _mm256_mul_pd(cy, bx));
	__m256d V = _mm256_sub_pd(_mm256_mul_pd(ax, cy), _mm256_mul_pd(ay, cx));
	__m256d W = _mm256_sub_pd(_mm256_mul_pd(bx, ay), _mm256_mul_pd(by, ax));
	__m256d neg = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(U, zero, _CMP_LT_OQ),
						_mm256_cmp_pd(V, zero, _CMP_LT_OQ)),
				   _mm256_cmp_pd(W, zero, _CMP_LT_OQ));
	__m256d pos = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(U, zero, _CMP_GT_OQ),
						_mm256_cmp_pd(V, zero, _CMP_GT_OQ)),
				   _mm256_cmp_pd(W, zero, _CMP_GT_OQ));
	__m256d on_edge = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(U, zero, _CMP_EQ_OQ),
						    _mm256_cmp_pd(V, zero, _CMP_EQ_OQ)),
				       _mm256_cmp_pd(W, zero, _CMP_EQ_OQ));
	unsigned mixed = (unsigned)_mm256_movemask_pd(_mm256_and_pd(neg, pos));
	*edge = 0;
	if (!(lanes & ~mixed))
		return 0;	/* the usual case: the ray passes them all by */
	unsigned e = (unsigned)_mm256_movemask_pd(on_edge) & ~mixed;
	__m256d det = _mm256_add_pd(_mm256_add_pd(U, V), W);
	__m256d T = _mm256_mul_pd(sz, _mm256_add_pd(_mm256_add_pd(
		_mm256_mul_pd(U, az), _mm256_mul_pd(V, bz)), _mm256_mul_pd(W, cz)));
	__m256d t = _mm256_div_pd(T, det);
	__m256d ok = _mm256_and_pd(_mm256_cmp_pd(t, _mm256_set1_pd(r->tmin), _CMP_GT_OQ),
				   _mm256_cmp_pd(t, _mm256_set1_pd(r->tmax), _CMP_LT_OQ));
	ok = _mm256_and_pd(ok, _mm256_cmp_pd(det, zero, _CMP_NEQ_UQ));
	unsigned h = (unsigned)_mm256_movemask_pd(ok) & ~mixed & ~e;
	*edge = e & lanes;
	_mm256_storeu_pd(out->t, t);
	_mm256_storeu_pd(out->V, V);
	_mm256_storeu_pd(out->W, W);
	_mm256_storeu_pd(out->det, det);
	return h & lanes;
}
#undef CORNER4

/* sphere_pair_sse's operations on all four lanes. */
__attribute__((target("avx2"), always_inline)) static inline unsigned
sphere_hits_avx2(const struct bvh_sphere_block *sb, const struct bvh_ray *r,
		 unsigned lanes, struct sphere_result *out)
{
	const __m256d zero = _mm256_setzero_pd(), sign = _mm256_set1_pd(-0.0);
	__m256d rad = _mm256_load_pd(sb->radius);
	unsigned spheres = lanes &
		(unsigned)_mm256_movemask_pd(_mm256_cmp_pd(rad, zero, _CMP_GT_OQ));
	out->spheres = spheres;
	struct vec3 d = r->dir;
	double a = d.x * d.x + d.y * d.y + d.z * d.z;
	if (!spheres || !(a > 0))
		return 0;
	const __m256d dx = _mm256_set1_pd(d.x), dy = _mm256_set1_pd(d.y);
	const __m256d dz = _mm256_set1_pd(d.z), va = _mm256_set1_pd(a);
	__m256d fx = _mm256_sub_pd(_mm256_set1_pd(r->org.x), _mm256_load_pd(sb->c[0]));
	__m256d fy = _mm256_sub_pd(_mm256_set1_pd(r->org.y), _mm256_load_pd(sb->c[1]));
	__m256d fz = _mm256_sub_pd(_mm256_set1_pd(r->org.z), _mm256_load_pd(sb->c[2]));
	__m256d b = _mm256_xor_pd(sign, _mm256_add_pd(_mm256_add_pd(
		_mm256_mul_pd(fx, dx), _mm256_mul_pd(fy, dy)), _mm256_mul_pd(fz, dz)));
	__m256d s = _mm256_div_pd(b, va);
	__m256d lx = _mm256_add_pd(fx, _mm256_mul_pd(dx, s));
	__m256d ly = _mm256_add_pd(fy, _mm256_mul_pd(dy, s));
	__m256d lz = _mm256_add_pd(fz, _mm256_mul_pd(dz, s));
	__m256d ll = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(lx, lx),
						 _mm256_mul_pd(ly, ly)),
				   _mm256_mul_pd(lz, lz));
	__m256d r2 = _mm256_mul_pd(rad, rad);
	__m256d discr = _mm256_mul_pd(va, _mm256_sub_pd(r2, ll));
	unsigned met = (unsigned)_mm256_movemask_pd(
		_mm256_cmp_pd(discr, zero, _CMP_NLT_UQ)) & spheres;
	if (!met)
		return 0;
	__m256d q = _mm256_add_pd(b, _mm256_or_pd(
		_mm256_andnot_pd(sign, _mm256_sqrt_pd(discr)), _mm256_and_pd(sign, b)));
	__m256d ff = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(fx, fx),
						 _mm256_mul_pd(fy, fy)),
				   _mm256_mul_pd(fz, fz));
	__m256d c = _mm256_sub_pd(ff, r2);
	__m256d ta = _mm256_div_pd(q, va);
	__m256d tb = _mm256_and_pd(_mm256_cmp_pd(q, zero, _CMP_NEQ_UQ),
				   _mm256_div_pd(c, q));
	_mm256_storeu_pd(out->t0, _mm256_min_pd(ta, tb));
	_mm256_storeu_pd(out->t1, _mm256_max_pd(ta, tb));
	return met;
}
#endif

/* ------------------------------------------------------- traversal */

static inline void box_ray_init(struct box_ray *w, struct bvh_ray *r)
{
	w->r = r;
#if defined(__SSE2__)
	for (int a = 0; a < 3; a++) {
		w->rcp[a] = _mm_set1_ps(r->rcp[a]);
		w->rcp_far[a] = _mm_set1_ps(r->rcp_far[a]);
		w->near_org[a] = _mm_set1_ps(r->near_org[a]);
		w->far_org[a] = _mm_set1_ps(r->far_org[a]);
	}
	w->tmin = _mm_set1_ps(r->ftmin);
	w->tmax = _mm_set1_ps(r->ftmax);
#endif
}

/* After a closer hit: the new tmax for the box tests. */
static void box_ray_update(struct box_ray *w)
{
#if defined(__SSE2__)
	w->tmax = _mm_set1_ps(w->r->ftmax);
#else
	(void)w;
#endif
}

/* A pending subtree: a node (count 0) or a leaf block. */
struct stack_entry {
	uint32_t ref, count;
	float tnear;
};

static void record(struct bvh_ray *r, struct bvh_hit *h, cs_real t,
		   cs_real u, cs_real v, uint32_t id, uint32_t item)
{
	h->t = t;
	h->u = u;
	h->v = v;
	h->id = id;
	h->item = item;
	bvh_ray_set_tmax(r, t);
}

/* The edge lanes of a block, through the scalar test. */
static bool edge_lanes(const struct bvh *b, uint32_t block, unsigned edge,
		       struct bvh_ray *r, struct bvh_hit *h, bool any)
{
	bool found = false;
	for (unsigned m = edge; m; m &= m - 1) {
		uint32_t item = block * BVH_BLOCK + (uint32_t)__builtin_ctz(m);
		struct bvh_tri t;
		struct bvh_hit hh;
		bvh_item(b, item, &t);
		if (!bvh_tri_intersect(r, &t, &hh))
			continue;
		if (any)
			return true;
		record(r, h, hh.t, hh.u, hh.v, hh.id, item);
		found = true;
	}
	return found;
}

/* The lanes in use of block j of a leaf of count items. */
static uint32_t block_lanes(uint32_t count, uint32_t j)
{
	uint32_t left = count - j * BVH_BLOCK;
	return left < BVH_BLOCK ? left : BVH_BLOCK;
}

/* The lanes of others whose boxes (corners 0 and 1 of an other's lane)
 * r meets in its (tmin, tmax), by the nodes' conservative test: the
 * callbacks are asked only about those (a leaf of ten spheres mostly
 * misses).  Lanes are taken four at a time, whatever they hold. */
static inline unsigned other_box_hits(const struct bvh_block *blk,
				      const struct bvh_ray *r, unsigned others)
{
#if defined(__SSE2__)
	__m128 tn = _mm_set1_ps(r->ftmin), tf = _mm_set1_ps(r->ftmax);
	for (int a = 0; a < 3; a++) {
		bool neg = r->rcp[a] < 0;
		__m128 lo = _mm_loadu_ps(blk->v[0][a]);
		__m128 hi = _mm_loadu_ps(blk->v[1][a]);
		__m128 dn = _mm_sub_ps(neg ? hi : lo, _mm_set1_ps(r->near_org[a]));
		__m128 df = _mm_sub_ps(neg ? lo : hi, _mm_set1_ps(r->far_org[a]));
		tn = _mm_max_ps(tn, _mm_mul_ps(dn, _mm_set1_ps(r->rcp[a])));
		tf = _mm_min_ps(tf, _mm_mul_ps(df, _mm_set1_ps(r->rcp_far[a])));
	}
	return others & (unsigned)_mm_movemask_ps(_mm_cmple_ps(tn, tf));
#else
	unsigned hits = 0;
	for (unsigned m = others; m; m &= m - 1) {
		int k = __builtin_ctz(m);
		float tn = r->ftmin, tf = r->ftmax;
		for (int a = 0; a < 3; a++) {
			bool neg = r->rcp[a] < 0;
			float lo = blk->v[0][a][k], hi = blk->v[1][a][k];
			float n = ((neg ? hi : lo) - r->near_org[a]) * r->rcp[a];
			float f = ((neg ? lo : hi) - r->far_org[a]) * r->rcp_far[a];
			tn = n > tn ? n : tn;
			tf = f < tf ? f : tf;
		}
		hits |= (unsigned)(tn <= tf) << k;
	}
	return hits;
#endif
}

/* The lanes of a block: all triangles unless the leaf is mixed. */
static inline void block_kinds(const struct bvh_block *blk, uint32_t lanes,
			       bool mixed, uint32_t skip, unsigned *tris,
			       unsigned *others)
{
	if (mixed) {
		lane_kinds(blk, lanes, skip, tris, others);
	} else {
		*tris = (1u << lanes) - 1;
		*others = 0;
	}
}

/* The root of sphere lane k that r takes in (tmin, tmax), as
 * geom/sphere.c picks it: the near one, else the far one (the ray starts
 * inside); false when neither is in the range. */
static inline bool sphere_root(const struct sphere_result *sr, int k,
			       const struct bvh_ray *r, cs_real *t)
{
	if (sr->t0[k] > r->tmin && sr->t0[k] < r->tmax)
		*t = sr->t0[k];
	else if (sr->t1[k] > r->tmin && sr->t1[k] < r->tmax)
		*t = sr->t1[k];
	else
		return false;
	return true;
}

/* The others of a block that r's box test leaves, spheres among them
 * tested here (their roots in *sr, the lanes with some in *met). */
static inline __attribute__((always_inline)) unsigned
other_lanes(const struct bvh *b, uint32_t block, const struct bvh_ray *r,
	    unsigned others, sphere_test_fn *sphere_test,
	    struct sphere_result *sr, unsigned *met)
{
	*met = 0;
	sr->spheres = 0;
	if (others)
		others = other_box_hits(&b->blocks[block], r, others);
	if (others && b->spheres)
		*met = sphere_test(&b->spheres[block], r, others, sr);
	return others;
}

/* The closest hit in one block of a leaf; true when it got closer.  The
 * lanes go in order, each hit lowering tmax, spheres as the callback
 * would take them, so that ties go as they did before spheres were
 * tested here. */
static inline __attribute__((always_inline)) bool
block_closest(const struct bvh *b, uint32_t block, uint32_t lanes,
	      bool mixed, struct bvh_ray *r, struct bvh_hit *h,
	      bvh_other_fn other, void *ctx, block_test_fn *test,
	      sphere_test_fn *sphere_test)
{
	const struct bvh_block *blk = &b->blocks[block];
	unsigned tris, others, edge;
	block_kinds(blk, lanes, mixed, 0, &tris, &others);
	bool found = false;
	if (tris) {
		struct block_result res;
		unsigned hits = test(blk, r, tris, &res, &edge);
		for (unsigned m = hits; m; m &= m - 1) {
			int k = __builtin_ctz(m);
			if (res.t[k] < r->tmax) {
				record(r, h, res.t[k], res.V[k] / res.det[k],
				       res.W[k] / res.det[k], blk->id[k],
				       block * BVH_BLOCK + (uint32_t)k);
				found = true;
			}
		}
		if (edge && edge_lanes(b, block, edge, r, h, false))
			found = true;
	}
	struct sphere_result sr;
	unsigned met;
	others = other_lanes(b, block, r, others, sphere_test, &sr, &met);
	for (unsigned m = others; m; m &= m - 1) {
		int k = __builtin_ctz(m);
		uint32_t item = block * BVH_BLOCK + (uint32_t)k;
		if (sr.spheres >> k & 1) {
			cs_real t;
			if (met >> k & 1 && sphere_root(&sr, k, r, &t)) {
				record(r, h, t, 0, 0, blk->id[k], item);
				found = true;
			}
		} else if (other(ctx, blk->id[k], r)) {
			h->t = r->tmax;
			h->u = h->v = 0;
			h->id = blk->id[k];
			h->item = item;
			found = true;
		}
	}
	return found;
}

static inline __attribute__((always_inline)) bool
leaf_closest(const struct bvh *b, uint32_t first, uint32_t count,
	     struct bvh_ray *r, struct bvh_hit *h, bvh_other_fn other,
	     void *ctx, block_test_fn *test, sphere_test_fn *sphere_test)
{
	bool found = false, mixed = count & BVH_LEAF_MIXED;
	count &= BVH_COUNT_MASK;
	for (uint32_t j = 0; j * BVH_BLOCK < count; j++)
		found |= block_closest(b, first + j, block_lanes(count, j), mixed,
				       r, h, other, ctx, test, sphere_test);
	return found;
}

static inline __attribute__((always_inline)) bool
block_any(const struct bvh *b, uint32_t block, uint32_t lanes, bool mixed,
	  struct bvh_ray *r, bvh_other_fn other, void *ctx,
	  block_test_fn *test, sphere_test_fn *sphere_test)
{
	const struct bvh_block *blk = &b->blocks[block];
	unsigned tris, others, edge;
	block_kinds(blk, lanes, mixed, BVH_NO_SHADOW, &tris, &others);
	if (tris) {
		struct block_result res;
		if (test(blk, r, tris, &res, &edge))
			return true;
		if (edge && edge_lanes(b, block, edge, r, NULL, true))
			return true;
	}
	struct sphere_result sr;
	unsigned met;
	others = other_lanes(b, block, r, others, sphere_test, &sr, &met);
	for (unsigned m = met; m; m &= m - 1) {
		cs_real t;
		if (sphere_root(&sr, __builtin_ctz(m), r, &t))
			return true;
	}
	for (unsigned m = others & ~sr.spheres; m; m &= m - 1)
		if (other(ctx, blk->id[__builtin_ctz(m)], r))
			return true;
	return false;
}

/* Whether some block of the leaf occludes r; *hit_block gets it. */
static inline __attribute__((always_inline)) bool
leaf_any(const struct bvh *b, uint32_t first, uint32_t count,
	 struct bvh_ray *r, bvh_other_fn other, void *ctx,
	 block_test_fn *test, sphere_test_fn *sphere_test, uint32_t *hit_block)
{
	bool mixed = count & BVH_LEAF_MIXED;
	count &= BVH_COUNT_MASK;
	for (uint32_t j = 0; j * BVH_BLOCK < count; j++)
		if (block_any(b, first + j, block_lanes(count, j), mixed, r, other,
			      ctx, test, sphere_test)) {
			*hit_block = first + j;
			return true;
		}
	return false;
}

/* Whether block `block` alone occludes r (its lanes in use are its first
 * ones: blocks are packed).  The cached occluder's test: the same tests
 * as the traversal's, so the answer is the same. */
static inline __attribute__((always_inline)) bool
cached_any(const struct bvh *b, uint32_t block, struct bvh_ray *r,
	   bvh_other_fn other, void *ctx, block_test_fn *test,
	   sphere_test_fn *sphere_test)
{
	const struct bvh_block *blk = &b->blocks[block];
	uint32_t lanes = 0;
	while (lanes < BVH_BLOCK && blk->id[lanes] != BVH_EMPTY)
		lanes++;
	return block_any(b, block, lanes, true, r, other, ctx, test, sphere_test);
}

/* All the lines of a node at once, before its first line is even
 * needed, so that their misses overlap. */
static inline void prefetch_node(const struct bvh_node *n)
{
#if defined(__GNUC__)
	for (size_t k = 64; k < sizeof *n; k += 64)
		__builtin_prefetch((const char *)n + k);
#else
	(void)n;
#endif
}

static inline void prefetch_entry(const struct bvh *b,
				  const struct stack_entry *e)
{
#if defined(__GNUC__)
	/* the first four lines of a node (all of it) or of a leaf (its
	 * first block and most of the second), chosen without a branch */
	const char *p = e->count == 0 ? (const char *)&b->nodes[e->ref] :
		(const char *)&b->blocks[e->ref];
	for (size_t k = 0; k < 256; k += 64)
		__builtin_prefetch(p + k);
#else
	(void)b, (void)e;
#endif
}

/* Pushes the hit children of n, farthest first, and returns the nearest
 * in *next; false when none was hit.  Each pushed one is prefetched, so
 * that the misses of siblings overlap. */
static inline __attribute__((always_inline)) bool
push_children(const struct bvh *b, const struct bvh_node *n, unsigned mask,
	      const float *tnear, struct stack_entry *stack, int *sp,
	      struct stack_entry *next)
{
	if (mask == 0)
		return false;
	int k = __builtin_ctz(mask);
	struct stack_entry e = { n->child[k], n->count[k], tnear[k] };
	mask &= mask - 1;
	if (mask == 0) {
		*next = e;
		return true;
	}
	prefetch_entry(b, &e);
	k = __builtin_ctz(mask);
	struct stack_entry f = { n->child[k], n->count[k], tnear[k] };
	prefetch_entry(b, &f);
	mask &= mask - 1;
	if (mask == 0) {
		/* two hits, the usual case after one */
		bool near_e = e.tnear <= f.tnear;
		stack[(*sp)++] = near_e ? f : e;
		*next = near_e ? e : f;
		return true;
	}
	struct stack_entry hit[BVH_WIDTH] = { e.tnear < f.tnear ? f : e,
					      e.tnear < f.tnear ? e : f };
	int m = 2;
	for (; mask; mask &= mask - 1) {
		k = __builtin_ctz(mask);
		struct stack_entry g = { n->child[k], n->count[k], tnear[k] };
		prefetch_entry(b, &g);
		int j = m++;
		/* insertion sort, farthest first */
		while (j > 0 && hit[j - 1].tnear < g.tnear) {
			hit[j] = hit[j - 1];
			j--;
		}
		hit[j] = g;
	}
	for (k = 0; k < m - 1; k++)
		stack[(*sp)++] = hit[k];
	*next = hit[m - 1];
	return true;
}

/* Pushes the hit children of n as they come (any hit needs no order),
 * keeping one in *next; false when none was hit. */
static inline bool push_any(const struct bvh *b, const struct bvh_node *n,
			    unsigned mask, struct stack_entry *stack, int *sp,
			    struct stack_entry *next)
{
	if (mask == 0)
		return false;
	int k = __builtin_ctz(mask);
	*next = (struct stack_entry){ n->child[k], n->count[k], 0 };
	for (mask &= mask - 1; mask; mask &= mask - 1) {
		k = __builtin_ctz(mask);
		struct stack_entry e = { n->child[k], n->count[k], 0 };
		prefetch_entry(b, &e);
		stack[(*sp)++] = e;
	}
	return true;
}

/* The closest-hit traversal, written once; each instance passes its own
 * box and triangle tests, which are inlined into it. */
static inline __attribute__((always_inline)) bool
closest(const struct bvh *b, struct bvh_ray *r, struct bvh_hit *h,
	bvh_other_fn other, void *ctx, node_test_fn *node_test,
	block_test_fn *block_test, sphere_test_fn *sphere_test)
{
	struct box_ray w;
	box_ray_init(&w, r);
	struct stack_entry stack[STACK_SIZE];
	int sp = 0;
	bool found = false;
	struct stack_entry cur = { 0, 0, 0 };
	for (;;) {
		if (cur.count == 0) {
			const struct bvh_node *n = &b->nodes[cur.ref];
			_Alignas(32) float tnear[BVH_WIDTH];
			prefetch_node(n);
			unsigned mask = node_test(n, &w, tnear);
			if (push_children(b, n, mask, tnear, stack, &sp, &cur))
				continue;
		} else if (leaf_closest(b, cur.ref, cur.count, r, h, other, ctx,
					block_test, sphere_test)) {
			found = true;
			box_ray_update(&w);
		}
		do {
			if (sp == 0)
				return found;
			cur = stack[--sp];
		} while (cur.tnear > r->ftmax);
	}
}

/* Any hit; *cache: the block that occluded the last ray of the same
 * light, tried first (BVH_EMPTY: none), and set to this ray's. */
static inline __attribute__((always_inline)) bool
any(const struct bvh *b, struct bvh_ray *r, bvh_other_fn other, void *ctx,
    node_test_fn *node_test, block_test_fn *block_test,
    sphere_test_fn *sphere_test, uint32_t *cache)
{
	if (*cache != BVH_EMPTY &&
	    cached_any(b, *cache, r, other, ctx, block_test, sphere_test))
		return true;
	struct box_ray w;
	box_ray_init(&w, r);
	struct stack_entry stack[STACK_SIZE];
	int sp = 0;
	struct stack_entry cur = { 0, 0, 0 };
	for (;;) {
		if (cur.count == 0) {
			const struct bvh_node *n = &b->nodes[cur.ref];
			_Alignas(32) float tnear[BVH_WIDTH];
			prefetch_node(n);
			unsigned mask = node_test(n, &w, tnear);
			if (push_any(b, n, mask, stack, &sp, &cur))
				continue;
		} else if (leaf_any(b, cur.ref, cur.count, r, other, ctx,
				    block_test, sphere_test, cache)) {
			return true;
		}
		if (sp == 0)
			return false;
		cur = stack[--sp];
	}
}

static bool closest_sse(const struct bvh *b, struct bvh_ray *r,
			struct bvh_hit *h, bvh_other_fn other, void *ctx)
{
	return closest(b, r, h, other, ctx, node_hits_sse, block_hits_sse,
		       sphere_hits_sse);
}

static bool any_sse(const struct bvh *b, struct bvh_ray *r,
		    bvh_other_fn other, void *ctx, uint32_t *cache)
{
	return any(b, r, other, ctx, node_hits_sse, block_hits_sse,
		   sphere_hits_sse, cache);
}

#if HAVE_AVX2_PATH
__attribute__((target("avx2"))) static bool
closest_avx2(const struct bvh *b, struct bvh_ray *r, struct bvh_hit *h,
	     bvh_other_fn other, void *ctx)
{
	return closest(b, r, h, other, ctx, node_hits_avx2, block_hits_avx2,
		       sphere_hits_avx2);
}

__attribute__((target("avx2"))) static bool
any_avx2(const struct bvh *b, struct bvh_ray *r, bvh_other_fn other,
	 void *ctx, uint32_t *cache)
{
	return any(b, r, other, ctx, node_hits_avx2, block_hits_avx2,
		   sphere_hits_avx2, cache);
}

#endif

static bool avx2_allowed = true;

bool bvh_use_avx2(bool allow)
{
	avx2_allowed = allow;
#if HAVE_AVX2_PATH
	return allow && __builtin_cpu_supports("avx2");
#else
	return false;
#endif
}

#if HAVE_AVX2_PATH
static bool has_avx2(void)
{
	return avx2_allowed && __builtin_cpu_supports("avx2");
}
#endif

/* ------------------------------------------------- one block alone */

static unsigned block_test_sse(const struct bvh_block *blk,
			       const struct bvh_ray *r, unsigned lanes,
			       struct block_result *out, unsigned *edge)
{
	return block_hits_sse(blk, r, lanes, out, edge);
}

#if HAVE_AVX2_PATH
__attribute__((target("avx2"))) static unsigned
block_test_avx2(const struct bvh_block *blk, const struct bvh_ray *r,
		unsigned lanes, struct block_result *out, unsigned *edge)
{
	return block_hits_avx2(blk, r, lanes, out, edge);
}
#endif

unsigned bvh_block_hits(const struct bvh *b, uint32_t block,
			const struct bvh_ray *r, struct bvh_hit hits[BVH_BLOCK],
			unsigned *edge)
{
	const struct bvh_block *blk = &b->blocks[block];
	unsigned lanes = 0, hit = 0;
	for (int k = 0; k < BVH_BLOCK; k++)
		if (blk->id[k] != BVH_EMPTY && !(blk->id[k] & BVH_ITEM_OTHER))
			lanes |= 1u << k;
	*edge = 0;
	if (!lanes)
		return 0;
	block_test_fn *test = block_test_sse;
#if HAVE_AVX2_PATH
	if (has_avx2())
		test = block_test_avx2;
#endif
	struct block_result res;
	hit = test(blk, r, lanes, &res, edge);
	for (unsigned m = hit; m; m &= m - 1) {
		int k = __builtin_ctz(m);
		hits[k] = (struct bvh_hit){ res.t[k], res.V[k] / res.det[k],
					    res.W[k] / res.det[k], blk->id[k],
					    block * BVH_BLOCK + (uint32_t)k };
	}
	for (unsigned m = *edge; m; m &= m - 1) {
		int k = __builtin_ctz(m);
		struct bvh_tri t;
		bvh_item(b, block * BVH_BLOCK + (uint32_t)k, &t);
		if (bvh_tri_intersect(r, &t, &hits[k])) {
			hits[k].item = block * BVH_BLOCK + (uint32_t)k;
			hit |= 1u << k;
		}
	}
	return hit;
}

/* ------------------------------------------------------- entry points */

bool bvh_intersect(const struct bvh *b, struct bvh_ray *r, struct bvh_hit *h,
		   bvh_other_fn other, void *ctx)
{
#if HAVE_AVX2_PATH
	if (has_avx2())
		return closest_avx2(b, r, h, other, ctx);
#endif
	return closest_sse(b, r, h, other, ctx);
}

bool bvh_occluded_cached(const struct bvh *b, struct bvh_ray *r,
			 bvh_other_fn other, void *ctx, uint32_t *cache)
{
	assert(*cache == BVH_EMPTY || *cache < b->nblocks);
#if HAVE_AVX2_PATH
	if (has_avx2())
		return any_avx2(b, r, other, ctx, cache);
#endif
	return any_sse(b, r, other, ctx, cache);
}

bool bvh_occluded(const struct bvh *b, struct bvh_ray *r, bvh_other_fn other,
		  void *ctx)
{
	uint32_t none = BVH_EMPTY;
	return bvh_occluded_cached(b, r, other, ctx, &none);
}
