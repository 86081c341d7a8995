/*
 * caustics_pass: what the files of the light pass share (caustics.c,
 * caustics_lights.c, caustics_trace.c, caustics_maps.c): the pass under
 * way and the maps it leaves.  The eye pass reads caustics.h only.
 */
#ifndef CSCENE_CAUSTICS_PASS_H
#define CSCENE_CAUSTICS_PASS_H

#include "cscene.h"

#include <stdatomic.h>

#include "accel/world.h"
#include "base/parallel.h"
#include "base/table.h"
#include "render/beams.h"
#include "render/casters.h"
#include "render/caustics.h"
#include "render/imap.h"
#include "render/progress.h"
#include "render/wavefront.h"
#include "scene/scene.h"

/* Levels a splat may climb above its floor (texels 2^40 times finer
 * than its sigma would overflow nothing: this only bounds the loop). */
#define MAP_LEVEL_SPAN 40

/* Threads the pass will use at most. */
#define MAX_THREADS 256

struct job {
	size_t light;
	struct lp_block block;
};

/* A receiving chart's maps: one per texel side unit 2^L used, each
 * holding the splats that are about 2 to 4 of its texels wide, so a
 * strongly diverging ray costs a few coarse texels instead of thousands
 * of fine ones; the view texel bins (viewgrid.h) go to the map of their
 * side.  Irradiance is the sum over the maps.  With a view the unit is
 * the view's and no splat goes finer than half its view texel; without,
 * it is half the median ray spacing of the chart's splats. */
struct chart {
	uint64_t key;
	double unit;		/* texel side of level 0 */
	bool unit_set;
	double sigma_fixed;	/* texels, at level 0 only; 0: adaptive */
	struct imap **maps;	/* in the order first used */
	size_t nmaps;
};

struct caustic_maps {
	struct chart *charts;	/* sorted by key */
	size_t ncharts;
	struct casters casters;
	bool negative;
	double power_scale;	/* of the maps' texels: the power reference */
	const struct sc_light **covering;	/* lights shot that refract */
	size_t ncovering;
	struct bm_store *beams;	/* volumetric caustics; NULL: none */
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
	struct progress *bar;		/* NULL: no progress shown */
	atomic_size_t jobs_done;	/* for the bar, over all batches */
	struct bm_list beams;	/* the jobs', in job order */
	struct lp_keep *keep;	/* the last frame's traced blocks (lp_keep.h);
				 * NULL: none */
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

/* caustics_view.c.  Unmarks the pixels of L's item buffer whose light the
 * eye's importance map im never sees (importance.h) and returns the ray
 * cells per pixel side the seen ones ask for at most (0: none is seen). */
struct imp_map;
double caustics_view_cells(const struct pass *P, struct lp_light *L,
			   const struct imp_map *im, struct caustics_stats *st);
/* What each seen pixel asks is left in L->view_want; from it, the rays of
 * one wavefront of the grid whose pixels get what they ask, up to
 * clip_max cells per side, and setting L's grid to the densest such grid
 * of at most rays (freeing view_want): true when rays cut it. */
double caustics_view_rays(const struct lp_light *L, double clip_max);
bool caustics_view_grid(struct lp_light *L, double clip_max, double rays);

/* caustics_trace.c.  fn on the threads (at most MAX_THREADS and njobs). */
void caustics_run_jobs(int threads, size_t njobs, bool stoppable,
		       parallel_fn *fn, void *ctx);
/* The same, the calling thread running watch(ctx) (NULL: none) while the
 * workers run. */
void caustics_run_watched(int threads, size_t njobs, bool stoppable,
			  parallel_fn *fn, void (*watch)(void *ctx), void *ctx);
/* Traces jobs [j0, j0 + n) into res[0 .. n), and adds them to st. */
void caustics_trace_jobs(struct pass *P, int threads, size_t j0, size_t n,
			 struct lp_result *res, double ref,
			 struct caustics_stats *st);

/* What n traced jobs' results add to st; their beams move to P's. */
void caustics_count_jobs(struct pass *P, struct lp_result *res, size_t n,
			 double ref, struct caustics_stats *st);

/* caustics_passes.c.  The ray traces one run of jobs may hold (the
 * scene's pass_rays, or the pass's own budget), P's jobs cut into runs of
 * at most budget (each run one job at least): *start (to cs_free) holds
 * the returned count + 1 offsets into P->jobs; and the bytes of n traced
 * jobs' splats and bins. */
double caustics_run_budget(const struct pass *P);
size_t caustics_runs(const struct pass *P, double budget, size_t **start);
size_t caustics_run_bytes(const struct lp_result *res, size_t n);

/* caustics_share.c.  caustics_trace_jobs over the ranks of a cluster.
 * Each rank builds some bands of the maps (caustics_maps_band_owner):
 * res then holds, per job, the splats and bins that reach this rank's
 * bands, and mb the units and maps, in one process's order, of the
 * charts they land on, and P's beams gain every rank's, in job order.
 * A cluster of one traces them all.  The rank of each job's tracer adds
 * its rays to st->rank_rays. */
struct map_build;
void caustics_share_trace(struct pass *P, struct map_build *mb, int threads,
			  size_t j0, size_t n, struct lp_result *res,
			  double ref, struct caustics_stats *st);
/* Whether a stop was requested on any rank; then every rank takes it as
 * its own (render_request_stop).  Collective. */
bool caustics_share_stopped(void);
/* Every rank's finished bands to every rank, after the last batch. */
void caustics_share_maps(struct map_build *mb, struct caustics_stats *st);

/* caustics_maps.c.  The maps made from batches of jobs' splats and bins
 * (each batch's in job order: the maps do not depend on the threads nor,
 * with a view, on the batches), and their part of the stats.  Without a
 * view, or with fixed kernels, the first batch sets each chart's texels
 * from its splats: give all jobs as one batch then. */
struct map_build {
	struct caustic_maps *m;
	const struct sc_caustics *cs;
	const struct vg_view *view;
	struct table index;	/* chart key -> index in m->charts */
	size_t cap_charts;
	/* the bands built here: those of rank among ranks (1: all) */
	int rank, ranks;
};
struct map_build *caustics_maps_begin(struct caustic_maps *m,
				      const struct sc_caustics *cs,
				      const struct vg_view *view);
void caustics_maps_add(struct map_build *mb, const struct lp_result *res,
		       size_t njobs, int threads);
/* Under mpirun (caustics_share.c): which of ranks builds band `band`
 * (caustics_maps_band of a texel row) of chart key's map of that texel
 * side; mb's rank and ranks restrict building to the rank's bands. */
int caustics_maps_band_owner(uint64_t key, double texel, int32_t band,
			     int ranks);
int32_t caustics_maps_band(int32_t y);
/* Whether chart key has its unit (the chart is made if new); setting it
 * from the areas (reordered) and the least and greatest u and v of the
 * splats of the first batch that reaches it, as caustics_maps_add does. */
bool caustics_maps_has_unit(struct map_build *mb, uint64_t key);
void caustics_maps_set_unit(struct map_build *mb, uint64_t key, float *areas,
			    size_t n, double ulo, double uhi);
/* Chart key's map of this texel side, made if missing: making them in
 * one process's order keeps the order its irradiance sums them in. */
struct imap *caustics_maps_map(struct map_build *mb, uint64_t key,
			       double texel);
/* The texel side of sp's map, on a chart with its unit, and the bands
 * its kernel reaches (false: none, the kernel is dropped); a view bin's
 * texel side.  Thread-safe: no chart is made. */
bool caustics_maps_splat_bands(const struct map_build *mb,
			       const struct lp_splat *sp, double *texel,
			       int32_t *band0, int32_t *band1);
double caustics_maps_bin_texel(const struct map_build *mb,
			       const struct vg_bin *b);
/* Sorts the charts for reading, and frees mb. */
void caustics_maps_end(struct map_build *mb);
void caustics_map_stats(const struct caustic_maps *m,
			struct caustics_stats *st);

#endif
