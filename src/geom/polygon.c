/*
 * polygon.c: POV-Ray's polygon { n, points }: coplanar points forming one
 * or more sub-polygons, each closed by repeating its first point (an
 * unclosed last one is closed as POV-Ray does), filled even-odd so that
 * inner sub-polygons cut holes.  The points go to 2D coordinates in their
 * plane once; a hit is a plane hit plus a crossing-number test.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

static bool same_point(struct vec3 a, struct vec3 b)
{
	return a.x == b.x && a.y == b.y && a.z == b.z;
}

/* Newell's normal of points p[0..n): robust for concave outlines. */
static struct vec3 newell_normal(const struct vec3 *p, size_t n)
{
	struct vec3 s = v3(0, 0, 0);
	for (size_t i = 0; i < n; i++) {
		struct vec3 a = p[i], b = p[(i + 1) % n];
		s.x += (a.y - b.y) * (a.z + b.z);
		s.y += (a.z - b.z) * (a.x + b.x);
		s.z += (a.x - b.x) * (a.y + b.y);
	}
	return s;
}

/* Length of the first sub-polygon (up to its repeated first point). */
static size_t first_outline(const struct vec3 *p, size_t n)
{
	for (size_t i = 1; i < n; i++)
		if (same_point(p[i], p[0]))
			return i;
	return n;
}

static struct vec2 to_plane(const struct shape *s, struct vec3 p)
{
	struct vec3 q = v3_sub(p, s->u.polygon.origin);
	return (struct vec2){ v3_dot(q, s->u.polygon.e1),
			      v3_dot(q, s->u.polygon.e2) };
}

static void add_edge(struct shape *s, struct vec3 a, struct vec3 b)
{
	if (same_point(a, b))
		return;
	struct vec2 *e = s->u.polygon.pts + 2 * s->u.polygon.nedges++;
	e[0] = to_plane(s, a);
	e[1] = to_plane(s, b);
}

bool polygon_init(struct shape *s, const struct sc_object *o,
		  struct arena *arena)
{
	shape_init_common(s, SHAPE_POLYGON, o);
	const struct vec3 *p = o->u.polygon.points;
	size_t n = o->u.polygon.npoints;
	if (n < 3)
		return false;
	struct vec3 normal = newell_normal(p, first_outline(p, n));
	if (!(v3_dot(normal, normal) > 0))
		return false;
	normal = v3_normalize(normal);
	s->u.polygon.normal = normal;
	s->u.polygon.origin = p[0];
	geom_basis(normal, &s->u.polygon.e1, &s->u.polygon.e2);
	s->u.polygon.pts = ARENA_ARRAY(arena, struct vec2, 2 * (n + 1));
	size_t start = 0;
	for (size_t i = 1; i < n; i++) {
		add_edge(s, p[i - 1], p[i]);
		if (i > start && same_point(p[i], p[start]) && i + 1 < n) {
			start = i + 1;
			i++;
		}
	}
	add_edge(s, p[n - 1], p[start]);	/* close the last, if open */
	struct vec2 lo = { INFINITY, INFINITY }, hi = { -INFINITY, -INFINITY };
	for (size_t i = 0; i < 2 * s->u.polygon.nedges; i++) {
		struct vec2 q = s->u.polygon.pts[i];
		lo.x = fmin(lo.x, q.x), lo.y = fmin(lo.y, q.y);
		hi.x = fmax(hi.x, q.x), hi.y = fmax(hi.y, q.y);
	}
	s->u.polygon.lo = lo;
	s->u.polygon.hi = hi;
	return s->u.polygon.nedges >= 3;
}

/* Even-odd crossing number of q against the edges. */
static bool polygon_covers(const struct shape *s, struct vec2 q)
{
	if (q.x < s->u.polygon.lo.x || q.x > s->u.polygon.hi.x ||
	    q.y < s->u.polygon.lo.y || q.y > s->u.polygon.hi.y)
		return false;
	bool in = false;
	const struct vec2 *e = s->u.polygon.pts;
	for (size_t i = 0; i < s->u.polygon.nedges; i++, e += 2) {
		struct vec2 a = e[0], b = e[1];
		if ((a.y > q.y) != (b.y > q.y) &&
		    q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y))
			in = !in;
	}
	return in;
}

bool polygon_intersect(const struct shape *s, const struct geom_ray *r,
		       struct geom_hit *h)
{
	struct vec3 n = s->u.polygon.normal;
	cs_real denom = v3_dot(r->dir, n);
	if (denom == 0)
		return false;
	cs_real t = v3_dot(v3_sub(s->u.polygon.origin, r->org), n) / denom;
	if (!(t > r->tmin && t < r->tmax))
		return false;
	struct vec2 q = to_plane(s, v3_madd(r->org, r->dir, t));
	if (!polygon_covers(s, q))
		return false;
	h->t = t;
	h->p = v3_madd(v3_madd(s->u.polygon.origin, s->u.polygon.e1, q.x),
		       s->u.polygon.e2, q.y);
	h->n = n;
	h->face = 0;
	h->local = v3(q.x, q.y, 0);
	return true;
}

/* The coordinates in the polygon's plane frame. */
struct vec2 polygon_chart(const struct shape *s, const struct geom_hit *h)
{
	(void)s;
	return (struct vec2){ h->local.x, h->local.y };
}

struct aabb polygon_bounds(const struct shape *s)
{
	struct aabb b = aabb_empty();
	struct vec2 lo = s->u.polygon.lo, hi = s->u.polygon.hi;
	for (int c = 0; c < 4; c++) {
		struct vec2 q = { c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y };
		b = aabb_add_point(b, v3_madd(v3_madd(s->u.polygon.origin,
						      s->u.polygon.e1, q.x),
					      s->u.polygon.e2, q.y));
	}
	return b;
}
