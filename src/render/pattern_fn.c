/*
 * pattern_fn.c: what scene/fn.h declares for the pattern engine, so that
 * a function's code (run in any stage) reaches patterns, pigments and
 * noise, which live here: function { pattern { } }, function
 * { pigment { } } and f_noise3d.  Also the raw value of the function
 * pattern (pigment { function { ... } }).
 */
#include "cscene.h"

#include "render/noise.h"
#include "render/pattern.h"
#include "render/pattern_kinds.h"
#include "scene/fn.h"

double fn_pattern_at(const struct sc_pattern *pat, const double p[3])
{
	struct vec3 q = xf_point(&pat->xf.inv, v3(p[0], p[1], p[2]));
	return pattern_value(pat, q);
}

void fn_pigment_at(const struct sc_pigment *pig, const double p[3],
		   double out[5])
{
	struct rgbft c = pattern_pigment(pig, v3((cs_real)p[0], (cs_real)p[1],
						(cs_real)p[2]));
	/* POV-Ray keeps colour channels in single precision */
	out[0] = (double)(float)c.r, out[1] = (double)(float)c.g;
	out[2] = (double)(float)c.b, out[3] = (double)(float)c.f;
	out[4] = (double)(float)c.t;
}

/* global_settings' noise_generator as the scene has set it so far, the
 * one f_noise3d uses (POV-Ray reads its scene's at each call too).
 * Written while a scene is read, before any rendering thread starts. */
static int scene_noise_generator = NOISE_DEFAULT;

void fn_set_noise_generator(int generator)
{
	scene_noise_generator = generator;
}

int fn_scene_noise_generator(void)
{
	return scene_noise_generator;
}

double fn_noise_at(const double p[3], int generator)
{
	return noise_value(v3(p[0], p[1], p[2]), generator);
}

void fn_vturbulence_at(double lambda, double omega, int octaves,
		       const double p[3], double out[3])
{
	struct vec3 d = noise_dturbulence(v3(p[0], p[1], p[2]), octaves,
					  omega, lambda);
	out[0] = d.x, out[1] = d.y, out[2] = d.z;
}

static cs_real function(const struct sc_pattern *pat, struct vec3 p)
{
	double a[FN_MAX_PARAMS] = { p.x, p.y, p.z };
	return fn_eval(pat->fn, a);
}

const struct pattern_kind function_pattern = { .value = function };
