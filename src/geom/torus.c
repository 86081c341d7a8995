/*
 * torus.c: POV-Ray's torus { major, minor }: the tube of radius minor
 * around the circle of radius major in the x-z plane, about the y axis.
 * Analytic: the quartic (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2) along the
 * ray, made well conditioned first (origin moved to where the ray enters
 * the bounding ball, lengths divided by that ball's radius, so every
 * coefficient is of order one and the roots lie in [0, 2]) and then solved
 * by poly_roots, whose bracketed Newton steps polish each root to full
 * precision; grazing rays (near double roots) stay stable.
 *
 * Everything torus-specific is here: its block's parameters, its boxes,
 * its dump and POV-Ray export, its geometry (scene/kind.h).
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

struct torus_data {
	cs_real major, minor;
};
_Static_assert(sizeof(struct torus_data) <= SHAPE_DATA_BYTES, "room");

static struct torus_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

/* A negative radius inverts the torus, as POV-Ray does (with a warning). */
static cs_real read_radius(struct sc_reader *r, struct sc_object *o,
			   const char *missing)
{
	cs_real radius = r->real(r, missing);
	if (radius < 0) {
		r->warn_last(r, "torus: a negative radius inverts the object; "
			     "use 'inverse' instead");
		o->inverse = !o->inverse;
		radius = -radius;
	}
	return radius;
}

static void torus_read(struct sc_reader *r, struct sc_object *o)
{
	o->u.torus.major = read_radius(r, o, "major radius expected");
	o->u.torus.minor = read_radius(r, o, "minor radius expected after the "
				       "major radius");
}

static bool torus_extent(const struct sc_object *o, struct aabb *out)
{
	cs_real r = o->u.torus.major + o->u.torus.minor;
	*out = (struct aabb){ v3(-r, -o->u.torus.minor, -r),
			      v3(r, o->u.torus.minor, r) };
	return true;
}

static void torus_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "major ");
	w->num(w, o->u.torus.major);
	w->text(w, " minor ");
	w->num(w, o->u.torus.minor);
	w->end_line(w);
}

static void torus_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "torus { ");
	w->num(w, o->u.torus.major);
	w->text(w, ", ");
	w->num(w, o->u.torus.minor);
	w->end_line(w);
	w->nest(w, 1);
}

/* ---------------------------------------------------------- geometry */

static bool torus_init(struct shape *s, const struct sc_object *o,
		       struct arena *arena)
{
	(void)arena;
	data(s)->major = fabs(o->u.torus.major);
	data(s)->minor = fabs(o->u.torus.minor);
	return data(s)->minor > 0;
}

int geom_torus_roots(cs_real R, cs_real rr, struct vec3 org, struct vec3 dir,
		     cs_real *t)
{
	/* the bounding ball is a little larger than R + r, so that the
	 * outer equator's roots are not at the ends of the interval */
	cs_real S = (R + rr) * (1 + 0x1p-20);
	cs_real dlen = v3_length(dir);
	if (!(dlen > 0) || !(S > 0))
		return 0;
	struct vec3 u = v3_scale(dir, 1 / dlen);
	cs_real b = v3_dot(org, u);
	struct vec3 l = v3_madd(org, u, -b);
	cs_real discr = S * S - v3_dot(l, l);
	if (discr < 0)
		return 0;
	cs_real half = sqrt(discr), s_in = -b - half;
	struct vec3 P = v3_scale(v3_madd(org, u, s_in), 1 / S);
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

static bool torus_intersect(const struct shape *s, const struct geom_ray *r,
			    struct geom_hit *h)
{
	cs_real t[4];
	int n = geom_torus_roots(data(s)->major, data(s)->minor, r->org, r->dir,
				 t), i = 0;
	while (i < n && !(t[i] > r->tmin))
		i++;
	if (i == n || !(t[i] < r->tmax))
		return false;
	cs_real R = data(s)->major, rr = data(s)->minor;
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
static struct vec2 torus_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 p = h->local;
	cs_real R = data(s)->major, rr = data(s)->minor;
	cs_real q = sqrt(p.x * p.x + p.z * p.z);
	return (struct vec2){ atan2(p.z, p.x) * R, atan2(p.y, q - R) * rr };
}

/* POV-Ray's uv_mapping of a torus (Torus::UVCoord): u the angle about y
 * from +x towards +z in turns, v the angle about the tube's centre
 * circle in turns. */
static struct vec2 torus_uv(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 p = h->local;
	cs_real q = sqrt(p.x * p.x + p.z * p.z) - data(s)->major;
	cs_real u = 0.5 - geom_turns_about_y(p);
	cs_real v = atan2(-p.y, -q) / (2 * CS_PI);
	return (struct vec2){ u < 0 ? u + 1 : u, v < 0 ? v + 1 : v };
}

static bool torus_inside(const struct shape *s, struct vec3 p)
{
	cs_real q = sqrt(p.x * p.x + p.z * p.z) - data(s)->major;
	return q * q + p.y * p.y < data(s)->minor * data(s)->minor;
}

static struct aabb torus_bounds(const struct shape *s)
{
	cs_real S = data(s)->major + data(s)->minor, r = data(s)->minor;
	return (struct aabb){ v3(-S, -r, -S), v3(S, r, S) };
}

static const struct shape_ops torus_shape = {
	.init = torus_init,
	.intersect = torus_intersect,
	.chart = torus_chart,
	.uv = torus_uv,
	.inside = torus_inside,
	.bounds = torus_bounds,
};

const struct sc_kind torus_kind = {
	.name = "torus",
	.kind = OBJ_TORUS,
	.read = torus_read,
	.sturm = true,
	.extent = torus_extent,
	.dump = torus_dump,
	.export_pov = torus_export,
	.shape = &torus_shape,
};
