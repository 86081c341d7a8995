/*
 * camera: primary rays for POV-Ray 3.7's projections, in its left-handed
 * frame (tracepixel.cpp SetupCamera and CreateCameraRay).  The evaluator
 * has already applied look_at, angle, sky and transforms; this file only
 * projects.  Fisheye, ultra wide angle, omnimax and the cylinders use
 * unit right, up and direction and an aspect ratio from their lengths, as
 * POV-Ray does; panoramic and spherical use the vectors as they are.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>

#include "render/camera.h"
#include "render/pattern.h"

/* POV-Ray's EPSILON and BOUND_HUGE, for the panoramic camera's poles. */
#define CAMERA_EPSILON 1e-10
#define CAMERA_HUGE 2e10

/* The projections whose right, up and direction SetupCamera makes unit. */
static bool is_normalised(enum sc_camera_kind k)
{
	switch (k) {
	case CAM_FISHEYE: case CAM_ULTRA_WIDE_ANGLE: case CAM_OMNIMAX:
	case CAM_CYLINDER_1: case CAM_CYLINDER_2: case CAM_CYLINDER_3:
	case CAM_CYLINDER_4:
		return true;
	default:
		return false;
	}
}

/* SetupCamera's aspect ratio of each projection. */
static cs_real aspect_ratio(enum sc_camera_kind k, cs_real right, cs_real up)
{
	switch (k) {
	case CAM_CYLINDER_1: case CAM_CYLINDER_3: return up;
	case CAM_CYLINDER_2: case CAM_CYLINDER_4: return right;
	case CAM_ULTRA_WIDE_ANGLE: return up / right;
	default: return right / up;
	}
}

/* The lens disc's radius per unit of aperture: POV-Ray 3.7 halves the
 * aperture and jitters over a grid half a unit across, so its blur is
 * that of a lens of radius aperture / 4 (matched against its renders of
 * camera/focalblur.pov: mae 0.0035 at this value, 0.0041 at 10 % more or
 * less). */
#define LENS_PER_APERTURE 0.25

/* Focal blur's lens: across the axis, along right and up made
 * perpendicular to it; the distance in focus is the focal point's from
 * the location, as POV-Ray measures it. */
static void init_lens(struct camera *c, const struct sc_camera *sc)
{
	c->axis = v3_normalize(c->direction);
	c->lens_radius = 0;
	c->lens_samples = 1;
	c->focus_distance = v3_length(v3_sub(sc->focal_point, sc->location));
	bool flat = c->kind == CAM_PERSPECTIVE || c->kind == CAM_ORTHOGRAPHIC;
	if (!(sc->aperture > 0) || !flat || !(c->focus_distance > 0))
		return;
	struct vec3 x = v3_madd(c->right, c->axis, -v3_dot(c->right, c->axis));
	if (!(v3_dot(x, x) > 0))
		return;
	c->lens_x = v3_normalize(x);
	c->lens_y = v3_cross(c->axis, c->lens_x);
	if (v3_dot(c->lens_y, c->up) < 0)
		c->lens_y = v3_neg(c->lens_y);
	c->lens_radius = LENS_PER_APERTURE * sc->aperture;
	c->lens_samples = sc->blur_samples > 1 ? sc->blur_samples : 1;
}

void camera_init(struct camera *c, const struct sc_camera *sc, int width,
		 int height)
{
	c->kind = sc->kind;
	c->location = sc->location;
	/* a zero direction would give NaN rays; the evaluator rejects it, so
	 * this only keeps hand-built scenes safe */
	c->direction = v3_dot(sc->direction, sc->direction) > 0 ? sc->direction
							 : v3(0, 0, 1);
	c->right = sc->right;
	c->up = sc->up;
	c->width = width > 0 ? width : 1;
	c->height = height > 0 ? height : 1;
	c->angle_rad = sc->angle * CS_PI / 180;
	c->h_angle_rad = sc->h_angle * CS_PI / 180;
	c->v_angle_rad = sc->v_angle * CS_PI / 180;
	c->right_len = v3_length(c->right);
	c->up_len = v3_length(c->up);
	c->aspect = aspect_ratio(c->kind, c->right_len, c->up_len);
	c->normal = sc->normal;
	c->mesh = c->kind == CAM_MESH ? sc->mesh : NULL;
	if (c->kind == CAM_MESH && !c->mesh)
		c->kind = CAM_PERSPECTIVE;	/* hand-built scenes only */
	c->pixel_rays = c->mesh ? c->mesh->rays_per_pixel : 1;
	if (is_normalised(c->kind)) {
		c->right = v3_normalize(c->right);
		c->up = v3_normalize(c->up);
		c->direction = v3_normalize(c->direction);
	}
	init_lens(c, sc);
}

bool camera_moves_origin(const struct camera *c)
{
	return c->kind == CAM_ORTHOGRAPHIC || c->kind == CAM_CYLINDER_3 ||
	       c->kind == CAM_CYLINDER_4 || c->kind == CAM_MESH;
}

/* The ray at polar angle phi and angle theta off direction. */
static struct vec3 polar_dir(const struct camera *c, cs_real phi,
			     cs_real theta)
{
	cs_real sy = sin(theta);
	return v3_add(v3_add(v3_scale(c->right, cos(phi) * sy),
			     v3_scale(c->up, sin(phi) * sy)),
		      v3_scale(c->direction, cos(theta)));
}

/* The angle of (x, y) about the centre as POV-Ray takes it. */
static cs_real polar_angle(cs_real x, cs_real y, cs_real rad)
{
	if (rad == 0)
		return 0;
	return x < 0 ? CS_PI - asin(y / rad) : asin(y / rad);
}

static bool fisheye(const struct camera *c, cs_real x0, cs_real y0,
		    struct vec3 *dir)
{
	x0 *= 2 * c->right_len;
	y0 *= 2 * c->up_len;
	cs_real rad = sqrt(x0 * x0 + y0 * y0);
	if (rad > 1)
		return false;
	*dir = polar_dir(c, polar_angle(x0, y0, rad), rad * c->angle_rad / 2);
	return true;
}

/* Omnimax: the film's circle fitted to the dome (POV-Ray's constants). */
static bool omnimax(const struct camera *c, cs_real x0, cs_real y0,
		    struct vec3 *dir)
{
	x0 *= 2, y0 *= 2;
	cs_real a = c->aspect;
	if (a > 1) {
		if (a > 1.283458) {
			x0 *= a / 1.283458;
			y0 = (y0 - 1) / 1.283458 + 1;
		} else {
			y0 = (y0 - 1) / a + 1;
		}
	} else {
		y0 /= a;
	}
	cs_real rad = sqrt(x0 * x0 + y0 * y0);
	if (rad > 1)
		return false;
	cs_real phi = polar_angle(x0, y0, rad);
	cs_real theta = 1.411269 * rad - 0.09439 * rad * rad * rad +
			0.25674 * pow(rad, 5);
	/* nothing below 45 degrees under the projection axis */
	if (sin(phi) * sin(theta) < tan(135 * CS_PI / 180) * cos(theta))
		return false;
	*dir = polar_dir(c, phi, theta);
	return true;
}

static struct vec3 panoramic(const struct camera *c, cs_real x0, cs_real y0)
{
	cs_real lon = (1 - (x0 + 0.5)) * CS_PI, lat = CS_PI * y0;
	cs_real ty = fabs(CS_PI / 2 - fabs(lat)) < CAMERA_EPSILON
			     ? copysign(CAMERA_HUGE, lat) : tan(lat);
	return v3_add(v3_add(v3_scale(c->right, cos(lon)),
			     v3_scale(c->up, ty)),
		      v3_scale(c->direction, sin(lon)));
}

/* d turned by angle about the axis of a (Rodrigues' formula, the sense
 * of POV-Ray's Compute_Axis_Rotation_Transform). */
static struct vec3 turn(struct vec3 d, struct vec3 a, cs_real angle)
{
	a = v3_normalize(a);
	cs_real cs = cos(angle), sn = sin(angle);
	return v3_add(v3_add(v3_scale(d, cs), v3_scale(v3_cross(a, d), sn)),
		      v3_scale(a, v3_dot(a, d) * (1 - cs)));
}

/* The ray of a curved projection at film offsets (x0, y0) in -0.5..0.5;
 * false: that point of the film sees nothing. */
static bool curved_ray(const struct camera *c, cs_real x0, cs_real y0,
		       struct ray *r)
{
	cs_real a = c->angle_rad;
	switch (c->kind) {
	case CAM_FISHEYE:
		return fisheye(c, x0, y0, &r->dir);
	case CAM_OMNIMAX:
		return omnimax(c, x0, y0, &r->dir);
	case CAM_PANORAMIC:
		r->dir = panoramic(c, x0, y0);
		return true;
	case CAM_ULTRA_WIDE_ANGLE:
		x0 *= a, y0 *= a * c->aspect;
		r->dir = v3_add(v3_add(v3_scale(c->right, sin(x0)),
				       v3_scale(c->up, sin(y0))),
				v3_scale(c->direction, cos(x0) * cos(y0)));
		return true;
	case CAM_CYLINDER_1: case CAM_CYLINDER_3:
		x0 *= a, y0 *= c->aspect;
		r->dir = v3_add(v3_scale(c->right, sin(x0)),
				v3_scale(c->direction, cos(x0)));
		if (c->kind == CAM_CYLINDER_1)
			r->dir = v3_madd(r->dir, c->up, y0);
		else
			r->org = v3_madd(c->location, c->up, y0);
		return true;
	case CAM_CYLINDER_2: case CAM_CYLINDER_4:
		y0 *= a, x0 *= c->aspect;
		r->dir = v3_add(v3_scale(c->up, sin(y0)),
				v3_scale(c->direction, cos(y0)));
		if (c->kind == CAM_CYLINDER_2)
			r->dir = v3_madd(r->dir, c->right, x0);
		else
			r->org = v3_madd(c->location, c->right, x0);
		return true;
	case CAM_SPHERICAL: {
		struct vec3 v = turn(c->direction, c->right,
				     -y0 * c->v_angle_rad);
		r->dir = turn(v, c->up, x0 * c->h_angle_rad);
		return true;
	}
	default:
		return false;
	}
}

bool camera_ray(const struct camera *c, cs_real fx, cs_real fy, struct ray *r)
{
	cs_real sx = fx / c->width - 0.5;
	cs_real sy = 0.5 - fy / c->height;
	r->org = c->location;
	r->tmin = 0;
	r->tmax = (cs_real)INFINITY;
	r->lambda_nm = 0;
	/* the mesh camera's rays have no screen point for a normal */
	if (c->kind == CAM_MESH)
		return camera_mesh_ray(c, fx, fy, 0, r);
	if (c->kind == CAM_ORTHOGRAPHIC) {
		r->org = v3_add(c->location, v3_add(v3_scale(c->right, sx),
						    v3_scale(c->up, sy)));
		r->dir = v3_normalize(c->direction);
	} else if (c->kind == CAM_PERSPECTIVE) {
		struct vec3 offset = v3_add(v3_scale(c->right, sx),
					    v3_scale(c->up, sy));
		r->dir = v3_normalize(v3_add(c->direction, offset));
	} else {
		if (!curved_ray(c, sx, sy, r))
			return false;
		r->dir = v3_normalize(r->dir);
	}
	if (c->normal)
		r->dir = pattern_perturb_normal(c->normal, v3(sx, sy, 0), r->dir);
	return true;
}

void camera_lens_ray(const struct camera *c, int k, int n, cs_real spin,
		     struct ray *r)
{
	assert(c->lens_radius > 0 && n > 0 && k >= 0 && k < n);
	/* the ray's direction is unit and ahead of the camera */
	cs_real along = v3_dot(r->dir, c->axis);
	if (!(along > 0))
		return;
	struct vec3 focus = v3_madd(r->org, r->dir, c->focus_distance / along);
	/* Vogel's spiral: equal areas per sample, the golden angle apart */
	const cs_real golden = CS_PI * (3 - sqrt(5.0));
	cs_real rad = c->lens_radius * sqrt((k + 0.5) / n);
	cs_real phi = k * golden + 2 * CS_PI * spin;
	r->org = v3_add(r->org, v3_add(v3_scale(c->lens_x, rad * cos(phi)),
				       v3_scale(c->lens_y, rad * sin(phi))));
	r->dir = v3_normalize(v3_sub(focus, r->org));
}
