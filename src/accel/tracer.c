/*
 * tracer.c: scene/tracer.h's rays against one object, for trace() while
 * the scene is read: a world of that one object, built once per object
 * (the evaluator keeps the last one, as scripts trace one object many
 * times); inside() needs only the object's shape (accel/world.h), which
 * the object pattern builds once and keeps (sc_inside).
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "accel/world.h"
#include "base/alloc.h"
#include "geom/geom.h"
#include "scene/tracer.h"

struct sc_tracer {
	struct sc_scene scene;		/* the object alone */
	struct sc_object *objects[1];
	struct world *world;
};

struct sc_tracer *sc_tracer_new(const struct sc_object *o)
{
	struct sc_tracer *t = cs_malloc(sizeof *t);
	memset(t, 0, sizeof *t);
	t->objects[0] = (struct sc_object *)o;
	t->scene.objects = t->objects;
	t->scene.nobjects = 1;
	struct world_stats stats;
	t->world = world_build(&t->scene, &stats);
	return t;
}

bool sc_tracer_hit(const struct sc_tracer *t, struct vec3 org,
		   struct vec3 dir, struct vec3 *p, struct vec3 *n)
{
	struct ray r = { org, dir, 0, HUGE_VAL, 0 };
	struct hit h;
	if (!(v3_dot(dir, dir) > 0) || !world_intersect_nochart(t->world, &r, &h))
		return false;
	*p = h.p;
	/* the surface's own normal, as POV-Ray's trace gives it: outward
	 * also where the ray starts inside (a lens the mesh_camera macros
	 * trace from its centre) */
	*n = v3_dot(h.ns, h.ns) > 0 ? h.ns : h.ng;
	return true;
}

bool sc_object_inside(const struct sc_object *o, struct vec3 p)
{
	return world_object_inside(o, p);
}

struct sc_inside {
	struct world *world;
	const struct shape *shape;	/* NULL: nothing is inside */
};

struct sc_inside *sc_inside_new(const struct sc_object *o)
{
	struct sc_inside *in = cs_malloc(sizeof *in);
	in->world = world_build_shape(o, &in->shape);
	return in;
}

bool sc_inside_test(const struct sc_inside *in, struct vec3 p)
{
	return in->shape && shape_inside(in->shape, p);
}

void sc_inside_free(struct sc_inside *in)
{
	if (!in)
		return;
	world_free(in->world);
	cs_free(in);
}

void sc_tracer_free(struct sc_tracer *t)
{
	if (!t)
		return;
	world_free(t->world);
	cs_free(t);
}
