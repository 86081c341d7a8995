/*
 * pattern_kinds: the patterns that live in files of their own
 * (pattern_NAME.c), each the raw value of its kind at a pattern-space point
 * that turbulence has already warped, before the wave modifiers, as
 * pattern.c's raw_value wants it.
 */
#ifndef CSCENE_PATTERN_KINDS_H
#define CSCENE_PATTERN_KINDS_H

#include "cscene.h"

#include "base/vec.h"
#include "scene/scene.h"

/* crackle: see pattern_crackle.c */
cs_real pattern_crackle(const struct sc_pattern *pat, struct vec3 p);

/* planar, spherical, cylindrical, boxed, quilted, spiral1: see
 * pattern_geometric.c */
cs_real pattern_planar(struct vec3 p);
cs_real pattern_spherical(struct vec3 p);
cs_real pattern_cylindrical(struct vec3 p);
cs_real pattern_boxed(struct vec3 p);
cs_real pattern_quilted(const struct sc_pattern *pat, struct vec3 p);
cs_real pattern_spiral1(const struct sc_pattern *pat, struct vec3 p);

/* mandel: see pattern_fractal.c */
cs_real pattern_mandel(const struct sc_pattern *pat, struct vec3 p);

/* pigment_pattern: see pattern_map.c */
cs_real pattern_pigment_grey(const struct sc_pattern *pat, struct vec3 p);
/* function { ... } as a pattern: see pattern_fn.c */
cs_real pattern_function(const struct sc_pattern *pat, struct vec3 p);
/* image_map, image_pattern and bump_map at pattern-space point p: see
 * pattern_image.c.  The bump is the unit normal n (pattern space) tilted
 * by the image's heights times amount. */
struct rgbft pattern_image_colour(const struct sc_image *im, struct vec3 p);
cs_real pattern_image_value(const struct sc_image *im, struct vec3 p);
struct vec3 pattern_image_bump(const struct sc_image *im, cs_real amount,
			       struct vec3 p, struct vec3 n);

#endif
