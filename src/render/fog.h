/*
 * fog: POV-Ray 3.7's fog { } along a ray segment in the atmosphere
 * (ComputeFog): constant fog thins light as exp(-depth / distance), ground
 * fog by the density 1 / (1 + h^2) above fog_offset in units of fog_alt,
 * turbulence varies the depth; what the fog takes, its colour gives back.
 */
#ifndef CSCENE_FOG_H
#define CSCENE_FOG_H

#include "cscene.h"

#include "base/vec.h"
#include "scene/scene.h"

/* The light seen along a segment is sum + att * (the light behind it),
 * per RGB channel. */
struct fog_effect {
	cs_real att[3], sum[3];
};

/* The fogs of s on the segment from org along unit dir for depth (a
 * ray that leaves the scene: FOG_SKY_DEPTH). */
struct fog_effect fog_along(const struct sc_scene *s, struct vec3 org,
			    struct vec3 dir, cs_real depth);

/* How far a ray that hits nothing goes through the fog (POV-Ray's
 * BOUND_HUGE), far enough for every fog to hide the sky. */
#define FOG_SKY_DEPTH 2e10

#endif
