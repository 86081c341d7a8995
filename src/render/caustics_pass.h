/*
 * caustics_pass: what the files of the light pass share (caustics.c,
 * caustics_lights.c, caustics_trace.c, caustics_maps.c): the pass under
 * way and the maps it leaves.  The eye pass reads caustics.h only.
 */
#ifndef CSCENE_CAUSTICS_PASS_H
#define CSCENE_CAUSTICS_PASS_H

#include "cscene.h"

#include "accel/world.h"
#include "base/parallel.h"
#include "render/casters.h"
#include "render/caustics.h"
#include "render/imap.h"
#include "render/wavefront.h"
#include "scene/scene.h"

/* Levels of a chart's map pyramid (texels up to 2^11 times the finest). */
#define MAP_LEVELS 12

/* Threads the pass will use at most. */
#define MAX_THREADS 256

struct job {
	size_t light;
	struct lp_block block;
};

/* A receiving chart's maps: level L has texels 2^L times the finest, and
 * holds the splats that are about 1 to 2 of its texels wide, so a
 * strongly diverging ray costs a few coarse texels instead of thousands
 * of fine ones.  Irradiance is the sum over levels. */
struct chart {
	uint64_t key;
	struct imap *level[MAP_LEVELS];	/* NULL where no splat went */
	double texel;		/* of level 0 */
	/* the view texel maps of the rays binned as points (viewgrid.h),
	 * one per view level that received some, texel 2^level */
	struct view_map {
		int level;
		struct imap *map;
	} *views;
	size_t nviews;
};

struct caustic_maps {
	struct chart *charts;	/* sorted by key */
	size_t ncharts;
	struct casters casters;
	bool negative;
	double power_scale;	/* of the maps' texels: the power reference */
	const struct sc_light **covering;	/* lights shot that refract */
	size_t ncovering;
};

struct pass {
	const struct sc_scene *scene;
	const struct world *w;
	struct casters *casters;
	struct lp_light *lights;
	size_t nlights;
	struct sc_light *points;	/* the lights shot, area lights split */
	size_t npoints;
	struct job *jobs;
	size_t njobs, cap_jobs;
	const struct vg_view *view;	/* NULL: no view maps */
};

static inline double mean3(const double v[3])
{
	return (v[0] + v[1] + v[2]) / 3;
}

/* caustics_lights.c.  The lights of the pass, each with its item buffer
 * (lights that see no caster are dropped). */
void caustics_setup_lights(struct pass *P, struct caustics_stats *st);
/* Each light's wavefronts, density and grid, and its blocks as jobs. */
void caustics_setup_grids(struct pass *P, struct caustics_stats *st);
/* The power the pass carries its powers relative to, and dividing the
 * lights' powers by it. */
double caustics_power_reference(const struct pass *P);
void caustics_scale_lights(struct pass *P, double ref);
/* The unit of the view texels for these casters. */
double caustics_view_unit(const struct casters *c, const struct vg_view *view);

/* caustics_trace.c.  fn on the threads (at most MAX_THREADS and njobs). */
void caustics_run_jobs(int threads, size_t njobs, bool stoppable,
		       parallel_fn *fn, void *ctx);
/* Traces every job into res[job], and sums them into st. */
void caustics_trace_all(struct pass *P, int threads, struct lp_result *res,
			double ref, struct caustics_stats *st);

/* caustics_maps.c.  The maps of all jobs' splats and bins, and their
 * part of the stats. */
void caustics_build_maps(struct caustic_maps *m, const struct lp_result *res,
			 size_t njobs, const struct sc_caustics *cs,
			 const struct vg_view *view, int threads);
void caustics_map_stats(const struct caustic_maps *m,
			struct caustics_stats *st);

#endif
