/*
 * colourful: the share of an image's pixels that are clearly coloured, as
 * the eye sees them: HSV saturation above --sat (0.3) and value above
 * --val (0.25), both of the sRGB-encoded colour a PNG holds and a viewer
 * shows (an EXR's colours are first mapped into the gamut as the PNG
 * writer maps them, so either file of one render gives one answer).  It measures a showcase scene's fire (issue 16: a diamond
 * lit for fire has about 3 % such pixels).  The box U0 U1 V0 V1 (fractions
 * of the width and height, v down; default the whole picture) limits the
 * count, so the measure holds at any size.  Prints the share in percent
 * and how far across the picture the coloured pixels spread: the span
 * between the 2nd and the 98th percentile of their columns, as a fraction
 * of the width (a spectrum's width, issue 16: the prism's spanned 5 %).
 * --layer NAME reads that layer of an EXR instead of its beauty (the
 * caustics layer of --aov caustics holds the spectrum alone, without the
 * glass's own colour fringes).  Exits 1 when the share is under --min (percent) or the span under
 * --min-span, 2 on error.
 */
#include "cscene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/colourspace.h"
#include "image/film.h"

static int usage(void)
{
	fprintf(stderr, "usage: colourful [--sat S] [--val V] [--min PERCENT] "
			"[--min-span FRACTION] [--layer NAME] IMAGE [U0 U1 V0 V1]\n");
	return 2;
}

/* The span between the 2nd and 98th percentiles of the coloured pixels'
 * columns, counted in hist[0 .. width), as a fraction of the width. */
static double column_span(const long *hist, int width, long hits)
{
	if (hits == 0)
		return 0;
	long lo_rank = hits / 50, hi_rank = hits - 1 - hits / 50, seen = 0;
	int lo = 0, hi = 0;
	for (int x = 0; x < width; x++) {
		if (seen <= lo_rank && seen + hist[x] > lo_rank)
			lo = x;
		if (seen <= hi_rank && seen + hist[x] > hi_rank)
			hi = x;
		seen += hist[x];
	}
	return (double)(hi - lo + 1) / width;
}

/* Whether the linear colour px, mapped into the sRGB gamut and encoded,
 * has HSV saturation above sat_min and value above val_min. */
static bool is_colourful(const float *px, double sat_min, double val_min)
{
	double rgb[3] = { px[0], px[1], px[2] }, hi = 0, lo = 1;
	cspace_map_to_srgb(rgb);
	for (int c = 0; c < 3; c++) {
		double v = image_srgb_encode(rgb[c]);
		v = v < 0 ? 0 : v > 1 ? 1 : v;
		hi = v > hi ? v : hi;
		lo = v < lo ? v : lo;
	}
	return hi > val_min && (hi - lo) / hi > sat_min;
}

int main(int argc, char **argv)
{
	double sat_min = 0.3, val_min = 0.25, need = 0, need_span = 0;
	const char *layer = NULL;
	int i = 1;
	for (; i + 1 < argc && strncmp(argv[i], "--", 2) == 0; i += 2) {
		double v = atof(argv[i + 1]);
		if (!strcmp(argv[i], "--layer")) {
			layer = argv[i + 1];
			continue;
		}
		if (!strcmp(argv[i], "--sat")) sat_min = v;
		else if (!strcmp(argv[i], "--val")) val_min = v;
		else if (!strcmp(argv[i], "--min")) need = v;
		else if (!strcmp(argv[i], "--min-span")) need_span = v;
		else return usage();
	}
	if (argc - i != 1 && argc - i != 5)
		return usage();
	double box[4] = { 0, 1, 0, 1 };
	for (int k = 0; argc - i == 5 && k < 4; k++)
		box[k] = atof(argv[i + 1 + k]);
	struct film img;
	if (layer ? !image_read_layer(argv[i], layer, &img) : !image_read(argv[i], &img))
		return 2;
	long n = 0, hits = 0;
	long *hist = calloc((size_t)img.width, sizeof *hist);
	if (!hist)
		return fprintf(stderr, "colourful: out of memory\n"), 2;
	for (int y = 0; y < img.height; y++) {
		double v = (y + 0.5) / img.height;
		for (int x = 0; x < img.width; x++) {
			double u = (x + 0.5) / img.width;
			if (u < box[0] || u >= box[1] || v < box[2] || v >= box[3])
				continue;
			n++;
			if (is_colourful(film_pixel(&img, x, y), sat_min, val_min))
				hits++, hist[x]++;
		}
	}
	double span = column_span(hist, img.width, hits);
	free(hist);
	film_fini(&img);
	if (n == 0)
		return fprintf(stderr, "colourful: empty box\n"), 2;
	double share = 100.0 * (double)hits / (double)n;
	printf("%.2f %% of %ld pixels clearly coloured (saturation > %g, value > %g), "
	       "spanning %.3f of the width\n", share, n, sat_min, val_min, span);
	return share < need || span < need_span;
}
