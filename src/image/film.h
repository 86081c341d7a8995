/*
 * film: a width x height image of linear RGBA floats, and the writers that
 * turn it into files.  PNG (libpng) is sRGB-encoded, 8 or 16 bits, with an
 * sRGB chunk, its colours mapped into the sRGB gamut; OpenEXR (the
 * OpenEXRCore C API) is linear half or float, ZIP compressed, channels R G
 * B A and those of the film's layers, in BT.2020 (or BT.709) primaries
 * named by its chromaticities attribute.  Alpha is straight (not premultiplied) and
 * never sRGB-encoded.  Files are written to a temporary file in the target
 * directory, synced and renamed into place, so a failed write never leaves
 * a partial file or clobbers an old one.
 */
#ifndef CSCENE_FILM_H
#define CSCENE_FILM_H

#include "cscene.h"

/* Most layers a film holds besides its RGBA. */
#define FILM_MAX_LAYERS 12
#define FILM_LAYER_NAME_MAX 16

/* A layer besides the beauty, written only to OpenEXR: a colour (channels
 * NAME.R NAME.G NAME.B, in the file's primaries as the beauty), a vector
 * (NAME.X NAME.Y NAME.Z, as they are) or a single channel called NAME, as
 * Nuke and Blender name a multi-layer file's channels. */
enum film_layer_kind { FILM_COLOUR, FILM_VECTOR, FILM_SCALAR };

struct film_layer {
	char name[FILM_LAYER_NAME_MAX];
	enum film_layer_kind kind;
	bool full_float;	/* 32-bit even in a half file (Z, ids: exact) */
	float *data;		/* width*height*channels, row 0 at the top */
};

struct film {
	int width, height;
	float *rgba;		/* width*height*4, row 0 at the top */
	int nlayers;
	struct film_layer layer[FILM_MAX_LAYERS];
};

/* Largest film film_init accepts: 65536 on a side, 2^28 pixels (4 GiB). */
#define FILM_MAX_SIDE 65536
#define FILM_MAX_PIXELS ((int64_t)1 << 28)

/* Allocates a film of zeros (alpha 0 too).  Returns false, with nothing
 * reported and nothing allocated, if a side is not in 1..FILM_MAX_SIDE or
 * the film exceeds FILM_MAX_PIXELS. */
bool film_init(struct film *f, int width, int height);
/* Frees the film and its layers. */
void film_fini(struct film *f);
/* Adds a layer of zeros; returns it, or NULL when the film holds
 * FILM_MAX_LAYERS already or the name is empty or too long. */
struct film_layer *film_add_layer(struct film *f, const char *name,
				  enum film_layer_kind kind, bool full_float);
/* 3 for a colour or a vector, 1 for a scalar. */
int film_layer_channels(const struct film_layer *l);
static inline float *film_pixel(struct film *f, int x, int y)
{
	return f->rgba + ((size_t)y * f->width + x) * 4;
}

enum image_format { IMG_PNG, IMG_EXR, IMG_UNKNOWN };

/* The primaries an OpenEXR file's colours are written in, both with D65
 * white and the chromaticities attribute saying which. */
enum image_primaries {
	IMG_REC2020,		/* the default: holds most spectral colours */
	IMG_REC709		/* sRGB's, as the film is */
};

struct image_write_options {
	int png_bits;		/* 8 (default) or 16; any other value means 8 */
	bool exr_half;		/* true (default): half floats; false: float */
	enum image_primaries exr_primaries;	/* default IMG_REC2020 */
};
#define IMAGE_WRITE_DEFAULTS { 8, true, IMG_REC2020 }

/* From the extension of the last path component (case-insensitive). */
enum image_format image_format_from_name(const char *path);

/* Writes f to path atomically; o NULL means IMAGE_WRITE_DEFAULTS.  PNG
 * colours are mapped into the sRGB gamut (image/colourspace.h), encoded and
 * rounded to nearest, and layers are not written; OpenEXR holds every
 * layer.  On failure reports "cscene: error: cannot write 'PATH':
 * reason" via diag and returns false; path is untouched then and no
 * temporary file is left. */
bool image_write(const struct film *f, const char *path,
		 const struct image_write_options *o);

/* Reads a PNG (any bit depth or colour type, sRGB-decoded to linear) or a
 * scanline EXR with half or float R, G, B and optionally A (else alpha 1)
 * into f, for tests and comparisons; EXR colours are converted from the
 * file's chromaticities (BT.709 when it declares none) to the film's
 * linear sRGB.  On success f is initialised and must
 * be film_fini'd; on failure reports "cannot read 'PATH': reason". */
bool image_read(const char *path, struct film *f);
/* Reads layer NAME of an EXR into f's R, G, B (alpha 1): NAME.R/G/B
 * (converted as the beauty is), NAME.X/Y/Z, or the one channel NAME in all
 * three.  Fails, reporting it, when the file has no such channels. */
bool image_read_layer(const char *path, const char *name, struct film *f);

/* The exact sRGB transfer function and its inverse (IEC 61966-2-1). */
double image_srgb_encode(double linear);
double image_srgb_decode(double encoded);

#endif
