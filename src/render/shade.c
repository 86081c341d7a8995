/*
 * shade: the terms of POV-Ray 3.7's finish.  Each function is one formula of
 * render/trace.cpp with its guards, so that a scene lit here looks as it does
 * in POV-Ray; the tracer (trace.c) sums them.
 */
#include "cscene.h"

#include <math.h>

#include "render/noise.h"
#include "render/pattern.h"
#include "render/shade.h"

/* POV-Ray: fade_power from this value on means exponential (Beer-Lambert) */
#define FADE_EXPONENTIAL_POWER 1000

/* POV-Ray's EPSILON in the reflection falloff and fade tests */
#define SHADE_EPSILON 1e-10

cs_real shade_diffuse(const struct sc_finish *f, bool backside, cs_real cos_nl,
		      cs_real opacity)
{
	cs_real diffuse = backside ? f->diffuse_back : f->diffuse;
	if (diffuse <= 0)
		return 0;
	cs_real c = fabs(cos_nl);
	cs_real intensity = f->brilliance != 1 ? pow(c, f->brilliance) : c;
	return intensity * diffuse * opacity;
}

cs_real shade_phong(const struct sc_finish *f, struct vec3 d, struct vec3 n,
		    struct vec3 l)
{
	if (f->phong <= 0)
		return 0;
	struct vec3 r = v3_madd(d, n, -2 * v3_dot(d, n));
	cs_real c = v3_dot(r, l);
	if (c <= 0)
		return 0;
	/* POV-Ray drops tiny cosines of tight highlights ("rgs") */
	if (f->phong_size >= 60 && c <= 0.0008)
		return 0;
	return f->phong * pow(c, f->phong_size);
}

cs_real shade_specular(const struct sc_finish *f, struct vec3 d, struct vec3 n,
		       struct vec3 l)
{
	if (f->specular <= 0)
		return 0;
	struct vec3 h = v3_scale(v3_sub(l, d), 0.5);
	cs_real len = v3_length(h);
	if (len <= 0)
		return 0;
	cs_real c = v3_dot(h, n) / len;
	if (c <= 0)
		return 0;
	/* POV-Ray stores 1/roughness; roughness 0 is an infinitely sharp
	 * highlight, i.e. none */
	if (f->roughness <= 0)
		return 0;
	return f->specular * pow(c, 1 / f->roughness);
}

cs_real shade_metallic_fresnel(cs_real cos_angle)
{
	cs_real c = cs_fmax(-1.0, cs_fmin(1.0, cos_angle));
	cs_real x = fabs(acos(c)) / (CS_PI / 2);
	/* x - 1.12 is never 0 for x in [0, 2] */
	cs_real f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
	return cs_fmin(1.0, cs_fmax(0.0, f));
}

struct col3 shade_highlight_colour(const struct sc_finish *f, cs_real cos_nl,
				   struct col3 pigment, struct col3 light)
{
	if (!f->metallic)
		return light;
	cs_real k = 1 - shade_metallic_fresnel(cos_nl);
	return col3(light.r * (1 + k * (pigment.r - 1)),
		    light.g * (1 + k * (pigment.g - 1)),
		    light.b * (1 + k * (pigment.b - 1)));
}

static cs_real max3(struct col3 c)
{
	return cs_fmax(c.r, cs_fmax(c.g, c.b));
}

static struct col3 lerp(struct col3 a, struct col3 b, cs_real t)
{
	return col3_add(col3_scale(a, 1 - t), col3_scale(b, t));
}

struct col3 shade_reflectivity(const struct sc_finish *f, struct col3 rmin,
			       struct col3 rmax, cs_real cos_i,
			       cs_real fresnel_r, cs_real *weight_factor)
{
	if (f->reflection_fresnel) {
		cs_real r = cs_fmin(1.0, cs_fmax(0.0, fresnel_r));
		struct col3 reflec = lerp(rmin, rmax, r);
		*weight_factor = max3(reflec);
		return reflec;
	}
	*weight_factor = cs_fmax(max3(rmax), max3(rmin));
	cs_real base = 1 - cos_i;
	cs_real frac = fabs(f->reflection_falloff - 1) > SHADE_EPSILON
		? pow(cs_fmax(base, 0.0), f->reflection_falloff) : base;
	if (fabs(frac) < SHADE_EPSILON)
		return rmin;
	if (fabs(frac - 1) < SHADE_EPSILON)
		return rmax;
	return lerp(rmin, rmax, frac);
}

struct col3 shade_metallic_reflection(struct col3 reflec, cs_real cos_i,
				      struct col3 pigment)
{
	cs_real k = 1 - shade_metallic_fresnel(cos_i);
	return col3(reflec.r * (1 + k * (pigment.r - 1)),
		    reflec.g * (1 + k * (pigment.g - 1)),
		    reflec.b * (1 + k * (pigment.b - 1)));
}

bool shade_has_fade(const struct sc_interior *in)
{
	return in && in->fade_power > 0 && fabs(in->fade_distance) > SHADE_EPSILON;
}

static cs_real fade_channel(cs_real fade_colour, cs_real ratio, cs_real power)
{
	if (power >= FADE_EXPONENTIAL_POWER) {
		cs_real k = 1 - fade_colour;
		/* k * infinity is NaN for k = 0: a clear channel stays clear */
		if (k == 0)
			return 1;
		if (isinf(ratio))
			return k > 0 ? 0 : 1;
		return exp(-k * ratio);
	}
	/* ratio may be infinite: then pow is too and the channel is fade_colour */
	return fade_colour + (1 - fade_colour) / (1 + pow(ratio, power));
}

struct col3 shade_fade(const struct sc_interior *in, struct col3 fade_colour,
		       cs_real d)
{
	if (!shade_has_fade(in))
		return col3_splat(1);
	cs_real ratio = fabs(d / in->fade_distance);
	cs_real p = in->fade_power;
	return col3(fade_channel(fade_colour.r, ratio, p),
		    fade_channel(fade_colour.g, ratio, p),
		    fade_channel(fade_colour.b, ratio, p));
}

/* POV-Ray 3.7: the phase 2 pi thickness (cos i + cos e), and the
 * turbulence its irid thickness varies by */
#define IRID_PHASE (2 * CS_PI)
#define IRID_OCTAVES 5

struct col3 shade_irid(const struct sc_finish *f, struct rgbft wavelength,
		       struct vec3 l, struct vec3 d, struct vec3 n,
		       struct vec3 p)
{
	cs_real thickness = f->irid_thickness;
	if (f->irid_turbulence != 0)
		thickness *= 1 + (2 * noise_turbulence(p, IRID_OCTAVES, 0.5, 2,
						       NOISE_DEFAULT)
				  - 1) * f->irid_turbulence;
	cs_real phase = IRID_PHASE * thickness *
			(fabs(v3_dot(n, l)) + fabs(v3_dot(n, d)));
	/* a wavelength of 0 would divide by zero: that channel untinted */
	cs_real w[3] = { wavelength.r, wavelength.g, wavelength.b }, k[3];
	for (int i = 0; i < 3; i++)
		k[i] = w[i] != 0 ? 1 + f->irid * cos(phase / w[i]) : 1;
	return col3(k[0], k[1], k[2]);
}

void shade_layers(const struct sc_texture *tex, struct vec3 p,
		  cs_real bailout, struct col3 *lit, struct col3 *pass)
{
	struct col3 sum = col3_splat(0), fil = col3_splat(1);
	for (const struct sc_texture *l = tex;
	     l && cs_fmin(1.0, fabs(col3_grey(fil))) > bailout; l = l->below) {
		struct rgbft c = l->pattern ? pattern_texture_colour(l, p)
					    : pattern_pigment(l->pigment, p);
		cs_real opacity = 1 - cs_fmin(1.0, c.f + c.t);
		struct col3 rgb = col3(c.r, c.g, c.b);
		sum = col3_add(sum, col3_scale(col3_mul(rgb, fil), opacity));
		fil = col3_mul(fil, col3_add(col3_scale(rgb, c.f),
					     col3_splat(c.t)));
	}
	*lit = sum;
	*pass = fil;
}
