/*
 * pnm.c: Netpbm's PGM and PPM, read here: plain (P2, P3) or raw (P5, P6),
 * a maxval up to 65535 (two bytes big-endian per raw sample past 255), the
 * '#' comments of the header.  POV-Ray 3.7 takes the samples as linear.  A sample past maxval, a missing sample or a
 * cut file is an error.
 */
#include "cscene.h"

#include <ctype.h>
#include <stdio.h>

#include "base/alloc.h"
#include "image/picture.h"

struct pnm {
	const unsigned char *d;
	size_t n, at;
};

static void skip_space(struct pnm *r)
{
	while (r->at < r->n) {
		if (r->d[r->at] == '#')
			while (r->at < r->n && r->d[r->at] != '\n')
				r->at++;
		else if (isspace(r->d[r->at]))
			r->at++;
		else
			break;
	}
}

/* A decimal number of the header or of a plain file; -1: none. */
static long number(struct pnm *r)
{
	skip_space(r);
	long v = -1;
	while (r->at < r->n && isdigit(r->d[r->at]) && v < 1000000)
		v = (v < 0 ? 0 : v * 10) + (r->d[r->at++] - '0');
	return v;
}

static bool samples(struct pnm *r, bool plain, int chans, long maxval,
		    struct picture *p, char *why)
{
	size_t count = (size_t)p->width * (size_t)p->height * (size_t)chans;
	size_t bytes = maxval > 255 ? 2 : 1;
	if (!plain) {
		r->at++;	/* the one white space after maxval */
		if (r->at > r->n || (r->n - r->at) / bytes < count) {
			snprintf(why, PICTURE_WHY_MAX, "file cut short");
			return false;
		}
	}
	for (size_t i = 0; i < count; i++) {
		long v;
		if (plain) {
			v = number(r);
		} else {
			const unsigned char *b = r->d + r->at + i * bytes;
			v = bytes == 2 ? (long)b[0] << 8 | b[1] : b[0];
		}
		if (v < 0 || v > maxval) {
			snprintf(why, PICTURE_WHY_MAX, v < 0 ? "file cut short"
				 : "a sample past the maximum value");
			return false;
		}
		size_t px = i / (size_t)chans, c = i % (size_t)chans;
		float *o = p->rgba + 4 * px;
		float s = (float)((double)v / (double)maxval);
		if (chans == 1)
			o[0] = o[1] = o[2] = s;
		else
			o[c] = s;
	}
	return true;
}

static bool parse(struct pnm *r, struct picture *p, char *why)
{
	if (r->n < 2 || r->d[0] != 'P' || (r->d[1] != '2' && r->d[1] != '3' &&
					   r->d[1] != '5' && r->d[1] != '6')) {
		snprintf(why, PICTURE_WHY_MAX, "not a PGM or PPM file");
		return false;
	}
	bool plain = r->d[1] == '2' || r->d[1] == '3';
	int chans = r->d[1] == '2' || r->d[1] == '5' ? 1 : 3;
	r->at = 2;
	long w = number(r), h = number(r), maxval = number(r);
	if (w < 1 || h < 1 || maxval < 1 || maxval > 65535) {
		snprintf(why, PICTURE_WHY_MAX, "bad header");
		return false;
	}
	if (!picture_alloc(p, (int)w, (int)h)) {
		snprintf(why, PICTURE_WHY_MAX, "bad image size");
		return false;
	}
	p->gray = chans == 1;
	p->bits = maxval > 255 ? 16 : 8;
	/* POV-Ray 3.7 shows Netpbm samples as linear light */
	p->gamma_kind = PIC_GAMMA_LINEAR;
	return samples(r, plain, chans, maxval, p, why);
}

bool picture_read_pnm(const char *path, struct picture *p, char *why)
{
	struct pnm r = { 0 };
	unsigned char *d;
	if (!picture_slurp(path, &d, &r.n, why))
		return false;
	r.d = d;
	bool ok = parse(&r, p, why);
	cs_free(d);
	return ok;
}
