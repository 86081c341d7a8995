/*
 * caustics_passes.c: the light pass in passes of bounded memory (issue
 * 16).  The jobs of all lights (blocks of their full-density grids) are
 * cut into consecutive runs, each holding at most a budget of ray traces
 * (cells times wavefronts), and caustics.c traces and splats one run at a
 * time into the same maps, dropping its splats before the next: the
 * memory of the splats follows the budget, not the density, so any
 * density max_rays allows is reachable.  Every run is a region of the
 * final grid, so each ray's kernel is the one of the final density from
 * the first pass on (what a progressive photon map's shrinking radius
 * only tends to), and the runs depend on the jobs alone, never on the
 * threads.
 *
 * With a view a run holds some 0.25 M traces, or the scene's pass_rays
 * if fewer.  A splat's map then follows its own size and the view's
 * texels, so runs change the memory and, at most, where each chart's
 * ladder of power-of-two texel sides lies, which the first run to reach
 * the chart sets from its splats' median footprint (caustics_maps.c;
 * t_caustics bounds what that changes).  A fixed kernel's texels follow
 * its radius alone.  Without a view a chart's splats below its unit are
 * held at its unit, so the first run's footprints rule its finest
 * detail: the pass is one run there unless pass_rays asks otherwise.
 */
#include "cscene.h"

#include <math.h>

#include "base/alloc.h"
#include "render/caustics_pass.h"
#include "render/wavefront.h"

/* Ray traces of a run: 256 blocks of one wavefront, the batch the pass
 * had with a view for lights without dispersion (enough to keep the
 * threads busy, few enough that a run's splats, ~100 bytes a trace,
 * stay small beside the maps). */
#define RUN_TRACES (256.0 * LP_BLOCK * LP_BLOCK)

/* Traces of job j at most: its block's cells, whole, times the light's
 * wavefronts. */
static double job_traces(const struct pass *P, size_t j)
{
	const struct lp_light *L = &P->lights[P->jobs[j].light];
	return (double)LP_BLOCK * LP_BLOCK * L->nwaves;
}

double caustics_run_budget(const struct pass *P)
{
	const struct sc_caustics *cs = &P->scene->global.caustics;
	double budget = P->view ? RUN_TRACES : HUGE_VAL;
	if (cs->pass_rays > 0 && cs->pass_rays < budget)
		budget = cs->pass_rays;
	return budget;
}

size_t caustics_runs(const struct pass *P, double budget, size_t **start)
{
	size_t n = 0, cap = 0;
	size_t *s = NULL;
	double held = 0;
	for (size_t j = 0; j < P->njobs; j++) {
		double t = job_traces(P, j);
		if (j == 0 || held + t > budget) {	/* a run has one job at least */
			CS_GROW(s, cap, n + 2);
			s[n++] = j;
			held = 0;
		}
		held += t;
	}
	CS_GROW(s, cap, n + 1);
	s[n] = P->njobs;
	*start = s;
	return n;
}

size_t caustics_run_bytes(const struct lp_result *res, size_t n)
{
	size_t bytes = 0;
	for (size_t j = 0; j < n; j++)
		bytes += res[j].nsplats * sizeof *res[j].splats +
			 res[j].nbins * sizeof *res[j].bins;
	return bytes;
}
