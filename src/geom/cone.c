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

struct xform cone_frame(struct vec3 base, struct vec3 axis)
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

static bool frame_init(struct shape *s, struct vec3 base, struct vec3 cap,
		       cs_real r0, cs_real r1, bool open)
{
	struct vec3 axis = v3_sub(cap, base);
	cs_real len = v3_length(axis);
	if (!(len > 0) || !(r0 > 0 || r1 > 0))
		return false;
	struct xform f = cone_frame(base, v3_scale(axis, 1 / len));
	shape_set_frame(s, &f);
	s->u.cone.len = len;
	s->u.cone.r0 = r0;
	s->u.cone.r1 = r1;
	s->u.cone.open = open;
	return true;
}

bool cylinder_init(struct shape *s, const struct sc_object *o)
{
	shape_init_common(s, SHAPE_CYLINDER, o);
	cs_real r = fabs(o->u.cylinder.radius);
	return frame_init(s, o->u.cylinder.base, o->u.cylinder.cap, r, r,
			  o->u.cylinder.open);
}

bool cone_init(struct shape *s, const struct sc_object *o)
{
	shape_init_common(s, SHAPE_CONE, o);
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
	cs_real len = s->u.cone.len, r0 = s->u.cone.r0;
	cs_real k = (s->u.cone.r1 - r0) / len;
	struct vec3 o = r->org, d = r->dir;
	cs_real rho = r0 + k * o.z;
	cs_real A = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
	cs_real B = o.x * d.x + o.y * d.y - k * rho * d.z;
	cs_real C = o.x * o.x + o.y * o.y - rho * rho;
	cs_real disc;
	if (k == 0) {
		/* cylinder: the discriminant from the ray's distance to the
		 * axis, free of the cancellation in B^2 - AC */
		cs_real cr = o.x * d.y - o.y * d.x;
		disc = A * r0 * r0 - cr * cr;
	} else {
		disc = B * B - A * C;
	}
	cs_real t[2];
	int n = 0;
	if (A == 0) {
		if (B != 0)
			t[n++] = -C / (2 * B);
	} else if (disc >= 0) {
		cs_real q = -(B + copysign(sqrt(disc), B));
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

bool cone_intersect(const struct shape *s, const struct geom_ray *r,
		    struct geom_hit *h)
{
	struct best b = { INFINITY, -1 };
	side_hits(s, r, &b);
	if (!s->u.cone.open) {
		cap_hit(r, &b, 0, s->u.cone.r0, 1);
		cap_hit(r, &b, s->u.cone.len, s->u.cone.r1, 2);
	}
	if (b.face < 0)
		return false;
	cs_real len = s->u.cone.len, r0 = s->u.cone.r0;
	cs_real k = (s->u.cone.r1 - r0) / len;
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
struct vec2 cone_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 p = h->local;
	if (h->face != 0)
		return (struct vec2){ p.x, p.y };
	cs_real len = s->u.cone.len, r0 = s->u.cone.r0;
	cs_real k = (s->u.cone.r1 - r0) / len;
	cs_real rho = r0 + k * p.z;
	return (struct vec2){ atan2(p.y, p.x) * rho, p.z * sqrt(1 + k * k) };
}

bool cone_inside(const struct shape *s, struct vec3 p)
{
	cs_real len = s->u.cone.len, r0 = s->u.cone.r0;
	if (!(p.z > 0 && p.z < len))
		return false;
	cs_real rho = r0 + (s->u.cone.r1 - r0) * (p.z / len);
	return p.x * p.x + p.y * p.y < rho * rho;
}

struct aabb cone_bounds(const struct shape *s)
{
	cs_real r = fmax(s->u.cone.r0, s->u.cone.r1);
	return (struct aabb){ v3(-r, -r, 0), v3(r, r, s->u.cone.len) };
}
