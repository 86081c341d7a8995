/*
 * picture.c: what every image reader shares: the format a keyword or an
 * extension names, the arrays a picture owns, and the dispatch to the
 * reader of each format (one file a format; OpenEXR goes through exr.c's
 * film reader, whose values are already linear).
 */
#include "cscene.h"

#include <assert.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "base/alloc.h"
#include "image/codec.h"
#include "image/picture.h"

static const struct {
	const char *name;
	enum picture_format format;
} formats[] = {
	{ "png", PIC_PNG }, { "exr", PIC_EXR }, { "jpeg", PIC_JPEG },
	{ "jpg", PIC_JPEG }, { "gif", PIC_GIF }, { "tga", PIC_TGA },
	{ "ppm", PIC_PPM }, { "pgm", PIC_PGM },
};

enum picture_format picture_format_named(const char *keyword)
{
	for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++)
		if (strcmp(formats[i].name, keyword) == 0 &&
		    strcmp(keyword, "jpg") != 0)
			return formats[i].format;
	return PIC_UNKNOWN;
}

enum picture_format picture_format_of_path(const char *path)
{
	const char *base = strrchr(path, '/');
	const char *dot = strrchr(base ? base : path, '.');
	if (!dot)
		return PIC_UNKNOWN;
	for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++)
		if (strcasecmp(formats[i].name, dot + 1) == 0)
			return formats[i].format;
	return PIC_UNKNOWN;
}

bool picture_alloc(struct picture *p, int width, int height)
{
	if (width < 1 || height < 1 || width > FILM_MAX_SIDE ||
	    height > FILM_MAX_SIDE ||
	    (int64_t)width * height > FILM_MAX_PIXELS)
		return false;
	p->width = width;
	p->height = height;
	size_t n = (size_t)width * (size_t)height;
	p->rgba = cs_malloc(n * 4 * sizeof *p->rgba);
	for (size_t i = 0; i < n * 4; i++)
		p->rgba[i] = i % 4 == 3 ? 1.0f : 0.0f;
	return true;
}

void picture_alloc_palette(struct picture *p, int n)
{
	assert(n >= 1 && n <= 256 && p->rgba && !p->index);
	p->npalette = n;
	p->palette = cs_malloc(256 * sizeof *p->palette);
	for (int i = 0; i < 256; i++)
		for (int c = 0; c < 4; c++)
			p->palette[i][c] = c == 3 ? 1.0f : 0.0f;
	p->index = cs_malloc((size_t)p->width * (size_t)p->height);
	memset(p->index, 0, (size_t)p->width * (size_t)p->height);
}

void picture_free(struct picture *p)
{
	cs_free(p->rgba);
	cs_free(p->index);
	cs_free(p->palette);
	memset(p, 0, sizeof *p);
}

static bool read_exr(const char *path, struct picture *p, char *why)
{
	struct film f;
	if (!image_exr_read(path, NULL, &f, why))
		return false;
	p->width = f.width;
	p->height = f.height;
	p->rgba = f.rgba;	/* the same layout: RGBA floats, row 0 on top */
	p->alpha = true;
	p->bits = 32;
	p->gamma_kind = PIC_GAMMA_LINEAR;
	return true;
}

bool picture_read(const char *path, enum picture_format format,
		  struct picture *p, char why[PICTURE_WHY_MAX])
{
	memset(p, 0, sizeof *p);
	why[0] = '\0';
	bool ok = false;
	switch (format) {
	case PIC_PNG:	ok = picture_read_png(path, p, why); break;
	case PIC_EXR:	ok = read_exr(path, p, why); break;
	case PIC_JPEG:	ok = picture_read_jpeg(path, p, why); break;
	case PIC_GIF:	ok = picture_read_gif(path, p, why); break;
	case PIC_TGA:	ok = picture_read_tga(path, p, why); break;
	case PIC_PPM:
	case PIC_PGM:	ok = picture_read_pnm(path, p, why); break;
	case PIC_UNKNOWN:
		snprintf(why, PICTURE_WHY_MAX, "not a format cscene reads");
		break;
	}
	if (!ok) {
		picture_free(p);
		if (!why[0])
			snprintf(why, PICTURE_WHY_MAX, "not a valid file");
	}
	return ok;
}

/* Files past this are no TGA or PNM a scene would hold (4 GiB). */
#define SLURP_MAX ((size_t)1 << 32)

bool picture_slurp(const char *path, unsigned char **data, size_t *n,
		   char *why)
{
	FILE *fp = fopen(path, "rb");
	if (!fp) {
		snprintf(why, PICTURE_WHY_MAX, "%s", strerror(errno));
		return false;
	}
	size_t cap = 1 << 16, len = 0;
	unsigned char *buf = cs_malloc(cap);
	for (;;) {
		if (len == cap) {
			if (cap >= SLURP_MAX) {
				snprintf(why, PICTURE_WHY_MAX, "file too large");
				cs_free(buf);
				fclose(fp);
				return false;
			}
			cap *= 2;
			buf = cs_realloc(buf, cap);
		}
		size_t got = fread(buf + len, 1, cap - len, fp);
		len += got;
		if (got == 0)
			break;
	}
	bool err = ferror(fp);
	fclose(fp);
	if (err) {
		snprintf(why, PICTURE_WHY_MAX, "read error");
		cs_free(buf);
		return false;
	}
	*data = buf;
	*n = len;
	return true;
}
