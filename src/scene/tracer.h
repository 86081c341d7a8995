/*
 * tracer: rays against one object while the scene is still being read,
 * for POV-Ray's trace(Object, A, B), its inside(Object, P) and the object
 * pattern.  The
 * evaluator (lang) asks; the
 * world of shapes that answers lives in accel, a later stage, so the
 * functions are declared here and defined in accel/tracer.c, as
 * geom/kinds.c defines scene/kind.h's sc_kind_of.
 */
#ifndef CSCENE_TRACER_H
#define CSCENE_TRACER_H

#include "cscene.h"

#include "base/vec.h"
#include "scene/scene.h"

struct sc_tracer;

/* A tracer of o (baked, in the scene arena, which must outlive it). */
struct sc_tracer *sc_tracer_new(const struct sc_object *o);
/* The first hit of the ray from org along dir (t > 0): its point and
 * unit normal (the surface's, outward, as POV-Ray's trace gives it);
 * false when it misses. */
bool sc_tracer_hit(const struct sc_tracer *t, struct vec3 org,
		   struct vec3 dir, struct vec3 *p, struct vec3 *n);
void sc_tracer_free(struct sc_tracer *t);

/* Whether world point p is inside o (baked), by o's own inside test. */
bool sc_object_inside(const struct sc_object *o, struct vec3 p);

/* The inside test of o (baked) built once, for the object pattern, which
 * asks it at every shaded point: safe on every thread.  The scene that
 * holds the pattern frees it (sc_scene_fini). */
struct sc_inside;
struct sc_inside *sc_inside_new(const struct sc_object *o);
bool sc_inside_test(const struct sc_inside *in, struct vec3 p);
void sc_inside_free(struct sc_inside *in);

#endif
