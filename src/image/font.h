/*
 * font: the outlines of a string set in a TrueType font, read with
 * FreeType, for POV-Ray's text object.  The glyphs sit on the baseline
 * y = 0 from x = 0, one em high (POV-Ray's scale), each advancing by its
 * advance width, the font's kerning and the text's extra offset.  The
 * outlines come as POV-Ray's bezier_spline points: four per cubic piece
 * (lines and TrueType's quadratic pieces raised to cubics exactly), each
 * closed outline ending on its first point, so that a prism reads them.
 */
#ifndef CSCENE_FONT_H
#define CSCENE_FONT_H

#include "cscene.h"

#include <stddef.h>

#include "base/vec.h"

struct font_outline {
	struct vec2 *points;	/* cs_realloc'd; font_outline_free */
	size_t npoints;
};

/* Sets text (bytes, each a character code) in the font at path, offset
 * added after each glyph's advance.  False with a message in err (of
 * errlen bytes) when the font cannot be read. */
bool font_outline_text(const char *path, const char *text, struct vec2 offset,
		       struct font_outline *out, char *err, size_t errlen);
void font_outline_free(struct font_outline *o);

#endif
