/*
 * query: questions about the scene model asked by several stages before
 * the world is built — which objects cast caustics (the light pass, the
 * POV-Ray export's photon targets, the benchmarks' light tracer) and a
 * conservative world-space box of an object (what their rays aim at).
 * One answer for all of them, so they cannot drift apart.
 */
#ifndef CSCENE_QUERY_H
#define CSCENE_QUERY_H

#include "cscene.h"

#include "base/vec.h"
#include "scene/scene.h"

bool sc_is_csg(const struct sc_object *o);
/* photons { target } on o or anywhere below it. */
bool sc_any_photon_target(const struct sc_object *o);
/* The material rule for scenes without photons { target }: o reflects,
 * or refracts through an interior that bends light under a pigment that
 * lets light through (caustics.h). */
bool sc_is_specular(const struct sc_object *o);
/* Its refracting half: an interior that bends light, a pigment that lets
 * light through. */
bool sc_refracts(const struct sc_object *o);

/* A box holding o in world space (spline shapes with a margin, since
 * their curves may bulge past their points); infinite on every side for
 * unbounded objects (planes, inverse objects, an intersection with none
 * of its children bounded). */
struct aabb sc_object_bounds(const struct sc_object *o);
bool sc_bounds_finite(struct aabb b);

#endif
