/*
 * t_geom_height_field: the height field's grid walk (geom/height_field.c)
 * against brute force over every triangle of random fields whose cells
 * fill several blocks and leave part of the last one, rays aimed at the
 * grid's own corners and edges (none slips through), a flat field's
 * analytic hit, the inside below the surface, and smooth normals equal to
 * the face normal on a tilted plane.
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

#define TEST_SEED 7781203319ull
#include "test_random.h"

#define assert_near(a, b, tol) \
	assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static struct arena arena;

/* A field of w x h points; kind 0 random, 1 flat at 0.5, 2 h = x. */
static struct sc_object *field(int w, int h, int kind, bool smooth)
{
	struct sc_object *o = ARENA_NEW(&arena, struct sc_object);
	o->kind = OBJ_HEIGHT_FIELD;
	o->xf = xf_identity();
	float *v = ARENA_ARRAY(&arena, float, (size_t)w * (size_t)h);
	for (int j = 0; j < h; j++)
		for (int i = 0; i < w; i++)
			v[j * w + i] = kind == 0 ? (float)rnd() : kind == 1 ? 0.5f
				       : (float)i / (float)(w - 1);
	o->u.height_field.width = w;
	o->u.height_field.height = h;
	o->u.height_field.heights = v;
	o->u.height_field.smooth = smooth;
	return o;
}

static struct shape *make(struct sc_object *o)
{
	struct shape *s = ARENA_NEW(&arena, struct shape);
	assert_true(shape_init_primitive(s, o, &arena));
	return s;
}

static struct vec3 corner(const struct sc_object *o, int i, int j)
{
	int w = o->u.height_field.width, h = o->u.height_field.height;
	return v3((double)i / (w - 1), o->u.height_field.heights[j * w + i],
		  (double)j / (h - 1));
}

/* The closest t over every triangle, split as the field splits them. */
static double brute(const struct sc_object *o, struct vec3 org, struct vec3 d)
{
	int w = o->u.height_field.width, h = o->u.height_field.height;
	double best = INFINITY;
	for (int j = 0; j + 1 < h; j++)
		for (int i = 0; i + 1 < w; i++) {
			struct vec3 a = corner(o, i, j), c = corner(o, i + 1, j + 1);
			struct vec3 b[2] = { corner(o, i + 1, j), corner(o, i, j + 1) };
			for (int k = 0; k < 2; k++) {
				double t, u, v;
				if (geom_facet_watertight(org, d, a, b[k], c, 0, best,
							  &t, &u, &v))
					best = t;
			}
		}
	return best;
}

static void t_brute_force(void **state)
{
	(void)state;
	const int sizes[][2] = { { 2, 2 }, { 9, 9 }, { 33, 17 }, { 20, 45 } };
	for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
		struct sc_object *o = field(sizes[k][0], sizes[k][1], 0, false);
		struct shape *s = make(o);
		int hits = 0;
		for (int n = 0; n < 3000; n++) {
			struct vec3 org = v3(rnd_in(-0.5, 1.5), rnd_in(-0.5, 2),
					     rnd_in(-0.5, 1.5));
			struct vec3 to = v3(rnd(), rnd(), rnd());
			struct vec3 d = v3_sub(to, org);
			struct geom_ray r = { org, d, 0, INFINITY };
			struct geom_hit hit;
			double want = brute(o, org, d);
			bool got = shape_intersect(s, &r, &hit);
			assert_int_equal(got, isfinite(want));
			if (got) {
				assert_near(hit.t, want, 1e-12 * (1 + want));
				hits++;
			}
		}
		assert_true(hits > 300);
	}
}

/* Straight down and slanted at every inner corner of the grid and the
 * middle of every inner edge (shared by two cells; the outer boundary is
 * an edge of the surface): each ray hits where it aims. */
static void t_no_gaps(void **state)
{
	(void)state;
	struct sc_object *o = field(17, 13, 0, false);
	struct shape *s = make(o);
	for (int j = 1; j < 12; j++)
		for (int i = 1; i < 16; i++)
			for (int e = 0; e < 3; e++) {
				struct vec3 p = corner(o, i, j);
				if (e == 1)
					p = v3_scale(v3_add(p, corner(o, i + 1, j)), 0.5);
				if (e == 2)
					p = v3_scale(v3_add(p, corner(o, i, j + 1)), 0.5);
				/* steeper than any slope of the field (16 and 12
				 * per unit), so that each crosses, never grazes */
				struct vec3 dirs[2] = { v3(0, -1, 0),
					v3_normalize(v3(rnd_in(-0.05, 0.05), -1,
							rnd_in(-0.05, 0.05))) };
				for (int k = 0; k < 2; k++) {
					struct vec3 org = v3_madd(p, dirs[k], -3);
					struct geom_ray r = { org, dirs[k], 0, INFINITY };
					struct geom_hit hit;
					assert_true(shape_intersect(s, &r, &hit));
					assert_true(hit.t <= 3 + 1e-9);
				}
			}
}

static void t_flat(void **state)
{
	(void)state;
	struct shape *s = make(field(5, 5, 1, false));
	struct geom_ray r = { v3(0.3, 2, 0.7), v3(0, -1, 0), 0, INFINITY };
	struct geom_hit hit;
	assert_true(shape_intersect(s, &r, &hit));
	assert_near(hit.t, 1.5, 1e-12);
	assert_near(hit.n.y, 1, 1e-12);
	/* from below too, the same surface */
	r = (struct geom_ray){ v3(0.3, -2, 0.7), v3(0, 1, 0), 0, INFINITY };
	assert_true(shape_intersect(s, &r, &hit));
	assert_near(hit.t, 2.5, 1e-12);
	assert_true(shape_inside(s, v3(0.3, 0.49, 0.7)));
	assert_true(shape_inside(s, v3(0.3, -7, 0.7)));
	assert_false(shape_inside(s, v3(0.3, 0.51, 0.7)));
	assert_false(shape_inside(s, v3(1.1, 0.2, 0.7)));
	/* a ray asked again from its hit finds nothing more */
	r = (struct geom_ray){ v3(0.3, 2, 0.7), v3(0.1, -1, 0), 0, INFINITY };
	assert_true(shape_intersect(s, &r, &hit));
	r.tmin = hit.t;
	assert_false(shape_intersect(s, &r, &hit));
}

static void t_smooth_plane(void **state)
{
	(void)state;
	struct shape *s = make(field(7, 4, 2, true));
	for (int n = 0; n < 100; n++) {
		struct geom_ray r = { v3(rnd(), 3, rnd()), v3(0, -1, 0), 0,
				      INFINITY };
		struct geom_hit hit;
		assert_true(shape_intersect(s, &r, &hit));
		struct vec3 ns = v3_normalize(hit.ns);
		assert_near(ns.x, -1 / sqrt(2), 1e-6);
		assert_near(ns.y, 1 / sqrt(2), 1e-6);
		assert_near(hit.p.y, hit.p.x, 1e-6);
	}
}

int main(void)
{
	arena_init(&arena);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_brute_force),
		cmocka_unit_test(t_no_gaps),
		cmocka_unit_test(t_flat),
		cmocka_unit_test(t_smooth_plane),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	arena_fini(&arena);
	return rc;
}
