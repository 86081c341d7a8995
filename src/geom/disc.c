/*
 * disc.c: POV-Ray's disc { centre, normal, radius [, hole_radius] }, in a
 * frame where it lies in z = 0 with its normal along +z.  As in POV-Ray its
 * inside is the half-space below it, which only matters in CSG.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

bool disc_init(struct shape *s, const struct sc_object *o)
{
	shape_init_common(s, SHAPE_DISC, o);
	cs_real len = v3_length(o->u.disc.normal);
	cs_real radius = fabs(o->u.disc.radius), hole = fabs(o->u.disc.hole_radius);
	if (!(len > 0) || !(radius > hole))
		return false;
	struct xform f = cone_frame(o->u.disc.centre,
				    v3_scale(o->u.disc.normal, 1 / len));
	shape_set_frame(s, &f);
	s->u.disc.radius = radius;
	s->u.disc.hole = hole;
	return true;
}

bool disc_intersect(const struct shape *s, const struct geom_ray *r,
		    struct geom_hit *h)
{
	if (r->dir.z == 0)
		return false;
	cs_real t = -r->org.z / r->dir.z;
	if (!(t > r->tmin && t < r->tmax))
		return false;
	cs_real x = r->org.x + t * r->dir.x, y = r->org.y + t * r->dir.y;
	cs_real q = x * x + y * y, radius = s->u.disc.radius;
	cs_real hole = s->u.disc.hole;
	if (q > radius * radius || q < hole * hole)
		return false;
	h->t = t;
	h->p = v3(x, y, 0);
	h->n = v3(0, 0, 1);
	h->face = 0;
	h->local = h->p;
	return true;
}

struct vec2 disc_chart(const struct shape *s, const struct geom_hit *h)
{
	(void)s;
	return (struct vec2){ h->local.x, h->local.y };
}

bool disc_inside(const struct shape *s, struct vec3 p)
{
	(void)s;
	return p.z < 0;
}

struct aabb disc_bounds(const struct shape *s)
{
	cs_real r = s->u.disc.radius;
	return (struct aabb){ v3(-r, -r, 0), v3(r, r, 0) };
}
