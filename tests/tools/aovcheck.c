/*
 * aovcheck: reads an OpenEXR's layers back for the AOV tests.
 *   aovcheck sum FILE LAYER...   the largest |beauty - sum of the layers|
 *                                over R, G, B, relative to max(1, |beauty|);
 *                                exits 1 above --tol (default 1e-5)
 *   aovcheck range FILE LAYER    "min max" over the layer's channels
 *   aovcheck at FILE LAYER X Y   the layer's three values at pixel (X, Y)
 * LAYER "beauty" is the file's R G B.  Exits 2 when a layer cannot be read.
 */
#include "cscene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/film.h"

static bool read_layer(const char *path, const char *layer, struct film *f)
{
	return strcmp(layer, "beauty") == 0 ? image_read(path, f)
					    : image_read_layer(path, layer, f);
}

static int sum(const char *path, char **layers, int n, double tol)
{
	struct film beauty, l;
	if (!image_read(path, &beauty))
		return 2;
	size_t count = (size_t)beauty.width * (size_t)beauty.height;
	double *total = calloc(count * 3, sizeof *total);
	for (int i = 0; i < n; i++) {
		if (!image_read_layer(path, layers[i], &l)) {
			free(total);
			film_fini(&beauty);
			return 2;
		}
		for (size_t p = 0; p < count; p++)
			for (int c = 0; c < 3; c++)
				total[3 * p + c] += (double)l.rgba[4 * p + c];
		film_fini(&l);
	}
	double worst = 0, peak = 0;
	for (size_t p = 0; p < count; p++)
		for (int c = 0; c < 3; c++) {
			double b = beauty.rgba[4 * p + c];
			double d = fabs(b - total[3 * p + c]) / fmax(1, fabs(b));
			worst = fmax(worst, d);
			peak = fmax(peak, fabs(b));
		}
	printf("largest relative difference %.3g over %zu pixels (beauty up "
	       "to %.3g)\n", worst, count, peak);
	free(total);
	film_fini(&beauty);
	return worst > tol;
}

int main(int argc, char **argv)
{
	double tol = 1e-5;
	int i = 1;
	if (argc > 3 && strcmp(argv[1], "--tol") == 0) {
		tol = atof(argv[2]);
		i = 3;
	}
	if (argc - i >= 3 && strcmp(argv[i], "sum") == 0)
		return sum(argv[i + 1], argv + i + 2, argc - i - 2, tol);
	struct film l;
	if (argc - i == 3 && strcmp(argv[i], "range") == 0) {
		if (!read_layer(argv[i + 1], argv[i + 2], &l))
			return 2;
		double lo = INFINITY, hi = -INFINITY;
		for (size_t p = 0; p < (size_t)l.width * l.height; p++)
			for (int c = 0; c < 3; c++) {
				lo = fmin(lo, (double)l.rgba[4 * p + c]);
				hi = fmax(hi, (double)l.rgba[4 * p + c]);
			}
		printf("%.9g %.9g\n", lo, hi);
		film_fini(&l);
		return 0;
	}
	if (argc - i == 5 && strcmp(argv[i], "at") == 0) {
		if (!read_layer(argv[i + 1], argv[i + 2], &l))
			return 2;
		int x = atoi(argv[i + 3]), y = atoi(argv[i + 4]);
		bool inside = x >= 0 && y >= 0 && x < l.width && y < l.height;
		if (inside) {
			const float *p = film_pixel(&l, x, y);
			printf("%.9g %.9g %.9g\n", (double)p[0], (double)p[1],
			       (double)p[2]);
		}
		film_fini(&l);
		return inside ? 0 : 2;
	}
	fprintf(stderr, "usage: aovcheck [--tol T] sum FILE LAYER...\n"
		"       aovcheck range FILE LAYER\n"
		"       aovcheck at FILE LAYER X Y\n");
	return 2;
}
