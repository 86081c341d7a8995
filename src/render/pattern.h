/*
 * pattern: POV-Ray's patterns evaluated at a world point: pigment colours
 * (solid, list patterns, colour-mapped patterns with turbulence) and
 * normal perturbation (bumps, waves, ripples, dents, wrinkles, and cscene's
 * cosine_waves).  Pure functions of the point: safe on every thread.
 */
#ifndef CSCENE_PATTERN_H
#define CSCENE_PATTERN_H

#include "cscene.h"

#include "accel/world.h"
#include "base/vec.h"
#include "scene/scene.h"

/* The surface a pattern is evaluated on, for the patterns that read more
 * than the point: uv_mapping's coordinates, slope's normal and aoi's
 * angle.  NULL where there is no surface (media, the sky, the camera). */
struct pattern_surface {
	const struct hit *hit;
	struct vec3 dir;	/* the ray that found it */
};

/* POV-Ray's uv coordinates of the surface point (pattern_uv.c). */
struct vec2 pattern_surface_uv(const struct pattern_surface *s);

/* World point p in pat's pattern space; with uv_mapping and a surface,
 * the point <u, v, 0> of its uv coordinates instead. */
struct vec3 pattern_space_point(const struct sc_pattern *pat, struct vec3 p,
				const struct pattern_surface *s);

/* The pattern's value at pattern-space point p, turbulence and the wave
 * modifiers applied; list patterns return their index 0, 1 or 2 (checker
 * and brick 0 or 1).  Normally in [0, 1]; as in POV-Ray a few patterns
 * (granite, waves with frequency 0) may stray a little outside, which the
 * colour map absorbs by holding its end colours. */
cs_real pattern_value(const struct sc_pattern *pat, struct vec3 p);
/* The same on surface s (may be NULL), for the patterns that read the
 * surface's normal or the ray (slope, aoi). */
cs_real pattern_value_on(const struct sc_pattern *pat, struct vec3 p,
			 const struct pattern_surface *s);

/* Pattern-space point p through pat's warp { } blocks (pattern_warp.c),
 * the last written first; p itself when it has none. */
struct vec3 pattern_warps(const struct sc_pattern *pat, struct vec3 p);
/* Whether pat moves its points (warp { } blocks, or a turbulence its
 * kind does not read itself), and pattern-space point p so moved: the
 * point POV-Ray evaluates the pattern at (Warp_EPoint's). */
bool pattern_is_warped(const struct sc_pattern *pat);
struct vec3 pattern_warped_point(const struct sc_pattern *pat, struct vec3 p);

/* The colour pat's colour_map gives value, or POV-Ray's default map for
 * the pattern kind when it has none (black to white for most). */
struct rgbft pattern_map_colour(const struct sc_pattern *pat, cs_real value);

/* Colour of the pigment at world point p (pig->pattern.xf maps pattern
 * space to world).  List patterns take pattern.list[value]. */
struct rgbft pattern_pigment(const struct sc_pigment *pig, struct vec3 p);
/* The same on surface s (which may be NULL). */
struct rgbft pattern_pigment_on(const struct sc_pigment *pig, struct vec3 p,
				const struct pattern_surface *s);

/* Shading normal n (unit, world) at world point p perturbed by nrm;
 * returns a unit vector, n itself where the perturbation degenerates.
 * POV-Ray patterns perturb by amount * bump_size.  cosine_waves tilts n by
 * the exact world-space gradient of the height field bump_size * h, as the
 * surface p + h(p) n would be tilted. */
struct vec3 pattern_perturb_normal(const struct sc_normal *nrm, struct vec3 p,
				   struct vec3 n);
struct vec3 pattern_perturb_normal_on(const struct sc_normal *nrm,
				      struct vec3 p, struct vec3 n,
				      const struct pattern_surface *s);

/* cosine_waves' height h(p) = sum amplitude * cos(2 pi direction.p /
 * wavelength + phase) at pattern-space p, and its exact gradient. */
cs_real pattern_cosine_height(const struct sc_pattern *pat, struct vec3 p);
struct vec3 pattern_cosine_gradient(const struct sc_pattern *pat,
				    struct vec3 p);

/* pattern_map.c: blend maps and lists (pat->blend not NULL). */
struct rgbft pattern_blend_pigment(const struct sc_pigment *pig,
				   struct vec3 p,
				   const struct pattern_surface *s);
struct vec3 pattern_blend_normal(const struct sc_normal *nrm, struct vec3 p,
				 struct vec3 n, const struct pattern_surface *s);
/* slope_map's height for pattern value v (pat->slope not NULL). */
cs_real pattern_slope_height(const struct sc_pattern *pat, cs_real v);

/* A texture_map's (block pattern's, average's) plain textures at world
 * point p with their weights, which sum to 1; a plain texture is itself
 * with weight 1.  At most max, the rest dropped. */
#define PATTERN_MAX_LAYERS 32
struct pattern_layer {
	cs_real weight;
	const struct sc_texture *texture;
};
size_t pattern_texture_layers(const struct sc_texture *t, struct vec3 p,
			      struct pattern_layer *out, size_t max);
size_t pattern_texture_layers_on(const struct sc_texture *t, struct vec3 p,
				 const struct pattern_surface *s,
				 struct pattern_layer *out, size_t max);
/* The plain texture of the largest weight at p (the light pass's). */
const struct sc_texture *pattern_texture_at(const struct sc_texture *t,
					    struct vec3 p);
/* The blend of the plain textures' pigments at p. */
struct rgbft pattern_texture_colour(const struct sc_texture *t,
				    struct vec3 p);

#endif
