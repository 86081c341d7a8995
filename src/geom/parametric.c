/*
 * parametric.c: POV-Ray's parametric { function { X } function { Y }
 * function { Z } <u1, v1>, <u2, v2> contained_by { box | sphere }
 * max_gradient G accuracy A precompute DEPTH, x, y, z }: the surface of
 * the points (X(u, v), Y(u, v), Z(u, v)) for u in [u1, u2] and v in
 * [v1, v2] (u and v are x and y inside the functions), seen only inside
 * its container.  As in POV-Ray it is a surface with no inside: in CSG it
 * cuts nothing.
 *
 * A ray is solved as POV-Ray 3.7 does (parametric.cpp), so that the same
 * patches are kept and dropped: a patch of the (u, v) rectangle is boxed
 * in space by bounding each function over it from its corners with the
 * Lipschitz bound max_gradient (a value may rise by G/2 per unit of the
 * patch beyond its ends); a patch whose box the ray misses, or meets only
 * beyond the closest hit so far, is dropped, and the others are halved
 * across their longer side until the patch or the ray's span in its box
 * is shorter than accuracy.  As in POV-Ray a max_gradient below the
 * functions' true one can drop pieces of the surface.  Where POV-Ray then
 * takes the box's entry as the hit, cscene refines it with Newton's method
 * on X(u, v) = org + t dir from the patch's centre, so the hit lies on the
 * surface (no acne on what it shades, exact normals); a patch where Newton
 * fails (a ray grazing the surface) keeps POV-Ray's entry.  precompute
 * keeps the boxes of the top DEPTH levels of halving for the axes named,
 * each the union of the boxes below it, as POV-Ray does.
 *
 * Unlike POV-Ray, which halves every ray's patches afresh, the top
 * PAR_TREE_DEPTH levels are halved once, at init, into a tree whose boxes
 * are the unions of those of its deepest level (precompute's, for every
 * axis): a ray walks them without evaluating a function, and their boxes
 * are tighter, so fewer patches below survive (where max_gradient holds,
 * the same surface is found; where it does not, less of it is lost).  The
 * ray takes the half whose box it meets first, and drops a box it meets
 * no nearer than accuracy before the closest hit so far: what a glass or
 * mirror parametric costs in the light pass, whose rays leave its surface
 * or graze it, is about halved.
 */
#include "cscene.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "geom/geom.h"
#include "scene/fn.h"

/* Depth of the halving stack (POV-Ray's is 32 patches). */
#define PAR_STACK 64
/* POV-Ray's cap on the sector numbers of the halving tree. */
#define PAR_MAX_SECTOR 10000000
/* Levels of halving every ray would take that are kept, built once. */
#define PAR_TREE_DEPTH 12
/* POV-Ray's deepest precompute. */
#define PAR_MAX_PRECOMPUTE 20
/* A direction component below this is parallel to its axis (POV-Ray's
 * EPSILON). */
#define PAR_PARALLEL 1e-10
/* Newton steps from a patch's centre, and the step of the differences
 * that give the partial derivatives, per unit of the uv range. */
#define PAR_NEWTON_STEPS 10
#define PAR_DIFF_STEP 1e-7
/* Samples on a side of the grid that measures the chart's scale. */
#define PAR_CHART_GRID 8
/* Samples on a side of the grid that tells a closed surface's outside. */
#define PAR_SIDE_GRID 32
/* A vector area below this fraction of the area: a closed surface. */
#define PAR_CLOSED 0.01

struct par_node;

struct par_data {
	const struct sc_object *o;
	/* the top levels of halving, by sector: 1 .. tree_sectors - 1 */
	const struct par_node *tree;
	int tree_sectors;
	/* precompute: per sector, each axis' range (NULL: not kept) */
	const double *pre_lo[3], *pre_hi[3];
	int pre_sectors;	/* sectors kept: 1 .. pre_sectors - 1 */
	cs_real chart_u, chart_v;	/* mean lengths of a unit of u, v */
	cs_real tol;		/* Newton's tolerance in shape space */
	bool flip;		/* the normal is pv x pu, not pu x pv */
};
_Static_assert(sizeof(struct par_data) <= SHAPE_DATA_BYTES, "room");

static const struct par_data *data(const struct shape *s)
{
	return shape_data(s);
}

#define PAR(o) (&(o)->u.parametric)

/* ---------------------------------------------------------- language */

static const struct fn_program *read_fn(struct sc_reader *r, const char *which)
{
	size_t at = r->mark(r);
	char missing[64];
	snprintf(missing, sizeof missing, "function { ... } for %s expected",
		 which);
	const struct fn_program *f = r->function(r, missing);
	if (f->nparams > 3 || fn_is_colour(f))
		r->error_at(r, at, "parametric: a function of u and v expected, "
			    "this one takes %d", f->nparams);
	return f;
}

/* precompute DEPTH [x] [y] [z] */
static void read_precompute(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	cs_real depth = r->real(r, "precompute: the depth expected");
	if (!(depth >= 1 && depth < PAR_MAX_PRECOMPUTE + 1))
		r->error_at(r, at, "parametric: the precompute depth must be "
			    "1 to %d", PAR_MAX_PRECOMPUTE);
	PAR(o)->precompute_depth = (int)depth;
	PAR(o)->precompute_axes = 0;
	struct vec3 axis;
	while (r->opt_vector(r, &axis)) {
		int bit = axis.x == 1 && axis.y == 0 && axis.z == 0 ? 1
			: axis.x == 0 && axis.y == 1 && axis.z == 0 ? 2
			: axis.x == 0 && axis.y == 0 && axis.z == 1 ? 4 : 0;
		if (!bit)
			r->error_at(r, r->mark(r) - 1, "precompute: x, y or z "
				    "expected");
		PAR(o)->precompute_axes |= bit;
	}
}

static bool read_word(struct sc_reader *r, struct sc_object *o)
{
	if (r->enter(r, "contained_by")) {
		container_read(r, &PAR(o)->box);
		r->leave(r);
	} else if (r->word(r, "accuracy")) {
		size_t at = r->mark(r);
		PAR(o)->accuracy = r->real(r, "accuracy: a float expected");
		if (!(PAR(o)->accuracy > 0))
			r->error_at(r, at, "parametric: the accuracy must be "
				    "positive");
	} else if (r->word(r, "max_gradient")) {
		size_t at = r->mark(r);
		PAR(o)->max_gradient = r->real(r, "max_gradient: a float "
					       "expected");
		if (!(PAR(o)->max_gradient > 0))
			r->error_at(r, at, "parametric: max_gradient must be "
				    "positive");
	} else if (r->word(r, "precompute")) {
		read_precompute(r, o);
	} else {
		return false;
	}
	return true;
}

static void par_read(struct sc_reader *r, struct sc_object *o)
{
	memset(PAR(o), 0, sizeof *PAR(o));
	PAR(o)->fn[0] = read_fn(r, "x");
	PAR(o)->fn[1] = read_fn(r, "y");
	PAR(o)->fn[2] = read_fn(r, "z");
	size_t at = r->mark(r);
	struct vec2 a = r->uv(r, "the first corner <u1, v1> expected");
	struct vec2 b = r->uv(r, "the second corner <u2, v2> expected");
	if (!(a.x < b.x && a.y < b.y))
		r->error_at(r, at, "parametric: the corners <u1, v1>, <u2, v2> "
			    "must have u1 < u2 and v1 < v2");
	PAR(o)->uv_lo = a;
	PAR(o)->uv_hi = b;
	PAR(o)->box.lo = v3(-1, -1, -1);
	PAR(o)->box.hi = v3(1, 1, 1);
	PAR(o)->accuracy = 0.001;
	PAR(o)->max_gradient = 1;
	while (read_word(r, o))
		;
	if (PAR(o)->box.sphere && !(PAR(o)->box.radius > 0))
		r->error_at(r, at, "parametric: the container's radius must "
			    "be positive");
}

static bool par_extent(const struct sc_object *o, struct aabb *out)
{
	*out = container_box(&PAR(o)->box);
	return true;
}

static void write_body(struct sc_writer *w, const struct sc_object *o,
		       const char *open, const char *close)
{
	for (int i = 0; i < 3; i++) {
		w->text(w, open);
		fn_write(w, PAR(o)->fn[i]);
		w->text(w, close);
		w->end_line(w);
	}
	w->vec2(w, PAR(o)->uv_lo);
	w->text(w, ", ");
	w->vec2(w, PAR(o)->uv_hi);
	w->end_line(w);
	container_write(w, &PAR(o)->box);
	sc_write(w, "max_gradient ");
	w->num(w, PAR(o)->max_gradient);
	sc_write(w, " accuracy ");
	w->num(w, PAR(o)->accuracy);
	w->end_line(w);
	if (PAR(o)->precompute_depth) {
		int a = PAR(o)->precompute_axes;
		sc_write(w, "precompute %d%s%s%s", PAR(o)->precompute_depth,
			 a & 1 ? ", x" : "", a & 2 ? ", y" : "",
			 a & 4 ? ", z" : "");
		w->end_line(w);
	}
}

static void par_dump(struct sc_writer *w, const struct sc_object *o)
{
	write_body(w, o, "function ", "");
}

static void par_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "parametric {");
	w->end_line(w);
	w->nest(w, 1);
	write_body(w, o, "function { ", " }");
}

/* ---------------------------------------------------------- geometry */

static struct vec3 point_at(const struct sc_object *o, cs_real u, cs_real v)
{
	double a[FN_MAX_PARAMS] = { u, v, 0 };
	return v3(fn_eval(PAR(o)->fn[0], a), fn_eval(PAR(o)->fn[1], a),
		  fn_eval(PAR(o)->fn[2], a));
}

static cs_real axis_of(struct vec3 p, int i)
{
	return i == 0 ? p.x : i == 1 ? p.y : p.z;
}

/* A piece of the uv rectangle, the surface's points at its corners
 * (u0 v0, u0 v1, u1 v0, u1 v1: a half shares two with its parent) and its
 * number in the halving tree (the whole is 1; halves of s are 2s, the
 * lower, and 2s + 1). */
struct patch {
	cs_real u0, u1, v0, v1;
	struct vec3 c[4];
	int sector;
};

/* A patch of the top levels and its box: at the deepest kept level that
 * of its corners, above it the union of its halves' (tighter, as
 * POV-Ray's precompute makes them). */
struct par_node {
	struct patch q;
	cs_real lo[3], hi[3];
};

/* Bounds of a value over a segment of length len whose ends are a and b,
 * when it changes by at most g per unit (POV-Ray's Interval). */
static void segment_range(cs_real len, cs_real a, cs_real b, cs_real g,
			  cs_real *lo, cs_real *hi)
{
	cs_real ofs = cs_fmax(0, (g * len - fabs(a - b)) / 2);
	*lo = cs_fmin(a, b) - ofs;
	*hi = cs_fmax(a, b) + ofs;
}

/* Each axis' bounds over patch q from its corners: along its two v edges,
 * then across u from the edges' bounds. */
static void patch_range(const struct sc_object *o, const struct patch *q,
			cs_real lo[3], cs_real hi[3])
{
	struct vec3 p00 = q->c[0], p01 = q->c[1], p10 = q->c[2], p11 = q->c[3];
	cs_real g = PAR(o)->max_gradient;
	for (int i = 0; i < 3; i++) {
		cs_real l0, h0, l1, h1, junk;
		segment_range(q->v1 - q->v0, axis_of(p00, i), axis_of(p01, i),
			      g, &l0, &h0);
		segment_range(q->v1 - q->v0, axis_of(p10, i), axis_of(p11, i),
			      g, &l1, &h1);
		segment_range(q->u1 - q->u0, h0, h1, g, &junk, &hi[i]);
		segment_range(q->u1 - q->u0, l0, l1, g, &lo[i], &junk);
	}
}

/* The halves of q across its longer side (u on a tie), lower first. */
static void split(const struct sc_object *o, const struct patch *q,
		  struct patch *lower, struct patch *upper)
{
	*lower = *upper = *q;
	int s = q->sector >= PAR_MAX_SECTOR / 2 ? PAR_MAX_SECTOR / 2 : q->sector;
	lower->sector = 2 * s;
	upper->sector = 2 * s + 1;
	if (q->v1 - q->v0 > q->u1 - q->u0) {
		cs_real m = 0.5 * (q->v0 + q->v1);
		lower->v1 = upper->v0 = m;
		lower->c[1] = upper->c[0] = point_at(o, q->u0, m);
		lower->c[3] = upper->c[2] = point_at(o, q->u1, m);
	} else {
		cs_real m = 0.5 * (q->u0 + q->u1);
		lower->u1 = upper->u0 = m;
		lower->c[2] = upper->c[0] = point_at(o, m, q->v0);
		lower->c[3] = upper->c[1] = point_at(o, m, q->v1);
	}
}

/* Fills sector s (patch q) of the precomputed ranges and those below it,
 * to depth levels. */
static void precompute(const struct sc_object *o, const struct patch *q,
		       int leaves, double *lo[3], double *hi[3])
{
	int s = q->sector;
	int axes = PAR(o)->precompute_axes;
	if (s >= leaves) {
		cs_real l[3], h[3];
		patch_range(o, q, l, h);
		for (int i = 0; i < 3; i++)
			if (axes & (1 << i))
				lo[i][s] = l[i], hi[i][s] = h[i];
		return;
	}
	struct patch a, b;
	split(o, q, &a, &b);
	precompute(o, &a, leaves, lo, hi);
	precompute(o, &b, leaves, lo, hi);
	for (int i = 0; i < 3; i++)
		if (axes & (1 << i)) {
			lo[i][s] = fmin(lo[i][2 * s], lo[i][2 * s + 1]);
			hi[i][s] = fmax(hi[i][2 * s], hi[i][2 * s + 1]);
		}
}

/* Fills node s (patch q) of the tree and those below it, to the level of
 * sector `leaves`. */
static void build_tree(const struct sc_object *o, const struct patch *q,
		       int leaves, struct par_node *tree)
{
	int s = q->sector;
	struct par_node *nd = &tree[s];
	nd->q = *q;
	if (s >= leaves) {
		patch_range(o, q, nd->lo, nd->hi);
		return;
	}
	struct patch a, b;
	split(o, q, &a, &b);
	build_tree(o, &a, leaves, tree);
	build_tree(o, &b, leaves, tree);
	for (int i = 0; i < 3; i++) {
		nd->lo[i] = fmin(tree[2 * s].lo[i], tree[2 * s + 1].lo[i]);
		nd->hi[i] = fmax(tree[2 * s].hi[i], tree[2 * s + 1].hi[i]);
	}
}

static struct patch whole(const struct sc_object *o)
{
	cs_real u0 = PAR(o)->uv_lo.x, u1 = PAR(o)->uv_hi.x;
	cs_real v0 = PAR(o)->uv_lo.y, v1 = PAR(o)->uv_hi.y;
	return (struct patch){ u0, u1, v0, v1,
			       { point_at(o, u0, v0), point_at(o, u0, v1),
				 point_at(o, u1, v0), point_at(o, u1, v1) },
			       1 };
}

/* The partial derivatives of the surface at (u, v), by central
 * differences. */
static void partials(const struct sc_object *o, cs_real u, cs_real v,
		     struct vec3 *pu, struct vec3 *pv)
{
	cs_real hu = PAR_DIFF_STEP * (PAR(o)->uv_hi.x - PAR(o)->uv_lo.x);
	cs_real hv = PAR_DIFF_STEP * (PAR(o)->uv_hi.y - PAR(o)->uv_lo.y);
	*pu = v3_scale(v3_sub(point_at(o, u + hu, v), point_at(o, u - hu, v)),
		       0.5 / hu);
	*pv = v3_scale(v3_sub(point_at(o, u, v + hv), point_at(o, u, v - hv)),
		       0.5 / hv);
}

/* The mean lengths of a unit of u and of v over a grid of the surface:
 * the chart's scale. */
static void chart_scale(const struct sc_object *o, cs_real *su, cs_real *sv)
{
	struct patch q = whole(o);
	cs_real lu = 0, lv = 0;
	for (int i = 0; i < PAR_CHART_GRID; i++)
		for (int j = 0; j < PAR_CHART_GRID; j++) {
			cs_real u = q.u0 + (q.u1 - q.u0) * (i + 0.5) /
					   PAR_CHART_GRID;
			cs_real v = q.v0 + (q.v1 - q.v0) * (j + 0.5) /
					   PAR_CHART_GRID;
			struct vec3 pu, pv;
			partials(o, u, v, &pu, &pv);
			lu += v3_length(pu), lv += v3_length(pv);
		}
	int n = PAR_CHART_GRID * PAR_CHART_GRID;
	*su = isfinite(lu) && lu > 0 ? lu / n : 1;
	*sv = isfinite(lv) && lv > 0 ? lv / n : 1;
}

/* Whether pu x pv points into the surface: true when the surface is
 * closed (the vector area, the sum of pu x pv over it, vanishes) and the
 * flux of the position through it by pu x pv (three times the volume it
 * encloses) is negative.  cscene tells a ray entering glass from leaving
 * it by the normal, where POV-Ray counts the crossings, so a closed
 * surface whose chart turns its normal inwards (a torus with u along the
 * ring) would refract inside out; an open one has no outside to find. */
static bool normal_inwards(const struct sc_object *o)
{
	struct patch q = whole(o);
	struct aabb b = container_box(&PAR(o)->box);
	struct vec3 c = v3_scale(v3_add(b.lo, b.hi), 0.5), area = v3(0, 0, 0);
	cs_real flux = 0, flux_size = 0, area_size = 0;
	for (int i = 0; i < PAR_SIDE_GRID; i++)
		for (int j = 0; j < PAR_SIDE_GRID; j++) {
			cs_real u = q.u0 + (q.u1 - q.u0) * (i + 0.5) /
					   PAR_SIDE_GRID;
			cs_real v = q.v0 + (q.v1 - q.v0) * (j + 0.5) /
					   PAR_SIDE_GRID;
			struct vec3 pu, pv;
			partials(o, u, v, &pu, &pv);
			struct vec3 n = v3_cross(pu, pv);
			struct vec3 x = v3_sub(point_at(o, u, v), c);
			area = v3_add(area, n);
			area_size += v3_length(n);
			flux += v3_dot(x, n);
			flux_size += v3_length(x) * v3_length(n);
		}
	bool closed = v3_length(area) <= PAR_CLOSED * area_size;
	return isfinite(flux) && closed && flux < -PAR_CLOSED * flux_size;
}

static bool par_init(struct shape *s, const struct sc_object *o,
		     struct arena *arena)
{
	struct par_data *d = shape_data(s);
	d->o = o;
	struct aabb b = container_box(&PAR(o)->box);
	cs_real size = fmax(v3_max_abs(b.lo), v3_max_abs(b.hi));
	d->tol = 1e-10 * fmax(1, size);
	chart_scale(o, &d->chart_u, &d->chart_v);
	d->flip = normal_inwards(o);
	d->tree_sectors = 2 << PAR_TREE_DEPTH;
	struct par_node *tree = ARENA_ARRAY(arena, struct par_node,
					    (size_t)d->tree_sectors);
	struct patch all = whole(o);
	build_tree(o, &all, d->tree_sectors / 2, tree);
	d->tree = tree;
	/* the tree holds the boxes of a precompute no deeper than itself */
	int depth = PAR(o)->precompute_depth;
	if (depth > PAR_TREE_DEPTH + 1 && PAR(o)->precompute_axes) {
		d->pre_sectors = 1 << depth;
		double *lo[3] = { NULL }, *hi[3] = { NULL };
		for (int i = 0; i < 3; i++)
			if (PAR(o)->precompute_axes & (1 << i)) {
				lo[i] = ARENA_ARRAY(arena, double, (size_t)d->pre_sectors);
				hi[i] = ARENA_ARRAY(arena, double, (size_t)d->pre_sectors);
			}
		struct patch q = whole(o);
		precompute(o, &q, 1 << (depth - 1), lo, hi);
		for (int i = 0; i < 3; i++)
			d->pre_lo[i] = lo[i], d->pre_hi[i] = hi[i];
	}
	return true;
}

/* Where Newton's method from (*u, *v, *t) takes the ray and the surface
 * to meet; false when it does not settle (a singular or grazing meeting). */
static bool newton(const struct par_data *d, const struct geom_ray *r,
		   cs_real *u, cs_real *v, cs_real *t, struct vec3 *p)
{
	const struct sc_object *o = d->o;
	for (int k = 0; k < PAR_NEWTON_STEPS; k++) {
		*p = point_at(o, *u, *v);
		struct vec3 f = v3_sub(*p, v3_madd(r->org, r->dir, *t));
		if (v3_max_abs(f) <= d->tol)
			return true;
		struct vec3 pu, pv, nd = v3_neg(r->dir);
		partials(o, *u, *v, &pu, &pv);
		/* [pu pv -dir] (du dv dt) = -f, by Cramer's rule */
		cs_real det = v3_dot(pu, v3_cross(pv, nd));
		if (!(fabs(det) > 0) || !isfinite(det))
			return false;
		*u -= v3_dot(f, v3_cross(pv, nd)) / det;
		*v -= v3_dot(pu, v3_cross(f, nd)) / det;
		*t -= v3_dot(pu, v3_cross(pv, f)) / det;
		if (!isfinite(*u) || !isfinite(*v) || !isfinite(*t))
			return false;
	}
	*p = point_at(o, *u, *v);
	return v3_max_abs(v3_sub(*p, v3_madd(r->org, r->dir, *t))) <= d->tol;
}

/* The closest hit so far. */
struct par_best {
	cs_real t, u, v;
	struct vec3 p;
	bool found;
};

/* A patch small enough: the hit Newton settles on from its centre (a
 * point of the surface, so a true hit wherever it lies; none when it is
 * before the span, as the surface a ray leaves from is), else POV-Ray's
 * entry of its box. */
static void leaf_hit(const struct par_data *d, const struct geom_ray *r,
		     const struct patch *q, cs_real entry, cs_real lo_t,
		     struct par_best *best)
{
	const struct sc_object *o = d->o;
	cs_real du = q->u1 - q->u0, dv = q->v1 - q->v0;
	cs_real u = q->u0 + 0.5 * du, v = q->v0 + 0.5 * dv, t = entry;
	struct vec3 p;
	if (newton(d, r, &u, &v, &t, &p)) {
		bool in_range = u >= PAR(o)->uv_lo.x && u <= PAR(o)->uv_hi.x &&
				v >= PAR(o)->uv_lo.y && v <= PAR(o)->uv_hi.y;
		if (in_range && t > lo_t && t < best->t)
			*best = (struct par_best){ t, u, v, p, true };
		return;
	}
	if (entry > lo_t && entry < best->t)
		*best = (struct par_best){ entry, q->u0 + 0.5 * du,
					   q->v0 + 0.5 * dv,
					   v3_madd(r->org, r->dir, entry), true };
}

/* The ray's span [*entry, *exit] in patch q's box, within what it is
 * already limited to; false when empty.  *tlen: the longest span of the
 * box's slabs along the ray. */
static bool patch_span(const struct par_data *d, const struct geom_ray *r,
		       const struct patch *q, cs_real *entry, cs_real *exit,
		       cs_real *tlen)
{
	cs_real lo[3], hi[3];
	bool in_tree = q->sector < d->tree_sectors;
	bool kept = !in_tree && q->sector < d->pre_sectors;
	if (in_tree) {
		memcpy(lo, d->tree[q->sector].lo, sizeof lo);
		memcpy(hi, d->tree[q->sector].hi, sizeof hi);
	} else if (!kept || !d->pre_lo[0] || !d->pre_lo[1] || !d->pre_lo[2]) {
		patch_range(d->o, q, lo, hi);
	}
	for (int i = 0; kept && i < 3; i++)
		if (d->pre_lo[i])
			lo[i] = d->pre_lo[i][q->sector],
			hi[i] = d->pre_hi[i][q->sector];
	*tlen = 0;
	for (int i = 0; i < 3; i++) {
		cs_real o = axis_of(r->org, i), dir = axis_of(r->dir, i);
		if (fabs(dir) < PAR_PARALLEL) {
			if (o < lo[i] || o > hi[i])
				return false;
			continue;
		}
		cs_real a = (lo[i] - o) / dir, b = (hi[i] - o) / dir;
		if (a > b) {
			cs_real tmp = a;
			a = b, b = tmp;
		}
		*entry = cs_fmax(*entry, a);
		*exit = cs_fmin(*exit, b);
		*tlen = cs_fmax(*tlen, b - a);
	}
	return *entry <= *exit;
}

/* A patch waiting on the stack, with the entry of the ray into its box
 * and the longest span of the box's slabs along the ray. */
struct par_item {
	struct patch q;
	cs_real entry, tlen;
};

/* Pushes patch q when the ray meets its box before the closest hit so
 * far; returns the stack's new height. */
static int push(const struct par_data *d, const struct geom_ray *r,
		const struct patch *q, cs_real lo_t, cs_real best_t,
		struct par_item *st, int n)
{
	cs_real entry = lo_t, exit = best_t, tlen;
	if (!patch_span(d, r, q, &entry, &exit, &tlen))
		return n;
	st[n] = (struct par_item){ *q, entry, tlen };
	return n + 1;
}

static bool par_intersect(const struct shape *s, const struct geom_ray *r,
			  struct geom_hit *h)
{
	const struct par_data *d = data(s);
	const struct sc_object *o = d->o;
	cs_real t0, t1;
	struct vec3 n0, n1;
	if (!container_span(&PAR(o)->box, r, &t0, &t1, &n0, &n1))
		return false;
	cs_real lo_t = fmax(t0, r->tmin);
	struct par_best best = { fmin(t1, r->tmax), 0, 0, v3(0, 0, 0), false };
	if (!(lo_t < best.t))
		return false;
	struct par_item st[PAR_STACK];
	int n = push(d, r, &d->tree[1].q, lo_t, best.t, st, 0);
	/* the ray's spans as shape-space lengths: the same halving at any
	 * scale (POV-Ray compares the world's t with accuracy) */
	cs_real acc = PAR(o)->accuracy, speed = v3_length(r->dir);
	while (n > 0) {
		const struct par_item *it = &st[--n];
		/* behind a hit found since its push, or in front of it by
		 * less than the accuracy asked */
		if (!(it->entry <= best.t - (best.found ? acc / speed : 0)))
			continue;
		struct patch q = it->q;
		cs_real len = cs_fmax(q.u1 - q.u0, q.v1 - q.v0);
		if (cs_fmin(len, it->tlen * speed) < acc || n + 2 > PAR_STACK) {
			leaf_hit(d, r, &q, it->entry, lo_t, &best);
			continue;
		}
		/* the half the ray meets first on top, so a hit found in it
		 * drops the other's box when that lies beyond */
		struct patch a, b;
		if (2 * q.sector + 1 < d->tree_sectors) {
			a = d->tree[2 * q.sector].q;
			b = d->tree[2 * q.sector + 1].q;
		} else {
			split(o, &q, &a, &b);
		}
		int at = n;
		n = push(d, r, &a, lo_t, best.t, st, n);
		n = push(d, r, &b, lo_t, best.t, st, n);
		if (n == at + 2 && st[at].entry < st[at + 1].entry) {
			struct par_item tmp = st[at];
			st[at] = st[at + 1];
			st[at + 1] = tmp;
		}
	}
	if (!best.found)
		return false;
	h->t = best.t;
	h->p = best.p;
	h->local = v3(best.u, best.v, 0);
	h->face = 0;
	return true;
}

/* The normal: the cross product of the partial derivatives (POV-Ray's
 * orientation), turned outwards on a closed surface; the ray's reverse
 * where they vanish. */
static void par_finish(const struct shape *s, struct geom_hit *h)
{
	struct vec3 pu, pv;
	partials(data(s)->o, h->local.x, h->local.y, &pu, &pv);
	h->n = data(s)->flip ? v3_cross(pv, pu) : v3_cross(pu, pv);
	if (!(v3_dot(h->n, h->n) > 0) || !isfinite(v3_dot(h->n, h->n)))
		h->n = v3(0, 1, 0);
}

static struct vec2 par_chart(const struct shape *s, const struct geom_hit *h)
{
	return (struct vec2){ h->local.x * data(s)->chart_u,
			      h->local.y * data(s)->chart_v };
}

static struct vec2 par_uv(const struct shape *s, const struct geom_hit *h)
{
	(void)s;
	return (struct vec2){ h->local.x, h->local.y };
}

static struct aabb par_bounds(const struct shape *s)
{
	return container_box(&PAR(data(s)->o)->box);
}

static const struct shape_ops par_shape = {
	.init = par_init,
	.intersect = par_intersect,
	.finish = par_finish,
	.chart = par_chart,
	.uv = par_uv,
	.bounds = par_bounds,
};

static const struct sc_kind_word par_words[] = {
	{ "contained_by", SC_WORD_BLOCK, "contained_by" },
	{ "accuracy", SC_WORD_VECTOR, "accuracy" },
	{ "max_gradient", SC_WORD_VECTOR, "max_gradient" },
	{ "precompute", SC_WORD_VECTOR, "precompute" },
	{ "function", SC_WORD_BLOCK, "function" },
};

const struct sc_kind parametric_kind = {
	.name = "parametric",
	.kind = OBJ_PARAMETRIC,
	.read = par_read,
	.extent = par_extent,
	.dump = par_dump,
	.export_pov = par_export,
	.shape = &par_shape,
	.words = par_words,
	.nwords = sizeof par_words / sizeof par_words[0],
};
