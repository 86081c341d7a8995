/*
 * render: the eye pass (and, when the scene needs it, the light pass
 * before it).  Renders the scene through its camera into a film, on
 * several threads, with the same bytes for any thread count.
 */
#ifndef CSCENE_RENDER_H
#define CSCENE_RENDER_H

#include "cscene.h"

#include "accel/world.h"
#include "image/film.h"
#include "render/caustics.h"
#include "render/lp_reuse.h"
#include "render/radiosity.h"
#include "scene/scene.h"

struct render_options {
	int width, height;
	int threads;		/* >= 1 */
	int samples;		/* jittered samples per pixel; 0: scene/default */
	bool adaptive_aa;	/* POV-Ray style: supersample where neighbours differ */
	cs_real aa_threshold;	/* default 0.3 as POV-Ray */
	int aa_depth;		/* default 3 */
	bool progress;		/* progress bar on stderr */
	uint64_t seed;		/* base seed; default 0 */
	unsigned aov;		/* layers besides the beauty: bit 1 << kind of
				 * render/aov.h; 0 (default): none */
	bool aa_jitter;		/* jitter sub-pixel points, adaptive AA's and
				 * --samples' strata (POV-Ray +J, default on);
				 * off reproduces POV-Ray -J */
	struct lp_reuse *reuse;	/* an animation's light passes, kept for the
				 * next frame (render/lp_reuse.h); NULL: none */
};

#define RENDER_RANK_STATS 64

struct render_stats {
	uint64_t camera_rays, shadow_rays, reflected_rays, refracted_rays;
	double eye_seconds, light_seconds;
	bool spectral;		/* per-wavelength rendering ran */
	uint64_t transmitted_rays;	/* straight through, no refraction */
	uint64_t spectral_rays;	/* refracted at one wavelength after a split */
	int spectral_samples;	/* wavelengths per split */
	uint64_t pixels, pixels_supersampled;	/* adaptive AA */
	uint64_t nonfinite_samples;	/* NaN/Inf radiance, replaced by black */
	int threads, samples;	/* samples: per pixel (0 with adaptive AA) */
	bool adaptive_aa;
	bool light_pass;	/* caustics_build ran (caustics.skipped: for
				 * nothing) */
	bool light_reused;	/* its maps were the previous frame's */
	struct caustics_stats caustics;
	struct radiosity_stats radiosity;
	/* ranks of the cluster (base/cluster.h) that shared the eye pass,
	 * and the eye pass's rays of each of the first RENDER_RANK_STATS;
	 * the counts above are the cluster's */
	int ranks;
	uint64_t rank_rays[RENDER_RANK_STATS];
};

void render_options_default(struct render_options *o);

/* Renders into film (already sized width x height), adding to it the
 * layers o->aov asks for.  Returns false only
 * on an interrupted render (nothing is written then). */
bool render_scene(const struct sc_scene *scene, const struct world *w,
		  const struct render_options *o, struct film *film,
		  struct render_stats *stats);

/* Asks a running (or the next) render_scene to stop after its current
 * tiles and return false.  Async-signal-safe: a SIGINT handler may call
 * it. */
void render_request_stop(void);
/* Whether a stop was asked for: the light pass polls it between jobs. */
bool render_stop_requested(void);

#endif
