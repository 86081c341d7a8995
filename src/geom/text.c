/*
 * text.c: POV-Ray's text { ttf "FONT" "STRING" THICKNESS, OFFSET }.  The
 * string's glyph outlines (image/font.c, read with FreeType) are one
 * bezier-spline prism: the prism's even-odd fill keeps the holes of 'o'
 * and 'A', and its exact curved walls keep a glass letter's caustic free
 * of facets.  The prism, made in the x-z plane between heights 0 and
 * THICKNESS, is turned by the frame (x, y, z) -> (x, z, y) so that the
 * letters stand in the x-y plane, one unit high from the baseline, and
 * extrude towards +z, as in POV-Ray.  So a text object is a prism from
 * here on: its dump, export, bounds and geometry are the prism's.
 */
#include "cscene.h"

#include <string.h>

#include "geom/geom.h"
#include "image/font.h"

static void text_read(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	if (r->word(r, "internal"))
		r->error_at(r, at, "text: POV-Ray's internal fonts are not "
			    "supported; name a ttf file");
	if (!r->word(r, "ttf"))
		r->error_at(r, at, "text: 'ttf' and a font file expected");
	const char *name = r->string(r, "the font file's name expected");
	/* POV-Ray adds .ttf to a name without an extension */
	const char *base = strrchr(name, '/');
	if (!strchr(base ? base : name, '.')) {
		char *ttf = r->alloc(r, strlen(name) + 5);
		strcpy(ttf, name);
		strcat(ttf, ".ttf");
		name = ttf;
	}
	const char *path = r->file(r, name, "font file");
	const char *text = r->string(r, "the string expected after the font");
	cs_real thickness = r->real(r, "the thickness expected");
	struct vec3 offset = r->vector(r, "the offset expected after the "
				       "thickness");
	struct font_outline f;
	char err[256];
	if (!font_outline_text(path, text, (struct vec2){ offset.x, offset.y },
			       &f, err, sizeof err))
		r->error_at(r, at, "text: %s", err);
	struct vec2 *p = r->alloc(r, (f.npoints + 1) * sizeof *p);
	if (f.npoints)
		memcpy(p, f.points, f.npoints * sizeof *p);
	size_t n = f.npoints;
	font_outline_free(&f);
	o->kind = OBJ_PRISM;
	o->u.prism.spline = SPLINE_BEZIER;
	o->u.prism.conic_sweep = false;
	o->u.prism.open = false;
	o->u.prism.h1 = thickness < 0 ? thickness : 0;
	o->u.prism.h2 = thickness < 0 ? 0 : thickness;
	o->u.prism.points = p;
	o->u.prism.npoints = n;
	/* POV-Ray's matrix: x stays, the prism's heights (y) become z and
	 * its outline's second coordinate (z) becomes y */
	static const cs_real swap[12] = { 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0 };
	struct xform frame;
	xf_from_pov_matrix(swap, &frame);
	o->xf = xf_then(frame, o->xf);
	o->has_xf = true;
}

/* Only the block's keyword and its reading are text's: the object it
 * reads is a prism (sc_kind_of gives the prism's row). */
const struct sc_kind text_kind = {
	.name = "text",
	.kind = OBJ_PRISM,
	.read = text_read,
};
