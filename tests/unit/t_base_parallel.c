/*
 * t_base_parallel.c: parallel_for runs every job exactly once, on worker
 * numbers in range that never run two jobs at once; per-job results
 * reduced in job order are the same bits for 1, 2, 3 and 8 threads, with
 * the caller working or watching; a stop drops the jobs not started.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "base/parallel.h"

#define NJOBS 5000
#define MAX_WORKERS 8

struct ctx {
	atomic_int runs[NJOBS];
	double result[NJOBS];
	atomic_int busy[MAX_WORKERS];
	atomic_bool bad_worker;
	int threads;
	atomic_int watched;
};

/* A float sum whose value depends on the order of its terms. */
static double job_value(size_t job)
{
	double s = 0;
	for (size_t k = 1; k <= 50 + job % 97; k++)
		s += sin((double)(job * k)) / (double)k;
	return s;
}

static void job(void *arg, size_t j, int worker)
{
	struct ctx *c = arg;
	if (worker < 0 || worker >= c->threads ||
	    atomic_fetch_add(&c->busy[worker], 1) != 0)
		atomic_store(&c->bad_worker, true);
	atomic_fetch_add(&c->runs[j], 1);
	c->result[j] = job_value(j);
	if (worker >= 0 && worker < c->threads)
		atomic_fetch_sub(&c->busy[worker], 1);
}

static void watch(void *arg)
{
	struct ctx *c = arg;
	atomic_fetch_add(&c->watched, 1);
}

static double run(struct ctx *c, int threads, bool watching)
{
	memset(c, 0, sizeof *c);
	c->threads = threads;
	struct parallel p = { .threads = threads, .stack_bytes = 1 << 20,
			      .watch = watching ? watch : NULL };
	int workers = parallel_for(&p, NJOBS, job, c);
	assert_true(workers >= 1 && workers <= threads);
	assert_false(atomic_load(&c->bad_worker));
	assert_int_equal(atomic_load(&c->watched), watching);
	double sum = 0;
	for (size_t j = 0; j < NJOBS; j++) {
		assert_int_equal(atomic_load(&c->runs[j]), 1);
		sum += c->result[j];
	}
	return sum;
}

static struct ctx shared;

static void t_each_job_once_same_reduction(void **state)
{
	(void)state;
	double one = run(&shared, 1, false);
	const int counts[] = { 1, 2, 3, MAX_WORKERS };
	for (size_t i = 0; i < sizeof counts / sizeof counts[0]; i++) {
		for (int w = 0; w < 2; w++) {
			double sum = run(&shared, counts[i], w);
			assert_memory_equal(&sum, &one, sizeof sum);
		}
	}
}

static void t_no_jobs(void **state)
{
	(void)state;
	memset(&shared, 0, sizeof shared);
	shared.threads = 4;
	struct parallel p = { .threads = 4 };
	assert_int_equal(parallel_for(&p, 0, job, &shared), 4);
	p.threads = 0;
	assert_int_equal(parallel_for(&p, 0, job, &shared), 1);
}

static atomic_int stop_after;

static bool stop_now(void)
{
	return atomic_fetch_sub(&stop_after, 1) <= 0;
}

static void t_stop_drops_the_rest(void **state)
{
	(void)state;
	for (int threads = 1; threads <= 4; threads += 3) {
		memset(&shared, 0, sizeof shared);
		shared.threads = threads;
		atomic_store(&stop_after, 100);
		struct parallel p = { .threads = threads, .stop = stop_now };
		parallel_for(&p, NJOBS, job, &shared);
		int ran = 0;
		for (size_t j = 0; j < NJOBS; j++) {
			int r = atomic_load(&shared.runs[j]);
			assert_true(r == 0 || r == 1);
			ran += r;
		}
		/* each poll that says go is followed by one job */
		assert_int_equal(ran, 100);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_each_job_once_same_reduction),
		cmocka_unit_test(t_no_jobs),
		cmocka_unit_test(t_stop_drops_the_rest),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
