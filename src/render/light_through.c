/*
 * light_through.c: projected_through (light_through.h), the object in a
 * world of its own, built from a scene holding only it.
 */
#include "cscene.h"

#include <math.h>

#include "accel/world.h"
#include "base/alloc.h"
#include "render/light_through.h"

/* POV-Ray's SMALL_TOLERANCE */
#define THROUGH_TOLERANCE 1e-3

struct light_through {
	struct sc_scene scene;		/* the object alone; the world's */
	struct sc_object *objects[1];
	struct world *world;
};

struct light_through *light_through_build(struct sc_object *object)
{
	struct light_through *lt = cs_calloc(1, sizeof *lt);
	lt->objects[0] = object;
	lt->scene.objects = lt->objects;
	lt->scene.nobjects = 1;
	lt->world = world_build(&lt->scene, NULL);
	return lt;
}

void light_through_free(struct light_through *lt)
{
	if (!lt)
		return;
	world_free(lt->world);
	cs_free(lt);
}

cs_real light_through_clip(const struct light_through *lt, struct vec3 org,
			   struct vec3 dir, cs_real dist)
{
	struct ray q = { org, dir, 0, isfinite(dist) ? dist : (cs_real)INFINITY, 0 };
	struct hit h;
	if (!world_intersect_nochart(lt->world, &q, &h))
		return -1;
	return fmax(0, h.t - THROUGH_TOLERANCE);
}
