/*
 * progress: a one-line progress bar on standard error, "label [====   ]
 * 42%  0:03 elapsed  0:04 left", redrawn in place at most a few times a
 * second.  Only the thread that owns it draws; workers report through an
 * atomic counter it polls.
 */
#ifndef CSCENE_PROGRESS_H
#define CSCENE_PROGRESS_H

#include "cscene.h"

#include <stdio.h>

struct progress {
	FILE *out;		/* NULL: disabled */
	const char *label;
	uint64_t total;
	double start_seconds, last_draw_seconds;
	int last_percent;
};

/* Starts a bar for total units on out (NULL disables every call). */
void progress_start(struct progress *p, FILE *out, const char *label,
		    uint64_t total);
/* Redraws when done has moved and enough time has passed. */
void progress_update(struct progress *p, uint64_t done);
/* Draws the final state and ends the line. */
void progress_finish(struct progress *p, uint64_t done);

#endif
