/*
 * disc.c: POV-Ray's disc { centre, normal, radius [, hole_radius] }, in a
 * frame where it lies in z = 0 with its normal along +z.  As in POV-Ray its
 * inside is the half-space below it, which only matters in CSG.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

/* the plane z = 0, normal +z */
struct disc_data {
	cs_real radius, hole;
};
_Static_assert(sizeof(struct disc_data) <= SHAPE_DATA_BYTES, "room");

static struct disc_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

static void disc_read(struct sc_reader *r, struct sc_object *o)
{
	o->u.disc.centre = r->vector(r, "centre expected");
	struct vec3 n = r->vector(r, "normal expected after the centre");
	o->u.disc.normal = r->unit(r, n, "normal");
	o->u.disc.radius = r->real(r, "radius expected after the normal");
	o->u.disc.hole_radius = r->opt_real(r, 0);
}

static bool disc_extent(const struct sc_object *o, struct aabb *out)
{
	*out = geom_circle_box(o->u.disc.centre, o->u.disc.normal,
			     o->u.disc.radius);
	return true;
}

static struct aabb disc_reach(const struct sc_object *o)
{
	return aabb_around(o->u.disc.centre, o->u.disc.radius);
}

static void disc_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "centre ");
	w->vec3(w, o->u.disc.centre);
	w->text(w, " normal ");
	w->vec3(w, o->u.disc.normal);
	w->text(w, " radius ");
	w->num(w, o->u.disc.radius);
	w->text(w, " hole ");
	w->num(w, o->u.disc.hole_radius);
	w->end_line(w);
}

static void disc_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "disc { ");
	w->vec3(w, o->u.disc.centre);
	w->text(w, ", ");
	w->vec3(w, o->u.disc.normal);
	w->text(w, ", ");
	w->num(w, o->u.disc.radius);
	w->text(w, ", ");
	w->num(w, o->u.disc.hole_radius);
	w->end_line(w);
	w->nest(w, 1);
}

/* ---------------------------------------------------------- geometry */

static bool disc_init(struct shape *s, const struct sc_object *o,
		      struct arena *arena)
{
	(void)arena;
	cs_real len = v3_length(o->u.disc.normal);
	cs_real radius = fabs(o->u.disc.radius), hole = fabs(o->u.disc.hole_radius);
	if (!(len > 0) || !(radius > hole))
		return false;
	struct xform f = geom_axis_frame(o->u.disc.centre,
				    v3_scale(o->u.disc.normal, 1 / len));
	shape_set_frame(s, &f);
	data(s)->radius = radius;
	data(s)->hole = hole;
	return true;
}

static bool disc_intersect(const struct shape *s, const struct geom_ray *r,
			   struct geom_hit *h)
{
	if (r->dir.z == 0)
		return false;
	cs_real t = -r->org.z / r->dir.z;
	if (!(t > r->tmin && t < r->tmax))
		return false;
	cs_real x = r->org.x + t * r->dir.x, y = r->org.y + t * r->dir.y;
	cs_real q = x * x + y * y, radius = data(s)->radius;
	cs_real hole = data(s)->hole;
	if (q > radius * radius || q < hole * hole)
		return false;
	h->t = t;
	h->p = v3(x, y, 0);
	h->n = v3(0, 0, 1);
	h->face = 0;
	h->local = h->p;
	return true;
}

static struct vec2 disc_chart(const struct shape *s, const struct geom_hit *h)
{
	(void)s;
	return (struct vec2){ h->local.x, h->local.y };
}

static bool disc_inside(const struct shape *s, struct vec3 p)
{
	(void)s;
	return p.z < 0;
}

static struct aabb disc_bounds(const struct shape *s)
{
	cs_real r = data(s)->radius;
	return (struct aabb){ v3(-r, -r, 0), v3(r, r, 0) };
}

static const struct shape_ops disc_shape = {
	.init = disc_init,
	.intersect = disc_intersect,
	.chart = disc_chart,
	.inside = disc_inside,
	.bounds = disc_bounds,
};

const struct sc_kind disc_kind = {
	.name = "disc",
	.kind = OBJ_DISC,
	.read = disc_read,
	.extent = disc_extent,
	.reach = disc_reach,
	.dump = disc_dump,
	.export_pov = disc_export,
	.shape = &disc_shape,
};
