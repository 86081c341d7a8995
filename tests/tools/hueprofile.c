/*
 * hueprofile: how a rendered spectrum's hue and luminance run along a row,
 * for the gamut-mapping tests.  IMAGE is the picture as shown (a PNG);
 * REF is the same render in linear floats (an EXR), which says where the
 * spectrum is and what its luminance was before any mapping.  In the box
 * X0..X1 x Y0..Y1 (pixels) it takes the row where REF is most colourful,
 * keeps the columns whose REF colour has OkLCh chroma of at least --chroma
 * and luminance above LUM_MIN (the hue of black is no hue), and prints, over neighbouring kept columns of IMAGE, the largest and the
 * median OkLCh hue step in degrees, the largest change between
 * neighbouring steps (a kink: clipping a channel at zero bends the hue's
 * course there, which shows as an edge), the steps against the hue's overall
 * direction (reversals, beyond --noise degrees), and the largest relative
 * luminance difference between IMAGE and REF where REF's luminance is
 * below 1.  Exits 1 when --max-step, --max-kink, --max-reversals or
 * --lum-tol is exceeded, 2 on error.
 */
#include "cscene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/colourspace.h"
#include "image/film.h"

#define MAX_COLS 4096
#define LUM_MIN 0.02

struct limits {
	double max_step, max_kink, max_reversals, lum_tol, chroma, noise;
};

static void pixel(struct film *f, int x, int y, double rgb[3])
{
	const float *p = film_pixel(f, x, y);
	for (int c = 0; c < 3; c++)
		rgb[c] = p[c];
}

static double chroma_of(const double rgb[3], double *hue_deg)
{
	double lab[3];
	cspace_srgb_to_oklab(rgb, lab);
	if (hue_deg)
		*hue_deg = atan2(lab[2], lab[1]) * 180 / CS_PI;
	return hypot(lab[1], lab[2]);
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static int usage(void)
{
	fprintf(stderr, "usage: hueprofile [--max-step D] [--max-kink D] [--max-reversals N] "
		"[--lum-tol T] [--chroma C] [--noise D] X0 X1 Y0 Y1 IMAGE REF\n");
	return 2;
}

int main(int argc, char **argv)
{
	struct limits lim = { INFINITY, INFINITY, INFINITY, INFINITY, 0.03, 1.0 };
	int i = 1;
	for (; i + 1 < argc && strncmp(argv[i], "--", 2) == 0; i += 2) {
		double v = atof(argv[i + 1]);
		if (!strcmp(argv[i], "--max-step")) lim.max_step = v;
		else if (!strcmp(argv[i], "--max-kink")) lim.max_kink = v;
		else if (!strcmp(argv[i], "--max-reversals")) lim.max_reversals = v;
		else if (!strcmp(argv[i], "--lum-tol")) lim.lum_tol = v;
		else if (!strcmp(argv[i], "--chroma")) lim.chroma = v;
		else if (!strcmp(argv[i], "--noise")) lim.noise = v;
		else return usage();
	}
	if (argc - i != 6)
		return usage();
	int x0 = atoi(argv[i]), x1 = atoi(argv[i + 1]);
	int y0 = atoi(argv[i + 2]), y1 = atoi(argv[i + 3]);
	struct film img, ref;
	if (!image_read(argv[i + 4], &img) || !image_read(argv[i + 5], &ref))
		return 2;
	if (img.width != ref.width || img.height != ref.height || x0 < 0 ||
	    y0 < 0 || x1 >= img.width || y1 >= img.height || x1 - x0 >= MAX_COLS ||
	    x0 > x1 || y0 > y1)
		return fprintf(stderr, "hueprofile: bad box or sizes\n"), 2;
	/* the row where REF is most colourful */
	int row = y0;
	double best = -1;
	for (int y = y0; y <= y1; y++) {
		double sum = 0, rgb[3];
		for (int x = x0; x <= x1; x++) {
			pixel(&ref, x, y, rgb);
			sum += chroma_of(rgb, NULL);
		}
		if (sum > best)
			best = sum, row = y;
	}
	static double hue[MAX_COLS], steps[MAX_COLS];
	int n = 0;
	double lum_err = 0, lum_at = 0;
	for (int x = x0; x <= x1; x++) {
		double r[3], p[3];
		pixel(&ref, x, row, r);
		double yr = cspace_luminance(r);
		if (chroma_of(r, NULL) < lim.chroma || yr <= LUM_MIN)
			continue;
		pixel(&img, x, row, p);
		chroma_of(p, &hue[n++]);
		double yp = cspace_luminance(p);
		if (yr < 1 && fabs(yp - yr) / yr > lum_err)
			lum_err = fabs(yp - yr) / yr, lum_at = x;
	}
	double total = 0, max_step = 0;
	for (int k = 1; k < n; k++) {
		double d = fmod(hue[k] - hue[k - 1] + 540, 360) - 180;
		steps[k - 1] = d;
		total += d;
	}
	double kink = 0;
	for (int k = 1; k + 1 < n; k++)
		if (fabs(steps[k] - steps[k - 1]) > kink)
			kink = fabs(steps[k] - steps[k - 1]);
	int reversals = 0;
	for (int k = 0; k + 1 < n; k++) {
		if (steps[k] * total < 0 && fabs(steps[k]) > lim.noise)
			reversals++;
		steps[k] = fabs(steps[k]);
		if (steps[k] > max_step)
			max_step = steps[k];
	}
	qsort(steps, n > 1 ? (size_t)(n - 1) : 0, sizeof *steps, cmp_double);
	double median = n > 1 ? steps[(n - 1) / 2] : 0;
	printf("row %d: %d columns, hue from %.1f to %.1f degrees (total %.1f), "
	       "largest step %.2f, median %.2f, largest kink %.2f, reversals %d; "
	       "luminance off by %.4f at most (column %.0f)\n",
	       row, n, n ? hue[0] : 0, n ? hue[n - 1] : 0, total, max_step,
	       median, kink, reversals, lum_err, lum_at);
	film_fini(&img);
	film_fini(&ref);
	if (n < 2)
		return fprintf(stderr, "hueprofile: no spectrum in the box\n"), 1;
	return max_step > lim.max_step || kink > lim.max_kink ||
	       reversals > lim.max_reversals ||
	       lum_err > lim.lum_tol;
}
