/*
 * itembuf: the light pass's item buffer (paper 3.1.1, after Weghorst 1984
 * and the hemicube of Cohen 1985).  For a point or spot light it is a cube
 * of res x res pixels per face around the light; for a parallel or
 * cylinder light, a grid over the beam's cross-section.  A pixel is marked
 * when a caustic caster is the first thing seen through it: probe rays go
 * through a 2x2 pattern inside every pixel (the closest hit is the
 * z-buffer), casters too small for the probes are marked from their
 * bounding spheres, and the marks are dilated by one pixel so that a
 * caster's silhouette is never cut.  The light pass samples marked pixels
 * only.  What counts as a caster is the probe's business.
 *
 * Cube face f looks along axis f/2 with sign + for even f; a face point
 * (a, b) in [-1, 1]^2 is the direction itembuf_face_dir(f, a, b).  Pixel
 * (x, y) of a face covers a in [-1 + x d, -1 + (x+1) d), d = 2/res.
 */
#ifndef CSCENE_ITEMBUF_H
#define CSCENE_ITEMBUF_H

#include "cscene.h"

#include "base/vec.h"

struct itembuf_probe {
	/* Whether the first surface hit along the ray from org in the
	 * (unit) direction dir is a caster; *dist is its distance then. */
	bool (*sees_caster)(void *ctx, struct vec3 org, struct vec3 dir,
			    double *dist);
	void *ctx;
};

/* A bounding sphere of one caster (radius INFINITY: unbounded). */
struct itembuf_bound {
	struct vec3 centre;
	double radius;
};

struct itembuf {
	bool beam;		/* beam grid (1 face) or cube (6 faces) */
	int res_u, res_v;	/* pixels per face side */
	int nfaces;
	uint8_t *mark;		/* nfaces * res_v * res_u, row-major per face */
	/* beam: the cross-section's corner on the light's plane, its unit
	 * axes, its size, and the beam direction */
	struct vec3 org, axis_u, axis_v, dir;
	double width, height;
	/* what was found */
	size_t nmarked;
	double marked_measure;	/* steradians (cube) or area (beam) */
	double total_measure;	/* 4 pi or width * height */
	double caster_distance;	/* mean distance of the casters probes saw */
	uint64_t probes, probe_hits;
};

/* Item buffer cube around a point light at light.  Returns a buffer with
 * nmarked == 0 when no caster is seen. */
struct itembuf *itembuf_cube(const struct itembuf_probe *probe,
			     struct vec3 light, int res,
			     const struct itembuf_bound *bounds, size_t nbounds);

/* Item buffer over the beam cross-section with corner org, unit axes
 * axis_u, axis_v, size width x height, rays along unit dir; the longer
 * side gets res pixels, pixels are square. */
struct itembuf *itembuf_beam(const struct itembuf_probe *probe,
			     struct vec3 org, struct vec3 axis_u,
			     struct vec3 axis_v, double width, double height,
			     struct vec3 dir, int res,
			     const struct itembuf_bound *bounds, size_t nbounds);

void itembuf_free(struct itembuf *ib);

/* Keeps the marks of the pixels where keep (laid out as mark) is nonzero
 * and clears the others, counting and measuring the marks anew. */
void itembuf_keep(struct itembuf *ib, const uint8_t *keep);

bool itembuf_is_marked(const struct itembuf *ib, int face, int x, int y);

/* Cube geometry: the (not unit) direction of face point (a, b), and back
 * from any nonzero direction to its face and face point. */
struct vec3 itembuf_face_dir(int face, double a, double b);
void itembuf_dir_to_face(struct vec3 dir, int *face, double *a, double *b);

/* Exact solid angle of the face rectangle [a0, a1] x [b0, b1]. */
double itembuf_solid_angle(double a0, double a1, double b0, double b1);

#endif
