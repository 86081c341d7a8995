/*
 * sky.c: the sky_sphere and the background (sky.h).  POV-Ray 3.7 stacks
 * the layers as a layered texture on a real sphere: each pigment adds its
 * colour times its opacity, filtered by the layers above it, and the
 * background is one more layer, opaque (no alpha channel here).  A scene
 * of #version below 3.7 gets POV-Ray 3.6's stacking, which POV-Ray 3.7
 * keeps for them: a layer shows through those above by the product of
 * their filters plus the product of their transmits, untinted, and the
 * background under them all by the filters' colour.
 */
#include "cscene.h"

#include <math.h>

#include "render/pattern.h"
#include "render/sky.h"

/* POV-Ray 3.6's stacking (ComputeSky for a language version below 3.7). */
static struct rgbft sky_colour_36(const struct sc_scene *s, struct vec3 p)
{
	const struct sc_sky *sky = s->sky;
	cs_real col[3] = { 0, 0, 0 }, fil[3] = { 1, 1, 1 };
	cs_real fil_f = 1, fil_t = 1, trans = 1;
	for (size_t i = sky->npigments; i-- > 0;) {
		struct rgbft c = pattern_pigment(sky->pigments[i], p);
		const cs_real rgb[3] = { c.r, c.g, c.b };
		cs_real att = trans * (1 - c.f - c.t);
		for (int k = 0; k < 3; k++) {
			col[k] += rgb[k] * att;
			fil[k] *= rgb[k];
		}
		fil_f *= c.f;
		fil_t *= c.t;
		trans = fabs(fil_f) + fabs(fil_t);
	}
	const cs_real em[3] = { sky->emission.r, sky->emission.g,
				sky->emission.b };
	const struct rgbft *b = &s->background;
	const cs_real bg[3] = { b->r, b->g, b->b };
	for (int k = 0; k < 3; k++)
		col[k] = col[k] * em[k] + bg[k] * (fil[k] * fil_f + fil_t);
	return (struct rgbft){ col[0], col[1], col[2], 0, 0 };
}

struct rgbft sky_colour(const struct sc_scene *s, struct vec3 dir)
{
	cs_real col[3] = { 0, 0, 0 }, fil[3] = { 1, 1, 1 };
	const struct sc_sky *sky = s->sky;
	if (sky && sky->npigments > 0) {
		/* POV-Ray moves the direction as a point (a translate shifts
		 * it) and does not make it unit again */
		struct vec3 p = xf_point(&sky->xf.inv, dir);
		if (s->version < 3.7)
			return sky_colour_36(s, p);
		const cs_real em[3] = { sky->emission.r, sky->emission.g,
					sky->emission.b };
		for (size_t i = sky->npigments; i-- > 0;) {
			struct rgbft c = pattern_pigment(sky->pigments[i], p);
			const cs_real rgb[3] = { c.r, c.g, c.b };
			cs_real opacity = 1 - c.f - c.t;
			for (int k = 0; k < 3; k++) {
				col[k] += rgb[k] * opacity * fil[k] * em[k];
				fil[k] *= c.f * rgb[k] + c.t;
			}
		}
	}
	/* the background as an opaque layer under the sky's */
	const struct rgbft *b = &s->background;
	const cs_real bg[3] = { b->r, b->g, b->b };
	for (int k = 0; k < 3; k++)
		col[k] += bg[k] * fil[k];
	return (struct rgbft){ col[0], col[1], col[2], 0, 0 };
}
