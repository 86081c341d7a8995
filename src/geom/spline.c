/*
 * spline.c: the outlines of swept and revolved kinds as cubic polynomial
 * pieces, with POV-Ray's four spline kinds (as its sources make them):
 *   linear:    a piece per pair of points;
 *   quadratic: a piece from P[i+1] to P[i+2] leaving P[i+1] along
 *              (P[i+2] - P[i]) / 2 (P[i] is a control point);
 *   cubic:     Catmull-Rom from P[i+1] to P[i+2] (P[i], P[i+3] control);
 *   bezier:    each group of four points is one Bezier piece.
 * A closed outline consists of sub-outlines that end where a point repeats
 * the sub-outline's first point (for quadratic and cubic the first point
 * after the leading control point).  The even-odd inside test counts the
 * pieces crossed by a ray from the point towards +x.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

/* Points closer than this relative to the outline's size are the same
 * point (POV-Ray compares with a fixed 1e-10). */
#define SAME_POINT 1e-10

static struct vec2 v2(cs_real x, cs_real y)
{
	return (struct vec2){ x, y };
}

/* A piece from polynomial coefficients; its bounds from its Bezier
 * control points, whose hull holds the curve. */
static struct spline_seg make_seg(struct vec2 a, struct vec2 b, struct vec2 c,
				  struct vec2 d)
{
	struct spline_seg g = { a, b, c, d, d, d, 1 };
	struct vec2 p[3] = {
		v2(d.x + c.x / 3, d.y + c.y / 3),
		v2(d.x + 2 * c.x / 3 + b.x / 3, d.y + 2 * c.y / 3 + b.y / 3),
		v2(a.x + b.x + c.x + d.x, a.y + b.y + c.y + d.y),
	};
	for (int i = 0; i < 3; i++) {
		g.lo.x = fmin(g.lo.x, p[i].x), g.lo.y = fmin(g.lo.y, p[i].y);
		g.hi.x = fmax(g.hi.x, p[i].x), g.hi.y = fmax(g.hi.y, p[i].y);
	}
	return g;
}

static struct spline_seg linear_seg(struct vec2 p0, struct vec2 p1)
{
	return make_seg(v2(0, 0), v2(0, 0), v2(p1.x - p0.x, p1.y - p0.y), p0);
}

static struct spline_seg quadratic_seg(const struct vec2 *p)
{
	return make_seg(v2(0, 0),
			v2(0.5 * p[0].x - p[1].x + 0.5 * p[2].x,
			   0.5 * p[0].y - p[1].y + 0.5 * p[2].y),
			v2(0.5 * (p[2].x - p[0].x), 0.5 * (p[2].y - p[0].y)), p[1]);
}

static struct spline_seg cubic_seg(const struct vec2 *p)
{
	struct vec2 a, b, c;
	a.x = -0.5 * p[0].x + 1.5 * p[1].x - 1.5 * p[2].x + 0.5 * p[3].x;
	a.y = -0.5 * p[0].y + 1.5 * p[1].y - 1.5 * p[2].y + 0.5 * p[3].y;
	b.x = p[0].x - 2.5 * p[1].x + 2 * p[2].x - 0.5 * p[3].x;
	b.y = p[0].y - 2.5 * p[1].y + 2 * p[2].y - 0.5 * p[3].y;
	c.x = 0.5 * (p[2].x - p[0].x);
	c.y = 0.5 * (p[2].y - p[0].y);
	return make_seg(a, b, c, p[1]);
}

static struct spline_seg bezier_seg(const struct vec2 *p)
{
	struct vec2 a, b, c;
	a.x = p[3].x - 3 * p[2].x + 3 * p[1].x - p[0].x;
	a.y = p[3].y - 3 * p[2].y + 3 * p[1].y - p[0].y;
	b.x = 3 * (p[2].x - 2 * p[1].x + p[0].x);
	b.y = 3 * (p[2].y - 2 * p[1].y + p[0].y);
	c.x = 3 * (p[1].x - p[0].x);
	c.y = 3 * (p[1].y - p[0].y);
	return make_seg(a, b, c, p[0]);
}

/* Points before a piece's start (control points) and after its end. */
static void spline_reach(enum sc_spline_kind kind, int *before, int *after)
{
	*before = kind == SPLINE_QUADRATIC || kind == SPLINE_CUBIC ? 1 : 0;
	*after = kind == SPLINE_CUBIC ? 2 : 1;
}

static struct spline_seg seg_at(enum sc_spline_kind kind, const struct vec2 *p)
{
	switch (kind) {
	case SPLINE_QUADRATIC: return quadratic_seg(p);
	case SPLINE_CUBIC: return cubic_seg(p);
	case SPLINE_BEZIER: return bezier_seg(p);
	case SPLINE_LINEAR: break;
	}
	return linear_seg(p[0], p[1]);
}

size_t spline_profile_segments(enum sc_spline_kind kind, const struct vec2 *p,
			       size_t npoints, struct spline_seg *segs)
{
	size_t n = 0;
	if (kind == SPLINE_BEZIER) {
		for (size_t i = 0; i + 3 < npoints; i += 4)
			segs[n++] = bezier_seg(p + i);
		return n;
	}
	int before, after;
	spline_reach(kind, &before, &after);
	for (size_t i = 0; i + (size_t)(before + after) < npoints; i++)
		segs[n++] = seg_at(kind, p + i);
	return n;
}

static cs_real outline_size(const struct vec2 *p, size_t n)
{
	cs_real m = 0;
	for (size_t i = 0; i < n; i++)
		m = fmax(m, fmax(fabs(p[i].x), fabs(p[i].y)));
	return m;
}

static bool near_point(struct vec2 a, struct vec2 b, cs_real tol)
{
	return fabs(a.x - b.x) <= tol && fabs(a.y - b.y) <= tol;
}

size_t spline_outline_segments(enum sc_spline_kind kind, const struct vec2 *p,
			       size_t npoints, struct spline_seg *segs)
{
	if (kind == SPLINE_BEZIER)
		return spline_profile_segments(kind, p, npoints, segs);
	int before, after;
	spline_reach(kind, &before, &after);
	cs_real tol = SAME_POINT * fmax(1.0, outline_size(p, npoints));
	size_t n = 0;
	size_t first = (size_t)before;
	for (size_t i = 0; i + (size_t)(before + after) < npoints; i++) {
		segs[n++] = seg_at(kind, p + i);
		/* the piece ends at P[i + before + 1]; a repeat of the
		 * first point closes the sub-outline, and the next one
		 * starts after it (and after its control points) */
		size_t end = i + (size_t)before + 1;
		if (near_point(p[end], p[first], tol)) {
			i = end + (size_t)(after - 1);
			first = i + 1 + (size_t)before;
			if (first >= npoints)
				break;
		}
	}
	return n;
}

struct vec2 spline_at(const struct spline_seg *g, cs_real s)
{
	return v2(((g->a.x * s + g->b.x) * s + g->c.x) * s + g->d.x,
		  ((g->a.y * s + g->b.y) * s + g->c.y) * s + g->d.y);
}

struct vec2 spline_tangent(const struct spline_seg *g, cs_real s)
{
	return v2((3 * g->a.x * s + 2 * g->b.x) * s + g->c.x,
		  (3 * g->a.y * s + 2 * g->b.y) * s + g->c.y);
}

static bool is_linear(const struct spline_seg *g)
{
	return g->a.x == 0 && g->a.y == 0 && g->b.x == 0 && g->b.y == 0;
}

/* Parity of the crossings of the ray from q towards +x with one curved
 * piece.  Points count as above the ray when y > q.y, as in the linear
 * rule, so that a crossing through a shared end point counts once. */
static bool curved_crossings(const struct spline_seg *g, struct vec2 q)
{
	cs_real c[4] = { g->d.y - q.y, g->c.y, g->b.y, g->a.y };
	cs_real roots[3], pts[5];
	int n = poly_roots(c, 3, 0, 1, roots), m = 0;
	pts[m++] = 0;
	for (int i = 0; i < n; i++)
		pts[m++] = roots[i];
	pts[m++] = 1;
	bool odd = false, prev = g->d.y > q.y;
	for (int i = 0; i + 1 < m; i++) {
		cs_real mid = 0.5 * (pts[i] + pts[i + 1]);
		bool above = spline_at(g, mid).y > q.y;
		if (above != prev && spline_at(g, pts[i]).x > q.x)
			odd = !odd;
		prev = above;
	}
	if ((spline_at(g, 1).y > q.y) != prev && spline_at(g, 1).x > q.x)
		odd = !odd;
	return odd;
}

bool spline_encloses(const struct spline_seg *segs, size_t n, struct vec2 q)
{
	bool in = false;
	for (size_t i = 0; i < n; i++) {
		const struct spline_seg *g = &segs[i];
		if (q.y < g->lo.y || q.y > g->hi.y || q.x > g->hi.x)
			continue;
		if (!is_linear(g)) {
			in ^= curved_crossings(g, q);
			continue;
		}
		cs_real y0 = g->d.y, y1 = g->d.y + g->c.y;
		if ((y0 > q.y) == (y1 > q.y))
			continue;
		cs_real x = g->d.x + g->c.x * ((q.y - y0) / (y1 - y0));
		if (q.x < x)
			in = !in;
	}
	return in;
}

/* Which way is out for each piece: +1 when the right-hand normal
 * (tangent rotated by -90 degrees) points out of the even-odd fill. */
void spline_orient(struct spline_seg *segs, size_t n)
{
	cs_real size = 0;
	for (size_t i = 0; i < n; i++)
		size = fmax(size, fmax(fmax(fabs(segs[i].lo.x), fabs(segs[i].hi.x)),
				       fmax(fabs(segs[i].lo.y), fabs(segs[i].hi.y))));
	cs_real step = 1e-7 * fmax(size, 1e-300);
	for (size_t i = 0; i < n; i++) {
		struct spline_seg *g = &segs[i];
		struct vec2 m = spline_at(g, 0.5), t = spline_tangent(g, 0.5);
		cs_real len = hypot(t.x, t.y);
		g->orient = 1;
		if (!(len > 0))
			continue;
		struct vec2 probe = v2(m.x + step * t.y / len, m.y - step * t.x / len);
		if (spline_encloses(segs, n, probe))
			g->orient = -1;
	}
}

void spline_bounds(const struct spline_seg *segs, size_t n, struct vec2 *lo,
		   struct vec2 *hi)
{
	*lo = (struct vec2){ HUGE_VAL, HUGE_VAL };
	*hi = (struct vec2){ -HUGE_VAL, -HUGE_VAL };
	for (size_t i = 0; i < n; i++) {
		lo->x = fmin(lo->x, segs[i].lo.x), lo->y = fmin(lo->y, segs[i].lo.y);
		hi->x = fmax(hi->x, segs[i].hi.x), hi->y = fmax(hi->y, segs[i].hi.y);
	}
}

const char *spline_keyword(enum sc_spline_kind kind)
{
	switch (kind) {
	case SPLINE_LINEAR:	return "linear_spline";
	case SPLINE_QUADRATIC:	return "quadratic_spline";
	case SPLINE_CUBIC:	return "cubic_spline";
	case SPLINE_BEZIER:	return "bezier_spline";
	}
	return "linear_spline";
}

void spline_write_points(struct sc_writer *w, const char *prefix,
			 const struct vec2 *p, size_t n, const char *sep)
{
	for (size_t i = 0; i < n; i++) {
		w->text(w, prefix);
		w->vec2(w, p[i]);
		w->text(w, i + 1 < n ? sep : "");
		w->end_line(w);
	}
}

struct aabb spline_profile_reach(const struct vec2 *p, size_t n)
{
	double r = 0, lo = HUGE_VAL, hi = -HUGE_VAL;
	for (size_t i = 0; i < n; i++) {
		r = fmax(r, fabs(p[i].x));
		lo = fmin(lo, p[i].y);
		hi = fmax(hi, p[i].y);
	}
	double m = 0.25 * (r + hi - lo);
	return (struct aabb){ v3(-r - m, lo - m, -r - m), v3(r + m, hi + m, r + m) };
}

bool spline_read_kind(struct sc_reader *r, enum sc_spline_kind *kind)
{
	static const enum sc_spline_kind kinds[] = {
		SPLINE_LINEAR, SPLINE_QUADRATIC, SPLINE_CUBIC, SPLINE_BEZIER,
	};
	for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
		if (r->word(r, spline_keyword(kinds[i]))) {
			*kind = kinds[i];
			return true;
		}
	return false;
}

void spline_check_count(struct sc_reader *r, const char *block, size_t at,
			enum sc_spline_kind kind, int n, const int min[3])
{
	static const char *const names[3] = { "linear", "quadratic", "cubic" };
	if (kind == SPLINE_BEZIER) {
		if (n % 4)
			r->error_at(r, at, "%s: a Bezier spline needs four "
				    "points per segment", block);
	} else if (n < min[kind]) {
		r->error_at(r, at, "%s: a %s spline needs at least %d points",
			    block, names[kind], min[kind]);
	}
}

struct vec2 *spline_read_points(struct sc_reader *r, int n)
{
	struct vec2 *p = r->alloc(r, sizeof *p * ((size_t)n + 1));
	for (int i = 0; i < n; i++)
		p[i] = r->uv(r, "2-D point expected");
	return p;
}
