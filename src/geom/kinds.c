/*
 * kinds.c: the one table of primitive kinds (scene/kind.h).  A new
 * primitive is a file NAME.c in this folder defining
 * `const struct sc_kind NAME_kind` (its block's parameters, boxes, dump,
 * export and struct shape_ops), its data in scene/scene.h's object union,
 * its keyword in lang/keywords.def, and one row here.  Blocks spelt two
 * ways (triangle and smooth_triangle, mesh and mesh2) have a row each; the
 * first row of a kind is the one sc_kind_of gives.
 */
#include "cscene.h"

#include <string.h>

#include "scene/kind.h"

#define KINDS(X) \
	X(sphere) X(box) X(plane) X(cylinder) X(cone) X(disc) X(torus) \
	X(triangle) X(smooth_triangle) X(polygon) X(mesh) X(mesh2) \
	X(prism) X(lathe) X(sor) \
	X(poly) X(cubic) X(quartic) X(quadric) X(text) \
	X(superellipsoid) X(isosurface) X(parametric) X(height_field) X(blob) \
	X(bicubic_patch) X(julia_fractal) \
	X(sphere_sweep) X(lemon) X(ovus)

/* each defined in its own file, and named only here */
#define DECLARE(name) extern const struct sc_kind name##_kind;
KINDS(DECLARE)
#undef DECLARE

#define ROW(name) &name##_kind,
static const struct sc_kind *const kinds[] = { KINDS(ROW) };
#undef ROW

#define NKINDS (sizeof kinds / sizeof kinds[0])

const struct sc_kind *sc_kind_of(enum sc_object_kind kind)
{
	for (size_t i = 0; i < NKINDS; i++)
		if (kinds[i]->kind == kind)
			return kinds[i];
	return NULL;
}

const struct sc_kind *sc_kind_at(size_t i)
{
	return i < NKINDS ? kinds[i] : NULL;
}

const struct sc_kind *sc_kind_named(const char *name)
{
	for (size_t i = 0; i < NKINDS; i++)
		if (strcmp(kinds[i]->name, name) == 0)
			return kinds[i];
	return NULL;
}
