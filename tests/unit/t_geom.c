/*
 * t_geom: the primitives and CSG against answers worked out independently:
 * closed-form hits for spheres, ellipsoids, boxes, cylinders, cones, discs
 * and tori (including rays from inside, parallel to faces, through edges
 * and vertices, and grazing ones), prisms, lathes and sors compared with
 * the box or cylinder they equal, the law that a ray entering a solid goes
 * from outside to inside at its first hit (for every solid kind and
 * spline), and the entering/leaving sequence of CSG along a ray.  Also:
 * the root solver against what a Sturm sequence would find (close root
 * pairs, near misses, rays grazing a torus anywhere), and charts that
 * follow their object's transform.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "accel/mesh_bvh.h"
#include "base/alloc.h"
#include "base/xform.h"
#include "geom/geom.h"
#include "scene/kind.h"
#include "scene/scene.h"

#define TEST_SEED 88172645463325252ull
#include "test_random.h"
#include "test_shapes.h"

#define assert_near(a, b, tol) \
	assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static struct arena arena;


static struct sc_object *new_obj(enum sc_object_kind kind)
{
	struct sc_object *o = ARENA_NEW(&arena, struct sc_object);
	o->kind = kind;
	o->xf = xf_identity();
	return o;
}

static void transform(struct sc_object *o, struct xform t)
{
	o->xf = xf_then(o->xf, t);
	o->has_xf = true;
}

static struct shape *make(const struct sc_object *o)
{
	struct shape *s = ARENA_NEW(&arena, struct shape);
	if (o->kind == OBJ_MESH)
		assert_true(mesh_bvh_init(s, o, &arena));
	else
		assert_true(shape_init_primitive(s, o, &arena));
	return s;
}

static struct shape *make_csg(enum csg_op op, struct shape **children,
			      size_t n, bool inverse)
{
	struct sc_object *o = new_obj(OBJ_UNION);
	o->inverse = inverse;
	struct shape *s = ARENA_NEW(&arena, struct shape);
	shape_init_csg(s, op, o);
	s->u.csg.children = ARENA_ARRAY(&arena, struct shape *, n);
	memcpy(s->u.csg.children, children, n * sizeof *children);
	s->u.csg.nchildren = n;
	return s;
}

static struct sc_object *sphere_obj(struct vec3 c, double r)
{
	struct sc_object *o = new_obj(OBJ_SPHERE);
	o->u.sphere.centre = c;
	o->u.sphere.radius = r;
	return o;
}

static struct sc_object *box_obj(struct vec3 a, struct vec3 b)
{
	struct sc_object *o = new_obj(OBJ_BOX);
	o->u.box.corner1 = a;
	o->u.box.corner2 = b;
	return o;
}

static struct sc_object *cylinder_obj(struct vec3 a, struct vec3 b, double r,
				      bool open)
{
	struct sc_object *o = new_obj(OBJ_CYLINDER);
	o->u.cylinder.base = a;
	o->u.cylinder.cap = b;
	o->u.cylinder.radius = r;
	o->u.cylinder.open = open;
	return o;
}

static struct sc_object *outline_obj(enum sc_object_kind kind,
				     enum sc_spline_kind spline,
				     const struct vec2 *pts, size_t n)
{
	struct sc_object *o = new_obj(kind);
	struct vec2 *p = ARENA_ARRAY(&arena, struct vec2, n);
	memcpy(p, pts, n * sizeof *p);
	if (kind == OBJ_PRISM) {
		o->u.prism.spline = spline;
		o->u.prism.points = p;
		o->u.prism.npoints = n;
	} else {
		o->u.profile.spline = spline;
		o->u.profile.points = p;
		o->u.profile.npoints = n;
	}
	return o;
}

static bool hit(const struct shape *s, struct vec3 o, struct vec3 d,
		struct geom_hit *h)
{
	struct geom_ray r = { o, d, 0, INFINITY };
	return shape_intersect(s, &r, h);
}

/* All hits along the ray, in order. */
static void assert_vec_near(struct vec3 a, struct vec3 b, double tol)
{
	assert_near(a.x, b.x, tol);
	assert_near(a.y, b.y, tol);
	assert_near(a.z, b.z, tol);
}

/* ------------------------------------------------------------- poly */

static void t_poly_known_roots(void **state)
{
	(void)state;
	for (int trial = 0; trial < 2000; trial++) {
		int n = 3 + trial % 4;
		double roots[6], c[7] = { 1 };
		for (int i = 0; i < n; i++)
			roots[i] = 0.05 + 0.15 * i + rnd_in(0, 0.05);
		/* multiply out (x - r_i), scaled */
		int deg = 0;
		for (int i = 0; i < n; i++) {
			c[deg + 1] = 0;
			for (int k = deg + 1; k > 0; k--)
				c[k] = c[k - 1] - roots[i] * c[k];
			c[0] = -roots[i] * c[0];
			deg++;
		}
		double out[6];
		int m = poly_roots(c, n, 0, 1, out);
		assert_int_equal(m, n);
		for (int i = 0; i < n; i++)
			assert_near(out[i], roots[i], 1e-9);
	}
}

static void t_poly_degenerate(void **state)
{
	(void)state;
	/* leading coefficient zero: a quadratic in quartic clothing */
	double c[5] = { 0.06, -0.5, 1, 0, 0 }, out[4];
	assert_int_equal(poly_roots(c, 4, 0, 1, out), 2);
	assert_near(out[0], 0.2, 1e-12);
	assert_near(out[1], 0.3, 1e-12);
	/* x^2 + 1: none */
	double d[3] = { 1, 0, 1 };
	assert_int_equal(poly_roots(d, 2, -10, 10, out), 0);
	/* a root at the end of the interval */
	double e[4] = { -1, 0, 0, 1 };
	assert_int_equal(poly_roots(e, 3, 0, 1, out), 1);
	assert_near(out[0], 1, 1e-15);
}

/* Multiplies c (degree *deg) by x^2 + b x + k. */
static void times_quadratic(double *c, int *deg, double b, double k)
{
	double out[7] = { 0 };
	for (int i = 0; i <= *deg; i++) {
		out[i] += k * c[i];
		out[i + 1] += b * c[i];
		out[i + 2] += c[i];
	}
	*deg += 2;
	memcpy(c, out, sizeof out);
}

/* What POV-Ray's sturm would add: a Sturm sequence counts every distinct
 * real root, including a pair so close that a solver looking for sign
 * changes on a coarse grid misses it.  poly_roots brackets each root
 * between the critical points, so it finds the same: polynomials of degree
 * 3 to 6 with a pair of roots 1e-1 to 1e-7 apart (both found, as exactly
 * as their double coefficients define them: 1e-15 over the spacing) and a
 * complex pair 1e-1 to 1e-7 off the real axis (no root there), beside
 * spread simple roots. */
static void t_poly_close_pairs_and_near_misses(void **state)
{
	(void)state;
	for (int trial = 0; trial < 4000; trial++) {
		int deg = 0, extra = 1 + trial % 3;	/* degree 3 + 1..3 */
		bool pair = trial % 2 == 0;
		double c[7] = { 1 }, want[6];
		int nwant = 0;
		double a = rnd_in(0.2, 0.8), d = pow(10, -1 - (trial / 2) % 7);
		/* (x - a)(x - a - d), or (x - a)^2 + d^2 */
		times_quadratic(c, &deg, -(2 * a + (pair ? d : 0)),
				pair ? a * (a + d) : a * a + d * d);
		if (pair) {
			want[nwant++] = a;
			want[nwant++] = a + d;
		}
		for (int i = 0; i < extra; i++) {
			double r = i == 0 ? rnd_in(-0.9, -0.1) : rnd_in(1.1, 1.9) + i;
			double next[7] = { 0 };
			for (int k = 0; k <= deg; k++) {
				next[k] -= r * c[k];
				next[k + 1] += c[k];
			}
			deg++;
			memcpy(c, next, sizeof next);
		}
		double out[6];
		int m = poly_roots(c, deg, 0, 1, out);
		assert_int_equal(m, nwant);
		for (int i = 0; i < m; i++)
			assert_near(out[i], want[i], 1e-15 / d + 1e-12);
	}
}

/* ---------------------------------------------------------- spheres */

static void t_sphere_analytic(void **state)
{
	(void)state;
	struct shape *s = make(sphere_obj(v3(1, 2, 3), 2));
	struct geom_hit h;
	/* from outside along x, direction of length 3: t in units of it */
	assert_true(hit(s, v3(-9, 2, 3), v3(3, 0, 0), &h));
	assert_near(h.t, 8.0 / 3, 1e-14);
	assert_vec_near(h.n, v3(-1, 0, 0), 1e-14);
	assert_vec_near(h.p, v3(-1, 2, 3), 1e-14);
	/* from the centre: the far side, normal along the ray (leaving) */
	assert_true(hit(s, v3(1, 2, 3), v3(0, 0.5, 0), &h));
	assert_near(h.t, 4, 1e-14);
	assert_true(h.n.y > 0.999);
	/* tangent rays: just inside hits, just outside misses */
	assert_true(hit(s, v3(-9, 2 + 2 - 1e-7, 3), v3(1, 0, 0), &h));
	assert_false(hit(s, v3(-9, 2 + 2 + 1e-7, 3), v3(1, 0, 0), &h));
	/* behind the origin: nothing */
	assert_false(hit(s, v3(5, 2, 3), v3(1, 0, 0), &h));
	assert_true(shape_inside(s, v3(1, 3.9, 3)));
	assert_false(shape_inside(s, v3(1, 4.1, 3)));
}

/* An ellipsoid from a scaled, rotated, translated unit sphere against the
 * quadric solved directly in world space. */
static void t_sphere_transformed(void **state)
{
	(void)state;
	struct sc_object *o = sphere_obj(v3(0, 0, 0), 1);
	struct xform sc;
	assert_true(xf_scale(v3(2, 1, 0.5), &sc));
	transform(o, sc);
	transform(o, xf_rotate(v3(0, 0, 90)));
	transform(o, xf_translate(v3(1, -1, 2)));
	struct shape *s = make(o);
	/* rotating by 90 about z sends x to y: the semi-axes are 1 (x), 2 (y),
	 * 0.5 (z) around (1, -1, 2) */
	struct vec3 ax = v3(1, 2, 0.5);
	for (int i = 0; i < 500; i++) {
		struct vec3 org = v3_add(v3(1, -1, 2), v3_scale(rnd_unit(), 5));
		struct vec3 target = v3(1 + rnd_in(-1, 1), -1 + rnd_in(-2, 2),
					2 + rnd_in(-0.5, 0.5));
		struct vec3 d = v3_scale(v3_sub(target, org), rnd_in(0.3, 3));
		struct vec3 f = v3_sub(org, v3(1, -1, 2));
		struct vec3 fs = v3(f.x / ax.x, f.y / ax.y, f.z / ax.z);
		struct vec3 ds = v3(d.x / ax.x, d.y / ax.y, d.z / ax.z);
		double a = v3_dot(ds, ds), b = v3_dot(fs, ds);
		double c = v3_dot(fs, fs) - 1, disc = b * b - a * c;
		struct geom_hit h;
		bool got = hit(s, org, d, &h);
		if (disc < 0) {
			assert_false(got);
			continue;
		}
		double t = (-b - sqrt(disc)) / a;
		if (t <= 0)
			continue;
		assert_true(got);
		assert_near(h.t, t, 1e-9 * t);
		struct vec3 p = v3_sub(h.p, v3(1, -1, 2));
		struct vec3 g = v3_normalize(v3(p.x / (ax.x * ax.x),
						p.y / (ax.y * ax.y),
						p.z / (ax.z * ax.z)));
		assert_vec_near(h.n, g, 1e-9);
	}
}

/* ------------------------------------------------------------ boxes */

static void t_box_faces_edges_vertices(void **state)
{
	(void)state;
	struct shape *s = make(box_obj(v3(1, 2, 3), v3(-1, -2, -3)));
	struct geom_hit h;
	assert_true(hit(s, v3(-5, 0, 0), v3(1, 0, 0), &h));
	assert_near(h.t, 4, 0);
	assert_int_equal(h.face, 0);
	assert_vec_near(h.n, v3(-1, 0, 0), 0);
	/* from inside: the exit face */
	assert_true(hit(s, v3(0, 0, 0), v3(0, 0, -2), &h));
	assert_near(h.t, 1.5, 0);
	assert_int_equal(h.face, 4);
	/* parallel to the x faces, inside their slab and outside it */
	assert_true(hit(s, v3(0.5, -9, 0), v3(0, 1, 0), &h));
	assert_int_equal(h.face, 2);
	assert_false(hit(s, v3(1.5, -9, 0), v3(0, 1, 0), &h));
	/* in the plane of a face: grazing, still on the closed box */
	assert_true(hit(s, v3(1, -9, 0), v3(0, 1, 0), &h));
	/* through a vertex and through an edge */
	assert_true(hit(s, v3(-2, -3, -4), v3(1, 1, 1), &h));
	assert_near(h.t, 1, 1e-15);
	assert_vec_near(h.p, v3(-1, -2, -3), 1e-15);
	assert_true(hit(s, v3(-2, -3, 0), v3(1, 1, 0), &h));
	assert_near(h.t, 1, 1e-15);
	/* touching a vertex from outside, and passing just beside it */
	assert_true(hit(s, v3(-2, -3, -2), v3(1, 1, -1), &h));
	assert_vec_near(h.p, v3(-1, -2, -3), 1e-15);
	assert_false(hit(s, v3(-2, -3.001, -2), v3(1, 1, -1), &h));
	assert_true(shape_inside(s, v3(0.9, 1.9, 2.9)));
	assert_false(shape_inside(s, v3(0.9, 2.1, 2.9)));
}

static void t_box_rotated(void **state)
{
	(void)state;
	struct sc_object *o = box_obj(v3(-1, -1, -1), v3(1, 1, 1));
	transform(o, xf_rotate(v3(0, 45, 0)));
	struct shape *s = make(o);
	struct geom_hit h;
	/* the rotated cube's corner points along -x at distance sqrt 2 */
	assert_true(hit(s, v3(-5, 0, 0), v3(1, 0, 0), &h));
	assert_near(h.t, 5 - sqrt(2), 1e-12);
	/* a ray at z = 0.5 hits the face x + z = -sqrt 2 (normal (-1,0,-1)) or
	 * x - z = -sqrt 2 depending on the sense; either way |x| + |z| = sqrt2 */
	assert_true(hit(s, v3(-5, 0, 0.5), v3(1, 0, 0), &h));
	assert_near(fabs(h.p.x) + fabs(h.p.z), sqrt(2), 1e-12);
	assert_near(fabs(h.n.x), sqrt(0.5), 1e-12);
	assert_near(fabs(h.n.z), sqrt(0.5), 1e-12);
	assert_true(h.n.x < 0);
}

/* --------------------------------------------------- planes, discs */

static void t_plane(void **state)
{
	(void)state;
	struct sc_object *o = new_obj(OBJ_PLANE);
	o->u.plane.normal = v3(0, 2, 0);
	o->u.plane.distance = 1;
	struct shape *s = make(o);
	struct geom_hit h;
	assert_true(hit(s, v3(3, 0, 4), v3(0, 0.5, 0), &h));
	assert_near(h.t, 2, 0);
	assert_near(h.p.y, 1, 0);
	assert_vec_near(h.n, v3(0, 1, 0), 0);
	assert_false(hit(s, v3(3, 0, 4), v3(1, 0, 0), &h));
	assert_true(shape_inside(s, v3(0, 0.9, 0)));
	assert_false(shape_inside(s, v3(0, 1.1, 0)));
	struct aabb b;
	assert_false(shape_bounds(s, &b));
}

static void t_disc_with_hole(void **state)
{
	(void)state;
	struct sc_object *o = new_obj(OBJ_DISC);
	o->u.disc.centre = v3(1, 1, 1);
	o->u.disc.normal = v3(0, 0, 3);
	o->u.disc.radius = 2;
	o->u.disc.hole_radius = 1;
	struct shape *s = make(o);
	struct geom_hit h;
	assert_true(hit(s, v3(2.5, 1, 5), v3(0, 0, -1), &h));
	assert_near(h.t, 4, 1e-14);
	assert_vec_near(h.n, v3(0, 0, 1), 1e-15);
	assert_false(hit(s, v3(1.5, 1, 5), v3(0, 0, -1), &h));
	assert_false(hit(s, v3(3.5, 1, 5), v3(0, 0, -1), &h));
	assert_true(shape_inside(s, v3(0, 0, 0.5)));
}

/* ------------------------------------------------ cylinders, cones */

static void t_cylinder(void **state)
{
	(void)state;
	struct shape *s = make(cylinder_obj(v3(0, 0, 0), v3(0, 2, 0), 1, false));
	struct geom_hit h;
	assert_true(hit(s, v3(-5, 1, 0), v3(1, 0, 0), &h));
	assert_near(h.t, 4, 1e-14);
	assert_vec_near(h.n, v3(-1, 0, 0), 1e-14);
	assert_int_equal(h.face, 0);
	assert_true(hit(s, v3(0.5, 5, 0), v3(0, -1, 0), &h));
	assert_near(h.t, 3, 1e-14);
	assert_vec_near(h.n, v3(0, 1, 0), 1e-14);
	assert_int_equal(h.face, 2);
	/* from inside, up the axis: the top cap */
	assert_true(hit(s, v3(0, 1, 0), v3(0, 1, 0), &h));
	assert_near(h.t, 1, 1e-14);
	/* open: a ray down the inside never meets the wall */
	struct shape *open = make(cylinder_obj(v3(0, 0, 0), v3(0, 2, 0), 1, true));
	assert_false(hit(open, v3(0.5, 5, 0), v3(0, -1, 0), &h));
	/* a slanted axis: the ray across the middle stops at the radius */
	struct shape *sl = make(cylinder_obj(v3(1, 1, 1), v3(3, 3, 3), 0.5, false));
	struct vec3 mid = v3(2, 2, 2), across = v3_normalize(v3(1, -1, 0));
	assert_true(hit(sl, v3_madd(mid, across, -4), across, &h));
	assert_near(h.t, 3.5, 1e-12);
	assert_true(shape_inside(sl, mid));
	assert_false(shape_inside(sl, v3(3.1, 3.1, 3.1)));
}

static void t_cone(void **state)
{
	(void)state;
	struct sc_object *o = new_obj(OBJ_CONE);
	o->u.cone.base = v3(0, 0, 0);
	o->u.cone.base_radius = 1;
	o->u.cone.cap = v3(0, 1, 0);
	o->u.cone.cap_radius = 0;
	struct shape *s = make(o);
	struct geom_hit h;
	assert_true(hit(s, v3(-5, 0.5, 0), v3(1, 0, 0), &h));
	assert_near(h.t, 4.5, 1e-12);
	assert_vec_near(h.n, v3(-sqrt(0.5), sqrt(0.5), 0), 1e-12);
	assert_true(hit(s, v3(0.25, 5, 0), v3(0, -1, 0), &h));
	assert_near(h.t, 4.25, 1e-12);
	/* the base cap from below */
	assert_true(hit(s, v3(0.5, -5, 0), v3(0, 1, 0), &h));
	assert_near(h.t, 5, 1e-12);
	assert_int_equal(h.face, 1);
	/* the frustum r 2 -> 1 over height 2: a ray at height 1 meets r 1.5 */
	struct sc_object *f = new_obj(OBJ_CONE);
	f->u.cone.base = v3(0, 0, 0);
	f->u.cone.base_radius = 2;
	f->u.cone.cap = v3(0, 0, 2);
	f->u.cone.cap_radius = 1;
	struct shape *fs = make(f);
	assert_true(hit(fs, v3(0, -5, 1), v3(0, 1, 0), &h));
	assert_near(h.t, 3.5, 1e-12);
}

/* -------------------------------------------------------------- torus */

static double torus_f(struct vec3 p, double R, double r)
{
	double q = v3_dot(p, p) + R * R - r * r;
	return q * q - 4 * R * R * (p.x * p.x + p.z * p.z);
}

static void t_torus_axis_and_grazing(void **state)
{
	(void)state;
	struct sc_object *o = new_obj(OBJ_TORUS);
	o->u.torus.major = 2;
	o->u.torus.minor = 0.5;
	struct shape *s = make(o);
	struct geom_hit h[8];
	assert_int_equal(all_hits(s, v3(-5, 0, 0), v3(1, 0, 0), h, 8), 4);
	assert_near(h[0].t, 2.5, 1e-12);
	assert_near(h[1].t, 3.5, 1e-12);
	assert_near(h[2].t, 6.5, 1e-12);
	assert_near(h[3].t, 7.5, 1e-12);
	assert_true(h[1].n.x > 0.999);	/* the inner wall faces the hole */
	/* grazing the top of the tube: just below hits near x = +-2 */
	assert_int_equal(all_hits(s, v3(-5, 0.5 - 1e-9, 0), v3(1, 0, 0), h, 8), 4);
	assert_near(h[0].p.x, -2, 1e-3);
	assert_int_equal(all_hits(s, v3(-5, 0.5 + 1e-9, 0), v3(1, 0, 0), h, 8), 0);
	/* grazing the outer equator: x = +-sqrt(2.5^2 - z^2) */
	for (int k = 3; k <= 12; k++) {
		double e = pow(10, -k), z = 2.5 - e;
		int n = all_hits(s, v3(-5, 0, z), v3(1, 0, 0), h, 8);
		assert_int_equal(n, 2);
		double x = sqrt(2.5 * 2.5 - z * z);
		/* a near-double root: exact to 1e-9 of the torus' size */
		assert_near(h[0].p.x, -x, 2.5e-9);
		assert_near(h[1].p.x, x, 2.5e-9);
		assert_near(torus_f(h[0].p, 2, 0.5), 0, 1e-12);
	}
}

/* Random rays: every root is on the surface and their number equals the
 * sign changes of the implicit function sampled finely along the ray. */
static void t_torus_random(void **state)
{
	(void)state;
	struct sc_object *o = new_obj(OBJ_TORUS);
	o->u.torus.major = 1;
	o->u.torus.minor = 0.3;
	struct shape *s = make(o);
	int checked = 0;
	for (int i = 0; i < 300; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 3);
		struct vec3 d = v3_sub(v3_scale(rnd_unit(), 1.2), org);
		struct geom_hit h[8];
		int n = all_hits(s, org, d, h, 8);
		for (int k = 0; k < n; k++)
			assert_near(torus_f(h[k].p, 1, 0.3), 0, 1e-12);
		int changes = 0, steps = 40000;
		double prev = torus_f(org, 1, 0.3), tmin_gap = 1;
		for (int k = 1; k <= steps; k++) {
			double f = torus_f(v3_madd(org, d, 4.0 * k / steps), 1, 0.3);
			changes += (f > 0) != (prev > 0);
			prev = f;
		}
		for (int k = 1; k < n; k++)
			tmin_gap = fmin(tmin_gap, h[k].t - h[k - 1].t);
		if (tmin_gap < 1e-3)
			continue;	/* too close for the sampling to see */
		if (n != changes)
			print_message("ray %d: %d roots, %d changes, t0 %g\n", i, n,
				      changes, n ? h[0].t : -1);
		assert_int_equal(n, changes);
		checked++;
	}
	assert_true(checked > 250);
}

/* ---------------------------------------------- triangles, polygons */

static void t_triangle(void **state)
{
	(void)state;
	struct sc_object *o = new_obj(OBJ_TRIANGLE);
	o->u.triangle.v[0] = v3(0, 0, 0);
	o->u.triangle.v[1] = v3(1, 0, 0);
	o->u.triangle.v[2] = v3(0, 1, 0);
	o->u.triangle.n[0] = v3(0, 0, 1);
	o->u.triangle.n[1] = v3(1, 0, 1);
	o->u.triangle.n[2] = v3(0, 1, 1);
	o->u.triangle.smooth = true;
	struct shape *s = make(o);
	struct geom_hit h;
	assert_true(hit(s, v3(0.25, 0.25, 2), v3(0, 0, -1), &h));
	assert_near(h.t, 2, 1e-15);
	assert_vec_near(h.n, v3(0, 0, 1), 1e-15);
	/* shading normal: the barycentric mix of the corner normals */
	struct vec3 ns = v3_normalize(v3(0.25 * 1 + 0.25 * 0, 0.25, 1));
	assert_vec_near(h.ns, ns, 1e-12);
	/* an edge, a vertex, and just outside the hypotenuse */
	assert_true(hit(s, v3(0.5, 0, 1), v3(0, 0, -1), &h));
	assert_true(hit(s, v3(0.5, 0.5, 1), v3(0, 0, -1), &h));
	assert_true(hit(s, v3(0, 0, 1), v3(0, 0, -1), &h));
	assert_false(hit(s, v3(0.5, 0.5 + 1e-12, 1), v3(0, 0, -1), &h));
	/* parallel to the plane */
	assert_false(hit(s, v3(-1, 0.2, 0), v3(1, 0, 0), &h));
}

static void t_polygon_hole(void **state)
{
	(void)state;
	/* a 4x4 square with a 2x2 hole, in the plane z = 1; the inner square
	 * is left unclosed, as POV-Ray allows */
	struct vec3 pts[] = {
		{ -2, -2, 1 }, { 2, -2, 1 }, { 2, 2, 1 }, { -2, 2, 1 }, { -2, -2, 1 },
		{ -1, -1, 1 }, { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 },
	};
	struct sc_object *o = new_obj(OBJ_POLYGON);
	o->u.polygon.points = pts;
	o->u.polygon.npoints = sizeof pts / sizeof pts[0];
	struct shape *s = make(o);
	struct geom_hit h;
	assert_false(hit(s, v3(0, 0, 5), v3(0, 0, -1), &h));
	assert_true(hit(s, v3(1.5, 0, 5), v3(0, 0, -1), &h));
	assert_near(h.t, 4, 1e-14);
	assert_near(fabs(h.n.z), 1, 1e-15);
	assert_false(hit(s, v3(2.5, 0, 5), v3(0, 0, -1), &h));
	assert_true(hit(s, v3(-1.5, 1.9, 5), v3(0, 0, -1), &h));
}

/* ------------------------------------- prisms, lathes, sors vs boxes */

static void compare_first_hits_tol(const struct shape *a,
				   const struct shape *b, double size, int rays,
				   double tol)
{
	for (int i = 0; i < rays; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 4 * size);
		struct vec3 d = v3_sub(v3_scale(rnd_unit(), size), org);
		struct geom_hit ha, hb;
		bool ga = hit(a, org, d, &ha), gb = hit(b, org, d, &hb);
		assert_int_equal(ga, gb);
		if (!ga)
			continue;
		assert_near(ha.t, hb.t, tol);
		assert_vec_near(ha.n, hb.n, 1e2 * tol);
	}
}

static void compare_first_hits(const struct shape *a, const struct shape *b,
			       double size, int rays)
{
	compare_first_hits_tol(a, b, size, rays, 1e-9);
}

static void t_prism_linear_is_box(void **state)
{
	(void)state;
	struct vec2 sq[] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 }, { -1, -1 } };
	struct sc_object *o = outline_obj(OBJ_PRISM, SPLINE_LINEAR, sq, 5);
	o->u.prism.h1 = 3;
	o->u.prism.h2 = -2;
	struct shape *p = make(o);
	struct shape *b = make(box_obj(v3(-1, -2, -1), v3(1, 3, 1)));
	compare_first_hits(p, b, 2, 3000);
	for (int i = 0; i < 1000; i++) {
		struct vec3 q = v3(rnd_in(-2, 2), rnd_in(-3, 4), rnd_in(-2, 2));
		assert_int_equal(shape_inside(p, q), shape_inside(b, q));
	}
	/* open: straight down the inside finds nothing */
	o->u.prism.open = true;
	struct shape *open = make(o);
	struct geom_hit h;
	assert_false(hit(open, v3(0.2, 9, 0.3), v3(0, -1, 0), &h));
}

/* A prism with a square hole (two sub-outlines, even-odd). */
static void t_prism_two_outlines(void **state)
{
	(void)state;
	struct vec2 pts[] = {
		{ -2, -2 }, { 2, -2 }, { 2, 2 }, { -2, 2 }, { -2, -2 },
		{ -1, -1 }, { -1, 1 }, { 1, 1 }, { 1, -1 }, { -1, -1 },
	};
	struct sc_object *o = outline_obj(OBJ_PRISM, SPLINE_LINEAR, pts, 10);
	o->u.prism.h1 = 0;
	o->u.prism.h2 = 1;
	struct shape *s = make(o);
	struct geom_hit h[8];
	/* along x at mid height: in at -2, out at -1 (into the hole: normal
	 * +x, facing the hole), in at 1, out at 2 */
	assert_int_equal(all_hits(s, v3(-5, 0.5, 0), v3(1, 0, 0), h, 8), 4);
	double xs[4] = { -2, -1, 1, 2 }, nx[4] = { -1, 1, -1, 1 };
	for (int k = 0; k < 4; k++) {
		assert_near(h[k].p.x, xs[k], 1e-12);
		assert_near(h[k].n.x, nx[k], 1e-12);
	}
	assert_false(shape_inside(s, v3(0, 0.5, 0)));
	assert_true(shape_inside(s, v3(1.5, 0.5, 0)));
}

/* The law every solid obeys: at the first hit of a ray from outside the
 * ray goes from outside to inside, against the normal. */
static void entry_law(const struct shape *s, struct vec3 centre, double size,
		      int rays)
{
	int seen = 0;
	for (int i = 0; i < rays; i++) {
		struct vec3 org = v3_add(centre, v3_scale(rnd_unit(), 4 * size));
		struct vec3 target = v3_add(centre, v3_scale(rnd_unit(), size));
		struct vec3 d = v3_normalize(v3_sub(target, org));
		if (shape_inside(s, org))
			continue;
		struct geom_hit h;
		if (!hit(s, org, d, &h))
			continue;
		double c = v3_dot(d, h.n);
		if (fabs(c) < 0.05)
			continue;	/* grazing: the probes below would miss */
		double e = 1e-6 * size;
		assert_true(c < 0);
		assert_false(shape_inside(s, v3_madd(h.p, d, -e / -c)));
		assert_true(shape_inside(s, v3_madd(h.p, d, e / -c)));
		seen++;
	}
	assert_true(seen > rays / 10);
}

static void t_prism_conic(void **state)
{
	(void)state;
	struct vec2 sq[] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 }, { -1, -1 } };
	struct sc_object *o = outline_obj(OBJ_PRISM, SPLINE_LINEAR, sq, 5);
	o->u.prism.conic_sweep = true;
	o->u.prism.h1 = 0.5;
	o->u.prism.h2 = 1;
	struct shape *s = make(o);
	for (int i = 0; i < 2000; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 4);
		struct vec3 d = v3_sub(v3(rnd_in(-1, 1), rnd_in(0.4, 1.1),
					  rnd_in(-1, 1)), org);
		struct geom_hit h;
		if (!hit(s, org, d, &h))
			continue;
		double m = fmax(fabs(h.p.x), fabs(h.p.z));
		if (h.face >= 2)
			assert_near(m, h.p.y, 1e-9);
		else
			assert_true(m <= h.p.y + 1e-12 &&
				    (h.p.y == 0.5 || h.p.y == 1));
	}
	entry_law(s, v3(0, 0.75, 0), 1, 3000);
}

static void t_prism_curved_splines(void **state)
{
	(void)state;
	/* a circle of radius 1 from four bezier quarters */
	double k = 0.5522847498;
	struct vec2 bz[] = {
		{ 1, 0 }, { 1, k }, { k, 1 }, { 0, 1 },
		{ 0, 1 }, { -k, 1 }, { -1, k }, { -1, 0 },
		{ -1, 0 }, { -1, -k }, { -k, -1 }, { 0, -1 },
		{ 0, -1 }, { k, -1 }, { 1, -k }, { 1, 0 },
	};
	struct sc_object *o = outline_obj(OBJ_PRISM, SPLINE_BEZIER, bz, 16);
	o->u.prism.h1 = -1;
	o->u.prism.h2 = 1;
	struct shape *s = make(o);
	entry_law(s, v3(0, 0, 0), 1, 3000);
	struct geom_hit h;
	assert_true(hit(s, v3(-5, 0, 0), v3(1, 0, 0), &h));
	assert_near(h.p.x, -1, 1e-12);
	assert_vec_near(h.n, v3(-1, 0, 0), 1e-9);
	/* cubic (Catmull-Rom) and quadratic outlines of a rounded square,
	 * closed as POV-Ray wants them */
	struct vec2 cu[] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 },
			     { -1, -1 }, { 1, -1 }, { 1, 1 } };
	o = outline_obj(OBJ_PRISM, SPLINE_CUBIC, cu, 7);
	o->u.prism.h1 = 0;
	o->u.prism.h2 = 1;
	entry_law(make(o), v3(0, 0.5, 0), 1, 3000);
	struct vec2 qu[] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 },
			     { -1, -1 }, { 1, -1 } };
	o = outline_obj(OBJ_PRISM, SPLINE_QUADRATIC, qu, 6);
	o->u.prism.h1 = 0;
	o->u.prism.h2 = 1;
	entry_law(make(o), v3(0, 0.5, 0), 1, 3000);
}

static void t_lathe_is_cylinder(void **state)
{
	(void)state;
	struct vec2 pr[] = { { 0, 0 }, { 1, 0 }, { 1, 2 }, { 0, 2 } };
	struct shape *l = make(outline_obj(OBJ_LATHE, SPLINE_LINEAR, pr, 4));
	struct shape *c = make(cylinder_obj(v3(0, 0, 0), v3(0, 2, 0), 1, false));
	compare_first_hits(l, c, 1.5, 3000);
	/* horizontal rays exactly at a vertex height and at the axis */
	struct geom_hit h;
	assert_true(hit(l, v3(-5, 1, 0), v3(1, 0, 0), &h));
	assert_near(h.t, 4, 1e-12);
	/* a cone frustum piece: radius 2 at y 0 to 1 at y 1 */
	struct vec2 fr[] = { { 2, 0 }, { 1, 1 } };
	struct shape *f = make(outline_obj(OBJ_LATHE, SPLINE_LINEAR, fr, 2));
	assert_true(hit(f, v3(0, 0.5, -5), v3(0, 0, 1), &h));
	assert_near(h.p.z, -1.5, 1e-12);
	assert_vec_near(h.n, v3_normalize(v3(0, 1, -1)), 1e-12);
}

static void t_lathe_curved(void **state)
{
	(void)state;
	/* a closed goblet-like outline through the axis */
	struct vec2 cu[] = { { 0, -0.2 }, { 0, 0 }, { 1, 0.2 }, { 0.6, 1 },
			     { 0.9, 2 }, { 0, 2.2 }, { 0, 2.4 } };
	struct shape *c = make(outline_obj(OBJ_LATHE, SPLINE_CUBIC, cu, 7));
	entry_law(c, v3(0, 1.1, 0), 1.2, 3000);
	struct vec2 qu[] = { { 0, -0.2 }, { 0, 0 }, { 1, 0.5 }, { 0.5, 1.5 },
			     { 0, 2 } };
	struct shape *q = make(outline_obj(OBJ_LATHE, SPLINE_QUADRATIC, qu, 5));
	entry_law(q, v3(0, 1, 0), 1.2, 3000);
	struct vec2 bz[] = { { 0, 0 }, { 1.2, 0 }, { 1.2, 2 }, { 0, 2 } };
	struct shape *b = make(outline_obj(OBJ_LATHE, SPLINE_BEZIER, bz, 4));
	entry_law(b, v3(0, 1, 0), 1.2, 3000);
	/* nearly horizontal rays: the hit is on the surface */
	for (int k = 2; k <= 10; k++) {
		struct geom_hit h;
		double dy = pow(10, -k);
		assert_true(hit(b, v3(-5, 1, 0.1), v3(1, dy, 0), &h));
		struct vec3 p = h.p;
		assert_near(p.y, 1 + h.t * dy, 1e-9);
	}
}

static void t_sor_is_cylinder(void **state)
{
	(void)state;
	struct vec2 pr[] = { { 1, -1 }, { 1, 0 }, { 1, 2 }, { 1, 3 } };
	struct shape *s = make(outline_obj(OBJ_SOR, SPLINE_CUBIC, pr, 4));
	struct shape *c = make(cylinder_obj(v3(0, 0, 0), v3(0, 2, 0), 1, false));
	compare_first_hits(s, c, 1.5, 3000);
}

static void t_sor_vase(void **state)
{
	(void)state;
	struct vec2 pr[] = { { 0.5, -0.5 }, { 0.6, 0 }, { 1, 0.5 }, { 0.4, 1.2 },
			     { 0.7, 2 }, { 0.8, 2.5 } };
	struct sc_object *o = outline_obj(OBJ_SOR, SPLINE_CUBIC, pr, 6);
	struct shape *s = make(o);
	entry_law(s, v3(0, 1, 0), 1.2, 3000);
	/* every side hit has r^2 = f(y): between the points, r matches at
	 * the interpolated points themselves */
	struct geom_hit h;
	assert_true(hit(s, v3(-5, 0.5, 0), v3(1, 0, 0), &h));
	assert_near(h.p.x, -1, 1e-12);
	assert_true(hit(s, v3(-5, 1.2, 0), v3(1, 0, 0), &h));
	assert_near(h.p.x, -0.4, 1e-12);
	/* grazing and horizontal rays stay on the surface */
	for (int k = 1; k <= 12; k++) {
		double dy = pow(10, -k);
		if (!hit(s, v3(-5, 0.8, 0.05), v3(1, dy, 0), &h))
			continue;
		assert_near(h.p.y, 0.8 + h.t * dy, 1e-9);
	}
}

/* The chart is the surface's own, in shape space, scaled to world
 * lengths: the same object turned, moved and scaled by k, hit by the ray
 * moved with it, gives the same face and k times the chart.  (The chart is
 * made apart from the hit, from what the hit kept in shape space; taking
 * a world-space number there breaks this.)  Returns the hits compared. */
static int chart_follows_transform(struct sc_object *o, struct vec3 centre,
				   double size, int rays)
{
	const double k = 2.5;
	struct shape *plain = make(o);
	struct xform sc, t;
	assert_true(xf_scale(v3(k, k, k), &sc));
	t = xf_then(xf_then(sc, xf_rotate(v3(23, -41, 67))),
		    xf_translate(v3(3, -7, 11)));
	struct sc_object *moved = new_obj(o->kind);
	*moved = *o;
	transform(moved, t);
	struct shape *turned = make(moved);
	int n = 0;
	for (int i = 0; i < rays; i++) {
		struct vec3 org = v3_add(centre, v3_scale(rnd_unit(), 4 * size));
		struct vec3 to = v3_add(centre, v3_scale(rnd_unit(), size));
		struct vec3 d = v3_sub(to, org);
		struct geom_hit a, b;
		if (!hit(plain, org, d, &a))
			continue;
		assert_true(hit(turned, xf_point(&t.fwd, org), xf_dir(&t.fwd, d),
				&b));
		assert_int_equal(a.face, b.face);
		double tol = 1e-9 * k * (size + fabs(a.uv.x) + fabs(a.uv.y));
		assert_near(b.uv.x, k * a.uv.x, tol);
		assert_near(b.uv.y, k * a.uv.y, tol);
		n++;
	}
	return n;
}

static void t_chart_follows_transform(void **state)
{
	(void)state;
	struct sc_object *o;
	assert_true(chart_follows_transform(sphere_obj(v3(1, 0.5, 0), 1),
					    v3(1, 0.5, 0), 1, 500) > 100);
	assert_true(chart_follows_transform(box_obj(v3(-1, -0.5, -2),
						    v3(1, 0.5, 2)),
					    v3(0, 0, 0), 2, 500) > 100);
	o = new_obj(OBJ_PLANE);
	o->u.plane.normal = v3(0.3, 1, 0.2);
	o->u.plane.distance = 0.5;
	assert_true(chart_follows_transform(o, v3(0, 0, 0), 1, 500) > 100);
	assert_true(chart_follows_transform(cylinder_obj(v3(0, 0, 0),
							 v3(1, 2, 0), 0.6,
							 false),
					    v3(0.5, 1, 0), 1.2, 500) > 100);
	o = new_obj(OBJ_CONE);
	o->u.cone.base = v3(0, 0, 0);
	o->u.cone.base_radius = 1;
	o->u.cone.cap = v3(0, 1, 0.5);
	o->u.cone.cap_radius = 0.3;
	assert_true(chart_follows_transform(o, v3(0, 0.5, 0.25), 1, 500) > 100);
	o = new_obj(OBJ_DISC);
	o->u.disc.centre = v3(1, 1, 1);
	o->u.disc.normal = v3(0.5, 0, 3);
	o->u.disc.radius = 2;
	o->u.disc.hole_radius = 0.5;
	assert_true(chart_follows_transform(o, v3(1, 1, 1), 2, 500) > 100);
	o = new_obj(OBJ_TORUS);
	o->u.torus.major = 1;
	o->u.torus.minor = 0.4;
	assert_true(chart_follows_transform(o, v3(0, 0, 0), 1.4, 500) > 100);
	static struct vec3 pts[] = {
		{ -2, -2, 1 }, { 2, -2, 1 }, { 2, 2, 1 }, { -2, 2, 1 }, { -2, -2, 1 },
	};
	o = new_obj(OBJ_POLYGON);
	o->u.polygon.points = pts;
	o->u.polygon.npoints = sizeof pts / sizeof pts[0];
	assert_true(chart_follows_transform(o, v3(0, 0, 1), 2, 500) > 100);
	struct vec2 outline[] = { { -1, -1 }, { 1, -1 }, { 1.2, 0.5 },
				  { -0.5, 1 }, { -1, -1 } };
	for (int conic = 0; conic < 2; conic++) {
		o = outline_obj(OBJ_PRISM, SPLINE_LINEAR, outline, 5);
		o->u.prism.h1 = conic ? 0.5 : -1;
		o->u.prism.h2 = 1.5;
		o->u.prism.conic_sweep = conic;
		assert_true(chart_follows_transform(o, v3(0, 0.5, 0), 1.5, 500) >
			    100);
	}
	struct vec2 cu[] = { { 0, -0.2 }, { 0, 0 }, { 1, 0.2 }, { 0.6, 1 },
			     { 0.9, 2 }, { 0, 2.2 }, { 0, 2.4 } };
	o = outline_obj(OBJ_LATHE, SPLINE_CUBIC, cu, 7);
	assert_true(chart_follows_transform(o, v3(0, 1.1, 0), 1.2, 500) > 100);
	struct vec2 vase[] = { { 0.5, -0.5 }, { 0.6, 0 }, { 1, 0.5 },
			       { 0.4, 1.2 }, { 0.7, 2 }, { 0.8, 2.5 } };
	o = outline_obj(OBJ_SOR, SPLINE_CUBIC, vase, 6);
	assert_true(chart_follows_transform(o, v3(0, 1, 0), 1.2, 500) > 100);
}

/* The chart of a lathe or sor side is the angle about the axis times the
 * radius there, and the height; of a sor cap its x and z: checked on the
 * hit point (untransformed: shape space is world space). */
static int revolved_chart(const struct shape *s, struct vec3 centre,
			  double size, int rays)
{
	int sides = 0;
	for (int i = 0; i < rays; i++) {
		struct vec3 org = v3_add(centre, v3_scale(rnd_unit(), 4 * size));
		struct vec3 to = v3_add(centre, v3_scale(rnd_unit(), size));
		struct geom_hit h;
		if (!hit(s, org, v3_sub(to, org), &h))
			continue;
		struct vec3 p = h.p;
		bool cap = s->obj->kind == OBJ_SOR && h.face < 2;
		double rho = sqrt(p.x * p.x + p.z * p.z);
		struct vec2 want = cap ? (struct vec2){ p.x, p.z } :
			(struct vec2){ atan2(p.z, p.x) * rho, p.y };
		assert_near(h.uv.x, want.x, 1e-9);
		assert_near(h.uv.y, want.y, 1e-9);
		sides += !cap;
	}
	return sides;
}

static void t_revolved_chart(void **state)
{
	(void)state;
	struct vec2 cu[] = { { 0, -0.2 }, { 0, 0 }, { 1, 0.2 }, { 0.6, 1 },
			     { 0.9, 2 }, { 0, 2.2 }, { 0, 2.4 } };
	struct shape *l = make(outline_obj(OBJ_LATHE, SPLINE_CUBIC, cu, 7));
	assert_true(revolved_chart(l, v3(0, 1.1, 0), 1.2, 500) > 100);
	struct vec2 vase[] = { { 0.5, -0.5 }, { 0.6, 0 }, { 1, 0.5 },
			       { 0.4, 1.2 }, { 0.7, 2 }, { 0.8, 2.5 } };
	struct shape *s = make(outline_obj(OBJ_SOR, SPLINE_CUBIC, vase, 6));
	assert_true(revolved_chart(s, v3(0, 1, 0), 1.2, 500) > 100);
}

/* Rays grazing a turned torus (R 1, r 0.4) at random points of its outer
 * half (where it curves the same way in every direction, cos of the tube
 * angle > 0.5), along random tangent directions, moved h = 1e-4 .. 1e-14
 * off the tangent plane: moved in, the ray meets the surface twice near
 * the point of tangency, 2 sqrt(2 h / kappa) apart (kappa the normal
 * curvature along the ray, Euler's formula; to 5e-8 once h is below
 * 1e-6, where the rounding of the quartic's coefficients starts to show);
 * moved out, not at all.  This is where a solver that needs sturm loses
 * roots. */
static void t_torus_grazing_everywhere(void **state)
{
	(void)state;
	const double R = 1, r = 0.4;
	struct sc_object *o = new_obj(OBJ_TORUS);
	o->u.torus.major = R;
	o->u.torus.minor = r;
	struct xform t = xf_then(xf_rotate(v3(20, 35, -50)),
				 xf_translate(v3(0.3, -0.2, 0.7)));
	transform(o, t);
	struct shape *s = make(o);
	for (int trial = 0; trial < 3000; trial++) {
		double theta = rnd_in(0, 2 * M_PI), phi = rnd_in(-1, 1);
		double ct = cos(theta), st = sin(theta);
		/* shape space: point, outward normal, and the two principal
		 * directions with their curvatures */
		struct vec3 n = v3(cos(phi) * ct, sin(phi), cos(phi) * st);
		struct vec3 q = v3_add(v3(R * ct, 0, R * st), v3_scale(n, r));
		struct vec3 e_tube = v3(-sin(phi) * ct, cos(phi), -sin(phi) * st);
		struct vec3 e_ring = v3(-st, 0, ct);
		double k_tube = 1 / r, k_ring = cos(phi) / (R + r * cos(phi));
		double alpha = rnd_in(0, M_PI);
		struct vec3 d = v3_add(v3_scale(e_tube, cos(alpha)),
				       v3_scale(e_ring, sin(alpha)));
		double kappa = k_tube * cos(alpha) * cos(alpha) +
			       k_ring * sin(alpha) * sin(alpha);
		double h = pow(10, -4 - trial % 11);
		bool in = trial % 2 == 0;
		struct vec3 at = v3_madd(q, n, in ? -h : h);
		struct vec3 org = v3_madd(at, d, -2);
		struct geom_hit hits[8];
		int nh = all_hits(s, xf_point(&t.fwd, org), xf_dir(&t.fwd, d),
				  hits, 8);
		double half = sqrt(2 * h / kappa), window = 4 * half + 1e-9;
		int near = 0;
		double tnear[2] = { 0, 0 };
		for (int i = 0; i < nh; i++) {
			if (fabs(hits[i].t - 2) < window && near < 2)
				tnear[near] = hits[i].t;
			near += fabs(hits[i].t - 2) < window;
		}
		assert_int_equal(near, in ? 2 : 0);
		if (in && h <= 1e-6)
			assert_near(tnear[1] - tnear[0], 2 * half,
				    1e-3 * half + 5e-8);
	}
}

static void t_entry_law_all_solids(void **state)
{
	(void)state;
	entry_law(make(sphere_obj(v3(1, 0, 0), 1)), v3(1, 0, 0), 1, 2000);
	entry_law(make(box_obj(v3(-1, -0.5, -2), v3(1, 0.5, 2))), v3(0, 0, 0), 2,
		  2000);
	entry_law(make(cylinder_obj(v3(0, 0, 0), v3(1, 2, 0), 0.6, false)),
		  v3(0.5, 1, 0), 1.2, 2000);
	struct sc_object *o = new_obj(OBJ_TORUS);
	o->u.torus.major = 1;
	o->u.torus.minor = 0.4;
	transform(o, xf_rotate(v3(30, 0, 20)));
	entry_law(make(o), v3(0, 0, 0), 1.4, 3000);
}

/* ------------------------------------------------------------- CSG */

static void t_csg_difference_sequence(void **state)
{
	(void)state;
	struct shape *ch[2] = { make(sphere_obj(v3(0, 0, 0), 2)),
				make(sphere_obj(v3(1.5, 0, 0), 1)) };
	struct shape *d = make_csg(CSG_DIFFERENCE, ch, 2, false);
	struct geom_hit h[8];
	struct vec3 dir = v3(1, 0, 0);
	int n = all_hits(d, v3(-10, 0, 0), dir, h, 8);
	/* in at -2 (A), out at 0.5 (into B, whose normal is flipped) */
	assert_int_equal(n, 2);
	assert_near(h[0].p.x, -2, 1e-12);
	assert_true(v3_dot(dir, h[0].n) < 0);
	assert_near(h[1].p.x, 0.5, 1e-12);
	assert_true(v3_dot(dir, h[1].n) > 0);
	assert_true(h[1].leaf == ch[1]);
	/* along y through x = 1.9: A is all inside B there, nothing left;
	 * at x = 1.5 A sticks out of B above and below */
	assert_int_equal(all_hits(d, v3(1.9, -5, 0), v3(0, 1, 0), h, 8), 0);
	assert_int_equal(all_hits(d, v3(1.5, -5, 0), v3(0, 1, 0), h, 8), 4);
	assert_near(h[1].p.y, -1, 1e-12);
	assert_true(h[1].n.y > 0.999);	/* B's flipped normal: out of A - B */
	/* along y at x = 1: in the ring of A outside B */
	n = all_hits(d, v3(-1, -5, 0), v3(0, 1, 0), h, 8);
	assert_int_equal(n, 2);
	assert_true(shape_inside(d, v3(-1, 0, 0)));
	assert_false(shape_inside(d, v3(1.5, 0, 0)));
	/* inverse difference: the same surfaces, normals reversed */
	struct shape *inv = make_csg(CSG_DIFFERENCE, ch, 2, true);
	n = all_hits(inv, v3(-10, 0, 0), dir, h, 8);
	assert_int_equal(n, 2);
	assert_true(v3_dot(dir, h[0].n) > 0);
	assert_true(shape_inside(inv, v3(1.5, 0, 0)));
}

static void t_csg_union_merge_intersection(void **state)
{
	(void)state;
	struct shape *ch[2] = { make(sphere_obj(v3(-0.5, 0, 0), 1)),
				make(sphere_obj(v3(0.5, 0, 0), 1)) };
	struct geom_hit h[8];
	struct vec3 o = v3(-10, 0, 0), d = v3(1, 0, 0);
	struct shape *u = make_csg(CSG_UNION, ch, 2, false);
	assert_int_equal(all_hits(u, o, d, h, 8), 4);
	struct shape *m = make_csg(CSG_MERGE, ch, 2, false);
	assert_int_equal(all_hits(m, o, d, h, 8), 2);
	assert_near(h[0].p.x, -1.5, 1e-12);
	assert_near(h[1].p.x, 1.5, 1e-12);
	struct shape *i = make_csg(CSG_INTERSECTION, ch, 2, false);
	assert_int_equal(all_hits(i, o, d, h, 8), 2);
	assert_near(h[0].p.x, -0.5, 1e-12);
	assert_true(h[0].n.x < 0);
	assert_near(h[1].p.x, 0.5, 1e-12);
	assert_true(h[1].n.x > 0);
	entry_law(i, v3(0, 0, 0), 1, 2000);
	entry_law(m, v3(0, 0, 0), 1.5, 2000);
	/* inverse union: the complement of the whole, no inner surfaces */
	struct shape *iu = make_csg(CSG_UNION, ch, 2, true);
	assert_int_equal(all_hits(iu, o, d, h, 8), 2);
	assert_true(v3_dot(d, h[0].n) > 0);
	struct aabb b;
	assert_false(shape_bounds(iu, &b));
	assert_true(shape_bounds(i, &b));
	assert_near(b.lo.x, -0.5, 1e-12);
	assert_near(b.hi.x, 0.5, 1e-12);
}

static void t_inverse_primitive(void **state)
{
	(void)state;
	struct sc_object *o = sphere_obj(v3(0, 0, 0), 1);
	o->inverse = true;
	struct shape *s = make(o);
	struct geom_hit h;
	assert_true(hit(s, v3(-5, 0, 0), v3(1, 0, 0), &h));
	assert_true(h.n.x > 0.999);	/* out of the complement: inwards */
	assert_true(shape_inside(s, v3(2, 0, 0)));
	assert_false(shape_inside(s, v3(0, 0, 0)));
	struct aabb b;
	assert_false(shape_bounds(s, &b));
}

/* t is the world ray's parameter: a scaled sphere hit with a direction
 * of any length gives the world-space root. */
static void t_transform_keeps_t(void **state)
{
	(void)state;
	struct sc_object *o = sphere_obj(v3(0, 0, 0), 1);
	struct xform sc;
	assert_true(xf_scale(v3(3, 3, 3), &sc));
	transform(o, sc);
	transform(o, xf_translate(v3(10, 0, 0)));
	struct shape *s = make(o);
	struct geom_hit h;
	assert_true(hit(s, v3(0, 0, 0), v3(0.5, 0, 0), &h));
	assert_near(h.t, 14, 1e-12);
	assert_vec_near(h.p, v3(7, 0, 0), 1e-12);
	assert_near(v3_length(h.n), 1, 1e-14);
	/* chart in world lengths: a quarter turn is a quarter of 2 pi 3 */
	struct geom_hit h2;
	assert_true(hit(s, v3(10, 0, 10), v3(0, 0, -1), &h2));
	assert_near(fabs(h2.uv.x - h.uv.x), 0.5 * M_PI * 3, 1e-9);
}

/* A cube mesh with some faces wound backwards: with inside_vector the
 * normals come out outward and the inside is the cube's. */
static void t_mesh_solid_orientation(void **state)
{
	(void)state;
	static struct vec3 verts[8];
	for (int i = 0; i < 8; i++)
		verts[i] = v3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
	static uint32_t faces[12][3] = {
		{ 0, 2, 1 }, { 1, 2, 3 }, { 4, 5, 6 }, { 5, 7, 6 },	/* z */
		{ 0, 1, 4 }, { 1, 5, 4 }, { 2, 6, 3 }, { 3, 6, 7 },	/* y */
		{ 0, 4, 2 }, { 2, 4, 6 }, { 1, 3, 5 }, { 3, 7, 5 },	/* x */
	};
	struct sc_object *o = new_obj(OBJ_MESH);
	o->u.mesh.vertices = verts;
	o->u.mesh.nvertices = 8;
	o->u.mesh.faces = faces;
	o->u.mesh.nfaces = 12;
	o->u.mesh.has_inside_vector = true;
	o->u.mesh.inside_vector = v3(0, 0, 1);
	transform(o, xf_rotate(v3(10, 20, 30)));
	struct shape *m = make(o);
	struct sc_object *bo = box_obj(v3(-1, -1, -1), v3(1, 1, 1));
	transform(bo, xf_rotate(v3(10, 20, 30)));
	struct shape *b = make(bo);
	for (int i = 0; i < 2000; i++) {
		struct vec3 q = v3_scale(rnd_unit(), rnd_in(0, 2.5));
		assert_int_equal(shape_inside(m, q), shape_inside(b, q));
	}
	/* the mesh's corners are floats: t agrees to float precision */
	compare_first_hits_tol(m, b, 1.5, 2000, 1e-6);
	mesh_bvh_fini(m);
}

/* The table of kinds: every primitive kind of the scene model has a row
 * reached both ways, with what every stage asks of it. */
static void t_kind_table(void **state)
{
	(void)state;
	for (int k = OBJ_SPHERE; k < OBJ_UNION; k++) {
		const struct sc_kind *row = sc_kind_of((enum sc_object_kind)k);
		assert_non_null(row);
		assert_int_equal(row->kind, k);
		assert_ptr_equal(sc_kind_named(row->name), row);
		assert_non_null(row->dump);
		assert_non_null(row->export_pov);
		assert_non_null(row->shape);
		assert_non_null(row->shape->init);
		/* traced analytically, or as faces in a BVH */
		assert_true(row->shape->intersect || row->shape->nfaces);
		assert_true(!row->shape->nfaces ||
			    (row->shape->face && row->shape->face_hit &&
			     row->own_item));
	}
	for (int k = OBJ_UNION; k <= OBJ_DIFFERENCE; k++)
		assert_null(sc_kind_of((enum sc_object_kind)k));
	/* a kind spelt two ways: both rows, the first one's kind */
	assert_int_equal(sc_kind_named("smooth_triangle")->kind, OBJ_TRIANGLE);
	assert_int_equal(sc_kind_named("mesh2")->kind, OBJ_MESH);
	assert_null(sc_kind_named("union"));
	assert_null(sc_kind_named("finish"));
}

int main(void)
{
	arena_init(&arena);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_kind_table),
		cmocka_unit_test(t_poly_known_roots),
		cmocka_unit_test(t_poly_degenerate),
		cmocka_unit_test(t_poly_close_pairs_and_near_misses),
		cmocka_unit_test(t_sphere_analytic),
		cmocka_unit_test(t_sphere_transformed),
		cmocka_unit_test(t_box_faces_edges_vertices),
		cmocka_unit_test(t_box_rotated),
		cmocka_unit_test(t_plane),
		cmocka_unit_test(t_disc_with_hole),
		cmocka_unit_test(t_cylinder),
		cmocka_unit_test(t_cone),
		cmocka_unit_test(t_torus_axis_and_grazing),
		cmocka_unit_test(t_torus_random),
		cmocka_unit_test(t_triangle),
		cmocka_unit_test(t_polygon_hole),
		cmocka_unit_test(t_prism_linear_is_box),
		cmocka_unit_test(t_prism_two_outlines),
		cmocka_unit_test(t_prism_conic),
		cmocka_unit_test(t_prism_curved_splines),
		cmocka_unit_test(t_lathe_is_cylinder),
		cmocka_unit_test(t_lathe_curved),
		cmocka_unit_test(t_sor_is_cylinder),
		cmocka_unit_test(t_sor_vase),
		cmocka_unit_test(t_entry_law_all_solids),
		cmocka_unit_test(t_torus_grazing_everywhere),
		cmocka_unit_test(t_chart_follows_transform),
		cmocka_unit_test(t_revolved_chart),
		cmocka_unit_test(t_csg_difference_sequence),
		cmocka_unit_test(t_csg_union_merge_intersection),
		cmocka_unit_test(t_inverse_primitive),
		cmocka_unit_test(t_transform_keeps_t),
		cmocka_unit_test(t_mesh_solid_orientation),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	arena_fini(&arena);
	return rc;
}
