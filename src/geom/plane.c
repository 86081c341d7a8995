/*
 * plane.c: POV-Ray's plane { normal, distance }: the surface
 * dot(p, n/|n|) = distance, with the solid on the side the normal points
 * away from.  Unbounded, so the world keeps planes out of the BVH.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

struct plane_data {
	struct vec3 normal;	/* unit */
	cs_real d;
};
_Static_assert(sizeof(struct plane_data) <= SHAPE_DATA_BYTES, "room");

static struct plane_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

/* plane { NORMAL, D }: POV-Ray normalises the normal; the plane is
 * dot(p, normal) = D. */
static void plane_read(struct sc_reader *r, struct sc_object *o)
{
	struct vec3 n = r->vector(r, "normal expected");
	o->u.plane.normal = r->unit(r, n, "normal");
	o->u.plane.distance = r->real(r, "distance expected after the normal");
}

static void plane_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "normal ");
	w->vec3(w, o->u.plane.normal);
	w->text(w, " distance ");
	w->num(w, o->u.plane.distance);
	w->end_line(w);
}

static void plane_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "plane { ");
	w->vec3(w, o->u.plane.normal);
	w->text(w, ", ");
	w->num(w, o->u.plane.distance);
	w->end_line(w);
	w->nest(w, 1);
}

/* ---------------------------------------------------------- geometry */

static bool plane_init(struct shape *s, const struct sc_object *o,
		       struct arena *arena)
{
	(void)arena;
	cs_real len = v3_length(o->u.plane.normal);
	if (!(len > 0))
		return false;
	data(s)->normal = v3_scale(o->u.plane.normal, 1 / len);
	data(s)->d = o->u.plane.distance;
	return true;
}

static bool plane_intersect(const struct shape *s, const struct geom_ray *r,
			    struct geom_hit *h)
{
	struct vec3 n = data(s)->normal;
	cs_real denom = v3_dot(r->dir, n);
	if (denom == 0)
		return false;
	cs_real t = (data(s)->d - v3_dot(r->org, n)) / denom;
	if (!(t > r->tmin && t < r->tmax))
		return false;
	struct vec3 p = v3_madd(r->org, r->dir, t);
	/* onto the plane: the error left is relative to |p| */
	p = v3_madd(p, n, data(s)->d - v3_dot(p, n));
	h->t = t;
	h->p = p;
	h->n = n;
	h->face = 0;
	h->local = p;
	return true;
}

/* Coordinates along a basis of the plane. */
static struct vec2 plane_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 e1, e2;
	geom_basis(data(s)->normal, &e1, &e2);
	return (struct vec2){ v3_dot(h->local, e1), v3_dot(h->local, e2) };
}

static bool plane_inside(const struct shape *s, struct vec3 p)
{
	return v3_dot(p, data(s)->normal) < data(s)->d;
}

/* A hit's numbers are as large as the plane's distance from the origin. */
static cs_real plane_magnitude(const struct shape *s)
{
	return fabs(data(s)->d);
}

static const struct shape_ops plane_shape = {
	.init = plane_init,
	.intersect = plane_intersect,
	.chart = plane_chart,
	.inside = plane_inside,
	.magnitude = plane_magnitude,
};

/* unbounded: no extent */
const struct sc_kind plane_kind = {
	.name = "plane",
	.kind = OBJ_PLANE,
	.read = plane_read,
	.dump = plane_dump,
	.export_pov = plane_export,
	.shape = &plane_shape,
};
