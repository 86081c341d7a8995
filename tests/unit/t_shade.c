/*
 * t_shade: POV-Ray's finish terms against closed forms: Lambert with
 * brilliance, Phong and Blinn highlights at known angles, reflection
 * falloff and Fresnel interpolation, the metallic curve's end points, and
 * the interior fade (its limits, and the exponential form's product law).
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "render/shade.h"

#define assert_near(a, b, tol) assert_true(fabs((a) - (b)) <= (tol))

static struct sc_finish finish(void)
{
	struct sc_finish f = { 0 };
	f.diffuse = 0.6;
	f.brilliance = 1;
	f.phong_size = 40;
	f.roughness = 0.05;
	f.reflection_falloff = 1;
	return f;
}

static struct vec3 at_angle(double deg)
{
	double a = deg * M_PI / 180;
	return v3(sin(a), cos(a), 0);
}

static void t_diffuse(void **state)
{
	(void)state;
	struct sc_finish f = finish();
	assert_near(shade_diffuse(&f, false, 0.5, 1), 0.3, 1e-15);
	assert_near(shade_diffuse(&f, false, 0.5, 0.25), 0.075, 1e-15);
	/* a light behind the surface: diffuse_back, 0 by default */
	assert_near(shade_diffuse(&f, true, -0.5, 1), 0, 0);
	f.diffuse_back = 0.2;
	assert_near(shade_diffuse(&f, true, -0.5, 1), 0.1, 1e-15);
	f.brilliance = 3;
	assert_near(shade_diffuse(&f, false, 0.5, 1), 0.6 * 0.125, 1e-15);
	assert_near(shade_diffuse(&f, true, -0.5, 1), 0.2 * 0.125, 1e-15);
	f.diffuse = 0;
	assert_near(shade_diffuse(&f, false, 1, 1), 0, 0);
}

/* The eye ray comes down at 30 degrees from the normal y; its mirror
 * leaves at 30 degrees on the other side. */
static void t_phong(void **state)
{
	(void)state;
	struct sc_finish f = finish();
	f.phong = 0.8;
	struct vec3 n = v3(0, 1, 0);
	struct vec3 d = v3_neg(at_angle(-30));
	assert_near(shade_phong(&f, d, n, at_angle(30)), 0.8, 1e-12);
	/* light 10 degrees off the mirror direction */
	assert_near(shade_phong(&f, d, n, at_angle(40)),
		    0.8 * pow(cos(10 * M_PI / 180), 40), 1e-12);
	/* behind the mirror direction: none */
	assert_near(shade_phong(&f, d, n, v3(-0.5, -1, 0)), 0, 0);
}

static void t_specular(void **state)
{
	(void)state;
	struct sc_finish f = finish();
	f.specular = 0.5;
	f.roughness = 0.1;
	struct vec3 n = v3(0, 1, 0);
	struct vec3 d = v3_neg(at_angle(-30));
	assert_near(shade_specular(&f, d, n, at_angle(30)), 0.5, 1e-12);
	/* light at 50 degrees: the halfway vector is 10 degrees off n */
	assert_near(shade_specular(&f, d, n, at_angle(50)),
		    0.5 * pow(cos(10 * M_PI / 180), 10), 1e-12);
	/* light straight back along the eye: halfway is -d */
	struct vec3 l = v3_neg(d);
	assert_near(shade_specular(&f, d, n, l),
		    0.5 * pow(v3_dot(l, n), 10), 1e-12);
}

static void t_metallic_curve(void **state)
{
	(void)state;
	/* POV-Ray's empirical curve: 0 at normal incidence, 1 at grazing */
	assert_near(shade_metallic_fresnel(1), 0, 1e-6);
	assert_near(shade_metallic_fresnel(0), 1, 1e-6);
	double prev = -1;
	for (double c = 1; c >= 0; c -= 0.05) {
		double v = shade_metallic_fresnel(c);
		assert_true(v >= prev && v >= 0 && v <= 1);
		prev = v;
	}
	struct sc_finish f = finish();
	f.metallic = true;
	struct col3 pig = col3(1, 0.5, 0), light = col3(2, 2, 2);
	struct col3 h = shade_highlight_colour(&f, 1, pig, light);
	assert_near(h.r, 2, 1e-8);
	assert_near(h.g, 1, 1e-7);
	assert_near(h.b, 0, 1e-7);
	f.metallic = false;
	h = shade_highlight_colour(&f, 1, pig, light);
	assert_near(h.g, 2, 0);
}

static void t_reflection_falloff(void **state)
{
	(void)state;
	struct sc_finish f = finish();
	struct col3 rmin = col3(0.1, 0.1, 0.1), rmax = col3(0.9, 0.5, 0.3);
	cs_real w;
	struct col3 r = shade_reflectivity(&f, rmin, rmax, 1, 0, &w);
	assert_near(r.r, 0.1, 1e-15);
	assert_near(w, 0.9, 1e-15);
	r = shade_reflectivity(&f, rmin, rmax, 0, 0, &w);
	assert_near(r.g, 0.5, 1e-15);
	r = shade_reflectivity(&f, rmin, rmax, 0.25, 0, &w);
	assert_near(r.r, 0.1 + 0.75 * 0.8, 1e-12);
	f.reflection_falloff = 2;
	r = shade_reflectivity(&f, rmin, rmax, 0.5, 0, &w);
	assert_near(r.r, 0.1 + 0.25 * 0.8, 1e-12);
}

static void t_reflection_fresnel(void **state)
{
	(void)state;
	struct sc_finish f = finish();
	f.reflection_fresnel = true;
	struct col3 rmin = col3(0, 0, 0), rmax = col3(1, 1, 1);
	cs_real w;
	struct col3 r = shade_reflectivity(&f, rmin, rmax, 0.7, 0.04, &w);
	assert_near(r.r, 0.04, 1e-15);
	assert_near(w, 0.04, 1e-15);
	r = shade_reflectivity(&f, rmin, rmax, 0.7, 1, &w);
	assert_near(r.b, 1, 0);
	/* metallic reflection at normal incidence takes the pigment */
	struct col3 m = shade_metallic_reflection(col3(1, 1, 1), 1, col3(0.8, 0.6, 0.2));
	assert_near(m.g, 0.6, 1e-7);
}

static void t_fade(void **state)
{
	(void)state;
	struct sc_interior in = { 0 };
	in.ior = 1.33;
	in.fade_distance = 2;
	in.fade_power = 1;
	struct col3 fc = col3(0.2, 0.5, 1);
	struct col3 t = shade_fade(&in, fc, 0);
	assert_near(t.r, 1, 1e-15);
	t = shade_fade(&in, fc, 2);
	assert_near(t.r, 0.2 + 0.8 / 2, 1e-15);
	assert_near(t.b, 1, 0);
	t = shade_fade(&in, fc, INFINITY);
	assert_near(t.r, 0.2, 1e-15);
	assert_true(col3_is_finite(t));
	/* Beer-Lambert: exp(-(1 - fc) d / fd), multiplicative in d */
	in.fade_power = 1001;
	struct col3 a = shade_fade(&in, fc, 1.5), b = shade_fade(&in, fc, 2.5);
	struct col3 ab = shade_fade(&in, fc, 4);
	assert_near(a.g * b.g, ab.g, 1e-12);
	assert_near(ab.r, exp(-0.8 * 2), 1e-12);
	t = shade_fade(&in, fc, INFINITY);
	assert_near(t.r, 0, 0);
	assert_near(t.b, 1, 0);
	/* no fade without a distance or a power */
	in.fade_distance = 0;
	assert_false(shade_has_fade(&in));
	t = shade_fade(&in, fc, 100);
	assert_near(t.r, 1, 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_diffuse),
		cmocka_unit_test(t_phong),
		cmocka_unit_test(t_specular),
		cmocka_unit_test(t_metallic_curve),
		cmocka_unit_test(t_reflection_falloff),
		cmocka_unit_test(t_reflection_fresnel),
		cmocka_unit_test(t_fade),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
