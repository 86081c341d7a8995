/*
 * height_fn.c: the heights of POV-Ray's height_field { function W, H
 * { F } }, an image of W by H pixels made from the function at parse time,
 * as POV-Ray 3.7 makes it (Make_Pattern_Image): pixel column j, row i is
 * F at x = j / (W - 1), y = i / (H - 1), z = 0, stored in 16 bits
 * (clipped to 0..1); a pigment function's pixel is its colour's gray
 * (0.297 red + 0.589 green + 0.114 blue, each channel clipped and stored
 * in 16 bits first).  Row i = 0 is the image's top, so F's y runs from
 * z = 1 down to z = 0 of the height field (height_field.c).
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"
#include "scene/fn.h"

/* The most pixels such an image may have (POV-Ray's limit is memory). */
#define HF_FN_MAX_PIXELS (1 << 26)

/* v clipped to 0..1 and rounded to 16 bits, as POV-Ray's 16-bit images
 * store it. */
static double in_16_bits(double v)
{
	if (!(v > 0))
		return 0;
	if (v >= 1)
		return 1;
	return floor(v * 65535 + 0.5) / 65535;
}

static double pixel(const struct fn_program *f, double x, double y)
{
	double a[FN_MAX_PARAMS] = { x, y, 0 };
	if (!fn_is_colour(f))
		return in_16_bits(fn_eval(f, a));
	double c[5];
	fn_eval_colour(f, a, c);
	return in_16_bits(0.297 * in_16_bits(c[0]) + 0.589 * in_16_bits(c[1]) +
			  0.114 * in_16_bits(c[2]));
}

/* The heights in the grid's order (height_field.c): row i at z = 1 - y. */
static const float *heights(struct sc_reader *r, const struct fn_program *f,
			    int w, int h)
{
	float *out = r->alloc(r, (size_t)w * (size_t)h * sizeof *out);
	for (int i = 0; i < h; i++)
		for (int j = 0; j < w; j++)
			out[(size_t)(h - 1 - i) * (size_t)w + (size_t)j] =
				(float)pixel(f, (double)j / (w - 1),
					     (double)i / (h - 1));
	return out;
}

/* One of the sizes, rounded to the nearest integer as POV-Ray does. */
static int read_size(struct sc_reader *r, const char *what)
{
	size_t at = r->mark(r);
	cs_real v = r->real(r, what);
	if (!(v >= 1.5 && v < 65536.5))
		r->error_at(r, at, "height_field: a function image needs 2 to "
			    "65536 pixels on a side, not %g", v);
	return (int)(v + 0.5);
}

bool height_fn_read(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	if (!r->enter(r, "function"))
		return false;
	int w = read_size(r, "function: the width expected");
	int h = read_size(r, "function: the height expected");
	if ((double)w * h > HF_FN_MAX_PIXELS)
		r->error_at(r, at, "height_field: a function image of %d x %d "
			    "pixels is more than cscene makes (%d)", w, h,
			    HF_FN_MAX_PIXELS);
	size_t fn_at = r->mark(r);
	const struct fn_program *f = r->function(r, "function: { ... } "
						 "expected");
	if (!fn_is_colour(f) && f->nparams > 3)
		r->error_at(r, fn_at, "height_field: a function of x and y "
			    "expected, this one takes %d", f->nparams);
	r->leave(r);
	o->u.height_field.fn = f;
	o->u.height_field.width = w;
	o->u.height_field.height = h;
	o->u.height_field.heights = heights(r, f, w, h);
	return true;
}
