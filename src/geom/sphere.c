/*
 * sphere.c: POV-Ray's sphere { centre, radius }, intersected analytically
 * with the cancellation-free quadratic of Haines et al. (Precision
 * Improvements for Ray/Sphere Intersection, Ray Tracing Gems ch. 7): the
 * discriminant comes from the ray's perpendicular distance to the centre,
 * not from the difference of two large squares.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

bool sphere_init(struct shape *s, const struct sc_object *o)
{
	shape_init_common(s, SHAPE_SPHERE, o);
	s->u.sphere.centre = o->u.sphere.centre;
	s->u.sphere.radius = fabs(o->u.sphere.radius);
	return s->u.sphere.radius > 0;
}

/* The two roots t0 <= t1 of |org + t dir - c| = r; false: the ray misses. */
static bool sphere_roots(struct vec3 f, struct vec3 d, cs_real r, cs_real *t0,
			 cs_real *t1)
{
	cs_real a = v3_dot(d, d);
	if (!(a > 0))
		return false;
	cs_real b = -v3_dot(f, d);
	struct vec3 l = v3_madd(f, d, b / a);	/* f's part across the ray */
	cs_real disc = a * (r * r - v3_dot(l, l));
	if (disc < 0)
		return false;
	cs_real q = b + copysign(sqrt(disc), b);
	cs_real c = v3_dot(f, f) - r * r;
	cs_real ta = q / a, tb = q != 0 ? c / q : 0;
	*t0 = fmin(ta, tb);
	*t1 = fmax(ta, tb);
	return true;
}

bool sphere_intersect(const struct shape *s, const struct geom_ray *r,
		      struct geom_hit *h)
{
	struct vec3 c = s->u.sphere.centre;
	cs_real radius = s->u.sphere.radius, t0, t1, t;
	struct vec3 f = v3_sub(r->org, c);
	if (!sphere_roots(f, r->dir, radius, &t0, &t1))
		return false;
	if (t0 > r->tmin && t0 < r->tmax)
		t = t0;
	else if (t1 > r->tmin && t1 < r->tmax)
		t = t1;
	else
		return false;
	h->t = t;
	h->face = 0;
	h->local = v3_madd(f, r->dir, t);
	return true;
}

/* The normal's root and the point, only for the hit that is kept. */
void sphere_finish(const struct shape *s, struct geom_hit *h)
{
	struct vec3 n = v3_normalize(h->local);
	h->n = n;
	h->p = v3_madd(s->u.sphere.centre, n, s->u.sphere.radius);
	h->local = n;
}

/* Longitude and colatitude, times the radius. */
struct vec2 sphere_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 n = h->local;
	cs_real radius = s->u.sphere.radius;
	return (struct vec2){ atan2(n.z, n.x) * radius,
			      acos(fmax(-1.0, fmin(1.0, n.y))) * radius };
}

bool sphere_inside(const struct shape *s, struct vec3 p)
{
	struct vec3 f = v3_sub(p, s->u.sphere.centre);
	return v3_dot(f, f) < s->u.sphere.radius * s->u.sphere.radius;
}

struct aabb sphere_bounds(const struct shape *s)
{
	cs_real r = s->u.sphere.radius;
	struct vec3 e = v3(r, r, r);
	return (struct aabb){ v3_sub(s->u.sphere.centre, e),
			      v3_add(s->u.sphere.centre, e) };
}
