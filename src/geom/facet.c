/*
 * facet.c: what every flat three-cornered face shares, whatever kind it
 * belongs to: the watertight ray test every face in cscene goes through
 * (Woop, Benthin and Wald, Watertight Ray/Triangle Intersection, JCGT
 * 2013): the ray is sheared so that it runs along +z, and the 2D edge
 * functions of the corners decide the hit.  Two faces sharing an edge
 * compute that edge's function from the same numbers with opposite sign,
 * so no ray slips between them.  Done in double; the rare exact zero is
 * redone in long double, as the paper redoes float in double.  And the
 * point, normals and chart of a hit on a face.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

static int max_axis(struct vec3 d)
{
	cs_real x = fabs(d.x), y = fabs(d.y), z = fabs(d.z);
	return x > y ? (x > z ? 0 : 2) : (y > z ? 1 : 2);
}

bool geom_facet_watertight(struct vec3 org, struct vec3 dir, struct vec3 a,
			   struct vec3 b, struct vec3 c, cs_real tmin,
			   cs_real tmax, cs_real *t, cs_real *u, cs_real *v)
{
	int kz = max_axis(dir), kx = (kz + 1) % 3, ky = (kx + 1) % 3;
	cs_real dz = v3_get(dir, kz);
	if (dz == 0)
		return false;
	if (dz < 0) {
		int k = kx;
		kx = ky, ky = k;
	}
	cs_real sx = v3_get(dir, kx) / dz, sy = v3_get(dir, ky) / dz;
	cs_real sz = 1 / dz;
	struct vec3 A = v3_sub(a, org), B = v3_sub(b, org), C = v3_sub(c, org);
	cs_real az = v3_get(A, kz), bz = v3_get(B, kz), cz = v3_get(C, kz);
	cs_real ax = v3_get(A, kx) - sx * az, ay = v3_get(A, ky) - sy * az;
	cs_real bx = v3_get(B, kx) - sx * bz, by = v3_get(B, ky) - sy * bz;
	cs_real cx = v3_get(C, kx) - sx * cz, cy = v3_get(C, ky) - sy * cz;
	cs_real U = cx * by - cy * bx, V = ax * cy - ay * cx;
	cs_real W = bx * ay - by * ax;
	if (U == 0 || V == 0 || W == 0) {
		U = (cs_real)((long double)cx * (long double)by -
			      (long double)cy * (long double)bx);
		V = (cs_real)((long double)ax * (long double)cy -
			      (long double)ay * (long double)cx);
		W = (cs_real)((long double)bx * (long double)ay -
			      (long double)by * (long double)ax);
	}
	if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0))
		return false;
	cs_real det = U + V + W;
	if (det == 0)
		return false;
	cs_real T = sz * (U * az + V * bz + W * cz);
	cs_real tt = T / det;
	if (!(tt > tmin && tt < tmax))
		return false;
	*t = tt;
	*u = V / det;
	*v = W / det;
	return true;
}

/* Point, normals and chart of a hit at barycentrics (u, v) of corners
 * v[0..2]; ns from the corner normals when given.  World space. */
void geom_facet_fill_hit(const struct vec3 v[3], const struct vec3 *normals,
			 cs_real u, cs_real w, struct geom_hit *h)
{
	struct vec3 e1 = v3_sub(v[1], v[0]), e2 = v3_sub(v[2], v[0]);
	struct vec3 ng = v3_normalize(v3_cross(e1, e2));
	h->p = v3_add(v3_add(v3_scale(v[0], 1 - u - w), v3_scale(v[1], u)),
		      v3_scale(v[2], w));
	h->ns = v3(0, 0, 0);
	if (normals) {
		struct vec3 ns = v3_add(v3_add(v3_scale(normals[0], 1 - u - w),
					       v3_scale(normals[1], u)),
					v3_scale(normals[2], w));
		ns = v3_normalize(ns);
		/* the given normals say which side is out */
		if (v3_dot(ns, ng) < 0)
			ng = v3_neg(ng);
		h->ns = ns;
	}
	h->n = ng;
	struct vec3 a1 = v3_normalize(e1), a2 = v3_cross(ng, a1);
	struct vec3 q = v3_sub(h->p, v[0]);
	h->uv = (struct vec2){ v3_dot(q, a1), v3_dot(q, a2) };
}
