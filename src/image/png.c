/*
 * png.c: PNG through libpng, the only file that includes png.h.  Writing
 * maps the film's linear values into the sRGB gamut (colourspace.h),
 * encodes them with the exact sRGB curve to 8 or 16 bits RGBA and marks the file with an sRGB chunk (and the matching gAMA and
 * cHRM for older readers).  Reading accepts whatever libpng can expand to
 * RGB(A) and decodes it back to linear, assuming sRGB; reading a picture
 * (image/picture.h, a scene's image) keeps the samples as stored, the
 * palette and indices of a palette image, and the file's sRGB or gAMA
 * chunk.  libpng reports errors by longjmp, so each setjmp sits in a
 * function of its own that touches no local after the jump.
 */
#include "cscene.h"

#include <errno.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <string.h>

#include "base/alloc.h"
#include "image/codec.h"
#include "image/colourspace.h"
#include "image/film.h"
#include "image/picture.h"

/* What the callbacks need: where to write and where to put a reason. */
struct codec_io {
	struct afile *af;
	uint64_t offset;
	char *why;
	unsigned char *pixels;	/* reading: the decoded rows, owned here */
	png_bytep *rows;
};

static void on_error(png_structp png, png_const_charp msg)
{
	struct codec_io *io = png_get_error_ptr(png);
	snprintf(io->why, IMAGE_WHY_MAX, "%s", msg);
	png_longjmp(png, 1);
}

/* Warnings (an odd chunk in a file being read) do not stop anything. */
static void on_warning(png_structp png, png_const_charp msg)
{
	(void)png;
	(void)msg;
}

static png_voidp on_malloc(png_structp png, png_alloc_size_t size)
{
	(void)png;
	return cs_malloc(size);
}

static void on_free(png_structp png, png_voidp p)
{
	(void)png;
	cs_free(p);
}

static void on_write(png_structp png, png_bytep data, size_t n)
{
	struct codec_io *io = png_get_io_ptr(png);
	if (!afile_write_at(io->af, data, n, io->offset))
		png_error(png, strerror(errno));
	io->offset += n;
}

/* afile_commit syncs the whole file at the end. */
static void on_flush(png_structp png)
{
	(void)png;
}

//////////////////////////// Writing ////////////////////////////

static double clamp01(double v)
{
	return v > 0 ? (v < 1 ? v : 1) : 0;	/* NaN fails v > 0: 0 */
}

/* One row as big-endian samples of png_bits each: colours mapped into the
 * sRGB gamut (colourspace.h) and encoded, alpha clamped. */
static void pack_row(const struct film *f, int y, int png_bits,
		     unsigned char *row)
{
	const float *p = f->rgba + (size_t)y * (size_t)f->width * 4;
	double max = png_bits == 16 ? 65535.0 : 255.0;
	for (size_t x = 0; x < (size_t)f->width; x++) {
		const float *px = p + 4 * x;
		double v[4] = { (double)px[0], (double)px[1], (double)px[2],
				clamp01((double)px[3]) };
		cspace_map_to_srgb(v);
		for (size_t c = 0; c < 4; c++) {
			size_t i = 4 * x + c;
			unsigned q = (unsigned)floor((c < 3 ? image_srgb_encode(v[c])
						      : v[c]) * max + 0.5);
			if (png_bits == 16) {
				row[2 * i] = (unsigned char)(q >> 8);
				row[2 * i + 1] = (unsigned char)(q & 0xff);
			} else {
				row[i] = (unsigned char)q;
			}
		}
	}
}

static void write_all(png_structp png, png_infop info, const struct film *f,
		      int png_bits, unsigned char *row)
{
	png_set_IHDR(png, info, (png_uint_32)f->width, (png_uint_32)f->height,
		     png_bits, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
		     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
	png_write_info(png, info);
	for (int y = 0; y < f->height; y++) {
		pack_row(f, y, png_bits, row);
		png_write_row(png, row);
	}
	png_write_end(png, info);
}

static bool encode(png_structp png, png_infop info, const struct film *f,
		   int png_bits, unsigned char *row)
{
	if (setjmp(png_jmpbuf(png)))
		return false;
	write_all(png, info, f, png_bits, row);
	return true;
}

bool image_png_write(struct afile *af, const struct film *f, int png_bits,
		     char why[IMAGE_WHY_MAX])
{
	struct codec_io io = { .af = af, .why = why };
	png_structp png = png_create_write_struct_2(PNG_LIBPNG_VER_STRING, &io,
		on_error, on_warning, NULL, on_malloc, on_free);
	png_infop info = png ? png_create_info_struct(png) : NULL;
	if (!info) {
		snprintf(why, IMAGE_WHY_MAX, "libpng could not start");
		png_destroy_write_struct(&png, NULL);
		return false;
	}
	png_set_write_fn(png, &io, on_write, on_flush);
	unsigned char *row = cs_malloc((size_t)f->width * 4 * (size_t)(png_bits / 8));
	bool ok = encode(png, info, f, png_bits, row);
	cs_free(row);
	png_destroy_write_struct(&png, &info);
	return ok;
}

//////////////////////////// Reading ////////////////////////////

/* Fills f from rows of 3 or 4 channels of 8 or 16 bits. */
static void unpack(const struct codec_io *io, int channels, int depth,
		   struct film *f)
{
	double max = depth == 16 ? 65535.0 : 255.0;
	for (int y = 0; y < f->height; y++) {
		const unsigned char *row = io->rows[y];
		for (int x = 0; x < f->width; x++) {
			float *p = film_pixel(f, x, y);
			for (int c = 0; c < 4; c++) {
				/* An RGB file has no alpha byte to read: alpha 1. */
				double v = 1.0;
				if (c < channels) {
					size_t i = (size_t)x * (size_t)channels + (size_t)c;
					unsigned q = depth == 16
						? (unsigned)row[2 * i] << 8 | row[2 * i + 1]
						: row[i];
					v = q / max;
				}
				p[c] = (float)(c < 3 ? image_srgb_decode(v) : v);
			}
		}
	}
}

/* The image's rows, as the transformations set up ask, into io. */
static void read_rows(png_structp png, png_infop info, struct codec_io *io,
		      png_uint_32 height)
{
	size_t row_bytes = png_get_rowbytes(png, info);
	io->pixels = cs_malloc(row_bytes * height);
	io->rows = cs_malloc(sizeof *io->rows * height);
	for (png_uint_32 y = 0; y < height; y++)
		io->rows[y] = io->pixels + row_bytes * y;
	png_read_image(png, io->rows);
	png_read_end(png, NULL);
}

static void read_all(png_structp png, png_infop info, struct codec_io *io,
		     struct film *f)
{
	png_read_info(png, info);
	png_set_expand(png);
	png_set_gray_to_rgb(png);
	png_set_interlace_handling(png);
	png_read_update_info(png, info);
	png_uint_32 width = png_get_image_width(png, info);
	png_uint_32 height = png_get_image_height(png, info);
	int channels = png_get_channels(png, info);
	int depth = png_get_bit_depth(png, info);
	if (width > FILM_MAX_SIDE || height > FILM_MAX_SIDE)
		png_error(png, "image too large");
	read_rows(png, info, io, height);
	if (!film_init(f, (int)width, (int)height))
		png_error(png, "image too large");
	unpack(io, channels, depth, f);
}

/* One of the decoders below, into out (a film or a picture). */
typedef bool png_decode_fn(png_structp png, png_infop info,
			   struct codec_io *io, void *out);

/* Opens path and runs decode on it under libpng's error handlers; why
 * (why_max bytes) says what failed. */
static bool read_png_file(const char *path, char *why, size_t why_max,
			  png_decode_fn *decode_fn, void *out)
{
	FILE *fp = fopen(path, "rb");
	if (!fp) {
		snprintf(why, why_max, "%s", strerror(errno));
		return false;
	}
	struct codec_io io = { .why = why };
	png_structp png = png_create_read_struct_2(PNG_LIBPNG_VER_STRING, &io,
		on_error, on_warning, NULL, on_malloc, on_free);
	png_infop info = png ? png_create_info_struct(png) : NULL;
	bool ok = false;
	if (info) {
		png_init_io(png, fp);
		ok = decode_fn(png, info, &io, out);
	} else {
		snprintf(why, why_max, "libpng could not start");
	}
	png_destroy_read_struct(&png, &info, NULL);
	cs_free(io.rows);
	cs_free(io.pixels);
	fclose(fp);
	return ok;
}

static bool decode_film(png_structp png, png_infop info, struct codec_io *io,
			void *out)
{
	if (setjmp(png_jmpbuf(png)))
		return false;
	read_all(png, info, io, out);
	return true;
}

bool image_png_read(const char *path, struct film *f, char why[IMAGE_WHY_MAX])
{
	return read_png_file(path, why, IMAGE_WHY_MAX, decode_film, f);
}

//////////////////////////// Reading a picture ////////////////////////////

/* The file's own statement of its gamma. */
static void picture_gamma(png_structp png, png_infop info, struct picture *p)
{
	int intent;
	double g;
	if (png_get_sRGB(png, info, &intent)) {
		p->gamma_kind = PIC_GAMMA_SRGB;
	} else if (png_get_gAMA(png, info, &g) && g > 0) {
		p->gamma_kind = PIC_GAMMA_VALUE;
		p->gamma = 1 / g;
	}
}

/* A palette image: indices, and the palette with tRNS's alphas. */
static void picture_palette(png_structp png, png_infop info,
			    struct codec_io *io, struct picture *p)
{
	png_colorp plte;
	int n = 0;
	if (!png_get_PLTE(png, info, &plte, &n) || n < 1 || n > 256)
		png_error(png, "a palette image without a palette");
	picture_alloc_palette(p, n);
	for (int i = 0; i < n; i++) {
		p->palette[i][0] = plte[i].red / 255.0f;
		p->palette[i][1] = plte[i].green / 255.0f;
		p->palette[i][2] = plte[i].blue / 255.0f;
	}
	png_bytep trans;
	int ntrans = 0;
	if (png_get_tRNS(png, info, &trans, &ntrans, NULL)) {
		for (int i = 0; i < ntrans && i < 256; i++)
			p->palette[i][3] = trans[i] / 255.0f;
		p->alpha = true;
	}
	for (int y = 0; y < p->height; y++)
		for (int x = 0; x < p->width; x++) {
			uint8_t k = io->rows[y][x];
			size_t i = (size_t)y * (size_t)p->width + (size_t)x;
			p->index[i] = k;
			memcpy(p->rgba + 4 * i, p->palette[k], sizeof p->palette[k]);
		}
}

/* Samples of 1 to 4 channels, 8 or 16 bits, into p as stored. */
static void picture_samples(const struct codec_io *io, int channels,
			    int depth, struct picture *p)
{
	double max = depth == 16 ? 65535.0 : 255.0;
	for (int y = 0; y < p->height; y++) {
		const unsigned char *row = io->rows[y];
		for (int x = 0; x < p->width; x++) {
			float s[4] = { 0, 0, 0, 0 };
			for (int c = 0; c < channels; c++) {
				size_t i = (size_t)x * (size_t)channels + (size_t)c;
				unsigned q = depth == 16
					? (unsigned)row[2 * i] << 8 | row[2 * i + 1]
					: row[i];
				s[c] = (float)(q / max);
			}
			float *o = p->rgba + 4 * ((size_t)y * (size_t)p->width + (size_t)x);
			bool gray = channels <= 2;
			o[0] = s[0];
			o[1] = gray ? s[0] : s[1];
			o[2] = gray ? s[0] : s[2];
			o[3] = channels == 2 ? s[1] : channels == 4 ? s[3] : 1.0f;
		}
	}
}

static void read_picture(png_structp png, png_infop info, struct codec_io *io,
			 struct picture *p)
{
	png_read_info(png, info);
	bool palette = png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE;
	if (palette)
		png_set_packing(png);
	else
		png_set_expand(png);
	png_set_interlace_handling(png);
	png_read_update_info(png, info);
	png_uint_32 width = png_get_image_width(png, info);
	png_uint_32 height = png_get_image_height(png, info);
	int channels = png_get_channels(png, info);
	int depth = png_get_bit_depth(png, info);
	if (width > FILM_MAX_SIDE || height > FILM_MAX_SIDE ||
	    !picture_alloc(p, (int)width, (int)height))
		png_error(png, "image too large");
	read_rows(png, info, io, height);
	picture_gamma(png, info, p);
	p->bits = palette ? 8 : depth;
	if (palette) {
		picture_palette(png, info, io, p);
		return;
	}
	p->gray = channels <= 2;
	p->alpha = channels == 2 || channels == 4;
	picture_samples(io, channels, depth, p);
}

static bool decode_into_picture(png_structp png, png_infop info,
				struct codec_io *io, void *out)
{
	if (setjmp(png_jmpbuf(png)))
		return false;
	read_picture(png, info, io, out);
	return true;
}

bool picture_read_png(const char *path, struct picture *p, char *why)
{
	return read_png_file(path, why, PICTURE_WHY_MAX, decode_into_picture, p);
}
