/*
 * shape.c: what every shape shares: building one from a scene object, and
 * the world-space intersection, inside test and bounds that dispatch to the
 * primitive files.  Rays go to shape space with the inverse transform and
 * are not renormalised (t is shared); normals come back with the inverse
 * transpose, and inverse shapes flip them.
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "geom/geom.h"

static cs_real linear_det(const struct mat34 *m)
{
	const cs_real(*a)[4] = m->m;
	return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
	       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
	       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

void shape_init_common(struct shape *s, enum shape_kind kind,
		       const struct sc_object *obj)
{
	memset(s, 0, sizeof *s);
	s->kind = kind;
	s->obj = obj;
	s->inverse = obj->inverse;
	s->no_shadow = obj->no_shadow;
	s->has_xf = obj->has_xf && !xf_is_identity(&obj->xf);
	s->xf = s->has_xf ? obj->xf : xf_identity();
	/* a similarity scales lengths by the cube root of its determinant;
	 * for other transforms it is the mean, which is all a chart needs */
	s->uv_scale = s->has_xf ? cbrt(fabs(linear_det(&s->xf.fwd))) : 1;
}

void shape_set_frame(struct shape *s, const struct xform *frame)
{
	s->xf = xf_then(*frame, s->xf);
	s->has_xf = true;
}

bool shape_init_primitive(struct shape *s, const struct sc_object *obj,
			  struct arena *arena)
{
	switch (obj->kind) {
	case OBJ_SPHERE: return sphere_init(s, obj);
	case OBJ_BOX: return box_init(s, obj);
	case OBJ_PLANE: return plane_init(s, obj);
	case OBJ_CYLINDER: return cylinder_init(s, obj);
	case OBJ_CONE: return cone_init(s, obj);
	case OBJ_DISC: return disc_init(s, obj);
	case OBJ_TORUS: return torus_init(s, obj);
	case OBJ_TRIANGLE: return triangle_init(s, obj);
	case OBJ_POLYGON: return polygon_init(s, obj, arena);
	case OBJ_PRISM: return prism_init(s, obj, arena);
	case OBJ_LATHE: return lathe_init(s, obj, arena);
	case OBJ_SOR: return sor_init(s, obj, arena);
	default: return false;
	}
}

static bool primitive_intersect(const struct shape *s,
				const struct geom_ray *r, struct geom_hit *h)
{
	switch (s->kind) {
	case SHAPE_SPHERE: return sphere_intersect(s, r, h);
	case SHAPE_BOX: return box_intersect(s, r, h);
	case SHAPE_PLANE: return plane_intersect(s, r, h);
	case SHAPE_CYLINDER:
	case SHAPE_CONE: return cone_intersect(s, r, h);
	case SHAPE_DISC: return disc_intersect(s, r, h);
	case SHAPE_TORUS: return torus_intersect(s, r, h);
	case SHAPE_TRIANGLE: return triangle_intersect(s, r, h);
	case SHAPE_POLYGON: return polygon_intersect(s, r, h);
	case SHAPE_MESH: return mesh_intersect(s, r, h);
	case SHAPE_PRISM: return prism_intersect(s, r, h);
	case SHAPE_LATHE: return lathe_intersect(s, r, h);
	case SHAPE_SOR: return sor_intersect(s, r, h);
	case SHAPE_CSG: break;
	}
	return false;
}

bool shape_intersect_local(const struct shape *s, const struct geom_ray *ray,
			   struct geom_hit *h)
{
	if (s->kind == SHAPE_CSG)
		return csg_intersect(s, ray, h);
	struct geom_ray r = *ray;
	if (s->has_xf) {
		r.org = xf_point(&s->xf.inv, ray->org);
		r.dir = xf_dir(&s->xf.inv, ray->dir);
	}
	h->ns = v3(0, 0, 0);
	h->uv = (struct vec2){ 0, 0 };
	return primitive_intersect(s, &r, h);
}

void shape_hit_finish(const struct shape *s, struct geom_hit *h)
{
	if (s->kind == SHAPE_CSG)
		return;
	if (s->kind == SHAPE_SPHERE)
		sphere_finish(s, h);
	else if (s->kind == SHAPE_BOX)
		box_finish(s, h);
	if (s->has_xf) {
		h->p = xf_point(&s->xf.fwd, h->p);
		h->n = xf_normal(&s->xf, h->n);
		h->ns = xf_normal(&s->xf, h->ns);
	}
	h->n = v3_normalize(h->n);
	h->ns = h->ns.x == 0 && h->ns.y == 0 && h->ns.z == 0 ?
		h->n : v3_normalize(h->ns);
	if (s->inverse) {
		h->n = v3_neg(h->n);
		h->ns = v3_neg(h->ns);
	}
	h->leaf = s;
}

/* The chart in shape-space lengths; the kinds that make it while they
 * intersect have left it in h->uv. */
static struct vec2 primitive_chart(const struct shape *s,
				   const struct geom_hit *h)
{
	switch (s->kind) {
	case SHAPE_SPHERE: return sphere_chart(s, h);
	case SHAPE_BOX: return box_chart(s, h);
	case SHAPE_PLANE: return plane_chart(s, h);
	case SHAPE_CYLINDER:
	case SHAPE_CONE: return cone_chart(s, h);
	case SHAPE_DISC: return disc_chart(s, h);
	case SHAPE_TORUS: return torus_chart(s, h);
	case SHAPE_POLYGON: return polygon_chart(s, h);
	case SHAPE_PRISM: return prism_chart(s, h);
	case SHAPE_LATHE: return lathe_chart(s, h);
	case SHAPE_SOR: return sor_chart(s, h);
	case SHAPE_TRIANGLE:
	case SHAPE_MESH:
	case SHAPE_CSG: break;
	}
	return h->uv;
}

void shape_hit_chart(struct geom_hit *h)
{
	const struct shape *s = h->leaf;
	struct vec2 uv = primitive_chart(s, h);
	h->uv = (struct vec2){ uv.x * s->uv_scale, uv.y * s->uv_scale };
}

bool shape_intersect(const struct shape *s, const struct geom_ray *ray,
		     struct geom_hit *h)
{
	if (!shape_intersect_local(s, ray, h))
		return false;
	shape_hit_finish(s, h);
	shape_hit_chart(h);
	return true;
}

/* Inside of the primitive itself in shape space; surfaces that enclose
 * nothing (triangles, polygons, meshes without inside_vector) have none. */
static bool primitive_inside(const struct shape *s, struct vec3 p)
{
	switch (s->kind) {
	case SHAPE_SPHERE: return sphere_inside(s, p);
	case SHAPE_BOX: return box_inside(s, p);
	case SHAPE_PLANE: return plane_inside(s, p);
	case SHAPE_CYLINDER:
	case SHAPE_CONE: return cone_inside(s, p);
	case SHAPE_DISC: return disc_inside(s, p);
	case SHAPE_TORUS: return torus_inside(s, p);
	case SHAPE_MESH: return mesh_inside(s, p);
	case SHAPE_PRISM: return prism_inside(s, p);
	case SHAPE_LATHE: return lathe_inside(s, p);
	case SHAPE_SOR: return sor_inside(s, p);
	case SHAPE_TRIANGLE:
	case SHAPE_POLYGON:
	case SHAPE_CSG: break;
	}
	return false;
}

static bool has_inside(const struct shape *s)
{
	return s->kind != SHAPE_TRIANGLE && s->kind != SHAPE_POLYGON &&
	       !(s->kind == SHAPE_MESH && !s->u.mesh.solid);
}

bool shape_inside(const struct shape *s, struct vec3 p)
{
	if (s->kind == SHAPE_CSG)
		return csg_inside(s, p);
	/* as POV-Ray: a surface with no inside stays so when inverted */
	if (!has_inside(s))
		return false;
	if (s->has_xf)
		p = xf_point(&s->xf.inv, p);
	return primitive_inside(s, p) != s->inverse;
}

static struct aabb primitive_bounds(const struct shape *s)
{
	switch (s->kind) {
	case SHAPE_SPHERE: return sphere_bounds(s);
	case SHAPE_BOX: return box_bounds(s);
	case SHAPE_CYLINDER:
	case SHAPE_CONE: return cone_bounds(s);
	case SHAPE_DISC: return disc_bounds(s);
	case SHAPE_TORUS: return torus_bounds(s);
	case SHAPE_TRIANGLE: return triangle_bounds(s);
	case SHAPE_POLYGON: return polygon_bounds(s);
	case SHAPE_PRISM: return prism_bounds(s);
	case SHAPE_LATHE: return lathe_bounds(s);
	case SHAPE_SOR: return sor_bounds(s);
	case SHAPE_MESH: {
		struct aabb b = aabb_empty();
		struct vec3 v[3];
		for (size_t f = 0; f < s->u.mesh.mesh->nfaces; f++) {
			mesh_face_corners(s->u.mesh.mesh, &s->obj->xf,
					  s->obj->has_xf, f, v);
			for (int k = 0; k < 3; k++)
				b = aabb_add_point(b, v[k]);
		}
		return b;
	}
	case SHAPE_PLANE:
	case SHAPE_CSG: break;
	}
	return aabb_empty();
}

/* The exact box of a transformed sphere (an ellipsoid). */
static struct aabb ellipsoid_bounds(const struct shape *s)
{
	struct vec3 c = xf_point(&s->xf.fwd, s->u.sphere.centre);
	cs_real e[3];
	for (int i = 0; i < 3; i++) {
		const cs_real *row = s->xf.fwd.m[i];
		e[i] = s->u.sphere.radius *
		       sqrt(row[0] * row[0] + row[1] * row[1] + row[2] * row[2]);
	}
	struct vec3 ext = v3(e[0], e[1], e[2]);
	return (struct aabb){ v3_sub(c, ext), v3_add(c, ext) };
}

bool shape_bounds(const struct shape *s, struct aabb *out)
{
	if (s->kind == SHAPE_CSG)
		return csg_bounds(s, out);
	if (s->inverse || s->kind == SHAPE_PLANE)
		return false;
	if (s->kind == SHAPE_SPHERE && s->has_xf)
		*out = ellipsoid_bounds(s);
	else if (s->has_xf)
		*out = xf_aabb(&s->xf.fwd, primitive_bounds(s));
	else
		*out = primitive_bounds(s);
	return true;
}

void geom_basis(struct vec3 n, struct vec3 *e1, struct vec3 *e2)
{
	/* Duff et al., Building an Orthonormal Basis, Revisited (JCGT 2017) */
	cs_real sign = copysign(1.0, n.z);
	cs_real a = -1 / (sign + n.z), b = n.x * n.y * a;
	*e1 = v3(1 + sign * n.x * n.x * a, sign * b, -sign * n.x);
	*e2 = v3(b, sign + n.y * n.y * a, -n.y);
}
