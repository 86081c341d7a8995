/*
 * media: participating media along the eye pass's ray segments (POV-Ray
 * 3.7's MediaFunction): absorption, emission and single scattering of the
 * lights, by POV-Ray's sampling methods 1 to 3 over intervals, and the
 * transmittance of a shadow ray.  The tracer supplies the light that
 * reaches a point (its shadows), so this file knows no surfaces.
 */
#ifndef CSCENE_MEDIA_H
#define CSCENE_MEDIA_H

#include "cscene.h"

#include "accel/world.h"
#include "render/beams.h"
#include "render/colour.h"
#include "render/light.h"
#include "render/sampler.h"
#include "scene/scene.h"

/* Media one segment sees at most (more are ignored) */
#define MEDIA_MAX 32

struct media_set {
	const struct sc_media *m[MEDIA_MAX];
	int n;
};

/* What the tracer tells the integrator: the light of l that reaches p
 * (attenuation, shadows, media along the way) and the unit direction
 * from p to it; and which of the media's light to sum, its emission and
 * the lights it scatters (both for the beauty; one for an AOV layer,
 * sampled as for the beauty). */
struct media_lights {
	struct col3 (*reach)(void *ctx, const struct light *l, struct vec3 p,
			     cs_real lambda_nm, struct vec3 *to_light);
	void *ctx;
	const struct light *lights;
	size_t nlights;
	bool sum_emission, sum_lights;
	/* the light pass's beams (beams.h; NULL: none) in the ray's medium
	 * chart, and whether to sum their light (the caustics' term) */
	const struct bm_store *beams;
	const struct sc_interior *chart;
	bool sum_beams;
};

/* Whether the scene has any medium at all (then media_* are never
 * called). */
bool media_in_scene(const struct sc_scene *s);

/* Whether some object's interior has media. */
bool media_in_interiors(const struct sc_scene *s);

/* The media a ray inside the interiors in[0..n) sees, as POV-Ray's
 * hollow rays: none when one of them is not hollow, else theirs (all of
 * them, as POV-Ray's ray interior list) and the atmosphere's. */
void media_gather(const struct sc_scene *s, const struct sc_interior *const *in,
		  int n, struct media_set *out);

/* The light seen from org along unit dir across depth of media ms, with
 * behind the light at its far end (RGB, or values at lambda_nm). */
struct col3 media_along(const struct media_set *ms, struct vec3 org,
			struct vec3 dir, cs_real depth, cs_real lambda_nm,
			const struct media_lights *L, struct sampler *smp,
			struct col3 behind);

/* The optical depth of ms over [a, b] along unit dir from org. */
struct col3 media_depth(const struct media_set *ms, struct vec3 org,
			struct vec3 dir, cs_real a, cs_real b, cs_real lambda_nm);

/* The fogs' optical depth over a stretch of the atmosphere of unit dir
 * from org for len: POV-Ray dims the light of a light with
 * media_attenuation by its fogs too. */
struct col3 media_fog_depth(const struct sc_scene *s, struct vec3 org,
			    struct vec3 dir, cs_real len, cs_real lambda_nm);

/* The fraction of light a shadow ray keeps from org along unit dir for
 * dist through the media of the scene's interiors, and with atmosphere
 * of the atmosphere's media and fogs too: interiors are told by the
 * surfaces it crosses (an exit first met was entered before org).
 * POV-Ray dims every shadow ray by the interiors' media it passes (its
 * ComputeShadowColour) and only a light with media_attenuation by the
 * atmosphere's. */
struct col3 media_shadow(const struct world *w, const struct sc_scene *s,
			 struct vec3 org, struct vec3 dir, cs_real dist,
			 cs_real lambda_nm, bool atmosphere);

/* POV-Ray's phase factor of kind k (1 for isotropic light) for the
 * cosine between the directions to the light and of the ray. */
cs_real media_phase(const struct sc_media *m, cs_real cos_angle);

#endif
