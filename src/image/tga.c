/*
 * tga.c: Truevision TGA, read here (an 18-byte header and raw or
 * run-length samples): colour-mapped (types 1, 9), true colour (2, 10) of
 * 15/16, 24 or 32 bits, gray (3, 11) of 8 bits; rows bottom-up unless the
 * descriptor's bit 5 says top-down.  Every read is checked against the
 * file's length, so a cut file is an error, not a read past the end.
 */
#include "cscene.h"

#include <stdio.h>
#include <string.h>

#include "base/alloc.h"
#include "image/picture.h"

struct tga {
	const unsigned char *d;
	size_t n, at;
	int type, depth, cmap_first, cmap_len, cmap_depth;
	bool top_down;
};

static unsigned u16(const unsigned char *b)
{
	return b[0] | (unsigned)b[1] << 8;
}

/* One pixel's value of depth bits into rgba (BGR(A) or 5-5-5 order). */
static void decode_pixel(const unsigned char *b, int depth, float rgba[4])
{
	if (depth == 8) {
		rgba[0] = rgba[1] = rgba[2] = b[0] / 255.0f;
		rgba[3] = 1;
	} else if (depth == 15 || depth == 16) {
		unsigned v = u16(b);
		rgba[0] = ((v >> 10) & 31) / 31.0f;
		rgba[1] = ((v >> 5) & 31) / 31.0f;
		rgba[2] = (v & 31) / 31.0f;
		rgba[3] = 1;
	} else {
		rgba[0] = b[2] / 255.0f;
		rgba[1] = b[1] / 255.0f;
		rgba[2] = b[0] / 255.0f;
		rgba[3] = depth == 32 ? b[3] / 255.0f : 1.0f;
	}
}

static bool read_palette(struct tga *t, struct picture *p, char *why)
{
	int bytes = (t->cmap_depth + 7) / 8;
	if (t->cmap_len < 1 || t->cmap_first + t->cmap_len > 256 ||
	    (t->cmap_depth != 15 && t->cmap_depth != 16 &&
	     t->cmap_depth != 24 && t->cmap_depth != 32) || t->depth != 8) {
		snprintf(why, PICTURE_WHY_MAX, "unsupported colour map");
		return false;
	}
	if (t->n - t->at < (size_t)t->cmap_len * (size_t)bytes) {
		snprintf(why, PICTURE_WHY_MAX, "file cut short");
		return false;
	}
	picture_alloc_palette(p, t->cmap_first + t->cmap_len);
	for (int i = 0; i < t->cmap_len; i++)
		decode_pixel(t->d + t->at + (size_t)i * (size_t)bytes,
			     t->cmap_depth, p->palette[t->cmap_first + i]);
	t->at += (size_t)t->cmap_len * (size_t)bytes;
	p->alpha = t->cmap_depth == 32;
	return true;
}

/* Pixel i (in file order) from the bytes b. */
static void put(const struct tga *t, struct picture *p, size_t i,
		const unsigned char *b)
{
	size_t x = i % (size_t)p->width, yf = i / (size_t)p->width;
	size_t y = t->top_down ? yf : (size_t)p->height - 1 - yf;
	size_t k = y * (size_t)p->width + x;
	if (p->index) {
		p->index[k] = b[0];
		memcpy(p->rgba + 4 * k, p->palette[b[0]], sizeof p->palette[0]);
	} else {
		decode_pixel(b, t->depth, p->rgba + 4 * k);
	}
}

static bool read_pixels(struct tga *t, struct picture *p, char *why)
{
	size_t bytes = (size_t)(t->depth + 7) / 8;
	size_t count = (size_t)p->width * (size_t)p->height;
	bool rle = t->type >= 9;
	for (size_t i = 0; i < count;) {
		size_t run = 1;
		bool repeat = false;
		if (rle) {
			if (t->at >= t->n)
				goto short_file;
			unsigned char h = t->d[t->at++];
			run = (size_t)(h & 127) + 1;
			repeat = h & 128;
		} else {
			run = count;
		}
		if (run > count - i)
			run = count - i;
		size_t need = repeat ? bytes : run * bytes;
		if (t->n - t->at < need)
			goto short_file;
		for (size_t k = 0; k < run; k++)
			put(t, p, i + k, t->d + t->at + (repeat ? 0 : k * bytes));
		t->at += need;
		i += run;
	}
	return true;
short_file:
	snprintf(why, PICTURE_WHY_MAX, "file cut short");
	return false;
}

static bool parse(struct tga *t, struct picture *p, char *why)
{
	const unsigned char *h = t->d;
	if (t->n < 18) {
		snprintf(why, PICTURE_WHY_MAX, "file cut short");
		return false;
	}
	t->type = h[2];
	t->cmap_first = (int)u16(h + 3);
	t->cmap_len = (int)u16(h + 5);
	t->cmap_depth = h[7];
	t->depth = h[16];
	t->top_down = h[17] & 0x20;
	int base = t->type & 7;
	bool depth_ok = base == 1 ? t->depth == 8 :
			base == 3 ? t->depth == 8 :
			base == 2 && (t->depth == 15 || t->depth == 16 ||
				      t->depth == 24 || t->depth == 32);
	if ((t->type & ~8) < 1 || (t->type & ~8) > 3 || !depth_ok) {
		snprintf(why, PICTURE_WHY_MAX, "not a TGA file cscene reads "
			 "(type %d, %d bits)", t->type, t->depth);
		return false;
	}
	t->at = 18 + (size_t)h[0];
	if (!picture_alloc(p, (int)u16(h + 12), (int)u16(h + 14))) {
		snprintf(why, PICTURE_WHY_MAX, "bad image size");
		return false;
	}
	p->bits = 8;
	p->gray = base == 3;
	p->alpha = base == 2 && t->depth == 32;
	if (h[1] == 1 && base != 1) {	/* a map the pixels do not use */
		t->at += (size_t)t->cmap_len * (size_t)((t->cmap_depth + 7) / 8);
		if (t->at > t->n) {
			snprintf(why, PICTURE_WHY_MAX, "file cut short");
			return false;
		}
	}
	if (base == 1 && !read_palette(t, p, why))
		return false;
	return read_pixels(t, p, why);
}

bool picture_read_tga(const char *path, struct picture *p, char *why)
{
	struct tga t = { 0 };
	unsigned char *d;
	if (!picture_slurp(path, &d, &t.n, why))
		return false;
	t.d = d;
	bool ok = parse(&t, p, why);
	cs_free(d);
	return ok;
}
