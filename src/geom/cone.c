/*
 * cone.c: POV-Ray's cylinder { base, cap, radius [open] } and
 * cone { base, r0, cap, r1 [open] }, one analytic solver for both: in a
 * frame with z along the axis from base (z = 0) to cap (z = len) the side
 * is x^2 + y^2 = rho(z)^2 with rho linear, and the caps are discs unless
 * the object is open.  Faces: 0 side, 1 base cap, 2 cap at the far end.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

/* cylinder and cone: axis z from 0 to len (the frame is in xf) */
struct cone_data {
	cs_real len, r0, r1;
	bool open;
};
_Static_assert(sizeof(struct cone_data) <= SHAPE_DATA_BYTES, "room");

static struct cone_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

static void cylinder_read(struct sc_reader *r, struct sc_object *o)
{
	o->u.cylinder.base = r->vector(r, "base point expected");
	o->u.cylinder.cap = r->vector(r, "cap point expected after the base "
				      "point");
	o->u.cylinder.radius = r->real(r, "radius expected after the cap "
				       "point");
}

static void cone_read(struct sc_reader *r, struct sc_object *o)
{
	o->u.cone.base = r->vector(r, "base point expected");
	o->u.cone.base_radius = r->real(r, "base radius expected after the "
					"base point");
	o->u.cone.cap = r->vector(r, "cap point expected after the base "
				  "radius");
	o->u.cone.cap_radius = r->real(r, "cap radius expected after the cap "
				       "point");
}

static void cylinder_open(struct sc_object *o)
{
	o->u.cylinder.open = true;
}

static void cone_open(struct sc_object *o)
{
	o->u.cone.open = true;
}

/* A rotated cylinder gets the box of its two end discs. */
static bool cylinder_extent(const struct sc_object *o, struct aabb *out)
{
	*out = geom_capped_box(o->u.cylinder.base, o->u.cylinder.cap,
			       o->u.cylinder.radius, o->u.cylinder.radius);
	return true;
}

static bool cone_extent(const struct sc_object *o, struct aabb *out)
{
	*out = geom_capped_box(o->u.cone.base, o->u.cone.cap,
			       o->u.cone.base_radius, o->u.cone.cap_radius);
	return true;
}

static struct aabb cylinder_reach(const struct sc_object *o)
{
	cs_real r = o->u.cylinder.radius;
	return aabb_union(aabb_around(o->u.cylinder.base, r),
			  aabb_around(o->u.cylinder.cap, r));
}

static struct aabb cone_reach(const struct sc_object *o)
{
	cs_real r = fmax(o->u.cone.base_radius, o->u.cone.cap_radius);
	return aabb_union(aabb_around(o->u.cone.base, r),
			  aabb_around(o->u.cone.cap, r));
}

static void cylinder_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "base ");
	w->vec3(w, o->u.cylinder.base);
	w->text(w, " cap ");
	w->vec3(w, o->u.cylinder.cap);
	w->text(w, " radius ");
	w->num(w, o->u.cylinder.radius);
	w->text(w, o->u.cylinder.open ? " open" : "");
	w->end_line(w);
}

static void cone_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "base ");
	w->vec3(w, o->u.cone.base);
	w->text(w, " radius ");
	w->num(w, o->u.cone.base_radius);
	w->text(w, " cap ");
	w->vec3(w, o->u.cone.cap);
	w->text(w, " radius ");
	w->num(w, o->u.cone.cap_radius);
	w->text(w, o->u.cone.open ? " open" : "");
	w->end_line(w);
}

static void cylinder_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "cylinder { ");
	w->vec3(w, o->u.cylinder.base);
	w->text(w, ", ");
	w->vec3(w, o->u.cylinder.cap);
	w->text(w, ", ");
	w->num(w, o->u.cylinder.radius);
	w->text(w, o->u.cylinder.open ? " open" : "");
	w->end_line(w);
	w->nest(w, 1);
}

static void cone_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "cone { ");
	w->vec3(w, o->u.cone.base);
	w->text(w, ", ");
	w->num(w, o->u.cone.base_radius);
	w->text(w, ", ");
	w->vec3(w, o->u.cone.cap);
	w->text(w, ", ");
	w->num(w, o->u.cone.cap_radius);
	w->text(w, o->u.cone.open ? " open" : "");
	w->end_line(w);
	w->nest(w, 1);
}

/* ---------------------------------------------------------- geometry */

static bool frame_init(struct shape *s, struct vec3 base, struct vec3 cap,
		       cs_real r0, cs_real r1, bool open)
{
	struct vec3 axis = v3_sub(cap, base);
	cs_real len = v3_length(axis);
	if (!(len > 0) || !(r0 > 0 || r1 > 0))
		return false;
	struct xform f = geom_axis_frame(base, v3_scale(axis, 1 / len));
	shape_set_frame(s, &f);
	data(s)->len = len;
	data(s)->r0 = r0;
	data(s)->r1 = r1;
	data(s)->open = open;
	return true;
}

static bool cylinder_init(struct shape *s, const struct sc_object *o,
			  struct arena *arena)
{
	(void)arena;
	cs_real r = fabs(o->u.cylinder.radius);
	return frame_init(s, o->u.cylinder.base, o->u.cylinder.cap, r, r,
			  o->u.cylinder.open);
}

static bool cone_init(struct shape *s, const struct sc_object *o,
		      struct arena *arena)
{
	(void)arena;
	return frame_init(s, o->u.cone.base, o->u.cone.cap,
			  fabs(o->u.cone.base_radius), fabs(o->u.cone.cap_radius),
			  o->u.cone.open);
}

struct best {
	cs_real t;
	int face;
};

static void consider(const struct geom_ray *r, struct best *b, cs_real t,
		     int face)
{
	if (t > r->tmin && t < r->tmax && t < b->t)
		b->t = t, b->face = face;
}

/* Side roots: x^2 + y^2 = (r0 + k z)^2 with 0 <= z <= len. */
static void side_hits(const struct shape *s, const struct geom_ray *r,
		      struct best *b)
{
	cs_real len = data(s)->len, r0 = data(s)->r0;
	cs_real k = (data(s)->r1 - r0) / len;
	struct vec3 o = r->org, d = r->dir;
	cs_real rho = r0 + k * o.z;
	cs_real A = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
	cs_real B = o.x * d.x + o.y * d.y - k * rho * d.z;
	cs_real C = o.x * o.x + o.y * o.y - rho * rho;
	cs_real discr;
	if (k == 0) {
		/* cylinder: the discriminant from the ray's distance to the
		 * axis, free of the cancellation in B^2 - AC */
		cs_real cr = o.x * d.y - o.y * d.x;
		discr = A * r0 * r0 - cr * cr;
	} else {
		discr = B * B - A * C;
	}
	cs_real t[2];
	int n = 0;
	if (A == 0) {
		if (B != 0)
			t[n++] = -C / (2 * B);
	} else if (discr >= 0) {
		cs_real q = -(B + copysign(sqrt(discr), B));
		t[n++] = q / A;
		if (q != 0)
			t[n++] = C / q;
	}
	for (int i = 0; i < n; i++) {
		cs_real z = o.z + t[i] * d.z;
		if (z >= 0 && z <= len)
			consider(r, b, t[i], 0);
	}
}

static void cap_hit(const struct geom_ray *r, struct best *b, cs_real z,
		    cs_real radius, int face)
{
	if (r->dir.z == 0 || !(radius > 0))
		return;
	cs_real t = (z - r->org.z) / r->dir.z;
	cs_real x = r->org.x + t * r->dir.x, y = r->org.y + t * r->dir.y;
	if (x * x + y * y <= radius * radius)
		consider(r, b, t, face);
}

static bool cone_intersect(const struct shape *s, const struct geom_ray *r,
			   struct geom_hit *h)
{
	struct best b = { HUGE_VAL, -1 };
	side_hits(s, r, &b);
	if (!data(s)->open) {
		cap_hit(r, &b, 0, data(s)->r0, 1);
		cap_hit(r, &b, data(s)->len, data(s)->r1, 2);
	}
	if (b.face < 0)
		return false;
	cs_real len = data(s)->len, r0 = data(s)->r0;
	cs_real k = (data(s)->r1 - r0) / len;
	struct vec3 p = v3_madd(r->org, r->dir, b.t);
	h->t = b.t;
	h->face = (uint32_t)b.face;
	if (b.face == 0) {
		p.z = fmax(0.0, fmin(len, p.z));
		cs_real rho = r0 + k * p.z, q = sqrt(p.x * p.x + p.y * p.y);
		if (q > 0)
			p.x *= rho / q, p.y *= rho / q;
		h->n = v3(p.x, p.y, -k * rho);
		if (q == 0)
			h->n = v3(0, 0, k > 0 ? -1 : 1);
	} else {
		p.z = b.face == 1 ? 0 : len;
		h->n = v3(0, 0, b.face == 1 ? -1 : 1);
	}
	h->p = p;
	h->local = p;
	return true;
}

/* The side: angle times radius, and length along the slant; the caps: x
 * and y. */
static struct vec2 cone_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 p = h->local;
	if (h->face != 0)
		return (struct vec2){ p.x, p.y };
	cs_real len = data(s)->len, r0 = data(s)->r0;
	cs_real k = (data(s)->r1 - r0) / len;
	cs_real rho = r0 + k * p.z;
	return (struct vec2){ atan2(p.y, p.x) * rho, p.z * sqrt(1 + k * k) };
}

static bool cone_inside(const struct shape *s, struct vec3 p)
{
	cs_real len = data(s)->len, r0 = data(s)->r0;
	if (!(p.z > 0 && p.z < len))
		return false;
	cs_real rho = r0 + (data(s)->r1 - r0) * (p.z / len);
	return p.x * p.x + p.y * p.y < rho * rho;
}

static struct aabb cone_bounds(const struct shape *s)
{
	cs_real r = fmax(data(s)->r0, data(s)->r1);
	return (struct aabb){ v3(-r, -r, 0), v3(r, r, data(s)->len) };
}

static const struct shape_ops cylinder_shape = {
	.init = cylinder_init,
	.intersect = cone_intersect,
	.chart = cone_chart,
	.inside = cone_inside,
	.bounds = cone_bounds,
};

static const struct shape_ops cone_shape = {
	.init = cone_init,
	.intersect = cone_intersect,
	.chart = cone_chart,
	.inside = cone_inside,
	.bounds = cone_bounds,
};

const struct sc_kind cylinder_kind = {
	.name = "cylinder",
	.kind = OBJ_CYLINDER,
	.read = cylinder_read,
	.open = cylinder_open,
	.extent = cylinder_extent,
	.reach = cylinder_reach,
	.dump = cylinder_dump,
	.export_pov = cylinder_export,
	.shape = &cylinder_shape,
};

const struct sc_kind cone_kind = {
	.name = "cone",
	.kind = OBJ_CONE,
	.read = cone_read,
	.open = cone_open,
	.extent = cone_extent,
	.reach = cone_reach,
	.dump = cone_dump,
	.export_pov = cone_export,
	.shape = &cone_shape,
};
