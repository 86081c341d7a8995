/*
 * mesh_uv.c: uv_mapping on a mesh (POV-Ray's Mesh::UVCoord): the uv
 * coordinates given at a face's corners (uv_vectors), interpolated at
 * the hit by its barycentrics.  A face given none has <0, 0> at every
 * corner, as in POV-Ray.  The barycentrics come from the world point and
 * the world corners: they are affine invariants, so they are those of
 * POV-Ray's object-space computation.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"
#include "geom/mesh.h"

static struct vec2 corner_uv(const struct sc_mesh *m, size_t f, int k)
{
	uint32_t i = m->face_uvs ? m->face_uvs[f][k] : UINT32_MAX;
	return i < m->nuvs ? m->uvs[i] : (struct vec2){ 0, 0 };
}

/* Barycentrics (b1, b2) of p's projection on the plane of v: p = v0 +
 * b1 (v1 - v0) + b2 (v2 - v0); false for a face with no area. */
static bool barycentrics(const struct vec3 v[3], struct vec3 p, cs_real *b1,
			 cs_real *b2)
{
	struct vec3 e1 = v3_sub(v[1], v[0]), e2 = v3_sub(v[2], v[0]);
	struct vec3 q = v3_sub(p, v[0]);
	cs_real d11 = v3_dot(e1, e1), d12 = v3_dot(e1, e2), d22 = v3_dot(e2, e2);
	cs_real q1 = v3_dot(q, e1), q2 = v3_dot(q, e2);
	cs_real det = d11 * d22 - d12 * d12;
	if (!(fabs(det) > 0))
		return false;
	*b1 = (d22 * q1 - d12 * q2) / det;
	*b2 = (d11 * q2 - d12 * q1) / det;
	return true;
}

struct vec2 mesh_uv(const struct shape *s, const struct geom_hit *h)
{
	const struct sc_mesh *m = mesh_data(s)->mesh;
	size_t f = h->face;
	if (!m->face_uvs || f >= m->nfaces)
		return (struct vec2){ 0, 0 };
	struct vec3 v[3];
	mesh_face_corners(s->obj, f, v);
	cs_real b1, b2;
	if (!barycentrics(v, h->p, &b1, &b2))
		return corner_uv(m, f, 0);
	struct vec2 a = corner_uv(m, f, 0), b = corner_uv(m, f, 1),
		    c = corner_uv(m, f, 2);
	cs_real b0 = 1 - b1 - b2;
	return (struct vec2){ b0 * a.x + b1 * b.x + b2 * c.x,
			      b0 * a.y + b1 * b.y + b2 * c.y };
}
