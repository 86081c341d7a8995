/*
 * xform: affine transforms as POV-Ray applies them.  A transform keeps its
 * matrix and inverse together, so rays go to object space with inv, points
 * and directions come back with fwd, and normals with the inverse transpose.
 * Rotations are in degrees, about x then y then z, in POV-Ray's left-handed
 * frame.
 */
#ifndef CSCENE_XFORM_H
#define CSCENE_XFORM_H

#include "cscene.h"

#include "base/vec.h"

/* Row-major 3x4: p' = M[0..2][0..2] p + M[.][3]. */
struct mat34 {
	cs_real m[3][4];
};

struct xform {
	struct mat34 fwd, inv;
};

struct xform xf_identity(void);
struct xform xf_translate(struct vec3 t);
/* Fails (returns false) when a scale factor is zero: not invertible. */
bool xf_scale(struct vec3 s, struct xform *out);
struct xform xf_rotate(struct vec3 degrees);
/* Rotation by degrees about axis (POV-Ray vaxis_rotate). */
struct xform xf_axis_rotate(struct vec3 axis, cs_real degrees);
/* POV-Ray's matrix <v00,v01,v02, v10,...,v32>: rows of 3, the last row the
 * translation, applied as p' = p.x*row0 + p.y*row1 + p.z*row2 + row3.
 * Fails when singular. */
bool xf_from_pov_matrix(const cs_real v[12], struct xform *out);
/* First a, then b. */
struct xform xf_then(struct xform a, struct xform b);
struct xform xf_inverse(struct xform a);
bool xf_is_identity(const struct xform *a);
/* The largest size of a matrix entry, of the transform or its inverse: the
 * BVH keeps boxes and rays in float, whose range ends at 3.4e38, and
 * beyond it a finite double becomes an infinity there.  (Messages spell
 * it "1e38".) */
#define XF_MAX_ENTRY 1e38
/* Every entry of fwd and inv finite and within XF_MAX_ENTRY. */
bool xf_in_range(const struct xform *a);

struct vec3 xf_point(const struct mat34 *m, struct vec3 p);
struct vec3 xf_dir(const struct mat34 *m, struct vec3 d);
/* Normal n given in the space that t maps from, carried to t's target space
 * (inverse transpose); not normalised. */
struct vec3 xf_normal(const struct xform *t, struct vec3 n);
/* The box that holds b transformed by m. */
struct aabb xf_aabb(const struct mat34 *m, struct aabb b);

#endif
