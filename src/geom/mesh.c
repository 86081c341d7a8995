/*
 * mesh.c: POV-Ray's mesh and mesh2 (one indexed form in the scene).  The
 * triangles live as float corners (what the BVH stores; a hit point is
 * rebuilt from those same corners so it lies on the surface that was
 * intersected).  Most meshes are flattened into the world's BVH by world.c;
 * a mesh that is a solid (inside_vector given), a CSG child, or small and
 * far from the origin keeps a BVH of its own, here, because its inside test
 * and CSG need all of its hits along a ray.
 *
 * An own BVH of a far mesh (mesh_far) holds the corners less the centre of
 * the mesh's box (in double, then rounded to float): in world space a mesh
 * 1 across at 1e5
 * would be quantised to float steps of 2^-7, relative to its centre it has
 * steps of its own size's.  Rays are moved by the same centre in double
 * before they meet the BVH (t does not change), and the point of a hit,
 * rebuilt on the relative corners, gets the centre back: its error is that
 * of the relative point plus the rounding of that one addition, a few ulps
 * of the mesh box's largest coordinate, the extent world.c gives it.
 *
 * Inside (POV-Ray): a point is inside when a ray from it along
 * inside_vector crosses the mesh an odd number of times.  The same rule
 * orients each face of a solid once at build time, so hit normals point
 * out of the solid whatever order the corners were given in.
 */
#include "cscene.h"

#include <math.h>

#include "accel/bvh.h"
#include "geom/geom.h"

/* Crossings closer than this (relative) count once: a ray through an edge
 * reports both triangles. */
#define SAME_CROSSING 1e-12

/* A mesh whose box centre is further from the origin than this many times
 * its half size (mesh_far) has its corners stored relative to that centre:
 * in world-space floats they would be rounded to more than 2^-21 of its
 * size. */
#define FAR_FOR_SIZE 8

void mesh_face_corners(const struct sc_mesh *m, const struct xform *xf,
		       bool has_xf, size_t f, struct vec3 v[3])
{
	for (int k = 0; k < 3; k++) {
		struct vec3 p = m->vertices[m->faces[f][k]];
		v[k] = has_xf ? xf_point(&xf->fwd, p) : p;
	}
}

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
	mesh_face_corners(&o->u.mesh, &o->xf, o->has_xf, f, v);
	for (int k = 0; k < 3; k++)
		v[k] = v3_sub(v[k], c);
	store_corners(t, v);
	t->id = id;
}

/* The box of the world-space corners of mesh or triangle o. */
static struct aabb corner_box(const struct sc_object *o)
{
	struct aabb b = aabb_empty();
	struct vec3 v[3];
	if (o->kind == OBJ_TRIANGLE) {
		for (int k = 0; k < 3; k++)
			b = aabb_add_point(b, o->has_xf ?
				xf_point(&o->xf.fwd, o->u.triangle.v[k]) :
				o->u.triangle.v[k]);
		return b;
	}
	for (size_t f = 0; f < o->u.mesh.nfaces; f++) {
		mesh_face_corners(&o->u.mesh, &o->xf, o->has_xf, f, v);
		for (int k = 0; k < 3; k++)
			b = aabb_add_point(b, v[k]);
	}
	return b;
}

static cs_real largest_abs(struct vec3 a)
{
	return fmax(fabs(a.x), fmax(fabs(a.y), fabs(a.z)));
}

static bool box_far(struct aabb b)
{
	struct vec3 c = v3_scale(v3_add(b.lo, b.hi), 0.5);
	return largest_abs(c) > FAR_FOR_SIZE * 0.5 * largest_abs(v3_sub(b.hi, b.lo));
}

bool mesh_far(const struct sc_object *o)
{
	struct aabb b = corner_box(o);
	return b.lo.x <= b.hi.x && box_far(b);
}

/* The centre an own BVH's corners are stored relative to: that of the
 * mesh's box when it is far, else the origin (the corners, and so the
 * renders, are then as in world space: nothing to gain). */
static struct vec3 mesh_centre(const struct sc_object *o)
{
	struct aabb b = corner_box(o);
	return box_far(b) ? v3_scale(v3_add(b.lo, b.hi), 0.5) : v3(0, 0, 0);
}

/* Number of distinct crossings of the ray from p along dir, skipping
 * face skip (or none when skip is SIZE_MAX); p relative to the centre. */
static size_t count_crossings(const struct bvh *b, struct vec3 p,
			      struct vec3 dir, size_t skip)
{
	struct bvh_ray r;
	struct bvh_hit h;
	size_t n = 0;
	cs_real last = -INFINITY, tmin = 0;
	for (;;) {
		bvh_ray_init(&r, p, dir, tmin, INFINITY);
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
	struct vec3 d = s->u.mesh.inside_dir;
	if (fabs(v3_dot(v3_normalize(n), d)) > 1e-3)
		return d;
	struct vec3 e = v3_normalize(v3(0.5773, 0.6123, 0.5402));
	return fabs(v3_dot(v3_normalize(n), e)) > 1e-3 ?
	       e : v3_normalize(v3_cross(n, d));
}

static void orient_faces(struct shape *s)
{
	const struct bvh *b = s->u.mesh.bvh;
	for (size_t f = 0; f < s->u.mesh.mesh->nfaces; f++) {
		/* the corners exactly as the BVH holds them (relative) */
		struct bvh_tri t;
		struct vec3 v[3];
		store_face_from(s->obj, f, s->u.mesh.centre, (uint32_t)f, &t);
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
		s->u.mesh.flip[f] = n_along_d != inside_behind;
	}
}

bool mesh_init_own(struct shape *s, const struct sc_object *o,
		   struct arena *arena)
{
	shape_init_common(s, SHAPE_MESH, o);
	const struct sc_mesh *m = &o->u.mesh;
	s->has_xf = false;
	s->xf = xf_identity();
	s->uv_scale = 1;
	s->u.mesh.mesh = m;
	if (m->nfaces == 0)
		return false;
	s->u.mesh.centre = mesh_centre(o);
	struct bvh_tri *tris = cs_malloc(sizeof *tris * m->nfaces);
	for (size_t f = 0; f < m->nfaces; f++)
		store_face_from(o, f, s->u.mesh.centre, (uint32_t)f, &tris[f]);
	s->u.mesh.bvh = bvh_build(tris, m->nfaces, NULL, NULL, 0);
	cs_free(tris);
	s->u.mesh.solid = m->has_inside_vector;
	if (s->u.mesh.solid) {
		struct vec3 d = o->has_xf ? xf_dir(&o->xf.fwd, m->inside_vector) :
			m->inside_vector;
		if (!(v3_dot(d, d) > 0))
			d = v3(0, 0, 1);
		/* nudged off the axes so that symmetric meshes do not put
		 * the probes exactly through edges */
		s->u.mesh.inside_dir = v3_normalize(
			v3_add(v3_normalize(d), v3(1.23e-4, 2.71e-4, -1.61e-4)));
		s->u.mesh.flip = ARENA_ARRAY(arena, uint8_t, m->nfaces);
		orient_faces(s);
	}
	return true;
}

void mesh_fini(struct shape *s)
{
	bvh_free(s->u.mesh.bvh);
	s->u.mesh.bvh = NULL;
}

void mesh_face_hit(const struct shape *s, size_t f, const struct vec3 v[3],
		   cs_real u, cs_real w, struct geom_hit *h)
{
	const struct sc_mesh *m = s->u.mesh.mesh;
	const struct sc_object *o = s->obj;
	struct vec3 normals[3];
	bool smooth = m->normals && m->face_normals;
	if (smooth) {
		for (int k = 0; k < 3; k++) {
			struct vec3 n = m->normals[m->face_normals[f][k]];
			normals[k] = o->has_xf ? xf_normal(&o->xf, n) : n;
		}
	}
	triangle_fill_hit(v, smooth ? normals : NULL, u, w, h);
	h->p = v3_add(h->p, s->u.mesh.centre);
	h->face = (uint32_t)f;
	if (!s->u.mesh.solid)
		return;
	struct vec3 ng = v3_normalize(v3_cross(v3_sub(v[1], v[0]),
					       v3_sub(v[2], v[0])));
	h->n = s->u.mesh.flip[f] ? v3_neg(ng) : ng;
	if (smooth && v3_dot(h->ns, h->n) < 0)
		h->ns = v3_neg(h->ns);
}

const struct sc_texture *mesh_face_texture(const struct shape *s, size_t f)
{
	const struct sc_mesh *m = s->u.mesh.mesh;
	if (m->face_texture && m->face_texture[f] >= 0 &&
	    (size_t)m->face_texture[f] < m->ntextures &&
	    m->textures[m->face_texture[f]])
		return m->textures[m->face_texture[f]];
	return s->obj->texture;
}

bool mesh_intersect(const struct shape *s, const struct geom_ray *r,
		    struct geom_hit *h)
{
	const struct bvh *b = s->u.mesh.bvh;
	struct bvh_ray br;
	struct bvh_hit bh;
	bvh_ray_init(&br, v3_sub(r->org, s->u.mesh.centre), r->dir, r->tmin,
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

bool mesh_inside(const struct shape *s, struct vec3 p)
{
	if (!s->u.mesh.solid)
		return false;
	return count_crossings(s->u.mesh.bvh, v3_sub(p, s->u.mesh.centre),
			       s->u.mesh.inside_dir, SIZE_MAX) % 2 == 1;
}
