/*
 * codec: what film.c shares with the format files, and nothing more.  The
 * codecs encode a film into an afile (base/afile.h: the temporary an image
 * is written to before it is renamed over its target), or decode a file
 * into a film.  A codec that fails leaves a short reason in why (no "cscene:"
 * prefix, no path): film.c reports "cannot write 'PATH': why" itself.
 */
#ifndef CSCENE_IMAGE_CODEC_H
#define CSCENE_IMAGE_CODEC_H

#include "cscene.h"

#include "base/afile.h"
#include "image/film.h"

#define IMAGE_WHY_MAX AFILE_WHY_MAX

/* png_bits is 8 or 16. */
bool image_png_write(struct afile *af, const struct film *f, int png_bits,
		     char why[IMAGE_WHY_MAX]);
/* On success f is initialised and owned by the caller. */
bool image_png_read(const char *path, struct film *f, char why[IMAGE_WHY_MAX]);

/* Writes the beauty and every layer of f. */
bool image_exr_write(struct afile *af, const struct film *f,
		     const struct image_write_options *o,
		     char why[IMAGE_WHY_MAX]);
/* Reads the beauty (layer NULL) or the layer of that name (film.h's
 * image_read_layer) into f's RGBA. */
bool image_exr_read(const char *path, const char *layer, struct film *f,
		    char why[IMAGE_WHY_MAX]);

#endif
