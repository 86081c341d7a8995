/*
 * camera: primary rays with POV-Ray 3.7's projection (tracepixel.cpp
 * CreateCameraRay).  The scene's camera vectors are final; a film position
 * (fx, fy) in pixels, (0, 0) the top-left corner of the image and
 * (width, height) the bottom-right one, maps to sx = fx/width - 0.5 and
 * sy = 0.5 - fy/height, and the ray is direction + sx*right + sy*up from
 * location (perspective) or direction from location + sx*right + sy*up
 * (orthographic).  A pixel's centre is (x + 0.5, y + 0.5).
 */
#ifndef CSCENE_CAMERA_H
#define CSCENE_CAMERA_H

#include "cscene.h"

#include "accel/world.h"
#include "base/vec.h"
#include "scene/scene.h"

struct camera {
	enum sc_camera_kind kind;
	struct vec3 location, direction, right, up;
	cs_real width, height;	/* film size in pixels */
	/* the curved projections' angles, and the lengths of right and up
	 * and the aspect ratio POV-Ray derives from them */
	cs_real angle_rad, h_angle_rad, v_angle_rad;
	cs_real right_len, up_len, aspect;
	const struct sc_normal *normal;	/* the camera's, or NULL */
	/* focal blur: the lens's radius (0: none), its unit axes, the
	 * distance of the plane in focus along the unit axis, and the lens
	 * samples a camera sample takes */
	cs_real lens_radius, focus_distance;
	struct vec3 lens_x, lens_y, axis;
	int lens_samples;
	/* mesh_camera (camera_mesh.c): its meshes, and the rays a pixel
	 * takes (1 for the other projections) */
	const struct sc_mesh_camera *mesh;
	int pixel_rays;
};

/* POV-Ray 3.7 uses right and up as they are: a scene that leaves right at
 * its default <1.33, 0, 0> is stretched on a film that is not 4:3, in
 * POV-Ray as here (checked with POV-Ray 3.7.0 on a 2:1 film). */
void camera_init(struct camera *c, const struct sc_camera *sc, int width,
		 int height);

/* The primary ray through film position (fx, fy); unit direction, an RGB
 * ray (lambda 0) over (0, infinity), its direction perturbed by the
 * camera's normal taken at <sx, sy, 0>, the direction standing for the
 * surface normal (POV-Ray's CreateCameraRay).  False: the projection
 * sees nothing there (outside a fisheye's circle), which POV-Ray leaves
 * black. */
bool camera_ray(const struct camera *c, cs_real fx, cs_real fy, struct ray *r);
/* Focal blur (POV-Ray's JitterCameraRay): ray r of camera_ray moved to
 * lens sample k of n, a Vogel spiral over the disc turned by spin (a
 * fraction of a turn), and aimed where it met the plane in focus, at
 * focus_distance along the camera's axis, so that points there stay
 * sharp and a point at depth D spreads over a circle of radius
 * lens_radius |1/focus_distance - 1/D| on the image plane at depth 1
 * (lens_radius: a quarter of the aperture, as POV-Ray's blur is).
 * Perspective and orthographic cameras only (others: lens_samples 1). */
void camera_lens_ray(const struct camera *c, int k, int n, cs_real spin,
		     struct ray *r);
/* Ray k (0 .. pixel_rays - 1) of the mesh camera through film position
 * (fx, fy); false: that ray is not shot, and the pixel averages the
 * others (black if none), as POV-Ray's TracePixel does.  camera_ray is
 * ray 0. */
bool camera_mesh_ray(const struct camera *c, cs_real fx, cs_real fy, int k,
		     struct ray *r);
/* Whether rays start off the location (orthographic, cylinder 3 and 4),
 * so that each one's medium must be found where it starts. */
bool camera_moves_origin(const struct camera *c);

#endif
