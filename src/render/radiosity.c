/*
 * radiosity.c: the gathering of radiosity.h.  Directions are Malley's
 * method (a uniform point of the unit disc lifted onto the hemisphere is
 * cosine-distributed; pbrt 3rd ed. 13.6.3), the disc's radius stratified
 * over the rays, so the mean of the radiances is the irradiance over pi
 * without weights: the estimator of Kajiya's rendering equation (1986)
 * that POV-Ray's cached samples approximate (Ward, Rubinstein, Clear
 * 1988).  cscene keeps no cache: error_bound, nearest_count,
 * low_error_factor, minimum_reuse, maximum_reuse, always_sample and the
 * pretrace steer POV-Ray's cache and do not apply; more count means less
 * noise, and the mean converges to the interreflected light.
 */
#include "cscene.h"

#include <math.h>

#include "render/radiosity.h"

/* The golden ratio's fraction, for the azimuths' low-discrepancy steps */
#define GOLDEN_FRACTION 0.6180339887498949

int radiosity_rays(const struct sc_radiosity *rs, int depth)
{
	if (!rs->enabled || depth >= rs->recursion_limit)
		return 0;
	return depth == 0 ? rs->count : 1;
}

/* A frame (t, b, n) about unit n (Duff et al. 2017) */
static void frame(struct vec3 n, struct vec3 *t, struct vec3 *b)
{
	cs_real sign = copysign(1.0, n.z);
	cs_real a = -1 / (sign + n.z);
	cs_real c = n.x * n.y * a;
	*t = v3(1 + sign * n.x * n.x * a, sign * c, -sign * n.x);
	*b = v3(c, sign + n.y * n.y * a, -n.y);
}

static struct col3 clamp_sample(const struct sc_radiosity *rs, struct col3 c)
{
	if (rs->max_sample < 0)
		return c;
	cs_real m = col3_max_abs(c);
	return m > rs->max_sample ? col3_scale(c, rs->max_sample / m) : c;
}

struct col3 radiosity_gather(const struct sc_radiosity *rs, struct vec3 n,
			     int nrays, cs_real weight, struct sampler *smp,
			     const struct radiosity_tracer *T)
{
	struct col3 sum = { 0, 0, 0 };
	if (nrays <= 0)
		return sum;
	struct vec3 t, b;
	frame(n, &t, &b);
	cs_real phase = sampler_next(smp);
	for (int i = 0; i < nrays; i++) {
		cs_real u = (i + sampler_next(smp)) / nrays;
		cs_real phi = 2 * CS_PI * fmod(phase + i * GOLDEN_FRACTION, 1.0);
		cs_real r = sqrt(u);
		struct vec3 d = v3_add(v3_add(v3_scale(t, r * cos(phi)),
					      v3_scale(b, r * sin(phi))),
				       v3_scale(n, sqrt(fmax(0.0, 1 - u))));
		sum = col3_add(sum, clamp_sample(rs, T->trace(T->ctx, d, weight)));
	}
	struct col3 mean = col3_scale(sum, 1.0 / nrays);
	cs_real grey = col3_grey(mean);
	struct col3 out = col3_add(col3_scale(mean, 1 - rs->gray_threshold),
				   col3_splat(grey * rs->gray_threshold));
	return col3_scale(out, rs->brightness);
}
