/*
 * xform.c: building, composing and inverting affine transforms.  Composition
 * multiplies both the matrix and its inverse, so an inverse is computed only
 * for a user's matrix.
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "base/xform.h"

static struct mat34 mat_identity(void)
{
	struct mat34 m;
	memset(&m, 0, sizeof m);
	m.m[0][0] = m.m[1][1] = m.m[2][2] = 1;
	return m;
}

/* a then b: b * a */
static struct mat34 mat_then(const struct mat34 *a, const struct mat34 *b)
{
	struct mat34 r;
	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < 4; j++) {
			cs_real s = j == 3 ? b->m[i][3] : 0;
			for (int k = 0; k < 3; k++)
				s += b->m[i][k] * a->m[k][j];
			r.m[i][j] = s;
		}
	}
	return r;
}

/* Inverse of an affine matrix; false when singular (relative determinant). */
static bool mat_invert(const struct mat34 *a, struct mat34 *out)
{
	const cs_real(*m)[4] = a->m;
	cs_real c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
	cs_real c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
	cs_real c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
	cs_real det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
	cs_real scale = 0;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			scale = fmax(scale, fabs(m[i][j]));
	if (!(fabs(det) > 1e-300) || fabs(det) < 1e-14 * scale * scale * scale)
		return false;
	cs_real r[3][3] = {
		{ c00, m[0][2] * m[2][1] - m[0][1] * m[2][2],
		  m[0][1] * m[1][2] - m[0][2] * m[1][1] },
		{ c01, m[0][0] * m[2][2] - m[0][2] * m[2][0],
		  m[0][2] * m[1][0] - m[0][0] * m[1][2] },
		{ c02, m[0][1] * m[2][0] - m[0][0] * m[2][1],
		  m[0][0] * m[1][1] - m[0][1] * m[1][0] },
	};
	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < 3; j++)
			out->m[i][j] = r[i][j] / det;
		out->m[i][3] = -(out->m[i][0] * m[0][3] + out->m[i][1] * m[1][3] +
				 out->m[i][2] * m[2][3]);
	}
	return true;
}

struct xform xf_identity(void)
{
	return (struct xform){ mat_identity(), mat_identity() };
}

struct xform xf_translate(struct vec3 t)
{
	struct xform x = xf_identity();
	x.fwd.m[0][3] = t.x, x.fwd.m[1][3] = t.y, x.fwd.m[2][3] = t.z;
	x.inv.m[0][3] = -t.x, x.inv.m[1][3] = -t.y, x.inv.m[2][3] = -t.z;
	return x;
}

bool xf_scale(struct vec3 s, struct xform *out)
{
	if (s.x == 0 || s.y == 0 || s.z == 0)
		return false;
	*out = xf_identity();
	out->fwd.m[0][0] = s.x, out->fwd.m[1][1] = s.y, out->fwd.m[2][2] = s.z;
	out->inv.m[0][0] = 1 / s.x, out->inv.m[1][1] = 1 / s.y;
	out->inv.m[2][2] = 1 / s.z;
	return true;
}

/* Rotation about one axis by degrees; POV-Ray's sense (left-handed). */
static struct xform rotate_axis(int axis, cs_real degrees)
{
	struct xform x = xf_identity();
	if (degrees == 0)
		return x;
	cs_real r = degrees * (CS_PI / 180);
	cs_real c = cos(r), s = sin(r);
	int i = (axis + 1) % 3, j = (axis + 2) % 3;
	x.fwd.m[i][i] = c, x.fwd.m[i][j] = -s;
	x.fwd.m[j][i] = s, x.fwd.m[j][j] = c;
	x.inv.m[i][i] = c, x.inv.m[i][j] = s;
	x.inv.m[j][i] = -s, x.inv.m[j][j] = c;
	return x;
}

struct xform xf_rotate(struct vec3 degrees)
{
	struct xform x = rotate_axis(0, degrees.x);
	x = xf_then(x, rotate_axis(1, degrees.y));
	return xf_then(x, rotate_axis(2, degrees.z));
}

struct xform xf_axis_rotate(struct vec3 axis, cs_real degrees)
{
	struct vec3 a = v3_normalize(axis);
	cs_real r = degrees * (CS_PI / 180);
	cs_real c = cos(r), s = sin(r), k = 1 - c;
	struct xform x = xf_identity();
	/* Rodrigues' formula; same sense as rotate for a = x, y, z. */
	cs_real m[3][3] = {
		{ c + k * a.x * a.x, k * a.x * a.y - s * a.z, k * a.x * a.z + s * a.y },
		{ k * a.y * a.x + s * a.z, c + k * a.y * a.y, k * a.y * a.z - s * a.x },
		{ k * a.z * a.x - s * a.y, k * a.z * a.y + s * a.x, c + k * a.z * a.z },
	};
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			x.fwd.m[i][j] = m[i][j];
			x.inv.m[j][i] = m[i][j];
		}
	return x;
}

bool xf_from_pov_matrix(const cs_real v[12], struct xform *out)
{
	struct mat34 m;
	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < 3; j++)
			m.m[i][j] = v[j * 3 + i];
		m.m[i][3] = v[9 + i];
	}
	struct mat34 inv;
	if (!mat_invert(&m, &inv))
		return false;
	out->fwd = m;
	out->inv = inv;
	return true;
}

struct xform xf_then(struct xform a, struct xform b)
{
	return (struct xform){ mat_then(&a.fwd, &b.fwd), mat_then(&b.inv, &a.inv) };
}

struct xform xf_inverse(struct xform a)
{
	return (struct xform){ a.inv, a.fwd };
}

bool xf_is_identity(const struct xform *a)
{
	struct mat34 id = mat_identity();
	return memcmp(&a->fwd, &id, sizeof id) == 0;
}

bool xf_in_range(const struct xform *a)
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 4; j++)
			if (!(fabs(a->fwd.m[i][j]) <= XF_MAX_ENTRY &&
			      fabs(a->inv.m[i][j]) <= XF_MAX_ENTRY))
				return false;
	return true;
}

struct vec3 xf_point(const struct mat34 *t, struct vec3 p)
{
	const cs_real(*m)[4] = t->m;
	return v3(m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
		  m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
		  m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]);
}

struct vec3 xf_dir(const struct mat34 *t, struct vec3 d)
{
	const cs_real(*m)[4] = t->m;
	return v3(m[0][0] * d.x + m[0][1] * d.y + m[0][2] * d.z,
		  m[1][0] * d.x + m[1][1] * d.y + m[1][2] * d.z,
		  m[2][0] * d.x + m[2][1] * d.y + m[2][2] * d.z);
}

struct vec3 xf_normal(const struct xform *t, struct vec3 n)
{
	const cs_real(*m)[4] = t->inv.m;
	return v3(m[0][0] * n.x + m[1][0] * n.y + m[2][0] * n.z,
		  m[0][1] * n.x + m[1][1] * n.y + m[2][1] * n.z,
		  m[0][2] * n.x + m[1][2] * n.y + m[2][2] * n.z);
}

struct aabb xf_aabb(const struct mat34 *m, struct aabb b)
{
	struct aabb r = aabb_empty();
	for (int c = 0; c < 8; c++) {
		struct vec3 p = v3(c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y,
				   c & 4 ? b.hi.z : b.lo.z);
		r = aabb_add_point(r, xf_point(m, p));
	}
	return r;
}
