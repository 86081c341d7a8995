/*
 * exr.c: OpenEXR through the OpenEXRCore C API, the only file that includes
 * openexr.h.  Writing makes one scanline part with channels R G B A, half or
 * float, ZIP compressed (lossless, and the usual choice for renders), and
 * leaves the values linear.  The library does its I/O through our callbacks
 * on a file descriptor we own, so the afile decides when the file is
 * complete, and error messages land in our buffer instead of on stderr.
 * Reading accepts a scanline part with half or float R, G, B and optional A.
 */
#include "cscene.h"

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
#include "image/film.h"

/* Bytes between pixels and between rows of a film, as the coder wants them. */
#define PIXEL_STRIDE ((int32_t)(4 * sizeof(float)))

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

/* Film channel of an EXR channel name, or -1 for one we do not keep. */
static int channel_index(const char *name)
{
	static const char *const names[] = { "R", "G", "B", "A" };
	for (int c = 0; c < 4; c++)
		if (strcmp(name, names[c]) == 0)
			return c;
	return -1;
}

static void keep_reason(char why[IMAGE_WHY_MAX], exr_result_t rv)
{
	if (rv != EXR_ERR_SUCCESS && !why[0])
		snprintf(why, IMAGE_WHY_MAX, "%s",
			 exr_get_default_error_message(rv));
}

//////////////////////////// Writing ////////////////////////////

static exr_result_t define_part(exr_context_t ctx, const struct film *f,
				bool half)
{
	int part;
	exr_pixel_type_t type = half ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT;
	exr_result_t rv = exr_add_part(ctx, NULL, EXR_STORAGE_SCANLINE, &part);
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_initialize_required_attr_simple(ctx, part, f->width,
			f->height, EXR_COMPRESSION_ZIP);
	/* pLinear 0, as for every colour channel: it matters only to B44. */
	for (const char *c = "RGBA"; *c && rv == EXR_ERR_SUCCESS; c++) {
		char name[2] = { *c, '\0' };
		rv = exr_add_channel(ctx, part, name, type,
				     EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1);
	}
	return rv;
}

/* The largest finite value of each channel type. */
#define HALF_MAX 65504.0f

/* Rows y.. of f (lines of them, fewer at the bottom) into rows, each value
 * clamped to the channel type's finite range and NaN written as 0: a light
 * of rgb 1e300 must not put an infinity in the file, which most readers
 * take for a broken pixel. */
static void clamp_rows(const struct film *f, int y, int lines, bool half,
		       float *rows)
{
	float hi = half ? HALF_MAX : FLT_MAX;
	int n = f->height - y < lines ? f->height - y : lines;
	const float *src = f->rgba + (size_t)y * (size_t)f->width * 4;
	for (size_t i = 0; i < (size_t)n * (size_t)f->width * 4; i++) {
		float v = src[i];
		rows[i] = v != v ? 0 : v > hi ? hi : v < -hi ? -hi : v;
	}
}

/* Points the pipeline's channels at rows, the chunk's clamped copy. */
static void point_at_rows(exr_encode_pipeline_t *enc, const struct film *f,
			  const float *rows)
{
	for (int i = 0; i < enc->channel_count; i++) {
		exr_coding_channel_info_t *ch = &enc->channels[i];
		int c = channel_index(ch->channel_name);
		ch->user_data_type = EXR_PIXEL_FLOAT;
		ch->user_bytes_per_element = sizeof(float);
		ch->user_pixel_stride = PIXEL_STRIDE;
		ch->user_line_stride = PIXEL_STRIDE * f->width;
		ch->encode_from_ptr = (const uint8_t *)(rows + c);
	}
}

static exr_result_t write_chunks(exr_context_t ctx, const struct film *f,
				 bool half)
{
	int32_t lines = 1;
	exr_result_t rv = exr_get_scanlines_per_chunk(ctx, 0, &lines);
	if (rv != EXR_ERR_SUCCESS || lines < 1)
		return rv != EXR_ERR_SUCCESS ? rv : EXR_ERR_INVALID_ARGUMENT;
	float *rows = cs_malloc((size_t)lines * (size_t)f->width * 4 *
				sizeof *rows);
	exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
	for (int y = 0; y < f->height && rv == EXR_ERR_SUCCESS; y += lines) {
		exr_chunk_info_t ci;
		rv = exr_write_scanline_chunk_info(ctx, 0, y, &ci);
		if (rv != EXR_ERR_SUCCESS)
			break;
		rv = y == 0 ? exr_encoding_initialize(ctx, 0, &ci, &enc)
			    : exr_encoding_update(ctx, 0, &ci, &enc);
		clamp_rows(f, y, lines, half, rows);
		point_at_rows(&enc, f, rows);
		if (rv == EXR_ERR_SUCCESS && y == 0)
			rv = exr_encoding_choose_default_routines(ctx, 0, &enc);
		if (rv == EXR_ERR_SUCCESS)
			rv = exr_encoding_run(ctx, 0, &enc);
	}
	exr_encoding_destroy(ctx, &enc);
	cs_free(rows);
	return rv;
}

bool image_exr_write(struct afile *af, const struct film *f, bool half,
		     char why[IMAGE_WHY_MAX])
{
	struct exr_io io = { .af = af, .fd = -1, .why = why };
	exr_context_initializer_t init = initializer(&io);
	init.write_fn = on_write;
	why[0] = '\0';
	exr_context_t ctx = NULL;
	current_io = &io;
	exr_result_t rv = exr_start_write(&ctx, af->path,
					  EXR_WRITE_FILE_DIRECTLY, &init);
	if (rv == EXR_ERR_SUCCESS)
		rv = define_part(ctx, f, half);
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_write_header(ctx);
	if (rv == EXR_ERR_SUCCESS)
		rv = write_chunks(ctx, f, half);
	/* exr_finish writes the chunk offset table, so its result counts. */
	exr_result_t fin = exr_finish(&ctx);
	current_io = NULL;
	if (rv == EXR_ERR_SUCCESS)
		rv = fin;
	keep_reason(why, rv);
	return rv == EXR_ERR_SUCCESS;
}

//////////////////////////// Reading ////////////////////////////

/* Checks the part is something we can read; sets have_alpha and the number
 * of channels. */
static exr_result_t check_part(exr_const_context_t ctx, bool *have_alpha,
			       int *nchannels, char why[IMAGE_WHY_MAX])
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
	for (int i = 0; i < chans->num_channels; i++) {
		const exr_attr_chlist_entry_t *e = &chans->entries[i];
		int c = channel_index(e->name.str);
		if (c < 0)
			continue;
		if (e->pixel_type == EXR_PIXEL_UINT || e->x_sampling != 1 ||
		    e->y_sampling != 1) {
			snprintf(why, IMAGE_WHY_MAX, "channel %s is not half or "
				 "float at full resolution", e->name.str);
			return EXR_ERR_FEATURE_NOT_IMPLEMENTED;
		}
		found |= 1 << c;
	}
	if ((found & 7) != 7) {
		snprintf(why, IMAGE_WHY_MAX, "no R, G and B channels");
		return EXR_ERR_MISSING_REQ_ATTR;
	}
	*have_alpha = found & 8;
	*nchannels = chans->num_channels;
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

static void copy_to_film(const exr_decode_pipeline_t *dec,
			 const float *scratch, struct film *f, int row)
{
	size_t stride = (size_t)scratch_stride(dec);
	for (int i = 0; i < dec->channel_count; i++) {
		int c = channel_index(dec->channels[i].channel_name);
		if (c < 0)
			continue;
		for (int y = 0; y < dec->chunk.height; y++)
			for (int x = 0; x < f->width; x++)
				film_pixel(f, x, row + y)[c] = scratch[
					((size_t)y * f->width + x) * stride + i];
	}
}

static exr_result_t read_chunks(exr_const_context_t ctx, int y0,
				struct film *f, float *scratch)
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
			copy_to_film(&dec, scratch, f, ci.start_y - y0);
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

static exr_result_t read_part(exr_const_context_t ctx, struct film *f,
			      char why[IMAGE_WHY_MAX])
{
	bool have_alpha = false;
	int nchannels = 0;
	int32_t lines = 1;
	exr_attr_box2i_t dw;
	exr_result_t rv = check_part(ctx, &have_alpha, &nchannels, why);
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
				   (size_t)(nchannels + 1), sizeof *scratch);
	rv = read_chunks(ctx, dw.min.y, f, scratch);
	cs_free(scratch);
	if (rv != EXR_ERR_SUCCESS)
		film_fini(f);
	else if (!have_alpha)
		set_opaque(f);
	return rv;
}

bool image_exr_read(const char *path, struct film *f, char why[IMAGE_WHY_MAX])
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
		rv = read_part(ctx, f, why);
	exr_finish(&ctx);
	current_io = NULL;
	close(io.fd);
	keep_reason(why, rv);
	return rv == EXR_ERR_SUCCESS;
}
