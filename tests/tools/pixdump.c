/*
 * pixdump: an image's linear pixels as text, one line "x y r g b" per
 * pixel (row 0 at the top), for tests that reduce an image with awk (the
 * volumetric caustic tests, tests/analytic/media_beam*.sh).
 */
#include "cscene.h"

#include <stdio.h>

#include "image/film.h"

int main(int argc, char **argv)
{
	if (argc != 2) {
		fprintf(stderr, "usage: pixdump IMAGE\n");
		return 2;
	}
	struct film f;
	if (!image_read(argv[1], &f)) {
		fprintf(stderr, "pixdump: cannot read %s\n", argv[1]);
		return 2;
	}
	for (int y = 0; y < f.height; y++)
		for (int x = 0; x < f.width; x++) {
			const float *p = film_pixel(&f, x, y);
			printf("%d %d %.9g %.9g %.9g\n", x, y, (double)p[0],
			       (double)p[1], (double)p[2]);
		}
	film_fini(&f);
	return 0;
}
