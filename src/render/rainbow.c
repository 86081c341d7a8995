/*
 * rainbow.c: POV-Ray 3.7's ComputeRainbow (rainbow.h).  A bow's map index
 * is (angle to the antisolar direction - (angle - width / 2)) / width; its
 * colour's transmit is the least of what shows through, its filter tints
 * it; past falloff_angle an arc fades out smoothly to arc_angle.
 */
#include "cscene.h"

#include <math.h>

#include "render/pattern.h"
#include "render/rainbow.h"

/* POV-Ray's EPSILON: the index stops short of 1 */
#define RB_EPSILON 1e-10

static cs_real radians(cs_real deg)
{
	return deg * (cs_real)M_PI / 180;
}

/* How far the arc has faded at angle (radians from up, half the arc's
 * angle at the ends); POV-Ray halves the degrees it reads. */
static cs_real arc_fade(const struct sc_rainbow *r, cs_real angle)
{
	cs_real falloff = radians(r->falloff_angle) / 2;
	cs_real width = radians(r->arc_angle) / 2 - falloff;
	if (!r->arc_given || !(width > 0) || angle <= falloff)
		return 0;
	cs_real x = (angle - falloff) / width;
	return (3 - 2 * x) * x * x;
}

/* The bow's colour at dir; false when dir is outside it. */
static bool bow_colour(const struct sc_rainbow *r, struct vec3 dir,
		       struct sampler *smp, struct rgbft *c, cs_real *angle)
{
	if (r->nmap == 0 || r->distance == 0 || r->width == 0)
		return false;
	cs_real x = v3_dot(dir, r->right), y = v3_dot(dir, r->up);
	cs_real l = sqrt(x * x + y * y);
	if (l > 0)
		y /= l;
	*angle = fabs(acos(fmax(-1, fmin(1, y))));
	if (r->arc_given && *angle > radians(r->arc_angle) / 2)
		return false;
	cs_real d = v3_dot(dir, r->direction);
	if (d < 0)
		return false;
	cs_real start = radians(r->angle - r->width / 2);
	cs_real index = (acos(fmin(1, d)) - start) / radians(r->width);
	if (r->jitter > 0 && smp)
		index += (2 * sampler_next(smp) - 1) * r->jitter;
	if (!(index >= 0 && index <= 1 - RB_EPSILON))
		return false;
	/* POV-Ray's pigment: gradient x over the map, at <index, 0, 0> */
	struct sc_pattern map = { .map = r->map, .nmap = r->nmap };
	*c = pattern_map_colour(&map, index);
	return true;
}

bool rainbow_along(const struct sc_scene *s, struct vec3 dir, cs_real depth,
		   struct sampler *smp, struct fog_effect *e)
{
	struct fog_effect sum = { { 0, 0, 0 }, { 0, 0, 0 } };
	int n = 0;
	for (size_t i = 0; i < s->nrainbows; i++) {
		const struct sc_rainbow *r = &s->rainbows[i];
		struct rgbft c;
		cs_real angle;
		if (!bow_colour(r, dir, smp, &c, &angle))
			continue;
		cs_real fade = arc_fade(r, angle);
		cs_real k = fmax(exp(-depth / r->distance),
				 fade * (1 - c.t) + c.t);
		cs_real f = c.f * (1 - k);
		const cs_real rgb[3] = { c.r, c.g, c.b };
		for (int j = 0; j < 3; j++) {
			sum.att[j] += k * (1 - f + f * rgb[j]);
			sum.sum[j] += (1 - k) * rgb[j];
		}
		n++;
	}
	if (n == 0)
		return false;
	for (int j = 0; j < 3; j++) {
		e->att[j] = sum.att[j] / n;
		e->sum[j] = sum.sum[j] / n;
	}
	return true;
}
