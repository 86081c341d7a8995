/*
 * fn_spline.c: evaluating POV-Ray's splines (scene/fn.h), for S(t) in the
 * scene language and for spline functions, which patterns run.  The
 * kinds, as POV-Ray 3.7 evaluates them (checked against its output,
 * tests/eval/splines.csc):
 *   linear     straight pieces between the entries;
 *   quadratic  on each piece the parabola through its two ends and the
 *              entry before it (after it, on the first);
 *   cubic      Hermite pieces whose tangent at an entry is the mean of
 *              the slopes either side; the first and the last entry only
 *              shape the curve, which runs from the second to the last
 *              but one;
 *   natural    the cubic through every entry whose second derivative is
 *              0 at both ends (d2, made by the evaluator).
 * Outside its range a spline holds its end values.
 */
#include "cscene.h"

#include <string.h>

#include "scene/fn.h"

/* Lagrange's parabola through entries a, a+1, a+2 at t, component k. */
static double parabola(const struct fn_spline *s, size_t a, double t, int k)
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
static double tangent(const struct fn_spline *s, size_t i, int k)
{
	double a = (s->v[i][k] - s->v[i - 1][k]) / (s->t[i] - s->t[i - 1]);
	double b = (s->v[i + 1][k] - s->v[i][k]) / (s->t[i + 1] - s->t[i]);
	return (a + b) / 2;
}

/* The piece i (t[i] <= t < t[i+1]) at t, component k. */
static double piece(const struct fn_spline *s, size_t i, double t, int k)
{
	double h = s->t[i + 1] - s->t[i], u = (t - s->t[i]) / h;
	const double *p = s->v[i], *q = s->v[i + 1];
	switch (s->kind) {
	case FN_SPLINE_QUADRATIC:
		if (s->n < 3)
			break;
		return parabola(s, i == 0 ? 0 : i - 1, t, k);
	case FN_SPLINE_CUBIC: {
		double m0 = tangent(s, i, k) * h, m1 = tangent(s, i + 1, k) * h;
		double u2 = u * u, u3 = u2 * u;
		return p[k] * (2 * u3 - 3 * u2 + 1) + m0 * (u3 - 2 * u2 + u) +
		       q[k] * (-2 * u3 + 3 * u2) + m1 * (u3 - u2);
	}
	case FN_SPLINE_NATURAL: {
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

void fn_spline_at(const struct fn_spline *s, double t, double v[5])
{
	/* the range: a cubic's runs from its second entry to the last but
	 * one (all of it with fewer than four) */
	size_t lo = 0, hi = s->n - 1;
	if (s->kind == FN_SPLINE_CUBIC && s->n >= 4)
		lo = 1, hi = s->n - 2;
	if (t <= s->t[lo] || lo == hi) {
		memcpy(v, s->v[t <= s->t[lo] ? lo : hi], 5 * sizeof *v);
	} else if (t >= s->t[hi]) {
		memcpy(v, s->v[hi], 5 * sizeof *v);
	} else {
		size_t i = lo;
		while (i + 1 < hi && s->t[i + 1] <= t)
			i++;
		const struct fn_spline *use = s;
		struct fn_spline linear;
		if (s->kind == FN_SPLINE_CUBIC && s->n < 4) {
			linear = *s;
			linear.kind = FN_SPLINE_LINEAR;
			use = &linear;
		}
		for (int k = 0; k < 5; k++)
			v[k] = piece(use, i, t, k);
	}
}

