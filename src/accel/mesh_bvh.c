/*
 * mesh_bvh.c: a mesh's own BVH, for a mesh that is a solid (inside_vector
 * given), a CSG child, or small and far from the origin: its inside test
 * and CSG need all of its hits along a ray, which the world BVH does not
 * give.  The mesh shape (geom/mesh.c) holds it as an opaque pointer; the
 * operations here replace its faces-only ones.
 *
 * An own BVH of a far mesh (geom_box_far) holds the corners less the
 * centre of the mesh's box (in double, then rounded to float): in world
 * space a mesh 1 across at 1e5 would be quantised to float steps of 2^-7,
 * relative to its centre it has steps of its own size's.  Rays are moved
 * by the same centre in double before they meet the BVH (t does not
 * change), and the point of a hit, rebuilt on the relative corners, gets
 * the centre back: its error is that of the relative point plus the
 * rounding of that one addition, a few ulps of the mesh box's largest
 * coordinate, the extent world.c gives it.
 *
 * Inside (POV-Ray): a point is inside when a ray from it along
 * inside_vector crosses the mesh an odd number of times.  The same rule
 * orients each face of a solid once at build time, so hit normals point
 * out of the solid whatever order the corners were given in.
 */
#include "cscene.h"

#include <math.h>

#include "accel/bvh.h"
#include "accel/mesh_bvh.h"
#include "geom/mesh.h"

/* Crossings closer than this (relative) count once: a ray through an edge
 * reports both triangles. */
#define SAME_CROSSING 1e-12

static void store_corners(struct bvh_tri *t, const struct vec3 v[3])
{
	float *dst[3] = { t->v0, t->v1, t->v2 };
	for (int k = 0; k < 3; k++) {
		dst[k][0] = (float)v[k].x;
		dst[k][1] = (float)v[k].y;
		dst[k][2] = (float)v[k].z;
	}
}

/* Face f less centre c as a BVH triangle with the given id. */
static void store_face_from(const struct sc_object *o, size_t f,
			    struct vec3 c, uint32_t id, struct bvh_tri *t)
{
	struct vec3 v[3];
	mesh_face_corners(o, f, v);
	for (int k = 0; k < 3; k++)
		v[k] = v3_sub(v[k], c);
	store_corners(t, v);
	t->id = id;
}

/* Number of distinct crossings of the ray from p along dir, skipping
 * face skip (or none when skip is SIZE_MAX); p relative to the centre. */
static size_t count_crossings(const struct bvh *b, struct vec3 p,
			      struct vec3 dir, size_t skip)
{
	struct bvh_ray r;
	struct bvh_hit h;
	size_t n = 0;
	cs_real last = -HUGE_VAL, tmin = 0;
	for (;;) {
		bvh_ray_init(&r, p, dir, tmin, HUGE_VAL);
		if (!bvh_intersect(b, &r, &h, NULL, NULL))
			return n;
		tmin = h.t;
		if ((h.id & BVH_ID_MASK) == skip)
			continue;
		if (h.t - last > SAME_CROSSING * fmax(1.0, fabs(h.t)))
			n++;
		last = h.t;
	}
}

/* A direction for face normal n: inside_vector unless it runs along the
 * face, then a fixed skew one (any direction gives the same answer for a
 * closed mesh). */
static struct vec3 probe_dir(const struct shape *s, struct vec3 n)
{
	struct vec3 d = mesh_data(s)->inside_dir;
	if (fabs(v3_dot(v3_normalize(n), d)) > 1e-3)
		return d;
	struct vec3 e = v3_normalize(v3(0.5773, 0.6123, 0.5402));
	return fabs(v3_dot(v3_normalize(n), e)) > 1e-3 ?
	       e : v3_normalize(v3_cross(n, d));
}

static void orient_faces(struct shape *s)
{
	const struct bvh *b = mesh_data(s)->bvh;
	for (size_t f = 0; f < mesh_data(s)->mesh->nfaces; f++) {
		/* the corners exactly as the BVH holds them (relative) */
		struct bvh_tri t;
		struct vec3 v[3];
		store_face_from(s->obj, f, mesh_data(s)->centre, (uint32_t)f, &t);
		bvh_tri_corners(&t, v);
		struct vec3 n = v3_cross(v3_sub(v[1], v[0]), v3_sub(v[2], v[0]));
		if (!(v3_dot(n, n) > 0))
			continue;
		struct vec3 c = v3_scale(v3_add(v3_add(v[0], v[1]), v[2]), 1.0 / 3);
		struct vec3 d = probe_dir(s, n);
		/* just behind the face (against d) a point sees one crossing
		 * more than just in front: the inside is behind when that
		 * count, k + 1, is odd */
		bool inside_behind = count_crossings(b, c, d, f) % 2 == 0;
		bool n_along_d = v3_dot(n, d) > 0;
		mesh_data(s)->flip[f] = n_along_d != inside_behind;
	}
}

static bool mesh_intersect(const struct shape *s, const struct geom_ray *r,
			   struct geom_hit *h)
{
	const struct bvh *b = mesh_data(s)->bvh;
	struct bvh_ray br;
	struct bvh_hit bh;
	bvh_ray_init(&br, v3_sub(r->org, mesh_data(s)->centre), r->dir, r->tmin,
		     r->tmax);
	if (!bvh_intersect(b, &br, &bh, NULL, NULL))
		return false;
	struct vec3 v[3];
	struct bvh_tri t;
	bvh_item(b, bh.item, &t);
	bvh_tri_corners(&t, v);
	h->t = bh.t;
	mesh_face_hit(s, bh.id & BVH_ID_MASK, v, bh.u, bh.v, h);
	return true;
}

static bool mesh_inside(const struct shape *s, struct vec3 p)
{
	if (!mesh_data(s)->solid)
		return false;
	return count_crossings(mesh_data(s)->bvh, v3_sub(p, mesh_data(s)->centre),
			       mesh_data(s)->inside_dir, SIZE_MAX) % 2 == 1;
}
/* A mesh with its own BVH: all its hits along a ray; an inside only when
 * it is a solid (a surface with no inside stays so when inverted). */
static const struct shape_ops surface_shape = {
	.intersect = mesh_intersect,
	.bounds = mesh_bounds,
	.face_hit = mesh_face_hit,
	.face_texture = mesh_face_texture,
	.uv = mesh_uv,
};

static const struct shape_ops solid_shape = {
	.intersect = mesh_intersect,
	.inside = mesh_inside,
	.bounds = mesh_bounds,
	.face_hit = mesh_face_hit,
	.face_texture = mesh_face_texture,
	.uv = mesh_uv,
};

bool mesh_bvh_init(struct shape *s, const struct sc_object *o,
		   struct arena *arena)
{
	const struct sc_mesh *m = &o->u.mesh;
	if (!shape_init_primitive(s, o, arena) || m->nfaces == 0)
		return false;
	mesh_data(s)->centre = mesh_centre(o);
	struct bvh_tri *tris = cs_malloc(sizeof *tris * m->nfaces);
	for (size_t f = 0; f < m->nfaces; f++)
		store_face_from(o, f, mesh_data(s)->centre, (uint32_t)f, &tris[f]);
	mesh_data(s)->bvh = bvh_build(tris, m->nfaces, NULL, NULL, 0);
	cs_free(tris);
	mesh_data(s)->solid = m->has_inside_vector;
	s->ops = mesh_data(s)->solid ? &solid_shape : &surface_shape;
	if (mesh_data(s)->solid) {
		struct vec3 d = o->has_xf ? xf_dir(&o->xf.fwd, m->inside_vector) :
			m->inside_vector;
		if (!(v3_dot(d, d) > 0))
			d = v3(0, 0, 1);
		/* nudged off the axes so that symmetric meshes do not put
		 * the probes exactly through edges */
		mesh_data(s)->inside_dir = v3_normalize(
			v3_add(v3_normalize(d), v3(1.23e-4, 2.71e-4, -1.61e-4)));
		mesh_data(s)->flip = ARENA_ARRAY(arena, uint8_t, m->nfaces);
		orient_faces(s);
	}
	return true;
}

void mesh_bvh_fini(struct shape *s)
{
	bvh_free(mesh_data(s)->bvh);
	mesh_data(s)->bvh = NULL;
}

const struct bvh *mesh_bvh_of(const struct shape *s)
{
	return mesh_data(s)->bvh;
}
