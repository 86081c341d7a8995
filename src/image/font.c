/*
 * font.c: FreeType's outlines as bezier_spline points (font.h).  Glyphs
 * load unscaled, in font units, and are divided by the units per em.
 */
#include "cscene.h"

#include <stdio.h>
#include <string.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include "base/alloc.h"
#include "image/font.h"

/* The outline being built, and the pen of the glyph being walked. */
struct walk {
	struct font_outline *out;
	size_t cap;
	struct vec2 origin;	/* the glyph's place on the baseline */
	double scale;		/* 1 / units per em */
	struct vec2 pen, start;
	bool open;		/* a contour has pieces */
};

static struct vec2 at(const struct walk *w, const FT_Vector *p)
{
	return (struct vec2){ w->origin.x + (double)p->x * w->scale,
			      w->origin.y + (double)p->y * w->scale };
}

static void push(struct walk *w, struct vec2 p)
{
	struct font_outline *o = w->out;
	if (o->npoints == w->cap) {
		w->cap = w->cap ? 2 * w->cap : 256;
		o->points = cs_realloc(o->points, w->cap * sizeof *o->points);
	}
	o->points[o->npoints++] = p;
}

static bool same(struct vec2 a, struct vec2 b)
{
	return a.x == b.x && a.y == b.y;
}

/* One cubic piece from the pen; pieces of no length are left out. */
static void piece(struct walk *w, struct vec2 c1, struct vec2 c2,
		  struct vec2 end)
{
	if (same(w->pen, c1) && same(c1, c2) && same(c2, end))
		return;
	push(w, w->pen);
	push(w, c1);
	push(w, c2);
	push(w, end);
	w->pen = end;
	w->open = true;
}

/* Closes the contour being walked back to its start. */
static void close_contour(struct walk *w)
{
	if (!same(w->pen, w->start)) {
		struct vec2 a = w->pen, b = w->start;
		piece(w, (struct vec2){ a.x + (b.x - a.x) / 3, a.y + (b.y - a.y) / 3 },
		      (struct vec2){ a.x + 2 * (b.x - a.x) / 3,
				     a.y + 2 * (b.y - a.y) / 3 }, b);
	}
	w->open = false;
}

static int move_to(const FT_Vector *to, void *user)
{
	struct walk *w = user;
	if (w->open)
		close_contour(w);
	w->pen = w->start = at(w, to);
	return 0;
}

static int line_to(const FT_Vector *to, void *user)
{
	struct walk *w = user;
	struct vec2 a = w->pen, b = at(w, to);
	piece(w, (struct vec2){ a.x + (b.x - a.x) / 3, a.y + (b.y - a.y) / 3 },
	      (struct vec2){ a.x + 2 * (b.x - a.x) / 3, a.y + 2 * (b.y - a.y) / 3 },
	      b);
	return 0;
}

/* A quadratic piece is the cubic with controls 2/3 of the way to its one. */
static int conic_to(const FT_Vector *control, const FT_Vector *to, void *user)
{
	struct walk *w = user;
	struct vec2 a = w->pen, c = at(w, control), b = at(w, to);
	piece(w, (struct vec2){ a.x + 2 * (c.x - a.x) / 3, a.y + 2 * (c.y - a.y) / 3 },
	      (struct vec2){ b.x + 2 * (c.x - b.x) / 3, b.y + 2 * (c.y - b.y) / 3 },
	      b);
	return 0;
}

static int cubic_to(const FT_Vector *c1, const FT_Vector *c2,
		    const FT_Vector *to, void *user)
{
	struct walk *w = user;
	piece(w, at(w, c1), at(w, c2), at(w, to));
	return 0;
}

static const FT_Outline_Funcs walk_funcs = {
	.move_to = move_to, .line_to = line_to, .conic_to = conic_to,
	.cubic_to = cubic_to,
};

/* Adds the glyph of character code ch at w->origin; its advance in ems. */
static double add_glyph(FT_Face face, unsigned ch, struct walk *w)
{
	FT_UInt index = FT_Get_Char_Index(face, ch);
	if (FT_Load_Glyph(face, index, FT_LOAD_NO_SCALE) != 0)
		return 0;
	if (face->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
		w->open = false;
		FT_Outline_Decompose(&face->glyph->outline, &walk_funcs, w);
		if (w->open)
			close_contour(w);
	}
	return (double)face->glyph->advance.x * w->scale;
}

bool font_outline_text(const char *path, const char *text, struct vec2 offset,
		       struct font_outline *out, char *err, size_t errlen)
{
	FT_Library lib;
	FT_Face face;
	out->points = NULL;
	out->npoints = 0;
	if (FT_Init_FreeType(&lib) != 0) {
		snprintf(err, errlen, "FreeType could not start");
		return false;
	}
	if (FT_New_Face(lib, path, 0, &face) != 0) {
		snprintf(err, errlen, "'%s' is not a font FreeType reads", path);
		FT_Done_FreeType(lib);
		return false;
	}
	struct walk w = { .out = out, .scale = 1.0 / face->units_per_EM };
	FT_UInt prev = 0;
	for (const unsigned char *c = (const unsigned char *)text; *c; c++) {
		FT_UInt index = FT_Get_Char_Index(face, *c);
		FT_Vector kern;
		if (prev && index && FT_HAS_KERNING(face) &&
		    FT_Get_Kerning(face, prev, index, FT_KERNING_UNSCALED,
				   &kern) == 0)
			w.origin.x += (double)kern.x * w.scale;
		double advance = add_glyph(face, *c, &w);
		w.origin.x += advance + offset.x;
		w.origin.y += offset.y;
		prev = index;
	}
	FT_Done_Face(face);
	FT_Done_FreeType(lib);
	return true;
}

void font_outline_free(struct font_outline *o)
{
	cs_free(o->points);
	o->points = NULL;
	o->npoints = 0;
}
