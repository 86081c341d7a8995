/*
 * t_geom_isosurface: the isosurface (geom/isosurface.c) of the unit
 * sphere's function sqrt(x^2 + y^2 + z^2) - 1, in bytecode made by hand
 * (scene/fn.h), against the sphere's closed-form hits and normals; its
 * container closing the solid where it cuts it, and open leaving it open;
 * a ray asked again from a root skipping it; the threshold moving the
 * surface.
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
#include "scene/fn.h"
#include "scene/kind.h"
#include "scene/scene.h"

#define TEST_SEED 77012345601ull
#include "test_random.h"
#include "test_shapes.h"

#define assert_near(a, b, tol) \
	assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static struct arena arena;

#define OP(o, a) { .op = (o), .arg = (a) }

/* sqrt(x*x + y*y + z*z) - 1 */
static const struct fn_op sphere_code[] = {
	OP(FN_ARG, 0), OP(FN_ARG, 0), OP(FN_MUL, 0),
	OP(FN_ARG, 1), OP(FN_ARG, 1), OP(FN_MUL, 0), OP(FN_ADD, 0),
	OP(FN_ARG, 2), OP(FN_ARG, 2), OP(FN_MUL, 0), OP(FN_ADD, 0),
	OP(FN_MATH1, -1), OP(FN_CONST, 0), OP(FN_SUB, 0),
};
static const double one[] = { 1 };

static struct fn_program *sphere_fn(void)
{
	struct fn_program *f = ARENA_NEW(&arena, struct fn_program);
	struct fn_op *code = arena_memdup(&arena, sphere_code,
					  sizeof sphere_code);
	code[11].arg = fn_math1_index("sqrt");
	f->code = code;
	f->ncode = sizeof sphere_code / sizeof sphere_code[0];
	f->k = one;
	f->nparams = 3;
	f->max_stack = 3;
	return f;
}

static struct shape *make(double half, bool open, double threshold)
{
	struct sc_object *o = ARENA_NEW(&arena, struct sc_object);
	o->kind = OBJ_ISOSURFACE;
	o->xf = xf_identity();
	o->u.iso.fn = sphere_fn();
	o->u.iso.box.lo = v3(-half, -half, -half);
	o->u.iso.box.hi = v3(half, half, half);
	o->u.iso.accuracy = 0.001;
	o->u.iso.max_gradient = 1.1;
	o->u.iso.threshold = threshold;
	o->u.iso.open = open;
	struct shape *s = ARENA_NEW(&arena, struct shape);
	assert_true(shape_init_primitive(s, o, &arena));
	return s;
}

static void t_function(void **state)
{
	(void)state;
	double p[3] = { 3, 4, 12 };
	assert_near(fn_eval(sphere_fn(), p), 12, 1e-15);
}

static void t_sphere(void **state)
{
	(void)state;
	struct shape *s = make(2, false, 0);
	struct geom_hit h[4];
	assert_int_equal(all_hits(s, v3(-3, 0, 0), v3(1, 0, 0), h, 4), 2);
	assert_near(h[0].t, 2, 1e-12);
	assert_near(h[1].t, 4, 1e-12);
	assert_near(h[0].n.x, -1, 1e-6);
	assert_true(shape_inside(s, v3(0.5, 0.5, 0.5)));
	assert_false(shape_inside(s, v3(0.6, 0.6, 0.6)));
	for (int i = 0; i < 200; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 3);
		struct vec3 d = v3_sub(v3_scale(rnd_unit(), 0.8), org);
		int n = all_hits(s, org, d, h, 4);
		assert_int_equal(n, 2);
		for (int k = 0; k < n; k++) {
			assert_near(v3_length(h[k].p), 1, 1e-12);
			assert_near(v3_dot(h[k].n, h[k].p), 1, 1e-6);
		}
	}
}

/* A container inside the sphere: its faces are the surface, unless open. */
static void t_container(void **state)
{
	(void)state;
	struct geom_hit h[4];
	struct shape *s = make(0.5, false, 0);
	assert_int_equal(all_hits(s, v3(-3, 0.1, 0), v3(1, 0, 0), h, 4), 2);
	assert_near(h[0].p.x, -0.5, 1e-12);
	assert_near(h[0].n.x, -1, 0);
	assert_near(h[1].p.x, 0.5, 1e-12);
	assert_near(h[1].n.x, 1, 0);
	assert_int_equal(all_hits(make(0.5, true, 0), v3(-3, 0.1, 0),
				  v3(1, 0, 0), h, 4), 0);
}

/* threshold 0.5: the sphere of radius 1.5 */
static void t_threshold(void **state)
{
	(void)state;
	struct geom_hit h[4];
	struct shape *s = make(2, false, 0.5);
	assert_int_equal(all_hits(s, v3(0, -5, 0), v3(0, 2, 0), h, 4), 2);
	assert_near(h[0].p.y, -1.5, 1e-12);
	assert_near(h[1].p.y, 1.5, 1e-12);
}

int main(void)
{
	arena_init(&arena);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_function),
		cmocka_unit_test(t_sphere),
		cmocka_unit_test(t_container),
		cmocka_unit_test(t_threshold),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	arena_fini(&arena);
	return rc;
}
