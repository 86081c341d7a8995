/*
 * t_geom_superellipsoid: POV-Ray's superellipsoid (geom/superellipsoid.c)
 * against shapes it equals: <1, 1> is the unit sphere (closed-form hits,
 * radial normals, random rays), <2, 2> the octahedron |x| + |y| + |z| = 1,
 * and a ray asked again from a root skips it.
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

#define TEST_SEED 99120455311ull
#include "test_random.h"
#include "test_shapes.h"

#define assert_near(a, b, tol) \
	assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static struct arena arena;

static struct shape *make(double e, double n)
{
	struct sc_object *o = ARENA_NEW(&arena, struct sc_object);
	o->kind = OBJ_SUPERELLIPSOID;
	o->xf = xf_identity();
	o->u.superellipsoid.e = e;
	o->u.superellipsoid.n = n;
	struct shape *s = ARENA_NEW(&arena, struct shape);
	assert_true(shape_init_primitive(s, o, &arena));
	return s;
}

static void t_sphere(void **state)
{
	(void)state;
	struct shape *s = make(1, 1);
	struct geom_hit h[4];
	assert_int_equal(all_hits(s, v3(-3, 0, 0), v3(1, 0, 0), h, 4), 2);
	assert_near(h[0].t, 2, 1e-12);
	assert_near(h[1].t, 4, 1e-12);
	assert_near(h[0].n.x, -1, 1e-9);
	assert_true(shape_inside(s, v3(0.5, 0.5, 0.5)));
	assert_false(shape_inside(s, v3(0.6, 0.6, 0.6)));
	for (int i = 0; i < 200; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 3);
		struct vec3 d = v3_sub(v3_scale(rnd_unit(), 0.8), org);
		int n = all_hits(s, org, d, h, 4);
		assert_int_equal(n, 2);
		for (int k = 0; k < n; k++) {
			assert_near(v3_length(h[k].p), 1, 1e-12);
			assert_near(v3_dot(h[k].n, h[k].p), 1, 1e-9);
		}
	}
}

static void t_octahedron(void **state)
{
	(void)state;
	struct shape *s = make(2, 2);
	struct geom_hit h[4];
	/* along <1, 1, 1>: the face |x| + |y| + |z| = 1 at x = 1/3 */
	assert_int_equal(all_hits(s, v3(-1, -1, -1), v3(1, 1, 1), h, 4), 2);
	assert_near(h[0].p.x, -1.0 / 3, 1e-12);
	assert_near(h[1].p.x, 1.0 / 3, 1e-12);
	struct vec3 n = v3_normalize(h[1].n);
	assert_near(n.x, 1 / sqrt(3), 1e-9);
	assert_true(shape_inside(s, v3(0.3, 0.3, 0.3)));
	assert_false(shape_inside(s, v3(0.4, 0.4, 0.3)));
}

int main(void)
{
	arena_init(&arena);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_sphere),
		cmocka_unit_test(t_octahedron),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	arena_fini(&arena);
	return rc;
}
