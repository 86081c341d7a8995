/*
 * rainbow: POV-Ray 3.7's rainbow { } on a ray outside solids (its
 * ComputeRainbow): where the ray's angle to the antisolar direction falls
 * in a bow's width, and its angle from the bow's up inside the arc, the
 * colour_map at that place in the width covers what the ray sees, more the
 * farther that is; the rainbows a ray meets are averaged.
 */
#ifndef CSCENE_RAINBOW_H
#define CSCENE_RAINBOW_H

#include "cscene.h"

#include "base/vec.h"
#include "render/fog.h"
#include "render/sampler.h"
#include "scene/scene.h"

/* The rainbows of s seen along unit dir over what is depth away (a ray
 * that leaves the scene: FOG_SKY_DEPTH), in fog.h's terms (sum + att *
 * the light behind); false when the ray meets none, *e unchanged.  smp
 * draws the jitter (NULL: none). */
bool rainbow_along(const struct sc_scene *s, struct vec3 dir, cs_real depth,
		   struct sampler *smp, struct fog_effect *e);

#endif
