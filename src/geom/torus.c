/*
 * torus.c: POV-Ray's torus { major, minor }: the tube of radius minor
 * around the circle of radius major in the x-z plane, about the y axis.
 * Analytic: the quartic (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2) along the
 * ray, made well conditioned first (origin moved to where the ray enters
 * the bounding sphere, lengths divided by that sphere's radius, so every
 * coefficient is of order one and the roots lie in [0, 2]) and then solved
 * by poly_roots, whose bracketed Newton steps polish each root to full
 * precision; grazing rays (near double roots) stay stable.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

bool torus_init(struct shape *s, const struct sc_object *o)
{
	shape_init_common(s, SHAPE_TORUS, o);
	s->u.torus.major = fabs(o->u.torus.major);
	s->u.torus.minor = fabs(o->u.torus.minor);
	return s->u.torus.minor > 0;
}

/* Roots t (ascending) of the ray with the torus; at most four.  They do
 * not depend on tmin and tmax, so asking again from a root skips it. */
static int torus_roots(const struct shape *s, const struct geom_ray *r,
		       cs_real *t)
{
	/* the bounding sphere is a little larger than R + r, so that the
	 * outer equator's roots are not at the ends of the interval */
	cs_real R = s->u.torus.major, rr = s->u.torus.minor;
	cs_real S = (R + rr) * (1 + 0x1p-20);
	cs_real dlen = v3_length(r->dir);
	if (!(dlen > 0))
		return 0;
	struct vec3 u = v3_scale(r->dir, 1 / dlen);
	cs_real b = v3_dot(r->org, u);
	struct vec3 l = v3_madd(r->org, u, -b);
	cs_real disc = S * S - v3_dot(l, l);
	if (disc < 0)
		return 0;
	cs_real half = sqrt(disc), s_in = -b - half;
	struct vec3 P = v3_scale(v3_madd(r->org, u, s_in), 1 / S);
	cs_real Rn = R / S, rn = rr / S;
	cs_real G = v3_dot(P, P) + Rn * Rn - rn * rn, H = v3_dot(P, u);
	cs_real ax = u.x * u.x + u.z * u.z, bx = P.x * u.x + P.z * u.z;
	cs_real cx = P.x * P.x + P.z * P.z, k = 4 * Rn * Rn;
	cs_real c[5] = {
		G * G - k * cx,
		4 * H * G - 2 * k * bx,
		4 * H * H + 2 * G - k * ax,
		4 * H,
		1,
	};
	cs_real x[4];
	int n = poly_roots(c, 4, 0, 2 * half / S, x);
	for (int i = 0; i < n; i++)
		t[i] = (s_in + x[i] * S) / dlen;
	return n;
}

bool torus_intersect(const struct shape *s, const struct geom_ray *r,
		     struct geom_hit *h)
{
	cs_real t[4];
	int n = torus_roots(s, r, t), i = 0;
	while (i < n && !(t[i] > r->tmin))
		i++;
	if (i == n || !(t[i] < r->tmax))
		return false;
	cs_real R = s->u.torus.major, rr = s->u.torus.minor;
	struct vec3 p = v3_madd(r->org, r->dir, t[i]);
	cs_real q = sqrt(p.x * p.x + p.z * p.z);
	/* the nearest point of the tube's centre circle */
	struct vec3 c = q > 0 ? v3(p.x * R / q, 0, p.z * R / q) : v3(R, 0, 0);
	struct vec3 n_out = v3_normalize(v3_sub(p, c));
	h->t = t[i];
	h->n = n_out;
	h->p = v3_madd(c, n_out, rr);
	h->face = 0;
	h->local = p;
	return true;
}

/* Both angles, times their radii. */
struct vec2 torus_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 p = h->local;
	cs_real R = s->u.torus.major, rr = s->u.torus.minor;
	cs_real q = sqrt(p.x * p.x + p.z * p.z);
	return (struct vec2){ atan2(p.z, p.x) * R, atan2(p.y, q - R) * rr };
}

bool torus_inside(const struct shape *s, struct vec3 p)
{
	cs_real q = sqrt(p.x * p.x + p.z * p.z) - s->u.torus.major;
	return q * q + p.y * p.y < s->u.torus.minor * s->u.torus.minor;
}

struct aabb torus_bounds(const struct shape *s)
{
	cs_real S = s->u.torus.major + s->u.torus.minor, r = s->u.torus.minor;
	return (struct aabb){ v3(-S, -r, -S), v3(S, r, S) };
}
