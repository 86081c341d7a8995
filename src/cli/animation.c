/*
 * animation.c: POV-Ray 3.7's frame arithmetic, checked against povray
 * itself.  A cyclic animation (+KC) counts one frame more than it renders,
 * so that the frame after the last would be the first again: its
 * final_frame identifier, the clock's divisor and the digits of the names
 * all come from final_frame + 1.
 */
#include "cscene.h"

#include <stdio.h>
#include <string.h>

#include "base/alloc.h"
#include "base/diag.h"
#include "cli/animation.h"

bool anim_is_animation(const struct cli_animation *a)
{
	return a->final_frame != a->initial_frame;
}

bool anim_check(const struct cli_animation *a)
{
	if (a->final_frame < a->initial_frame) {
		diag_plain(DIAG_ERROR, "the final frame %ld (+KFF, Final_Frame) "
			   "is before the initial frame %ld (+KFI, Initial_Frame)",
			   a->final_frame, a->initial_frame);
		return false;
	}
	long first = anim_first_frame(a), last = anim_last_frame(a);
	if (first < a->initial_frame || last > a->final_frame || first > last) {
		diag_plain(DIAG_ERROR, "the subset of frames %ld to %ld (+SF +EF, "
			   "Subset_Start_Frame Subset_End_Frame) is not inside the "
			   "frames %ld to %ld", first, last, a->initial_frame,
			   a->final_frame);
		return false;
	}
	return true;
}

long anim_first_frame(const struct cli_animation *a)
{
	return a->has_subset_start ? a->subset_start : a->initial_frame;
}

long anim_last_frame(const struct cli_animation *a)
{
	return a->has_subset_end ? a->subset_end : a->final_frame;
}

/* The final frame as POV-Ray counts it (the file's head comment). */
static long counted_final_frame(const struct cli_animation *a)
{
	return a->final_frame + (a->cyclic ? 1 : 0);
}

void anim_set_frame(const struct cli_animation *a, long frame,
		    struct eval_options *e)
{
	e->clock_on = a->clock_given;
	e->frame_number = e->initial_frame = e->final_frame = 0;
	e->initial_clock = e->final_clock = e->clock_delta = 0;
	if (!anim_is_animation(a))
		return;	/* e->clock is --clock's (+K's) */
	long final = counted_final_frame(a);
	e->clock_on = true;
	e->frame_number = frame;
	e->initial_frame = a->initial_frame;
	e->final_frame = final;
	e->initial_clock = a->initial_clock;
	e->final_clock = a->final_clock;
	e->clock_delta = (a->final_clock - a->initial_clock) /
			 (cs_real)(final - a->initial_frame);
	e->clock = a->initial_clock + (cs_real)(frame - a->initial_frame) *
		   e->clock_delta;
}

char *anim_frame_name(const struct cli_animation *a, const char *name,
		      long frame)
{
	const char *slash = strrchr(name, '/');
	const char *dot = strrchr(name, '.');
	size_t stem = dot && (!slash || dot > slash + 1) ? (size_t)(dot - name)
							 : strlen(name);
	int digits = snprintf(NULL, 0, "%ld", counted_final_frame(a));
	size_t n = strlen(name) + (size_t)digits + 24;
	char *out = cs_malloc(n);
	snprintf(out, n, "%.*s%0*ld%s", (int)stem, name, digits, frame,
		 name + stem);
	return out;
}
