/*
 * fog.c: POV-Ray 3.7's ComputeFog, ComputeConstantFogColour and
 * ComputeGroundFogColour (fog.h).  The colour's transmit is the least
 * attenuation the fog reaches, its filter tints what it lets through.
 */
#include "cscene.h"

#include <math.h>

#include "render/fog.h"
#include "render/noise.h"
#include "scene/fn.h"

/* POV-Ray's EPSILON */
#define FOG_EPSILON 1e-10

/* The depth turbulence leaves: less of it the farther the segment goes. */
static cs_real turbulent_width(const struct sc_fog *f, struct vec3 mid,
			       cs_real width)
{
	if (v3_max_abs(f->turbulence) == 0)
		return width;
	struct vec3 p = v3(mid.x * f->turbulence.x, mid.y * f->turbulence.y,
			   mid.z * f->turbulence.z);
	cs_real k = exp(-width / f->distance);
	/* with the scene's noise_generator, as POV-Ray's fog */
	cs_real turb = noise_turbulence(p, f->octaves, f->omega, f->lambda,
					fn_scene_noise_generator());
	return width * (1 - k * fmin(1, turb * f->turb_depth));
}

/* The mean density of a ground fog between heights start and end (in
 * fog_alt units above fog_offset): 1 below 0, 1 / (1 + y^2) above. */
static cs_real ground_density(cs_real start, cs_real end)
{
	if (start <= 0)
		return end <= 0 ? 1 : (atan(end) - start) / (end - start);
	if (end <= 0)
		return (atan(start) - end) / (start - end);
	cs_real delta = start - end;
	if (fabs(delta) > FOG_EPSILON)
		return (atan(start) - atan(end)) / delta;
	return 1 / (start * start + 1);
}

/* The fraction of light f lets through along the segment. */
static cs_real fog_transmittance(const struct sc_fog *f, struct vec3 org,
				 struct vec3 dir, cs_real width)
{
	struct vec3 end = v3_madd(org, dir, width);
	if (f->kind == FOG_GROUND) {
		cs_real y1 = (v3_dot(org, f->up) - f->offset) / f->alt;
		cs_real y2 = (v3_dot(end, f->up) - f->offset) / f->alt;
		cs_real density = ground_density(y1, y2);
		width = turbulent_width(f, v3_scale(v3_add(org, end), 0.5),
					width);
		return exp(-width * density / f->distance);
	}
	width = turbulent_width(f, v3_madd(org, dir, width / 2), width);
	return exp(-width / f->distance);
}

struct fog_effect fog_along(const struct sc_scene *s, struct vec3 org,
			    struct vec3 dir, cs_real depth)
{
	struct fog_effect e = { { 1, 1, 1 }, { 0, 0, 0 } };
	for (size_t i = 0; i < s->nfogs; i++) {
		const struct sc_fog *f = &s->fogs[i];
		if (!(fabs(f->distance) > FOG_EPSILON))
			continue;
		cs_real att = fmax(fog_transmittance(f, org, dir, depth),
				   f->colour.t);
		const cs_real rgb[3] = { f->colour.r, f->colour.g, f->colour.b };
		for (int k = 0; k < 3; k++) {
			e.att[k] *= att * (1 - f->colour.f +
					   f->colour.f * rgb[k]);
			e.sum[k] += (1 - att) * rgb[k];
		}
	}
	return e;
}
