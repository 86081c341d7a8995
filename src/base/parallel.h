/*
 * parallel: one parallel_for over numbered jobs, on pthreads.  Threads take
 * the next job from one atomic counter, so which thread runs which job is
 * left to chance; results stay deterministic as long as a job writes only
 * its own results (and its worker's scratch) and the caller combines them
 * in job order afterwards, never in the order jobs finish.  Meant for
 * every parallel stage: the eye pass's tiles go through it.
 */
#ifndef CSCENE_PARALLEL_H
#define CSCENE_PARALLEL_H

#include "cscene.h"

/* One job: job in [0, njobs), worker in [0, threads), the same worker never
 * running two jobs at once. */
typedef void parallel_fn(void *ctx, size_t job, int worker);

struct parallel {
	int threads;		/* workers; below 1 means 1 */
	size_t stack_bytes;	/* of each thread started; 0: 8 MiB */
	/* NULL, or polled before each job: true drops the jobs not started */
	bool (*stop)(void);
	/* NULL: the calling thread is worker 0, beside threads - 1 started
	 * ones.  Else threads are started and the calling thread runs
	 * watch(ctx) (a progress display, say), then waits for them. */
	void (*watch)(void *ctx);
	/* NULL, or where job numbers come from instead of the counter of
	 * this call (a counter shared with other processes, say): a number
	 * at or past njobs ends the worker */
	uint64_t (*claim)(void *claim_ctx);
	void *claim_ctx;
};

/* Runs fn(ctx, job, worker) once for every job unless stopped, and returns
 * when all have ended.  A thread that cannot be started leaves its share
 * to the others (in the end to the calling thread).  Returns how many
 * workers ran, 1 to threads; their numbers are 0 to that minus 1. */
int parallel_for(const struct parallel *p, size_t njobs, parallel_fn *fn,
		 void *ctx);

#endif
