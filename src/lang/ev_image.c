/*
 * ev_image.c: the image blocks of textures, POV-Ray 3.7's
 *     image_map | bump_map | image_pattern {
 *         [png | exr | jpeg | gif | tga | ppm | pgm] "FILE"
 *         [map_type 0 | 1 | 2 | 5] [interpolate 0 | 2 | 4] [once]
 *         [filter all F | filter N, F] [transmit all F | transmit N, F]
 *         [gamma G | gamma srgb] [premultiplied BOOL]
 *         [use_index | use_color | use_alpha] [bump_size F] }
 * read into a struct sc_image: the file (image/picture.h) found as an
 * include file is, under the scene's read rules, its colours decoded as
 * POV-Ray 3.7 does (the gamma written, else the file's: PNG's sRGB or
 * gAMA chunk, OpenEXR, PPM and PGM linear, any other sRGB), its raw samples kept for
 * bump_map and image_pattern.  A file that cannot be read is an error at
 * its name.
 */
#include "cscene.h"

#include <errno.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

#include "image/film.h"
#include "image/picture.h"
#include "lang/ev.h"
#include "lang/ev_image.h"

/* The formats POV-Ray names that cscene does not read. */
static bool is_other_format(enum kw k)
{
	return k == KW_SYS || k == KW_BMP || k == KW_TIFF || k == KW_IFF ||
	       k == KW_HDR;
}

char *ev_find_beside(struct ev *E, const char *name, struct cs_span at)
{
	const char *from = at.src ? at.src->path : NULL;
	const char *slash = from ? strrchr(from, '/') : NULL;
	if (slash && name[0] != '/' && access(name, F_OK) != 0) {
		size_t dir = (size_t)(slash - from) + 1;
		char *p = cs_malloc(dir + strlen(name) + 1);
		memcpy(p, from, dir);
		strcpy(p + dir, name);
		if (access(p, F_OK) == 0)
			return p;
		cs_free(p);
	}
	return eval_find_file(E->opt, name);
}

const char *ev_image_path(struct ev *E, const struct item *it,
			  const char *what, const char *name)
{
	char *path = ev_find_beside(E, name, it->span);
	if (!path)
		ev_error_item(E, it, "%s: cannot find the image '%s'", what, name);
	if (!ev_may_read(E, path)) {
		cs_free(path);
		ev_error_item(E, it, "%s: cannot read the image '%s': it is "
			      "outside the scene's directory, the current one "
			      "and the include path (see --allow-read)", what,
			      name);
	}
	const char *kept = arena_strdup(E->perm, path);
	cs_free(path);
	return kept;
}

/* [FORMAT] "FILE": the picture read into *p; the item of the name in
 * *name_it. */
void ev_image_file(struct cursor *c, struct picture *p, const char **name,
		   const char **format)
{
	struct ev *E = c->E;
	const struct item *it = cur_peek(c);
	enum picture_format f = PIC_UNKNOWN;
	*format = NULL;
	if (it && it->kind == IT_BLOCK && it->kw == KW_FUNCTION)
		ev_unsupported(E, it->span, it->frame, "an image made by a "
			       "function");
	if (it && it->kind == IT_KEYWORD) {
		if (is_other_format(it->kw))
			ev_unsupported(E, it->span, it->frame,
				       "this image format");
		f = picture_format_named(kw_name(it->kw));
		if (f == PIC_UNKNOWN)
			cur_unexpected(c, it);
		*format = kw_name(it->kw);
		c->i++;
	}
	/* kept in perm: the string may live in the parse arena */
	*name = arena_strdup(E->perm, cur_string(c, "the image file's name "
						 "expected"));
	const struct item *at = &c->l->v[c->i - 1];
	if (f == PIC_UNKNOWN) {
		f = picture_format_of_path(*name);
		if (f == PIC_UNKNOWN)
			ev_error_item(E, at, "%s: cannot tell the format of '%s' "
				      "from its name; write png, exr, jpeg, gif, "
				      "tga, ppm or pgm before it", c->what, *name);
	}
	const char *path = ev_image_path(E, at, c->what, *name);
	char why[PICTURE_WHY_MAX];
	if (!picture_read(path, f, p, why))
		ev_error_item(E, at, "%s: cannot read the image '%s': %s",
			      c->what, *name, why);
	if (!*format) {
		static const char *const names[] = { "png", "exr", "jpeg", "gif",
						     "tga", "ppm", "pgm" };
		*format = names[f];
	}
}

enum decoding { DECODE_NONE, DECODE_SRGB, DECODE_POWER };

/* The colours an image_map shows: each sample decoded by the gamma (the
 * one written, else the file's), alpha kept, premultiplied colours
 * divided by their alpha. */
static float *decode_colours(struct ev *E, const struct picture *p,
			     const struct sc_image *im)
{
	enum decoding how = DECODE_SRGB;
	cs_real gamma = im->gamma;
	if (gamma > 0)
		how = DECODE_POWER;
	else if (gamma == 0 && p->gamma_kind == PIC_GAMMA_LINEAR)
		how = DECODE_NONE;
	else if (gamma == 0 && p->gamma_kind == PIC_GAMMA_VALUE)
		how = DECODE_POWER, gamma = p->gamma;
	size_t n = (size_t)p->width * (size_t)p->height;
	float *out = ARENA_ARRAY(E->perm, float, 4 * n);
	for (size_t i = 0; i < n; i++) {
		const float *s = p->rgba + 4 * i;
		float a = s[3];
		for (int c = 0; c < 3; c++) {
			float v = s[c];
			if (im->premultiplied && a > 0)
				v /= a;
			if (how == DECODE_SRGB)
				v = (float)image_srgb_decode((double)v);
			else if (how == DECODE_POWER)
				v = v > 0 ? (float)pow((double)v, gamma) : 0.0f;
			out[4 * i + c] = v;
		}
		out[4 * i + 3] = a;
	}
	return out;
}

/* filter | transmit: all F, or N, F (a palette index). */
static void filter_or_transmit(struct cursor *c, const struct item *it,
			       struct sc_image *im)
{
	bool filter = it->kw == KW_FILTER;
	const struct item *nx = cur_peek(c);
	if (nx && nx->kind == IT_KEYWORD && nx->kw == KW_ALL) {
		c->i++;
		cs_real v = cur_float(c, "a float expected after 'all'");
		if (filter)
			im->filter_all = v, im->has_filter_all = true;
		else
			im->transmit_all = v, im->has_transmit_all = true;
		return;
	}
	int k = cur_int(c, "'all' or a palette index expected");
	cs_real v = cur_float(c, "a float expected after the index");
	if (!im->index)
		ev_error_item(c->E, it, "%s: '%s N, F' needs a palette image; "
			      "write '%s all F'", c->what, kw_name(it->kw),
			      kw_name(it->kw));
	if (k < 0 || k >= im->npalette)
		ev_error_item(c->E, it, "%s: the palette has no index %d",
			      c->what, k);
	(filter ? im->filter : im->transmit)[k] = (float)v;
}

static void gamma_item(struct cursor *c, struct sc_image *im)
{
	const struct item *nx = cur_peek(c);
	if (nx && nx->kind == IT_KEYWORD && nx->kw == KW_SRGB) {
		c->i++;
		im->gamma = -1;
		return;
	}
	const struct item *at = nx;
	im->gamma = cur_float(c, "a gamma or srgb expected");
	if (!(im->gamma > 0))
		ev_error_item(c->E, at, "%s: the gamma must be positive",
			      c->what);
}

static void modifier(struct cursor *c, const struct item *it,
		     struct sc_image *im, cs_real *bump_size)
{
	if (it->kind != IT_KEYWORD)
		cur_unexpected(c, it);
	int n;
	switch (it->kw) {
	case KW_MAP_TYPE:
		n = cur_int(c, "map_type: 0, 1, 2 or 5 expected");
		if (n == 7)
			ev_unsupported(c->E, it->span, it->frame,
				       "map_type 7 (angular)");
		if (n != 0 && n != 1 && n != 2 && n != 5)
			ev_error_item(c->E, it, "%s: map_type 0, 1, 2 or 5 "
				      "expected, not %d", c->what, n);
		im->map_type = n;
		break;
	case KW_INTERPOLATE:
		n = cur_int(c, "interpolate: 0, 2 or 4 expected");
		if (n != 0 && n != 1 && n != 2 && n != 3 && n != 4)
			ev_error_item(c->E, it, "%s: interpolate 0, 2 or 4 "
				      "expected, not %d", c->what, n);
		im->interpolate = n == 2 || n == 4 ? n : n == 3 ? 2 : 0;
		break;
	case KW_ONCE:		im->once = true; break;
	case KW_FILTER:
	case KW_TRANSMIT:	filter_or_transmit(c, it, im); break;
	case KW_GAMMA:		gamma_item(c, im); break;
	case KW_PREMULTIPLIED:	im->premultiplied = cur_opt_bool(c); break;
	case KW_USE_INDEX:	im->use = IMG_USE_INDEX; break;
	case KW_USE_COLOR:
	case KW_USE_COLOUR:	im->use = IMG_USE_COLOUR; break;
	case KW_USE_ALPHA:	im->use = IMG_USE_ALPHA; break;
	case KW_BUMP_SIZE:
		if (!bump_size)
			cur_unexpected(c, it);
		*bump_size = cur_float(c, "bump_size: a float expected");
		break;
	default:
		cur_unexpected(c, it);
	}
}

/* The palette's filter and transmit as the file gives them. */
static void palette_ft(struct ev *E, const struct picture *p,
		       struct sc_image *im)
{
	im->filter = ARENA_ARRAY(E->perm, float, 256);
	im->transmit = ARENA_ARRAY(E->perm, float, 256);
	for (int i = 0; i < 256; i++) {
		im->filter[i] = 0;
		im->transmit[i] = p->alpha ? 1 - p->palette[i][3] : 0;
	}
	size_t n = (size_t)p->width * (size_t)p->height;
	uint8_t *index = ARENA_ARRAY(E->perm, uint8_t, n);
	memcpy(index, p->index, n);
	im->index = index;
	im->npalette = p->npalette;
}

const struct sc_image *ev_image(struct ev *E, const struct item *blk,
				const char *what, cs_real *bump_size)
{
	struct cursor c;
	cur_init(&c, E, blk, what);
	struct sc_image *im = ARENA_NEW(E->perm, struct sc_image);
	memset(im, 0, sizeof *im);
	struct picture p;
	ev_image_file(&c, &p, &im->name, &im->format);
	im->width = p.width;
	im->height = p.height;
	im->alpha = p.alpha;
	/* POV-Ray 3.7: OpenEXR's colours are premultiplied, the others not */
	im->premultiplied = strcmp(im->format, "exr") == 0;
	if (p.index)
		palette_ft(E, &p, im);
	for (const struct item *it; (it = cur_next(&c));)
		modifier(&c, it, im, bump_size);
	size_t n = (size_t)p.width * (size_t)p.height;
	float *raw = ARENA_ARRAY(E->perm, float, 4 * n);
	memcpy(raw, p.rgba, 4 * n * sizeof *raw);
	im->raw = raw;
	im->colour = decode_colours(E, &p, im);
	picture_free(&p);
	return im;
}
