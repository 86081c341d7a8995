/*
 * superellipsoid.c: POV-Ray's superellipsoid { <e, n> }, the surface
 * (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1 inside the box -1..1: a
 * box for small e and n, a sphere for 1 and 1, an octahedron for 2 and 2.
 * Inside is where the left side is below 1, as in POV-Ray.
 *
 * The function has no polynomial form, so the ray is solved numerically,
 * as POV-Ray does: the part of the ray in the box is cut where it crosses
 * the planes x = 0, y = 0 and z = 0 (where |.| kinks the function), each
 * piece sampled SE_STEPS times for a sign change, and every change is
 * bisected to full precision.  The roots depend on the ray alone, not on
 * tmin, so that asking again from a root skips it.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

/* Samples per piece of the ray between plane crossings. */
#define SE_STEPS 48
/* Bisection steps; 60 halve any piece to below a double's precision. */
#define SE_BISECT 60
/* The most roots kept along one ray. */
#define SE_MAX_ROOTS 16

struct se_data {
	cs_real e, n;
};
_Static_assert(sizeof(struct se_data) <= SHAPE_DATA_BYTES, "room");

static struct se_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

static void se_read(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	struct vec2 en = r->uv(r, "<e, n> expected");
	if (!(en.x > 0) || !(en.y > 0))
		r->error_at(r, at, "superellipsoid: e and n must be positive");
	o->u.superellipsoid.e = en.x;
	o->u.superellipsoid.n = en.y;
}

static bool se_extent(const struct sc_object *o, struct aabb *out)
{
	(void)o;
	*out = (struct aabb){ v3(-1, -1, -1), v3(1, 1, 1) };
	return true;
}

static void se_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "e ");
	w->num(w, o->u.superellipsoid.e);
	w->text(w, " n ");
	w->num(w, o->u.superellipsoid.n);
	w->end_line(w);
}

static void se_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "superellipsoid { ");
	w->vec2(w, (struct vec2){ o->u.superellipsoid.e,
				  o->u.superellipsoid.n });
	w->end_line(w);
	w->nest(w, 1);
}

/* ---------------------------------------------------------- geometry */

static bool se_init(struct shape *s, const struct sc_object *o,
		    struct arena *arena)
{
	(void)arena;
	data(s)->e = o->u.superellipsoid.e;
	data(s)->n = o->u.superellipsoid.n;
	return data(s)->e > 0 && data(s)->n > 0;
}

static cs_real se_value(const struct se_data *d, struct vec3 p)
{
	cs_real a = 2 / d->e, b = 2 / d->n;
	cs_real g = pow(fabs(p.x), a) + pow(fabs(p.y), a);
	return pow(g, d->e / d->n) + pow(fabs(p.z), b) - 1;
}

static struct vec3 se_gradient(const struct se_data *d, struct vec3 p)
{
	cs_real a = 2 / d->e, b = 2 / d->n;
	cs_real ax = fabs(p.x), ay = fabs(p.y), az = fabs(p.z);
	cs_real g = pow(ax, a) + pow(ay, a);
	struct vec3 n = v3(0, 0, 0);
	if (g > 0) {
		cs_real k = (2 / d->n) * pow(g, d->e / d->n - 1);
		if (ax > 0)
			n.x = copysign(k * pow(ax, a - 1), p.x);
		if (ay > 0)
			n.y = copysign(k * pow(ay, a - 1), p.y);
	}
	if (az > 0)
		n.z = copysign(b * pow(az, b - 1), p.z);
	return n;
}

/* The ray's interval [*t0, *t1] inside the box -1..1 (a hair larger). */
static bool box_span(const struct geom_ray *r, cs_real *t0, cs_real *t1)
{
	const cs_real lim = 1 + 1e-9;
	cs_real lo = -HUGE_VAL, hi = HUGE_VAL;
	const cs_real o[3] = { r->org.x, r->org.y, r->org.z };
	const cs_real d[3] = { r->dir.x, r->dir.y, r->dir.z };
	for (int i = 0; i < 3; i++) {
		if (d[i] == 0) {
			if (fabs(o[i]) > lim)
				return false;
			continue;
		}
		cs_real a = (-lim - o[i]) / d[i], b = (lim - o[i]) / d[i];
		lo = fmax(lo, fmin(a, b));
		hi = fmin(hi, fmax(a, b));
	}
	*t0 = lo, *t1 = hi;
	return lo < hi;
}

/* The root in (a, b), where the value at a is fa and changes sign. */
static cs_real bisect(const struct se_data *d, const struct geom_ray *r,
		      cs_real a, cs_real b, cs_real fa)
{
	for (int i = 0; i < SE_BISECT; i++) {
		cs_real m = 0.5 * (a + b);
		cs_real fm = se_value(d, v3_madd(r->org, r->dir, m));
		if ((fm > 0) == (fa > 0))
			a = m, fa = fm;
		else
			b = m;
	}
	return 0.5 * (a + b);
}

static int sort_insert(cs_real *t, int n, cs_real x)
{
	int i = n;
	while (i > 0 && t[i - 1] > x) {
		t[i] = t[i - 1];
		i--;
	}
	t[i] = x;
	return n + 1;
}

/* Every root along the ray, ascending. */
static int se_roots(const struct se_data *d, const struct geom_ray *r,
		    cs_real *roots)
{
	cs_real t0, t1;
	if (!box_span(r, &t0, &t1))
		return 0;
	/* cuts where the ray crosses the coordinate planes */
	cs_real cut[5];
	int ncut = 0;
	cut[ncut++] = t0;
	const cs_real o[3] = { r->org.x, r->org.y, r->org.z };
	const cs_real dd[3] = { r->dir.x, r->dir.y, r->dir.z };
	for (int i = 0; i < 3; i++) {
		if (dd[i] == 0)
			continue;
		cs_real t = -o[i] / dd[i];
		if (t > t0 && t < t1)
			ncut = sort_insert(cut, ncut, t);
	}
	cut[ncut++] = t1;
	int n = 0;
	for (int c = 0; c + 1 < ncut; c++) {
		cs_real a = cut[c], step = (cut[c + 1] - a) / SE_STEPS;
		cs_real fa = se_value(d, v3_madd(r->org, r->dir, a));
		for (int k = 1; k <= SE_STEPS && n < SE_MAX_ROOTS; k++) {
			cs_real b = k == SE_STEPS ? cut[c + 1] : a + step;
			cs_real fb = se_value(d, v3_madd(r->org, r->dir, b));
			if (fa == 0 && (n == 0 || roots[n - 1] != a))
				roots[n++] = a;
			else if (fa != 0 && fb != 0 && (fa > 0) != (fb > 0))
				roots[n++] = bisect(d, r, a, b, fa);
			a = b, fa = fb;
		}
	}
	return n;
}

static bool se_intersect(const struct shape *s, const struct geom_ray *r,
			 struct geom_hit *h)
{
	const struct se_data *d = data(s);
	cs_real t[SE_MAX_ROOTS];
	int n = se_roots(d, r, t);
	for (int i = 0; i < n; i++) {
		if (!(t[i] > r->tmin) || !(t[i] < r->tmax))
			continue;
		struct vec3 p = v3_madd(r->org, r->dir, t[i]);
		struct vec3 g = se_gradient(d, p);
		if (!(v3_dot(g, g) > 0))
			g = p;	/* the centre: never on the surface */
		h->t = t[i];
		h->p = p;
		h->n = g;
		h->face = 0;
		h->local = p;
		return true;
	}
	return false;
}

static struct vec2 se_chart(const struct shape *s, const struct geom_hit *h)
{
	(void)s;
	return (struct vec2){ h->local.x, h->local.z };
}

static bool se_inside(const struct shape *s, struct vec3 p)
{
	if (fabs(p.x) > 1 || fabs(p.y) > 1 || fabs(p.z) > 1)
		return false;
	return se_value(data(s), p) < 0;
}

static struct aabb se_bounds(const struct shape *s)
{
	(void)s;
	return (struct aabb){ v3(-1, -1, -1), v3(1, 1, 1) };
}

static const struct shape_ops se_shape = {
	.init = se_init,
	.intersect = se_intersect,
	.chart = se_chart,
	.inside = se_inside,
	.bounds = se_bounds,
};

const struct sc_kind superellipsoid_kind = {
	.name = "superellipsoid",
	.kind = OBJ_SUPERELLIPSOID,
	.read = se_read,
	.extent = se_extent,
	.dump = se_dump,
	.export_pov = se_export,
	.shape = &se_shape,
};
