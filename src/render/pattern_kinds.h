/*
 * pattern_kinds: the renderer's half of a pattern kind (the rows of
 * scene/pattern_list.h): how its raw value is computed, at a pattern-space
 * point that turbulence has already warped and before the wave modifiers,
 * and POV-Ray's default colour map for it.  Each pattern's file defines
 * its `const struct pattern_kind NAME_pattern`; pattern_kinds.c gathers
 * them into the table pattern_kind_of reads.
 */
#ifndef CSCENE_PATTERN_KINDS_H
#define CSCENE_PATTERN_KINDS_H

#include "cscene.h"

#include "base/vec.h"
#include "scene/scene.h"

struct pattern_surface;

struct pattern_kind {
	cs_real (*value)(const struct sc_pattern *pat, struct vec3 p);
	/* for patterns of the surface (slope, aoi): the value at p on s,
	 * which value (off a surface) does not know; NULL: value's */
	cs_real (*on_surface)(const struct sc_pattern *pat, struct vec3 p,
			      const struct pattern_surface *s);
	/* the colour map without a colour_map; NULL: black to white */
	const struct sc_map_entry *map;
	size_t nmap;
};

const struct pattern_kind *pattern_kind_of(enum sc_pattern_kind k);

/* POV-Ray's Turbulence() at p with the pattern's octaves, omega, lambda
 * and noise_generator, for the patterns that put it in their formula
 * (see pattern.c). */
cs_real pattern_turbulence(const struct sc_pattern *pat, struct vec3 p);

/* POV-Ray's colourings of a fractal's points (pattern_fractal.c): one
 * that escaped after iters steps at z = a + ib, and one that stayed, at
 * z with mindist2 the least |z|^2 of its orbit. */
cs_real pattern_fractal_exterior(const struct sc_pattern *pat, int iters,
				 cs_real a, cs_real b);
cs_real pattern_fractal_interior(const struct sc_pattern *pat, cs_real a,
				 cs_real b, cs_real mindist2);

/* image_map, image_pattern and bump_map at pattern-space point p: see
 * pattern_image.c.  The bump is the unit normal n (pattern space) tilted
 * by the image's heights times amount. */
struct rgbft pattern_image_colour(const struct sc_image *im, struct vec3 p);
cs_real pattern_image_value(const struct sc_image *im, struct vec3 p);
struct vec3 pattern_image_bump(const struct sc_image *im, cs_real amount,
			       struct vec3 p, struct vec3 n);

#endif
