/*
 * lemon.c: POV-Ray's lemon { apex, apex_radius, base, base_radius, inner }
 * (POV-Ray 3.8's lemon.cpp; POV-Ray 3.7.0 has none): the arc of a circle
 * of radius inner from the base's rim to the apex's, bulging outwards,
 * revolved about the axis base..apex, and closed by the discs at its ends
 * unless open.  The arc's centre lies across the axis from it (or on it),
 * so the solid is the inner lemon of a spindle torus cut by the two end
 * planes, and convex.  An inner radius too small to reach both rims is
 * raised to the least that does, with POV-Ray's warning.
 *
 * In the frame with z along the axis from the base (z = 0) to the apex
 * (z = len), the circle's centre is h across the axis (h <= 0) at height
 * v; the side is torus.c's quartic about that centre, keeping the roots
 * between the end planes on the inner branch, or a sphere when the centre
 * is on the axis (POV-Ray's choice too: the torus would be degenerate).
 * Faces: 0 the side, 1 the base disc, 2 the apex disc.
 */
#include "cscene.h"

#include <math.h>
#include <stdio.h>

#include "geom/geom.h"

/* A centre closer to the axis than this (relative to len) is on it, as
 * POV-Ray's Lemon_Tolerance has it. */
#define LEMON_ON_AXIS 1e-10
/* The most hits of a ray: the side's four roots and the two discs. */
#define LEMON_MAX_HITS 6

struct lemon_data {
	cs_real len, r, h, v;	/* axis length; the circle: radius, centre */
	cs_real base_r, apex_r;
	bool open;
};
_Static_assert(sizeof(struct lemon_data) <= SHAPE_DATA_BYTES, "room");

static struct lemon_data *data(const struct shape *s)
{
	return shape_data(s);
}

#define LEM(o) (&(o)->u.lemon)

/* ---------------------------------------------------------- language */

/* The least inner radius whose arc reaches both rims, for the rims' radii
 * a and b over an axis of length 1 (POV-Ray's Compute_Lemon_Data). */
static cs_real least_inner(cs_real a, cs_real b)
{
	return sqrt(a * a * a * a - 2 * a * a * (b * b - 1) +
		    (b * b + 1) * (b * b + 1)) / 2;
}

/* lemon { APEX, APEX_RADIUS, BASE, BASE_RADIUS, INNER_RADIUS } */
static void lemon_read(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	LEM(o)->apex = r->vector(r, "the apex expected");
	LEM(o)->apex_radius = r->real(r, "the apex radius expected");
	LEM(o)->base = r->vector(r, "the base expected");
	LEM(o)->base_radius = r->real(r, "the base radius expected");
	LEM(o)->inner = r->real(r, "the inner radius expected");
	LEM(o)->open = false;
	if (LEM(o)->apex_radius < 0 || LEM(o)->base_radius < 0 ||
	    LEM(o)->inner < 0)
		r->error_at(r, at, "lemon: all radii must be positive");
	cs_real len = v3_length(v3_sub(LEM(o)->apex, LEM(o)->base));
	if (!(len > 1e-10))
		r->error_at(r, at, "lemon: the apex and the base are the "
			    "same point");
	cs_real low = least_inner(LEM(o)->base_radius / len,
				  LEM(o)->apex_radius / len) * len;
	if (LEM(o)->inner < low) {
		char msg[128];
		snprintf(msg, sizeof msg, "lemon: the inner radius is too "
			 "small; raised to the least, %g", low);
		r->warn_block(r, msg);
		LEM(o)->inner = low;
	}
}

static void lemon_open(struct sc_object *o)
{
	LEM(o)->open = true;
}

/* The circle's centre (h across the axis, v up it) and radius, in the
 * frame of len (POV-Ray's Compute_Lemon_Data, scaled back). */
static void lemon_circle(const struct sc_object *o, struct lemon_data *d)
{
	d->len = v3_length(v3_sub(LEM(o)->apex, LEM(o)->base));
	cs_real a = LEM(o)->base_radius / d->len;
	cs_real b = LEM(o)->apex_radius / d->len;
	cs_real r = fmax(LEM(o)->inner / d->len, least_inner(a, b));
	cs_real ab = a * a - 2 * a * b + b * b;
	cs_real f = sqrt(fmax(0.0, -(ab - 4 * r * r + 1) / (ab + 1)));
	d->h = (a + b - f) / 2 * d->len;
	d->v = ((b - a) * f + 1) / 2 * d->len;
	d->r = r * d->len;
	d->base_r = LEM(o)->base_radius;
	d->apex_r = LEM(o)->apex_radius;
	d->open = LEM(o)->open;
}

/* POV-Ray's box (Lemon::Compute_BBox), in the frame. */
static struct aabb frame_box(const struct lemon_data *d)
{
	cs_real m = d->r + d->h;
	if (d->v < 0)
		m = d->base_r;
	if (d->v > d->len)
		m = d->apex_r;
	return (struct aabb){ v3(-m, -m, 0), v3(m, m, d->len) };
}

static struct xform lemon_frame(const struct sc_object *o)
{
	struct vec3 axis = v3_sub(LEM(o)->apex, LEM(o)->base);
	return geom_axis_frame(LEM(o)->base,
			       v3_scale(axis, 1 / v3_length(axis)));
}

static bool lemon_extent(const struct sc_object *o, struct aabb *out)
{
	struct lemon_data d;
	lemon_circle(o, &d);
	struct xform f = lemon_frame(o);
	*out = xf_aabb(&f.fwd, frame_box(&d));
	return true;
}

static void lemon_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "apex ");
	w->vec3(w, LEM(o)->apex);
	w->text(w, " radius ");
	w->num(w, LEM(o)->apex_radius);
	w->end_line(w);
	w->text(w, "base ");
	w->vec3(w, LEM(o)->base);
	w->text(w, " radius ");
	w->num(w, LEM(o)->base_radius);
	w->end_line(w);
	w->text(w, "inner ");
	w->num(w, LEM(o)->inner);
	w->text(w, LEM(o)->open ? " open" : "");
	w->end_line(w);
}

static void lemon_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "lemon { ");
	w->vec3(w, LEM(o)->apex);
	w->text(w, ", ");
	w->num(w, LEM(o)->apex_radius);
	w->text(w, ", ");
	w->vec3(w, LEM(o)->base);
	w->text(w, ", ");
	w->num(w, LEM(o)->base_radius);
	w->text(w, ", ");
	w->num(w, LEM(o)->inner);
	w->end_line(w);
	w->nest(w, 1);
	if (LEM(o)->open) {
		w->text(w, "open");
		w->end_line(w);
	}
}

/* ---------------------------------------------------------- geometry */

static bool lemon_init(struct shape *s, const struct sc_object *o,
		       struct arena *arena)
{
	(void)arena;
	if (!(v3_length(v3_sub(LEM(o)->apex, LEM(o)->base)) > 0))
		return false;
	lemon_circle(o, data(s));
	struct xform f = lemon_frame(o);
	shape_set_frame(s, &f);
	return data(s)->r > 0;
}

struct lemon_hit {
	cs_real t;
	struct vec3 n;
	uint32_t face;
};

/* The side's hits between the end planes: the inner branch of the torus
 * about (0, 0, v) (its quartic solved about y, the frame's z and y
 * swapped), or the sphere there when the centre is on the axis. */
static int side_hits(const struct lemon_data *d, const struct geom_ray *r,
		     struct lemon_hit *hits)
{
	struct vec3 o = v3(r->org.x, r->org.z - d->v, r->org.y);
	struct vec3 dir = v3(r->dir.x, r->dir.z, r->dir.y);
	cs_real t[4];
	int m, n = 0;
	bool torus = d->h < -LEMON_ON_AXIS * d->len;
	if (torus) {
		m = geom_torus_roots(-d->h, d->r, o, dir, t);
	} else {
		cs_real a = v3_dot(dir, dir), b = -v3_dot(o, dir);
		struct vec3 l = v3_madd(o, dir, b / a);
		cs_real discr = a * (d->r * d->r - v3_dot(l, l));
		if (!(a > 0) || discr < 0)
			return 0;
		cs_real q = b + copysign(sqrt(discr), b);
		t[0] = q / a;
		t[1] = q != 0 ? (v3_dot(o, o) - d->r * d->r) / q : 0;
		m = 2;
	}
	for (int i = 0; i < m; i++) {
		struct vec3 p = v3_madd(r->org, r->dir, t[i]);
		if (!(p.z >= 0 && p.z <= d->len))
			continue;
		cs_real hz = sqrt(p.x * p.x + p.y * p.y), dz = p.z - d->v;
		struct vec3 nv = v3(p.x, p.y, dz);
		if (torus) {
			cs_real inner = (hz - d->h) * (hz - d->h) + dz * dz;
			cs_real outer = (hz + d->h) * (hz + d->h) + dz * dz;
			cs_real r2 = d->r * d->r;
			if (!(fabs(inner - r2) <= fabs(outer - r2)))
				continue;
			cs_real k = hz > 0 ? (hz - d->h) / hz : 0;
			nv = v3(p.x * k, p.y * k, dz);
		}
		hits[n++] = (struct lemon_hit){ t[i], nv, 0 };
	}
	return n;
}

/* A disc's hit: the plane z = z0 within radius of the axis. */
static int disc_hit(const struct geom_ray *r, cs_real z0, cs_real radius,
		    cs_real nz, uint32_t face, struct lemon_hit *hits, int n)
{
	if (r->dir.z == 0)
		return n;
	cs_real t = (z0 - r->org.z) / r->dir.z;
	cs_real x = r->org.x + t * r->dir.x, y = r->org.y + t * r->dir.y;
	if (!(x * x + y * y <= radius * radius))
		return n;
	hits[n++] = (struct lemon_hit){ t, v3(0, 0, nz), face };
	return n;
}

static bool lemon_intersect(const struct shape *s, const struct geom_ray *r,
			    struct geom_hit *h)
{
	const struct lemon_data *d = data(s);
	struct lemon_hit hits[LEMON_MAX_HITS];
	int n = side_hits(d, r, hits);
	if (!d->open) {
		n = disc_hit(r, 0, d->base_r, -1, 1, hits, n);
		n = disc_hit(r, d->len, d->apex_r, 1, 2, hits, n);
	}
	int best = -1;
	for (int i = 0; i < n; i++)
		if (hits[i].t > r->tmin && hits[i].t < r->tmax &&
		    (best < 0 || hits[i].t < hits[best].t))
			best = i;
	if (best < 0)
		return false;
	h->t = hits[best].t;
	h->p = v3_madd(r->org, r->dir, h->t);
	if (hits[best].face)
		h->p.z = hits[best].face == 1 ? 0 : d->len;
	h->n = hits[best].n;
	h->face = hits[best].face;
	h->local = h->p;
	return true;
}

/* The side: longitude and height; the discs: x and y. */
static struct vec2 lemon_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 p = h->local;
	if (h->face)
		return (struct vec2){ p.x, p.y };
	return (struct vec2){ atan2(p.y, p.x) * (data(s)->r + data(s)->h),
			      p.z };
}

static bool lemon_inside(const struct shape *s, struct vec3 p)
{
	const struct lemon_data *d = data(s);
	if (!(p.z >= 0 && p.z <= d->len))
		return false;
	cs_real hz = sqrt(p.x * p.x + p.y * p.y) - d->h, dz = p.z - d->v;
	return hz * hz + dz * dz < d->r * d->r;
}

static struct aabb lemon_bounds(const struct shape *s)
{
	return frame_box(data(s));
}

static const struct shape_ops lemon_shape = {
	.init = lemon_init,
	.intersect = lemon_intersect,
	.chart = lemon_chart,
	.inside = lemon_inside,
	.bounds = lemon_bounds,
};

const struct sc_kind lemon_kind = {
	.name = "lemon",
	.kind = OBJ_LEMON,
	.read = lemon_read,
	.open = lemon_open,
	.sturm = true,
	.extent = lemon_extent,
	.dump = lemon_dump,
	.export_pov = lemon_export,
	.shape = &lemon_shape,
};
