/*
 * mesh_bvh: a mesh's own BVH (mesh_bvh.c), for meshes that are solids, CSG
 * children or far from the origin; the mesh shape holds it opaquely.
 */
#ifndef CSCENE_MESH_BVH_H
#define CSCENE_MESH_BVH_H

#include "cscene.h"

#include "base/alloc.h"
#include "geom/geom.h"

struct bvh;

/* Makes s the mesh o with a BVH of its own (flips in arena); false when it
 * has no faces.  The BVH is on the heap: mesh_bvh_fini frees it. */
bool mesh_bvh_init(struct shape *s, const struct sc_object *o,
		   struct arena *arena);
void mesh_bvh_fini(struct shape *s);
const struct bvh *mesh_bvh_of(const struct shape *s);

#endif
