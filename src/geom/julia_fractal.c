/*
 * julia_fractal.c: POV-Ray's julia_fractal { <c> quaternion | hypercomplex
 * sqr | cube | reciprocal max_iteration N precision P slice <s>, d }: the
 * 3-D slice s . q = d of a 4-D Julia set, the points q whose orbit
 * q -> f(q) + c stays within the escape radius for N steps.  The solid is
 * the set; there is no function whose zero is the surface, only a test
 * that says in or out.
 *
 * A ray is solved as POV-Ray does: from where it enters the bounding
 * sphere it steps by the larger of 1/P and (quaternion algebra) POV-Ray's
 * distance estimate of the last orbit, until the test changes; the step
 * that changed it is bisected to full precision.  Like POV-Ray, a feature
 * thinner than a step can be stepped over.  The steps start at tmin (or
 * the sphere), as POV-Ray's do: starting at the sphere would give one
 * ray the same roots however it is asked, but a CSG walk or a shadow ray
 * through a glass fractal of many thin walls asks once per crossing, and
 * each asking would step through everything before it again.  The normal is
 * the gradient of |q_N|^2 over the three coordinates, by the chain rule
 * through the orbit, at the inside end of the bisected step.
 *
 * Hypercomplex numbers are commutative and split into two complex numbers
 * (the duplex form, x - w + i(y + z) and x + w + i(y - z)), each iterated
 * by the complex function; quaternions have sqr and cube only, as in
 * POV-Ray.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

/* POV-Ray's Fractal_Tolerance: added to the radius so that c = 0 bounds. */
#define JULIA_TOLERANCE 1e-7
/* How far past tmin the steps start (shape-space lengths, where the set
 * spans a few units): past the crossing a CSG walk asks again from. */
#define JULIA_NUDGE 1e-9
/* Bisection steps of a crossing, and where they stop: close to a
 * double's precision, far below any step. */
#define JULIA_BISECT 60
#define JULIA_BISECT_REL 1e-14
/* The most steps along one ray (a precision of 10^5 across the sphere). */
#define JULIA_MAX_STEPS 400000

struct julia_data {
	const struct sc_object *o;
	cs_real radius;		/* of the bounding sphere about the origin */
	cs_real exit2;		/* the squared escape radius */
	cs_real step;		/* the least step, 1 / precision */
};
_Static_assert(sizeof(struct julia_data) <= SHAPE_DATA_BYTES, "room");

static const struct julia_data *data(const struct shape *s)
{
	return shape_data(s);
}

#define JUL(o) (&(o)->u.julia)

static const char *const func_names[] = {
	[JULIA_SQR] = "sqr", [JULIA_CUBE] = "cube",
	[JULIA_RECIPROCAL] = "reciprocal",
};

/* ---------------------------------------------------------- language */

/* One of the block's words; false when the next item is none. */
static bool read_word(struct sc_reader *r, struct sc_object *o)
{
	if (r->word(r, "quaternion")) {
		JUL(o)->hypercomplex = false;
	} else if (r->word(r, "hypercomplex")) {
		JUL(o)->hypercomplex = true;
	} else if (r->word(r, "sqr")) {
		JUL(o)->func = JULIA_SQR;
	} else if (r->word(r, "cube")) {
		JUL(o)->func = JULIA_CUBE;
	} else if (r->word(r, "reciprocal")) {
		JUL(o)->func = JULIA_RECIPROCAL;
	} else if (r->word(r, "max_iteration")) {
		int n = (int)floor(r->real(r, "max_iteration: a number "
					   "expected"));
		JUL(o)->max_iteration = n < 1 ? 1 : n;
	} else if (r->word(r, "precision")) {
		cs_real p = r->real(r, "precision: a float expected");
		/* POV-Ray's floor: a step is at most one unit */
		JUL(o)->precision = p < 1 ? 1 : p;
	} else if (r->word(r, "slice")) {
		size_t at = r->mark(r);
		cs_real s[4];
		r->floats(r, s, 4, "slice: a 4-D vector expected");
		JUL(o)->slice_dist = r->real(r, "slice: the distance "
					     "expected");
		cs_real len = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2] +
				   s[3] * s[3]);
		if (!(len > 0))
			r->error_at(r, at, "julia_fractal: the slice vector "
				    "is zero");
		if (!(fabs(s[3] / len) > 1e-10))
			r->error_at(r, at, "julia_fractal: the slice's 4th "
				    "component is zero");
		for (int i = 0; i < 4; i++)
			JUL(o)->slice[i] = s[i] / len;
	} else {
		return false;
	}
	return true;
}

static void julia_read(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	r->floats(r, JUL(o)->c, 4, "the julia parameter <x, y, z, w> "
		  "expected");
	JUL(o)->slice[0] = JUL(o)->slice[1] = JUL(o)->slice[2] = 0;
	JUL(o)->slice[3] = 1;
	JUL(o)->slice_dist = 0;
	JUL(o)->max_iteration = 20;
	JUL(o)->precision = 20;
	JUL(o)->hypercomplex = false;
	JUL(o)->func = JULIA_SQR;
	while (read_word(r, o))
		;
	if (!JUL(o)->hypercomplex && JUL(o)->func == JULIA_RECIPROCAL)
		r->error_at(r, at, "julia_fractal: quaternion only supports "
			    "sqr and cube");
}

/* The bounding radius (POV-Ray's Compute_Fractal_BBox). */
static cs_real bound_radius(const struct sc_object *o)
{
	if (JUL(o)->hypercomplex)
		return 4;
	const cs_real *c = JUL(o)->c;
	cs_real r = 1 + sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] +
			     c[3] * c[3]) + JULIA_TOLERANCE;
	return r > 2 ? 2 : r;
}

static bool julia_extent(const struct sc_object *o, struct aabb *out)
{
	*out = aabb_around(v3(0, 0, 0), bound_radius(o));
	return true;
}

static void write_4d(struct sc_writer *w, const cs_real v[4])
{
	w->text(w, "<");
	for (int i = 0; i < 4; i++) {
		if (i)
			w->text(w, ", ");
		w->num(w, v[i]);
	}
	w->text(w, ">");
}

static void write_words(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "%s %s max_iteration %d precision ",
		 JUL(o)->hypercomplex ? "hypercomplex" : "quaternion",
		 func_names[JUL(o)->func], JUL(o)->max_iteration);
	w->num(w, JUL(o)->precision);
	w->end_line(w);
	w->text(w, "slice ");
	write_4d(w, JUL(o)->slice);
	w->text(w, ", ");
	w->num(w, JUL(o)->slice_dist);
	w->end_line(w);
}

static void julia_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "c ");
	write_4d(w, JUL(o)->c);
	w->end_line(w);
	write_words(w, o);
}

static void julia_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "julia_fractal {");
	w->end_line(w);
	w->nest(w, 1);
	write_4d(w, JUL(o)->c);
	w->end_line(w);
	write_words(w, o);
}

/* ---------------------------------------------------------- geometry */

static bool julia_init(struct shape *s, const struct sc_object *o,
		       struct arena *arena)
{
	(void)arena;
	struct julia_data *d = shape_data(s);
	d->o = o;
	d->radius = bound_radius(o);
	d->exit2 = JUL(o)->hypercomplex ? 16 :
		d->radius * d->radius + JULIA_TOLERANCE;
	d->step = 1 / JUL(o)->precision;
	return JUL(o)->max_iteration >= 1;
}

/* The 4-D point of the slice over p. */
static void lift(const struct sc_object *o, struct vec3 p, cs_real q[4])
{
	const cs_real *s = JUL(o)->slice;
	q[0] = p.x, q[1] = p.y, q[2] = p.z;
	q[3] = (JUL(o)->slice_dist - s[0] * p.x - s[1] * p.y -
		s[2] * p.z) / s[3];
}

static cs_real norm2(const cs_real q[4])
{
	return q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
}

/* The quaternion product a b into out (out may be neither). */
static void qmul(const cs_real a[4], const cs_real b[4], cs_real out[4])
{
	out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
	out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
	out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
	out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

/* q <- f(q) + c in the quaternions. */
static void quat_step(const struct sc_object *o, cs_real q[4])
{
	cs_real t[4], u[4];
	qmul(q, q, t);
	if (JUL(o)->func == JULIA_CUBE) {
		qmul(t, q, u);
		for (int i = 0; i < 4; i++)
			t[i] = u[i];
	}
	for (int i = 0; i < 4; i++)
		q[i] = t[i] + JUL(o)->c[i];
}

/* A complex number: half of a hypercomplex one in the duplex form
 * (written out, not complex.h: its CMPLX is missing under clang). */
struct cplx {
	cs_real re, im;
};

static struct cplx cx(cs_real re, cs_real im)
{
	return (struct cplx){ re, im };
}

static struct cplx cx_add(struct cplx a, struct cplx b)
{
	return cx(a.re + b.re, a.im + b.im);
}

static struct cplx cx_mul(struct cplx a, struct cplx b)
{
	return cx(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re);
}

/* 1 / a; an infinity for 0, which escapes */
static struct cplx cx_recip(struct cplx a)
{
	cs_real m = a.re * a.re + a.im * a.im;
	return cx(a.re / m, -a.im / m);
}

static cs_real cx_norm2(struct cplx a)
{
	return a.re * a.re + a.im * a.im;
}

static void to_duplex(const cs_real q[4], struct cplx *a, struct cplx *b)
{
	*a = cx(q[0] - q[3], q[1] + q[2]);
	*b = cx(q[0] + q[3], q[1] - q[2]);
}

static struct cplx hfunc(const struct sc_object *o, struct cplx z)
{
	switch (JUL(o)->func) {
	case JULIA_SQR: return cx_mul(z, z);
	case JULIA_CUBE: return cx_mul(cx_mul(z, z), z);
	case JULIA_RECIPROCAL: return cx_recip(z);
	}
	return z;
}

static struct cplx hderiv(const struct sc_object *o, struct cplx z)
{
	switch (JUL(o)->func) {
	case JULIA_SQR: return cx(2 * z.re, 2 * z.im);
	case JULIA_CUBE: {
		struct cplx z2 = cx_mul(z, z);
		return cx(3 * z2.re, 3 * z2.im);
	}
	case JULIA_RECIPROCAL: {
		struct cplx r = cx_recip(cx_mul(z, z));
		return cx(-r.re, -r.im);
	}
	}
	return cx(1, 0);
}

/* Half the duplex norm: the 4-D norm of the hypercomplex number. */
static cs_real duplex_norm2(struct cplx a, struct cplx b)
{
	return 0.5 * (cx_norm2(a) + cx_norm2(b));
}

/* Whether p is in the set; *dist (may be NULL): how far a step from p
 * may go, POV-Ray's distance estimate for quaternions outside, 0 else. */
static bool in_set(const struct julia_data *d, struct vec3 p, cs_real *dist)
{
	const struct sc_object *o = d->o;
	cs_real q[4];
	lift(o, p, q);
	if (dist)
		*dist = 0;
	if (JUL(o)->hypercomplex) {
		struct cplx a, b, ca, cb;
		to_duplex(q, &a, &b);
		to_duplex(JUL(o)->c, &ca, &cb);
		for (int i = 0; i < JUL(o)->max_iteration; i++) {
			cs_real n2 = duplex_norm2(a, b);
			if (!(n2 <= d->exit2))
				return false;
			a = cx_add(hfunc(o, a), ca);
			b = cx_add(hfunc(o, b), cb);
		}
		return true;
	}
	/* POV-Ray's D_Iteration: log|q|^2 |q| / (k^(i+1) prod |q_j|) */
	cs_real prod = 1, pw = 1;
	cs_real k = JUL(o)->func == JULIA_CUBE ? 3 : 2;
	for (int i = 0; i < JUL(o)->max_iteration; i++) {
		cs_real n2 = norm2(q);
		prod *= sqrt(n2);
		pw /= k;
		if (!(n2 <= d->exit2)) {
			if (dist && prod > 0)
				*dist = pw * sqrt(n2) / prod * log(n2);
			return false;
		}
		quat_step(o, q);
	}
	return true;
}

/* dq <- d(f(q)): q dq + dq q for sqr, dq q^2 + q dq q + q^2 dq for cube
 * (qq is q^2). */
static void quat_deriv(const struct sc_object *o, const cs_real q[4],
		       const cs_real qq[4], cs_real dq[4])
{
	cs_real a[4], b[4], c[4];
	if (JUL(o)->func == JULIA_CUBE) {
		cs_real t[4];
		qmul(dq, qq, a);
		qmul(q, dq, t);
		qmul(t, q, b);
		qmul(qq, dq, c);
	} else {
		qmul(q, dq, a);
		qmul(dq, q, b);
		c[0] = c[1] = c[2] = c[3] = 0;
	}
	for (int k = 0; k < 4; k++)
		dq[k] = a[k] + b[k] + c[k];
}

/* The gradient of |q_N|^2 / 2 over p: the orbit with its Jacobian. */
static struct vec3 gradient(const struct sc_object *o, struct vec3 p)
{
	const cs_real *s = JUL(o)->slice;
	cs_real q[4], jac[3][4];
	lift(o, p, q);
	for (int j = 0; j < 3; j++) {
		for (int i = 0; i < 3; i++)
			jac[j][i] = i == j;
		jac[j][3] = -s[j] / s[3];
	}
	int n = JUL(o)->max_iteration;
	cs_real g[3];
	if (JUL(o)->hypercomplex) {
		struct cplx a, b, ca, cb, da[3], db[3];
		to_duplex(q, &a, &b);
		to_duplex(JUL(o)->c, &ca, &cb);
		for (int j = 0; j < 3; j++)
			to_duplex(jac[j], &da[j], &db[j]);
		for (int i = 0; i < n; i++) {
			struct cplx fa = hderiv(o, a), fb = hderiv(o, b);
			for (int j = 0; j < 3; j++) {
				da[j] = cx_mul(da[j], fa);
				db[j] = cx_mul(db[j], fb);
			}
			a = cx_add(hfunc(o, a), ca);
			b = cx_add(hfunc(o, b), cb);
		}
		/* Re(conj(a) da) + Re(conj(b) db) */
		for (int j = 0; j < 3; j++)
			g[j] = a.re * da[j].re + a.im * da[j].im +
			       b.re * db[j].re + b.im * db[j].im;
	} else {
		for (int i = 0; i < n; i++) {
			cs_real qq[4];
			qmul(q, q, qq);
			for (int j = 0; j < 3; j++)
				quat_deriv(o, q, qq, jac[j]);
			quat_step(o, q);
		}
		for (int j = 0; j < 3; j++)
			g[j] = q[0] * jac[j][0] + q[1] * jac[j][1] +
			       q[2] * jac[j][2] + q[3] * jac[j][3];
	}
	struct vec3 nv = v3(g[0], g[1], g[2]);
	return isfinite(v3_dot(nv, nv)) ? nv : p;
}

/* The ray's span in the bounding sphere, in lengths along the unit
 * direction from the origin. */
static bool sphere_span(cs_real radius, struct vec3 org, struct vec3 u,
			cs_real *s0, cs_real *s1)
{
	cs_real b = v3_dot(org, u);
	cs_real c = v3_dot(org, org) - radius * radius;
	cs_real disc = b * b - c;
	if (!(disc > 0))
		return false;
	cs_real q = sqrt(disc);
	*s0 = -b - q, *s1 = -b + q;
	return true;
}

/* The crossing in (a, b), where a is in the set when in_a. */
static void bisect(const struct julia_data *d, struct vec3 org, struct vec3 u,
		   cs_real *a, cs_real *b, bool in_a)
{
	for (int i = 0; i < JULIA_BISECT; i++) {
		cs_real m = 0.5 * (*a + *b);
		if (!(m > *a && m < *b) ||
		    *b - *a < JULIA_BISECT_REL * fmax(1, fabs(*a)))
			break;
		if (in_set(d, v3_madd(org, u, m), NULL) == in_a)
			*a = m;
		else
			*b = m;
	}
}

static bool julia_intersect(const struct shape *s, const struct geom_ray *r,
			    struct geom_hit *h)
{
	const struct julia_data *d = data(s);
	cs_real speed = v3_length(r->dir);
	if (!(speed > 0))
		return false;
	struct vec3 u = v3_scale(r->dir, 1 / speed);
	cs_real s0, s1, dist, dn;
	if (!sphere_span(d->radius, r->org, u, &s0, &s1) ||
	    !(s1 > r->tmin * speed) || !(s0 < r->tmax * speed))
		return false;
	/* from tmin, a hair past it: a crossing found there before is behind */
	cs_real a = fmax(s0, r->tmin * speed + JULIA_NUDGE);
	bool cur = in_set(d, v3_madd(r->org, u, a), &dist);
	for (int k = 0; k < JULIA_MAX_STEPS && a < s1; k++) {
		if (a > r->tmax * speed)
			return false;
		cs_real b = a + fmax(dist, d->step);
		bool next = in_set(d, v3_madd(r->org, u, b), &dn);
		if (next != cur) {
			cs_real lo = a, hi = b;
			bisect(d, r->org, u, &lo, &hi, cur);
			cs_real t = 0.5 * (lo + hi) / speed;
			if (t > r->tmin && t < r->tmax) {
				h->t = t;
				h->p = v3_madd(r->org, r->dir, t);
				h->local = v3_madd(r->org, u, cur ? lo : hi);
				h->face = 0;
				h->uv = (struct vec2){ h->p.x, h->p.y };
				return true;
			}
		}
		a = b, cur = next, dist = dn;
	}
	return false;
}

static void julia_finish(const struct shape *s, struct geom_hit *h)
{
	h->n = gradient(data(s)->o, h->local);
}

static bool julia_inside(const struct shape *s, struct vec3 p)
{
	const struct julia_data *d = data(s);
	return v3_dot(p, p) <= d->radius * d->radius && in_set(d, p, NULL);
}

static struct aabb julia_bounds(const struct shape *s)
{
	return aabb_around(v3(0, 0, 0), data(s)->radius);
}

static const struct shape_ops julia_shape = {
	.init = julia_init,
	.intersect = julia_intersect,
	.finish = julia_finish,
	.inside = julia_inside,
	.bounds = julia_bounds,
};

static const struct sc_kind_word julia_words[] = {
	{ "quaternion", SC_WORD_FLAG, "julia_fractal" },
	{ "hypercomplex", SC_WORD_FLAG, "julia_fractal" },
	{ "sqr", SC_WORD_FLAG, "julia_fractal" },
	{ "cube", SC_WORD_FLAG, "julia_fractal" },
	{ "reciprocal", SC_WORD_FLAG, "julia_fractal" },
	{ "max_iteration", SC_WORD_VECTOR, "julia_fractal" },
	{ "precision", SC_WORD_VECTOR, "julia_fractal" },
	{ "slice", SC_WORD_VECTOR, "julia_fractal" },
};

const struct sc_kind julia_fractal_kind = {
	.name = "julia_fractal",
	.kind = OBJ_JULIA,
	.read = julia_read,
	.extent = julia_extent,
	.dump = julia_dump,
	.export_pov = julia_export,
	.shape = &julia_shape,
	.words = julia_words,
	.nwords = sizeof julia_words / sizeof julia_words[0],
};
