/*
 * camera_mesh: POV-Ray 3.7's mesh_camera (tracepixel.cpp CreateCameraRay,
 * MESH_CAMERA): each ray leaves a face of a mesh along the face's normal
 * as POV-Ray computes it (cross(P3 - P1, P2 - P1), made unit), from the
 * face's centroid, or for distribution 3 from the point of the face that
 * has the pixel's uv.  The camera's location z moves the start along the
 * normal and a direction z below zero turns the ray round; then the
 * mesh's transform places both.  Which face a pixel takes is the
 * distribution's rule (see scene.h); a pixel with no face is not traced.
 */
#include "cscene.h"

#include <math.h>

#include "render/camera.h"

#define MESH_CAMERA_EPSILON 1e-10	/* POV-Ray's EPSILON */

static struct vec3 corner(const struct sc_mesh *m, size_t f, int k)
{
	return m->vertices[m->faces[f][k]];
}

/* POV-Ray's face normal (Compute_Mesh_Triangle's S_Normal), unit; zero
 * for a face with no area. */
static struct vec3 face_normal(const struct sc_mesh *m, size_t f)
{
	struct vec3 p1 = corner(m, f, 0);
	struct vec3 n = v3_cross(v3_sub(corner(m, f, 2), p1),
				 v3_sub(corner(m, f, 1), p1));
	cs_real len = v3_length(n);
	return len > 0 ? v3_scale(n, 1 / len) : n;
}

/* The ray from org along dir (mesh space) of mesh o, as the camera's
 * location and direction adjust it; false for a face with no normal. */
static bool place_ray(const struct camera *c, const struct sc_object *o,
		      struct vec3 org, struct vec3 dir, struct ray *r)
{
	if (!(v3_dot(dir, dir) > 0))
		return false;
	org = v3_madd(org, dir, c->location.z);
	if (c->direction.z < -MESH_CAMERA_EPSILON)
		dir = v3_neg(dir);
	if (o->has_xf) {
		org = xf_point(&o->xf.fwd, org);
		dir = xf_normal(&o->xf, dir);
	}
	r->org = org;
	r->dir = v3_normalize(dir);
	return v3_dot(r->dir, r->dir) > 0;
}

/* From the centroid of face f of mesh o. */
static bool centroid_ray(const struct camera *c, const struct sc_object *o,
			 size_t f, struct ray *r)
{
	const struct sc_mesh *m = &o->u.mesh;
	struct vec3 sum = v3_add(v3_add(corner(m, f, 0), corner(m, f, 1)),
				 corner(m, f, 2));
	return place_ray(c, o, v3_scale(sum, 1.0 / 3), face_normal(m, f), r);
}

static struct vec2 uv_at(const struct sc_mesh *m, size_t f, int k)
{
	uint32_t i = m->face_uvs ? m->face_uvs[f][k] : UINT32_MAX;
	return i < m->nuvs ? m->uvs[i] : (struct vec2){ 0, 0 };
}

/* The barycentrics b of (u, v) in the uv triangle of face f; false if
 * it lies outside (or the uv triangle has no area). */
static bool uv_barycentrics(const struct sc_mesh *m, size_t f, cs_real u,
			    cs_real v, cs_real b[3])
{
	struct vec2 p1 = uv_at(m, f, 0), p2 = uv_at(m, f, 1), p3 = uv_at(m, f, 2);
	cs_real scale = (p2.x - p1.x) * (p3.y - p1.y) -
			(p3.x - p1.x) * (p2.y - p1.y);
	if (scale == 0)
		return false;
	b[0] = ((p2.x - u) * (p3.y - v) - (p3.x - u) * (p2.y - v)) / scale;
	b[1] = ((p3.x - u) * (p1.y - v) - (p1.x - u) * (p3.y - v)) / scale;
	b[2] = ((p1.x - u) * (p2.y - v) - (p2.x - u) * (p1.y - v)) / scale;
	return b[0] >= 0 && b[1] >= 0 && b[2] >= 0;
}

/* Distribution 3: from the point of the first face of meshes[0] holding
 * the uv (u, v), along its normal, or with smooth the smooth face's
 * interpolated normal. */
static bool uv_ray(const struct camera *c, cs_real u, cs_real v, struct ray *r)
{
	const struct sc_mesh_camera *mc = c->mesh;
	const struct sc_object *o = mc->meshes[0];
	const struct sc_mesh *m = &o->u.mesh;
	int g = mc->grid;
	cs_real ci = floor(u * g), cj = floor(v * g);
	if (!(ci >= 0 && ci < g && cj >= 0 && cj < g)) {
		/* off the index: only faces reaching past [0, 1] are there,
		 * in the edge cells */
		ci = ci < 0 ? 0 : ci >= g ? g - 1 : ci;
		cj = cj < 0 ? 0 : cj >= g ? g - 1 : cj;
	}
	size_t cell = (size_t)cj * (size_t)g + (size_t)ci;
	for (uint32_t k = mc->cell_start[cell]; k < mc->cell_start[cell + 1]; k++) {
		size_t f = mc->cell_faces[k];
		cs_real b[3];
		if (!uv_barycentrics(m, f, u, v, b))
			continue;
		struct vec3 p = v3_add(v3_add(v3_scale(corner(m, f, 0), b[0]),
					      v3_scale(corner(m, f, 1), b[1])),
				       v3_scale(corner(m, f, 2), b[2]));
		struct vec3 n = face_normal(m, f);
		if (mc->smooth && m->normals && m->face_normals &&
		    m->face_normals[f][0] < m->nnormals) {
			n = v3(0, 0, 0);
			for (int i = 0; i < 3; i++)
				n = v3_madd(n, m->normals[m->face_normals[f][i]],
					    b[i]);
		}
		return place_ray(c, o, p, n, r);
	}
	return false;
}

/* Face i of all the meshes together (distribution 1). */
static bool summed_face_ray(const struct camera *c, size_t i, struct ray *r)
{
	const struct sc_mesh_camera *mc = c->mesh;
	for (size_t k = 0, start = 0; k < mc->nmeshes; start = mc->face_end[k++])
		if (i < mc->face_end[k])
			return centroid_ray(c, mc->meshes[k], i - start, r);
	return false;
}

bool camera_mesh_ray(const struct camera *c, cs_real fx, cs_real fy, int k,
		     struct ray *r)
{
	const struct sc_mesh_camera *mc = c->mesh;
	/* POV-Ray 3.7.0's pixel (px, py), its film position's corner: its
	 * renders take uv (px / width, 1 - py / height) for distribution 3,
	 * and face row py - 1 (row 0 for the first two) for the others
	 * (measured: a strip of faces, and a uv square, each seen through
	 * its own colour).  Its first row and last column under distribution
	 * 3 look like the mean of two such uv, which this does not copy. */
	cs_real px = floor(fx), py = floor(fy);
	if (mc->distribution == 3)
		return uv_ray(c, px / c->width, 1 - py / c->height, r);
	size_t w = (size_t)c->width;
	size_t x = (size_t)fmax(0, fmin(px, c->width - 1));
	size_t y = (size_t)fmax(0, fmin(py - 1, c->height - 1));
	size_t i = y * w + x;
	switch (mc->distribution) {
	case 0: {
		const struct sc_object *o = mc->meshes[k];
		return i < o->u.mesh.nfaces && centroid_ray(c, o, i, r);
	}
	case 1:
		return summed_face_ray(c, i + (size_t)k * mc->face_end[mc->nmeshes - 1],
				       r);
	default: {
		/* side by side: mesh n takes the n-th strip of columns; its
		 * face index counts x from the image's left edge, as
		 * POV-Ray's does */
		cs_real strip = c->width / (cs_real)mc->nmeshes;
		size_t n = (size_t)(x / strip);
		if (n >= mc->nmeshes)
			return false;
		size_t j = y * (size_t)(w / mc->nmeshes) + x;
		const struct sc_object *o = mc->meshes[n];
		return j < o->u.mesh.nfaces && centroid_ray(c, o, j, r);
	}
	}
}
