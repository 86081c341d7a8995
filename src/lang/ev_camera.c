/*
 * ev_camera.c: camera { } with POV-Ray 3.5+'s rules (Parse_Camera): the
 * modifiers may come in any order but are applied in a fixed one: right,
 * direction, angle (scales direction to fit right), up, sky, location,
 * look_at (turns direction, right and up, keeping their lengths and the
 * handedness), the orthographic resizing, and finally the transforms.
 * camera { IDENT ... } takes only transforms, applied to the vectors.
 */
#include "cscene.h"

#include <math.h>
#include <stddef.h>

#include "lang/ev.h"
#include "lang/schema.h"

#define CAMERA_EPSILON 1e-10

struct ev_camera {
	struct sc_camera cam;
	struct vec3 look_at;
	double angle;
	struct xform trans;
};

/* Which modifiers were given (the items, for messages). */
struct camera_given {
	const struct item *angle, *look_at;
	bool up, right;
};

static struct ev_camera default_camera(const struct item *blk)
{
	struct ev_camera c;
	c.cam = sc_camera_default();
	c.cam.span = blk->span;
	c.look_at = v3(0, 0, 1);
	c.angle = 90;
	c.trans = xf_identity();
	return c;
}

static void transform_vectors(struct sc_camera *c, const struct xform *t)
{
	c->location = xf_point(&t->fwd, c->location);
	c->direction = xf_dir(&t->fwd, c->direction);
	c->up = xf_dir(&t->fwd, c->up);
	c->right = xf_dir(&t->fwd, c->right);
}

/* angle: direction rescaled so that right spans the viewing angle. */
static void apply_angle(struct cursor *c, struct ev_camera *ec,
			const struct item *at)
{
	struct sc_camera *cam = &ec->cam;
	if (ec->angle >= 180)
		ev_error_item(c->E, at, "camera: the viewing angle must be less "
			      "than 180 degrees");
	if (ec->angle > 0) {
		double len = v3_length(cam->right) /
			     tan(ec->angle * CS_PI / 360) / 2;
		cam->direction = v3_scale(v3_normalize(cam->direction), len);
	}
}

static void apply_look_at(struct cursor *c, struct ev_camera *ec,
			  const struct item *at)
{
	struct sc_camera *cam = &ec->cam;
	double dlen = v3_length(cam->direction), ulen = v3_length(cam->up);
	double rlen = v3_length(cam->right);
	double handed = v3_dot(v3_cross(cam->up, cam->direction), cam->right);
	struct vec3 d = v3_sub(ec->look_at, cam->location);
	/* relative to the coordinates: a camera 6e-6 across is as good as
	 * the same view made with scale 1e-6 (and 1e-100 keeps d's square
	 * from underflowing in v3_normalize) */
	double size = fmax(v3_max_abs(cam->location), v3_max_abs(ec->look_at));
	if (!(v3_max_abs(d) > 1e-12 * size) || v3_max_abs(d) < 1e-100)
		ev_error_item(c->E, at, "camera: location and look_at must be "
			      "different points");
	d = v3_normalize(d);
	struct vec3 r = v3_cross(cam->sky, d);
	if (v3_max_abs(r) < CAMERA_EPSILON)
		r = cam->right;	/* looking along sky: keep the old right */
	r = v3_normalize(r);
	cam->up = v3_scale(v3_cross(d, r), ulen);
	cam->direction = v3_scale(d, dlen);
	cam->right = v3_scale(r, handed > 0 ? rlen : -rlen);
}

/* An orthographic camera spans what a perspective one sees at look_at. */
static void apply_orthographic(struct ev_camera *ec)
{
	struct sc_camera *cam = &ec->cam;
	double k1 = v3_length(v3_sub(ec->look_at, cam->location));
	double k2 = v3_length(cam->direction);
	if (k1 > CAMERA_EPSILON && k2 > CAMERA_EPSILON) {
		cam->right = v3_scale(cam->right, k1 / k2);
		cam->up = v3_scale(cam->up, k1 / k2);
	}
}

/* The camera a camera { } block builds, and what it gave. */
struct camera_read {
	struct ev_camera ec;
	struct camera_given g;
	const struct sc_normal *normal;	/* in perm; NULL: none given */
};
#define CAM(field) offsetof(struct camera_read, ec.field)

static void look_at_given(struct cursor *c, const struct item *it, void *obj)
{
	(void)c;
	((struct camera_read *)obj)->g.look_at = it;
}

static void up_given(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	((struct camera_read *)obj)->g.up = true;
}

static void right_given(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	((struct camera_read *)obj)->g.right = true;
}

/* angle [F]: the float is optional for an orthographic camera; a
 * spherical camera takes angle H [, V] (V default H / 2) */
static void angle(struct cursor *c, const struct item *it, void *obj)
{
	struct camera_read *r = obj;
	struct sc_camera *cam = &r->ec.cam;
	if (cam->kind == CAM_SPHERICAL) {
		cam->h_angle = cur_float(c, "angle: a float expected");
		cam->v_angle = cur_opt_float(c, cam->h_angle / 2);
		if (cam->h_angle < 0 || cam->v_angle < 0)
			ev_error_item(c->E, it, "camera: negative viewing "
				      "angle");
		return;
	}
	r->ec.angle = cam->kind == CAM_ORTHOGRAPHIC
			      ? cur_opt_float(c, 0)
			      : cur_float(c, "angle: a float expected");
	if (r->ec.angle < 0)
		ev_error_item(c->E, it, "camera: negative viewing angle");
	r->g.angle = it;
}

/* blur_samples [MIN,] MAX: the samples per pixel of focal blur */
static void blur_samples(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_camera *cam = &((struct camera_read *)obj)->ec.cam;
	int n = cur_int(c, "blur_samples: a number expected");
	int max = n;
	if (cur_at_float(c)) {
		cam->blur_samples_min = n;
		max = cur_int(c, "blur_samples: a number expected");
	}
	if (n < 1 || max < n)
		ev_error_item(c->E, it, "camera: blur_samples must be at least "
			      "1, and the maximum no less than the minimum");
	cam->blur_samples = max;
}

static void aperture(struct cursor *c, const struct item *it, void *obj)
{
	if (((struct camera_read *)obj)->ec.cam.aperture < 0)
		ev_error_item(c->E, it, "camera: the aperture must not be "
			      "negative");
}

/* the type is read before the loop (camera_type) */
static void type_not_first(struct cursor *c, const struct item *it, void *obj)
{
	(void)obj;
	ev_error_item(c->E, it, "camera: the camera type must come first");
}

/* normal { }: in screen space, which the camera's transforms do not move
 * (checked against POV-Ray 3.7). */
static void camera_normal(struct cursor *c, const struct item *it, void *obj)
{
	((struct camera_read *)obj)->normal = ev_normal(c->E, it, NULL);
}

static const struct sch_param camera_rows[] = {
	{ KW_PERSPECTIVE, SCH_CUSTOM, SCH_NO_FIELD, .before = type_not_first,
	  .dflt = "on", .pov = "Perspective projection" },
	{ KW_ORTHOGRAPHIC, SCH_CUSTOM, SCH_NO_FIELD, .before = type_not_first,
	  .pov = "Orthographic projection" },
	{ KW_FISHEYE, SCH_CUSTOM, SCH_NO_FIELD, .before = type_not_first,
	  .pov = "Fisheye projection" },
	{ KW_ULTRA_WIDE_ANGLE, SCH_CUSTOM, SCH_NO_FIELD,
	  .before = type_not_first, .pov = "Ultra wide angle projection" },
	{ KW_OMNIMAX, SCH_CUSTOM, SCH_NO_FIELD, .before = type_not_first,
	  .pov = "Omnimax projection" },
	{ KW_PANORAMIC, SCH_CUSTOM, SCH_NO_FIELD, .before = type_not_first,
	  .pov = "Panoramic projection" },
	{ KW_CYLINDER, SCH_CUSTOM, SCH_NO_FIELD, .before = type_not_first,
	  .pov = "Cylindrical projection" },
	{ KW_SPHERICAL, SCH_CUSTOM, SCH_NO_FIELD, .before = type_not_first,
	  .pov = "Spherical projection" },
	{ KW_MESH_CAMERA, SCH_BLOCK, SCH_NO_FIELD, .before = type_not_first,
	  .pov = "Mesh projection" },
	{ KW_LOCATION, SCH_VECTOR, CAM(cam.location), .dflt = "<0, 0, 0>",
	  .pov = "Location and Look_At" },
	{ KW_LOOK_AT, SCH_VECTOR, CAM(look_at), .after = look_at_given,
	  .dflt = "<0, 0, 1>", .pov = "Location and Look_At" },
	{ KW_DIRECTION, SCH_VECTOR, CAM(cam.direction), .dflt = "<0, 0, 1>",
	  .pov = "The Direction Vector" },
	{ KW_RIGHT, SCH_VECTOR, CAM(cam.right), .after = right_given,
	  .dflt = "<1.33, 0, 0>", .pov = "Up and Right Vectors" },
	{ KW_UP, SCH_VECTOR, CAM(cam.up), .after = up_given,
	  .dflt = "<0, 1, 0>", .pov = "Up and Right Vectors" },
	{ KW_SKY, SCH_VECTOR, CAM(cam.sky), .dflt = "<0, 1, 0>",
	  .pov = "The Sky Vector" },
	{ KW_ANGLE, SCH_CUSTOM, SCH_NO_FIELD, .after = angle, .dflt = "90",
	  .pov = "Angles" },
	{ KW_NORMAL, SCH_BLOCK, SCH_NO_FIELD, .after = camera_normal,
	  .dflt = "none", .pov = "Camera Ray Perturbation" },
	{ KW_APERTURE, SCH_FLOAT, CAM(cam.aperture), .after = aperture,
	  .dflt = "0", .pov = "Focal Blur" },
	{ KW_FOCAL_POINT, SCH_VECTOR, CAM(cam.focal_point),
	  .dflt = "<0, 0, 1>", .pov = "Focal Blur" },
	{ KW_BLUR_SAMPLES, SCH_CUSTOM, SCH_NO_FIELD, .after = blur_samples,
	  .dflt = "4, 12", .pov = "Focal Blur" },
	{ KW_CONFIDENCE, SCH_FLOAT, CAM(cam.confidence), .dflt = "0.9",
	  .pov = "Focal Blur" },
	{ KW_VARIANCE, SCH_FLOAT, CAM(cam.variance), .dflt = "1/128",
	  .pov = "Focal Blur" },
};
const struct sch_block sch_camera = {
	.name = "camera", .kw = KW_CAMERA, .parent = KW__COUNT,
	.pov = "Reference:Camera", SCH_ROWS(camera_rows), .transforms = true,
};

/* The projection a keyword names; false: it names none. */
static bool projection_of(enum kw k, enum sc_camera_kind *out)
{
	switch (k) {
	case KW_PERSPECTIVE: *out = CAM_PERSPECTIVE; return true;
	case KW_ORTHOGRAPHIC: *out = CAM_ORTHOGRAPHIC; return true;
	case KW_FISHEYE: *out = CAM_FISHEYE; return true;
	case KW_ULTRA_WIDE_ANGLE: *out = CAM_ULTRA_WIDE_ANGLE; return true;
	case KW_OMNIMAX: *out = CAM_OMNIMAX; return true;
	case KW_PANORAMIC: *out = CAM_PANORAMIC; return true;
	case KW_CYLINDER: *out = CAM_CYLINDER_1; return true;
	case KW_SPHERICAL: *out = CAM_SPHERICAL; return true;
	default: return false;
	}
}

/* The projection, first in the block: a keyword, cylinder's with its
 * type 1 to 4 after it. */
static void camera_type(struct cursor *c, struct sc_camera *cam)
{
	for (const struct item *it; (it = cur_peek(c)) &&
	     (it->kind == IT_KEYWORD || it->kind == IT_BLOCK);) {
		if (it->kind == IT_BLOCK && it->kw == KW_MESH_CAMERA) {
			c->i++;
			cam->kind = CAM_MESH;
			cam->mesh = ev_mesh_camera(c->E, it);
			continue;
		}
		if (it->kind == IT_BLOCK || !projection_of(it->kw, &cam->kind))
			return;
		c->i++;
		if (cam->kind == CAM_CYLINDER_1) {
			const struct item *at = cur_peek(c);
			int n = cur_int(c, "the cylinder camera's type (1 to 4) "
					"expected");
			if (n < 1 || n > 4)
				ev_error_item(c->E, at, "camera: the cylinder "
					      "type must be 1 to 4, found %d", n);
			cam->kind = (enum sc_camera_kind)(CAM_CYLINDER_1 + n - 1);
		}
	}
}

static void camera_items(struct cursor *c, struct camera_read *r)
{
	struct xform t;
	for (const struct item *it; (it = cur_next(c));) {
		if (ev_try_transform(c, it, &t))
			r->ec.trans = xf_then(r->ec.trans, t);
		else if (!sch_apply(&sch_camera, c, it, r))
			cur_unexpected(c, it);
	}
}

static void camera_from_identifier(struct cursor *c, struct ev_camera *ec)
{
	struct xform t;
	for (const struct item *it; (it = cur_next(c));) {
		if (!ev_try_transform(c, it, &t))
			ev_error_item(c->E, it, "camera: only transforms may "
				      "follow a camera identifier, found %s",
				      ev_describe(c->E, it));
		transform_vectors(&ec->cam, &t);
		ec->trans = xf_then(ec->trans, t);
	}
}

const void *ev_camera(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "camera");
	struct ev_camera *ec = ARENA_NEW(E->perm, struct ev_camera);
	const struct item *first = cur_peek(&c);
	if (first && first->kind == IT_VALUE && first->val.type == VT_CAMERA) {
		*ec = *(const struct ev_camera *)first->val.u.p;
		c.i++;
		camera_from_identifier(&c, ec);
		return ec;
	}
	struct camera_read r = { default_camera(blk),
				 { NULL, NULL, false, false }, NULL };
	camera_type(&c, &r.ec.cam);
	camera_items(&c, &r);
	r.ec.cam.normal = r.normal;
	*ec = r.ec;
	struct camera_given g = r.g;
	bool flat = ec->cam.kind == CAM_PERSPECTIVE ||
		    ec->cam.kind == CAM_ORTHOGRAPHIC;
	if (g.angle && flat)
		apply_angle(&c, ec, g.angle);
	else if (g.angle)
		ec->cam.angle = ec->angle;
	if (g.look_at)
		apply_look_at(&c, ec, g.look_at);
	if (ec->cam.kind == CAM_ORTHOGRAPHIC && ((!g.up && !g.right) || g.angle))
		apply_orthographic(ec);
	transform_vectors(&ec->cam, &ec->trans);
	if (!(v3_max_abs(ec->cam.location) <= XF_MAX_ENTRY))
		ev_error_item(E, blk, "camera: the location is out of range "
			      "(a coordinate beyond 1e38)");
	ec->cam.right_given = g.right;
	return ec;
}

void ev_set_camera(struct ev *E, const void *cam)
{
	E->scene->camera = ((const struct ev_camera *)cam)->cam;
	E->scene->camera_given = true;
}
