/*
 * pattern_fractal: POV-Ray 3.7's mandel and julia patterns in the x-y
 * plane: z <- z^n + c until |z| > 2 or the iterations run out, from z = c =
 * x + iy (mandel) or z = x + iy with the given c (julia), n the exponent
 * (2, 3 and 4 by POV-Ray's own formulas, higher ones by its binomial
 * expansion), and POV-Ray's colourings of the points that escape (the
 * exterior: by default the steps before escaping over the iterations) and
 * of those that stay (the interior: by default 1), which the magnet
 * patterns (pattern_magnet.c) share.
 */
#include "cscene.h"

#include <math.h>

#include "render/pattern_kinds.h"

/* POV-Ray's bailout: |z|^2 past 4 escapes */
#define MANDEL_BAILOUT 4.0

cs_real pattern_fractal_exterior(const struct sc_pattern *pat, int iters,
				 cs_real a, cs_real b)
{
	cs_real f = pat->exterior_factor;
	switch (pat->exterior_type) {
	case 0: return f;
	case 1: return (cs_real)iters / pat->max_iterations;
	case 2: return a * f;
	case 3: return b * f;
	case 4: return a * a * f;
	case 5: return b * b * f;
	case 6: return sqrt(a * a + b * b) * f;
	}
	return 0;
}

cs_real pattern_fractal_interior(const struct sc_pattern *pat, cs_real a,
				 cs_real b, cs_real mindist2)
{
	cs_real f = pat->interior_factor;
	switch (pat->interior_type) {
	case 0: return f;
	case 1: return sqrt(mindist2) * f;
	case 2: return a * f;
	case 3: return b * f;
	case 4: return a * a * f;
	case 5: return b * b * f;
	/* POV-Ray's, whose factor scales b^2 alone */
	case 6: return a * a + b * b * f;
	}
	return 0;
}

/* (a + ib)^n by POV-Ray's sum: the binomial terms, i^k's sign folded in. */
static void power(int n, cs_real *a, cs_real *b)
{
	cs_real re = pow(*a, n), im = 0, binom = 1;
	for (int k = 1; k <= n; k++) {
		binom = binom * (n - k + 1) / k;
		cs_real sign = (k & 2) ? -1 : 1;
		cs_real term = sign * binom * pow(*a, n - k) * pow(*b, k);
		if (k % 2)
			im += term;
		else
			re += term;
	}
	*a = re, *b = im;
}

/* One step z <- z^n + c, a2 and b2 the squares of z before it. */
static void step(int n, cs_real *a, cs_real *b, cs_real a2, cs_real b2,
		 cs_real cr, cs_real ci)
{
	cs_real x = *a, y = *b;
	switch (n) {
	case 2:
		*b = 2 * x * y + ci;
		*a = a2 - b2 + cr;
		return;
	case 3:
		*b = 3 * a2 * y - b2 * y + ci;
		*a = a2 * x - 3 * x * b2 + cr;
		return;
	case 4:
		*b = 4 * (a2 * x * y - x * b2 * y) + ci;
		*a = a2 * a2 - 6 * a2 * b2 + b2 * b2 + cr;
		return;
	default:
		power(n, a, b);
		*a += cr, *b += ci;
	}
}

static cs_real iterate(const struct sc_pattern *pat, cs_real a, cs_real b,
		       cs_real cr, cs_real ci)
{
	cs_real a2 = a * a, b2 = b * b, mindist2 = a2 + b2;
	int n = pat->max_iterations;
	for (int i = 0; i < n; i++) {
		step(pat->fractal_exponent, &a, &b, a2, b2, cr, ci);
		a2 = a * a, b2 = b * b;
		cs_real dist2 = a2 + b2;
		if (dist2 < mindist2)
			mindist2 = dist2;
		if (dist2 > MANDEL_BAILOUT)
			return pattern_fractal_exterior(pat, i, a, b);
	}
	return pattern_fractal_interior(pat, a, b, mindist2);
}

static cs_real mandel(const struct sc_pattern *pat, struct vec3 p)
{
	return iterate(pat, p.x, p.y, p.x, p.y);
}

static cs_real julia(const struct sc_pattern *pat, struct vec3 p)
{
	return iterate(pat, p.x, p.y, pat->julia_c.x, pat->julia_c.y);
}

const struct pattern_kind mandel_pattern = { .value = mandel };
const struct pattern_kind julia_pattern = { .value = julia };
