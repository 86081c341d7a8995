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

struct polygon_data {
	struct vec3 origin, e1, e2, normal;	/* plane frame */
	struct vec2 *pts;	/* edges pts[2k] -> pts[2k+1] */
	size_t nedges;
	struct vec2 lo, hi;
};
_Static_assert(sizeof(struct polygon_data) <= SHAPE_DATA_BYTES, "room");

static struct polygon_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ------------------------------------------------------------ scene */

static bool close_points(struct vec3 a, struct vec3 b)
{
	return fabs(a.x - b.x) < GEOM_SAME_POINT &&
	       fabs(a.y - b.y) < GEOM_SAME_POINT &&
	       fabs(a.z - b.z) < GEOM_SAME_POINT;
}

/* polygon { N, P1, ..., PN }: sub-polygons close by repeating their first
 * point; an open last one is closed, as POV-Ray does (with a warning). */
static void polygon_read(struct sc_reader *r, struct sc_object *o)
{
	int n = r->count(r, 3, "at least three points are needed");
	struct vec3 *pts = r->alloc(r, sizeof *pts * ((size_t)n + 1));
	for (int i = 0; i < n; i++)
		pts[i] = r->vector(r, "point expected");
	bool closed = false;
	struct vec3 first = pts[0];
	for (int i = 1; i < n; i++) {
		closed = false;
		if (close_points(first, pts[i])) {
			pts[i] = first;
			if (++i < n)
				first = pts[i];
			closed = true;
		}
	}
	if (!closed) {
		r->warn_block(r, "polygon: not closed; closing it");
		pts[n++] = first;
	}
	o->u.polygon.points = pts;
	o->u.polygon.npoints = (size_t)n;
}

static bool polygon_extent(const struct sc_object *o, struct aabb *out)
{
	*out = geom_points_box(o->u.polygon.points, o->u.polygon.npoints);
	return true;
}

static void polygon_dump(struct sc_writer *w, const struct sc_object *o)
{
	for (size_t i = 0; i < o->u.polygon.npoints; i++) {
		w->text(w, "point ");
		w->vec3(w, o->u.polygon.points[i]);
		w->end_line(w);
	}
}

static void polygon_export(struct sc_writer *w, const struct sc_object *o)
{
	size_t n = o->u.polygon.npoints;
	sc_write(w, "polygon { %zu,", n);
	w->end_line(w);
	w->nest(w, 1);
	for (size_t i = 0; i < n; i++) {
		w->vec3(w, o->u.polygon.points[i]);
		w->text(w, i + 1 < n ? "," : "");
		w->end_line(w);
	}
}

/* ---------------------------------------------------------- geometry */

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
	struct vec3 q = v3_sub(p, data(s)->origin);
	return (struct vec2){ v3_dot(q, data(s)->e1),
			      v3_dot(q, data(s)->e2) };
}

static void add_edge(struct shape *s, struct vec3 a, struct vec3 b)
{
	if (same_point(a, b))
		return;
	struct vec2 *e = data(s)->pts + 2 * data(s)->nedges++;
	e[0] = to_plane(s, a);
	e[1] = to_plane(s, b);
}

static bool polygon_init(struct shape *s, const struct sc_object *o,
			 struct arena *arena)
{
	const struct vec3 *p = o->u.polygon.points;
	size_t n = o->u.polygon.npoints;
	if (n < 3)
		return false;
	struct vec3 normal = newell_normal(p, first_outline(p, n));
	if (!(v3_dot(normal, normal) > 0))
		return false;
	normal = v3_normalize(normal);
	data(s)->normal = normal;
	data(s)->origin = p[0];
	geom_basis(normal, &data(s)->e1, &data(s)->e2);
	data(s)->pts = ARENA_ARRAY(arena, struct vec2, 2 * (n + 1));
	size_t start = 0;
	for (size_t i = 1; i < n; i++) {
		add_edge(s, p[i - 1], p[i]);
		if (i > start && same_point(p[i], p[start]) && i + 1 < n) {
			start = i + 1;
			i++;
		}
	}
	add_edge(s, p[n - 1], p[start]);	/* close the last, if open */
	struct vec2 lo = { HUGE_VAL, HUGE_VAL }, hi = { -HUGE_VAL, -HUGE_VAL };
	for (size_t i = 0; i < 2 * data(s)->nedges; i++) {
		struct vec2 q = data(s)->pts[i];
		lo.x = fmin(lo.x, q.x), lo.y = fmin(lo.y, q.y);
		hi.x = fmax(hi.x, q.x), hi.y = fmax(hi.y, q.y);
	}
	data(s)->lo = lo;
	data(s)->hi = hi;
	return data(s)->nedges >= 3;
}

/* Even-odd crossing number of q against the edges. */
static bool polygon_covers(const struct shape *s, struct vec2 q)
{
	if (q.x < data(s)->lo.x || q.x > data(s)->hi.x ||
	    q.y < data(s)->lo.y || q.y > data(s)->hi.y)
		return false;
	bool in = false;
	const struct vec2 *e = data(s)->pts;
	for (size_t i = 0; i < data(s)->nedges; i++, e += 2) {
		struct vec2 a = e[0], b = e[1];
		if ((a.y > q.y) != (b.y > q.y) &&
		    q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y))
			in = !in;
	}
	return in;
}

static bool polygon_intersect(const struct shape *s, const struct geom_ray *r,
			      struct geom_hit *h)
{
	struct vec3 n = data(s)->normal;
	cs_real denom = v3_dot(r->dir, n);
	if (denom == 0)
		return false;
	cs_real t = v3_dot(v3_sub(data(s)->origin, r->org), n) / denom;
	if (!(t > r->tmin && t < r->tmax))
		return false;
	struct vec2 q = to_plane(s, v3_madd(r->org, r->dir, t));
	if (!polygon_covers(s, q))
		return false;
	h->t = t;
	h->p = v3_madd(v3_madd(data(s)->origin, data(s)->e1, q.x),
		       data(s)->e2, q.y);
	h->n = n;
	h->face = 0;
	h->local = v3(q.x, q.y, 0);
	return true;
}

/* The coordinates in the polygon's plane frame. */
static struct vec2 polygon_chart(const struct shape *s, const struct geom_hit *h)
{
	(void)s;
	return (struct vec2){ h->local.x, h->local.y };
}

static struct aabb polygon_bounds(const struct shape *s)
{
	struct aabb b = aabb_empty();
	struct vec2 lo = data(s)->lo, hi = data(s)->hi;
	for (int c = 0; c < 4; c++) {
		struct vec2 q = { c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y };
		b = aabb_add_point(b, v3_madd(v3_madd(data(s)->origin,
						      data(s)->e1, q.x),
					      data(s)->e2, q.y));
	}
	return b;
}

static const struct shape_ops polygon_shape = {
	.init = polygon_init,
	.intersect = polygon_intersect,
	.chart = polygon_chart,
	.bounds = polygon_bounds,
};

const struct sc_kind polygon_kind = {
	.name = "polygon",
	.kind = OBJ_POLYGON,
	.read = polygon_read,
	.extent = polygon_extent,
	.dump = polygon_dump,
	.export_pov = polygon_export,
	.shape = &polygon_shape,
};
