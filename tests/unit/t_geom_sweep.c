/*
 * t_geom_sweep: sphere_sweep, ovus and lemon (geom/sphere_sweep.c, ovus.c,
 * lemon.c) against shapes with closed forms: a linear sweep of equal
 * spheres is a capsule, of unequal ones a ball, a tangent cone and a ball;
 * the ovus's poles are its spheres'; and for every kind, along random
 * rays, the hits alternate entry and exit as the inside test says, each on
 * the surface (inside just behind it, outside just in front).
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

#define TEST_SEED 7305184266ull
#include "test_random.h"
#include "test_shapes.h"

#define assert_near(a, b, tol) \
	assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static struct arena arena;

static struct shape *shape_of(struct sc_object *o)
{
	o->xf = xf_identity();
	struct shape *s = ARENA_NEW(&arena, struct shape);
	assert_true(shape_init_primitive(s, o, &arena));
	return s;
}

/* A sweep of n spheres (centres c, radii r). */
static struct shape *sweep(enum sc_sweep_spline k, size_t n,
			   const struct vec3 *c, const cs_real *r)
{
	struct sc_object *o = ARENA_NEW(&arena, struct sc_object);
	o->kind = OBJ_SPHERE_SWEEP;
	o->u.sphere_sweep.spline = k;
	o->u.sphere_sweep.n = n;
	o->u.sphere_sweep.c = ARENA_ARRAY(&arena, struct vec3, n);
	o->u.sphere_sweep.r = ARENA_ARRAY(&arena, cs_real, n);
	for (size_t i = 0; i < n; i++)
		o->u.sphere_sweep.c[i] = c[i], o->u.sphere_sweep.r[i] = r[i];
	o->u.sphere_sweep.tolerance = 1e-6;
	return shape_of(o);
}

static struct shape *ovus(cs_real bottom, cs_real top)
{
	struct sc_object *o = ARENA_NEW(&arena, struct sc_object);
	o->kind = OBJ_OVUS;
	o->u.ovus.bottom = bottom, o->u.ovus.top = top;
	return shape_of(o);
}

static struct shape *lemon(cs_real apex_r, cs_real base_r, cs_real inner)
{
	struct sc_object *o = ARENA_NEW(&arena, struct sc_object);
	o->kind = OBJ_LEMON;
	o->u.lemon.apex = v3(0, 1, 0), o->u.lemon.base = v3(0, -1, 0);
	o->u.lemon.apex_radius = apex_r, o->u.lemon.base_radius = base_r;
	o->u.lemon.inner = inner;
	return shape_of(o);
}

static void t_capsule(void **state)
{
	(void)state;
	const struct vec3 c[2] = { v3(0, 0, 0), v3(2, 0, 0) };
	const cs_real r[2] = { 1, 1 };
	struct shape *s = sweep(SWEEP_LINEAR, 2, c, r);
	struct geom_hit h[4];
	assert_int_equal(all_hits(s, v3(1, -3, 0), v3(0, 1, 0), h, 4), 2);
	assert_near(h[0].t, 2, 1e-12);
	assert_near(h[1].t, 4, 1e-12);
	assert_near(h[0].n.y, -1, 1e-12);
	assert_int_equal(all_hits(s, v3(-3, 0, 0), v3(1, 0, 0), h, 4), 2);
	assert_near(h[0].t, 2, 1e-12);
	assert_near(h[1].t, 6, 1e-12);
	assert_true(shape_inside(s, v3(1, 0.9, 0)));
	assert_false(shape_inside(s, v3(1, 1.1, 0)));
	assert_false(shape_inside(s, v3(3.1, 0, 0)));
}

/* Spheres of radius 1 at 0 and 0.5 at 4: between the tangency circles
 * the surface is the cone at distance (1 - x sin a) / cos a from the
 * axis, sin a = 1/8. */
static void t_cone(void **state)
{
	(void)state;
	const struct vec3 c[2] = { v3(0, 0, 0), v3(4, 0, 0) };
	const cs_real r[2] = { 1, 0.5 };
	struct shape *s = sweep(SWEEP_LINEAR, 2, c, r);
	struct geom_hit h[4];
	double sa = 0.125, ca = sqrt(1 - sa * sa), rho = (1 - 2 * sa) / ca;
	assert_int_equal(all_hits(s, v3(2, -3, 0), v3(0, 1, 0), h, 4), 2);
	assert_near(h[0].t, 3 - rho, 1e-12);
	assert_near(h[1].t, 3 + rho, 1e-12);
	struct vec3 n = v3_normalize(h[0].n);
	assert_near(n.x, sa, 1e-9);
	assert_near(n.y, -ca, 1e-9);
}

/* A b_spline through a ball three times over and then into it is the
 * ball. */
static void t_ball(void **state)
{
	(void)state;
	const struct vec3 c[5] = { v3(0, 0, 0), v3(0, 0, 0), v3(0, 0, 0),
				   v3(0, 0.2, 0), v3(0.1, 0.1, 0) };
	const cs_real r[5] = { 1, 1, 1, 0.6, 0.5 };
	struct shape *s = sweep(SWEEP_B_SPLINE, 5, c, r);
	struct geom_hit h[4];
	for (int i = 0; i < 300; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 3);
		struct vec3 d = v3_sub(v3_scale(rnd_unit(), 0.9), org);
		assert_int_equal(all_hits(s, org, d, h, 4), 2);
		for (int k = 0; k < 2; k++) {
			assert_near(v3_length(h[k].p), 1, 1e-12);
			assert_near(v3_dot(v3_normalize(h[k].n), h[k].p), 1,
				    1e-9);
		}
	}
}

static void t_ovus_poles(void **state)
{
	(void)state;
	struct shape *s = ovus(1, 0.5);
	struct geom_hit h[4];
	assert_int_equal(all_hits(s, v3(0, -3, 0), v3(0, 1, 0), h, 4), 2);
	assert_near(h[0].t, 2, 1e-12);
	assert_near(h[1].t, 4.5, 1e-12);
	assert_near(v3_normalize(h[0].n).y, -1, 1e-12);
	assert_true(shape_inside(s, v3(0, 1.4, 0)));
	assert_false(shape_inside(s, v3(0, 1.6, 0)));
}

/* Along random rays through s's box, every hit alternates the inside
 * test and lies on the surface. */
static void consistent(const struct shape *s, double reach, int rays)
{
	struct geom_hit h[16];
	int crossings = 0;
	for (int i = 0; i < rays; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 3 * reach);
		struct vec3 d = v3_sub(v3_scale(rnd_unit(), reach), org);
		int n = all_hits(s, org, d, h, 16);
		assert_true(n % 2 == 0);
		for (int k = 0; k < n; k++) {
			struct vec3 u = v3_normalize(h[k].n);
			double e = 1e-7 * reach;
			assert_true(shape_inside(s, v3_madd(h[k].p, u, -e)));
			assert_false(shape_inside(s, v3_madd(h[k].p, u, e)));
			/* entries face the ray, exits away from it */
			assert_true((v3_dot(u, d) < 0) == (k % 2 == 0));
			if (k + 1 < n) {
				double t = 0.5 * (h[k].t + h[k + 1].t);
				assert_true(shape_inside(s, v3_madd(org, d, t))
					    == (k % 2 == 0));
			}
		}
		crossings += n;
	}
	assert_true(crossings > rays / 4);
}

static void t_consistent(void **state)
{
	(void)state;
	const struct vec3 c[6] = { v3(-1, -1, 0), v3(-0.5, 1.5, 0),
				   v3(0, -0.5, 0), v3(0.5, 1.5, 0.5),
				   v3(1, -0.5, 0), v3(1.2, 1, 0) };
	const cs_real r[6] = { 0.2, 0.3, 0.5, 0.2, 0.3, 0.1 };
	consistent(sweep(SWEEP_B_SPLINE, 6, c, r), 1.5, 400);
	consistent(sweep(SWEEP_CUBIC, 6, c, r), 1.5, 400);
	consistent(sweep(SWEEP_LINEAR, 6, c, r), 1.5, 400);
	consistent(ovus(1, 0.6), 1.5, 300);
	consistent(ovus(0.6, 1), 1.5, 300);
	consistent(lemon(0.3, 0.2, 1.5), 1, 300);
	consistent(lemon(0, 0, 1), 1, 300);
}

int main(void)
{
	arena_init(&arena);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_capsule),
		cmocka_unit_test(t_cone),
		cmocka_unit_test(t_ball),
		cmocka_unit_test(t_ovus_poles),
		cmocka_unit_test(t_consistent),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	arena_fini(&arena);
	return rc;
}
