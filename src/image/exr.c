/*
 * exr.c: OpenEXR through the OpenEXRCore C API, the only file that includes
 * openexr.h.  Writing makes one scanline part with channels R G B A and
 * each layer's (NAME.R ..., NAME.X ..., or NAME), half or float, ZIP
 * compressed (lossless, and the usual choice for renders); the values stay
 * linear, colours converted to the primaries the chromaticities attribute
 * declares (BT.2020 by default).  The library does its I/O through our callbacks
 * on a file descriptor we own, so the afile decides when the file is
 * complete, and error messages land in our buffer instead of on stderr.
 * Reading accepts a scanline part with half or float R, G, B and optional A
 * (or one layer's channels), converted back to the film's sRGB primaries.
 */
#include "cscene.h"

#include <assert.h>
#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <openexr.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/alloc.h"
#include "image/codec.h"
#include "image/colourspace.h"
#include "image/film.h"

/* Our side of a context: the file and where the first reason goes. */
struct exr_io {
	struct afile *af;	/* writing */
	int fd;			/* reading */
	char *why;
};

/* The context being written or read on this thread.  OpenEXRCore 3.1
 * calls the error handler with the context's lock held, and
 * exr_get_user_data takes that lock again: a write error (a full disk,
 * ulimit -f) hung for ever in on_error (issue 18). */
static _Thread_local struct exr_io *current_io;

static void on_error(exr_const_context_t ctx, exr_result_t code,
		     const char *msg)
{
	struct exr_io *io = current_io;
	(void)ctx;
	(void)code;
	if (!io)
		return;
	if (!io->why[0])	/* the first message is the cause */
		snprintf(io->why, IMAGE_WHY_MAX, "%s", msg);
}

static int64_t on_write(exr_const_context_t ctx, void *user, const void *buf,
			uint64_t size, uint64_t offset,
			exr_stream_error_func_ptr_t error_cb)
{
	struct exr_io *io = user;
	if (afile_write_at(io->af, buf, size, offset))
		return (int64_t)size;
	error_cb(ctx, EXR_ERR_WRITE_IO, "%s", errno == ESPIPE
		 ? "OpenEXR is written with seeks, which a device or a FIFO "
		   "cannot take: write a PNG there"
		 : strerror(errno));
	return -1;
}

static int64_t on_read(exr_const_context_t ctx, void *user, void *buf,
		       uint64_t size, uint64_t offset,
		       exr_stream_error_func_ptr_t error_cb)
{
	struct exr_io *io = user;
	uint64_t done = 0;
	while (done < size) {
		ssize_t n = pread(io->fd, (char *)buf + done, size - done,
				  (off_t)(offset + done));
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0) {
			error_cb(ctx, EXR_ERR_READ_IO, "%s", strerror(errno));
			return -1;
		}
		if (n == 0)
			break;	/* end of file: the library checks the count */
		done += (uint64_t)n;
	}
	return (int64_t)done;
}

static int64_t on_size(exr_const_context_t ctx, void *user)
{
	struct exr_io *io = user;
	struct stat st;
	(void)ctx;
	return fstat(io->fd, &st) == 0 ? (int64_t)st.st_size : -1;
}

static exr_context_initializer_t initializer(struct exr_io *io)
{
	exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
	init.error_handler_fn = on_error;
	init.alloc_fn = cs_malloc;
	init.free_fn = cs_free;
	init.user_data = io;
	return init;
}

/* The most channels a file we write has: RGBA and three for each layer. */
#define MAX_CHANNELS (4 + 3 * FILM_MAX_LAYERS)
#define CHANNEL_NAME_MAX (FILM_LAYER_NAME_MAX + 2)

/* Which film channel (0..3: R G B A) an EXR channel name is when reading
 * layer (NULL: the beauty's R G B A; else NAME.R/G/B/A or NAME.X/Y/Z),
 * or -1 for one we do not keep; *whole says the channel is the layer's
 * one channel, NAME itself, for all three. */
static int channel_index(const char *name, const char *layer, bool *whole)
{
	static const char *const rgba = "RGBA", *const xyz = "XYZ";
	*whole = false;
	if (layer) {
		size_t n = strlen(layer);
		if (strcmp(name, layer) == 0) {
			*whole = true;
			return 0;
		}
		if (strncmp(name, layer, n) != 0 || name[n] != '.')
			return -1;
		name += n + 1;
	}
	if (!name[0] || name[1])
		return -1;
	const char *c = strchr(rgba, name[0]);
	if (c)
		return (int)(c - rgba);
	c = layer ? strchr(xyz, name[0]) : NULL;
	return c ? (int)(c - xyz) : -1;
}

static void keep_reason(char why[IMAGE_WHY_MAX], exr_result_t rv)
{
	if (rv != EXR_ERR_SUCCESS && !why[0])
		snprintf(why, IMAGE_WHY_MAX, "%s",
			 exr_get_default_error_message(rv));
}

//////////////////////////// Writing ////////////////////////////

/* The channels of the file being written, each a slot of the per-pixel
 * interleaved rows that write_chunks fills. */
struct out_layout {
	int n;
	char name[MAX_CHANNELS][CHANNEL_NAME_MAX];
	bool half[MAX_CHANNELS];
	bool rec2020;		/* colours converted from the film's BT.709 */
};

static void add_out(struct out_layout *lo, const char *layer, char suffix,
		    bool half)
{
	assert(lo->n < MAX_CHANNELS);
	if (suffix && layer)
		snprintf(lo->name[lo->n], CHANNEL_NAME_MAX, "%s.%c", layer, suffix);
	else if (suffix)
		snprintf(lo->name[lo->n], CHANNEL_NAME_MAX, "%c", suffix);
	else
		snprintf(lo->name[lo->n], CHANNEL_NAME_MAX, "%s", layer);
	lo->half[lo->n++] = half;
}

/* RGBA, then each layer's channels, in the film's order. */
static void plan_layout(const struct film *f, const struct image_write_options *o,
			struct out_layout *lo)
{
	lo->n = 0;
	lo->rec2020 = o->exr_primaries == IMG_REC2020;
	for (const char *c = "RGBA"; *c; c++)
		add_out(lo, NULL, *c, o->exr_half);
	for (int i = 0; i < f->nlayers; i++) {
		const struct film_layer *l = &f->layer[i];
		bool half = o->exr_half && !l->full_float;
		if (l->kind == FILM_SCALAR)
			add_out(lo, l->name, 0, half);
		for (const char *c = l->kind == FILM_COLOUR ? "RGB" : "XYZ";
		     l->kind != FILM_SCALAR && *c; c++)
			add_out(lo, l->name, *c, half);
	}
}

static exr_result_t define_part(exr_context_t ctx, const struct film *f,
				const struct out_layout *lo)
{
	int part;
	exr_result_t rv = exr_add_part(ctx, NULL, EXR_STORAGE_SCANLINE, &part);
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_initialize_required_attr_simple(ctx, part, f->width,
			f->height, EXR_COMPRESSION_ZIP);
	/* pLinear 0, as for every colour channel: it matters only to B44. */
	for (int i = 0; i < lo->n && rv == EXR_ERR_SUCCESS; i++)
		rv = exr_add_channel(ctx, part, lo->name[i],
				     lo->half[i] ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT,
				     EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1);
	const struct cspace_chromaticities *c = lo->rec2020 ? &cspace_rec2020
							     : &cspace_rec709;
	exr_attr_chromaticities_t chr = { c->red_x, c->red_y, c->green_x,
		c->green_y, c->blue_x, c->blue_y, c->white_x, c->white_y };
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_attr_set_chromaticities(ctx, part, "chromaticities", &chr);
	return rv;
}

/* The largest finite value of each channel type. */
#define HALF_MAX 65504.0f

/* v clamped to the channel type's finite range, NaN written as 0: a light
 * of rgb 1e300 must not put an infinity in the file, which most readers
 * take for a broken pixel. */
static float finite_in(double v, bool half)
{
	double hi = half ? (double)HALF_MAX : (double)FLT_MAX;
	return v != v ? 0 : v > hi ? (float)hi : v < -hi ? (float)-hi : (float)v;
}

/* Three values from src into dst, a colour converted to the file's
 * primaries. */
static void put3(const float *src, bool colour, const struct out_layout *lo,
		 int slot, float *dst)
{
	double in[3] = { (double)src[0], (double)src[1], (double)src[2] };
	double out[3];
	if (colour && lo->rec2020)
		cspace_709_to_2020(in, out);
	else
		memcpy(out, in, sizeof out);
	for (int c = 0; c < 3; c++)
		dst[slot + c] = finite_in(out[c], lo->half[slot + c]);
}

/* Rows y.. of f (lines of them, fewer at the bottom) into rows, lo->n
 * values a pixel in the layout's order. */
static void fill_rows(const struct film *f, const struct out_layout *lo, int y,
		      int lines, float *rows)
{
	int n = f->height - y < lines ? f->height - y : lines;
	for (size_t k = 0; k < (size_t)n * (size_t)f->width; k++) {
		size_t px = (size_t)y * (size_t)f->width + k;
		float *dst = rows + k * (size_t)lo->n;
		put3(f->rgba + 4 * px, true, lo, 0, dst);
		dst[3] = finite_in((double)f->rgba[4 * px + 3], lo->half[3]);
		int slot = 4;
		for (int i = 0; i < f->nlayers; i++) {
			const struct film_layer *l = &f->layer[i];
			int nc = film_layer_channels(l);
			if (nc == 1)
				dst[slot] = finite_in((double)l->data[px], lo->half[slot]);
			else
				put3(l->data + 3 * px, l->kind == FILM_COLOUR, lo,
				     slot, dst);
			slot += nc;
		}
	}
}

static int slot_of(const struct out_layout *lo, const char *name)
{
	for (int i = 0; i < lo->n; i++)
		if (strcmp(lo->name[i], name) == 0)
			return i;
	assert(!"a channel the layout does not have");
	return 0;
}

/* Points the pipeline's channels at rows, the chunk's interleaved copy. */
static void point_at_rows(exr_encode_pipeline_t *enc, const struct film *f,
			  const struct out_layout *lo, const float *rows)
{
	int32_t stride = (int32_t)sizeof(float) * lo->n;
	for (int i = 0; i < enc->channel_count; i++) {
		exr_coding_channel_info_t *ch = &enc->channels[i];
		ch->user_data_type = EXR_PIXEL_FLOAT;
		ch->user_bytes_per_element = sizeof(float);
		ch->user_pixel_stride = stride;
		ch->user_line_stride = stride * f->width;
		ch->encode_from_ptr = (const uint8_t *)(rows +
						 slot_of(lo, ch->channel_name));
	}
}

static exr_result_t write_chunks(exr_context_t ctx, const struct film *f,
				 const struct out_layout *lo)
{
	int32_t lines = 1;
	exr_result_t rv = exr_get_scanlines_per_chunk(ctx, 0, &lines);
	if (rv != EXR_ERR_SUCCESS || lines < 1)
		return rv != EXR_ERR_SUCCESS ? rv : EXR_ERR_INVALID_ARGUMENT;
	float *rows = cs_malloc((size_t)lines * (size_t)f->width *
				(size_t)lo->n * sizeof *rows);
	exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
	for (int y = 0; y < f->height && rv == EXR_ERR_SUCCESS; y += lines) {
		exr_chunk_info_t ci;
		rv = exr_write_scanline_chunk_info(ctx, 0, y, &ci);
		if (rv != EXR_ERR_SUCCESS)
			break;
		rv = y == 0 ? exr_encoding_initialize(ctx, 0, &ci, &enc)
			    : exr_encoding_update(ctx, 0, &ci, &enc);
		fill_rows(f, lo, y, lines, rows);
		point_at_rows(&enc, f, lo, rows);
		if (rv == EXR_ERR_SUCCESS && y == 0)
			rv = exr_encoding_choose_default_routines(ctx, 0, &enc);
		if (rv == EXR_ERR_SUCCESS)
			rv = exr_encoding_run(ctx, 0, &enc);
	}
	exr_encoding_destroy(ctx, &enc);
	cs_free(rows);
	return rv;
}

bool image_exr_write(struct afile *af, const struct film *f,
		     const struct image_write_options *o,
		     char why[IMAGE_WHY_MAX])
{
	struct out_layout lo;
	plan_layout(f, o, &lo);
	struct exr_io io = { .af = af, .fd = -1, .why = why };
	exr_context_initializer_t init = initializer(&io);
	init.write_fn = on_write;
	why[0] = '\0';
	exr_context_t ctx = NULL;
	current_io = &io;
	exr_result_t rv = exr_start_write(&ctx, af->path,
					  EXR_WRITE_FILE_DIRECTLY, &init);
	if (rv == EXR_ERR_SUCCESS)
		rv = define_part(ctx, f, &lo);
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_write_header(ctx);
	if (rv == EXR_ERR_SUCCESS)
		rv = write_chunks(ctx, f, &lo);
	/* exr_finish writes the chunk offset table, so its result counts. */
	exr_result_t fin = exr_finish(&ctx);
	current_io = NULL;
	if (rv == EXR_ERR_SUCCESS)
		rv = fin;
	keep_reason(why, rv);
	return rv == EXR_ERR_SUCCESS;
}

//////////////////////////// Reading ////////////////////////////

/* What is being read: the beauty (layer NULL) or one layer. */
struct in_part {
	const char *layer;
	bool have_alpha;
	bool colour;		/* R G B channels: converted from the file's
				 * chromaticities */
	int nchannels;		/* in the file, all of them */
};

/* Checks the part is something we can read and has what in asks for. */
static exr_result_t check_part(exr_const_context_t ctx, struct in_part *in,
			       char why[IMAGE_WHY_MAX])
{
	exr_storage_t storage;
	const exr_attr_chlist_t *chans;
	exr_result_t rv = exr_get_storage(ctx, 0, &storage);
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_get_channels(ctx, 0, &chans);
	if (rv != EXR_ERR_SUCCESS)
		return rv;
	if (storage != EXR_STORAGE_SCANLINE) {
		snprintf(why, IMAGE_WHY_MAX, "only scanline EXR files are read");
		return EXR_ERR_FEATURE_NOT_IMPLEMENTED;
	}
	int found = 0;
	in->colour = !in->layer;
	for (int i = 0; i < chans->num_channels; i++) {
		const exr_attr_chlist_entry_t *e = &chans->entries[i];
		bool whole;
		int c = channel_index(e->name.str, in->layer, &whole);
		if (c < 0)
			continue;
		if (e->pixel_type == EXR_PIXEL_UINT || e->x_sampling != 1 ||
		    e->y_sampling != 1) {
			snprintf(why, IMAGE_WHY_MAX, "channel %s is not half or "
				 "float at full resolution", e->name.str);
			return EXR_ERR_FEATURE_NOT_IMPLEMENTED;
		}
		const char *dot = strrchr(e->name.str, '.');
		if (in->layer && dot && strchr("RGB", dot[1]))
			in->colour = true;
		found |= whole ? 7 : 1 << c;
	}
	if ((found & 7) != 7) {
		snprintf(why, IMAGE_WHY_MAX, in->layer ? "no such layer"
			 : "no R, G and B channels");
		return EXR_ERR_MISSING_REQ_ATTR;
	}
	in->have_alpha = found & 8;
	in->nchannels = chans->num_channels;
	return EXR_ERR_SUCCESS;
}

/* OpenEXR 3.1.5 picks a fast unpacker for half to float when the output
 * pointers look interleaved, and those get the channel order wrong: R came
 * back holding A, with the film's R G B A layout and with the file's own
 * A B G R order alike.  So each chunk is decoded into a scratch buffer whose
 * pixel stride has one spare float, a layout no fast path claims, which
 * leaves the plain per-channel unpacker; the film is filled from it by
 * channel name. */
static int scratch_stride(const exr_decode_pipeline_t *dec)
{
	return dec->channel_count + 1;
}

static void point_into_scratch(exr_decode_pipeline_t *dec, float *scratch,
			       int width)
{
	int stride = scratch_stride(dec);
	for (int i = 0; i < dec->channel_count; i++) {
		exr_coding_channel_info_t *ch = &dec->channels[i];
		ch->decode_to_ptr = (uint8_t *)(scratch + i);
		ch->user_data_type = EXR_PIXEL_FLOAT;
		ch->user_bytes_per_element = sizeof(float);
		ch->user_pixel_stride = (int32_t)sizeof(float) * stride;
		ch->user_line_stride = (int32_t)sizeof(float) * stride * width;
	}
}

static void copy_to_film(const exr_decode_pipeline_t *dec, const char *layer,
			 const float *scratch, struct film *f, int row)
{
	size_t stride = (size_t)scratch_stride(dec);
	for (int i = 0; i < dec->channel_count; i++) {
		bool whole;
		int c = channel_index(dec->channels[i].channel_name, layer, &whole);
		if (c < 0)
			continue;
		for (int y = 0; y < dec->chunk.height; y++)
			for (int x = 0; x < f->width; x++) {
				float v = scratch[((size_t)y * f->width + x) *
						  stride + i];
				float *p = film_pixel(f, x, row + y);
				for (int k = c; k <= (whole ? 2 : c); k++)
					p[k] = v;
			}
	}
}

static exr_result_t read_chunks(exr_const_context_t ctx, int y0,
				const char *layer, struct film *f,
				float *scratch)
{
	exr_result_t rv = EXR_ERR_SUCCESS;
	exr_decode_pipeline_t dec = EXR_DECODE_PIPELINE_INITIALIZER;
	for (int row = 0; row < f->height && rv == EXR_ERR_SUCCESS;) {
		exr_chunk_info_t ci;
		rv = exr_read_scanline_chunk_info(ctx, 0, y0 + row, &ci);
		if (rv != EXR_ERR_SUCCESS)
			break;
		rv = row == 0 ? exr_decoding_initialize(ctx, 0, &ci, &dec)
			      : exr_decoding_update(ctx, 0, &ci, &dec);
		point_into_scratch(&dec, scratch, f->width);
		if (rv == EXR_ERR_SUCCESS && row == 0)
			rv = exr_decoding_choose_default_routines(ctx, 0, &dec);
		if (rv == EXR_ERR_SUCCESS)
			rv = exr_decoding_run(ctx, 0, &dec);
		if (rv == EXR_ERR_SUCCESS)
			copy_to_film(&dec, layer, scratch, f, ci.start_y - y0);
		row = ci.start_y - y0 + ci.height;
	}
	exr_decoding_destroy(ctx, &dec);
	return rv;
}

static void set_opaque(struct film *f)
{
	for (size_t i = 0; i < (size_t)f->width * (size_t)f->height; i++)
		f->rgba[4 * i + 3] = 1.0f;
}

/* Converts f's colours from the file's declared chromaticities to linear
 * sRGB.  A file without the attribute is BT.709 by the OpenEXR standard;
 * other primaries go through XYZ, without chromatic adaptation (a white
 * other than D65 reads tinted). */
static void to_srgb(exr_const_context_t ctx, struct film *f)
{
	exr_attr_chromaticities_t chr;
	if (exr_attr_get_chromaticities(ctx, 0, "chromaticities", &chr) !=
	    EXR_ERR_SUCCESS)
		return;
	struct cspace_chromaticities c = { chr.red_x, chr.red_y, chr.green_x,
		chr.green_y, chr.blue_x, chr.blue_y, chr.white_x, chr.white_y };
	double m[3][3];
	if (!cspace_matrix_to_srgb(&c, m))
		return;
	for (size_t i = 0; i < (size_t)f->width * (size_t)f->height; i++) {
		float *p = f->rgba + 4 * i;
		double in[3] = { (double)p[0], (double)p[1], (double)p[2] };
		for (int k = 0; k < 3; k++)
			p[k] = (float)(m[k][0] * in[0] + m[k][1] * in[1] +
				       m[k][2] * in[2]);
	}
}

static exr_result_t read_part(exr_const_context_t ctx, const char *layer,
			      struct film *f, char why[IMAGE_WHY_MAX])
{
	struct in_part in = { .layer = layer };
	int32_t lines = 1;
	exr_attr_box2i_t dw;
	exr_result_t rv = check_part(ctx, &in, why);
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_get_data_window(ctx, 0, &dw);
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_get_scanlines_per_chunk(ctx, 0, &lines);
	if (rv != EXR_ERR_SUCCESS)
		return rv;
	int64_t width = (int64_t)dw.max.x - dw.min.x + 1;
	int64_t height = (int64_t)dw.max.y - dw.min.y + 1;
	if (width > FILM_MAX_SIDE || height > FILM_MAX_SIDE ||
	    !film_init(f, (int)width, (int)height)) {
		snprintf(why, IMAGE_WHY_MAX, "bad or too large data window");
		return EXR_ERR_INVALID_ATTR;
	}
	float *scratch = cs_calloc((size_t)lines * (size_t)width *
				   (size_t)(in.nchannels + 1), sizeof *scratch);
	rv = read_chunks(ctx, dw.min.y, layer, f, scratch);
	cs_free(scratch);
	if (rv != EXR_ERR_SUCCESS) {
		film_fini(f);
		return rv;
	}
	if (!in.have_alpha)
		set_opaque(f);
	if (in.colour)
		to_srgb(ctx, f);
	return rv;
}

bool image_exr_read(const char *path, const char *layer, struct film *f,
		    char why[IMAGE_WHY_MAX])
{
	struct exr_io io = { .fd = open(path, O_RDONLY), .why = why };
	if (io.fd < 0) {
		snprintf(why, IMAGE_WHY_MAX, "%s", strerror(errno));
		return false;
	}
	exr_context_initializer_t init = initializer(&io);
	init.read_fn = on_read;
	init.size_fn = on_size;
	why[0] = '\0';
	exr_context_t ctx = NULL;
	current_io = &io;
	exr_result_t rv = exr_start_read(&ctx, path, &init);
	if (rv == EXR_ERR_SUCCESS)
		rv = read_part(ctx, layer, f, why);
	exr_finish(&ctx);
	current_io = NULL;
	close(io.fd);
	keep_reason(why, rv);
	return rv == EXR_ERR_SUCCESS;
}
