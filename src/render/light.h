/*
 * light: the geometry of POV-Ray's light sources, without shadows: the
 * direction and distance from a point to a light, POV-Ray's attenuation
 * (spotlight cone, cylinder beam, fade_distance/fade_power) and the sample
 * points of area lights.  The tracer adds shadows (trace.c).
 */
#ifndef CSCENE_LIGHT_H
#define CSCENE_LIGHT_H

#include "cscene.h"

#include "base/vec.h"
#include "scene/scene.h"

/* A light prepared for shading. */
struct light {
	const struct sc_light *sc;
	struct vec3 axis;	/* unit, location -> point_at */
	cs_real cos_radius, cos_falloff;	/* spotlight cone, as cosines */
	bool is_area;
	/* projected_through's object (light_through.h); NULL: none, or
	 * the light pass's lights */
	struct light_through *through;
};

void light_prepare(struct light *l, const struct sc_light *sc);

/* Unit direction *dir from p towards the light's centre moved by offset,
 * and the distance along it that a shadow ray must cover.  Point lights
 * and spotlights: the distance to that point.  Parallel and cylinder
 * lights: dir is the beam direction reversed and the distance is to the
 * plane through the light perpendicular to it (negative in front of it),
 * as POV-Ray's ComputeOneWhiteLightRay. */
void light_toward(const struct light *l, struct vec3 offset, struct vec3 p,
		  struct vec3 *dir, cs_real *distance);

/* POV-Ray's Attenuate_Light at p for the ray (dir, distance) from
 * light_toward: spotlight cone (tightness, then the cubic falloff from
 * radius to falloff), cylinder beam (zero outside falloff, behind the
 * light), then fade 2/(1 + (d/fade_distance)^fade_power). */
cs_real light_attenuation(const struct light *l, struct vec3 p, struct vec3 dir,
			  cs_real distance);

/* POV-Ray's cubic_spline: 0 below low, 1 from high on, (3-2x)x^2 between. */
cs_real light_cubic_spline(cs_real low, cs_real high, cs_real pos);

/* The area light's axes; with orient they are turned to face p (dir is
 * light_toward's direction to the centre) and both get axis1's length. */
void light_area_axes(const struct light *l, struct vec3 dir, struct vec3 *axis1,
		     struct vec3 *axis2);

/* Offset from the centre of grid point (u, v), 0 <= u < size1, already
 * jittered by the caller (u, v need not be integers), POV-Ray's layout:
 * the grid spans the axes from -1/2 to +1/2 corner to corner; circular
 * lights map the square grid onto a disc. */
struct vec3 light_area_offset(const struct light *l, struct vec3 axis1,
			      struct vec3 axis2, cs_real u, cs_real v);

/* Grid coordinates (*u, *v) for light_area_offset of point (i, j) of m1 x
 * m2 points standing for the light's size1 x size2 grid with jitter: the
 * eye pass's jittered grid spreads its points evenly over u in [-1/2,
 * size1 - 1/2), and these m1 m2 points do too, in Kensler's correlated
 * multi-jittered pattern, seeded by seed: one in each of the m1 x m2
 * cells, and one in each of the m1 m2 columns and rows, so a penumbra is
 * m1 m2 small steps along either axis, not a regular grid's m1 big ones.
 * The same arguments give the same points. */
void light_area_jittered(const struct sc_light *l, int i, int j, int m1,
			 int m2, unsigned seed, cs_real *u, cs_real *v);

#endif
