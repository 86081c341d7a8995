/*
 * mesh.h: what the mesh kind (mesh.c) shares with accel/mesh_bvh.c, which
 * gives a mesh that is a solid, a CSG child or far from the origin a BVH
 * of its own.  geom holds that BVH only as an opaque pointer.
 */
#ifndef CSCENE_MESH_H
#define CSCENE_MESH_H

#include "cscene.h"

#include "geom/geom.h"

struct bvh;

struct mesh_data {
	const struct sc_mesh *mesh;
	struct bvh *bvh;	/* own BVH (accel/mesh_bvh.c); else NULL */
	bool solid;		/* inside_vector given */
	uint8_t *flip;		/* solid: face normal points in */
	struct vec3 inside_dir;	/* world space */
	/* own BVH of a far mesh: its corners are stored less this (the
	 * centre of the mesh's box), so that it keeps float precision of
	 * its size; else zero */
	struct vec3 centre;
};
_Static_assert(sizeof(struct mesh_data) <= SHAPE_DATA_BYTES, "room");

static inline struct mesh_data *mesh_data(const struct shape *s)
{
	return shape_data(s);
}

/* The operations of a mesh shape as mesh.c makes it (its faces, for the
 * world BVH); mesh_bvh.c starts from these. */
extern const struct shape_ops mesh_faces_shape;

/* World-space corners of face f of the mesh of o. */
void mesh_face_corners(const struct sc_object *o, size_t f, struct vec3 v[3]);
/* The centre an own BVH's corners are stored relative to: that of the
 * mesh's box when it is far (geom_box_far), else the origin (the corners,
 * and so the renders, are then as in world space: nothing to gain). */
struct vec3 mesh_centre(const struct sc_object *o);
/* Fills h (world) for a hit on face f at barycentrics (u, w): normals
 * (outward for solids), smooth normal, point, chart.  v are the corners
 * as stored, less the centre (which is added back to the point). */
void mesh_face_hit(const struct shape *s, size_t f, const struct vec3 v[3],
		   cs_real u, cs_real w, struct geom_hit *h);
/* The texture of face f (face textures resolved). */
const struct sc_texture *mesh_face_texture(const struct shape *s, size_t f);
/* The box of the world-space corners. */
struct aabb mesh_bounds(const struct shape *s);
/* uv_mapping's coordinates of a finished hit (mesh_uv.c). */
struct vec2 mesh_uv(const struct shape *s, const struct geom_hit *h);

#endif
