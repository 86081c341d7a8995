/*
 * t_camera: primary rays against hand-computed directions in POV-Ray's
 * frame, the field of view an angle implies, pixel (0, 0) at the top left,
 * and orthographic rays that keep their direction and move their origin.
 * The curved projections: a fisheye's edge at half its angle and nothing
 * outside its circle, a panoramic camera's half turn across the film, a
 * spherical camera's angles, a cylinder 3 camera's moving origin.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "render/camera.h"

#define assert_near(a, b, tol) assert_true(fabs((a) - (b)) <= (tol))

static void assert_vec_near(struct vec3 a, struct vec3 b, double tol)
{
	assert_near(a.x, b.x, tol);
	assert_near(a.y, b.y, tol);
	assert_near(a.z, b.z, tol);
}

/* POV-Ray's default camera: at the origin looking along +z, right
 * <1.33,0,0>, up y, direction z. */
static struct sc_camera pov_default(void)
{
	struct sc_camera c = { 0 };
	c.kind = CAM_PERSPECTIVE;
	c.location = v3(0, 0, 0);
	c.direction = v3(0, 0, 1);
	c.right = v3(1.33, 0, 0);
	c.up = v3(0, 1, 0);
	c.sky = v3(0, 1, 0);
	return c;
}

/* 4 x 2 film, pixel (0, 0): sx = 0.5/4 - 0.5 = -0.375, sy = 0.5 - 0.5/2 =
 * 0.25, so the ray is along (-0.375*1.33, 0.25, 1). */
static void t_top_left_pixel(void **state)
{
	(void)state;
	struct sc_camera sc = pov_default();
	struct camera c;
	camera_init(&c, &sc, 4, 2);
	struct ray r;
	camera_ray(&c, 0.5, 0.5, &r);
	struct vec3 want = v3_normalize(v3(-0.375 * 1.33, 0.25, 1));
	assert_vec_near(r.dir, want, 1e-12);
	assert_vec_near(r.org, v3(0, 0, 0), 0);
	assert_true(r.lambda_nm == 0);
	/* left is -x, top is +y in POV-Ray's left-handed frame */
	assert_true(r.dir.x < 0 && r.dir.y > 0);
}

static void t_centre_and_corners(void **state)
{
	(void)state;
	struct sc_camera sc = pov_default();
	sc.location = v3(1, 2, 3);
	sc.direction = v3(0, 0, 2);
	struct camera c;
	camera_init(&c, &sc, 640, 480);
	struct ray r;
	camera_ray(&c, 320, 240, &r);
	assert_vec_near(r.dir, v3(0, 0, 1), 1e-12);
	assert_vec_near(r.org, v3(1, 2, 3), 0);
	/* the film's bottom-right corner: direction + right/2 - up/2 */
	camera_ray(&c, 640, 480, &r);
	assert_vec_near(r.dir, v3_normalize(v3(0.665, -0.5, 2)), 1e-12);
}

/* A look_at camera with angle A: POV-Ray makes |direction| =
 * 0.5 |right| / tan(A/2), so the film's left and right edges are A apart. */
static void t_angle_is_field_of_view(void **state)
{
	(void)state;
	double angle = 67.0 * M_PI / 180;
	struct sc_camera sc = pov_default();
	struct vec3 fwd = v3_normalize(v3(1, -0.5, 2));
	struct vec3 right = v3_scale(v3_normalize(v3_cross(v3(0, 1, 0), fwd)), 1.5);
	struct vec3 up = v3_normalize(v3_cross(fwd, right));
	sc.right = right;
	sc.up = up;
	sc.direction = v3_scale(fwd, 0.5 * 1.5 / tan(angle / 2));
	struct camera c;
	camera_init(&c, &sc, 300, 200);
	struct ray left, rightmost, mid;
	camera_ray(&c, 0, 100, &left);
	camera_ray(&c, 300, 100, &rightmost);
	camera_ray(&c, 150, 100, &mid);
	assert_near(acos(v3_dot(left.dir, rightmost.dir)), angle, 1e-12);
	assert_vec_near(mid.dir, fwd, 1e-12);
	/* the left edge lies towards -right */
	assert_true(v3_dot(left.dir, right) < 0);
}

static void t_rows_go_down(void **state)
{
	(void)state;
	struct sc_camera sc = pov_default();
	struct camera c;
	camera_init(&c, &sc, 10, 10);
	struct ray r0, r9;
	camera_ray(&c, 5, 0.5, &r0);
	camera_ray(&c, 5, 9.5, &r9);
	assert_true(r0.dir.y > 0 && r9.dir.y < 0);
	assert_near(r0.dir.y, -r9.dir.y, 1e-12);
}

static void t_orthographic(void **state)
{
	(void)state;
	struct sc_camera sc = pov_default();
	sc.kind = CAM_ORTHOGRAPHIC;
	sc.location = v3(0, 1, -5);
	sc.right = v3(4, 0, 0);
	sc.up = v3(0, 3, 0);
	struct camera c;
	camera_init(&c, &sc, 8, 6);
	struct ray a, b;
	camera_ray(&c, 0, 0, &a);
	camera_ray(&c, 8, 6, &b);
	assert_vec_near(a.dir, v3(0, 0, 1), 1e-15);
	assert_vec_near(b.dir, v3(0, 0, 1), 1e-15);
	assert_vec_near(a.org, v3(-2, 2.5, -5), 1e-12);
	assert_vec_near(b.org, v3(2, -0.5, -5), 1e-12);
}

static void t_zero_direction_is_safe(void **state)
{
	(void)state;
	struct sc_camera sc = pov_default();
	sc.direction = v3(0, 0, 0);
	struct camera c;
	camera_init(&c, &sc, 4, 4);
	struct ray r;
	camera_ray(&c, 2, 2, &r);
	assert_true(isfinite(r.dir.x) && isfinite(r.dir.y) && isfinite(r.dir.z));
	assert_near(v3_length(r.dir), 1, 1e-12);
}

static struct camera curved(enum sc_camera_kind kind, double angle)
{
	struct sc_camera sc = pov_default();
	sc.kind = kind;
	sc.right = v3(1, 0, 0);
	sc.angle = angle;
	sc.h_angle = 360;
	sc.v_angle = 180;
	struct camera c;
	camera_init(&c, &sc, 100, 100);
	return c;
}

static void t_fisheye(void **state)
{
	(void)state;
	struct camera c = curved(CAM_FISHEYE, 180);
	struct ray r;
	assert_true(camera_ray(&c, 50, 50, &r));
	assert_vec_near(r.dir, v3(0, 0, 1), 1e-12);
	/* the right edge's middle: 90 degrees off the axis, to the right */
	assert_true(camera_ray(&c, 100, 50, &r));
	assert_vec_near(r.dir, v3(1, 0, 0), 1e-12);
	/* a corner is outside the circle: no ray */
	assert_false(camera_ray(&c, 1, 1, &r));
}

static void t_panoramic_and_spherical(void **state)
{
	(void)state;
	struct camera p = curved(CAM_PANORAMIC, 90);
	struct ray r;
	/* the film's left edge looks along -right, its middle ahead */
	assert_true(camera_ray(&p, 0, 50, &r));
	assert_vec_near(r.dir, v3(-1, 0, 0), 1e-12);
	assert_true(camera_ray(&p, 50, 50, &r));
	assert_vec_near(r.dir, v3(0, 0, 1), 1e-12);
	struct camera s = curved(CAM_SPHERICAL, 90);
	/* a quarter of the film right of the centre: 90 degrees right;
	 * a quarter up: 45 degrees up */
	assert_true(camera_ray(&s, 75, 50, &r));
	assert_vec_near(r.dir, v3(1, 0, 0), 1e-12);
	assert_true(camera_ray(&s, 50, 25, &r));
	assert_vec_near(r.dir, v3_normalize(v3(0, 1, 1)), 1e-12);
}

static void t_cylinder_3(void **state)
{
	(void)state;
	struct camera c = curved(CAM_CYLINDER_3, 90);
	struct ray r;
	/* the top row starts half of up above the location, looking level */
	assert_true(camera_ray(&c, 50, 0, &r));
	assert_vec_near(r.org, v3(0, 0.5, 0), 1e-12);
	assert_vec_near(r.dir, v3(0, 0, 1), 1e-12);
	assert_true(camera_moves_origin(&c));
	assert_true(camera_ray(&c, 100, 50, &r));
	assert_vec_near(r.dir, v3_normalize(v3(1, 0, 1)), 1e-12);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_top_left_pixel),
		cmocka_unit_test(t_centre_and_corners),
		cmocka_unit_test(t_angle_is_field_of_view),
		cmocka_unit_test(t_rows_go_down),
		cmocka_unit_test(t_orthographic),
		cmocka_unit_test(t_zero_direction_is_safe),
		cmocka_unit_test(t_fisheye),
		cmocka_unit_test(t_panoramic_and_spherical),
		cmocka_unit_test(t_cylinder_3),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
