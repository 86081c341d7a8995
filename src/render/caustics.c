/*
 * caustics.c: the light pass as a whole (caustics.h).  It finds the
 * casters (casters.c), sets up each light's item buffer and ray grid
 * (caustics_lights.c), traces the wavefront blocks of all lights on the
 * threads (caustics_trace.c; one block is wavefront.c's), under mpirun
 * on all ranks (caustics_share.c), and builds
 * sparse illumination maps per receiving chart from the splats
 * (caustics_maps.c, which reads them back for the eye pass too), a run
 * of blocks at a time (caustics_passes.c), so that the splats held at
 * once follow a budget and not the density.  Given
 * the camera (caustics_build_viewed), rays whose kernel fits in a
 * pixel-sized view texel arrive as per-block bins instead and go to the
 * chart's view maps (viewgrid.h), so no map is finer than the image can
 * show.
 *
 * Results do not depend on the thread count: blocks are independent, and
 * each map texel sums its splats in one fixed order (light, block, ray).
 */
#include "cscene.h"

#include <string.h>

#include "base/alloc.h"
#include "base/clock.h"
#include "render/beams.h"
#include "render/casters.h"
#include "render/caustics.h"
#include "render/caustics_pass.h"
#include "render/imap.h"
#include "render/itembuf.h"
#include "render/lp_keep.h"
#include "render/render.h"
#include "render/viewgrid.h"
#include "render/wavefront.h"

static void free_pass(struct pass *P)
{
	for (size_t i = 0; i < P->nlights; i++) {
		itembuf_free((struct itembuf *)P->lights[i].ib);
		rg_free((struct rg_grid *)P->lights[i].grid);
	}
	cs_free(P->lights);
	cs_free(P->points);
	cs_free(P->jobs);
}

struct caustic_maps *caustics_build(const struct sc_scene *scene,
				    const struct world *w, int threads,
				    struct caustics_stats *st)
{
	return caustics_build_viewed(scene, w, NULL, threads, NULL, st);
}

struct caustic_maps *caustics_build_viewed(const struct sc_scene *scene,
					   const struct world *w,
					   const struct vg_view *view,
					   int threads, FILE *progress_out,
					   struct caustics_stats *st)
{
	return caustics_build_kept(scene, w, view, threads, progress_out, NULL,
				   st);
}

struct caustic_maps *caustics_build_kept(const struct sc_scene *scene,
					 const struct world *w,
					 const struct vg_view *view,
					 int threads, FILE *progress_out,
					 struct lp_keep *keep,
					 struct caustics_stats *st)
{
	memset(st, 0, sizeof *st);
	double t0 = clock_now(), c0 = clock_cpu_now();
	st->nlights = scene->nlights;
	st->skipped = true;
	if (!scene->global.caustics.enabled || !scene->nlights)
		return NULL;
	struct casters c = { 0 };
	casters_find(scene, &c);
	st->ncasters = c.n;
	struct vg_view scaled;
	if (view) {	/* texels in the casters' unit: scale-covariant maps */
		scaled = *view;
		vg_view_near(&scaled, &c);
		scaled.unit = caustics_view_unit(&c, &scaled);
	}
	struct pass P = { .scene = scene, .w = w, .casters = &c,
			  .view = view ? &scaled : NULL, .keep = keep };
	if (c.n)
		caustics_setup_lights(&P, st);
	if (!P.nlights) {
		free_pass(&P);
		casters_fini(&c);
		st->seconds = clock_now() - t0;
		return NULL;
	}
	st->skipped = false;
	caustics_setup_grids(&P, st);
	double ref = caustics_power_reference(&P);
	caustics_scale_lights(&P, ref);
	double t1 = clock_now(), c1 = clock_cpu_now();
	struct caustic_maps *m = cs_calloc(1, sizeof *m);
	m->power_scale = ref;
	m->negative = scene->global.caustics.shadow_rays_negative;
	m->covering = cs_malloc(P.nlights * sizeof *m->covering);
	for (size_t i = 0; i < P.nlights; i++)
		if (P.lights[i].refract)
			m->covering[m->ncovering++] = P.lights[i].source;
	const struct sc_caustics *cs = &scene->global.caustics;
	struct map_build *mb = caustics_maps_begin(m, cs, P.view);
	/* runs of jobs are traced and splatted in turn, and only a run's
	 * splats are held */
	size_t *run;
	st->runs = caustics_runs(&P, caustics_run_budget(&P), &run);
	size_t most = 1;
	for (size_t r = 0; r < st->runs; r++)
		most = run[r + 1] - run[r] > most ? run[r + 1] - run[r] : most;
	struct lp_result *res = cs_calloc(most, sizeof *res);
	struct progress bar;
	if (progress_out) {
		progress_start(&bar, progress_out, "light pass", P.njobs);
		P.bar = &bar;
	}
	atomic_init(&P.jobs_done, 0);
	st->blocks = P.njobs;
	if (keep)
		lp_keep_begin(keep, P.njobs);
	double trace = 0, trace_cpu = 0;
	bool stopped = false;
	for (size_t r = 0; r < st->runs && !stopped; r++) {
		size_t j0 = run[r], n = run[r + 1] - run[r];
		double b0 = clock_now(), bc0 = clock_cpu_now();
		caustics_share_trace(&P, mb, threads, j0, n, res, ref, st);
		trace += clock_now() - b0;
		trace_cpu += clock_cpu_now() - bc0;
		size_t bytes = caustics_run_bytes(res, n);
		st->run_bytes = bytes > st->run_bytes ? bytes : st->run_bytes;
		/* after a Ctrl-C: no image follows */
		stopped = caustics_share_stopped();
		if (!stopped)
			caustics_maps_add(mb, res, n, threads);
		/* maps cut short, on any rank: all leave after this batch */
		stopped = stopped || caustics_share_stopped();
		for (size_t j = 0; j < n; j++)
			lp_result_fini(&res[j]);
	}
	cs_free(res);
	cs_free(run);
	if (keep)
		lp_keep_end(keep, P.jobs, P.njobs, &st->blocks_kept,
			    &st->kept_bytes);
	if (P.bar)
		progress_finish(P.bar, atomic_load(&P.jobs_done));
	caustics_share_maps(mb, st);
	caustics_maps_end(mb);
	m->beams = bm_store_build(&P.beams, ref);
	free_pass(&P);
	if (stopped) {
		m->casters = c;
		caustics_free(m);
		return NULL;
	}
	m->casters = c;
	caustics_map_stats(m, st);
	st->nbeams = bm_store_count(m->beams);
	st->beam_bytes = bm_store_bytes(m->beams);
	double t2 = clock_now(), c2 = clock_cpu_now();
	st->trace_seconds = t1 - t0 + trace;
	st->splat_seconds = t2 - t1 - trace;
	st->seconds = t2 - t0;
	st->trace_cpu_seconds = c1 - c0 + trace_cpu;
	st->splat_cpu_seconds = c2 - c1 - trace_cpu;
	return m;
}

void caustics_free(struct caustic_maps *m)
{
	if (!m)
		return;
	for (size_t c = 0; c < m->ncharts; c++) {
		for (size_t i = 0; i < m->charts[c].nmaps; i++)
			imap_free(m->charts[c].maps[i]);
		cs_free(m->charts[c].maps);
	}
	cs_free(m->charts);
	casters_fini(&m->casters);
	cs_free(m->covering);
	bm_store_free(m->beams);
	cs_free(m);
}

bool caustics_is_caster(const struct caustic_maps *m,
			const struct sc_object *obj)
{
	return m && casters_id(&m->casters, obj) >= 0;
}

bool caustics_covers(const struct caustic_maps *m, const struct sc_light *l,
		     const struct sc_object *obj)
{
	if (!caustics_is_caster(m, obj))
		return false;
	for (size_t i = 0; i < m->ncovering; i++)
		if (m->covering[i] == l)
			return true;
	return false;
}

bool caustics_negative_shadows(const struct caustic_maps *m)
{
	return m && m->negative;
}
