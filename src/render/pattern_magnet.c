/*
 * pattern_magnet: POV-Ray 3.7's magnet patterns, the renormalisation
 * fractals of the magnetic models in the x-y plane: formula 1,
 * z <- ((z^2 + c - 1) / (2z + c - 2))^2, and formula 2,
 * z <- ((z^3 + 3(c - 1)z + (c - 1)(c - 2)) / (3z^2 + 3(c - 2)z +
 * (c - 1)(c - 2) + 1))^2, until |z|^2 > 10000 or z comes within 0.01 of
 * 1; the mandel form starts from z = 0 with c the point, the julia form
 * from the point with the given c (POV-Ray's magnet1m .. magnet2j, their
 * arithmetic as written there).  The colourings are pattern_fractal.c's.
 */
#include "cscene.h"

#include "render/pattern_kinds.h"

#define MAGNET_BAILOUT 10000.0
#define MAGNET_NEAR_ONE (1 / 10000.0)

/* (t1 / t2)^2 into (a, b), t1 = t1r + i t1i, t2 likewise. */
static void squared_ratio(cs_real t1r, cs_real t1i, cs_real t2r, cs_real t2i,
			  cs_real *a, cs_real *b)
{
	cs_real d = t2r * t2r + t2i * t2i;
	cs_real x = (t1r * t2r + t1i * t2i) / d;
	cs_real y = (t1i * t2r - t1r * t2i) / d;
	*a = x * x - y * y;
	*b = 2 * x * y;
}

static void formula1(cs_real *a, cs_real *b, cs_real a2, cs_real b2,
		     cs_real cr, cs_real ci)
{
	squared_ratio(a2 - b2 + cr - 1, 2 * *a * *b + ci, 2 * *a + cr - 2,
		      2 * *b + ci, a, b);
}

static void formula2(cs_real *a, cs_real *b, cs_real a2, cs_real b2,
		     cs_real cr, cs_real ci)
{
	cs_real x = *a, y = *b;
	cs_real c1r = cr - 1, c2r = cr - 2;
	cs_real c1c2r = c1r * c2r - ci * ci, c1c2i = (c1r + c2r) * ci;
	squared_ratio(a2 * x - 3 * x * b2 + 3 * (x * c1r - y * ci) + c1c2r,
		      3 * a2 * y - b2 * y + 3 * (x * ci + y * c1r) + c1c2i,
		      3 * (a2 - b2) + 3 * (x * c2r - y * ci) + c1c2r + 1,
		      6 * x * y + 3 * (x * ci + y * c2r) + c1c2i, a, b);
}

static cs_real magnet(const struct sc_pattern *pat, struct vec3 p)
{
	bool julia = pat->magnet_julia;
	cs_real a = julia ? p.x : 0, b = julia ? p.y : 0;
	cs_real cr = julia ? pat->julia_c.x : p.x;
	cs_real ci = julia ? pat->julia_c.y : p.y;
	cs_real a2 = a * a, b2 = b * b;
	cs_real mindist2 = julia ? a2 + b2 : MAGNET_BAILOUT;
	int n = pat->max_iterations;
	for (int i = 0; i < n; i++) {
		if (pat->magnet_type == 1)
			formula1(&a, &b, a2, b2, cr, ci);
		else
			formula2(&a, &b, a2, b2, cr, ci);
		a2 = a * a, b2 = b * b;
		cs_real dist2 = a2 + b2;
		if (dist2 < mindist2)
			mindist2 = dist2;
		cs_real am1 = a - 1;
		if (dist2 > MAGNET_BAILOUT || am1 * am1 + b2 < MAGNET_NEAR_ONE)
			return pattern_fractal_exterior(pat, i, a, b);
	}
	return pattern_fractal_interior(pat, a, b, mindist2);
}

const struct pattern_kind magnet_pattern = { .value = magnet };
