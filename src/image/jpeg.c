/*
 * jpeg.c: JPEG through libjpeg (Debian's libjpeg-turbo), the only file that
 * includes jpeglib.h: gray or colour, 8 bits, read as stored (the samples
 * are sRGB-encoded; gamma is the caller's).  libjpeg reports errors through
 * error_exit, which longjmps back to the one setjmp here, in a function
 * that touches no local after the jump.
 */
#include "cscene.h"

#include <errno.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

#include <jpeglib.h>

#include "base/alloc.h"
#include "image/picture.h"

struct jpeg_err {
	struct jpeg_error_mgr mgr;
	jmp_buf jump;
	char *why;
};

static void on_error_exit(j_common_ptr cinfo)
{
	struct jpeg_err *e = (struct jpeg_err *)cinfo->err;
	char msg[JMSG_LENGTH_MAX];
	e->mgr.format_message(cinfo, msg);
	snprintf(e->why, PICTURE_WHY_MAX, "%s", msg);
	longjmp(e->jump, 1);
}

/* Warnings (a corrupt segment) stop the read too: a truncated file is
 * an error, never a picture padded with gray. */
static void on_emit(j_common_ptr cinfo, int level)
{
	if (level < 0)
		on_error_exit(cinfo);
}

static void read_rows(struct jpeg_decompress_struct *d, struct picture *p,
		      JSAMPROW row)
{
	int n = d->output_components;
	while (d->output_scanline < d->output_height) {
		int y = (int)d->output_scanline;
		jpeg_read_scanlines(d, &row, 1);
		for (int x = 0; x < p->width; x++) {
			float *o = p->rgba + 4 * ((size_t)y * (size_t)p->width + (size_t)x);
			for (int c = 0; c < 3; c++)
				o[c] = row[(size_t)x * (size_t)n + (size_t)(n == 1 ? 0 : c)] / 255.0f;
		}
	}
}

static bool decode(struct jpeg_decompress_struct *d, struct jpeg_err *e,
		   struct picture *p, JSAMPROW *row)
{
	if (setjmp(e->jump))
		return false;
	jpeg_read_header(d, TRUE);
	if (d->jpeg_color_space != JCS_GRAYSCALE)
		d->out_color_space = JCS_RGB;
	jpeg_start_decompress(d);
	if (!picture_alloc(p, (int)d->output_width, (int)d->output_height)) {
		snprintf(e->why, PICTURE_WHY_MAX, "image too large");
		return false;
	}
	p->gray = d->output_components == 1;
	p->bits = 8;
	*row = cs_malloc((size_t)d->output_width *
			 (size_t)d->output_components);
	read_rows(d, p, *row);
	jpeg_finish_decompress(d);
	return true;
}

bool picture_read_jpeg(const char *path, struct picture *p, char *why)
{
	FILE *fp = fopen(path, "rb");
	if (!fp) {
		snprintf(why, PICTURE_WHY_MAX, "%s", strerror(errno));
		return false;
	}
	struct jpeg_decompress_struct d;
	struct jpeg_err e;
	d.err = jpeg_std_error(&e.mgr);
	e.mgr.error_exit = on_error_exit;
	e.mgr.emit_message = on_emit;
	e.why = why;
	jpeg_create_decompress(&d);
	jpeg_stdio_src(&d, fp);
	JSAMPROW row = NULL;
	bool ok = decode(&d, &e, p, &row);
	jpeg_destroy_decompress(&d);
	cs_free(row);
	fclose(fp);
	return ok;
}
