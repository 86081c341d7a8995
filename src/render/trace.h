/*
 * trace: the recursive Whitted tracer of the eye pass with POV-Ray 3.7's
 * shading (render/trace.cpp ComputeLightedTexture and friends): ambient,
 * emission, diffuse and highlights from every light with filtered shadows,
 * reflection, transmission and refraction through a stack of interiors,
 * fade, max_trace_level and adc_bailout; the caustic maps' irradiance at
 * diffuse points; and, in dispersive scenes, the split of a ray into
 * stratified wavelengths where it first refracts into or out of a
 * dispersive interior.
 *
 * A trace_scene is the read-only part shared by all threads; a tracer is
 * one thread's state (counters, scratch).  The radiance of a camera ray is
 * linear RGB in both modes.
 */
#ifndef CSCENE_TRACE_H
#define CSCENE_TRACE_H

#include "cscene.h"

#include "accel/world.h"
#include "render/caustics.h"
#include "render/colour.h"
#include "render/light.h"
#include "render/sampler.h"
#include "scene/scene.h"

struct rcache;
struct radiosity_state;

/* The interiors a ray is inside, innermost last (POV-Ray's ray interior
 * list).  Deeper nesting than this is not tracked. */
#define TRACE_MAX_MEDIA 16
/* Non-hollow objects without interior a ray is in (render/hollow.h) */
#define TRACE_MAX_PLAIN 4

struct trace_media {
	const struct sc_interior *in[TRACE_MAX_MEDIA];
	int n;
	/* in any of these, as POV-Ray's non-hollow interiors, the ray sees
	 * no media and no fog */
	const struct sc_object *plain[TRACE_MAX_PLAIN];
	int nplain;
};

struct trace_counters {
	uint64_t camera, shadow, reflected, refracted, transmitted;
	uint64_t spectral;	/* rays traced at one wavelength after a split */
	uint64_t nonfinite;	/* samples whose radiance was NaN or Inf */
};

struct trace_scene {
	const struct sc_scene *scene;
	const struct world *world;
	const struct caustic_maps *maps;	/* NULL: no light pass */
	struct light *lights;
	size_t nlights;
	int max_area_points;	/* largest area-light grid */
	int max_level;		/* max_trace_level */
	cs_real bailout;	/* adc_bailout */
	bool spectral;		/* some interior is dispersive */
	int nspectral;		/* wavelengths per split */
	struct col3 *stratum_weight;	/* mean RGB weight of each stratum */
	bool transparent_shadows;	/* a shadow caster may let light through */
	bool negative_shadows;	/* the light pass makes casters' shadows */
	bool any_interior;	/* some object has an interior */
	bool has_media;		/* some interior or the atmosphere has media */
	bool interior_media;	/* some interior has media */
	bool radiosity;		/* global_settings { radiosity { } } */
	/* the radiosity records of finished passes (radiosity.h), one cache
	 * per slot of trace_terms_slot, filled between passes only; NULL
	 * without radiosity */
	struct rcache *rad_cache;
	struct sc_finish default_finish;
};

/* The terms trace_camera_ray sums: all of them for the beauty, one for a
 * light layer of render/aov.h.  The same rays are traced whichever are
 * summed, so a sample's terms add up to its beauty. */
enum {
	TRACE_TERM_DIRECT = 1,		/* the lights, shadowed */
	TRACE_TERM_CAUSTICS = 2,	/* the caustic maps' light */
	TRACE_TERM_EMISSION = 4,	/* ambient, emission, fog's own colour */
	TRACE_TERM_BACKGROUND = 8,	/* the sky where a ray leaves */
	TRACE_TERM_ALL = 15
};

/* The radiosity cache slot of a sum of terms: 0 for TRACE_TERM_ALL, then
 * one for each single term. */
int trace_terms_slot(unsigned terms);

struct tracer {
	const struct trace_scene *ts;
	unsigned terms;			/* TRACE_TERM_*: tracer_init sets ALL */
	struct sampler *smp;		/* the current camera sample's numbers */
	struct trace_counters count;
	int depth;			/* trace_ray's recursion depth */
	int radiosity_depth;		/* radiosity gathers above this ray */
	struct col3 *area_vis;		/* area-light grid cache */
	uint32_t *area_stamp;		/* area_vis[k] holds this shadow's */
	uint32_t area_generation;	/* value when its stamp is this */
	uint32_t area_samples;		/* taken since the last stop check */
	bool area_stopping;		/* a stop was seen mid-shadow */
	/* a shadow ray from a point in a medium with beams (beams.h): the
	 * casters block it even under negative shadows, as the beams carry
	 * their light there and no negative beam takes it away */
	bool media_shadow;
	uint32_t *occluder;		/* by light: world_occluded_cached's */
	struct radiosity_state *rad;	/* NULL without radiosity */
	cs_real hit_dist;		/* trace_ray's last first hit */
	/* by how much the caustic light of sub-pixel foci over their view
	 * texels exceeds what this tracer's rays saw of them
	 * (caustics_irradiance_facing), in the image's grey: the caller
	 * zeroes it and reads it around a sample (render.c's adaptive
	 * anti-aliasing splits where it matters) */
	cs_real foci_contrast;
};

/* Prepares the shared state; maps may be NULL.  Lives until
 * trace_scene_fini; scene, world and maps must outlive it. */
void trace_scene_init(struct trace_scene *ts, const struct sc_scene *scene,
		      const struct world *w, const struct caustic_maps *maps);
void trace_scene_fini(struct trace_scene *ts);

void tracer_init(struct tracer *t, const struct trace_scene *ts);
void tracer_fini(struct tracer *t);
/* Called as the tracer starts a tile: radiosity records it made for the
 * last tile are not seen any more (radiosity.h). */
void tracer_begin_tile(struct tracer *t);

/* The interiors containing point p, as a camera ray starting there is
 * inside them. */
void trace_media_at(const struct trace_scene *ts, struct vec3 p,
		    struct trace_media *m);

/* The surface camera ray r sees first (past no_image objects), as the
 * eye pass finds it; false where it sees the sky. */
bool trace_first_hit(const struct trace_scene *ts, const struct ray *r,
		     struct hit *h);

/* Linear RGB radiance along camera ray r starting inside media m; random
 * numbers come from smp.  Never NaN or Inf (such a sample counts in
 * count.nonfinite and gives black). */
struct col3 trace_camera_ray(struct tracer *t, const struct ray *r,
			     const struct trace_media *m, struct sampler *smp);

#endif
