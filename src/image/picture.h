/*
 * picture: images read as a scene's input (image_map, bump_map,
 * image_pattern, height_field), in the formats POV-Ray 3.7 reads on Unix:
 * PNG (libpng), OpenEXR (OpenEXRCore), JPEG (libjpeg), GIF (giflib), and
 * TGA, PPM and PGM read here (the formats are a header and raw samples).
 * A picture keeps the samples as the file stores them, scaled to [0, 1]
 * and not gamma-decoded, with what the file says about its gamma: POV-Ray
 * decodes colours for an image_map but takes the stored numbers for
 * heights, so the decision is the user's (render/pattern_image.c,
 * geom/height_field.c).  A palette image keeps its indices too, which
 * filter N and a height field's heights read.
 */
#ifndef CSCENE_PICTURE_H
#define CSCENE_PICTURE_H

#include "cscene.h"

#include <stddef.h>
#include <stdint.h>

#include "image/film.h"

/* Room for a reader's reason. */
#define PICTURE_WHY_MAX 256

enum picture_format {
	PIC_PNG, PIC_EXR, PIC_JPEG, PIC_GIF, PIC_TGA, PIC_PPM, PIC_PGM,
	PIC_UNKNOWN
};

/* How a file states its gamma (POV-Ray 3.7's image gamma rules). */
enum picture_gamma {
	PIC_GAMMA_UNSAID,	/* nothing in the file: the reader decides */
	PIC_GAMMA_SRGB,		/* PNG sRGB chunk */
	PIC_GAMMA_VALUE,	/* PNG gAMA: decoding gamma in gamma */
	PIC_GAMMA_LINEAR,	/* EXR: linear light */
};

struct picture {
	int width, height;
	/* width * height RGBA samples in [0, 1] as stored (EXR: linear and
	 * not clamped), row 0 at the top; gray fills R, G and B; no alpha
	 * in the file: alpha 1 */
	float *rgba;
	bool gray;		/* one colour channel in the file */
	bool alpha;		/* an alpha channel (or a transparent index) */
	int bits;		/* bits per stored sample: 8, 16 (EXR: 32) */
	enum picture_gamma gamma_kind;
	double gamma;		/* PIC_GAMMA_VALUE: the display gamma, 1/gAMA */
	/* palette images (GIF, palette PNG, colour-mapped TGA): each
	 * pixel's index and the palette's colours (RGBA, as rgba) */
	uint8_t *index;
	int npalette;
	float (*palette)[4];
};

/* The format a POV-Ray keyword names (png, exr, jpeg, gif, tga, ppm,
 * pgm); PIC_UNKNOWN for others (sys, bmp, tiff, iff, hdr). */
enum picture_format picture_format_named(const char *keyword);
/* The format of a file name's extension; PIC_UNKNOWN when it is none. */
enum picture_format picture_format_of_path(const char *path);

/* Reads path as format into p (zeroed first).  False with a short reason
 * in why (no path, no prefix) when the file cannot be read, is not such
 * a file, or is cut short; nothing is allocated then. */
bool picture_read(const char *path, enum picture_format format,
		  struct picture *p, char why[PICTURE_WHY_MAX]);
void picture_free(struct picture *p);

/* Allocates p's arrays for a width x height image (alpha 1); false when
 * the size is out of FILM_MAX_SIDE and FILM_MAX_PIXELS.  For the readers. */
bool picture_alloc(struct picture *p, int width, int height);
/* Adds a palette of n colours and per-pixel indices.  For the readers. */
void picture_alloc_palette(struct picture *p, int n);

/* The whole file at path in *data (cs_free it), for the readers of
 * small formats; false with a reason in why. */
bool picture_slurp(const char *path, unsigned char **data, size_t *n,
		   char *why);

/* The readers, one a file (picture.c dispatches); why has
 * PICTURE_WHY_MAX bytes. */
bool picture_read_png(const char *path, struct picture *p, char *why);
bool picture_read_jpeg(const char *path, struct picture *p, char *why);
bool picture_read_gif(const char *path, struct picture *p, char *why);
bool picture_read_tga(const char *path, struct picture *p, char *why);
bool picture_read_pnm(const char *path, struct picture *p, char *why);

#endif
