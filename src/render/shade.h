/*
 * shade: POV-Ray 3.7's finish, term by term (render/trace.cpp
 * ComputeDiffuseColour, ComputePhongColour, ComputeSpecularColour,
 * ComputeReflectivity, the metallic Fresnel approximation) and the interior
 * fade.  Pure functions of their arguments; colours are already in the
 * ray's mode (RGB or one wavelength).  Directions are unit vectors: d the
 * ray's (towards the surface), n the normal on the ray's side, l towards
 * the light.
 */
#ifndef CSCENE_SHADE_H
#define CSCENE_SHADE_H

#include "cscene.h"

#include "base/vec.h"
#include "render/colour.h"
#include "scene/scene.h"

/* Diffuse intensity: |n.l|^brilliance * diffuse * opacity (opacity is
 * 1 - filter - transmit of the pigment, POV-Ray 3.7's "att"); multiplies
 * pigment * light.  backside: the light is behind the surface, which
 * diffuse_back lights. */
cs_real shade_diffuse(const struct sc_finish *f, bool backside, cs_real cos_nl,
		      cs_real opacity);

/* Phong highlight intensity: phong * (r.l)^phong_size, r the mirrored d. */
cs_real shade_phong(const struct sc_finish *f, struct vec3 d, struct vec3 n,
		    struct vec3 l);

/* Specular (Blinn) highlight intensity: specular * (h.n)^(1/roughness),
 * h halfway between -d and l. */
cs_real shade_specular(const struct sc_finish *f, struct vec3 d, struct vec3 n,
		       struct vec3 l);

/* POV-Ray's empirical metallic Fresnel curve F at incidence cosine c, in
 * [0, 1]. */
cs_real shade_metallic_fresnel(cs_real cos_angle);

/* The colour of a highlight: the light's, or with metallic tinted towards
 * the pigment by (1 - F). */
struct col3 shade_highlight_colour(const struct sc_finish *f, cs_real cos_nl,
				   struct col3 pigment, struct col3 light);

/* Reflection colour of the finish at incidence cosine cos_i and the factor
 * by which the reflected ray's weight shrinks (for adc_bailout).  rmin and
 * rmax are reflection's colours in the ray's mode; fresnel_r is the
 * dielectric reflectance at the interface (used with fresnel on). */
struct col3 shade_reflectivity(const struct sc_finish *f, struct col3 rmin,
			       struct col3 rmax, cs_real cos_i,
			       cs_real fresnel_r, cs_real *weight_factor);

/* reflection { metallic }: the reflection tinted by the pigment. */
struct col3 shade_metallic_reflection(struct col3 reflec, cs_real cos_i,
				      struct col3 pigment);

/* Whether light fades inside this interior. */
bool shade_has_fade(const struct sc_interior *in);

/* The transmittance of distance d (may be infinite) inside in, POV-Ray
 * 3.7's fade: fade_colour + (1 - fade_colour)/(1 + (d/fade_distance)^fade_power),
 * or exp(-(1 - fade_colour) d/fade_distance) for fade_power >= 1000.
 * fade_colour is in the ray's mode. */
struct col3 shade_fade(const struct sc_interior *in, struct col3 fade_colour,
		       cs_real d);

/* A layered texture (tex->below not NULL) at world point p, composited
 * as POV-Ray 3.7 renders one, walking the layers from the top: each is
 * seen through the filter colours of the layers above it (the product of
 * their filter*rgb + transmit), with its opacity 1 - min(1, filter +
 * transmit); the walk stops where what passes falls to bailout.  *lit is
 * the sum of what each layer shows (the colour lit, opacity included),
 * *pass what passes all of them.  Every layer is lit with the top layer's
 * finish and normal (the evaluator warns when they differ). */
void shade_layers(const struct sc_texture *tex, struct vec3 p,
		  cs_real bailout, struct col3 *lit, struct col3 *pass);

/* POV-Ray's iridescence (ComputeIridColour): the factor per channel the
 * diffuse light of direction l (unit, towards the light) takes on a film
 * of the finish's thickness, seen along d, at the world point p;
 * wavelength is global_settings' irid_wavelength. */
struct col3 shade_irid(const struct sc_finish *f, struct rgbft wavelength,
		       struct vec3 l, struct vec3 d, struct vec3 n,
		       struct vec3 p);

#endif
