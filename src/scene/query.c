/*
 * query.c: which objects cast caustics, and world-space boxes of objects,
 * from the scene model alone.  Every leaf's xf maps its own object space
 * to the world; CSG nodes carry none of their own.
 */
#include "cscene.h"

#include <math.h>

#include "base/xform.h"
#include "scene/query.h"

bool sc_is_csg(const struct sc_object *o)
{
	return o->kind == OBJ_UNION || o->kind == OBJ_MERGE ||
	       o->kind == OBJ_INTERSECTION || o->kind == OBJ_DIFFERENCE;
}

bool sc_any_photon_target(const struct sc_object *o)
{
	if (o->photons.target)
		return true;
	if (sc_is_csg(o))
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			if (sc_any_photon_target(o->u.csg.children[i]))
				return true;
	return false;
}

static bool colour_transmits(const struct rgbft *c)
{
	return c->f > 0 || c->t > 0;
}

static bool pigment_may_transmit(const struct sc_pigment *pig)
{
	if (!pig)
		return false;
	const struct sc_pattern *pat = &pig->pattern;
	if (pat->kind == PAT_SOLID)
		return colour_transmits(&pig->colour);
	for (size_t i = 0; i < pat->nmap; i++)
		if (colour_transmits(&pat->map[i].colour))
			return true;
	if (pat->kind == PAT_CHECKER || pat->kind == PAT_HEXAGON ||
	    pat->kind == PAT_BRICK)
		for (int i = 0; i < 3; i++)
			if (colour_transmits(&pat->list[i]))
				return true;
	return false;
}

static bool rgb_positive(const struct rgbft *c)
{
	return c->r > 0 || c->g > 0 || c->b > 0;
}

bool sc_is_specular(const struct sc_object *o)
{
	const struct sc_texture *tex = o->texture;
	const struct sc_interior *in = o->interior;
	bool refracts = in && (in->ior != 1 || in->glass.kind != GLASS_NONE) &&
			tex && pigment_may_transmit(tex->pigment);
	bool reflects = tex && tex->finish &&
			(rgb_positive(&tex->finish->reflection_max) ||
			 rgb_positive(&tex->finish->reflection_min));
	return refracts || reflects;
}

static struct aabb points_box(const struct vec3 *p, size_t n)
{
	struct aabb b = aabb_empty();
	for (size_t i = 0; i < n; i++)
		b = aabb_add_point(b, p[i]);
	return b;
}

static struct aabb unbounded(void)
{
	return (struct aabb){ v3(-INFINITY, -INFINITY, -INFINITY),
			      v3(INFINITY, INFINITY, INFINITY) };
}

static struct aabb sweep_box(const struct vec2 *pts, size_t n, double y0,
			     double y1, double scale)
{
	double r = 0;
	for (size_t i = 0; i < n; i++)
		r = fmax(r, fmax(fabs(pts[i].x), fabs(pts[i].y)));
	r *= scale;
	return (struct aabb){ v3(-r, fmin(y0, y1), -r), v3(r, fmax(y0, y1), r) };
}

/* Lathe and sor points are (radius, height); splines may bulge past
 * their points, hence the margin. */
static struct aabb lathe_box(const struct vec2 *pts, size_t n)
{
	double r = 0, lo = INFINITY, hi = -INFINITY;
	for (size_t i = 0; i < n; i++) {
		r = fmax(r, fabs(pts[i].x));
		lo = fmin(lo, pts[i].y);
		hi = fmax(hi, pts[i].y);
	}
	double m = 0.25 * (r + hi - lo);
	return (struct aabb){ v3(-r - m, lo - m, -r - m), v3(r + m, hi + m, r + m) };
}

static struct aabb csg_box(const struct sc_object *o)
{
	struct aabb b = aabb_empty();
	size_t n = o->u.csg.nchildren;
	if (o->kind == OBJ_DIFFERENCE && n)
		return sc_object_bounds(o->u.csg.children[0]);
	if (o->kind == OBJ_INTERSECTION) {
		b = unbounded();
		for (size_t i = 0; i < n; i++) {
			struct aabb c = sc_object_bounds(o->u.csg.children[i]);
			b = (struct aabb){ v3_max(b.lo, c.lo), v3_min(b.hi, c.hi) };
		}
		return b;
	}
	for (size_t i = 0; i < n; i++)
		b = aabb_union(b, sc_object_bounds(o->u.csg.children[i]));
	return b;
}

static struct aabb leaf_local_box(const struct sc_object *o)
{
	switch (o->kind) {
	case OBJ_SPHERE:
		return aabb_around(o->u.sphere.centre, o->u.sphere.radius);
	case OBJ_BOX: {
		struct vec3 p[2] = { o->u.box.corner1, o->u.box.corner2 };
		return points_box(p, 2);
	}
	case OBJ_CYLINDER: {
		double r = o->u.cylinder.radius;
		return aabb_union(aabb_around(o->u.cylinder.base, r),
				  aabb_around(o->u.cylinder.cap, r));
	}
	case OBJ_CONE: {
		double r = fmax(o->u.cone.base_radius, o->u.cone.cap_radius);
		return aabb_union(aabb_around(o->u.cone.base, r),
				  aabb_around(o->u.cone.cap, r));
	}
	case OBJ_DISC:
		return aabb_around(o->u.disc.centre, o->u.disc.radius);
	case OBJ_TORUS: {
		double r = o->u.torus.major + o->u.torus.minor;
		return (struct aabb){ v3(-r, -o->u.torus.minor, -r),
				      v3(r, o->u.torus.minor, r) };
	}
	case OBJ_TRIANGLE:
		return points_box(o->u.triangle.v, 3);
	case OBJ_POLYGON:
		return points_box(o->u.polygon.points, o->u.polygon.npoints);
	case OBJ_MESH:
		return points_box(o->u.mesh.vertices, o->u.mesh.nvertices);
	case OBJ_PRISM: {
		double s = o->u.prism.conic_sweep ?
			   fmax(1, fmax(fabs(o->u.prism.h1), fabs(o->u.prism.h2))) : 1;
		return sweep_box(o->u.prism.points, o->u.prism.npoints,
				 o->u.prism.h1, o->u.prism.h2, s);
	}
	case OBJ_LATHE:
	case OBJ_SOR:
		return lathe_box(o->u.lathe.points, o->u.lathe.npoints);
	default:
		return unbounded();
	}
}

struct aabb sc_object_bounds(const struct sc_object *o)
{
	if (o->inverse || o->kind == OBJ_PLANE)
		return unbounded();
	if (sc_is_csg(o))
		return csg_box(o);
	struct aabb b = leaf_local_box(o);
	if (!isfinite(b.lo.x) || !o->has_xf)
		return b;
	return xf_aabb(&o->xf.fwd, b);
}

bool sc_bounds_finite(struct aabb b)
{
	return isfinite(b.lo.x) && isfinite(b.lo.y) && isfinite(b.lo.z) &&
	       isfinite(b.hi.x) && isfinite(b.hi.y) && isfinite(b.hi.z);
}
