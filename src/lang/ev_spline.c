/*
 * ev_spline.c: POV-Ray's spline { } values and their calls S(t).  A
 * spline is its kind and its entries (t, value), sorted by t; a value is
 * a float (every component) or a vector of 2 to 5 components (padded with
 * zeros), as POV-Ray reads them.  spline { S ... } copies S and adds
 * entries; an entry whose t is already there is ignored, as in POV-Ray.
 * Its evaluation is scene/fn_spline.c's, shared with spline functions.
 */
#include "cscene.h"

#include <string.h>

#include "lang/ev.h"
#include "scene/fn.h"

/* The kind a spline keyword names, or -1. */
static int kind_of(enum kw k)
{
	switch (k) {
	case KW_LINEAR_SPLINE: return FN_SPLINE_LINEAR;
	case KW_QUADRATIC_SPLINE: return FN_SPLINE_QUADRATIC;
	case KW_CUBIC_SPLINE: return FN_SPLINE_CUBIC;
	case KW_NATURAL_SPLINE: return FN_SPLINE_NATURAL;
	default: return -1;
	}
}

/* Adds (t, v) in order, unless t is there already. */
static void add_entry(struct ev *E, struct fn_spline *s, double t,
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
static void natural_d2(struct ev *E, struct fn_spline *s)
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
	struct fn_spline *s = ARENA_NEW(E->perm, struct fn_spline);
	s->kind = FN_SPLINE_LINEAR;
	s->dims = 0;
	size_t cap = 0;
	const struct item *it = cur_peek(&c);
	if (it && it->kind == IT_VALUE && it->val.type == VT_SPLINE) {
		const struct fn_spline *src = it->val.u.p;
		c.i++;
		s->kind = src->kind;
		s->dims = src->dims;
		for (size_t i = 0; i < src->n; i++)
			add_entry(E, s, src->t[i], src->v[i], &cap);
	}
	it = cur_peek(&c);
	if (it && it->kind == IT_KEYWORD && kind_of(it->kw) >= 0) {
		s->kind = (enum fn_spline_kind)kind_of(it->kw);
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
	if (s->kind == FN_SPLINE_NATURAL && s->n >= 3)
		natural_d2(E, s);
	return value_ptr(VT_SPLINE, s);
}

struct value ev_call_spline(struct ev *E, const struct ast *call,
			    const struct fn_spline *s)
{
	int n = call->list ? (int)call->list->n : 0;
	if (n != 1)
		ev_error(E, call->span, E->frame, "spline '%s' takes one "
			 "argument, %d given", call->str, n);
	double v[5];
	fn_spline_at(s, ev_float(E, call->list->v[0], "spline parameter"), v);
	return value_vector(s->dims, v);
}
