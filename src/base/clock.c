/*
 * clock.c: clock_gettime, in seconds as a double.
 */
#include "cscene.h"

#include <time.h>

#include "base/clock.h"

static double seconds_of(clockid_t clock)
{
	struct timespec ts;
	clock_gettime(clock, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double clock_now(void)
{
	return seconds_of(CLOCK_MONOTONIC);
}

double clock_cpu_now(void)
{
	return seconds_of(CLOCK_PROCESS_CPUTIME_ID);
}
