/*
 * ovus.c: POV-Ray 3.7's ovus { bottom, top }, an egg about the y axis: the
 * bottom sphere (radius bottom, centred at the origin) and the top sphere
 * (radius top, centred at <0, bottom, 0>) joined by a band of a spindle
 * torus whose circle, of radius twice the larger radius, touches both
 * spheres from the far side of the axis (the connection POV-Ray's parser
 * computes: Parse_Ovus).  Below the band the surface is the bottom
 * sphere's, above it the top sphere's; all three pieces are convex and
 * meet with one tangent plane, so the solid is convex.
 *
 * Each piece is intersected exactly (the band through torus.c's quartic,
 * keeping the roots on the inner, lemon branch of the spindle torus and in
 * the band), and a ray's hits are those of the pieces in their own ranges
 * of height, as POV-Ray keeps them.  A top radius of at least twice the
 * bottom one makes the egg the top sphere, which the reader turns it into
 * with POV-Ray's warning.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

/* The most hits of a ray with the three pieces (two each). */
#define OVUS_MAX_HITS 8

struct ovus_data {
	cs_real bottom, top;	/* the spheres' radii */
	cs_real rc;		/* the band's circle: radius */
	cs_real h, v;		/* its centre, across the axis and up */
	cs_real y_lo, y_hi;	/* the band's heights */
};
_Static_assert(sizeof(struct ovus_data) <= SHAPE_DATA_BYTES, "room");

static struct ovus_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

/* ovus { BOTTOM, TOP } */
static void ovus_read(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	cs_real bottom = r->real(r, "the bottom radius expected");
	cs_real top = r->real(r, "the top radius expected after the bottom "
			      "radius");
	if (bottom < 0 || top < 0)
		r->error_at(r, at, "ovus: both radii must be positive");
	if (!(top < 2 * bottom)) {
		r->warn_block(r, "ovus: a top radius of at least twice the "
			      "bottom radius makes it the top sphere");
		o->kind = OBJ_SPHERE;
		o->u.sphere.centre = v3(0, bottom, 0);
		o->u.sphere.radius = top;
		return;
	}
	o->u.ovus.bottom = bottom;
	o->u.ovus.top = top;
}

/* POV-Ray's band (Parse_Ovus): the circle of radius rc centred h across
 * the axis at height v touches the bottom sphere at y_lo and the top
 * one at y_hi, inside both. */
static void ovus_band(cs_real b, cs_real t, struct ovus_data *d)
{
	d->bottom = b, d->top = t;
	if (b > t) {
		d->rc = 2 * b;
		d->v = 2 * t - b - t * t / (2 * b);
		d->h = sqrt(fmax(0.0, b * b - d->v * d->v));
		d->y_lo = -d->v;
		d->y_hi = (b - d->v) * t / (d->rc - t) + b;
	} else {
		d->rc = 2 * t;
		d->v = -2 * t + b + 1.5 * t * t / b;
		d->h = sqrt(fmax(0.0, t * t - (d->v - b) * (d->v - b)));
		d->y_hi = 2 * b - d->v;
		d->y_lo = -d->v * b / (d->rc - b);
	}
}

/* POV-Ray's box (Ovus::Compute_BBox): the widest of the pieces. */
static struct aabb ovus_box(cs_real b, cs_real t)
{
	struct ovus_data d;
	ovus_band(b, t, &d);
	cs_real w = fmax(d.rc - d.h, fmax(b, t));
	return (struct aabb){ v3(-w, -b, -w), v3(w, b + t, w) };
}

static bool ovus_extent(const struct sc_object *o, struct aabb *out)
{
	*out = ovus_box(o->u.ovus.bottom, o->u.ovus.top);
	return true;
}

static void ovus_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "bottom ");
	w->num(w, o->u.ovus.bottom);
	w->text(w, " top ");
	w->num(w, o->u.ovus.top);
	w->end_line(w);
}

static void ovus_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "ovus { ");
	w->num(w, o->u.ovus.bottom);
	w->text(w, ", ");
	w->num(w, o->u.ovus.top);
	w->end_line(w);
	w->nest(w, 1);
}

/* ---------------------------------------------------------- geometry */

static bool ovus_init(struct shape *s, const struct sc_object *o,
		      struct arena *arena)
{
	(void)arena;
	cs_real b = o->u.ovus.bottom, t = o->u.ovus.top;
	if (!(b > 0) || !(t < 2 * b))
		return false;
	ovus_band(b, t, data(s));
	return true;
}

struct ovus_hit {
	cs_real t;
	struct vec3 n;
};

/* The ray's hits with the sphere (c, radius) whose heights pass keep
 * (below y_max when below, else above y_min), added to hits. */
static int sphere_piece(const struct geom_ray *r, struct vec3 c,
			cs_real radius, bool below, cs_real y,
			struct ovus_hit *hits, int n)
{
	struct vec3 f = v3_sub(r->org, c), d = r->dir;
	cs_real a = v3_dot(d, d), b = -v3_dot(f, d);
	if (!(a > 0) || !(radius > 0))
		return n;
	struct vec3 l = v3_madd(f, d, b / a);
	cs_real discr = a * (radius * radius - v3_dot(l, l));
	if (discr < 0)
		return n;
	cs_real q = b + copysign(sqrt(discr), b);
	cs_real ts[2] = { q / a, q != 0 ? (v3_dot(f, f) - radius * radius) / q
			  : 0 };
	for (int i = 0; i < 2; i++) {
		struct vec3 p = v3_madd(r->org, d, ts[i]);
		if (below ? !(p.y < y) : !(p.y > y))
			continue;
		hits[n++] = (struct ovus_hit){ ts[i], v3_sub(p, c) };
	}
	return n;
}

/* The band's hits: roots of the spindle torus about (0, v, 0) between
 * y_lo and y_hi on its inner branch, where the circle's centre is across
 * the axis from the point. */
static int band_piece(const struct ovus_data *d, const struct geom_ray *r,
		      struct ovus_hit *hits, int n)
{
	if (!(d->y_hi > d->y_lo) || !(d->h > 0))
		return n;
	struct vec3 c = v3(0, d->v, 0);
	cs_real t[4];
	int m = geom_torus_roots(d->h, d->rc, v3_sub(r->org, c), r->dir, t);
	for (int i = 0; i < m; i++) {
		struct vec3 p = v3_madd(r->org, r->dir, t[i]);
		if (!(p.y > d->y_lo && p.y < d->y_hi))
			continue;
		cs_real hz = sqrt(p.x * p.x + p.z * p.z), dy = p.y - d->v;
		cs_real inner = (hz + d->h) * (hz + d->h) + dy * dy;
		cs_real outer = (hz - d->h) * (hz - d->h) + dy * dy;
		cs_real rc2 = d->rc * d->rc;
		if (!(fabs(inner - rc2) < fabs(outer - rc2)) || !(hz > 0))
			continue;
		cs_real k = (hz + d->h) / hz;
		hits[n++] = (struct ovus_hit){ t[i], v3(p.x * k, dy, p.z * k) };
	}
	return n;
}

static bool ovus_intersect(const struct shape *s, const struct geom_ray *r,
			   struct geom_hit *h)
{
	const struct ovus_data *d = data(s);
	struct ovus_hit hits[OVUS_MAX_HITS];
	int n = sphere_piece(r, v3(0, 0, 0), d->bottom, true, d->y_lo, hits, 0);
	n = sphere_piece(r, v3(0, d->bottom, 0), d->top, false, d->y_hi,
			 hits, n);
	n = band_piece(d, r, hits, n);
	int best = -1;
	for (int i = 0; i < n; i++)
		if (hits[i].t > r->tmin && hits[i].t < r->tmax &&
		    (best < 0 || hits[i].t < hits[best].t))
			best = i;
	if (best < 0)
		return false;
	h->t = hits[best].t;
	h->p = v3_madd(r->org, r->dir, h->t);
	h->n = hits[best].n;
	h->face = 0;
	h->local = h->p;
	return true;
}

/* Longitude and height, as a lathe's. */
static struct vec2 ovus_chart(const struct shape *s, const struct geom_hit *h)
{
	cs_real radius = fmax(data(s)->bottom, data(s)->top);
	return (struct vec2){ atan2(h->local.z, h->local.x) * radius,
			      h->local.y };
}

/* POV-Ray's uv_mapping of an ovus (Ovus::CalcUV): a sphere's about the
 * point top / 2 up the axis. */
static struct vec2 ovus_uv(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 p = v3_sub(h->local, v3(0, data(s)->top / 2, 0));
	cs_real len = v3_length(p);
	if (!(len > 0))
		return (struct vec2){ 0, 0 };
	p = v3_scale(p, 1 / len);
	return (struct vec2){ geom_turns_about_y(p),
			      0.5 + asin(fmax(-1.0, fmin(1.0, p.y))) / CS_PI };
}

static bool ovus_inside(const struct shape *s, struct vec3 p)
{
	const struct ovus_data *d = data(s);
	if (v3_dot(p, p) < d->bottom * d->bottom)
		return true;
	struct vec3 q = v3_sub(p, v3(0, d->bottom, 0));
	if (v3_dot(q, q) < d->top * d->top)
		return true;
	if (!(p.y > d->y_lo && p.y < d->y_hi))
		return false;
	cs_real hz = sqrt(p.x * p.x + p.z * p.z) + d->h, dy = p.y - d->v;
	return hz * hz + dy * dy < d->rc * d->rc;
}

static struct aabb ovus_bounds(const struct shape *s)
{
	return ovus_box(data(s)->bottom, data(s)->top);
}

static const struct shape_ops ovus_shape = {
	.init = ovus_init,
	.intersect = ovus_intersect,
	.chart = ovus_chart,
	.uv = ovus_uv,
	.inside = ovus_inside,
	.bounds = ovus_bounds,
};

const struct sc_kind ovus_kind = {
	.name = "ovus",
	.kind = OBJ_OVUS,
	.read = ovus_read,
	.sturm = true,
	.extent = ovus_extent,
	.dump = ovus_dump,
	.export_pov = ovus_export,
	.shape = &ovus_shape,
};
