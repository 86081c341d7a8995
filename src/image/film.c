/*
 * film.c: the film's storage, and the choice of format by file name.
 * Writing goes through an afile so that the target is replaced only by a
 * complete image; the formats themselves live in png.c and exr.c.  This file
 * turns their reasons into the one message the user sees.
 */
#include "cscene.h"

#include <assert.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "base/alloc.h"
#include "base/diag.h"
#include "image/codec.h"
#include "image/film.h"

bool film_init(struct film *f, int width, int height)
{
	memset(f, 0, sizeof *f);
	if (width <= 0 || height <= 0 || width > FILM_MAX_SIDE ||
	    height > FILM_MAX_SIDE ||
	    (int64_t)width * height > FILM_MAX_PIXELS)
		return false;
	f->width = width;
	f->height = height;
	f->rgba = cs_calloc((size_t)width * (size_t)height * 4, sizeof *f->rgba);
	return true;
}

void film_fini(struct film *f)
{
	cs_free(f->rgba);
	for (int i = 0; i < f->nlayers; i++)
		cs_free(f->layer[i].data);
	memset(f, 0, sizeof *f);
}

int film_layer_channels(const struct film_layer *l)
{
	return l->kind == FILM_SCALAR ? 1 : 3;
}

struct film_layer *film_add_layer(struct film *f, const char *name,
				  enum film_layer_kind kind, bool full_float)
{
	assert(f->rgba);
	size_t len = strlen(name);
	if (f->nlayers >= FILM_MAX_LAYERS || len == 0 ||
	    len >= FILM_LAYER_NAME_MAX)
		return NULL;
	struct film_layer *l = &f->layer[f->nlayers++];
	memcpy(l->name, name, len + 1);
	l->kind = kind;
	l->full_float = full_float;
	l->data = cs_calloc((size_t)f->width * (size_t)f->height *
			    (size_t)film_layer_channels(l), sizeof *l->data);
	return l;
}

/* The extension of the last path component, with its dot, or NULL. */
static const char *extension(const char *path)
{
	const char *slash = strrchr(path, '/');
	const char *base = slash ? slash + 1 : path;
	const char *dot = strrchr(base, '.');
	return dot && dot != base ? dot : NULL;
}

enum image_format image_format_from_name(const char *path)
{
	const char *ext = extension(path);
	if (ext && strcasecmp(ext, ".png") == 0)
		return IMG_PNG;
	if (ext && strcasecmp(ext, ".exr") == 0)
		return IMG_EXR;
	return IMG_UNKNOWN;
}

static void explain_unknown(const char *path, char why[IMAGE_WHY_MAX])
{
	const char *ext = extension(path);
	if (ext)
		snprintf(why, IMAGE_WHY_MAX, "unknown image format '%s' "
			 "(supported: .png, .exr)", ext);
	else
		snprintf(why, IMAGE_WHY_MAX, "no file name extension to tell "
			 "the image format (supported: .png, .exr)");
}

/* Encodes f into a temporary beside path and renames it into place. */
static bool write_atomically(const struct film *f, const char *path,
			     enum image_format format,
			     const struct image_write_options *o,
			     char why[IMAGE_WHY_MAX])
{
	struct afile af;
	if (!afile_open(&af, path, why))
		return false;
	bool ok = format == IMG_PNG
		? image_png_write(&af, f, o->png_bits == 16 ? 16 : 8, why)
		: image_exr_write(&af, f, o, why);
	if (!ok) {
		afile_discard(&af);
		return false;
	}
	return afile_commit(&af, why);
}

bool image_write(const struct film *f, const char *path,
		 const struct image_write_options *o)
{
	static const struct image_write_options defaults = IMAGE_WRITE_DEFAULTS;
	assert(f->width > 0 && f->height > 0 && f->rgba);
	enum image_format format = image_format_from_name(path);
	char why[IMAGE_WHY_MAX];
	bool ok = false;
	if (format == IMG_UNKNOWN)
		explain_unknown(path, why);
	else
		ok = write_atomically(f, path, format, o ? o : &defaults, why);
	if (!ok)
		diag_plain(DIAG_ERROR, "cannot write '%s': %s", path, why);
	return ok;
}

bool image_read(const char *path, struct film *f)
{
	enum image_format format = image_format_from_name(path);
	char why[IMAGE_WHY_MAX];
	bool ok = false;
	if (format == IMG_UNKNOWN)
		explain_unknown(path, why);
	else if (format == IMG_PNG)
		ok = image_png_read(path, f, why);
	else
		ok = image_exr_read(path, NULL, f, why);
	if (!ok)
		diag_plain(DIAG_ERROR, "cannot read '%s': %s", path, why);
	return ok;
}

bool image_read_layer(const char *path, const char *name, struct film *f)
{
	char why[IMAGE_WHY_MAX];
	bool ok = image_exr_read(path, name, f, why);
	if (!ok)
		diag_plain(DIAG_ERROR, "cannot read layer '%s' of '%s': %s",
			   name, path, why);
	return ok;
}
