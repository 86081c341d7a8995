/*
 * isosurface.c: POV-Ray's isosurface { function { f } contained_by
 * { box | sphere } threshold accuracy max_gradient ... }: the surface
 * f(x, y, z) = threshold inside its container, the solid where f is below
 * the threshold.  Unless open, the container's own surface closes the
 * solid where it cuts it, as in POV-Ray.
 *
 * A ray is solved as POV-Ray does, by the Lipschitz bound max_gradient:
 * along a piece of the ray of length L, f cannot change by more than
 * max_gradient * L, so a piece whose ends are both farther than that from
 * the threshold holds no root and is dropped; the others are halved
 * until shorter than accuracy.  A sign change left then is bisected to
 * full precision.  The pieces come from the ray's span in the container
 * alone, not from tmin, so the roots of one ray are always the same and
 * asking again from one (CSG, all_intersections) finds the next.
 * cscene always finds every root: max_trace is read and has no effect.
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "geom/geom.h"
#include "scene/fn.h"

/* Bisection steps of a sign change found: to a double's precision. */
#define ISO_BISECT 52
/* Depth of the halving stack: 2^-48 of the span is below any accuracy. */
#define ISO_STACK 48
/* Faces: the function's surface, and the container's. */
enum { FACE_SURFACE, FACE_CONTAINER };

struct iso_data {
	const struct sc_object *o;	/* its parameters, in the scene */
};
_Static_assert(sizeof(struct iso_data) <= SHAPE_DATA_BYTES, "room");

static const struct iso_data *data(const struct shape *s)
{
	return shape_data(s);
}

#define ISO(o) (&(o)->u.iso)

/* ---------------------------------------------------------- language */

/* One of the block's words; false when the next item is none. */
static bool read_word(struct sc_reader *r, struct sc_object *o)
{
	if (r->enter(r, "contained_by")) {
		container_read(r, &ISO(o)->box);
		r->leave(r);
	} else if (r->word(r, "threshold")) {
		ISO(o)->threshold = r->real(r, "threshold: a float expected");
	} else if (r->word(r, "accuracy")) {
		size_t at = r->mark(r);
		ISO(o)->accuracy = r->real(r, "accuracy: a float expected");
		if (!(ISO(o)->accuracy > 0))
			r->error_at(r, at, "isosurface: the accuracy must be "
				    "positive");
	} else if (r->word(r, "max_gradient")) {
		size_t at = r->mark(r);
		ISO(o)->max_gradient = r->real(r, "max_gradient: a float "
					       "expected");
		if (!(ISO(o)->max_gradient > 0))
			r->error_at(r, at, "isosurface: max_gradient must be "
				    "positive");
	} else if (r->word(r, "evaluate")) {
		ISO(o)->evaluate = true;
		for (int i = 0; i < 3; i++)
			ISO(o)->eval[i] = r->real(r, "evaluate: three floats "
						  "expected");
	} else if (r->word(r, "max_trace")) {
		ISO(o)->max_trace = (int)r->real(r, "max_trace: a number "
						 "expected");
	} else if (r->word(r, "all_intersections")) {
		ISO(o)->all_intersections = true;
	} else if (r->word(r, "open")) {
		ISO(o)->open = true;
	} else {
		return false;
	}
	return true;
}

static void iso_read(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	const struct fn_program *f = r->function(r, "function { ... } "
						 "expected");
	if (f->nparams != 3 || fn_is_colour(f))
		r->error_at(r, at, "isosurface: a function of x, y and z "
			    "expected, this one takes %d", f->nparams);
	memset(ISO(o), 0, sizeof *ISO(o));
	ISO(o)->fn = f;
	ISO(o)->box.lo = v3(-1, -1, -1);
	ISO(o)->box.hi = v3(1, 1, 1);
	ISO(o)->accuracy = 0.001;
	ISO(o)->max_gradient = 1.1;
	ISO(o)->max_trace = 1;
	while (read_word(r, o))
		;
	if (ISO(o)->box.sphere && !(ISO(o)->box.radius > 0))
		r->error_at(r, at, "isosurface: the container's radius must "
			    "be positive");
}

static void iso_open(struct sc_object *o)
{
	ISO(o)->open = true;
}

static bool iso_extent(const struct sc_object *o, struct aabb *out)
{
	*out = container_box(&ISO(o)->box);
	return true;
}

static void write_numbers(struct sc_writer *w, const struct sc_object *o)
{
	sc_write(w, "threshold ");
	w->num(w, ISO(o)->threshold);
	sc_write(w, " accuracy ");
	w->num(w, ISO(o)->accuracy);
	sc_write(w, " max_gradient ");
	w->num(w, ISO(o)->max_gradient);
	w->end_line(w);
	if (ISO(o)->open) {
		w->text(w, "open");
		w->end_line(w);
	}
}

static void iso_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "function ");
	fn_write(w, ISO(o)->fn);
	w->end_line(w);
	container_write(w, &ISO(o)->box);
	write_numbers(w, o);
}

static void iso_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "isosurface {");
	w->end_line(w);
	w->nest(w, 1);
	w->text(w, "function { ");
	fn_write(w, ISO(o)->fn);
	w->text(w, " }");
	w->end_line(w);
	container_write(w, &ISO(o)->box);
	write_numbers(w, o);
	if (ISO(o)->all_intersections)
		w->text(w, "all_intersections");
	else
		sc_write(w, "max_trace %d", ISO(o)->max_trace);
	w->end_line(w);
}

/* ---------------------------------------------------------- geometry */

static bool iso_init(struct shape *s, const struct sc_object *o,
		     struct arena *arena)
{
	(void)arena;
	((struct iso_data *)shape_data(s))->o = o;
	return ISO(o)->fn != NULL;
}

/* f minus the threshold at p: negative inside. */
static cs_real value(const struct sc_object *o, struct vec3 p)
{
	double a[FN_MAX_PARAMS] = { p.x, p.y, p.z };
	return fn_eval(ISO(o)->fn, a) - ISO(o)->threshold;
}

/* The root in (a, b), where the value at a is fa and at b of the other
 * sign. */
static cs_real bisect(const struct sc_object *o, const struct geom_ray *r,
		      cs_real a, cs_real b, cs_real fa)
{
	for (int i = 0; i < ISO_BISECT; i++) {
		cs_real m = 0.5 * (a + b);
		if (!(m > a && m < b))
			break;
		cs_real fm = value(o, v3_madd(r->org, r->dir, m));
		if ((fm < 0) == (fa < 0))
			a = m, fa = fm;
		else
			b = m;
	}
	return 0.5 * (a + b);
}

/* A piece of the ray and f's values at its ends. */
struct piece {
	cs_real a, b, fa, fb;
};

/* The first root of f along the ray in (t0, t1) that lies after tmin,
 * by halving under the Lipschitz bound (see the head comment). */
static bool first_root(const struct sc_object *o, const struct geom_ray *r,
		       cs_real t0, cs_real t1, cs_real *root)
{
	cs_real speed = v3_length(r->dir);
	cs_real g = ISO(o)->max_gradient * speed;
	cs_real acc = ISO(o)->accuracy / speed;
	struct piece st[ISO_STACK + 1];
	int n = 0;
	st[n].a = t0, st[n].b = t1;
	st[n].fa = value(o, v3_madd(r->org, r->dir, t0));
	st[n].fb = value(o, v3_madd(r->org, r->dir, t1));
	n++;
	while (n > 0) {
		n--;
		cs_real a = st[n].a, b = st[n].b, fa = st[n].fa, fb = st[n].fb;
		if (b <= r->tmin || a >= r->tmax)
			continue;
		bool change = (fa < 0) != (fb < 0);
		/* no root: both ends farther from 0 than f can travel */
		if (!change && fabs(fa) + fabs(fb) > g * (b - a))
			continue;
		if (b - a > acc && n + 2 <= ISO_STACK) {
			cs_real m = 0.5 * (a + b);
			cs_real fm = value(o, v3_madd(r->org, r->dir, m));
			/* the far half first, so the near one is popped first */
			st[n++] = (struct piece){ m, b, fm, fb };
			st[n++] = (struct piece){ a, m, fa, fm };
			continue;
		}
		if (!change)
			continue;
		cs_real t = bisect(o, r, a, b, fa);
		if (t > r->tmin && t < r->tmax) {
			*root = t;
			return true;
		}
	}
	return false;
}

/* The gradient of f at p by central differences, a step of a tenth of
 * the accuracy. */
static struct vec3 gradient(const struct sc_object *o, struct vec3 p)
{
	cs_real h = 0.1 * ISO(o)->accuracy;
	return v3((value(o, v3(p.x + h, p.y, p.z)) -
		   value(o, v3(p.x - h, p.y, p.z))) / (2 * h),
		  (value(o, v3(p.x, p.y + h, p.z)) -
		   value(o, v3(p.x, p.y - h, p.z))) / (2 * h),
		  (value(o, v3(p.x, p.y, p.z + h)) -
		   value(o, v3(p.x, p.y, p.z - h))) / (2 * h));
}

static bool hit_at(const struct sc_object *o, const struct geom_ray *r,
		   cs_real t, uint32_t face, struct vec3 n, struct geom_hit *h)
{
	struct vec3 p = v3_madd(r->org, r->dir, t);
	if (face == FACE_SURFACE)
		n = gradient(o, p);
	if (!(v3_dot(n, n) > 0))
		n = v3_scale(r->dir, -1);
	h->t = t;
	h->p = p;
	h->n = n;
	h->face = face;
	h->local = p;
	return true;
}

/* The container's face at t is a surface when the solid reaches it. */
static bool container_face(const struct sc_object *o, const struct geom_ray *r,
			   cs_real t)
{
	if (ISO(o)->open || !(t > r->tmin && t < r->tmax))
		return false;
	return value(o, v3_madd(r->org, r->dir, t)) < 0;
}

static bool iso_intersect(const struct shape *s, const struct geom_ray *r,
			  struct geom_hit *h)
{
	const struct sc_object *o = data(s)->o;
	cs_real t0, t1, t;
	struct vec3 n0, n1;
	if (!container_span(&ISO(o)->box, r, &t0, &t1, &n0, &n1))
		return false;
	if (container_face(o, r, t0))
		return hit_at(o, r, t0, FACE_CONTAINER, n0, h);
	if (first_root(o, r, t0, t1, &t))
		return hit_at(o, r, t, FACE_SURFACE, n0, h);
	if (container_face(o, r, t1))
		return hit_at(o, r, t1, FACE_CONTAINER, n1, h);
	return false;
}

static struct vec2 iso_chart(const struct shape *s, const struct geom_hit *h)
{
	(void)s;
	return (struct vec2){ h->local.x, h->local.z };
}

static bool iso_inside(const struct shape *s, struct vec3 p)
{
	const struct sc_object *o = data(s)->o;
	return container_holds(&ISO(o)->box, p) && value(o, p) < 0;
}

static struct aabb iso_bounds(const struct shape *s)
{
	return container_box(&ISO(data(s)->o)->box);
}

static const struct shape_ops iso_shape = {
	.init = iso_init,
	.intersect = iso_intersect,
	.chart = iso_chart,
	.inside = iso_inside,
	.bounds = iso_bounds,
};

static const struct sc_kind_word iso_words[] = {
	{ "contained_by", SC_WORD_BLOCK, "contained_by" },
	{ "threshold", SC_WORD_VECTOR, "threshold" },
	{ "accuracy", SC_WORD_VECTOR, "accuracy" },
	{ "max_gradient", SC_WORD_VECTOR, "max_gradient" },
	{ "evaluate", SC_WORD_VECTOR, "evaluate" },
	{ "max_trace", SC_WORD_VECTOR, "max_trace" },
	{ "all_intersections", SC_WORD_FLAG, "all_intersections" },
	{ "function", SC_WORD_BLOCK, "function" },
};

const struct sc_kind isosurface_kind = {
	.name = "isosurface",
	.kind = OBJ_ISOSURFACE,
	.read = iso_read,
	.open = iso_open,
	.extent = iso_extent,
	.dump = iso_dump,
	.export_pov = iso_export,
	.shape = &iso_shape,
	.words = iso_words,
	.nwords = sizeof iso_words / sizeof iso_words[0],
};
