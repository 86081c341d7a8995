/*
 * radiosity: POV-Ray 3.7's radiosity, diffuse interreflection, estimated
 * by Monte Carlo gathering instead of POV-Ray's irradiance cache: at a
 * diffuse point the light arriving over the hemisphere is the mean of
 * the radiance `count` cosine-weighted rays bring back (each a full eye-
 * pass trace, its own diffuse points gathering again, one ray each, down
 * to recursion_limit).  The tracer traces the rays; this file chooses
 * them and combines what they bring.
 */
#ifndef CSCENE_RADIOSITY_H
#define CSCENE_RADIOSITY_H

#include "cscene.h"

#include "base/vec.h"
#include "render/colour.h"
#include "render/sampler.h"
#include "scene/scene.h"

/* What the tracer offers: the radiance coming back along dir from the
 * point being shaded, traced at weight. */
struct radiosity_tracer {
	struct col3 (*trace)(void *ctx, struct vec3 dir, cs_real weight);
	void *ctx;
};

/* How many rays a gather at depth takes (depth 0: the eye ray's own
 * point): count, then 1, so that the cost grows with recursion_limit
 * and not as a power of it; 0 at recursion_limit. */
int radiosity_rays(const struct sc_radiosity *rs, int depth);

/* POV-Ray's ambient colour from radiosity at a point of unit normal n:
 * the mean radiance over nrays cosine-weighted directions (E / pi),
 * clamped by max_sample, desaturated by gray_threshold, times
 * brightness.  weight: the gathered light's weight in the image. */
struct col3 radiosity_gather(const struct sc_radiosity *rs, struct vec3 n,
			     int nrays, cs_real weight, struct sampler *smp,
			     const struct radiosity_tracer *T);

#endif
