/*
 * ev_spline.c: POV-Ray's spline { } values and their calls S(t).  A
 * spline is its kind and its entries (t, value), sorted by t; a value is
 * a float (every component) or a vector of 2 to 5 components (padded with
 * zeros), as POV-Ray reads them.  spline { S ... } copies S and adds
 * entries; an entry whose t is already there is ignored, as in POV-Ray.
 * Outside its range a spline holds its end values.  The kinds, as
 * POV-Ray 3.7 evaluates them (checked against its output, tests/eval/
 * splines.csc):
 *   linear_spline     straight pieces between the entries;
 *   quadratic_spline  on each piece the parabola through its two ends
 *                     and the entry before it (after it, on the first);
 *   cubic_spline      Hermite pieces whose tangent at an entry is the
 *                     mean of the slopes either side; the first and the
 *                     last entry only shape the curve, which runs from
 *                     the second to the last but one;
 *   natural_spline    the cubic through every entry whose second
 *                     derivative is 0 at both ends.
 */
#include "cscene.h"

#include <string.h>

#include "lang/ev.h"

struct ev_spline {
	enum kw kind;		/* KW_LINEAR_SPLINE ... KW_NATURAL_SPLINE */
	size_t n;
	double *t;
	double (*v)[5];
	int dims;		/* of the values it gives: the longest vector's */
	double (*d2)[5];	/* natural: second derivatives, once made */
};

static bool is_kind(enum kw k)
{
	return k == KW_LINEAR_SPLINE || k == KW_QUADRATIC_SPLINE ||
	       k == KW_CUBIC_SPLINE || k == KW_NATURAL_SPLINE;
}

/* Adds (t, v) in order, unless t is there already. */
static void add_entry(struct ev *E, struct ev_spline *s, double t,
		      const double v[5], size_t *cap)
{
	size_t i = 0;
	while (i < s->n && s->t[i] < t)
		i++;
	if (i < s->n && s->t[i] == t)
		return;
	if (s->n == *cap) {
		size_t c = *cap ? *cap * 2 : 8;
		double *nt = ARENA_ARRAY(E->perm, double, c);
		double (*nv)[5] = arena_alloc(E->perm, c * sizeof *nv);
		if (s->n) {
			memcpy(nt, s->t, s->n * sizeof *nt);
			memcpy(nv, s->v, s->n * sizeof *nv);
		}
		s->t = nt, s->v = nv, *cap = c;
	}
	memmove(&s->t[i + 1], &s->t[i], (s->n - i) * sizeof *s->t);
	memmove(&s->v[i + 1], &s->v[i], (s->n - i) * sizeof *s->v);
	s->t[i] = t;
	memcpy(s->v[i], v, sizeof s->v[i]);
	s->n++;
}

/* The second derivatives of the natural spline through component c
 * (the tridiagonal system of Numerical Recipes' spline()). */
static void natural_d2(struct ev *E, struct ev_spline *s)
{
	size_t n = s->n;
	s->d2 = arena_alloc(E->perm, n * sizeof *s->d2);
	double *u = ARENA_ARRAY(&E->scratch, double, n);
	for (int c = 0; c < 5; c++) {
		s->d2[0][c] = u[0] = 0;
		for (size_t i = 1; i + 1 < n; i++) {
			double sig = (s->t[i] - s->t[i - 1]) /
				     (s->t[i + 1] - s->t[i - 1]);
			double p = sig * s->d2[i - 1][c] + 2;
			s->d2[i][c] = (sig - 1) / p;
			double dy = (s->v[i + 1][c] - s->v[i][c]) /
				    (s->t[i + 1] - s->t[i]) -
				    (s->v[i][c] - s->v[i - 1][c]) /
				    (s->t[i] - s->t[i - 1]);
			u[i] = (6 * dy / (s->t[i + 1] - s->t[i - 1]) -
				sig * u[i - 1]) / p;
		}
		s->d2[n - 1][c] = 0;
		for (size_t i = n - 1; i-- > 0;)
			s->d2[i][c] = s->d2[i][c] * s->d2[i + 1][c] + u[i];
	}
}

/* spline { [S] [kind] t, v [,] t, v ... } */
struct value ev_spline(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "spline");
	struct ev_spline *s = ARENA_NEW(E->perm, struct ev_spline);
	s->kind = KW_LINEAR_SPLINE;
	s->dims = 0;
	size_t cap = 0;
	const struct item *it = cur_peek(&c);
	if (it && it->kind == IT_VALUE && it->val.type == VT_SPLINE) {
		const struct ev_spline *src = it->val.u.p;
		c.i++;
		s->kind = src->kind;
		s->dims = src->dims;
		for (size_t i = 0; i < src->n; i++)
			add_entry(E, s, src->t[i], src->v[i], &cap);
	}
	it = cur_peek(&c);
	if (it && it->kind == IT_KEYWORD && is_kind(it->kw)) {
		s->kind = it->kw;
		c.i++;
	}
	while (!cur_done(&c)) {
		double t = cur_float(&c, "the entry's parameter expected");
		it = cur_peek(&c);
		if (!it || it->kind != IT_VALUE ||
		    (it->val.type != VT_FLOAT && it->val.type != VT_VECTOR))
			cur_missing(&c, "the entry's value (a float or a vector) "
				    "expected");
		double v[5];
		value_promote(&it->val, 5, v);
		if (it->val.type == VT_VECTOR && it->val.n > s->dims)
			s->dims = it->val.n;
		c.i++;
		add_entry(E, s, t, v, &cap);
	}
	if (s->n == 0)
		ev_error_item(E, blk, "spline: no entries");
	if (s->dims == 0)
		s->dims = 3;
	if (s->kind == KW_NATURAL_SPLINE && s->n >= 3)
		natural_d2(E, s);
	return value_ptr(VT_SPLINE, s);
}

/* Lagrange's parabola through entries a, a+1, a+2 at t, component k. */
static double parabola(const struct ev_spline *s, size_t a, double t, int k)
{
	double r = 0;
	for (size_t i = a; i < a + 3; i++) {
		double w = 1;
		for (size_t j = a; j < a + 3; j++)
			if (j != i)
				w *= (t - s->t[j]) / (s->t[i] - s->t[j]);
		r += w * s->v[i][k];
	}
	return r;
}

/* The slope of component k at entry i: the mean of the secants. */
static double tangent(const struct ev_spline *s, size_t i, int k)
{
	double a = (s->v[i][k] - s->v[i - 1][k]) / (s->t[i] - s->t[i - 1]);
	double b = (s->v[i + 1][k] - s->v[i][k]) / (s->t[i + 1] - s->t[i]);
	return (a + b) / 2;
}

/* The piece i (t[i] <= t < t[i+1]) at t, component k. */
static double piece(const struct ev_spline *s, size_t i, double t, int k)
{
	double h = s->t[i + 1] - s->t[i], u = (t - s->t[i]) / h;
	const double *p = s->v[i], *q = s->v[i + 1];
	switch (s->kind) {
	case KW_QUADRATIC_SPLINE:
		if (s->n < 3)
			break;
		return parabola(s, i == 0 ? 0 : i - 1, t, k);
	case KW_CUBIC_SPLINE: {
		double m0 = tangent(s, i, k) * h, m1 = tangent(s, i + 1, k) * h;
		double u2 = u * u, u3 = u2 * u;
		return p[k] * (2 * u3 - 3 * u2 + 1) + m0 * (u3 - 2 * u2 + u) +
		       q[k] * (-2 * u3 + 3 * u2) + m1 * (u3 - u2);
	}
	case KW_NATURAL_SPLINE: {
		if (!s->d2)
			break;
		double a = 1 - u, b = u;
		return a * p[k] + b * q[k] +
		       ((a * a * a - a) * s->d2[i][k] +
			(b * b * b - b) * s->d2[i + 1][k]) * h * h / 6;
	}
	default:
		break;
	}
	return p[k] + (q[k] - p[k]) * u;
}

struct value ev_spline_at(const struct ev_spline *s, double t)
{
	/* the range: a cubic's runs from its second entry to the last but
	 * one (all of it with fewer than four) */
	size_t lo = 0, hi = s->n - 1;
	if (s->kind == KW_CUBIC_SPLINE && s->n >= 4)
		lo = 1, hi = s->n - 2;
	double v[5];
	if (t <= s->t[lo] || lo == hi) {
		memcpy(v, s->v[t <= s->t[lo] ? lo : hi], sizeof v);
	} else if (t >= s->t[hi]) {
		memcpy(v, s->v[hi], sizeof v);
	} else {
		size_t i = lo;
		while (i + 1 < hi && s->t[i + 1] <= t)
			i++;
		const struct ev_spline *use = s;
		struct ev_spline linear;
		if (s->kind == KW_CUBIC_SPLINE && s->n < 4) {
			linear = *s;
			linear.kind = KW_LINEAR_SPLINE;
			use = &linear;
		}
		for (int k = 0; k < 5; k++)
			v[k] = piece(use, i, t, k);
	}
	return value_vector(s->dims, v);
}

struct value ev_call_spline(struct ev *E, const struct ast *call,
			    const struct ev_spline *s)
{
	int n = call->list ? (int)call->list->n : 0;
	if (n != 1)
		ev_error(E, call->span, E->frame, "spline '%s' takes one "
			 "argument, %d given", call->str, n);
	return ev_spline_at(s, ev_float(E, call->list->v[0], "spline "
					"parameter"));
}
