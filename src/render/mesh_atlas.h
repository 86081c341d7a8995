/*
 * mesh_atlas: the receiving charts of a mesh for the light pass.  A mesh
 * is one surface, so its illumination maps should not stop at triangle
 * edges: faces that share a vertex (welded by position) and whose normals
 * stay within a cone of a seed face's are grown into one chart, a plane
 * projection along the seed's normal, so a splat crosses the edges inside
 * a chart and its texels are uniform in world units to within the cone's
 * cosine.  Where two charts meet, a splat's kernel reaches past its own
 * chart's faces; the read-back sums, at a face, its own chart and the
 * charts of the faces around it (each at its own projection of the
 * point), so the neighbours' spill is read where it landed and the
 * caustic is continuous across chart borders too.
 *
 * Built once per light pass for the receiving meshes (casters.c), read by
 * every thread.
 */
#ifndef CSCENE_MESH_ATLAS_H
#define CSCENE_MESH_ATLAS_H

#include "cscene.h"

#include "accel/world.h"
#include "scene/scene.h"

/* Charts other than its own whose spill a face reads back. */
#define MESH_ATLAS_NEAR 3
/* A chart number no chart has: the whole mesh, of the wavefront's
 * signatures (charts number less than the faces, under 2^31). */
#define MESH_ATLAS_WHOLE UINT32_C(0x7fffffff)

struct mesh_atlases;

/* The atlases of the meshes among objects (CSG walked), but for those
 * skip says are not receivers (casters); NULL where there are none.
 * Freed by mesh_atlases_free. */
struct mesh_atlases *mesh_atlases_build(const struct sc_scene *scene,
					bool (*skip)(const void *ctx,
						     const struct sc_object *o),
					const void *ctx);
void mesh_atlases_free(struct mesh_atlases *A);

/* Where a hit h lands in an atlas: the i-th chart that reads it back
 * (i = 0: the chart of h's face, where its splat goes; then the charts
 * of the faces around, 1 <= i <= MESH_ATLAS_NEAR), its chart position,
 * the stretch to divide the maps' irradiance by (lp_chart_stretch's) and
 * the weight of the power deposited there (below).  False when h's
 * object has no atlas (A may be NULL) or there is no i-th chart. */
struct mesh_atlas_frame;
struct mesh_atlas_pos {
	uint32_t chart;
	const struct mesh_atlas_frame *frame;	/* the chart's projection */
	double u, v;
	double stretch;
	double weight;
};
bool mesh_atlas_at(const struct mesh_atlases *A, const struct hit *h, int i,
		   struct mesh_atlas_pos *out);

/* The chart position of world point p in the chart of frame (a point
 * near the chart's faces, as a ray's neighbour's hit on the next chart:
 * the wavefront goes on over the border, so the kernels on both sides
 * of it reach their real neighbours). */
void mesh_atlas_project(const struct mesh_atlas_frame *frame, struct vec3 p,
			double *u, double *v);

/* The factor of the power arriving along dir at a mesh hit h that makes
 * its irradiance follow the interpolated normal as the eye pass's direct
 * light does (the cosine to the smooth normal over that to the face's;
 * 1 on a flat face), so that the caustic and the shadow wavefront's
 * negative power match the shading of smooth_triangle and mesh normals
 * instead of showing the faces. */
double mesh_atlas_shading(const struct hit *h, struct vec3 dir);

/* Charts and bytes of all atlases (for --stats and tests). */
size_t mesh_atlases_ncharts(const struct mesh_atlases *A);
size_t mesh_atlases_bytes(const struct mesh_atlases *A);

#endif
