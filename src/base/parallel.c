/*
 * parallel.c: the threads of parallel_for, started for one call and
 * joined at its end (a pass runs for seconds; starting threads costs
 * microseconds, so no pool is kept between calls).
 */
#include "cscene.h"

#include <pthread.h>
#include <stdatomic.h>

#include "base/alloc.h"
#include "base/parallel.h"

/* glibc sizes a thread's stack by ulimit -s, so a user's small limit
 * would crash a deep trace; every worker gets this much (address space
 * only: pages are touched as the stack grows). */
#define PARALLEL_STACK_BYTES (8u << 20)

struct run {
	const struct parallel *p;
	size_t njobs;
	parallel_fn *fn;
	void *ctx;
	atomic_size_t next;
};

struct thread {
	struct run *run;
	int worker;
	pthread_t tid;
};

static void work(struct run *r, int worker)
{
	for (;;) {
		if (r->p->stop && r->p->stop())
			return;
		uint64_t j = r->p->claim ? r->p->claim(r->p->claim_ctx)
					 : atomic_fetch_add(&r->next, 1);
		if (j >= r->njobs)
			return;
		r->fn(r->ctx, j, worker);
	}
}

static void *thread_main(void *arg)
{
	struct thread *t = arg;
	work(t->run, t->worker);
	return NULL;
}

/* Starts workers first.. first + n - 1 in order; stops at the first
 * failure, so the numbers of those started stay contiguous.  Returns how
 * many started. */
static int start(struct thread *th, struct run *r, int first, int n)
{
	pthread_attr_t attr;
	pthread_attr_init(&attr);
	pthread_attr_setstacksize(&attr, r->p->stack_bytes ? r->p->stack_bytes
				  : PARALLEL_STACK_BYTES);
	int started = 0;
	for (; started < n; started++) {
		struct thread *t = &th[started];
		t->run = r;
		t->worker = first + started;
		if (pthread_create(&t->tid, &attr, thread_main, t) != 0)
			break;
	}
	pthread_attr_destroy(&attr);
	return started;
}

int parallel_for(const struct parallel *p, size_t njobs, parallel_fn *fn,
		 void *ctx)
{
	struct run r = { .p = p, .njobs = njobs, .fn = fn, .ctx = ctx };
	atomic_init(&r.next, 0);
	int threads = p->threads > 1 ? p->threads : 1;
	struct thread *th = cs_malloc((size_t)threads * sizeof *th);
	int started, workers;
	if (p->watch) {
		started = start(th, &r, 0, threads);
		if (started == 0)
			work(&r, 0);
		p->watch(ctx);
		workers = started ? started : 1;
	} else {
		started = start(th, &r, 1, threads - 1);
		work(&r, 0);
		workers = started + 1;
	}
	for (int i = 0; i < started; i++)
		pthread_join(th[i].tid, NULL);
	cs_free(th);
	return workers;
}
