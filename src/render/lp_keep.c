/*
 * lp_keep.c: the traced blocks kept from one light pass to the next
 * (lp_keep.h).  The last pass's are sorted by light and block, found by
 * bisection; one found moves to the pass under way, so that each job
 * writes its own entries only and the threads need no lock (the bytes
 * held, the last pass's and this one's, are counted atomically).
 */
#include "cscene.h"

#include <assert.h>
#include <stdatomic.h>
#include <stdlib.h>

#include "base/alloc.h"
#include "render/lp_keep.h"

struct kept {
	size_t light;
	struct lp_block block;
	struct lp_traced *t;	/* NULL once moved to the pass under way */
};

struct lp_keep {
	struct kept *last;	/* the last pass's, sorted (cmp_kept) */
	size_t nlast, last_bytes;
	struct lp_traced **now;	/* the pass under way's, by job */
	size_t nnow;
	atomic_size_t held, found;	/* bytes of last's and now's */
};

struct lp_keep *lp_keep_new(void)
{
	return cs_calloc(1, sizeof(struct lp_keep));
}

static void free_last(struct lp_keep *k)
{
	for (size_t i = 0; i < k->nlast; i++)
		lp_traced_free(k->last[i].t);
	cs_free(k->last);
	k->last = NULL;
	k->nlast = 0;
	k->last_bytes = 0;
}

void lp_keep_clear(struct lp_keep *k)
{
	free_last(k);
	for (size_t i = 0; i < k->nnow; i++)
		lp_traced_free(k->now[i]);
	cs_free(k->now);
	k->now = NULL;
	k->nnow = 0;
}

void lp_keep_free(struct lp_keep *k)
{
	if (!k)
		return;
	lp_keep_clear(k);
	cs_free(k);
}

static int cmp_kept(const void *pa, const void *pb)
{
	const struct kept *a = pa, *b = pb;
	if (a->light != b->light)
		return a->light < b->light ? -1 : 1;
	if (a->block.face != b->block.face)
		return a->block.face < b->block.face ? -1 : 1;
	if (a->block.y0 != b->block.y0)
		return a->block.y0 < b->block.y0 ? -1 : 1;
	if (a->block.x0 != b->block.x0)
		return a->block.x0 < b->block.x0 ? -1 : 1;
	return 0;
}

void lp_keep_begin(struct lp_keep *k, size_t njobs)
{
	for (size_t i = 0; i < k->nnow; i++)
		lp_traced_free(k->now[i]);
	cs_free(k->now);
	k->now = cs_calloc(njobs ? njobs : 1, sizeof *k->now);
	k->nnow = njobs;
	atomic_init(&k->held, k->last_bytes);
	atomic_init(&k->found, 0);
}

/* The last pass's block of job j, taken for the pass under way if it
 * fits (NULL: none). */
static const struct lp_traced *take(struct lp_keep *k, size_t j,
				    const struct job *job,
				    const struct lp_light *L)
{
	struct kept key = { job->light, job->block, NULL };
	struct kept *e = k->nlast ? bsearch(&key, k->last, k->nlast,
					    sizeof *k->last, cmp_kept) : NULL;
	if (!e || !e->t || !lp_traced_fits(e->t, L, &job->block))
		return NULL;
	k->now[j] = e->t;
	e->t = NULL;
	return k->now[j];
}

void lp_keep_trace(struct lp_keep *k, size_t j, const struct job *job,
		   const struct lp_scene *S, const struct lp_light *L,
		   struct lp_scratch *s, struct lp_result *out)
{
	assert(j < k->nnow && !k->now[j]);
	const struct lp_traced *t = S->beams ? NULL : take(k, j, job, L);
	if (t) {
		lp_splat_traced(S, L, &job->block, s, t, out);
		atomic_fetch_add(&k->found, 1);
	} else {
		bool room = atomic_load(&k->held) < LP_KEEP_BYTES;
		lp_trace_block_kept(S, L, &job->block, s, out,
				    room ? &k->now[j] : NULL);
		if (k->now[j])
			atomic_fetch_add(&k->held, lp_traced_bytes(k->now[j]));
	}
}

void lp_keep_end(struct lp_keep *k, const struct job *jobs, size_t njobs,
		 size_t *found, size_t *bytes)
{
	assert(njobs == k->nnow);
	size_t held = atomic_load(&k->held);
	for (size_t i = 0; i < k->nlast; i++)	/* the ones not taken */
		held -= k->last[i].t ? lp_traced_bytes(k->last[i].t) : 0;
	free_last(k);
	k->last = cs_malloc((njobs ? njobs : 1) * sizeof *k->last);
	for (size_t j = 0; j < njobs; j++)
		if (k->now[j])
			k->last[k->nlast++] = (struct kept){ jobs[j].light,
				jobs[j].block, k->now[j] };
	qsort(k->last, k->nlast, sizeof *k->last, cmp_kept);
	cs_free(k->now);
	k->now = NULL;
	k->nnow = 0;
	k->last_bytes = held;
	*found = atomic_load(&k->found);
	*bytes = held;
}
