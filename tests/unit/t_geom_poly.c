/*
 * t_geom_poly: POV-Ray's algebraic surfaces (geom/polynomial.c) against
 * answers worked out independently: a quadric sphere's closed-form hits,
 * normals and inside; a quartic written as the torus polynomial against
 * the torus kind on random rays; the same surface as poly { 3 } and as a
 * cubic, and POV-Ray's coefficient order (a paraboloid x^2 + z^2 - y).
 * Also clipped_by's clip node (csg.c): a quadric sphere cut by a plane
 * keeps only its hits below the plane, adds none of the plane's, and is
 * inside where both are.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "base/alloc.h"
#include "base/xform.h"
#include "geom/geom.h"
#include "scene/kind.h"
#include "scene/scene.h"

#define TEST_SEED 4485122389441ull
#include "test_random.h"
#include "test_shapes.h"

#define assert_near(a, b, tol) \
	assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static struct arena arena;

static struct sc_object *poly_obj(int order, const double *c, size_t n)
{
	struct sc_object *o = ARENA_NEW(&arena, struct sc_object);
	o->kind = OBJ_POLY;
	o->xf = xf_identity();
	o->u.poly.order = order;
	o->u.poly.coef = ARENA_ARRAY(&arena, cs_real, n);
	memcpy(o->u.poly.coef, c, n * sizeof *c);
	return o;
}

static struct shape *make(const struct sc_object *o)
{
	struct shape *s = ARENA_NEW(&arena, struct shape);
	assert_true(shape_init_primitive(s, o, &arena));
	return s;
}

/* quadric { <1, 1, 1>, 0, 0, -4 }: the sphere of radius 2, in order 2's
 * POV-Ray order x^2, xy, xz, x, y^2, yz, y, z^2, z, 1. */
static const double sphere2[10] = { 1, 0, 0, 0, 1, 0, 0, 1, 0, -4 };

static void t_quadric_sphere(void **state)
{
	(void)state;
	struct shape *s = make(poly_obj(2, sphere2, 10));
	struct geom_hit h[4];
	assert_int_equal(all_hits(s, v3(-5, 0, 0), v3(2, 0, 0), h, 4), 2);
	assert_near(h[0].t, 1.5, 1e-12);	/* x = -2 at t 1.5 of dir 2 */
	assert_near(h[1].t, 3.5, 1e-12);
	assert_near(h[0].n.x, -1, 1e-12);
	assert_near(h[1].n.x, 1, 1e-12);
	/* from inside: one hit, the far wall */
	assert_int_equal(all_hits(s, v3(0, 0.5, 0), v3(0, 1, 0), h, 4), 1);
	assert_near(h[0].t, 1.5, 1e-12);
	assert_true(shape_inside(s, v3(0.1, 1.9, 0)));
	assert_false(shape_inside(s, v3(0, 2.1, 0)));
	/* random rays: hits on the sphere, normals radial */
	for (int i = 0; i < 200; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 4);
		struct vec3 d = v3_sub(v3_scale(rnd_unit(), 1.5), org);
		int n = all_hits(s, org, d, h, 4);
		assert_int_equal(n, 2);
		for (int k = 0; k < n; k++) {
			assert_near(v3_length(h[k].p), 2, 1e-12);
			assert_near(v3_dot(h[k].n, v3_scale(h[k].p, 0.5)), 1,
				    1e-12);
		}
	}
}

/* The torus (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) as a quartic's 35
 * coefficients, R 1, r 0.3, against the torus kind. */
static void t_quartic_is_torus(void **state)
{
	(void)state;
	double R = 1, r = 0.3, K = R * R - r * r, c[35] = { 0 };
	c[0] = 1;		/* x^4 */
	c[4] = 2;		/* x^2 y^2 */
	c[7] = 2;		/* x^2 z^2 */
	c[9] = 2 * K - 4 * R * R;	/* x^2 */
	c[20] = 1;		/* y^4 */
	c[23] = 2;		/* y^2 z^2 */
	c[25] = 2 * K;		/* y^2 */
	c[30] = 1;		/* z^4 */
	c[32] = 2 * K - 4 * R * R;	/* z^2 */
	c[34] = K * K;		/* 1 */
	struct shape *q = make(poly_obj(4, c, 35));
	struct sc_object *to = ARENA_NEW(&arena, struct sc_object);
	to->kind = OBJ_TORUS;
	to->xf = xf_identity();
	to->u.torus.major = R;
	to->u.torus.minor = r;
	struct shape *t = make(to);
	int compared = 0;
	for (int i = 0; i < 500; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 3);
		struct vec3 d = v3_sub(v3_scale(rnd_unit(), 1.2), org);
		struct geom_hit hq[8], ht[8];
		int nq = all_hits(q, org, d, hq, 8);
		int nt = all_hits(t, org, d, ht, 8);
		bool close = false;
		for (int k = 1; k < nt; k++)
			close |= ht[k].t - ht[k - 1].t < 1e-4;
		if (close)
			continue;	/* a grazing pair: either count is right */
		assert_int_equal(nq, nt);
		for (int k = 0; k < nq; k++) {
			assert_near(hq[k].t, ht[k].t, 1e-9);
			assert_near(v3_dot(hq[k].n, ht[k].n), 1, 1e-9);
		}
		assert_true(shape_inside(q, v3_madd(org, d, 0.5 * (hq[0].t +
			(nq > 1 ? hq[1].t : hq[0].t)))) || nq == 0);
		compared++;
	}
	assert_true(compared > 450);
}

/* POV-Ray's order, checked on a paraboloid: x^2 + z^2 - y = 0 as poly 2
 * (x^2 first, y at 7th place, z^2 at 8th). */
static void t_coefficient_order(void **state)
{
	(void)state;
	const double c[10] = { 1, 0, 0, 0, 0, 0, -1, 1, 0, 0 };
	struct shape *s = make(poly_obj(2, c, 10));
	struct geom_hit h[4];
	/* down the y axis from above: the vertex at the origin */
	assert_int_equal(all_hits(s, v3(0, 5, 0), v3(0, -1, 0), h, 4), 1);
	assert_near(h[0].t, 5, 1e-12);
	/* across at y = 1: x = +-1 */
	assert_int_equal(all_hits(s, v3(-3, 1, 0), v3(1, 0, 0), h, 4), 2);
	assert_near(h[0].p.x, -1, 1e-12);
	assert_near(h[1].p.x, 1, 1e-12);
	assert_true(shape_inside(s, v3(0, 1, 0)));
	/* a cubic term: x^3 - y = 0 (order 3: x^3 first, y 16th) */
	double c3[20] = { 0 };
	c3[0] = 1;
	c3[15] = -1;
	struct shape *k = make(poly_obj(3, c3, 20));
	assert_int_equal(all_hits(k, v3(-3, 8, 0), v3(1, 0, 0), h, 4), 1);
	assert_near(h[0].p.x, 2, 1e-12);
}

/* An all-zero polynomial has no surface: init refuses it. */
static void t_zero_polynomial(void **state)
{
	(void)state;
	const double c[10] = { 0 };
	struct shape *s = ARENA_NEW(&arena, struct shape);
	assert_false(shape_init_primitive(s, poly_obj(2, c, 10), &arena));
}

static void t_clip(void **state)
{
	(void)state;
	struct shape *ball = make(poly_obj(2, sphere2, 10));
	struct sc_object *pl = ARENA_NEW(&arena, struct sc_object);
	pl->kind = OBJ_PLANE;
	pl->xf = xf_identity();
	pl->u.plane.normal = v3(0, 1, 0);
	pl->u.plane.distance = 1;
	struct shape *cut = make(pl);
	struct shape *s = ARENA_NEW(&arena, struct shape);
	shape_init_csg(s, CSG_CLIP, pl);
	s->u.csg.children = ARENA_ARRAY(&arena, struct shape *, 2);
	s->u.csg.children[0] = ball;
	s->u.csg.children[1] = cut;
	s->u.csg.nchildren = 2;
	struct geom_hit h[4];
	/* down the axis: the cap above y = 1 is gone and the plane adds
	 * no surface, so the one hit is the bottom of the ball */
	assert_int_equal(all_hits(s, v3(0, 5, 0), v3(0, -1, 0), h, 4), 1);
	assert_near(h[0].t, 7, 1e-12);
	/* across below the cut: both walls */
	assert_int_equal(all_hits(s, v3(-5, 0, 0), v3(1, 0, 0), h, 4), 2);
	assert_true(shape_inside(s, v3(0, 0.5, 0)));
	assert_false(shape_inside(s, v3(0, 1.5, 0)));
}

int main(void)
{
	arena_init(&arena);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_quadric_sphere),
		cmocka_unit_test(t_quartic_is_torus),
		cmocka_unit_test(t_coefficient_order),
		cmocka_unit_test(t_zero_polynomial),
		cmocka_unit_test(t_clip),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	arena_fini(&arena);
	return rc;
}
