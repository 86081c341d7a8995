/*
 * lathe.c: POV-Ray's lathe: an outline of <r, y> points (any spline kind,
 * spline.c) revolved about the y axis.  Analytic:
 *   a linear piece is a frustum (or an annulus when flat), solved as
 *   a quadratic in the ray parameter t directly, which stays well
 *   conditioned for every ray direction;
 *   a curved piece gives POV-Ray's polynomial in the curve parameter s,
 *   dy^2 r(s)^2 = A (y(s) - oy)^2 + 2 B dy (y(s) - oy) + C dy^2 (degree
 *   twice the piece's), whose roots are then polished by Newton steps on
 *   the unexpanded pair of equations; the expanded form loses its digits
 *   for nearly horizontal rays, which start instead from the roots of
 *   y(s) = the height where the ray passes closest to the axis.
 * The inside is the even-odd fill of the outline in the (r, y) half-plane.
 * Faces: piece index.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

struct lathe_data {
	struct spline_seg *segs;
	size_t nsegs;
	struct vec2 lo, hi;	/* (r, y) bounds */
};
_Static_assert(sizeof(struct lathe_data) <= SHAPE_DATA_BYTES, "room");

static struct lathe_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ------------------------------------------------------------ scene */

static void check_point(struct sc_reader *r, enum sc_spline_kind k,
			const struct vec2 *p, int i, int n, size_t at)
{
	bool bad;
	switch (k) {
	case SPLINE_LINEAR: bad = p[i].x < 0; break;
	case SPLINE_QUADRATIC: bad = i > 0 && p[i].x < 0; break;
	case SPLINE_CUBIC: bad = i > 0 && i < n - 1 && p[i].x < 0; break;
	default: bad = (i % 4 == 0 || i % 4 == 3) && p[i].x < 0; break;
	}
	if (bad)
		r->error_at(r, at + (size_t)i,
			    "lathe: point %d has a negative radius", i + 1);
}

/* lathe { [spline] N, P1, ..., PN }: (radius, height) points. */
static void lathe_read(struct sc_reader *r, struct sc_object *o)
{
	enum sc_spline_kind k = SPLINE_LINEAR;
	while (spline_read_kind(r, &k))
		;
	size_t at = r->mark(r);
	int n = r->count(r, 1, "a positive number of points is needed");
	static const int min[3] = { 2, 3, 4 };
	spline_check_count(r, "lathe", at, k, n, min);
	size_t first = r->mark(r);
	struct vec2 *p = spline_read_points(r, n);
	for (int i = 0; i < n; i++)
		check_point(r, k, p, i, n, first);
	o->u.profile.spline = k;
	o->u.profile.points = p;
	o->u.profile.npoints = (size_t)n;
}

/* bounded by the control points, which hold the curve for Bezier pieces
 * and nearly so for the others */
static bool lathe_extent(const struct sc_object *o, struct aabb *out)
{
	cs_real r = 0, lo = HUGE_VAL, hi = -HUGE_VAL;
	for (size_t i = 0; i < o->u.profile.npoints; i++) {
		struct vec2 p = o->u.profile.points[i];
		r = fmax(r, fabs(p.x));
		lo = fmin(lo, p.y);
		hi = fmax(hi, p.y);
	}
	*out = (struct aabb){ v3(-r, lo, -r), v3(r, hi, r) };
	return true;
}

static struct aabb lathe_reach(const struct sc_object *o)
{
	return spline_profile_reach(o->u.profile.points, o->u.profile.npoints);
}

static void lathe_dump(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "%s%s", spline_keyword(o->u.profile.spline),
		 o->u.profile.open ? " open" : "");
	w->end_line(w);
	spline_write_points(w, "point ", o->u.profile.points, o->u.profile.npoints,
			    "");
}

/* POV-Ray's lathe has no open (its ends are open). */
static void lathe_export(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "lathe { %s %zu,", spline_keyword(o->u.profile.spline),
		 o->u.profile.npoints);
	w->end_line(w);
	w->nest(w, 1);
	spline_write_points(w, "", o->u.profile.points, o->u.profile.npoints, ",");
}

/* ---------------------------------------------------------- geometry */

static bool lathe_init(struct shape *s, const struct sc_object *o,
		       struct arena *arena)
{
	size_t n = o->u.profile.npoints;
	if (n < 2)
		return false;
	data(s)->segs = ARENA_ARRAY(arena, struct spline_seg, n);
	data(s)->nsegs = spline_profile_segments(o->u.profile.spline,
						 o->u.profile.points, n,
						 data(s)->segs);
	if (data(s)->nsegs == 0)
		return false;
	spline_orient(data(s)->segs, data(s)->nsegs);
	spline_bounds(data(s)->segs, data(s)->nsegs, &data(s)->lo, &data(s)->hi);
	return true;
}

/* The ray's squared distance from the axis: A t^2 + 2 B t + C. */
struct radial {
	cs_real A, B, C;
};

struct lathe_best {
	cs_real t, s;
	int seg;
};

static void offer(const struct geom_ray *r, struct lathe_best *b, cs_real t,
		  cs_real s, int seg)
{
	if (t > r->tmin && t < r->tmax && t < b->t)
		b->t = t, b->s = s, b->seg = seg;
}

/* Roots of a t^2 + 2 b t + c = 0 into t[]; returns how many. */
static int half_quadratic(cs_real a, cs_real b, cs_real c, cs_real t[2])
{
	if (a == 0) {
		if (b == 0)
			return 0;
		t[0] = -c / (2 * b);
		return 1;
	}
	cs_real discr = b * b - a * c;
	if (discr < 0)
		return 0;
	cs_real q = -(b + copysign(sqrt(discr), b));
	t[0] = q / a;
	if (q == 0)
		return 1;
	t[1] = c / q;
	return 2;
}

static void linear_piece(const struct geom_ray *r, const struct radial *rd,
			 const struct spline_seg *g, int k,
			 struct lathe_best *b)
{
	cs_real oy = r->org.y, dy = r->dir.y, t[2];
	cs_real r0 = g->d.x, dr = g->c.x, y0 = g->d.y, dyy = g->c.y;
	if (dyy == 0) {
		/* a flat piece: an annulus in the plane y = y0 */
		if (dy == 0)
			return;
		cs_real tt = (y0 - oy) / dy;
		cs_real q = sqrt(fmax(0.0, (rd->A * tt + 2 * rd->B) * tt + rd->C));
		cs_real s = dr != 0 ? (q - fabs(r0)) / (fabs(r0 + dr) - fabs(r0)) : -1;
		if (s >= 0 && s <= 1)
			offer(r, b, tt, s, k);
		return;
	}
	/* radius along the ray: e + f t, from the piece's slope */
	cs_real slope = dr / dyy;
	cs_real e = r0 + slope * (oy - y0), f = slope * dy;
	int n = half_quadratic(rd->A - f * f, rd->B - e * f, rd->C - e * e, t);
	for (int i = 0; i < n; i++) {
		cs_real s = (oy + t[i] * dy - y0) / dyy;
		if (s >= 0 && s <= 1)
			offer(r, b, t[i], s, k);
	}
}

static void poly_mul(const cs_real *p, int np, const cs_real *q, int nq,
		     cs_real *out)
{
	for (int i = 0; i <= np + nq; i++)
		out[i] = 0;
	for (int i = 0; i <= np; i++)
		for (int j = 0; j <= nq; j++)
			out[i + j] += p[i] * q[j];
}

/* Newton steps on y(s) = oy + t dy, r(s)^2 = A t^2 + 2 B t + C; false
 * when they do not settle on a solution (a tangent ray). */
static bool polish(const struct geom_ray *r, const struct radial *rd,
		   const struct spline_seg *g, cs_real *s, cs_real *t)
{
	cs_real size = fmax(fmax(fabs(g->lo.x), fabs(g->hi.x)),
			    fmax(fabs(g->lo.y), fabs(g->hi.y)));
	for (int it = 0; it < 8; it++) {
		struct vec2 p = spline_at(g, *s), dp = spline_tangent(g, *s);
		cs_real g1 = p.y - r->org.y - *t * r->dir.y;
		cs_real g2 = p.x * p.x - ((rd->A * *t + 2 * rd->B) * *t + rd->C);
		if (fabs(g1) <= 1e-15 * size && fabs(g2) <= 1e-15 * size * size)
			return true;
		cs_real j11 = dp.y, j12 = -r->dir.y;
		cs_real j21 = 2 * p.x * dp.x, j22 = -2 * (rd->A * *t + rd->B);
		cs_real det = j11 * j22 - j12 * j21;
		cs_real ds = (g1 * j22 - g2 * j12) / det;
		cs_real dt = (j11 * g2 - j21 * g1) / det;
		if (!isfinite(ds) || !isfinite(dt))
			break;
		*s -= ds, *t -= dt;
	}
	struct vec2 p = spline_at(g, *s);
	cs_real g1 = p.y - r->org.y - *t * r->dir.y;
	cs_real g2 = p.x * p.x - ((rd->A * *t + 2 * rd->B) * *t + rd->C);
	return fabs(g1) <= 1e-9 * size && fabs(g2) <= 1e-9 * size * size;
}

static void offer_polished(const struct geom_ray *r, const struct radial *rd,
			   const struct spline_seg *g, int k, cs_real s,
			   cs_real t, struct lathe_best *b)
{
	if (polish(r, rd, g, &s, &t) && s >= 0 && s <= 1)
		offer(r, b, t, s, k);
}

/* A nearly horizontal ray: it meets the piece close to where y(s) is the
 * height of its closest approach to the axis; from there both radial
 * solutions are polished. */
static void shallow_piece(const struct geom_ray *r, const struct radial *rd,
			  const struct spline_seg *g, int k,
			  struct lathe_best *b)
{
	cs_real tc = -rd->B / rd->A, t[2], roots[3];
	cs_real yp[4] = { g->d.y - r->org.y - r->dir.y * tc, g->c.y, g->b.y,
			  g->a.y };
	cs_real rp[4] = { g->d.x, g->c.x, g->b.x, g->a.x };
	int n = poly_roots(yp, 3, 0, 1, roots);
	for (int i = 0; i < n; i++) {
		cs_real q = poly_eval(rp, 3, roots[i]);
		int m = half_quadratic(rd->A, rd->B, rd->C - q * q, t);
		for (int j = 0; j < m; j++)
			offer_polished(r, rd, g, k, roots[i], t[j], b);
	}
}

/* Below this |dy| / |dir| the expanded polynomial has lost its digits. */
#define SHALLOW 1e-4

static void curved_piece(const struct geom_ray *r, const struct radial *rd,
			 const struct spline_seg *g, int k,
			 struct lathe_best *b)
{
	cs_real oy = r->org.y, dy = r->dir.y;
	if (fabs(dy) < SHALLOW * v3_length(r->dir)) {
		shallow_piece(r, rd, g, k, b);
		return;
	}
	cs_real rp[4] = { g->d.x, g->c.x, g->b.x, g->a.x };
	cs_real yp[4] = { g->d.y - oy, g->c.y, g->b.y, g->a.y };
	cs_real r2[7], y2[7], f[7], roots[6];
	poly_mul(rp, 3, rp, 3, r2);
	poly_mul(yp, 3, yp, 3, y2);
	for (int i = 0; i <= 6; i++) {
		cs_real lin = i <= 3 ? 2 * rd->B * dy * yp[i] : 0;
		f[i] = dy * dy * r2[i] - rd->A * y2[i] - lin;
	}
	f[0] -= rd->C * dy * dy;
	int n = poly_roots(f, 6, 0, 1, roots);
	for (int i = 0; i < n; i++)
		offer_polished(r, rd, g, k, roots[i],
			       poly_eval(yp, 3, roots[i]) / dy, b);
}

static bool lathe_intersect(const struct shape *s, const struct geom_ray *r,
			    struct geom_hit *h)
{
	struct vec3 o = r->org, d = r->dir;
	struct radial rd = { d.x * d.x + d.z * d.z, o.x * d.x + o.z * d.z,
			     o.x * o.x + o.z * o.z };
	struct lathe_best b = { HUGE_VAL, 0, -1 };
	for (size_t k = 0; k < data(s)->nsegs; k++) {
		const struct spline_seg *g = &data(s)->segs[k];
		if (g->a.x == 0 && g->a.y == 0 && g->b.x == 0 && g->b.y == 0)
			linear_piece(r, &rd, g, (int)k, &b);
		else
			curved_piece(r, &rd, g, (int)k, &b);
	}
	if (b.seg < 0)
		return false;
	const struct spline_seg *g = &data(s)->segs[b.seg];
	struct vec2 q = spline_at(g, b.s), tg = spline_tangent(g, b.s);
	struct vec3 p = v3_madd(o, d, b.t);
	cs_real rho = sqrt(p.x * p.x + p.z * p.z), radius = fabs(q.x);
	struct vec3 radial = rho > 0 ? v3(p.x / rho, 0, p.z / rho) : v3(1, 0, 0);
	h->t = b.t;
	h->p = v3(radial.x * radius, q.y, radial.z * radius);
	/* the outline's right-hand normal (y', -r'), revolved */
	h->n = v3_scale(v3(tg.y * radial.x, -tg.x, tg.y * radial.z), g->orient);
	if (!(v3_dot(h->n, h->n) > 0))
		h->n = v3_neg(d);
	h->face = (uint32_t)b.seg;
	/* for lathe_chart: the ray's point (its angle) and the outline's
	 * parameter */
	h->local = v3(p.x, b.s, p.z);
	return true;
}

/* The angle times the outline's radius, and the height. */
static struct vec2 lathe_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec2 q = spline_at(&data(s)->segs[h->face], h->local.y);
	return (struct vec2){ atan2(h->local.z, h->local.x) * fabs(q.x), q.y };
}

static bool lathe_inside(const struct shape *s, struct vec3 p)
{
	struct vec2 q = { sqrt(p.x * p.x + p.z * p.z), p.y };
	return spline_encloses(data(s)->segs, data(s)->nsegs, q);
}

static struct aabb lathe_bounds(const struct shape *s)
{
	cs_real r = fmax(fabs(data(s)->lo.x), fabs(data(s)->hi.x));
	return (struct aabb){ v3(-r, data(s)->lo.y, -r),
			      v3(r, data(s)->hi.y, r) };
}

static const struct shape_ops lathe_shape = {
	.init = lathe_init,
	.intersect = lathe_intersect,
	.chart = lathe_chart,
	.inside = lathe_inside,
	.bounds = lathe_bounds,
};

const struct sc_kind lathe_kind = {
	.name = "lathe",
	.kind = OBJ_LATHE,
	.read = lathe_read,
	.sturm = true,
	.extent = lathe_extent,
	.reach = lathe_reach,
	.dump = lathe_dump,
	.export_pov = lathe_export,
	.shape = &lathe_shape,
};
