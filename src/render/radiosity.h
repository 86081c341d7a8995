/*
 * radiosity: POV-Ray 3.7's radiosity, diffuse interreflection through an
 * irradiance cache (radiosity_cache.h).  At a diffuse point the light
 * arriving over the hemisphere is read from the cached gathers nearby,
 * or, where they are too few or too far, gathered afresh: the mean of
 * the radiance of cosine-weighted rays (each a full eye-pass trace whose
 * own diffuse points ask the cache again, one depth deeper, down to
 * recursion_limit), and cached.  The tracer traces the rays; this file
 * chooses them, combines what they bring and keeps the records.
 *
 * The image must not depend on the thread count, so a tracer sees the
 * records of the passes before its own (the pretrace's, shared and read
 * only) and those it made itself in the current tile, never another
 * tile's of the same pass (as POV-Ray 3.7 does for its reproducible
 * mode); radiosity_pretrace.c fills the shared cache pass by pass.
 */
#ifndef CSCENE_RADIOSITY_H
#define CSCENE_RADIOSITY_H

#include "cscene.h"

#include "base/vec.h"
#include "render/colour.h"
#include "render/radiosity_cache.h"
#include "render/sampler.h"
#include "scene/scene.h"

/* What the tracer offers: the radiance coming back along dir from the
 * point being shaded, traced at weight, and in *dist how far it went to
 * its first hit (INFINITY: none). */
struct radiosity_tracer {
	struct col3 (*trace)(void *ctx, struct vec3 dir, cs_real weight,
			     cs_real *dist);
	void *ctx;
};

/* What --stats says of radiosity. */
struct radiosity_stats {
	bool on;
	int passes;			/* pretrace passes run */
	uint64_t pretrace_points;	/* camera rays of the pretrace */
	uint64_t records;		/* in the cache after the pretrace */
	uint64_t lookups, gathers;	/* all passes, final included */
	double pretrace_seconds;
};

/* A render with light layers (render/aov.h) keeps one cache per sum of
 * terms: the beauty's and each layer's.  Their records stand at the same
 * points, as the same rays are traced whatever is summed, and each holds
 * its own part of the light, so that the layers still add up. */
#define RADIOSITY_SLOTS 5

/* One tracer's radiosity: the shared caches and its own records. */
struct radiosity_state {
	const struct rcache *shared;	/* finished passes', by slot; NULL:
					 * none */
	struct rcache own[RADIOSITY_SLOTS];	/* this tile's, this pass's */
	int slot;			/* which the next lookup uses */
	struct vec3 eye;		/* the camera: reuse scales with it */
	bool final;			/* the final pass, else a pretrace */
	uint64_t lookups, gathers;	/* for --stats */
};

void radiosity_state_init(struct radiosity_state *st,
			  const struct rcache *shared, struct vec3 eye,
			  bool final);
void radiosity_state_fini(struct radiosity_state *st);
/* A new tile: the records of the last one are no longer seen. */
void radiosity_begin_tile(struct radiosity_state *st);

/* Whether a point at radiosity depth depth gathers at all. */
bool radiosity_applies(const struct sc_radiosity *rs, int depth);

/* A point asking for its ambient light: where, its unit normal (the
 * perturbed one under normal on), its depth, and the weight of the
 * gathered light in the image. */
struct radiosity_point {
	struct vec3 p, n;
	int depth;
	cs_real weight;
};

/* POV-Ray's ambient colour from radiosity at pt: the mean radiance over
 * the hemisphere (E / pi), from the cache or gathered (each ray clamped
 * by max_sample), desaturated by gray_threshold, times brightness.  st
 * NULL: always gathered, nothing cached, with one ray below the top (for
 * rays of one wavelength, whose values are not the cache's RGB). */
struct col3 radiosity_ambient(const struct sc_radiosity *rs,
			      struct radiosity_state *st,
			      const struct radiosity_point *pt,
			      struct sampler *smp,
			      const struct radiosity_tracer *T);

#endif
