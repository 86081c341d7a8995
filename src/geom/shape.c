/*
 * shape.c: what every shape shares: building one from a scene object, and
 * the world-space intersection, inside test and bounds that go to the
 * kind's operations (struct shape_ops).  Rays go to shape space with the inverse transform and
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

void shape_init_common(struct shape *s, const struct shape_ops *ops,
		       const struct sc_object *obj)
{
	memset(s, 0, sizeof *s);
	s->ops = ops;
	s->obj = obj;
	s->inverse = obj->inverse;
	s->no_shadow = obj->no_shadow;
	s->has_xf = obj->has_xf && !xf_is_identity(&obj->xf);
	s->xf = s->has_xf ? obj->xf : xf_identity();
	/* a similarity scales lengths by the cube root of its determinant;
	 * for other transforms it is the mean, which is all a chart needs */
	s->uv_scale = s->has_xf ? cbrt(fabs(linear_det(&s->xf.fwd))) : 1;
}

void shape_init_csg(struct shape *s, enum csg_op op,
		    const struct sc_object *obj)
{
	shape_init_common(s, NULL, obj);
	s->csg = true;
	s->u.csg.op = op;
}

void shape_set_frame(struct shape *s, const struct xform *frame)
{
	s->xf = xf_then(*frame, s->xf);
	s->has_xf = true;
}

bool shape_init_primitive(struct shape *s, const struct sc_object *obj,
			  struct arena *arena)
{
	const struct sc_kind *k = sc_kind_of(obj->kind);
	if (!k)
		return false;
	shape_init_common(s, k->shape, obj);
	return k->shape->init(s, obj, arena);
}

bool shape_intersect_local(const struct shape *s, const struct geom_ray *ray,
			   struct geom_hit *h)
{
	if (s->csg)
		return csg_intersect(s, ray, h);
	struct geom_ray r = *ray;
	if (s->has_xf) {
		r.org = xf_point(&s->xf.inv, ray->org);
		r.dir = xf_dir(&s->xf.inv, ray->dir);
	}
	h->ns = v3(0, 0, 0);
	h->uv = (struct vec2){ 0, 0 };
	return s->ops->intersect(s, &r, h);
}

void shape_hit_finish(const struct shape *s, struct geom_hit *h)
{
	if (s->csg)
		return;
	if (s->ops->finish)
		s->ops->finish(s, h);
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

void shape_hit_chart(struct geom_hit *h)
{
	const struct shape *s = h->leaf;
	struct vec2 uv = s->ops->chart ? s->ops->chart(s, h) : h->uv;
	h->uv = (struct vec2){ uv.x * s->uv_scale, uv.y * s->uv_scale };
}

cs_real geom_turns_about_y(struct vec3 p)
{
	cs_real len = sqrt(p.x * p.x + p.z * p.z);
	if (!(len > 1e-10))
		return 0;
	cs_real theta = acos(fmax(-1.0, fmin(1.0, p.x / len)));
	if (p.z < 0)
		theta = 2 * CS_PI - theta;
	return theta / (2 * CS_PI);
}

struct vec2 shape_uv(const struct geom_hit *h)
{
	const struct shape *s = h->leaf;
	if (s->ops && s->ops->uv)
		return s->ops->uv(s, h);
	return (struct vec2){ h->p.x, h->p.y };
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

bool shape_inside(const struct shape *s, struct vec3 p)
{
	if (s->csg)
		return csg_inside(s, p);
	/* as POV-Ray: a surface with no inside stays so when inverted */
	if (!s->ops->inside)
		return false;
	if (s->has_xf)
		p = xf_point(&s->xf.inv, p);
	return s->ops->inside(s, p) != s->inverse;
}

bool shape_bounds(const struct shape *s, struct aabb *out)
{
	if (s->csg)
		return csg_bounds(s, out);
	if (s->inverse || !s->ops->bounds)
		return false;
	if (s->has_xf && s->ops->world_bounds)
		*out = s->ops->world_bounds(s);
	else if (s->has_xf)
		*out = xf_aabb(&s->xf.fwd, s->ops->bounds(s));
	else
		*out = s->ops->bounds(s);
	return true;
}

/* A box whose centre is further from the origin than this many times its
 * half size is far (geom_box_far): in world-space floats what it holds
 * would be rounded to more than 2^-21 of its size. */
#define FAR_FOR_SIZE 8

static cs_real largest_abs(struct vec3 a)
{
	return fmax(fabs(a.x), fmax(fabs(a.y), fabs(a.z)));
}

bool geom_box_far(struct aabb b)
{
	struct vec3 c = v3_scale(v3_add(b.lo, b.hi), 0.5);
	return largest_abs(c) > FAR_FOR_SIZE * 0.5 * largest_abs(v3_sub(b.hi, b.lo));
}

struct aabb geom_circle_box(struct vec3 c, struct vec3 n, cs_real r)
{
	struct vec3 e = v3(r * sqrt(fmax(0, 1 - n.x * n.x)),
			   r * sqrt(fmax(0, 1 - n.y * n.y)),
			   r * sqrt(fmax(0, 1 - n.z * n.z)));
	return (struct aabb){ v3_sub(c, e), v3_add(c, e) };
}

struct aabb geom_capped_box(struct vec3 a, struct vec3 b, cs_real ra,
			    cs_real rb)
{
	struct vec3 n = v3_normalize(v3_sub(b, a));
	return aabb_union(geom_circle_box(a, n, ra), geom_circle_box(b, n, rb));
}

struct aabb geom_points_box(const struct vec3 *p, size_t n)
{
	struct aabb b = aabb_empty();
	for (size_t i = 0; i < n; i++)
		b = aabb_add_point(b, p[i]);
	return b;
}

struct xform geom_axis_frame(struct vec3 base, struct vec3 axis)
{
	struct vec3 e1, e2;
	geom_basis(axis, &e1, &e2);
	struct xform f = xf_identity();
	struct vec3 cols[3] = { e1, e2, axis };
	for (int j = 0; j < 3; j++) {
		f.fwd.m[0][j] = cols[j].x, f.fwd.m[1][j] = cols[j].y;
		f.fwd.m[2][j] = cols[j].z;
		/* a rotation: the inverse is the transpose */
		f.inv.m[j][0] = cols[j].x, f.inv.m[j][1] = cols[j].y;
		f.inv.m[j][2] = cols[j].z;
	}
	f.fwd.m[0][3] = base.x, f.fwd.m[1][3] = base.y, f.fwd.m[2][3] = base.z;
	for (int i = 0; i < 3; i++)
		f.inv.m[i][3] = -(f.inv.m[i][0] * base.x + f.inv.m[i][1] * base.y +
				  f.inv.m[i][2] * base.z);
	return f;
}

void geom_basis(struct vec3 n, struct vec3 *e1, struct vec3 *e2)
{
	/* Duff et al., Building an Orthonormal Basis, Revisited (JCGT 2017) */
	cs_real sign = copysign(1.0, n.z);
	cs_real a = -1 / (sign + n.z), b = n.x * n.y * a;
	*e1 = v3(1 + sign * n.x * n.x * a, sign * b, -sign * n.x);
	*e2 = v3(b, sign + n.y * n.y * a, -n.y);
}
