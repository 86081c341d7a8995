/*
 * animation: POV-Ray's frames (+KFI +KFF +SF +EF +KC) and what each sets:
 * the clock and the identifiers frame_number, initial_clock... of the
 * language, and the numbered output names (anim1.png, pool01.png).
 */
#ifndef CSCENE_ANIMATION_H
#define CSCENE_ANIMATION_H

#include "cscene.h"

#include "cli/options.h"
#include "lang/eval.h"

/* Whether the settings make sense (final frame not before the initial,
 * the subset inside them); reports what does not. */
bool anim_check(const struct cli_animation *a);

/* More than one frame: POV-Ray renders a still when the initial and the
 * final frame are one. */
bool anim_is_animation(const struct cli_animation *a);

/* The frames to render, first to last: the subset of the range. */
long anim_first_frame(const struct cli_animation *a);
long anim_last_frame(const struct cli_animation *a);

/* Sets e's clock and animation identifiers for frame (ignored for a
 * still, whose identifiers are all 0 as in POV-Ray). */
void anim_set_frame(const struct cli_animation *a, long frame,
		    struct eval_options *e);

/* name with the frame's number before its extension, zero-padded to the
 * digits of the final frame: anim.png -> anim2.png, pool.png ->
 * pool02.png.  Returns a malloc'd string (cs_free it). */
char *anim_frame_name(const struct cli_animation *a, const char *name,
		      long frame);

#endif
