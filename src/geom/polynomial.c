/*
 * polynomial.c: POV-Ray's algebraic surfaces, the points where a
 * polynomial f(x, y, z) of order 2 to 6 is zero: poly { N, <c...> },
 * cubic { <20 c> }, quartic { <35 c> } and quadric { <A, B, C>, <D, E, F>,
 * <G, H, I>, J }, all one kind.  The coefficients are in POV-Ray's order:
 * x's power falling, then y's, then z's, every term of total order at most
 * N (quartic: x^4, x^3 y, x^3 z, x^3, x^2 y^2, ..., z, 1).  f < 0 is the
 * inside, as in POV-Ray, and the normal is f's gradient.
 *
 * Analytic: along the ray, f is a polynomial of order N in the distance,
 * expanded from the point of the ray nearest the origin (which keeps its
 * coefficients of the order of the surface's) and solved by poly_roots,
 * whose bracketed Newton steps polish every root.  The surface is
 * unbounded in general (as in POV-Ray: bounded_by is a hint); rays are
 * solved out to POLY_FAR.
 */
#include "cscene.h"

#include <math.h>
#include <stdio.h>

#include "geom/geom.h"

/* How far from the nearest point of the ray to the origin roots are
 * sought, in shape-space lengths. */
#define POLY_FAR 1e7

/* Points where f is below this are inside (POV-Ray's INSIDE_TOLERANCE). */
#define POLY_INSIDE_TOLERANCE 1e-6

struct poly_term {
	unsigned char i, j, k;	/* powers of x, y and z */
};

struct poly_data {
	int order;
	size_t nterms;
	const cs_real *coef;
	const struct poly_term *terms;
};
_Static_assert(sizeof(struct poly_data) <= SHAPE_DATA_BYTES, "room");

static struct poly_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* (n+1)(n+2)(n+3)/6 terms for order n. */
static size_t term_count(int order)
{
	return (size_t)(order + 1) * (order + 2) * (order + 3) / 6;
}

/* The terms of order at most n in POV-Ray's order into t. */
static void list_terms(int order, struct poly_term *t)
{
	size_t m = 0;
	for (int i = order; i >= 0; i--)
		for (int j = order - i; j >= 0; j--)
			for (int k = order - i - j; k >= 0; k--)
				t[m++] = (struct poly_term){ (unsigned char)i,
					(unsigned char)j, (unsigned char)k };
}

/* ---------------------------------------------------------- language */

/* poly { N, <c...> } */
static void poly_read(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	cs_real order = r->real(r, "the order expected");
	if (!(order >= 2 && order <= POLY_MAX_DEGREE) || order != floor(order))
		r->error_at(r, at, "poly: the order must be an integer from 2 "
			    "to %d", POLY_MAX_DEGREE);
	o->u.poly.order = (int)order;
	size_t n = term_count((int)order);
	o->u.poly.coef = r->alloc(r, n * sizeof *o->u.poly.coef);
	char msg[64];
	snprintf(msg, sizeof msg, "%zu coefficients expected", n);
	r->floats(r, o->u.poly.coef, n, msg);
}

static void read_order(struct sc_reader *r, struct sc_object *o, int order,
		       const char *msg)
{
	size_t n = term_count(order);
	o->u.poly.order = order;
	o->u.poly.coef = r->alloc(r, n * sizeof *o->u.poly.coef);
	r->floats(r, o->u.poly.coef, n, msg);
}

static void cubic_read(struct sc_reader *r, struct sc_object *o)
{
	read_order(r, o, 3, "20 coefficients expected");
}

static void quartic_read(struct sc_reader *r, struct sc_object *o)
{
	read_order(r, o, 4, "35 coefficients expected");
}

/* quadric { <A, B, C>, <D, E, F>, <G, H, I>, J }: A x^2 + B y^2 + C z^2 +
 * D xy + E xz + F yz + G x + H y + I z + J, as order 2's ten terms
 * x^2, xy, xz, x, y^2, yz, y, z^2, z, 1. */
static void quadric_read(struct sc_reader *r, struct sc_object *o)
{
	struct vec3 sq = r->vector(r, "<A, B, C> expected");
	struct vec3 mixed = r->vector(r, "<D, E, F> expected");
	struct vec3 lin = r->vector(r, "<G, H, I> expected");
	cs_real j = r->real(r, "the constant J expected");
	cs_real *c = r->alloc(r, 10 * sizeof *c);
	const cs_real v[10] = { sq.x, mixed.x, mixed.y, lin.x, sq.y,
				mixed.z, lin.y, sq.z, lin.z, j };
	for (int i = 0; i < 10; i++)
		c[i] = v[i];
	o->u.poly.order = 2;
	o->u.poly.coef = c;
}

static void poly_dump(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "order %d", o->u.poly.order);
	w->end_line(w);
	w->text(w, "coefficients");
	size_t n = term_count(o->u.poly.order);
	for (size_t i = 0; i < n; i++) {
		w->text(w, " ");
		w->num(w, o->u.poly.coef[i]);
	}
	w->end_line(w);
}

static void poly_export(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "poly { %d, <", o->u.poly.order);
	size_t n = term_count(o->u.poly.order);
	for (size_t i = 0; i < n; i++) {
		if (i)
			w->text(w, ", ");
		w->num(w, o->u.poly.coef[i]);
	}
	w->text(w, ">");
	w->end_line(w);
	w->nest(w, 1);
	/* POV-Ray's default solver loses roots cscene finds */
	w->text(w, "sturm");
	w->end_line(w);
}

/* ---------------------------------------------------------- geometry */

static bool poly_init(struct shape *s, const struct sc_object *o,
		      struct arena *arena)
{
	struct poly_data *d = data(s);
	d->order = o->u.poly.order;
	d->nterms = term_count(d->order);
	d->coef = o->u.poly.coef;
	struct poly_term *t = ARENA_ARRAY(arena, struct poly_term, d->nterms);
	list_terms(d->order, t);
	d->terms = t;
	for (size_t i = 0; i < d->nterms; i++)
		if (d->coef[i] != 0)
			return true;
	return false;
}

/* pw[m][0..m]: the coefficients of (a + b s)^m, for m up to n. */
static void linear_powers(cs_real a, cs_real b, int n,
			  cs_real pw[][POLY_MAX_DEGREE + 1])
{
	pw[0][0] = 1;
	for (int m = 1; m <= n; m++)
		for (int e = 0; e <= m; e++)
			pw[m][e] = (e < m ? a * pw[m - 1][e] : 0) +
				   (e > 0 ? b * pw[m - 1][e - 1] : 0);
}

/* q[0..n]: f(o + s u) as a polynomial in s. */
static void along_ray(const struct poly_data *d, struct vec3 o, struct vec3 u,
		      cs_real *q)
{
	int n = d->order;
	cs_real px[POLY_MAX_DEGREE + 1][POLY_MAX_DEGREE + 1];
	cs_real py[POLY_MAX_DEGREE + 1][POLY_MAX_DEGREE + 1];
	cs_real pz[POLY_MAX_DEGREE + 1][POLY_MAX_DEGREE + 1];
	linear_powers(o.x, u.x, n, px);
	linear_powers(o.y, u.y, n, py);
	linear_powers(o.z, u.z, n, pz);
	for (int e = 0; e <= n; e++)
		q[e] = 0;
	for (size_t m = 0; m < d->nterms; m++) {
		cs_real c = d->coef[m];
		if (c == 0)
			continue;
		struct poly_term t = d->terms[m];
		cs_real xy[POLY_MAX_DEGREE + 1] = { 0 };
		for (int a = 0; a <= t.i; a++)
			for (int b = 0; b <= t.j; b++)
				xy[a + b] += px[t.i][a] * py[t.j][b];
		for (int ab = 0; ab <= t.i + t.j; ab++)
			for (int k = 0; k <= t.k; k++)
				q[ab + k] += c * xy[ab] * pz[t.k][k];
	}
}

static cs_real ipow(cs_real x, int e)
{
	cs_real r = 1;
	while (e-- > 0)
		r *= x;
	return r;
}

static cs_real poly_value(const struct poly_data *d, struct vec3 p)
{
	cs_real f = 0;
	for (size_t m = 0; m < d->nterms; m++) {
		struct poly_term t = d->terms[m];
		f += d->coef[m] * ipow(p.x, t.i) * ipow(p.y, t.j) *
		     ipow(p.z, t.k);
	}
	return f;
}

static struct vec3 poly_gradient(const struct poly_data *d, struct vec3 p)
{
	struct vec3 g = v3(0, 0, 0);
	for (size_t m = 0; m < d->nterms; m++) {
		struct poly_term t = d->terms[m];
		cs_real c = d->coef[m];
		cs_real x = ipow(p.x, t.i), y = ipow(p.y, t.j);
		cs_real z = ipow(p.z, t.k);
		if (t.i)
			g.x += c * t.i * ipow(p.x, t.i - 1) * y * z;
		if (t.j)
			g.y += c * t.j * x * ipow(p.y, t.j - 1) * z;
		if (t.k)
			g.z += c * t.k * x * y * ipow(p.z, t.k - 1);
	}
	return g;
}

static bool poly_intersect(const struct shape *s, const struct geom_ray *r,
			   struct geom_hit *h)
{
	const struct poly_data *d = data(s);
	cs_real dlen = v3_length(r->dir);
	if (!(dlen > 0))
		return false;
	struct vec3 u = v3_scale(r->dir, 1 / dlen);
	cs_real s0 = -v3_dot(r->org, u);
	struct vec3 o = v3_madd(r->org, u, s0);
	/* the roots do not depend on tmin and tmax, so that asking again
	 * from a root skips it */
	cs_real q[POLY_MAX_DEGREE + 1], x[POLY_MAX_DEGREE];
	along_ray(d, o, u, q);
	int n = poly_roots(q, d->order, -POLY_FAR, POLY_FAR, x);
	for (int i = 0; i < n; i++) {
		cs_real t = (x[i] + s0) / dlen;
		if (!(t > r->tmin) || !(t < r->tmax))
			continue;
		struct vec3 p = v3_madd(o, u, x[i]);
		struct vec3 g = poly_gradient(d, p);
		if (!(v3_dot(g, g) > 0))
			g = v3_neg(u);	/* a singular point: face the ray */
		h->t = t;
		h->p = p;
		h->n = g;
		h->face = 0;
		h->local = p;
		return true;
	}
	return false;
}

/* No natural chart: the shape-space point's x and z. */
static struct vec2 poly_chart(const struct shape *s, const struct geom_hit *h)
{
	(void)s;
	return (struct vec2){ h->local.x, h->local.z };
}

static bool poly_inside(const struct shape *s, struct vec3 p)
{
	return poly_value(data(s), p) < POLY_INSIDE_TOLERANCE;
}

static const struct shape_ops poly_shape = {
	.init = poly_init,
	.intersect = poly_intersect,
	.chart = poly_chart,
	.inside = poly_inside,
};

/* unbounded: no extent (POV-Ray's polys are, bounded_by is a hint) */
const struct sc_kind poly_kind = {
	.name = "poly",
	.kind = OBJ_POLY,
	.read = poly_read,
	.sturm = true,
	.dump = poly_dump,
	.export_pov = poly_export,
	.shape = &poly_shape,
};

const struct sc_kind cubic_kind = {
	.name = "cubic",
	.kind = OBJ_POLY,
	.read = cubic_read,
	.sturm = true,
	.dump = poly_dump,
	.export_pov = poly_export,
	.shape = &poly_shape,
};

const struct sc_kind quartic_kind = {
	.name = "quartic",
	.kind = OBJ_POLY,
	.read = quartic_read,
	.sturm = true,
	.dump = poly_dump,
	.export_pov = poly_export,
	.shape = &poly_shape,
};

const struct sc_kind quadric_kind = {
	.name = "quadric",
	.kind = OBJ_POLY,
	.read = quadric_read,
	.dump = poly_dump,
	.export_pov = poly_export,
	.shape = &poly_shape,
};
