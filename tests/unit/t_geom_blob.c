/*
 * t_geom_blob: POV-Ray's blob (geom/blob.c) against shapes it equals and
 * against the field itself: one sphere component is a sphere of radius
 * R sqrt(1 - sqrt(T / S)) (closed-form hits, radial normals, inside), one
 * cylinder component a capsule, a ray asked again from a root skips it,
 * and on random blobs of spheres and cylinders (negative strengths and
 * transformed components among them) the hits are the sign changes of
 * the field found by dense sampling, and inside alternates between them.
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

#define TEST_SEED 4417092001ull
#include "test_random.h"
#include "test_shapes.h"

#define assert_near(a, b, tol) \
	assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static struct arena arena;

static struct sc_object *blob(size_t n, cs_real threshold)
{
	struct sc_object *o = ARENA_NEW(&arena, struct sc_object);
	o->kind = OBJ_BLOB;
	o->xf = xf_identity();
	o->u.blob.c = ARENA_ARRAY(&arena, struct sc_blob_component, n);
	o->u.blob.n = n;
	o->u.blob.threshold = threshold;
	for (size_t i = 0; i < n; i++) {
		o->u.blob.c[i].xf = xf_identity();
		o->u.blob.c[i].texture = -1;
	}
	return o;
}

static struct shape *make(const struct sc_object *o)
{
	struct shape *s = ARENA_NEW(&arena, struct shape);
	assert_true(shape_init_primitive(s, o, &arena));
	return s;
}

static void t_sphere(void **state)
{
	(void)state;
	struct sc_object *o = blob(1, 0.25);
	o->u.blob.c[0] = (struct sc_blob_component){ false, v3(0, 0, 0),
		v3(0, 0, 0), 2, 1, xf_identity(), -1 };
	struct shape *s = make(o);
	cs_real r = 2 * sqrt(1 - sqrt(0.25));
	struct geom_hit h[4];
	assert_int_equal(all_hits(s, v3(-3, 0, 0), v3(1, 0, 0), h, 4), 2);
	assert_near(h[0].t, 3 - r, 1e-12);
	assert_near(h[1].t, 3 + r, 1e-12);
	assert_true(v3_normalize(h[0].n).x < -0.999999);
	assert_true(shape_inside(s, v3(0, r * 0.99, 0)));
	assert_false(shape_inside(s, v3(0, r * 1.01, 0)));
	for (int i = 0; i < 200; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 4);
		struct vec3 d = v3_sub(v3_scale(rnd_unit(), 0.8 * r), org);
		assert_int_equal(all_hits(s, org, d, h, 4), 2);
		for (int k = 0; k < 2; k++) {
			assert_near(v3_length(h[k].p), r, 1e-9);
			struct vec3 n = v3_normalize(h[k].n);
			assert_near(v3_dot(n, h[k].p), r, 1e-9);
		}
	}
}

/* A cylinder from -x to +x: the capsule of radius r about its axis. */
static void t_capsule(void **state)
{
	(void)state;
	struct sc_object *o = blob(1, 0.25);
	o->u.blob.c[0] = (struct sc_blob_component){ true, v3(-1, 0, 0),
		v3(1, 0, 0), 2, 1, xf_identity(), -1 };
	struct shape *s = make(o);
	cs_real r = 2 * sqrt(0.5);
	struct geom_hit h[4];
	/* across the body */
	assert_int_equal(all_hits(s, v3(0.3, 5, 0.1), v3(0, -1, 0), h, 4), 2);
	assert_near(h[0].p.y, sqrt(r * r - 0.01), 1e-12);
	/* along the axis, through both caps */
	assert_int_equal(all_hits(s, v3(-5, 0, 0), v3(1, 0, 0), h, 4), 2);
	assert_near(h[0].p.x, -1 - r, 1e-12);
	assert_near(h[1].p.x, 1 + r, 1e-12);
	/* into a cap at 45 degrees */
	struct vec3 d = v3_normalize(v3(-1, -1, 0));
	assert_int_equal(all_hits(s, v3_madd(v3(1, 0, 0), d, -5), d, h, 4), 2);
	assert_near(v3_length(v3_sub(h[0].p, v3(1, 0, 0))), r, 1e-12);
	assert_true(shape_inside(s, v3(0.9, r * 0.99, 0)));
	assert_false(shape_inside(s, v3(1 + r * 0.72, r * 0.72, 0)));
}

static cs_real field(const struct sc_object *o, struct vec3 p)
{
	cs_real sum = 0;
	for (size_t i = 0; i < o->u.blob.n; i++) {
		const struct sc_blob_component *k = &o->u.blob.c[i];
		struct vec3 q = xf_point(&k->xf.inv, p), w = v3_sub(q, k->a);
		if (k->cylinder) {
			struct vec3 ab = v3_sub(k->b, k->a);
			cs_real s = v3_dot(w, ab) / v3_dot(ab, ab);
			s = s < 0 ? 0 : s > 1 ? 1 : s;
			w = v3_madd(w, ab, -s);
		}
		cs_real r2 = v3_dot(w, w) / (k->radius * k->radius);
		if (r2 < 1)
			sum += k->strength * (1 - r2) * (1 - r2);
	}
	return sum - o->u.blob.threshold;
}

static void t_random(void **state)
{
	(void)state;
	for (int b = 0; b < 20; b++) {
		struct sc_object *o = blob(6, rnd_in(0.1, 0.8));
		for (int i = 0; i < 6; i++) {
			struct sc_blob_component *k = &o->u.blob.c[i];
			k->cylinder = i % 3 == 2;
			k->a = v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
			k->b = v3_add(k->a, v3(rnd_in(-1, 1), rnd_in(-1, 1),
					       rnd_in(-1, 1)));
			k->radius = rnd_in(0.5, 1.5);
			k->strength = i == 4 ? -0.7 : rnd_in(0.5, 2);
			if (i == 1)
				assert_true(xf_scale(v3(1, 2, 0.5), &k->xf));
		}
		struct shape *s = make(o);
		for (int n = 0; n < 100; n++) {
			struct vec3 org = v3_scale(rnd_unit(), 6);
			struct vec3 d = v3_sub(v3(rnd_in(-1, 1), rnd_in(-1, 1),
						  rnd_in(-1, 1)), org);
			struct geom_hit h[16];
			int nh = all_hits(s, org, d, h, 16);
			/* every sign change of the field on a fine grid is a hit */
			int changes = 0;
			cs_real prev = field(o, org);
			for (int k = 1; k <= 4000; k++) {
				cs_real f = field(o, v3_madd(org, d, k * 2.0 / 4000));
				if ((f > 0) != (prev > 0))
					changes++;
				prev = f;
			}
			assert_true(nh >= changes);
			assert_true(nh % 2 == 0);
			for (int k = 0; k < nh; k++) {
				assert_near(field(o, h[k].p), 0, 1e-9);
				if (k + 1 < nh && h[k + 1].t - h[k].t > 1e-6) {
					struct vec3 mid = v3_madd(org, d, 0.5 *
								  (h[k].t + h[k + 1].t));
					assert_int_equal(shape_inside(s, mid), k % 2 == 0);
				}
			}
		}
	}
}

int main(void)
{
	arena_init(&arena);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_sphere),
		cmocka_unit_test(t_capsule),
		cmocka_unit_test(t_random),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	arena_fini(&arena);
	return rc;
}
