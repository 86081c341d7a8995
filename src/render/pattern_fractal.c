/*
 * pattern_fractal: POV-Ray 3.7's mandel pattern, the Mandelbrot set in
 * the x-y plane: z <- z^2 + c from z = c = x + iy until |z| > 2 or
 * max_iterations steps.  Outside the set the value is the steps before the
 * one that escaped over max_iterations (POV-Ray's default exterior type 1;
 * exact against its renders), inside 1 (its
 * default interior type 0 with factor 1).  Other exponents and interior and
 * exterior types are not read (they are reported as unsupported).
 */
#include "cscene.h"

#include "render/pattern_kinds.h"

/* POV-Ray's bailout: |z|^2 past 4 escapes */
#define MANDEL_BAILOUT 4.0

static cs_real mandel(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real a = p.x, b = p.y;
	int n = pat->max_iterations;
	for (int i = 0; i < n; i++) {
		cs_real a2 = a * a, b2 = b * b;
		b = 2 * a * b + p.y;
		a = a2 - b2 + p.x;
		if (a * a + b * b > MANDEL_BAILOUT)
			return (cs_real)i / n;
	}
	return 1;
}

const struct pattern_kind mandel_pattern = { .value = mandel };
