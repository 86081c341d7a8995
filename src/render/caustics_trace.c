/*
 * caustics_trace.c: the light pass's jobs traced on the threads, one
 * block of a light's grid each (wavefront.c), and what the blocks found
 * summed into the stats in job order.
 */
#include "cscene.h"

#include <time.h>

#include "base/parallel.h"
#include "render/beams.h"
#include "render/casters.h"
#include "render/caustics_pass.h"
#include "render/lp_keep.h"
#include "render/render.h"
#include "render/wavefront.h"

/* Runs fn(ctx, j, worker) for j in [0, njobs) on at most threads workers
 * (base/parallel.h), as many as there are jobs and MAX_THREADS allow, so
 * that worker < threads for the callers' per-worker arrays.  A stoppable
 * loop ends early once a stop is requested, leaving the jobs not run as
 * they were. */
void caustics_run_jobs(int threads, size_t njobs, bool stoppable,
		       parallel_fn *fn, void *ctx)
{
	caustics_run_watched(threads, njobs, stoppable, fn, NULL, ctx);
}

void caustics_run_watched(int threads, size_t njobs, bool stoppable,
			  parallel_fn *fn, void (*watch)(void *ctx), void *ctx)
{
	if (threads < 1)
		threads = 1;
	if (threads > MAX_THREADS)
		threads = MAX_THREADS;
	if ((size_t)threads > njobs)
		threads = njobs ? (int)njobs : 1;
	struct parallel p = { .threads = threads, .watch = watch };
	p.stop = stoppable ? render_stop_requested : NULL;
	parallel_for(&p, njobs, fn, ctx);
}

struct trace_ctx {
	const struct lp_scene *S;
	const struct lp_light *lights;
	const struct job *jobs;
	struct lp_result *results;
	struct lp_scratch **scratch;
	struct pass *P;
	size_t until;		/* jobs_done once this batch is traced */
};

static void trace_job(void *ctx, size_t j, int worker)
{
	struct trace_ctx *t = ctx;
	const struct job *job = &t->jobs[j];
	if (t->P->keep)
		lp_keep_trace(t->P->keep, (size_t)(job - t->P->jobs), job, t->S,
			      &t->lights[job->light], t->scratch[worker],
			      &t->results[j]);
	else
		lp_trace_block(t->S, &t->lights[job->light], &job->block,
			       t->scratch[worker], &t->results[j]);
	atomic_fetch_add(&t->P->jobs_done, 1);
}

/* The light pass's bar, drawn on the calling thread while the workers
 * trace a batch (base/parallel.h's watch). */
static void watch_batch(void *ctx)
{
	struct trace_ctx *t = ctx;
	while (atomic_load(&t->P->jobs_done) < t->until &&
	       !render_stop_requested()) {
		struct timespec pause = { 0, 100000000L };	/* 0.1 s */
		nanosleep(&pause, NULL);
		progress_update(t->P->bar, atomic_load(&t->P->jobs_done));
	}
}

void caustics_trace_jobs(struct pass *P, int threads, size_t j0, size_t n,
			 struct lp_result *res, double ref,
			 struct caustics_stats *st)
{
	const struct sc_caustics *cs = &P->scene->global.caustics;
	struct lp_scene S = {
		.w = P->w, .caster_id = casters_id,
		.caster_group = casters_group, .ctx = P->casters,
		.max_depth = cs->max_depth > 0 ? cs->max_depth : 10,
		.min_power = cs->min_power >= 0 ? cs->min_power : 1e-4,
		.negative_shadows = cs->shadow_rays_negative,
		.view = P->view, .atlases = P->casters->atlases,
	};
	struct bm_config beams = { P->scene };
	if (bm_scene_has_media(P->scene) || P->scene->nfogs)
		S.beams = &beams;
	int nw = threads < 1 ? 1 : threads > MAX_THREADS ? MAX_THREADS : threads;
	struct lp_scratch *scratch[MAX_THREADS];
	for (int i = 0; i < nw; i++)
		scratch[i] = lp_scratch_new();
	struct trace_ctx t = { &S, P->lights, P->jobs + j0, res, scratch, P,
			       j0 + n };
	caustics_run_watched(nw, n, true, trace_job, P->bar ? watch_batch : NULL,
			     &t);
	for (int i = 0; i < nw; i++)
		lp_scratch_free(scratch[i]);
	caustics_count_jobs(P, res, n, ref, st);
}

void caustics_count_jobs(struct pass *P, struct lp_result *res, size_t n,
			 double ref, struct caustics_stats *st)
{
	for (size_t j = 0; j < n; j++) {
		st->rays_shot += res[j].rays_shot;
		st->rays_to_casters += res[j].rays_to_casters;
		st->splats += res[j].nsplats + res[j].points;
		st->points += res[j].points;
		st->bins += res[j].nbins;
		st->power_carried += ref * mean3(res[j].point_power);
		st->power_sent += ref * mean3(res[j].power_sent);
		st->power_shadow += ref * mean3(res[j].power_shadow);
		bm_list_append(&P->beams, &res[j].beams);
		for (size_t i = 0; i < res[j].nsplats; i++) {
			const float *p = res[j].splats[i].power;
			st->power_carried += ref * ((double)p[0] + (double)p[1] +
						    (double)p[2]) / 3;
		}
	}
	st->waves = P->nlights ? P->lights[0].nwaves : 0;
}
