/*
 * caustics_share.c: a batch of the light pass's jobs across the ranks of
 * a cluster (base/cluster.h, issue 17).  The ranks draw chunks of the
 * batch from one counter, so a slower rank takes fewer; each traces its
 * chunks on its threads, and every rank then receives every chunk's
 * results.  A job's result does not depend on who traced it, so each
 * rank builds, in job order, the maps one process builds: the same
 * bytes, and every rank holds them for its share of the eye pass.
 */
#include "cscene.h"

#include <string.h>

#include "base/alloc.h"
#include "base/cluster.h"
#include "render/beams.h"
#include "render/caustics_pass.h"
#include "render/render.h"

/* Jobs drawn at a time: a batch of 256 in 16 draws, enough for a slow
 * rank to take fewer, few enough that the counter costs nothing. */
#define CHUNK 16

struct bytes {
	char *p;
	size_t n, cap;
};

static void put(struct bytes *b, const void *p, size_t n)
{
	if (!n)
		return;	/* p may be NULL */
	cs_grow((void **)&b->p, &b->cap, b->n + n, 1);
	memcpy(b->p + b->n, p, n);
	b->n += n;
}

/* A chunk: its number, then per job the result's fields, its splats and
 * its bins. */
static void put_chunk(struct bytes *b, uint64_t chunk,
		      const struct lp_result *res, size_t k)
{
	put(b, &chunk, sizeof chunk);
	for (size_t j = 0; j < k; j++) {
		put(b, &res[j], sizeof res[j]);
		put(b, res[j].splats, res[j].nsplats * sizeof *res[j].splats);
		put(b, res[j].bins, res[j].nbins * sizeof *res[j].bins);
	}
}

static const char *take(const char *at, void *p, size_t n)
{
	memcpy(p, at, n);
	return at + n;
}

/* Another rank's chunks in [at, end) into res; their rays to *rays. */
static void take_chunks(const char *at, const char *end, size_t n,
			struct lp_result *res, uint64_t *rays)
{
	while (at < end) {
		uint64_t chunk;
		at = take(at, &chunk, sizeof chunk);
		size_t k0 = (size_t)chunk * CHUNK;
		size_t k = n - k0 < CHUNK ? n - k0 : CHUNK;
		for (size_t j = k0; j < k0 + k; j++) {
			struct lp_result *r = &res[j];
			at = take(at, r, sizeof *r);
			r->splats = cs_malloc(r->nsplats * sizeof *r->splats + 1);
			at = take(at, r->splats, r->nsplats * sizeof *r->splats);
			r->cap = r->nsplats;
			r->bins = cs_malloc(r->nbins * sizeof *r->bins + 1);
			at = take(at, r->bins, r->nbins * sizeof *r->bins);
			*rays += r->rays_shot;
		}
	}
}

static uint64_t rays_of(const struct lp_result *res, size_t k)
{
	uint64_t rays = 0;
	for (size_t j = 0; j < k; j++)
		rays += res[j].rays_shot;
	return rays;
}

void caustics_share_trace(struct pass *P, int threads, size_t j0, size_t n,
			  struct lp_result *res, double ref,
			  struct caustics_stats *st)
{
	int ranks = cluster_size(), rank = cluster_rank();
	st->ranks = ranks;
	/* a beam names its medium by the rank's own interior */
	bool beams = bm_scene_has_media(P->scene) || P->scene->nfogs;
	if (ranks == 1 || beams) {
		caustics_trace_jobs(P, threads, j0, n, res, ref, st);
		if (rank < CAUSTICS_RANK_STATS)
			st->rank_rays[rank] += rays_of(res, n);
		return;
	}
	/* the bar follows the whole batch, not the chunks */
	struct progress *bar = P->bar;
	P->bar = NULL;
	size_t done = atomic_load(&P->jobs_done) + n;
	struct caustics_stats ignored = { 0 };
	struct bytes mine = { 0 };
	struct cluster_counter *counter = cluster_counter_open();
	for (;;) {
		uint64_t chunk = cluster_counter_next(counter);
		if (chunk >= (n + CHUNK - 1) / CHUNK || render_stop_requested())
			break;
		size_t k0 = (size_t)chunk * CHUNK;
		size_t k = n - k0 < CHUNK ? n - k0 : CHUNK;
		caustics_trace_jobs(P, threads, j0 + k0, k, res + k0, ref, &ignored);
		put_chunk(&mine, chunk, res + k0, k);
		if (rank < CAUSTICS_RANK_STATS)
			st->rank_rays[rank] += rays_of(res + k0, k);
	}
	cluster_counter_close(counter);
	void *all;
	size_t *sizes = cs_calloc((size_t)ranks, sizeof *sizes);
	cluster_allgather(mine.p, mine.n, &all, sizes);
	const char *at = all;
	for (int r = 0; r < ranks; r++)
		st->shared_bytes += sizes[r];
	for (int r = 0; r < ranks; r++) {
		uint64_t rays = 0;
		if (r != rank)
			take_chunks(at, at + sizes[r], n, res, &rays);
		if (r < CAUSTICS_RANK_STATS)
			st->rank_rays[r] += rays;
		at += sizes[r];
	}
	cs_free(all);
	cs_free(sizes);
	cs_free(mine.p);
	caustics_count_jobs(P, res, n, ref, st);
	P->bar = bar;
	atomic_store(&P->jobs_done, done);
	if (bar)
		progress_update(bar, done);
}

bool caustics_share_stopped(void)
{
	return !cluster_all(!render_stop_requested());
}
