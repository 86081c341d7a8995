/*
 * container.c: POV-Ray's contained_by { box { A, B } | sphere { C, R } },
 * the region an isosurface or a parametric is looked for in: how it reads
 * and writes, its box, whether it holds a point, and a ray's span in it.
 * What the region means (a surface that closes the solid, or a clip) is
 * the kind's business.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

void container_read(struct sc_reader *r, struct sc_container *c)
{
	if (r->enter(r, "box")) {
		struct vec3 a = r->vector(r, "box: a corner expected");
		struct vec3 b = r->vector(r, "box: the other corner expected");
		c->sphere = false;
		c->lo = v3_min(a, b);
		c->hi = v3_max(a, b);
		r->leave(r);
	} else if (r->enter(r, "sphere")) {
		c->sphere = true;
		c->centre = r->vector(r, "sphere: the centre expected");
		c->radius = r->real(r, "sphere: the radius expected");
		r->leave(r);
	} else {
		size_t at = r->mark(r);
		r->error_at(r, at, "contained_by: a box or a sphere expected");
	}
}

struct aabb container_box(const struct sc_container *c)
{
	if (!c->sphere)
		return (struct aabb){ c->lo, c->hi };
	struct vec3 rr = v3(c->radius, c->radius, c->radius);
	return (struct aabb){ v3_sub(c->centre, rr), v3_add(c->centre, rr) };
}

bool container_holds(const struct sc_container *c, struct vec3 p)
{
	if (c->sphere)
		return v3_length(v3_sub(p, c->centre)) <= c->radius;
	return p.x >= c->lo.x && p.x <= c->hi.x && p.y >= c->lo.y &&
	       p.y <= c->hi.y && p.z >= c->lo.z && p.z <= c->hi.z;
}

void container_write(struct sc_writer *w, const struct sc_container *c)
{
	if (c->sphere) {
		w->text(w, "contained_by { sphere { ");
		w->vec3(w, c->centre);
		w->text(w, ", ");
		w->num(w, c->radius);
	} else {
		w->text(w, "contained_by { box { ");
		w->vec3(w, c->lo);
		w->text(w, ", ");
		w->vec3(w, c->hi);
	}
	w->text(w, " } }");
	w->end_line(w);
}

static bool sphere_span(const struct sc_container *c, const struct geom_ray *r,
			cs_real *t0, cs_real *t1, struct vec3 *n0,
			struct vec3 *n1)
{
	struct vec3 oc = v3_sub(r->org, c->centre);
	cs_real a = v3_dot(r->dir, r->dir), b = v3_dot(oc, r->dir);
	cs_real cc = v3_dot(oc, oc) - c->radius * c->radius;
	cs_real disc = b * b - a * cc;
	if (!(disc > 0) || !(a > 0))
		return false;
	cs_real q = sqrt(disc);
	*t0 = (-b - q) / a, *t1 = (-b + q) / a;
	*n0 = v3_madd(oc, r->dir, *t0);
	*n1 = v3_madd(oc, r->dir, *t1);
	return true;
}

bool container_span(const struct sc_container *c, const struct geom_ray *r,
		    cs_real *t0, cs_real *t1, struct vec3 *n0, struct vec3 *n1)
{
	if (c->sphere)
		return sphere_span(c, r, t0, t1, n0, n1);
	const cs_real o3[3] = { r->org.x, r->org.y, r->org.z };
	const cs_real d3[3] = { r->dir.x, r->dir.y, r->dir.z };
	const cs_real lo[3] = { c->lo.x, c->lo.y, c->lo.z };
	const cs_real hi[3] = { c->hi.x, c->hi.y, c->hi.z };
	cs_real a = -HUGE_VAL, b = HUGE_VAL;
	int ia = 0, ib = 0;
	cs_real sa = 1, sb = 1;
	for (int i = 0; i < 3; i++) {
		if (d3[i] == 0) {
			if (o3[i] < lo[i] || o3[i] > hi[i])
				return false;
			continue;
		}
		cs_real u = (lo[i] - o3[i]) / d3[i], v = (hi[i] - o3[i]) / d3[i];
		cs_real near = fmin(u, v), far = fmax(u, v);
		if (near > a)
			a = near, ia = i, sa = d3[i] > 0 ? -1 : 1;
		if (far < b)
			b = far, ib = i, sb = d3[i] > 0 ? 1 : -1;
	}
	if (!(a < b))
		return false;
	*t0 = a, *t1 = b;
	cs_real e0[3] = { 0, 0, 0 }, e1[3] = { 0, 0, 0 };
	e0[ia] = sa, e1[ib] = sb;
	*n0 = v3(e0[0], e0[1], e0[2]);
	*n1 = v3(e1[0], e1[1], e1[2]);
	return true;
}
