/*
 * progress: draws the progress bar.  The estimate of the time left assumes
 * the remaining units take as long as the finished ones did on average.
 */
#include "cscene.h"

#include <stdio.h>
#include <string.h>
#include "base/clock.h"
#include "render/progress.h"

#define BAR_WIDTH 30
/* Redraw at most this often (seconds) unless the percentage changed */
#define REDRAW_SECONDS 0.25

void progress_start(struct progress *p, FILE *out, const char *label,
		    uint64_t total)
{
	memset(p, 0, sizeof *p);
	p->out = out;
	p->label = label;
	p->total = total > 0 ? total : 1;
	p->start_seconds = clock_now();
	p->last_percent = -1;
}

/* "m:ss", or "h:mm:ss" from an hour on. */
static void format_duration(char *buf, size_t size, double seconds)
{
	long s = seconds > 0 ? (long)(seconds + 0.5) : 0;
	if (s >= 3600)
		snprintf(buf, size, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
	else
		snprintf(buf, size, "%ld:%02ld", s / 60, s % 60);
}

static void draw(struct progress *p, uint64_t done, double now)
{
	double fraction = done >= p->total ? 1.0 : (double)done / (double)p->total;
	int percent = (int)(fraction * 100);
	int filled = (int)(fraction * BAR_WIDTH);
	char bar[BAR_WIDTH + 1];
	for (int i = 0; i < BAR_WIDTH; i++)
		bar[i] = i < filled ? '=' : i == filled ? '>' : ' ';
	bar[BAR_WIDTH] = '\0';
	double elapsed = now - p->start_seconds;
	char el[32], left[32] = "?";
	format_duration(el, sizeof el, elapsed);
	if (done > 0)
		format_duration(left, sizeof left,
				elapsed * (1 - fraction) / fraction);
	fprintf(p->out, "\r%s [%s] %3d%%  %s elapsed  %s left ", p->label, bar,
		percent, el, left);
	fflush(p->out);
	p->last_percent = percent;
	p->last_draw_seconds = now;
}

void progress_update(struct progress *p, uint64_t done)
{
	if (!p->out)
		return;
	double now = clock_now();
	int percent = (int)((double)done * 100 / (double)p->total);
	if (percent != p->last_percent || now - p->last_draw_seconds >= REDRAW_SECONDS)
		draw(p, done, now);
}

void progress_finish(struct progress *p, uint64_t done)
{
	if (!p->out)
		return;
	draw(p, done, clock_now());
	fputc('\n', p->out);
	fflush(p->out);
}
