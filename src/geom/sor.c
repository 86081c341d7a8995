/*
 * sor.c: POV-Ray's sor (surface of revolution): points <r, y> with y
 * increasing, where r^2 is a cubic in y on each piece between P[i+1] and
 * P[i+2], interpolating r^2 at both ends with the slopes POV-Ray takes
 * from the neighbours (d r^2/dy = 2 r (r_next - r_prev) / (y_next -
 * y_prev)); the first and last points only shape those slopes.  Capped by
 * discs at both ends unless open.
 *
 * Analytic: along the ray r^2 = A t^2 + 2 B t + C and y is linear in t, so
 * each piece is a cubic in t itself (no division by the ray's dy, hence
 * stable for horizontal and grazing rays), solved by poly_roots over the
 * t range where the ray is inside the piece's bounding cylinder.
 * Faces: 0 the base cap, 1 the top cap, 2 + k piece k.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

/* The Hermite cubic through (0, v0) and (h, v1) with slopes m0, m1, in
 * powers of u = y - y0. */
static void hermite(struct sor_seg *g, cs_real h, cs_real v0, cs_real v1,
		    cs_real m0, cs_real m1)
{
	cs_real c1 = h * m0, c2 = -3 * v0 - 2 * h * m0 + 3 * v1 - h * m1;
	cs_real c3 = 2 * v0 + h * m0 - 2 * v1 + h * m1;
	g->d = v0;
	g->c = c1 / h;
	g->b = c2 / (h * h);
	g->a = c3 / (h * h * h);
}

static cs_real seg_r2(const struct sor_seg *g, cs_real u)
{
	return ((g->a * u + g->b) * u + g->c) * u + g->d;
}

/* Largest r over the piece: r^2 at its ends and its turning points. */
static cs_real seg_rmax(const struct sor_seg *g)
{
	cs_real h = g->y1 - g->y0, m = fmax(seg_r2(g, 0), seg_r2(g, h));
	cs_real c[3] = { g->c, 2 * g->b, 3 * g->a }, roots[2];
	int n = poly_roots(c, 2, 0, h, roots);
	for (int i = 0; i < n; i++)
		m = fmax(m, seg_r2(g, roots[i]));
	return sqrt(fmax(0.0, m));
}

static cs_real slope(struct vec2 prev, struct vec2 at, struct vec2 next)
{
	cs_real dy = next.y - prev.y;
	return dy != 0 ? 2 * at.x * (next.x - prev.x) / dy : 0;
}

bool sor_init(struct shape *s, const struct sc_object *o, struct arena *arena)
{
	shape_init_common(s, SHAPE_SOR, o);
	const struct vec2 *p = o->u.lathe.points;
	size_t n = o->u.lathe.npoints;
	if (n < 4)
		return false;
	s->u.sor.segs = ARENA_ARRAY(arena, struct sor_seg, n - 3);
	size_t k = 0;
	s->u.sor.rmax = 0;
	for (size_t i = 0; i + 3 < n; i++) {
		cs_real h = p[i + 2].y - p[i + 1].y;
		if (!(h > 0))
			continue;	/* POV-Ray rejects such points */
		struct sor_seg *g = &s->u.sor.segs[k++];
		g->y0 = p[i + 1].y;
		g->y1 = p[i + 2].y;
		hermite(g, h, p[i + 1].x * p[i + 1].x, p[i + 2].x * p[i + 2].x,
			slope(p[i], p[i + 1], p[i + 2]),
			slope(p[i + 1], p[i + 2], p[i + 3]));
		g->rmax = seg_rmax(g);
		s->u.sor.rmax = fmax(s->u.sor.rmax, g->rmax);
	}
	s->u.sor.nsegs = k;
	if (k == 0)
		return false;
	s->u.sor.ymin = s->u.sor.segs[0].y0;
	s->u.sor.ymax = s->u.sor.segs[k - 1].y1;
	s->u.sor.base_r2 = fmax(0.0, seg_r2(&s->u.sor.segs[0], 0));
	const struct sor_seg *last = &s->u.sor.segs[k - 1];
	s->u.sor.cap_r2 = fmax(0.0, seg_r2(last, last->y1 - last->y0));
	s->u.sor.open = o->u.lathe.open;
	return true;
}

struct sor_best {
	cs_real t;
	int face;
};

static void offer(const struct geom_ray *r, struct sor_best *b, cs_real t,
		  int face)
{
	if (t > r->tmin && t < r->tmax && t < b->t)
		b->t = t, b->face = face;
}

struct radial {
	cs_real A, B, C;	/* r^2 along the ray: A t^2 + 2 B t + C */
};

/* The t range in which the ray is within radius rmax and heights
 * [y0, y1]; false when empty. */
static bool piece_range(const struct geom_ray *r, const struct radial *rd,
			cs_real rmax, cs_real y0, cs_real y1, cs_real *lo,
			cs_real *hi)
{
	*lo = -INFINITY, *hi = INFINITY;
	cs_real dy = r->dir.y, oy = r->org.y;
	if (dy != 0) {
		cs_real a = (y0 - oy) / dy, b = (y1 - oy) / dy;
		*lo = fmin(a, b), *hi = fmax(a, b);
	} else if (oy < y0 || oy > y1) {
		return false;
	}
	cs_real c = rd->C - rmax * rmax;
	if (rd->A > 0) {
		cs_real disc = rd->B * rd->B - rd->A * c;
		if (disc < 0)
			return false;
		cs_real q = -(rd->B + copysign(sqrt(disc), rd->B));
		cs_real ta = q / rd->A, tb = q != 0 ? c / q : 0;
		*lo = fmax(*lo, fmin(ta, tb));
		*hi = fmin(*hi, fmax(ta, tb));
	} else if (c > 0) {
		return false;
	}
	return *lo <= *hi && isfinite(*lo) && isfinite(*hi);
}

static void piece_hits(const struct geom_ray *r, const struct radial *rd,
		       const struct sor_seg *g, int face, struct sor_best *b)
{
	cs_real lo, hi;
	if (!piece_range(r, rd, g->rmax, g->y0, g->y1, &lo, &hi))
		return;
	/* only roots that could beat the best hit so far need solving */
	lo = fmax(lo, r->tmin);
	hi = fmin(hi, fmin(r->tmax, b->t));
	if (lo > hi)
		return;
	/* r^2(u) with u = e + t dy, against A t^2 + 2 B t + C */
	cs_real e = r->org.y - g->y0, dy = r->dir.y;
	cs_real c[4] = {
		seg_r2(g, e) - rd->C,
		((3 * g->a * e + 2 * g->b) * e + g->c) * dy - 2 * rd->B,
		(3 * g->a * e + g->b) * dy * dy - rd->A,
		g->a * dy * dy * dy,
	};
	cs_real roots[3];
	int n = poly_roots(c, 3, lo, hi, roots);
	for (int i = 0; i < n; i++)
		offer(r, b, roots[i], face);
}

static void cap_hit(const struct geom_ray *r, const struct radial *rd,
		    cs_real y, cs_real r2, int face, struct sor_best *b)
{
	if (r->dir.y == 0 || !(r2 > 0))
		return;
	cs_real t = (y - r->org.y) / r->dir.y;
	if ((rd->A * t + 2 * rd->B) * t + rd->C <= r2)
		offer(r, b, t, face);
}

bool sor_intersect(const struct shape *s, const struct geom_ray *r,
		   struct geom_hit *h)
{
	struct vec3 o = r->org, d = r->dir;
	struct radial rd = { d.x * d.x + d.z * d.z, o.x * d.x + o.z * d.z,
			     o.x * o.x + o.z * o.z };
	struct sor_best b = { INFINITY, -1 };
	if (!s->u.sor.open) {
		cap_hit(r, &rd, s->u.sor.ymin, s->u.sor.base_r2, 0, &b);
		cap_hit(r, &rd, s->u.sor.ymax, s->u.sor.cap_r2, 1, &b);
	}
	for (size_t k = 0; k < s->u.sor.nsegs; k++)
		piece_hits(r, &rd, &s->u.sor.segs[k], 2 + (int)k, &b);
	if (b.face < 0)
		return false;
	struct vec3 p = v3_madd(o, d, b.t);
	h->t = b.t;
	h->face = (uint32_t)b.face;
	if (b.face < 2) {
		p.y = b.face == 0 ? s->u.sor.ymin : s->u.sor.ymax;
		h->p = p;
		h->n = v3(0, b.face == 0 ? -1 : 1, 0);
		h->local = p;
		return true;
	}
	const struct sor_seg *g = &s->u.sor.segs[b.face - 2];
	p.y = fmax(g->y0, fmin(g->y1, p.y));
	cs_real u = p.y - g->y0, rho = sqrt(p.x * p.x + p.z * p.z);
	cs_real radius = sqrt(fmax(0.0, seg_r2(g, u)));
	if (rho > 0)
		p.x *= radius / rho, p.z *= radius / rho;
	cs_real dr2 = (3 * g->a * u + 2 * g->b) * u + g->c;
	h->p = p;
	h->n = v3(p.x, -0.5 * dr2, p.z);
	if (!(v3_dot(h->n, h->n) > 0))
		h->n = v3_neg(d);
	h->local = p;
	return true;
}

/* Caps: their plane's x and z; pieces: the angle times the radius there,
 * and the height (from the shape-space point kept in h->local). */
struct vec2 sor_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 p = h->local;
	if (h->face < 2)
		return (struct vec2){ p.x, p.z };
	const struct sor_seg *g = &s->u.sor.segs[h->face - 2];
	cs_real radius = sqrt(fmax(0.0, seg_r2(g, p.y - g->y0)));
	return (struct vec2){ atan2(p.z, p.x) * radius, p.y };
}

bool sor_inside(const struct shape *s, struct vec3 p)
{
	if (!(p.y > s->u.sor.ymin && p.y < s->u.sor.ymax))
		return false;
	size_t lo = 0, hi = s->u.sor.nsegs - 1;
	while (lo < hi) {
		size_t mid = (lo + hi + 1) / 2;
		if (s->u.sor.segs[mid].y0 <= p.y)
			lo = mid;
		else
			hi = mid - 1;
	}
	const struct sor_seg *g = &s->u.sor.segs[lo];
	if (p.y > g->y1)
		return false;	/* in a gap left by rejected points */
	return p.x * p.x + p.z * p.z < seg_r2(g, p.y - g->y0);
}

struct aabb sor_bounds(const struct shape *s)
{
	cs_real r = s->u.sor.rmax;
	return (struct aabb){ v3(-r, s->u.sor.ymin, -r),
			      v3(r, s->u.sor.ymax, r) };
}
