/*
 * encircled: the power an image shows within circles about its centre,
 * for the analytic caustic tests (tests/analytic/caustics_lens.sh) and
 * the density sweep of bench/run.  The image is taken as an orthographic
 * view SPAN world units wide of a surface whose pixel values are
 * irradiance (mean of R, G, B); the power within radius r is the integral
 * of that irradiance over the disc, each pixel weighted by the part of
 * its square inside the circle (SUB x SUB points), so that a circle's
 * edge does not add or drop whole pixels.  With --want it also prints
 * each radius's relative error against the given values and exits 1 when
 * one exceeds --tol.  --edge R,J says the irradiance steps up by J across
 * the circle of radius R (a shadow's edge): pixels average the step, so
 * that a circle on or near it takes in or leaves out a part of the step
 * that the analytic values, computed for the sharp step, do not; the
 * wanted values get that part added (for a 300-pixel view 3 wide and the
 * unit step at r = 1, +0.31 % of the power within 1).
 */
#include "cscene.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/film.h"

/* Points per pixel side that weigh a pixel crossed by a circle. */
#define SUB 16
#define MAX_RADII 16

enum { EXIT_WITHIN = 0, EXIT_OUTSIDE = 1, EXIT_TROUBLE = 2 };

static void usage(FILE *out)
{
	fprintf(out,
"usage: encircled --span W [--want P1,P2,... [--tol T]] IMAGE R1 [R2...]\n"
"Prints, for each radius R, the integral of the image's mean RGB over the\n"
"disc of radius R about its centre, the image spanning W world units\n"
"horizontally (square pixels).  With --want, also each radius's relative\n"
"error against P1, P2, ...; exit status 1 when one exceeds T (0.005).\n"
"--edge R,J: the image steps by J at radius R; the wanted values get the\n"
"part of the pixel-averaged step the circles take in.\n");
}

/* Fraction of the pixel square [x0, x0 + p] x [y0, y0 + p] (world units,
 * centre at the origin) inside the circle of radius r. */
static double inside(double x0, double y0, double p, double r)
{
	double far_x = fmax(fabs(x0), fabs(x0 + p));
	double far_y = fmax(fabs(y0), fabs(y0 + p));
	if (far_x * far_x + far_y * far_y <= r * r)
		return 1;
	double near_x = x0 > 0 ? x0 : x0 + p < 0 ? -(x0 + p) : 0;
	double near_y = y0 > 0 ? y0 : y0 + p < 0 ? -(y0 + p) : 0;
	if (near_x * near_x + near_y * near_y >= r * r)
		return 0;
	int n = 0;
	for (int j = 0; j < SUB; j++)
		for (int i = 0; i < SUB; i++) {
			double x = x0 + (i + 0.5) * p / SUB;
			double y = y0 + (j + 0.5) * p / SUB;
			n += x * x + y * y < r * r;
		}
	return (double)n / (SUB * SUB);
}

/* What pixel averaging of a step of 1 at radius edge adds within radius
 * r: per pixel, its part inside r times its part outside edge (the
 * averaged step counted by the circle) minus the part of the pixel both
 * inside r and outside edge (the sharp step's), times the pixel area. */
static double edge_term(const struct film *f, double span, double r,
			double edge)
{
	double p = span / f->width, sum = 0, big = fmax(r, edge);
	for (int y = 0; y < f->height; y++)
		for (int x = 0; x < f->width; x++) {
			double x0 = (x - 0.5 * f->width) * p;
			double y0 = (y - 0.5 * f->height) * p;
			double wr = inside(x0, y0, p, r), we = inside(x0, y0, p, edge);
			if (wr == 0 || we == 1 || inside(x0, y0, p, big) == 1)
				continue;
			int n = 0;
			for (int j = 0; j < SUB; j++)
				for (int i = 0; i < SUB; i++) {
					double u = x0 + (i + 0.5) * p / SUB;
					double v = y0 + (j + 0.5) * p / SUB;
					double d2 = u * u + v * v;
					n += d2 < r * r && d2 >= edge * edge;
				}
			sum += wr * (1 - we) - (double)n / (SUB * SUB);
		}
	return sum * p * p;
}

static double encircled(const struct film *f, double span, double r)
{
	double p = span / f->width, sum = 0;
	for (int y = 0; y < f->height; y++)
		for (int x = 0; x < f->width; x++) {
			double x0 = (x - 0.5 * f->width) * p;
			double y0 = (y - 0.5 * f->height) * p;
			double w = inside(x0, y0, p, r);
			const float *px = &f->rgba[((size_t)y * f->width + x) * 4];
			if (w > 0)
				sum += w * ((double)px[0] + (double)px[1] + (double)px[2]) / 3;
		}
	return sum * p * p;
}

static bool parse_number(const char *s, double *x)
{
	char *end;
	*x = strtod(s, &end);
	return end != s && *end == '\0' && isfinite(*x);
}

/* "P1,P2,..." into want[]; the count, or -1 when malformed. */
static int parse_list(char *s, double *want)
{
	int n = 0;
	for (char *t = strtok(s, ","); t; t = strtok(NULL, ","))
		if (n == MAX_RADII || !parse_number(t, &want[n++]))
			return -1;
	return n;
}

int main(int argc, char **argv)
{
	static const struct option longs[] = {
		{ "span", required_argument, NULL, 's' },
		{ "want", required_argument, NULL, 'w' },
		{ "tol", required_argument, NULL, 't' },
		{ "edge", required_argument, NULL, 'e' },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 },
	};
	double span = NAN, tol = 0.005, want[MAX_RADII], edge[MAX_RADII];
	int nwant = 0, nedge = 0;
	for (int c; (c = getopt_long(argc, argv, "", longs, NULL)) != -1;) {
		bool ok = true;
		switch (c) {
		case 's': ok = parse_number(optarg, &span) && span > 0; break;
		case 'w': ok = (nwant = parse_list(optarg, want)) > 0; break;
		case 't': ok = parse_number(optarg, &tol); break;
		case 'e': ok = (nedge = parse_list(optarg, edge)) == 2 &&
			       edge[0] > 0; break;
		case 'h': usage(stdout); return EXIT_WITHIN;
		default: ok = false; break;
		}
		if (!ok) {
			usage(stderr);
			return EXIT_TROUBLE;
		}
	}
	int nr = argc - optind - 1;
	if (isnan(span) || nr < 1 || nr > MAX_RADII || (nwant && nwant != nr)) {
		usage(stderr);
		return EXIT_TROUBLE;
	}
	double radius[MAX_RADII];
	for (int i = 0; i < nr; i++)
		if (!parse_number(argv[optind + 1 + i], &radius[i]) ||
		    !(radius[i] > 0)) {
			usage(stderr);
			return EXIT_TROUBLE;
		}
	struct film f;
	if (!image_read(argv[optind], &f))
		return EXIT_TROUBLE;
	int status = EXIT_WITHIN;
	for (int i = 0; i < nr; i++) {
		double e = encircled(&f, span, radius[i]);
		printf("r %g power %.6g", radius[i], e);
		if (nwant) {
			double w = want[i] + (nedge ? edge[1] *
				edge_term(&f, span, radius[i], edge[0]) : 0);
			double err = e / w - 1;
			printf(" want %.6g error %+.3f %%", w, 100 * err);
			if (!(fabs(err) <= tol))
				status = EXIT_OUTSIDE;
		}
		printf("\n");
	}
	film_fini(&f);
	return status;
}
