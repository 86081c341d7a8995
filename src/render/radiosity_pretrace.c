/*
 * radiosity_pretrace.c: the pretrace of radiosity_pretrace.h.  The grid
 * steps follow POV-Ray 3.7 (view.cpp, radiositytask.cpp): start and end
 * sizes in pixels are pretrace_start and pretrace_end times the larger
 * side of the film (at least 1), the step halves each pass and stops at
 * the end size, and each point is jittered by up to half of min(1, step
 * / 2) pixels.  A pass's records stay with their tile until the pass
 * ends: which thread traced which tile leaves no trace in the cache.
 * The pretrace's colours are thrown away (POV-Ray shows them as a
 * mosaic preview).
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>

#include "base/alloc.h"
#include "base/clock.h"
#include "base/parallel.h"
#include "render/radiosity.h"
#include "render/radiosity_pretrace.h"
#include "render/render.h"
#include "render/sampler.h"

/* Tile side in pixels: large, so a coarse pass's points still see each
 * other's records; small enough for two threads to share a small film */
#define PRETRACE_TILE 32
/* Workers recurse as deep as the eye pass's (render.c) */
#define PRETRACE_STACK_BYTES (16u << 20)
/* Marks the pretrace's sample keys apart from the eye pass's */
#define PRETRACE_KEY_TAG 0x5052455452414345ULL

struct pretrace {
	const struct trace_scene *ts;
	const struct camera *cam;
	const struct trace_media *camera_media;
	int width, height;
	uint64_t seed;
	int slot;			/* trace_terms_slot of the terms */
	int pass;
	cs_real step;			/* pixels between grid points */
	int tiles_x;
	struct tracer *tracers;		/* by worker */
	struct rcache *tile_records;	/* by tile, of the current pass */
	uint64_t *points;		/* by tile */
};

/* One grid point (gx, gy) of the pass: its camera ray, traced for the
 * records it leaves. */
static void trace_point(struct pretrace *p, struct tracer *t, int gx, int gy)
{
	uint64_t where = (uint64_t)gy * ((uint64_t)p->width + 1) + (uint64_t)gx;
	struct sampler smp = sampler_start(p->seed, where,
					   PRETRACE_KEY_TAG + (uint64_t)p->pass);
	cs_real jitter = fmin(1.0, p->step / 2);
	cs_real fx = (gx + 0.5) * p->step + (sampler_next(&smp) - 0.5) * jitter;
	cs_real fy = (gy + 0.5) * p->step + (sampler_next(&smp) - 0.5) * jitter;
	struct ray r;
	if (!camera_ray(p->cam, fx, fy, &r))
		return;
	struct trace_media m = *p->camera_media;
	if (camera_moves_origin(p->cam) && p->ts->any_interior)
		trace_media_at(p->ts, r.org, &m);
	trace_camera_ray(t, &r, &m, &smp);
}

/* The first grid index whose point's centre lies at or past pixel x0. */
static int first_index(cs_real x0, cs_real step)
{
	return (int)ceil(x0 / step - 0.5);
}

static void pretrace_tile(void *ctx, size_t tile, int worker)
{
	struct pretrace *p = ctx;
	struct tracer *t = &p->tracers[worker];
	tracer_begin_tile(t);
	int x0 = (int)(tile % (size_t)p->tiles_x) * PRETRACE_TILE;
	int y0 = (int)(tile / (size_t)p->tiles_x) * PRETRACE_TILE;
	int x1 = x0 + PRETRACE_TILE < p->width ? x0 + PRETRACE_TILE : p->width;
	int y1 = y0 + PRETRACE_TILE < p->height ? y0 + PRETRACE_TILE : p->height;
	uint64_t n = 0;
	for (int gy = first_index(y0, p->step); (gy + 0.5) * p->step < y1; gy++)
		for (int gx = first_index(x0, p->step);
		     (gx + 0.5) * p->step < x1; gx++) {
			trace_point(p, t, gx, gy);
			n++;
		}
	p->points[tile] = n;
	/* the tile's records wait for the end of the pass */
	struct rcache done = t->rad->own[p->slot];
	t->rad->own[p->slot] = p->tile_records[tile];
	p->tile_records[tile] = done;
}

/* POV-Ray's pretrace sizes in pixels: the start, and the end. */
static void sizes(const struct sc_radiosity *rs, int width, int height,
		  cs_real *start, cs_real *end)
{
	cs_real side = width > height ? width : height;
	*start = fmax(1.0, side * rs->pretrace_start);
	*end = fmin(*start, fmax(1.0, side * rs->pretrace_end));
}

static void run_pass(struct pretrace *p, int nthreads, size_t ntiles,
		     struct radiosity_stats *stats)
{
	struct parallel par = { .threads = nthreads,
				.stack_bytes = PRETRACE_STACK_BYTES,
				.stop = render_stop_requested };
	parallel_for(&par, ntiles, pretrace_tile, p);
	for (size_t i = 0; i < ntiles; i++) {
		rcache_append(&p->ts->rad_cache[p->slot], &p->tile_records[i]);
		rcache_clear(&p->tile_records[i]);
		stats->pretrace_points += p->points[i];
		p->points[i] = 0;
	}
	stats->passes++;
}

/* All passes for the sum of terms the tracers are set to. */
static void run_passes(struct pretrace *p, int nthreads, size_t ntiles,
		       struct radiosity_stats *stats)
{
	const struct sc_radiosity *rs = &p->ts->scene->global.radiosity;
	cs_real start, end;
	sizes(rs, p->width, p->height, &start, &end);
	p->pass = 0;
	for (p->step = start;; p->step = fmax(p->step / 2, end), p->pass++) {
		run_pass(p, nthreads, ntiles, stats);
		if (p->step <= end || render_stop_requested())
			break;
	}
}

void radiosity_pretrace(const struct trace_scene *ts, const struct camera *cam,
			const struct trace_media *camera_media, int width,
			int height, uint64_t seed, int nthreads,
			const unsigned *terms, int nterms,
			struct radiosity_stats *stats)
{
	assert(ts->rad_cache);
	double t0 = clock_now();
	int tiles_x = (width + PRETRACE_TILE - 1) / PRETRACE_TILE;
	size_t ntiles = (size_t)tiles_x *
			(size_t)((height + PRETRACE_TILE - 1) / PRETRACE_TILE);
	struct pretrace p = { ts, cam, camera_media, width, height, seed, 0, 0,
			      0, tiles_x, NULL, NULL, NULL };
	p.tracers = cs_calloc((size_t)nthreads, sizeof *p.tracers);
	p.tile_records = cs_calloc(ntiles, sizeof *p.tile_records);
	p.points = cs_calloc(ntiles, sizeof *p.points);
	for (int i = 0; i < nthreads; i++) {
		tracer_init(&p.tracers[i], ts);
		p.tracers[i].rad->final = false;
	}
	for (size_t i = 0; i < ntiles; i++)
		rcache_init(&p.tile_records[i]);
	for (int k = 0; k < nterms && !render_stop_requested(); k++) {
		for (int i = 0; i < nthreads; i++)
			p.tracers[i].terms = terms[k];
		p.slot = trace_terms_slot(terms[k]);
		run_passes(&p, nthreads, ntiles, stats);
		if (k == 0)
			stats->records = ts->rad_cache[p.slot].n;
	}
	for (int i = 0; i < nthreads; i++) {
		stats->lookups += p.tracers[i].rad->lookups;
		stats->gathers += p.tracers[i].rad->gathers;
		tracer_fini(&p.tracers[i]);
	}
	for (size_t i = 0; i < ntiles; i++)
		rcache_fini(&p.tile_records[i]);
	cs_free(p.tracers);
	cs_free(p.tile_records);
	cs_free(p.points);
	stats->on = true;
	stats->pretrace_seconds = clock_now() - t0;
}
