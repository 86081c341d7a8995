/*
 * plane.c: POV-Ray's plane { normal, distance }: the surface
 * dot(p, n/|n|) = distance, with the solid on the side the normal points
 * away from.  Unbounded, so the world keeps planes out of the BVH.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

bool plane_init(struct shape *s, const struct sc_object *o)
{
	shape_init_common(s, SHAPE_PLANE, o);
	cs_real len = v3_length(o->u.plane.normal);
	if (!(len > 0))
		return false;
	s->u.plane.normal = v3_scale(o->u.plane.normal, 1 / len);
	s->u.plane.d = o->u.plane.distance;
	return true;
}

bool plane_intersect(const struct shape *s, const struct geom_ray *r,
		     struct geom_hit *h)
{
	struct vec3 n = s->u.plane.normal;
	cs_real denom = v3_dot(r->dir, n);
	if (denom == 0)
		return false;
	cs_real t = (s->u.plane.d - v3_dot(r->org, n)) / denom;
	if (!(t > r->tmin && t < r->tmax))
		return false;
	struct vec3 p = v3_madd(r->org, r->dir, t);
	/* onto the plane: the error left is relative to |p| */
	p = v3_madd(p, n, s->u.plane.d - v3_dot(p, n));
	h->t = t;
	h->p = p;
	h->n = n;
	h->face = 0;
	h->local = p;
	return true;
}

/* Coordinates along a basis of the plane. */
struct vec2 plane_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 e1, e2;
	geom_basis(s->u.plane.normal, &e1, &e2);
	return (struct vec2){ v3_dot(h->local, e1), v3_dot(h->local, e2) };
}

bool plane_inside(const struct shape *s, struct vec3 p)
{
	return v3_dot(p, s->u.plane.normal) < s->u.plane.d;
}
