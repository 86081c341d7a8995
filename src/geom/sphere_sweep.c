/*
 * sphere_sweep.c: POV-Ray's sphere_sweep { SPLINE N, c1, r1, ... cN, rN
 * [tolerance d] }: the solid swept by a sphere whose centre and radius
 * follow a spline through the N spheres given: linear_spline pieces
 * between consecutive spheres, or cubic pieces over each four
 * consecutive spheres, b_spline (uniform cubic B-spline) or cubic_spline
 * (Catmull-Rom), with POV-Ray's matrices (spheresweep.cpp), so the solid
 * is the same as POV-Ray's: the union of the spheres S(u) of every piece,
 * centre c(u) and radius r(u) polynomials in u from 0 to 1.
 *
 * A ray is solved exactly (van Wijk, Ray Tracing Objects Defined by
 * Sweeping a Sphere, Eurographics 1984, as POV-Ray does).  Along the ray
 * (s the distance from a point near the piece) S(u) covers the interval
 * -b(u) -+ sqrt(D(u)), D = b^2 - C; where D >= 0 the intervals vary
 * continuously, so over each range of u between D's roots their union
 * is one interval, from the least lower end to the greatest upper one,
 * found at the range's ends or where an end is stationary, the roots of
 * D'^2 - 4 b'^2 D (degree 2 for a linear piece, 10 for a cubic one:
 * poly.c).  The pieces' intervals merged are the ray's inside of the
 * solid, and their ends its hits, each on one sphere S(u), whose centre
 * gives the normal.  POV-Ray finds the same roots but keeps its hits by
 * counting entries and exits, which relies on them pairing up; the merge
 * needs no such luck.  Hits nearer than the tolerance along the ray are
 * ignored, as POV-Ray's depth tolerance does.
 *
 * The inside test is exact too: a point is inside when some S(u) holds
 * it, the least of |p - c(u)|^2 - r(u)^2 over u being negative.
 * Faces: the piece hit; the chart: the distance along the sweep's
 * chords and the angle about the piece's tangent times the radius.
 */
#include "cscene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "base/alloc.h"
#include "geom/geom.h"

/* POV-Ray's default depth tolerance (DEPTH_TOLERANCE). */
#define SWEEP_TOLERANCE 1e-6
/* Intervals kept on the stack per ray; more are allocated. */
#define SWEEP_STACK 64
/* A piece's polynomials: degree 3 at most (coefficients c[0..3]). */
#define SWEEP_DEG 3

/* One piece: c(u) = c[0] + c[1] u + c[2] u^2 + c[3] u^3, likewise r(u). */
struct sweep_seg {
	struct vec3 c[SWEEP_DEG + 1];
	cs_real r[SWEEP_DEG + 1];
	int deg;		/* 1 linear, 3 cubic */
	struct aabb box;	/* holds every S(u) */
	cs_real along;		/* the chords' length before it */
};

struct sweep_data {
	const struct sweep_seg *seg;
	size_t nseg;
	cs_real tolerance;
	struct aabb box;
};
_Static_assert(sizeof(struct sweep_data) <= SHAPE_DATA_BYTES, "room");

static struct sweep_data *data(const struct shape *s)
{
	return shape_data(s);
}

#define SW(o) (&(o)->u.sphere_sweep)

/* POV-Ray's basis matrices: coefficient k of a piece is the sum over j of
 * m[k][j] times sphere i + j (Catmull_Rom_Matrix, B_Matrix). */
static const cs_real catmull_rom[4][4] = {
	{ 0, 1, 0, 0 },
	{ -0.5, 0, 0.5, 0 },
	{ 1, -2.5, 2, -0.5 },
	{ -0.5, 1.5, -1.5, 0.5 },
};
static const cs_real b_spline[4][4] = {
	{ 1.0 / 6, 4.0 / 6, 1.0 / 6, 0 },
	{ -3.0 / 6, 0, 3.0 / 6, 0 },
	{ 3.0 / 6, -6.0 / 6, 3.0 / 6, 0 },
	{ -1.0 / 6, 3.0 / 6, -3.0 / 6, 1.0 / 6 },
};

static const char *const spline_names[] = {
	[SWEEP_LINEAR] = "linear_spline", [SWEEP_B_SPLINE] = "b_spline",
	[SWEEP_CUBIC] = "cubic_spline",
};

/* ------------------------------------------------------ polynomials */

static cs_real peval(const cs_real *c, int n, cs_real x)
{
	return poly_eval(c, n, x);
}

/* out = a * b (degrees na, nb); out has room for na + nb + 1. */
static void pmul(const cs_real *a, int na, const cs_real *b, int nb,
		 cs_real *out)
{
	for (int i = 0; i <= na + nb; i++)
		out[i] = 0;
	for (int i = 0; i <= na; i++)
		for (int j = 0; j <= nb; j++)
			out[i + j] += a[i] * b[j];
}

/* out = c' (degree n - 1; 0 for a constant). */
static void pderiv(const cs_real *c, int n, cs_real *out)
{
	out[0] = 0;
	for (int i = 1; i <= n; i++)
		out[i - 1] = i * c[i];
}

/* The extreme values of the cubic c (degree deg) over [0, 1]. */
static void prange(const cs_real *c, int deg, cs_real *lo, cs_real *hi)
{
	cs_real d[SWEEP_DEG], x[SWEEP_DEG];
	pderiv(c, deg, d);
	int n = deg > 1 ? poly_roots(d, deg - 1, 0, 1, x) : 0;
	*lo = fmin(c[0], peval(c, deg, 1));
	*hi = fmax(c[0], peval(c, deg, 1));
	for (int i = 0; i < n; i++) {
		cs_real v = peval(c, deg, x[i]);
		*lo = fmin(*lo, v), *hi = fmax(*hi, v);
	}
}

/* ---------------------------------------------------------- pieces */

static size_t seg_count(const struct sc_object *o)
{
	return SW(o)->spline == SWEEP_LINEAR ? SW(o)->n - 1 : SW(o)->n - 3;
}

static cs_real axis_of(struct vec3 v, int a)
{
	return a == 0 ? v.x : a == 1 ? v.y : v.z;
}

/* The exact box of a piece's spheres: each axis's c(u) -+ r(u) over u. */
static struct aabb seg_box(const struct sweep_seg *g)
{
	cs_real lo[3], hi[3];
	for (int a = 0; a < 3; a++) {
		cs_real p[SWEEP_DEG + 1], m[SWEEP_DEG + 1], l, h;
		for (int k = 0; k <= g->deg; k++) {
			p[k] = axis_of(g->c[k], a) + g->r[k];
			m[k] = axis_of(g->c[k], a) - g->r[k];
		}
		prange(p, g->deg, &l, &h);
		lo[a] = l, hi[a] = h;
		prange(m, g->deg, &l, &h);
		lo[a] = fmin(lo[a], l), hi[a] = fmax(hi[a], h);
	}
	return (struct aabb){ v3(lo[0], lo[1], lo[2]), v3(hi[0], hi[1], hi[2]) };
}

/* Piece i of o's sweep. */
static void seg_make(const struct sc_object *o, size_t i, struct sweep_seg *g)
{
	const struct vec3 *c = SW(o)->c;
	const cs_real *r = SW(o)->r;
	if (SW(o)->spline == SWEEP_LINEAR) {
		g->deg = 1;
		g->c[0] = c[i], g->r[0] = r[i];
		g->c[1] = v3_sub(c[i + 1], c[i]), g->r[1] = r[i + 1] - r[i];
	} else {
		const cs_real (*m)[4] = SW(o)->spline == SWEEP_CUBIC ?
			catmull_rom : b_spline;
		g->deg = 3;
		for (int k = 0; k < 4; k++) {
			g->c[k] = v3(0, 0, 0), g->r[k] = 0;
			for (int j = 0; j < 4; j++) {
				g->c[k] = v3_madd(g->c[k], c[i + j], m[k][j]);
				g->r[k] += m[k][j] * r[i + j];
			}
		}
	}
	g->box = seg_box(g);
}

static struct vec3 seg_centre(const struct sweep_seg *g, cs_real u)
{
	struct vec3 p = g->c[g->deg];
	for (int k = g->deg - 1; k >= 0; k--)
		p = v3_madd(g->c[k], p, u);
	return p;
}

static struct vec3 seg_tangent(const struct sweep_seg *g, cs_real u)
{
	struct vec3 p = v3_scale(g->c[g->deg], g->deg);
	for (int k = g->deg - 1; k >= 1; k--)
		p = v3_madd(v3_scale(g->c[k], k), p, u);
	return p;
}

/* ---------------------------------------------------------- language */

/* sphere_sweep { SPLINE N, C1, R1, ..., CN, RN [tolerance D] } */
static void sweep_read(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	if (r->word(r, "linear_spline"))
		SW(o)->spline = SWEEP_LINEAR;
	else if (r->word(r, "b_spline"))
		SW(o)->spline = SWEEP_B_SPLINE;
	else if (r->word(r, "cubic_spline"))
		SW(o)->spline = SWEEP_CUBIC;
	else
		r->error_at(r, at, "sphere_sweep: linear_spline, b_spline or "
			    "cubic_spline expected");
	bool linear = SW(o)->spline == SWEEP_LINEAR;
	char msg[96];
	snprintf(msg, sizeof msg, "a %s needs at least %d spheres",
		 spline_names[SW(o)->spline], linear ? 2 : 4);
	int n = r->count(r, linear ? 2 : 4, msg);
	SW(o)->n = (size_t)n;
	SW(o)->c = r->alloc(r, (size_t)n * sizeof *SW(o)->c);
	SW(o)->r = r->alloc(r, (size_t)n * sizeof *SW(o)->r);
	for (int i = 0; i < n; i++) {
		SW(o)->c[i] = r->vector(r, "the centre of a sphere expected");
		SW(o)->r[i] = r->real(r, "the radius expected after the "
				      "centre");
	}
	SW(o)->tolerance = SWEEP_TOLERANCE;
	if (r->word(r, "tolerance"))
		SW(o)->tolerance = r->real(r, "tolerance: a float expected");
}

static bool sweep_extent(const struct sc_object *o, struct aabb *out)
{
	struct aabb b = aabb_empty();
	for (size_t i = 0; i < seg_count(o); i++) {
		struct sweep_seg g;
		seg_make(o, i, &g);
		b = aabb_union(b, g.box);
	}
	*out = b;
	return b.lo.x <= b.hi.x;
}

static void write_spheres(struct sc_writer *w, const struct sc_object *o,
			  const char *sep)
{
	for (size_t i = 0; i < SW(o)->n; i++) {
		w->vec3(w, SW(o)->c[i]);
		w->text(w, ", ");
		w->num(w, SW(o)->r[i]);
		if (i + 1 < SW(o)->n)
			w->text(w, sep);
		w->end_line(w);
	}
}

static void sweep_dump(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "%s spheres %zu tolerance ", spline_names[SW(o)->spline],
		 SW(o)->n);
	w->num(w, SW(o)->tolerance);
	w->end_line(w);
	write_spheres(w, o, "");
}

static void sweep_export(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "sphere_sweep { %s %zu,", spline_names[SW(o)->spline],
		 SW(o)->n);
	w->end_line(w);
	w->nest(w, 1);
	write_spheres(w, o, ",");
	w->text(w, "tolerance ");
	w->num(w, SW(o)->tolerance);
	w->end_line(w);
}

/* ---------------------------------------------------------- geometry */

static bool sweep_init(struct shape *s, const struct sc_object *o,
		       struct arena *arena)
{
	size_t n = seg_count(o);
	struct sweep_seg *g = ARENA_ARRAY(arena, struct sweep_seg, n);
	struct aabb box = aabb_empty();
	cs_real along = 0;
	bool thick = false;
	for (size_t i = 0; i < n; i++) {
		seg_make(o, i, &g[i]);
		g[i].along = along;
		along += v3_length(v3_sub(seg_centre(&g[i], 1), g[i].c[0]));
		box = aabb_union(box, g[i].box);
		for (int k = 0; k <= g[i].deg; k++)
			thick = thick || g[i].r[k] != 0;
	}
	data(s)->seg = g;
	data(s)->nseg = n;
	data(s)->tolerance = SW(o)->tolerance;
	data(s)->box = box;
	return thick;
}

/* Whether the line (o, u) meets the box (slabs, the whole line). */
static bool line_meets(struct aabb b, struct vec3 o, struct vec3 u)
{
	cs_real lo = -HUGE_VAL, hi = HUGE_VAL;
	for (int a = 0; a < 3; a++) {
		cs_real oa = axis_of(o, a), ua = axis_of(u, a);
		cs_real l = axis_of(b.lo, a), h = axis_of(b.hi, a);
		if (ua == 0) {
			if (oa < l || oa > h)
				return false;
			continue;
		}
		cs_real t0 = (l - oa) / ua, t1 = (h - oa) / ua;
		lo = fmax(lo, fmin(t0, t1));
		hi = fmin(hi, fmax(t0, t1));
	}
	return lo <= hi;
}

/* One piece's stretch of the ray's inside: s from lo to hi (distances
 * along the unit direction from the ray's origin), its ends on S(ulo)
 * and S(uhi) of piece seg. */
struct sweep_span {
	cs_real lo, hi, ulo, uhi;
	size_t seg_lo, seg_hi;
};

struct span_list {
	struct sweep_span *v;
	size_t n, cap;
	struct sweep_span stack[SWEEP_STACK];
};

static void spans_add(struct span_list *l, struct sweep_span sp)
{
	if (l->n == l->cap) {
		size_t cap = 2 * l->cap;
		struct sweep_span *v = cs_realloc(l->v == l->stack ? NULL : l->v,
						  cap * sizeof *v);
		if (l->v == l->stack)
			for (size_t i = 0; i < l->n; i++)
				v[i] = l->stack[i];
		l->v = v, l->cap = cap;
	}
	l->v[l->n++] = sp;
}

/* A piece's polynomials along the ray from o' (near the piece) with unit
 * direction u: b(u) = u . (o' - c(u)) and D(u) = b^2 - |o' - c|^2 + r^2,
 * each with its degree. */
struct seg_polys {
	cs_real b[SWEEP_DEG + 1], d[2 * SWEEP_DEG + 1];
	int nb, nd;
};

static void seg_polys(const struct sweep_seg *g, struct vec3 o, struct vec3 u,
		      struct seg_polys *q)
{
	int k = g->deg;
	cs_real w[3][SWEEP_DEG + 1];
	for (int j = 0; j <= k; j++) {
		struct vec3 c = j == 0 ? v3_sub(o, g->c[0]) : v3_scale(g->c[j], -1);
		w[0][j] = c.x, w[1][j] = c.y, w[2][j] = c.z;
		q->b[j] = v3_dot(u, c);
	}
	cs_real sq[2 * SWEEP_DEG + 1], tmp[2 * SWEEP_DEG + 1];
	pmul(q->b, k, q->b, k, q->d);
	for (int a = 0; a < 3; a++) {
		pmul(w[a], k, w[a], k, sq);
		for (int i = 0; i <= 2 * k; i++)
			q->d[i] -= sq[i];
	}
	pmul(g->r, k, g->r, k, tmp);
	for (int i = 0; i <= 2 * k; i++)
		q->d[i] += tmp[i];
	q->nb = k, q->nd = 2 * k;
}

/* The ends of S(u)'s interval along the ray. */
static void seg_ends(const struct seg_polys *q, cs_real u, cs_real *lo,
		     cs_real *hi)
{
	cs_real b = peval(q->b, q->nb, u);
	cs_real h = sqrt(fmax(0.0, peval(q->d, q->nd, u)));
	*lo = -b - h, *hi = -b + h;
}

/* The ranges of u where S(u) meets the line, cut at D's roots, in cut
 * (0 and 1 included); returns how many cuts, 0 when S(u) never meets it. */
static int meet_ranges(const struct seg_polys *q, cs_real *cut)
{
	int ncut = 0;
	bool meets = false;
	cut[ncut++] = 0;
	ncut += poly_roots(q->d, q->nd, 0, 1, cut + 1);
	cut[ncut++] = 1;
	for (int c = 0; c + 1 < ncut && !meets; c++)
		meets = cut[c + 1] > cut[c] &&
			peval(q->d, q->nd, 0.5 * (cut[c] + cut[c + 1])) >= 0;
	return meets ? ncut : 0;
}

/* Where an end of S(u)'s interval is stationary: the roots in [0, 1] of
 * D'^2 - 4 b'^2 D (degree 4 deg - 2), in stat; returns how many. */
static int stationary(const struct seg_polys *q, cs_real *stat)
{
	cs_real dd[2 * SWEEP_DEG], db[SWEEP_DEG], t1[4 * SWEEP_DEG],
		t2[4 * SWEEP_DEG], tan[4 * SWEEP_DEG - 1];
	pderiv(q->d, q->nd, dd);
	pderiv(q->b, q->nb, db);
	pmul(dd, q->nd - 1, dd, q->nd - 1, t1);
	pmul(db, q->nb - 1, db, q->nb - 1, tan);
	pmul(tan, 2 * q->nb - 2, q->d, q->nd, t2);
	int n = 2 * q->nd - 2;
	for (int j = 0; j <= n; j++)
		tan[j] = t1[j] - 4 * t2[j];
	return poly_roots(tan, n, 0, 1, stat);
}

/* The union of the intervals of S(u) for u in [a, b], where D >= 0: from
 * the least lower end to the greatest upper one, at a, b or a stationary
 * u between; false when it is empty. */
static bool range_span(const struct seg_polys *q, cs_real a, cs_real b,
		       const cs_real *stat, int nstat, struct sweep_span *sp)
{
	cs_real cand[4 * SWEEP_DEG];
	int nc = 0;
	cand[nc++] = a, cand[nc++] = b;
	for (int k = 0; k < nstat; k++)
		if (stat[k] > a && stat[k] < b)
			cand[nc++] = stat[k];
	sp->lo = HUGE_VAL, sp->hi = -HUGE_VAL;
	for (int k = 0; k < nc; k++) {
		cs_real lo, hi;
		seg_ends(q, cand[k], &lo, &hi);
		if (lo < sp->lo)
			sp->lo = lo, sp->ulo = cand[k];
		if (hi > sp->hi)
			sp->hi = hi, sp->uhi = cand[k];
	}
	return sp->hi > sp->lo;
}

/* The spans of piece i of the ray (o, u), s measured from o. */
static void seg_spans(const struct sweep_seg *g, size_t i, struct vec3 o,
		      struct vec3 u, struct span_list *l)
{
	if (!line_meets(g->box, o, u))
		return;
	/* from the point of the line nearest the piece's box centre, so the
	 * coefficients are of the piece's size */
	struct vec3 mid = v3_scale(v3_add(g->box.lo, g->box.hi), 0.5);
	cs_real s0 = v3_dot(v3_sub(mid, o), u);
	struct seg_polys q;
	seg_polys(g, v3_madd(o, u, s0), u, &q);
	cs_real cut[2 * SWEEP_DEG + 2], stat[4 * SWEEP_DEG - 2];
	int ncut = meet_ranges(&q, cut);
	if (ncut == 0)
		return;
	int nstat = stationary(&q, stat);
	for (int c = 0; c + 1 < ncut; c++) {
		cs_real a = cut[c], b = cut[c + 1];
		struct sweep_span sp = { .seg_lo = i, .seg_hi = i };
		if (!(b > a) || peval(q.d, q.nd, 0.5 * (a + b)) < 0 ||
		    !range_span(&q, a, b, stat, nstat, &sp))
			continue;
		sp.lo += s0, sp.hi += s0;
		spans_add(l, sp);
	}
}

static int span_order(const void *a, const void *b)
{
	const struct sweep_span *x = a, *y = b;
	return (x->lo > y->lo) - (x->lo < y->lo);
}

/* A hit at s on S(u) of piece g, for the ray (org, dir) with dir = len u. */
static void fill_hit(const struct sweep_data *d, const struct geom_ray *r,
		     cs_real len, cs_real s, cs_real u, size_t seg,
		     struct geom_hit *h)
{
	const struct sweep_seg *g = &d->seg[seg];
	h->t = s / len;
	struct vec3 c = seg_centre(g, u);
	cs_real rad = fabs(peval(g->r, g->deg, u));
	h->n = v3_sub(v3_madd(r->org, r->dir, h->t), c);
	/* the point on the sphere, its error relative to its own size */
	cs_real nl = v3_length(h->n);
	h->p = nl > 0 ? v3_madd(c, h->n, rad / nl) :
		v3_madd(r->org, r->dir, h->t);
	h->face = (uint32_t)seg;
	h->local = h->p;
	/* the chart: along the chords, and about the tangent */
	struct vec3 tng = seg_tangent(g, u), e1, e2;
	cs_real tl = v3_length(tng);
	if (!(tl > 0))
		tng = v3(0, 1, 0), tl = 1;
	geom_basis(v3_scale(tng, 1 / tl), &e1, &e2);
	cs_real chord = v3_length(v3_sub(seg_centre(g, 1), g->c[0]));
	h->uv = (struct vec2){ g->along + u * chord,
			       atan2(v3_dot(h->n, e2), v3_dot(h->n, e1)) * rad };
}

static bool sweep_intersect(const struct shape *s, const struct geom_ray *r,
			    struct geom_hit *h)
{
	const struct sweep_data *d = data(s);
	cs_real len = v3_length(r->dir);
	if (!(len > 0) || !line_meets(d->box, r->org, r->dir))
		return false;
	struct vec3 u = v3_scale(r->dir, 1 / len);
	struct span_list l = { .cap = SWEEP_STACK };
	l.v = l.stack;
	for (size_t i = 0; i < d->nseg; i++)
		seg_spans(&d->seg[i], i, r->org, u, &l);
	qsort(l.v, l.n, sizeof *l.v, span_order);
	/* merged, the spans are the ray's inside; their ends its hits, but
	 * for those nearer than the tolerance in world lengths (POV-Ray's
	 * Depth_Tolerance) */
	struct vec3 wdir = s->has_xf ? xf_dir(&s->xf.fwd, r->dir) : r->dir;
	cs_real wlen = v3_length(wdir);
	cs_real tmin = wlen > 0 ? fmax(r->tmin, d->tolerance / wlen) : r->tmin;
	bool found = false;
	for (size_t i = 0; i < l.n && !found;) {
		struct sweep_span m = l.v[i++];
		while (i < l.n && l.v[i].lo <= m.hi) {
			if (l.v[i].hi > m.hi)
				m.hi = l.v[i].hi, m.uhi = l.v[i].uhi,
				m.seg_hi = l.v[i].seg_hi;
			i++;
		}
		if (m.lo / len > tmin && m.lo / len < r->tmax) {
			fill_hit(d, r, len, m.lo, m.ulo, m.seg_lo, h);
			found = true;
		} else if (m.hi / len > tmin && m.hi / len < r->tmax) {
			fill_hit(d, r, len, m.hi, m.uhi, m.seg_hi, h);
			found = true;
		}
	}
	if (l.v != l.stack)
		cs_free(l.v);
	return found;
}

static bool sweep_inside(const struct shape *s, struct vec3 p)
{
	const struct sweep_data *d = data(s);
	for (size_t i = 0; i < d->nseg; i++) {
		const struct sweep_seg *g = &d->seg[i];
		if (p.x < g->box.lo.x || p.x > g->box.hi.x ||
		    p.y < g->box.lo.y || p.y > g->box.hi.y ||
		    p.z < g->box.lo.z || p.z > g->box.hi.z)
			continue;
		/* G(u) = |p - c(u)|^2 - r(u)^2, least at u = 0, 1 or G' = 0 */
		struct seg_polys q;
		seg_polys(g, p, v3(0, 0, 0), &q);
		cs_real gd[2 * SWEEP_DEG], x[2 * SWEEP_DEG];
		pderiv(q.d, q.nd, gd);
		int n = poly_roots(gd, q.nd - 1, 0, 1, x);
		x[n++] = 0, x[n++] = 1;
		for (int k = 0; k < n; k++)
			if (peval(q.d, q.nd, x[k]) > 0)	/* -G > 0 */
				return true;
	}
	return false;
}

static struct aabb sweep_bounds(const struct shape *s)
{
	return data(s)->box;
}

static const struct shape_ops sweep_shape = {
	.init = sweep_init,
	.intersect = sweep_intersect,
	.inside = sweep_inside,
	.bounds = sweep_bounds,
};

static const struct sc_kind_word sweep_words[] = {
	{ "tolerance", SC_WORD_VECTOR, "Sphere Sweep" },
};

const struct sc_kind sphere_sweep_kind = {
	.name = "sphere_sweep",
	.kind = OBJ_SPHERE_SWEEP,
	.read = sweep_read,
	.extent = sweep_extent,
	.dump = sweep_dump,
	.export_pov = sweep_export,
	.shape = &sweep_shape,
	.words = sweep_words,
	.nwords = sizeof sweep_words / sizeof sweep_words[0],
};
