/*
 * test_shapes.h: the geometry tests' walk along a ray, every surface it
 * crosses in order, which t_geom, t_geom_poly and t_geom_superellipsoid
 * check against the analytic crossings.
 */
#ifndef CSCENE_TEST_SHAPES_H
#define CSCENE_TEST_SHAPES_H

#include <math.h>

#include "geom/geom.h"

/* The first max hits of shape s along o + t d, t > 0; returns how many. */
static int all_hits(const struct shape *s, struct vec3 o, struct vec3 d,
		    struct geom_hit *h, int max)
{
	struct geom_ray r = { o, d, 0, INFINITY };
	int n = 0;
	while (n < max && shape_intersect(s, &r, &h[n])) {
		r.tmin = h[n].t;
		n++;
	}
	return n;
}

#endif
