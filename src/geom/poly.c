/*
 * poly.c: real roots of a polynomial inside a bounded interval, for the
 * curved kinds' solvers (quartics, sextics, cubics).
 *
 * The method is Yuksel's (High-Performance Polynomial Root Finding for
 * Graphics, HPG 2022): the roots of the derivative, found recursively,
 * split the interval into pieces on which the polynomial is monotonic; each
 * piece with a sign change holds exactly one root, found by Newton steps
 * that fall back to bisection whenever they leave the bracket.  Because no
 * coefficient is ever divided by, a vanishing leading coefficient (a ray
 * nearly parallel to a surface) does no harm, and a root is always bracketed,
 * so it comes out to full precision even at grazing angles.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>

#include "geom/geom.h"

/* Newton-bisection steps per root; 64 bisections alone reach any double. */
#define MAX_STEPS 100

/* c[0] + c[1] x + ... + c[n] x^n, and its derivative in *deriv. */
static cs_real eval_with_deriv(const cs_real *c, int n, cs_real x,
			       cs_real *deriv)
{
	cs_real f = c[n], d = 0;
	for (int i = n - 1; i >= 0; i--) {
		d = d * x + f;
		f = f * x + c[i];
	}
	*deriv = d;
	return f;
}

cs_real poly_eval(const cs_real *c, int n, cs_real x)
{
	cs_real f = c[n];
	for (int i = n - 1; i >= 0; i--)
		f = f * x + c[i];
	return f;
}

/* The one root in (a, b), where f(a) has sign fa and f(b) the other. */
static cs_real bracketed_root(const cs_real *c, int n, cs_real a, cs_real b,
			      cs_real fa)
{
	cs_real x = 0.5 * (a + b);
	for (int i = 0; i < MAX_STEPS; i++) {
		cs_real d, f = eval_with_deriv(c, n, x, &d);
		if (f == 0)
			return x;
		if ((f > 0) == (fa > 0))
			a = x;
		else
			b = x;
		cs_real next = x - f / d;
		/* NaN (d == 0) fails the test too and bisects */
		if (!(next > a && next < b))
			next = 0.5 * (a + b);
		if (next == x || b - a <= 0x1p-52 * fmax(fabs(a), fabs(b)))
			return next;
		x = next;
	}
	return x;
}

/* Real roots of c0 + c1 x + c2 x^2 in [lo, hi], cancellation-free. */
static int quadratic_roots(const cs_real *c, cs_real lo, cs_real hi,
			   cs_real *roots)
{
	cs_real a = c[2], b = c[1], k = c[0];
	cs_real discr = b * b - 4 * a * k;
	if (discr < 0)
		return 0;
	cs_real q = -0.5 * (b + copysign(sqrt(discr), b));
	cs_real r0 = q / a, r1 = q != 0 ? k / q : 0;
	if (r0 > r1) {
		cs_real s = r0;
		r0 = r1, r1 = s;
	}
	int n = 0;
	if (r0 >= lo && r0 <= hi)
		roots[n++] = r0;
	if (r1 >= lo && r1 <= hi && (n == 0 || r1 != roots[0]))
		roots[n++] = r1;
	return n;
}

int poly_roots(const cs_real *c, int n, cs_real lo, cs_real hi,
	       cs_real *roots)
{
	while (n > 0 && c[n] == 0)
		n--;
	if (n == 0)
		return 0;
	if (n == 1) {
		cs_real r = -c[0] / c[1];
		if (!(r >= lo && r <= hi))
			return 0;
		roots[0] = r;
		return 1;
	}
	if (n == 2)
		return quadratic_roots(c, lo, hi, roots);

	assert(n <= POLY_ROOTS_MAX_DEGREE);
	cs_real deriv[POLY_ROOTS_MAX_DEGREE] = { 0 };
	cs_real crit[POLY_ROOTS_MAX_DEGREE + 1];
	for (int i = 0; i < n; i++)
		deriv[i] = (i + 1) * c[i + 1];
	int ncrit = poly_roots(deriv, n - 1, lo, hi, crit);
	crit[ncrit++] = hi;

	int m = 0;
	cs_real x0 = lo, f0 = poly_eval(c, n, lo);
	if (f0 == 0)
		roots[m++] = lo;
	for (int i = 0; i < ncrit; i++) {
		cs_real x1 = crit[i], f1 = poly_eval(c, n, x1);
		if (f1 == 0) {
			if (m == 0 || roots[m - 1] != x1)
				roots[m++] = x1;
		} else if (f0 != 0 && (f0 > 0) != (f1 > 0)) {
			roots[m++] = bracketed_root(c, n, x0, x1, f0);
		}
		x0 = x1, f0 = f1;
	}
	return m;
}
