/*
 * t_base_clock.c: base/clock's readings never go back, a sleep of 20 ms
 * moves the monotonic clock by about that much and the CPU clock by far
 * less, and busy work moves the CPU clock.
 */
#include "cscene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <time.h>

#include <cmocka.h>

#include "base/clock.h"

static void t_never_goes_back(void **state)
{
	(void)state;
	double t = clock_now(), c = clock_cpu_now();
	for (int i = 0; i < 100000; i++) {
		double t2 = clock_now(), c2 = clock_cpu_now();
		assert_true(t2 >= t && c2 >= c);
		t = t2, c = c2;
	}
}

static void t_sleep_and_work(void **state)
{
	(void)state;
	double t0 = clock_now(), c0 = clock_cpu_now();
	struct timespec pause = { 0, 20000000L };
	nanosleep(&pause, NULL);
	double t1 = clock_now(), c1 = clock_cpu_now();
	assert_true(t1 - t0 >= 0.019 && t1 - t0 < 5);
	assert_true(c1 - c0 < 0.015);
	volatile double x = 0;
	while (clock_cpu_now() - c1 < 0.01)
		x += 1;
	assert_true(x > 0);
	assert_true(clock_now() - t1 >= 0.01 * 0.5);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_never_goes_back),
		cmocka_unit_test(t_sleep_and_work),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
