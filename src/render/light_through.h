/*
 * light_through: a light's projected_through { OBJECT }, POV-Ray 3.7's
 * (TracePointLightShadowRay): the light reaches a point only along a
 * shadow ray that meets the object before the light, and only what lies
 * between the point and that meeting can shadow it, so the object itself
 * (or a copy of it in the scene) does not.  The object is traced in a
 * world of its own; the light pass does not see it.
 */
#ifndef CSCENE_LIGHT_THROUGH_H
#define CSCENE_LIGHT_THROUGH_H

#include "cscene.h"

#include "base/vec.h"
#include "scene/scene.h"

struct light_through;

/* The object's world (the object must outlive it). */
struct light_through *light_through_build(struct sc_object *object);
void light_through_free(struct light_through *lt);

/* How far along the shadow ray from org along unit dir, dist long, the
 * light may be blocked: up to the ray's first meeting with the object,
 * less POV-Ray's SMALL_TOLERANCE; negative when it meets it nowhere before
 * the light (no light arrives). */
cs_real light_through_clip(const struct light_through *lt, struct vec3 org,
			   struct vec3 dir, cs_real dist);

#endif
