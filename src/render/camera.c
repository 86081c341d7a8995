/*
 * camera: primary rays for perspective and orthographic cameras, in POV-Ray's
 * left-handed frame.  The evaluator has already applied look_at, angle, sky
 * and transforms; this file only projects.
 */
#include "cscene.h"

#include <math.h>

#include "render/camera.h"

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
}

void camera_ray(const struct camera *c, cs_real fx, cs_real fy, struct ray *r)
{
	cs_real sx = fx / c->width - 0.5;
	cs_real sy = 0.5 - fy / c->height;
	struct vec3 offset = v3_add(v3_scale(c->right, sx), v3_scale(c->up, sy));
	if (c->kind == CAM_ORTHOGRAPHIC) {
		r->org = v3_add(c->location, offset);
		r->dir = v3_normalize(c->direction);
	} else {
		r->org = c->location;
		r->dir = v3_normalize(v3_add(c->direction, offset));
	}
	r->tmin = 0;
	r->tmax = (cs_real)INFINITY;
	r->lambda_nm = 0;
}
