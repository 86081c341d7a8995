/*
 * imgdiff: compares two images (PNG or EXR, read to linear floats) for the
 * render tests, in the manner of pbrt's "imgtool diff".  It prints every
 * metric over the R, G and B samples (alpha is not compared) and exits 0
 * when the chosen one is within tolerance, 1 when not, 2 on error.  With
 * --check-finite it only checks that no sample of one image is NaN or Inf.
 */
#include "cscene.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/film.h"

/* Keeps the relative error finite where the reference is black. */
#define MRSE_EPS 1e-2

enum metric { M_MRSE, M_MSE, M_PSNR, M_MAXABS, M_MAE };
static const char *const metric_names[] = { "mrse", "mse", "psnr", "maxabs",
					    "mae" };

enum { EXIT_WITHIN = 0, EXIT_OUTSIDE = 1, EXIT_TROUBLE = 2 };

struct diff {
	double mrse, mse, psnr, maxabs;
	double mae;	/* the largest of the channels' mean |a-b| */
};

static void usage(FILE *out)
{
	fprintf(out,
"usage: imgdiff [--metric mrse|mse|psnr|maxabs|mae] [--tol X] [--diff OUT.exr] A B\n"
"       imgdiff --check-finite A\n"
"Compares image A with the reference B over the R, G and B samples:\n"
"  mrse    mean of (a-b)^2 / (b^2 + %g)   (the default metric)\n"
"  mse     mean of (a-b)^2\n"
"  psnr    10 log10(1 / mse), peak 1; passes when at least X\n"
"  maxabs  largest |a-b|\n"
"  mae     mean |a-b| of the channel where it is largest (the renders\n"
"          compared with POV-Ray's)\n"
"Without --tol the images must be equal.  --diff writes |a-b| as a float EXR.\n"
"Exit status: 0 within tolerance, 1 not (or a NaN/Inf with --check-finite),\n"
"2 on error (unreadable file, different sizes, bad usage).\n", MRSE_EPS);
}

static struct diff compare(const struct film *a, const struct film *b)
{
	struct diff d = { 0, 0, 0, 0, 0 };
	double abs_sum[3] = { 0, 0, 0 };
	bool nan_seen = false;
	size_t n = (size_t)a->width * (size_t)a->height;
	for (size_t i = 0; i < n; i++) {
		for (int c = 0; c < 3; c++) {
			double va = a->rgba[4 * i + c], vb = b->rgba[4 * i + c];
			double e = va - vb;
			d.mrse += e * e / (vb * vb + MRSE_EPS);
			d.mse += e * e;
			abs_sum[c] += fabs(e);
			if (isnan(e))
				nan_seen = true;
			else if (fabs(e) > d.maxabs)
				d.maxabs = fabs(e);
		}
	}
	d.mrse /= 3.0 * (double)n;
	d.mse /= 3.0 * (double)n;
	for (int c = 0; c < 3; c++)
		d.mae = fmax(d.mae, abs_sum[c] / (double)n);
	if (nan_seen)
		d.mae = nan("");
	if (nan_seen)		/* the sums carry it; the maximum must too */
		d.maxabs = nan("");
	d.psnr = d.mse == 0 ? HUGE_VAL : 10 * log10(1 / d.mse);
	return d;
}

/* NaN is never within tolerance: each test is written so it fails. */
static bool is_within(const struct diff *d, enum metric m, double tol)
{
	switch (m) {
	case M_MRSE: return d->mrse <= tol;
	case M_MSE: return d->mse <= tol;
	case M_PSNR: return d->psnr >= tol;
	case M_MAXABS: return d->maxabs <= tol;
	case M_MAE: return d->mae <= tol;
	}
	return false;
}

static bool write_diff(const struct film *a, const struct film *b,
		       const char *path)
{
	struct film d;
	if (!film_init(&d, a->width, a->height))
		return false;
	for (size_t i = 0; i < (size_t)a->width * (size_t)a->height; i++) {
		for (int c = 0; c < 3; c++)
			d.rgba[4 * i + c] = fabsf(a->rgba[4 * i + c] -
						  b->rgba[4 * i + c]);
		d.rgba[4 * i + 3] = 1;
	}
	struct image_write_options o = { 8, false, IMG_REC2020 };
	bool ok = image_write(&d, path, &o);
	film_fini(&d);
	return ok;
}

static int check_finite(const char *path)
{
	struct film f;
	if (!image_read(path, &f))
		return EXIT_TROUBLE;
	size_t bad = 0, first = 0;
	for (size_t i = 0; i < (size_t)f.width * (size_t)f.height * 4; i++)
		if (!isfinite(f.rgba[i]) && bad++ == 0)
			first = i;
	if (bad)
		printf("%s: %zu NaN or Inf samples, the first at x %zu y %zu "
		       "channel %c\n", path, bad, first / 4 % (size_t)f.width,
		       first / 4 / (size_t)f.width, "RGBA"[first % 4]);
	else
		printf("%s: all samples finite\n", path);
	film_fini(&f);
	return bad ? EXIT_OUTSIDE : EXIT_WITHIN;
}

static int diff_images(const char *pa, const char *pb, enum metric m,
		       double tol, const char *diff_path)
{
	struct film a, b;
	if (!image_read(pa, &a))
		return EXIT_TROUBLE;
	if (!image_read(pb, &b)) {
		film_fini(&a);
		return EXIT_TROUBLE;
	}
	int status = EXIT_TROUBLE;
	if (a.width != b.width || a.height != b.height) {
		fprintf(stderr, "imgdiff: error: '%s' is %d x %d but '%s' is "
			"%d x %d\n", pa, a.width, a.height, pb, b.width,
			b.height);
	} else {
		struct diff d = compare(&a, &b);
		printf("mrse %.6g mse %.6g psnr %.6g maxabs %.6g mae %.6g\n",
		       d.mrse, d.mse, d.psnr, d.maxabs, d.mae);
		status = is_within(&d, m, tol) ? EXIT_WITHIN : EXIT_OUTSIDE;
		if (diff_path && !write_diff(&a, &b, diff_path))
			status = EXIT_TROUBLE;
	}
	film_fini(&a);
	film_fini(&b);
	return status;
}

static bool parse_metric(const char *s, enum metric *m)
{
	for (int i = 0; i < 5; i++)
		if (strcmp(s, metric_names[i]) == 0) {
			*m = (enum metric)i;
			return true;
		}
	return false;
}

static bool parse_number(const char *s, double *x)
{
	char *end;
	*x = strtod(s, &end);
	return end != s && *end == '\0' && !isnan(*x);
}

int main(int argc, char **argv)
{
	static const struct option longs[] = {
		{ "metric", required_argument, NULL, 'm' },
		{ "tol", required_argument, NULL, 't' },
		{ "diff", required_argument, NULL, 'd' },
		{ "check-finite", no_argument, NULL, 'f' },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 },
	};
	enum metric m = M_MRSE;
	double tol = NAN;
	const char *diff_path = NULL;
	bool finite_only = false;
	for (int c; (c = getopt_long(argc, argv, "", longs, NULL)) != -1;) {
		bool ok = true;
		switch (c) {
		case 'm': ok = parse_metric(optarg, &m); break;
		case 't': ok = parse_number(optarg, &tol); break;
		case 'd': diff_path = optarg; break;
		case 'f': finite_only = true; break;
		case 'h': usage(stdout); return EXIT_WITHIN;
		default: ok = false; break;
		}
		if (!ok) {
			usage(stderr);
			return EXIT_TROUBLE;
		}
	}
	if (finite_only && argc - optind == 1)
		return check_finite(argv[optind]);
	if (finite_only || argc - optind != 2) {
		usage(stderr);
		return EXIT_TROUBLE;
	}
	if (isnan(tol))		/* no --tol: the images must be equal */
		tol = m == M_PSNR ? HUGE_VAL : 0;
	return diff_images(argv[optind], argv[optind + 1], m, tol, diff_path);
}
