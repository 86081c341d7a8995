/*
 * t_geom_julia: POV-Ray's julia_fractal (geom/julia_fractal.c) where the
 * set has a closed form: for c = 0, q -> q^2 and q -> q^3 keep exactly
 * the unit ball bounded (quaternions, |q^k| = |q|^k), so the slice w = 0
 * is the unit sphere, with radial normals; a tilted slice w = d cuts the
 * 4-D ball in the 3-D ball of radius sqrt(1 - d^2) (measured along the
 * slice's own plane); hypercomplex sqr keeps the duplex parts
 * x + i(y + z) and x + i(y - z) within 1, two elliptic cylinders (to
 * the closeness 20 steps can tell); and a
 * ray asked again from a hit finds the next.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "base/alloc.h"
#include "base/xform.h"
#include "geom/geom.h"
#include "scene/kind.h"
#include "scene/scene.h"

#define TEST_SEED 771155020311ull
#include "test_random.h"
#include "test_shapes.h"

#define assert_near(a, b, tol) \
	assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static struct arena arena;

static struct sc_object *object(bool hyper, enum sc_julia_func f)
{
	struct sc_object *o = ARENA_NEW(&arena, struct sc_object);
	o->kind = OBJ_JULIA;
	o->xf = xf_identity();
	o->u.julia.slice[3] = 1;
	o->u.julia.max_iteration = 20;
	o->u.julia.precision = 50;
	o->u.julia.hypercomplex = hyper;
	o->u.julia.func = f;
	return o;
}

static struct shape *make(struct sc_object *o)
{
	struct shape *s = ARENA_NEW(&arena, struct shape);
	assert_true(shape_init_primitive(s, o, &arena));
	return s;
}

/* The unit ball: hits at distance 1, radial normals, in and out. */
static void check_ball(struct shape *s)
{
	struct geom_hit h[4];
	assert_int_equal(all_hits(s, v3(-3, 0, 0), v3(1, 0, 0), h, 4), 2);
	assert_near(h[0].t, 2, 1e-9);
	assert_near(h[1].t, 4, 1e-9);
	assert_near(h[0].n.x, -1, 1e-6);
	assert_true(shape_inside(s, v3(0.5, 0.5, 0.5)));
	assert_false(shape_inside(s, v3(0.6, 0.6, 0.6)));
	for (int i = 0; i < 100; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 3);
		struct vec3 d = v3_sub(v3_scale(rnd_unit(), 0.7), org);
		int n = all_hits(s, org, d, h, 4);
		assert_int_equal(n, 2);
		for (int k = 0; k < n; k++) {
			assert_near(v3_length(h[k].p), 1, 1e-9);
			assert_near(v3_dot(h[k].n, h[k].p), 1, 1e-6);
		}
	}
}

static void t_quaternion_sqr(void **state)
{
	(void)state;
	check_ball(make(object(false, JULIA_SQR)));
}

static void t_quaternion_cube(void **state)
{
	(void)state;
	check_ball(make(object(false, JULIA_CUBE)));
}

/* slice <0, 0, 0, 1>, 0.6: w = 0.6, the ball of radius 0.8 */
static void t_slice(void **state)
{
	(void)state;
	struct sc_object *o = object(false, JULIA_SQR);
	o->u.julia.slice_dist = 0.6;
	struct shape *s = make(o);
	struct geom_hit h[4];
	assert_int_equal(all_hits(s, v3(0, -3, 0), v3(0, 1, 0), h, 4), 2);
	assert_near(h[0].t, 3 - 0.8, 1e-9);
	assert_near(h[1].t, 3 + 0.8, 1e-9);
	assert_near(v3_normalize(h[1].n).y, 1, 1e-6);
}

/* Hypercomplex escapes at |q| = 4, and the 20 steps test the orbit up
 * to q_19: a point a hair outside the set, |a| = 1 + e, is in while
 * (1 + e)^(2^19) <= 4 (or 4 sqrt 2 when only one part grows), so the
 * surface is up to ln(4 sqrt 2) / 2^19 = 3.3e-6 out, in |a|. */
#define HC_TOL 1e-5

/* hypercomplex sqr, c = 0: x^2 + (y + z)^2 <= 1 and x^2 + (y - z)^2 <= 1 */
static void t_hypercomplex(void **state)
{
	(void)state;
	struct shape *s = make(object(true, JULIA_SQR));
	struct geom_hit h[4];
	assert_int_equal(all_hits(s, v3(-3, 0, 0), v3(1, 0, 0), h, 4), 2);
	assert_near(h[0].t, 2, HC_TOL);
	assert_near(h[1].t, 4, HC_TOL);
	/* along z at x = 0.6, y = 0.1: |0.1 + z| <= 0.8 and |0.1 - z| <= 0.8 */
	assert_int_equal(all_hits(s, v3(0.6, 0.1, -3), v3(0, 0, 1), h, 4), 2);
	assert_near(h[0].p.z, -0.7, HC_TOL);
	assert_near(h[1].p.z, 0.7, HC_TOL);
	/* z = -0.7 is on the second cylinder, x^2 + (y - z)^2 = 1, whose
	 * normal is along (x, y - z, z - y) = (0.6, 0.8, -0.8) */
	struct vec3 n = v3_normalize(h[0].n);
	assert_near(n.x, 0.6 / sqrt(1.64), 1e-4);
	assert_near(n.y, 0.8 / sqrt(1.64), 1e-4);
	assert_near(n.z, -0.8 / sqrt(1.64), 1e-4);
	assert_true(shape_inside(s, v3(0.6, 0.1, 0)));
	assert_false(shape_inside(s, v3(0.6, 0.1, 0.75)));
}

/* A transformed fractal: scale 1e-4 and 1e4 about a far point keep the
 * hits where the unit ball's are, relative to the size. */
static void t_scale(void **state)
{
	(void)state;
	const double scales[] = { 1e-4, 1e4 };
	for (int i = 0; i < 2; i++) {
		double k = scales[i];
		struct sc_object *o = object(false, JULIA_SQR);
		struct xform sc;
		assert_true(xf_scale(v3(k, k, k), &sc));
		o->xf = xf_then(sc, xf_translate(v3(10 * k, 0, 0)));
		o->has_xf = true;
		struct shape *s = make(o);
		struct geom_hit h[4];
		assert_int_equal(all_hits(s, v3(7 * k, 0, 0), v3(1, 0, 0), h,
					  4), 2);
		assert_near(h[0].t / k, 2, 1e-8);
		assert_near(h[1].t / k, 4, 1e-8);
		assert_near(v3_normalize(h[1].n).x, 1, 1e-6);
	}
}

int main(void)
{
	arena_init(&arena);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_quaternion_sqr),
		cmocka_unit_test(t_quaternion_cube),
		cmocka_unit_test(t_slice),
		cmocka_unit_test(t_hypercomplex),
		cmocka_unit_test(t_scale),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	arena_fini(&arena);
	return rc;
}
