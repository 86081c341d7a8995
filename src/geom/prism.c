/*
 * prism.c: POV-Ray's prism: an outline of <x, z> points (any spline kind,
 * spline.c) swept along y between heights h1 and h2, capped unless open.
 * linear_sweep keeps the outline's size; conic_sweep scales it by y, a taper
 * from the origin.  Analytic for every spline kind: the side of a piece is
 * where the ray's line meets the piece's curve, a polynomial in the curve
 * parameter of the piece's degree (Kajiya 1983, as POV-Ray does it), and
 * the caps use the outline's even-odd test.
 * Faces: 0 the cap at h1, 1 the cap at h2, 2 + k the side of piece k.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

struct prism_data {
	struct spline_seg *segs;
	size_t nsegs;
	cs_real h1, h2;
	bool conic, open;
	struct vec2 lo, hi;
};
_Static_assert(sizeof(struct prism_data) <= SHAPE_DATA_BYTES, "room");

static struct prism_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ------------------------------------------------------------ scene */

static bool close_uv(struct vec2 a, struct vec2 b)
{
	return fabs(a.x - b.x) < GEOM_SAME_POINT &&
	       fabs(a.y - b.y) < GEOM_SAME_POINT;
}

/* POV-Ray's closedness test for prism splines (Parse_Prism). */
static bool outline_closed(enum sc_spline_kind k, const struct vec2 *p,
			   int n, struct vec2 *first_out)
{
	if (k == SPLINE_BEZIER) {
		int start = 0;
		for (int i = 4; i < n; i += 4) {
			if (close_uv(p[i], p[i - 1]))
				continue;
			if (!close_uv(p[i - 1], p[start]))
				return false;
			start = i;
		}
		return close_uv(p[n - 1], p[start]);
	}
	int step = k == SPLINE_LINEAR ? 1 : k == SPLINE_QUADRATIC ? 2 : 3;
	int i = k == SPLINE_LINEAR ? 1 : 2;
	struct vec2 first = p[i - 1];
	bool closed = false;
	for (; i < n; i++) {
		closed = false;
		if (close_uv(first, p[i])) {
			i += step;
			if (i < n)
				first = p[i];
			closed = true;
		}
	}
	*first_out = first;
	return closed;
}

/* prism { [spline] [sweep] H1, H2, N, P1, ..., PN [open] } */
static void prism_read(struct sc_reader *r, struct sc_object *o)
{
	enum sc_spline_kind k = SPLINE_LINEAR;
	bool conic = false;
	for (;;) {
		if (r->word(r, "linear_sweep"))
			conic = false;
		else if (r->word(r, "conic_sweep"))
			conic = true;
		else if (!spline_read_kind(r, &k))
			break;
	}
	double h1 = r->real(r, "first height expected");
	double h2 = r->real(r, "second height expected after the first");
	size_t at = r->mark(r);
	int n = r->count(r, 1, "a positive number of points is needed");
	static const int min[3] = { 3, 5, 6 };
	spline_check_count(r, "prism", at, k, n, min);
	struct vec2 *p = spline_read_points(r, n), first;
	if (!outline_closed(k, p, n, &first)) {
		if (k != SPLINE_LINEAR)
			r->error_at(r, at, "prism: the spline is not closed");
		r->warn_block(r, "prism: not closed; closing it");
		p[n++] = first;
	}
	o->u.prism.spline = k;
	o->u.prism.conic_sweep = conic;
	o->u.prism.h1 = fmin(h1, h2);
	o->u.prism.h2 = fmax(h1, h2);
	o->u.prism.points = p;
	o->u.prism.npoints = (size_t)n;
}

static void prism_open(struct sc_object *o)
{
	o->u.prism.open = true;
}

/* The outline in x-z, height along y, bounded by its control points
 * (which hold the curve for Bezier pieces and nearly so for the others);
 * a conic sweep scales the outline by the height. */
static bool prism_extent(const struct sc_object *o, struct aabb *out)
{
	struct aabb b = aabb_empty();
	cs_real h[2] = { o->u.prism.h1, o->u.prism.h2 };
	for (size_t i = 0; i < o->u.prism.npoints; i++) {
		struct vec2 p = o->u.prism.points[i];
		for (int k = 0; k < 2; k++) {
			cs_real f = o->u.prism.conic_sweep ? h[k] : 1;
			b = aabb_add_point(b, v3(p.x * f, h[k], p.y * f));
		}
	}
	*out = b;
	return true;
}

/* A conservative box: the outline's largest coordinate all round (a
 * curve may bulge past its points), scaled by the largest height for a
 * conic sweep. */
static struct aabb prism_reach(const struct sc_object *o)
{
	double scale = o->u.prism.conic_sweep ?
		fmax(1, fmax(fabs(o->u.prism.h1), fabs(o->u.prism.h2))) : 1;
	double r = 0;
	for (size_t i = 0; i < o->u.prism.npoints; i++)
		r = fmax(r, fmax(fabs(o->u.prism.points[i].x),
				 fabs(o->u.prism.points[i].y)));
	r *= scale;
	double y0 = o->u.prism.h1, y1 = o->u.prism.h2;
	return (struct aabb){ v3(-r, fmin(y0, y1), -r), v3(r, fmax(y0, y1), r) };
}

static void prism_dump(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "%s %s heights ", spline_keyword(o->u.prism.spline),
		 o->u.prism.conic_sweep ? "conic_sweep" : "linear_sweep");
	w->num(w, o->u.prism.h1);
	w->text(w, " ");
	w->num(w, o->u.prism.h2);
	w->text(w, o->u.prism.open ? " open" : "");
	w->end_line(w);
	spline_write_points(w, "point ", o->u.prism.points, o->u.prism.npoints,
			    "");
}

static void prism_export(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "prism { %s %s ", spline_keyword(o->u.prism.spline),
		 o->u.prism.conic_sweep ? "conic_sweep" : "linear_sweep");
	w->num(w, o->u.prism.h1);
	w->text(w, ", ");
	w->num(w, o->u.prism.h2);
	sc_write(w, ", %zu,", o->u.prism.npoints);
	w->end_line(w);
	w->nest(w, 1);
	spline_write_points(w, "", o->u.prism.points, o->u.prism.npoints, ",");
	if (o->u.prism.open) {
		w->text(w, "open");
		w->end_line(w);
	}
}

/* ---------------------------------------------------------- geometry */

static bool prism_init(struct shape *s, const struct sc_object *o,
		       struct arena *arena)
{
	size_t n = o->u.prism.npoints;
	cs_real h1 = fmin(o->u.prism.h1, o->u.prism.h2);
	cs_real h2 = fmax(o->u.prism.h1, o->u.prism.h2);
	if (n < 2 || !(h2 > h1))
		return false;
	data(s)->segs = ARENA_ARRAY(arena, struct spline_seg, n);
	data(s)->nsegs = spline_outline_segments(o->u.prism.spline,
						 o->u.prism.points, n,
						 data(s)->segs);
	if (data(s)->nsegs == 0)
		return false;
	spline_orient(data(s)->segs, data(s)->nsegs);
	data(s)->h1 = h1;
	data(s)->h2 = h2;
	data(s)->conic = o->u.prism.conic_sweep;
	data(s)->open = o->u.prism.open;
	spline_bounds(data(s)->segs, data(s)->nsegs, &data(s)->lo, &data(s)->hi);
	return true;
}

struct prism_best {
	cs_real t, s;		/* s: the curve parameter of a side hit */
	int face;
	struct vec3 p;
};

static void offer(const struct geom_ray *r, struct prism_best *b, cs_real t,
		  cs_real s, int face, struct vec3 p)
{
	if (t > r->tmin && t < r->tmax && t < b->t) {
		b->t = t, b->s = s, b->face = face;
		b->p = p;
	}
}

/* Outline coordinates of a point at height y (conic: divided by y). */
static bool outline_point(const struct shape *s, struct vec3 p,
			  struct vec2 *q)
{
	if (!data(s)->conic) {
		*q = (struct vec2){ p.x, p.z };
		return true;
	}
	if (!(p.y > 0))
		return false;
	*q = (struct vec2){ p.x / p.y, p.z / p.y };
	return true;
}

static void cap_hits(const struct shape *s, const struct geom_ray *r,
		     struct prism_best *b)
{
	if (data(s)->open || r->dir.y == 0)
		return;
	cs_real h[2] = { data(s)->h1, data(s)->h2 };
	for (int i = 0; i < 2; i++) {
		cs_real t = (h[i] - r->org.y) / r->dir.y;
		struct vec3 p = v3(r->org.x + t * r->dir.x, h[i],
				   r->org.z + t * r->dir.z);
		struct vec2 q;
		if (outline_point(s, p, &q) &&
		    spline_encloses(data(s)->segs, data(s)->nsegs, q))
			offer(r, b, t, 0, i, p);
	}
}

/* Linear sweep: the ray's 2D line n.(C(s) - o) = 0, n across it. */
static void linear_side_hits(const struct shape *s, const struct geom_ray *r,
			     struct prism_best *b)
{
	struct vec3 o = r->org, d = r->dir;
	cs_real dd = d.x * d.x + d.z * d.z;
	if (!(dd > 0))
		return;
	for (size_t k = 0; k < data(s)->nsegs; k++) {
		const struct spline_seg *g = &data(s)->segs[k];
		cs_real c[4] = {
			d.z * (g->d.x - o.x) - d.x * (g->d.y - o.z),
			d.z * g->c.x - d.x * g->c.y,
			d.z * g->b.x - d.x * g->b.y,
			d.z * g->a.x - d.x * g->a.y,
		};
		cs_real roots[3];
		int n = poly_roots(c, 3, 0, 1, roots);
		for (int i = 0; i < n; i++) {
			struct vec2 q = spline_at(g, roots[i]);
			cs_real t = ((q.x - o.x) * d.x + (q.y - o.z) * d.z) / dd;
			cs_real y = o.y + t * d.y;
			if (y >= data(s)->h1 && y <= data(s)->h2)
				offer(r, b, t, roots[i], 2 + (int)k, v3(q.x, y, q.y));
		}
	}
}

/* Conic sweep: the piece's point (x, 1, z) must lie in the plane through
 * the apex and the ray, normal org x dir. */
static void conic_side_hits(const struct shape *s, const struct geom_ray *r,
			    struct prism_best *b)
{
	struct vec3 o = r->org, d = r->dir;
	struct vec3 m = v3_cross(o, d);
	for (size_t k = 0; k < data(s)->nsegs; k++) {
		const struct spline_seg *g = &data(s)->segs[k];
		cs_real c[4] = {
			m.x * g->d.x + m.y + m.z * g->d.y,
			m.x * g->c.x + m.z * g->c.y,
			m.x * g->b.x + m.z * g->b.y,
			m.x * g->a.x + m.z * g->a.y,
		};
		cs_real roots[3];
		int n = poly_roots(c, 3, 0, 1, roots);
		for (int i = 0; i < n; i++) {
			struct vec2 q = spline_at(g, roots[i]);
			/* o + t d = y (q.x, 1, q.y): from the better of x, z */
			cs_real ex = d.x - q.x * d.y, ez = d.z - q.y * d.y;
			cs_real t = fabs(ex) >= fabs(ez) ?
				(q.x * o.y - o.x) / ex : (q.y * o.y - o.z) / ez;
			cs_real y = o.y + t * d.y;
			if (!isfinite(t) || !(y > 0) || y < data(s)->h1 ||
			    y > data(s)->h2)
				continue;
			offer(r, b, t, roots[i], 2 + (int)k,
			      v3(y * q.x, y, y * q.y));
		}
	}
}

static struct vec3 side_normal(const struct shape *s, const struct spline_seg *g,
			       cs_real u)
{
	struct vec2 t = spline_tangent(g, u);
	struct vec3 n;
	if (data(s)->conic) {
		struct vec2 q = spline_at(g, u);
		n = v3(t.y, t.x * q.y - t.y * q.x, -t.x);
	} else {
		n = v3(t.y, 0, -t.x);
	}
	return v3_scale(n, g->orient);
}

static bool prism_intersect(const struct shape *s, const struct geom_ray *r,
			    struct geom_hit *h)
{
	struct prism_best b = { HUGE_VAL, 0, -1, v3(0, 0, 0) };
	cap_hits(s, r, &b);
	if (data(s)->conic)
		conic_side_hits(s, r, &b);
	else
		linear_side_hits(s, r, &b);
	if (b.face < 0)
		return false;
	h->t = b.t;
	h->p = b.p;
	h->face = (uint32_t)b.face;
	if (b.face < 2) {
		h->n = v3(0, b.face == 0 ? -1 : 1, 0);
		h->local = b.p;
		return true;
	}
	h->local = v3(b.s, b.p.y, 0);
	const struct spline_seg *g = &data(s)->segs[b.face - 2];
	h->n = side_normal(s, g, b.s);
	if (!(v3_dot(h->n, h->n) > 0))
		h->n = v3_neg(r->dir);
	return true;
}

/* The caps: x and z of the point (local); a side: the outline parameter
 * (local.x) times the piece's chord, and the height (local.y). */
static struct vec2 prism_chart(const struct shape *s, const struct geom_hit *h)
{
	if (h->face < 2)
		return (struct vec2){ h->local.x, h->local.z };
	const struct spline_seg *g = &data(s)->segs[h->face - 2];
	struct vec2 chord = spline_tangent(g, 0.5);
	return (struct vec2){ h->local.x * hypot(chord.x, chord.y), h->local.y };
}

static bool prism_inside(const struct shape *s, struct vec3 p)
{
	if (!(p.y > data(s)->h1 && p.y < data(s)->h2))
		return false;
	struct vec2 q;
	return outline_point(s, p, &q) &&
	       spline_encloses(data(s)->segs, data(s)->nsegs, q);
}

static struct aabb prism_bounds(const struct shape *s)
{
	cs_real h1 = data(s)->h1, h2 = data(s)->h2;
	struct vec2 lo = data(s)->lo, hi = data(s)->hi;
	if (!data(s)->conic)
		return (struct aabb){ v3(lo.x, h1, lo.y), v3(hi.x, h2, hi.y) };
	return (struct aabb){
		v3(fmin(lo.x * h1, lo.x * h2), h1, fmin(lo.y * h1, lo.y * h2)),
		v3(fmax(hi.x * h1, hi.x * h2), h2, fmax(hi.y * h1, hi.y * h2)),
	};
}

static const struct shape_ops prism_shape = {
	.init = prism_init,
	.intersect = prism_intersect,
	.chart = prism_chart,
	.inside = prism_inside,
	.bounds = prism_bounds,
};

const struct sc_kind prism_kind = {
	.name = "prism",
	.kind = OBJ_PRISM,
	.read = prism_read,
	.open = prism_open,
	.sturm = true,
	.extent = prism_extent,
	.reach = prism_reach,
	.dump = prism_dump,
	.export_pov = prism_export,
	.shape = &prism_shape,
};
