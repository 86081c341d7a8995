/*
 * blob.c: POV-Ray's blob, the surface where the sum of its components'
 * fields equals the threshold; a component of strength S and radius R
 * adds S (1 - r^2 / R^2)^2 where r < R, r the distance in its own space
 * from its centre (sphere) or from its axis (cylinder, whose ends are
 * hemispheres, as POV-Ray's are: POV-Ray 3.7 blob.cpp).  Inside is where
 * the sum exceeds the threshold.  lang/ev_blob.c reads the block.
 *
 * A component is one to three elements (a sphere; a cylinder's body and
 * its two caps), each a quadratic q(t) = r^2 / R^2 along a ray over an
 * interval of t.  Between consecutive ends of those intervals the field
 * is one quartic in t, the sum of S (1 - q)^2 over the elements there, so
 * the ray is solved exactly, piece by piece in order, with poly.c's
 * bracketing solver, each piece in a variable that starts at the piece.
 * The pieces and their roots depend on the ray alone, never on tmin, so
 * asking again from a root skips it; a root repeated at the shared end of
 * two pieces is kept once.  Textures are the components': a hit takes
 * the texture of the component that adds most there (POV-Ray blends
 * them by their shares).
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "geom/geom.h"

/* Intervals held on the stack per ray; more are allocated. */
#define BLOB_STACK 128
/* Roots of two pieces closer than this (relative) are one root. */
#define BLOB_SAME_ROOT 1e-10

enum elem_kind { ELEM_SPHERE, ELEM_BODY, ELEM_CAP_A, ELEM_CAP_B };

struct blob_elem {
	enum elem_kind kind;
	int comp;		/* its component */
	struct vec3 c;		/* centre; the body's end a */
	struct vec3 u;		/* body and caps: unit axis */
	cs_real len;		/* body and caps: the axis's length */
	cs_real inv_r2, strength;
	bool has_xf;
	struct xform xf;	/* component space -> blob space */
};

struct blob_data {
	const struct blob_elem *e;
	size_t ne;
	const struct sc_blob_component *comp;
	size_t ncomp;
	struct sc_texture *const *textures;
	cs_real threshold;
	struct aabb box;
};
_Static_assert(sizeof(struct blob_data) <= SHAPE_DATA_BYTES, "room");

static struct blob_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

static struct aabb component_box(const struct sc_blob_component *k)
{
	struct aabb b = aabb_union(aabb_around(k->a, k->radius),
				   aabb_around(k->b, k->radius));
	return xf_aabb(&k->xf.fwd, b);
}

/* The union of the components that may raise the field to the threshold
 * (those of positive strength; all of them below a threshold of 0). */
static struct aabb blob_box(const struct sc_blob_component *c, size_t n,
			    cs_real threshold)
{
	struct aabb b = aabb_empty();
	for (size_t i = 0; i < n; i++)
		if (c[i].strength > 0 || threshold <= 0)
			b = aabb_union(b, component_box(&c[i]));
	return b;
}

static bool blob_extent(const struct sc_object *o, struct aabb *out)
{
	*out = blob_box(o->u.blob.c, o->u.blob.n, o->u.blob.threshold);
	return out->lo.x <= out->hi.x;
}

static void write_component(struct sc_writer *w, const struct sc_object *o,
			    const struct sc_blob_component *k, bool export)
{
	w->text(w, k->cylinder ? "cylinder { " : "sphere { ");
	w->vec3(w, k->a);
	w->text(w, ", ");
	if (k->cylinder) {
		w->vec3(w, k->b);
		w->text(w, ", ");
	}
	w->num(w, k->radius);
	w->text(w, ", strength ");
	w->num(w, k->strength);
	w->end_line(w);
	w->nest(w, 1);
	if (!xf_is_identity(&k->xf)) {
		const struct mat34 *m = &k->xf.fwd;
		sc_write(w, "matrix <%.17g, %.17g, %.17g, %.17g, %.17g, %.17g,",
			 m->m[0][0], m->m[1][0], m->m[2][0], m->m[0][1],
			 m->m[1][1], m->m[2][1]);
		w->end_line(w);
		sc_write(w, "\t%.17g, %.17g, %.17g, %.17g, %.17g, %.17g>",
			 m->m[0][2], m->m[1][2], m->m[2][2], m->m[0][3],
			 m->m[1][3], m->m[2][3]);
		w->end_line(w);
	}
	if (k->texture >= 0 && export)
		w->texture(w, o->u.blob.textures[k->texture], &o->xf);
	else if (k->texture >= 0)
		sc_write(w, "texture %d", k->texture);
	if (k->texture >= 0 && !export)
		w->end_line(w);
	w->nest(w, -1);
	w->text(w, "}");
	w->end_line(w);
}

static void blob_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "threshold ");
	w->num(w, o->u.blob.threshold);
	w->end_line(w);
	for (size_t i = 0; i < o->u.blob.n; i++)
		write_component(w, o, &o->u.blob.c[i], false);
}

static void blob_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "blob {");
	w->end_line(w);
	w->nest(w, 1);
	w->text(w, "threshold ");
	w->num(w, o->u.blob.threshold);
	w->end_line(w);
	for (size_t i = 0; i < o->u.blob.n; i++)
		write_component(w, o, &o->u.blob.c[i], true);
}

static size_t blob_face_textures(const struct sc_object *o,
				 struct sc_texture *const **out)
{
	*out = o->u.blob.textures;
	return o->u.blob.ntextures;
}

static void blob_set_face_textures(struct sc_object *o, struct sc_texture **t)
{
	o->u.blob.textures = t;
}

/* ---------------------------------------------------------- geometry */

static void add_elem(struct blob_elem *e, size_t *n, enum elem_kind kind,
		     int comp, const struct sc_blob_component *k)
{
	struct blob_elem *x = &e[(*n)++];
	memset(x, 0, sizeof *x);
	x->kind = kind;
	x->comp = comp;
	x->inv_r2 = 1 / (k->radius * k->radius);
	x->strength = k->strength;
	x->has_xf = !xf_is_identity(&k->xf);
	x->xf = k->xf;
	x->c = kind == ELEM_CAP_B ? k->b : k->a;
	if (k->cylinder) {
		struct vec3 axis = v3_sub(k->b, k->a);
		x->len = v3_length(axis);
		x->u = v3_scale(axis, 1 / x->len);
	}
}

static bool blob_init(struct shape *s, const struct sc_object *o,
		      struct arena *arena)
{
	struct blob_data *d = data(s);
	size_t n = o->u.blob.n;
	struct blob_elem *e = ARENA_ARRAY(arena, struct blob_elem, 3 * n + 1);
	size_t ne = 0;
	for (size_t i = 0; i < n; i++) {
		const struct sc_blob_component *k = &o->u.blob.c[i];
		if (!(k->radius > 0) || k->strength == 0)
			continue;
		if (!k->cylinder) {
			add_elem(e, &ne, ELEM_SPHERE, (int)i, k);
			continue;
		}
		add_elem(e, &ne, ELEM_BODY, (int)i, k);
		add_elem(e, &ne, ELEM_CAP_A, (int)i, k);
		add_elem(e, &ne, ELEM_CAP_B, (int)i, k);
	}
	d->e = e;
	d->ne = ne;
	d->comp = o->u.blob.c;
	d->ncomp = n;
	d->textures = o->u.blob.textures;
	d->threshold = o->u.blob.threshold;
	d->box = blob_box(o->u.blob.c, n, d->threshold);
	return ne > 0 && d->box.lo.x <= d->box.hi.x;
}

/* The ray in the element's space. */
static void elem_ray(const struct blob_elem *e, struct vec3 org,
		     struct vec3 dir, struct vec3 *o, struct vec3 *d)
{
	*o = e->has_xf ? xf_point(&e->xf.inv, org) : org;
	*d = e->has_xf ? xf_dir(&e->xf.inv, dir) : dir;
}

/* q = r^2 / R^2 at o + tau d as alpha tau^2 + beta tau + gamma. */
static void elem_quadratic(const struct blob_elem *e, struct vec3 o,
			   struct vec3 d, cs_real q[3])
{
	struct vec3 w = v3_sub(o, e->c), dd = d;
	if (e->kind == ELEM_BODY) {
		w = v3_madd(w, e->u, -v3_dot(w, e->u));
		dd = v3_madd(d, e->u, -v3_dot(d, e->u));
	}
	q[2] = v3_dot(dd, dd) * e->inv_r2;
	q[1] = 2 * v3_dot(w, dd) * e->inv_r2;
	q[0] = v3_dot(w, w) * e->inv_r2;
}

/* Where along the axis the element holds: s = (p - a).u in [lo, hi]. */
static void elem_region(const struct blob_elem *e, cs_real *lo, cs_real *hi)
{
	*lo = -HUGE_VAL, *hi = HUGE_VAL;
	if (e->kind == ELEM_BODY)
		*lo = 0, *hi = e->len;
	else if (e->kind == ELEM_CAP_A)
		*hi = 0;
	else if (e->kind == ELEM_CAP_B)
		*lo = 0;	/* about b: (p - b).u >= 0 */
}

/* The interval of t where the element adds to the field; false: none. */
static bool elem_interval(const struct blob_elem *e, struct vec3 org,
			  struct vec3 dir, cs_real *t0, cs_real *t1)
{
	struct vec3 o, d;
	elem_ray(e, org, dir, &o, &d);
	cs_real q[3];
	elem_quadratic(e, o, d, q);
	/* q(t) < 1 */
	if (q[2] == 0) {
		if (!(q[0] < 1) || q[1] != 0)
			return false;	/* parallel to the axis: all or none */
		*t0 = -HUGE_VAL, *t1 = HUGE_VAL;
	} else {
		cs_real disc = q[1] * q[1] - 4 * q[2] * (q[0] - 1);
		if (!(disc > 0))
			return false;
		cs_real sq = sqrt(disc);
		/* the stable pair of roots */
		cs_real k = -0.5 * (q[1] + copysign(sq, q[1]));
		cs_real ra = k / q[2], rb = k != 0 ? (q[0] - 1) / k : -ra;
		*t0 = fmin(ra, rb), *t1 = fmax(ra, rb);
	}
	if (e->kind == ELEM_SPHERE)
		return *t0 < *t1;
	cs_real lo, hi;
	elem_region(e, &lo, &hi);
	cs_real s0 = v3_dot(v3_sub(o, e->c), e->u), ds = v3_dot(d, e->u);
	if (ds == 0) {
		if (s0 < lo || s0 > hi)
			return false;
	} else {
		cs_real a = (lo - s0) / ds, b = (hi - s0) / ds;
		*t0 = fmax(*t0, fmin(a, b));
		*t1 = fmin(*t1, fmax(a, b));
	}
	return *t0 < *t1;
}

/* Adds the element's S (1 - q)^2 about t = base to c[0..4]. */
static void add_quartic(const struct blob_elem *e, struct vec3 org,
			struct vec3 dir, cs_real base, cs_real c[5])
{
	struct vec3 o, d;
	elem_ray(e, v3_madd(org, dir, base), dir, &o, &d);
	cs_real q[3];
	elem_quadratic(e, o, d, q);
	cs_real a = q[2], b = q[1], g = q[0], s = e->strength;
	c[0] += s * (1 - 2 * g + g * g);
	c[1] += s * (2 * b * g - 2 * b);
	c[2] += s * (b * b + 2 * a * g - 2 * a);
	c[3] += s * (2 * a * b);
	c[4] += s * (a * a);
}

struct blob_event {
	cs_real t;
	int elem;
	bool start;
};

static int cmp_event(const void *pa, const void *pb)
{
	const struct blob_event *a = pa, *b = pb;
	if (a->t != b->t)
		return a->t < b->t ? -1 : 1;
	if (a->start != b->start)
		return a->start ? 1 : -1;	/* leave before entering */
	return a->elem - b->elem;
}

/* The first root of the field along the ray with t in (tmin, tmax). */
static bool blob_root(const struct blob_data *d, const struct geom_ray *r,
		      cs_real *out)
{
	struct blob_event stack[2 * BLOB_STACK];
	int active_stack[BLOB_STACK];
	struct blob_event *ev = stack;
	int *active = active_stack;
	size_t nev = 0, cap = BLOB_STACK;
	for (size_t i = 0; i < d->ne; i++) {
		cs_real t0, t1;
		if (!elem_interval(&d->e[i], r->org, r->dir, &t0, &t1))
			continue;
		if (nev / 2 == cap) {
			cap = d->ne;
			ev = cs_malloc(2 * cap * sizeof *ev);
			memcpy(ev, stack, nev * sizeof *ev);
			active = cs_malloc(cap * sizeof *active);
		}
		ev[nev++] = (struct blob_event){ t0, (int)i, true };
		ev[nev++] = (struct blob_event){ t1, (int)i, false };
	}
	qsort(ev, nev, sizeof *ev, cmp_event);
	size_t nact = 0;
	cs_real last = -HUGE_VAL;
	bool found = false;
	for (size_t k = 0; k < nev && !found; k++) {
		if (ev[k].start) {
			active[nact++] = ev[k].elem;
		} else {
			for (size_t j = 0; j < nact; j++)
				if (active[j] == ev[k].elem) {
					active[j] = active[--nact];
					break;
				}
		}
		if (k + 1 == nev || nact == 0)
			continue;
		cs_real ta = ev[k].t, tb = ev[k + 1].t;
		if (!(tb > ta) || ta >= r->tmax)
			continue;
		if (tb <= r->tmin) {
			/* a root there can only matter to the deduplication */
			if (tb < r->tmin - (1 + fabs(r->tmin)) * 1e-6)
				continue;
		}
		cs_real c[5] = { -d->threshold, 0, 0, 0, 0 };
		for (size_t j = 0; j < nact; j++)
			add_quartic(&d->e[active[j]], r->org, r->dir, ta, c);
		cs_real roots[4];
		int n = poly_roots(c, 4, 0, tb - ta, roots);
		for (int j = 0; j < n; j++) {
			cs_real t = ta + roots[j];
			if (fabs(t - last) <= BLOB_SAME_ROOT * (1 + fabs(t)))
				continue;
			last = t;
			if (t > r->tmin && t < r->tmax) {
				*out = t;
				found = true;
				break;
			}
		}
	}
	if (ev != stack) {
		cs_free(ev);
		cs_free(active);
	}
	return found;
}

/* The field at p, its gradient in *grad, and the component adding most
 * in *major. */
static cs_real field_at(const struct blob_data *d, struct vec3 p,
			struct vec3 *grad, int *major)
{
	cs_real sum = 0, best = -HUGE_VAL;
	*grad = v3(0, 0, 0);
	*major = 0;
	for (size_t i = 0; i < d->ne; i++) {
		const struct blob_elem *e = &d->e[i];
		struct vec3 q = e->has_xf ? xf_point(&e->xf.inv, p) : p;
		struct vec3 w = v3_sub(q, e->c);
		cs_real s = v3_dot(w, e->u);
		if ((e->kind == ELEM_BODY && (s < 0 || s > e->len)) ||
		    (e->kind == ELEM_CAP_A && s >= 0) ||
		    (e->kind == ELEM_CAP_B && s <= 0))
			continue;
		if (e->kind == ELEM_BODY)
			w = v3_madd(w, e->u, -s);
		cs_real r2 = v3_dot(w, w) * e->inv_r2;
		if (!(r2 < 1))
			continue;
		cs_real f = e->strength * (1 - r2) * (1 - r2);
		sum += f;
		/* d/dp S (1 - q)^2 = -4 S (1 - q) w / R^2 */
		struct vec3 g = v3_scale(w, -4 * e->strength * (1 - r2) * e->inv_r2);
		*grad = v3_add(*grad, e->has_xf ? xf_normal(&e->xf, g) : g);
		if (f > best)
			best = f, *major = e->comp;
	}
	return sum;
}

static bool blob_intersect(const struct shape *s, const struct geom_ray *r,
			   struct geom_hit *h)
{
	const struct blob_data *d = data(s);
	cs_real t;
	if (!blob_root(d, r, &t))
		return false;
	h->t = t;
	h->p = v3_madd(r->org, r->dir, t);
	struct vec3 g;
	int major;
	field_at(d, h->p, &g, &major);
	h->n = v3_scale(g, -1);
	if (!(v3_dot(h->n, h->n) > 0))
		h->n = v3_scale(r->dir, -1);	/* a saddle: face the ray */
	h->face = (uint32_t)major;
	h->local = h->p;
	return true;
}

/* Longitude and colatitude about the major component (its axis for a
 * cylinder), in its own space, times its radius. */
static struct vec2 blob_chart(const struct shape *s, const struct geom_hit *h)
{
	const struct blob_data *d = data(s);
	const struct sc_blob_component *k = &d->comp[h->face];
	struct vec3 p = xf_point(&k->xf.inv, h->local);
	struct vec3 w = v3_sub(p, k->a);
	if (!k->cylinder) {
		cs_real len = v3_length(w);
		cs_real y = len > 0 ? w.y / len : 1;
		return (struct vec2){ atan2(w.z, w.x) * k->radius,
				      acos(fmax(-1.0, fmin(1.0, y))) * k->radius };
	}
	struct vec3 axis = v3_sub(k->b, k->a), e1, e2;
	cs_real len = v3_length(axis);
	struct vec3 u = v3_scale(axis, 1 / len);
	geom_basis(u, &e1, &e2);
	return (struct vec2){ atan2(v3_dot(w, e2), v3_dot(w, e1)) * k->radius,
			      v3_dot(w, u) };
}

static const struct sc_texture *blob_face_texture(const struct shape *s,
						  size_t f)
{
	const struct blob_data *d = data(s);
	assert(f < d->ncomp);
	int t = d->comp[f].texture;
	return t >= 0 ? d->textures[t] : s->obj->texture;
}

static bool blob_inside(const struct shape *s, struct vec3 p)
{
	const struct blob_data *d = data(s);
	struct vec3 g;
	int major;
	return field_at(d, p, &g, &major) > d->threshold;
}

static struct aabb blob_bounds(const struct shape *s)
{
	return data(s)->box;
}

static const struct shape_ops blob_shape = {
	.init = blob_init,
	.intersect = blob_intersect,
	.chart = blob_chart,
	.inside = blob_inside,
	.bounds = blob_bounds,
	.face_texture = blob_face_texture,
};

static const struct sc_kind_word blob_words[] = {
	{ "threshold", SC_WORD_VECTOR, "Blob" },
	{ "component", SC_WORD_VECTOR, "Blob" },
	{ "sphere", SC_WORD_BLOCK, "Blob" },
	{ "cylinder", SC_WORD_BLOCK, "Blob" },
};

const struct sc_kind blob_kind = {
	.name = "blob",
	.kind = OBJ_BLOB,
	.sturm = true,
	.hierarchy = true,
	.extent = blob_extent,
	.dump = blob_dump,
	.export_pov = blob_export,
	.face_textures = blob_face_textures,
	.set_face_textures = blob_set_face_textures,
	.shape = &blob_shape,
	.words = blob_words,
	.nwords = sizeof blob_words / sizeof blob_words[0],
};
