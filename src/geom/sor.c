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

/* One piece: r^2 = ((a u + b) u + c) u + d with u = y - y0, y0..y1. */
struct sor_seg {
	cs_real a, b, c, d, y0, y1, rmax;
};

struct sor_data {
	struct sor_seg *segs;
	size_t nsegs;
	cs_real ymin, ymax, rmax, base_r2, cap_r2;
	bool open;
};
_Static_assert(sizeof(struct sor_data) <= SHAPE_DATA_BYTES, "room");

static struct sor_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ------------------------------------------------------------ scene */

/* sor { N, P1, ..., PN [open] }: a cubic spline of (radius, height)
 * points with heights increasing from the second to the last but one. */
static void sor_read(struct sc_reader *r, struct sc_object *o)
{
	int n = r->count(r, 4, "at least four points are needed");
	size_t first = r->mark(r);
	struct vec2 *p = spline_read_points(r, n);
	for (int i = 0; i < n; i++)
		if (p[i].x < 0 || (i > 1 && i < n - 1 && p[i].y <= p[i - 1].y))
			r->error_at(r, first + (size_t)i, "sor: point %d has a "
				    "negative radius or does not rise above "
				    "the one before", i + 1);
	o->u.profile.spline = SPLINE_CUBIC;
	o->u.profile.points = p;
	o->u.profile.npoints = (size_t)n;
}

static void sor_open(struct sc_object *o)
{
	o->u.profile.open = true;
}

/* r^2 on one sor piece: the cubic POV-Ray fits (Compute_Sor) through
 * (y1, r1^2) and (y2, r2^2) with slopes 2 r dr/dy, dr/dy taken from the
 * neighbouring points. */
static cs_real piece_r2_max(const struct vec2 *p)
{
	cs_real y1 = p[1].y, y2 = p[2].y, h = y2 - y1;
	cs_real f1 = p[1].x * p[1].x, f2 = p[2].x * p[2].x;
	cs_real k1 = 2 * p[1].x * (p[2].x - p[0].x) / (y2 - p[0].y) * h;
	cs_real k2 = 2 * p[2].x * (p[3].x - p[1].x) / (p[3].y - y1) * h;
	/* f(u) = a u^3 + b u^2 + k1 u + f1 for u = (y - y1) / h in [0, 1] */
	cs_real a = 2 * f1 - 2 * f2 + k1 + k2, b = 3 * f2 - 3 * f1 - 2 * k1 - k2;
	cs_real m = fmax(f1, f2);
	cs_real qa = 3 * a, qb = 2 * b, qc = k1;	/* f'(u) */
	cs_real discr = qb * qb - 4 * qa * qc;
	cs_real u[2] = { -1, -1 };
	if (qa != 0 && discr >= 0) {
		u[0] = (-qb - sqrt(discr)) / (2 * qa);
		u[1] = (-qb + sqrt(discr)) / (2 * qa);
	} else if (qa == 0 && qb != 0) {
		u[0] = -qc / qb;
	}
	for (int i = 0; i < 2; i++)
		if (u[i] > 0 && u[i] < 1)
			m = fmax(m, ((a * u[i] + b) * u[i] + k1) * u[i] + f1);
	return m;
}

/* The exact radius; the surface runs from the second point to the last
 * but one. */
static bool sor_extent(const struct sc_object *o, struct aabb *out)
{
	const struct vec2 *p = o->u.profile.points;
	size_t n = o->u.profile.npoints;
	cs_real r2 = 0;
	for (size_t i = 0; i + 3 < n; i++)
		r2 = fmax(r2, piece_r2_max(&p[i]));
	cs_real r = sqrt(r2);
	*out = (struct aabb){ v3(-r, p[1].y, -r), v3(r, p[n - 2].y, r) };
	return true;
}

static struct aabb sor_reach(const struct sc_object *o)
{
	return spline_profile_reach(o->u.profile.points, o->u.profile.npoints);
}

static void sor_dump(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "%s%s", spline_keyword(o->u.profile.spline),
		 o->u.profile.open ? " open" : "");
	w->end_line(w);
	spline_write_points(w, "point ", o->u.profile.points, o->u.profile.npoints,
			    "");
}

static void sor_export(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "sor { %zu,", o->u.profile.npoints);
	w->end_line(w);
	w->nest(w, 1);
	spline_write_points(w, "", o->u.profile.points, o->u.profile.npoints, ",");
	if (o->u.profile.open) {
		w->text(w, "open");
		w->end_line(w);
	}
}

/* ---------------------------------------------------------- geometry */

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

static bool sor_init(struct shape *s, const struct sc_object *o,
		     struct arena *arena)
{
	const struct vec2 *p = o->u.profile.points;
	size_t n = o->u.profile.npoints;
	if (n < 4)
		return false;
	data(s)->segs = ARENA_ARRAY(arena, struct sor_seg, n - 3);
	size_t k = 0;
	data(s)->rmax = 0;
	for (size_t i = 0; i + 3 < n; i++) {
		cs_real h = p[i + 2].y - p[i + 1].y;
		if (!(h > 0))
			continue;	/* POV-Ray rejects such points */
		struct sor_seg *g = &data(s)->segs[k++];
		g->y0 = p[i + 1].y;
		g->y1 = p[i + 2].y;
		hermite(g, h, p[i + 1].x * p[i + 1].x, p[i + 2].x * p[i + 2].x,
			slope(p[i], p[i + 1], p[i + 2]),
			slope(p[i + 1], p[i + 2], p[i + 3]));
		g->rmax = seg_rmax(g);
		data(s)->rmax = fmax(data(s)->rmax, g->rmax);
	}
	data(s)->nsegs = k;
	if (k == 0)
		return false;
	data(s)->ymin = data(s)->segs[0].y0;
	data(s)->ymax = data(s)->segs[k - 1].y1;
	data(s)->base_r2 = fmax(0.0, seg_r2(&data(s)->segs[0], 0));
	const struct sor_seg *last = &data(s)->segs[k - 1];
	data(s)->cap_r2 = fmax(0.0, seg_r2(last, last->y1 - last->y0));
	data(s)->open = o->u.profile.open;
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
	*lo = -HUGE_VAL, *hi = HUGE_VAL;
	cs_real dy = r->dir.y, oy = r->org.y;
	if (dy != 0) {
		cs_real a = (y0 - oy) / dy, b = (y1 - oy) / dy;
		*lo = fmin(a, b), *hi = fmax(a, b);
	} else if (oy < y0 || oy > y1) {
		return false;
	}
	cs_real c = rd->C - rmax * rmax;
	if (rd->A > 0) {
		cs_real discr = rd->B * rd->B - rd->A * c;
		if (discr < 0)
			return false;
		cs_real q = -(rd->B + copysign(sqrt(discr), rd->B));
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

static bool sor_intersect(const struct shape *s, const struct geom_ray *r,
			  struct geom_hit *h)
{
	struct vec3 o = r->org, d = r->dir;
	struct radial rd = { d.x * d.x + d.z * d.z, o.x * d.x + o.z * d.z,
			     o.x * o.x + o.z * o.z };
	struct sor_best b = { HUGE_VAL, -1 };
	if (!data(s)->open) {
		cap_hit(r, &rd, data(s)->ymin, data(s)->base_r2, 0, &b);
		cap_hit(r, &rd, data(s)->ymax, data(s)->cap_r2, 1, &b);
	}
	for (size_t k = 0; k < data(s)->nsegs; k++)
		piece_hits(r, &rd, &data(s)->segs[k], 2 + (int)k, &b);
	if (b.face < 0)
		return false;
	struct vec3 p = v3_madd(o, d, b.t);
	h->t = b.t;
	h->face = (uint32_t)b.face;
	if (b.face < 2) {
		p.y = b.face == 0 ? data(s)->ymin : data(s)->ymax;
		h->p = p;
		h->n = v3(0, b.face == 0 ? -1 : 1, 0);
		h->local = p;
		return true;
	}
	const struct sor_seg *g = &data(s)->segs[b.face - 2];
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
static struct vec2 sor_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 p = h->local;
	if (h->face < 2)
		return (struct vec2){ p.x, p.z };
	const struct sor_seg *g = &data(s)->segs[h->face - 2];
	cs_real radius = sqrt(fmax(0.0, seg_r2(g, p.y - g->y0)));
	return (struct vec2){ atan2(p.z, p.x) * radius, p.y };
}

static bool sor_inside(const struct shape *s, struct vec3 p)
{
	if (!(p.y > data(s)->ymin && p.y < data(s)->ymax))
		return false;
	size_t lo = 0, hi = data(s)->nsegs - 1;
	while (lo < hi) {
		size_t mid = (lo + hi + 1) / 2;
		if (data(s)->segs[mid].y0 <= p.y)
			lo = mid;
		else
			hi = mid - 1;
	}
	const struct sor_seg *g = &data(s)->segs[lo];
	if (p.y > g->y1)
		return false;	/* in a gap left by rejected points */
	return p.x * p.x + p.z * p.z < seg_r2(g, p.y - g->y0);
}

static struct aabb sor_bounds(const struct shape *s)
{
	cs_real r = data(s)->rmax;
	return (struct aabb){ v3(-r, data(s)->ymin, -r),
			      v3(r, data(s)->ymax, r) };
}

static const struct shape_ops sor_shape = {
	.init = sor_init,
	.intersect = sor_intersect,
	.chart = sor_chart,
	.inside = sor_inside,
	.bounds = sor_bounds,
};

const struct sc_kind sor_kind = {
	.name = "sor",
	.kind = OBJ_SOR,
	.read = sor_read,
	.open = sor_open,
	.sturm = true,
	.extent = sor_extent,
	.reach = sor_reach,
	.dump = sor_dump,
	.export_pov = sor_export,
	.shape = &sor_shape,
};
