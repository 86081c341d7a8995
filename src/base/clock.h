/*
 * clock: seconds for timings and progress, from the monotonic clock (which
 * no change of the system time moves) and from the process's CPU clock
 * (all threads: a pass's own cost on a busy machine).  Only differences
 * of two readings mean anything.
 */
#ifndef CSCENE_CLOCK_H
#define CSCENE_CLOCK_H

#include "cscene.h"

double clock_now(void);
double clock_cpu_now(void);

#endif
