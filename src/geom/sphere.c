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

struct sphere_data {
	struct vec3 centre;
	cs_real radius;
};
_Static_assert(sizeof(struct sphere_data) <= SHAPE_DATA_BYTES, "room");

static struct sphere_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

static void sphere_read(struct sc_reader *r, struct sc_object *o)
{
	o->u.sphere.centre = r->vector(r, "centre expected");
	o->u.sphere.radius = r->real(r, "radius expected after the centre");
}

static bool sphere_extent(const struct sc_object *o, struct aabb *out)
{
	cs_real r = fabs(o->u.sphere.radius);
	struct vec3 e = v3(r, r, r);
	*out = (struct aabb){ v3_sub(o->u.sphere.centre, e),
			      v3_add(o->u.sphere.centre, e) };
	return true;
}

static struct aabb sphere_reach(const struct sc_object *o)
{
	return aabb_around(o->u.sphere.centre, o->u.sphere.radius);
}

static void sphere_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "centre ");
	w->vec3(w, o->u.sphere.centre);
	w->text(w, " radius ");
	w->num(w, o->u.sphere.radius);
	w->end_line(w);
}

static void sphere_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "sphere { ");
	w->vec3(w, o->u.sphere.centre);
	w->text(w, ", ");
	w->num(w, o->u.sphere.radius);
	w->end_line(w);
	w->nest(w, 1);
}

/* The chart's first coordinate is longitude times radius: shorter than
 * the surface by the sine of the colatitude. */
static cs_real sphere_chart_stretch(const struct sc_object *o, struct vec3 p)
{
	if (o->has_xf)
		p = xf_point(&o->xf.inv, p);
	struct vec3 n = v3_sub(p, o->u.sphere.centre);
	double len = v3_length(n);
	return len > 0 ? sqrt(n.x * n.x + n.z * n.z) / len : 1;
}

/* ---------------------------------------------------------- geometry */

static bool sphere_init(struct shape *s, const struct sc_object *o,
			struct arena *arena)
{
	(void)arena;
	data(s)->centre = o->u.sphere.centre;
	data(s)->radius = fabs(o->u.sphere.radius);
	return data(s)->radius > 0;
}

/* The two roots t0 <= t1 of |org + t dir - c| = r; false: the ray misses.
 * accel/bvh_trace.c does the same operations four spheres at a time (a
 * change here goes there too: tests/unit/t_bvh checks that they agree). */
static bool sphere_roots(struct vec3 f, struct vec3 d, cs_real r, cs_real *t0,
			 cs_real *t1)
{
	cs_real a = v3_dot(d, d);
	if (!(a > 0))
		return false;
	cs_real b = -v3_dot(f, d);
	struct vec3 l = v3_madd(f, d, b / a);	/* f's part across the ray */
	cs_real discr = a * (r * r - v3_dot(l, l));
	if (discr < 0)
		return false;
	cs_real q = b + copysign(sqrt(discr), b);
	cs_real c = v3_dot(f, f) - r * r;
	cs_real ta = q / a, tb = q != 0 ? c / q : 0;
	*t0 = fmin(ta, tb);
	*t1 = fmax(ta, tb);
	return true;
}

static bool sphere_intersect(const struct shape *s, const struct geom_ray *r,
			     struct geom_hit *h)
{
	struct vec3 c = data(s)->centre;
	cs_real radius = data(s)->radius, t0, t1, t;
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
static void sphere_finish(const struct shape *s, struct geom_hit *h)
{
	struct vec3 n = v3_normalize(h->local);
	h->n = n;
	h->p = v3_madd(data(s)->centre, n, data(s)->radius);
	h->local = n;
}

/* Longitude and colatitude, times the radius. */
static struct vec2 sphere_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 n = h->local;
	cs_real radius = data(s)->radius;
	return (struct vec2){ atan2(n.z, n.x) * radius,
			      acos(fmax(-1.0, fmin(1.0, n.y))) * radius };
}

/* POV-Ray's uv_mapping of a sphere (Sphere::UVCoord): u the longitude
 * from +x towards +z in turns, v the latitude from 0 at the south pole
 * to 1 at the north. */
static struct vec2 sphere_uv(const struct shape *s, const struct geom_hit *h)
{
	(void)s;
	return (struct vec2){ geom_turns_about_y(h->local),
			      0.5 + asin(fmax(-1.0, fmin(1.0, h->local.y))) /
			      CS_PI };
}

static bool sphere_inside(const struct shape *s, struct vec3 p)
{
	struct vec3 f = v3_sub(p, data(s)->centre);
	return v3_dot(f, f) < data(s)->radius * data(s)->radius;
}

static struct aabb sphere_bounds(const struct shape *s)
{
	cs_real r = data(s)->radius;
	struct vec3 e = v3(r, r, r);
	return (struct aabb){ v3_sub(data(s)->centre, e),
			      v3_add(data(s)->centre, e) };
}

/* The exact box of a transformed sphere (an ellipsoid). */
static struct aabb sphere_world_bounds(const struct shape *s)
{
	struct vec3 c = xf_point(&s->xf.fwd, data(s)->centre);
	cs_real e[3];
	for (int i = 0; i < 3; i++) {
		const cs_real *row = s->xf.fwd.m[i];
		e[i] = data(s)->radius *
		       sqrt(row[0] * row[0] + row[1] * row[1] + row[2] * row[2]);
	}
	struct vec3 ext = v3(e[0], e[1], e[2]);
	return (struct aabb){ v3_sub(c, ext), v3_add(c, ext) };
}

static const struct shape_ops sphere_shape = {
	.init = sphere_init,
	.intersect = sphere_intersect,
	.finish = sphere_finish,
	.chart = sphere_chart,
	.uv = sphere_uv,
	.inside = sphere_inside,
	.bounds = sphere_bounds,
	.world_bounds = sphere_world_bounds,
};

bool shape_world_sphere(const struct shape *s, struct vec3 *centre,
			cs_real *radius)
{
	if (s->csg || s->ops != &sphere_shape || s->has_xf || s->inverse)
		return false;
	*centre = data(s)->centre;
	*radius = data(s)->radius;
	return true;
}

void shape_world_sphere_hit(const struct shape *s, struct vec3 org,
			    struct vec3 dir, cs_real t, struct geom_hit *h)
{
	h->ns = v3(0, 0, 0);
	h->uv = (struct vec2){ 0, 0 };
	h->t = t;
	h->face = 0;
	h->local = v3_madd(v3_sub(org, data(s)->centre), dir, t);
}

const struct sc_kind sphere_kind = {
	.name = "sphere",
	.kind = OBJ_SPHERE,
	.read = sphere_read,
	.extent = sphere_extent,
	.reach = sphere_reach,
	.dump = sphere_dump,
	.export_pov = sphere_export,
	.chart_stretch = sphere_chart_stretch,
	.shape = &sphere_shape,
};
