/*
 * colour: the eye pass's three-channel colour, inline.  In RGB mode the
 * channels are linear red, green and blue; on a ray that carries one
 * wavelength all three hold the same spectral value, so every shading
 * formula runs unchanged in both modes.
 */
#ifndef CSCENE_COLOUR_H
#define CSCENE_COLOUR_H

#include "cscene.h"

#include <math.h>

#include "base/vec.h"

struct col3 {
	cs_real r, g, b;
};

/* POV-Ray's greyscale weights (colour.h GREY_SCALE): they sum to 1, so the
 * grey of a spectral value is the value itself. */
#define COL3_GREY_R 0.297
#define COL3_GREY_G 0.589
#define COL3_GREY_B 0.114

static inline struct col3 col3(cs_real r, cs_real g, cs_real b)
{
	return (struct col3){ r, g, b };
}
static inline struct col3 col3_splat(cs_real v)
{
	return (struct col3){ v, v, v };
}
static inline struct col3 col3_add(struct col3 a, struct col3 b)
{
	return col3(a.r + b.r, a.g + b.g, a.b + b.b);
}
static inline struct col3 col3_mul(struct col3 a, struct col3 b)
{
	return col3(a.r * b.r, a.g * b.g, a.b * b.b);
}
static inline struct col3 col3_scale(struct col3 a, cs_real s)
{
	return col3(a.r * s, a.g * s, a.b * s);
}
/* a + b*c, channel by channel */
static inline struct col3 col3_madd(struct col3 a, struct col3 b, struct col3 c)
{
	return col3(a.r + b.r * c.r, a.g + b.g * c.g, a.b + b.b * c.b);
}
static inline cs_real col3_grey(struct col3 a)
{
	return COL3_GREY_R * a.r + COL3_GREY_G * a.g + COL3_GREY_B * a.b;
}
static inline cs_real col3_max_abs(struct col3 a)
{
	return cs_fmax(fabs(a.r), cs_fmax(fabs(a.g), fabs(a.b)));
}
/* POV-Ray's colourDistance: the sum of the channel differences. */
static inline cs_real col3_distance(struct col3 a, struct col3 b)
{
	return fabs(a.r - b.r) + fabs(a.g - b.g) + fabs(a.b - b.b);
}
/* Every channel within eps of zero (eps 0: exactly black). */
static inline bool col3_is_black(struct col3 a, cs_real eps)
{
	return fabs(a.r) <= eps && fabs(a.g) <= eps && fabs(a.b) <= eps;
}
static inline bool col3_is_finite(struct col3 a)
{
	return isfinite(a.r) && isfinite(a.g) && isfinite(a.b);
}

#endif
