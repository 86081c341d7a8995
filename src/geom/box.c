/*
 * box.c: POV-Ray's box { corner1, corner2 } (corners in any order), by the
 * slab method.  Faces are numbered 0..5 for -x, +x, -y, +y, -z, +z; a hit
 * point is snapped onto its face so that it lies on the surface exactly.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

struct box_data {
	struct vec3 lo, hi;
};
_Static_assert(sizeof(struct box_data) <= SHAPE_DATA_BYTES, "room");

static struct box_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

static void box_read(struct sc_reader *r, struct sc_object *o)
{
	o->u.box.corner1 = r->vector(r, "first corner expected");
	o->u.box.corner2 = r->vector(r, "second corner expected after the "
				     "first");
}

static bool box_extent(const struct sc_object *o, struct aabb *out)
{
	*out = (struct aabb){ v3_min(o->u.box.corner1, o->u.box.corner2),
			      v3_max(o->u.box.corner1, o->u.box.corner2) };
	return true;
}

static void box_dump(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "corners ");
	w->vec3(w, o->u.box.corner1);
	w->text(w, " ");
	w->vec3(w, o->u.box.corner2);
	w->end_line(w);
}

static void box_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, "box { ");
	w->vec3(w, o->u.box.corner1);
	w->text(w, ", ");
	w->vec3(w, o->u.box.corner2);
	w->end_line(w);
	w->nest(w, 1);
}

/* ---------------------------------------------------------- geometry */

static bool box_init(struct shape *s, const struct sc_object *o,
		     struct arena *arena)
{
	(void)arena;
	data(s)->lo = v3_min(o->u.box.corner1, o->u.box.corner2);
	data(s)->hi = v3_max(o->u.box.corner1, o->u.box.corner2);
	return true;
}

/* Entry or exit distances this close (relative) are an edge's tie. */
#define BOX_TIE 1e-12

struct slab_hits {
	cs_real t0, t1;		/* entry and exit */
	int f0, f1;		/* their faces */
};

/* Entry and exit of the ray through the box; false when it misses. */
static bool box_slabs(struct vec3 lo, struct vec3 hi, const struct geom_ray *r,
		      struct slab_hits *sh)
{
	sh->t0 = -HUGE_VAL, sh->t1 = HUGE_VAL;
	sh->f0 = sh->f1 = -1;
	for (int a = 0; a < 3; a++) {
		cs_real o = v3_get(r->org, a), d = v3_get(r->dir, a);
		cs_real l = v3_get(lo, a), h = v3_get(hi, a);
		if (d == 0) {
			/* parallel to the faces: inside the slab or never */
			if (o < l || o > h)
				return false;
			continue;
		}
		cs_real ta = (l - o) / d, tb = (h - o) / d;
		int fa = 2 * a, fb = 2 * a + 1;
		if (ta > tb) {
			cs_real t = ta;
			ta = tb, tb = t;
			fa = 2 * a + 1, fb = 2 * a;
		}
		/* a ray through an edge leaves by the first axis's face, not
		 * by whichever a rounding favours: a scaled scene must keep
		 * its paths */
		if (sh->f0 < 0 || ta > sh->t0 + BOX_TIE * fabs(sh->t0))
			sh->t0 = ta, sh->f0 = fa;
		if (sh->f1 < 0 || tb < sh->t1 - BOX_TIE * fabs(sh->t1))
			sh->t1 = tb, sh->f1 = fb;
	}
	return sh->t0 <= sh->t1;
}

static void set_coord(struct vec3 *p, int axis, cs_real v)
{
	if (axis == 0)
		p->x = v;
	else if (axis == 1)
		p->y = v;
	else
		p->z = v;
}

static bool box_intersect(const struct shape *s, const struct geom_ray *r,
			  struct geom_hit *h)
{
	struct vec3 lo = data(s)->lo, hi = data(s)->hi;
	struct slab_hits sh;
	if (!box_slabs(lo, hi, r, &sh))
		return false;
	cs_real t;
	int f;
	if (sh.f0 >= 0 && sh.t0 > r->tmin && sh.t0 < r->tmax)
		t = sh.t0, f = sh.f0;
	else if (sh.f1 >= 0 && sh.t1 > r->tmin && sh.t1 < r->tmax)
		t = sh.t1, f = sh.f1;
	else
		return false;
	int axis = f / 2;
	cs_real sign = f & 1 ? 1 : -1;
	h->t = t;
	h->p = v3_madd(r->org, r->dir, t);
	set_coord(&h->p, axis, f & 1 ? v3_get(hi, axis) : v3_get(lo, axis));
	h->n = v3(axis == 0 ? sign : 0, axis == 1 ? sign : 0,
		  axis == 2 ? sign : 0);
	h->face = (uint32_t)f;
	return true;
}

/* The point clamped into the box (six comparisons), only for the hit that
 * is kept. */
static void box_finish(const struct shape *s, struct geom_hit *h)
{
	h->p = v3_max(data(s)->lo, v3_min(data(s)->hi, h->p));
	h->local = h->p;
}

/* The face's two other coordinates, from the low corner. */
static struct vec2 box_chart(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 q = v3_sub(h->local, data(s)->lo);
	int axis = (int)h->face / 2;
	int u = (axis + 1) % 3, v = (axis + 2) % 3;
	return (struct vec2){ v3_get(q, u), v3_get(q, v) };
}

/* POV-Ray's uv_mapping of a box (Box::UVCoord): the box unfolded as a
 * cross over the unit square, each face a quarter wide and a third high,
 * at the point's place in the box's extent:
 *
 *        +-----+
 *        | +y  |
 *  +-----+-----+-----+-----+
 *  | -x  | -z  | +x  | +z  |
 *  +-----+-----+-----+-----+
 *        | -y  |
 *        +-----+
 */
static struct vec2 box_uv(const struct shape *s, const struct geom_hit *h)
{
	struct vec3 lo = data(s)->lo, d = v3_sub(data(s)->hi, lo);
	struct vec3 q = v3_sub(h->local, lo);
	q = v3(d.x > 0 ? q.x / d.x : 0, d.y > 0 ? q.y / d.y : 0,
	       d.z > 0 ? q.z / d.z : 0);
	switch (h->face) {
	case 0:	return (struct vec2){ q.z / 4, (1 + q.y) / 3 };
	case 1:	return (struct vec2){ (3 - q.z) / 4, (1 + q.y) / 3 };
	case 2:	return (struct vec2){ (1 + q.x) / 4, q.z / 3 };
	case 3:	return (struct vec2){ (1 + q.x) / 4, (3 - q.z) / 3 };
	case 4:	return (struct vec2){ (1 + q.x) / 4, (1 + q.y) / 3 };
	default: return (struct vec2){ (4 - q.x) / 4, (1 + q.y) / 3 };
	}
}

static bool box_inside(const struct shape *s, struct vec3 p)
{
	struct vec3 lo = data(s)->lo, hi = data(s)->hi;
	return p.x > lo.x && p.x < hi.x && p.y > lo.y && p.y < hi.y &&
	       p.z > lo.z && p.z < hi.z;
}

static struct aabb box_bounds(const struct shape *s)
{
	return (struct aabb){ data(s)->lo, data(s)->hi };
}

static const struct shape_ops box_shape = {
	.init = box_init,
	.intersect = box_intersect,
	.finish = box_finish,
	.chart = box_chart,
	.uv = box_uv,
	.inside = box_inside,
	.bounds = box_bounds,
};

const struct sc_kind box_kind = {
	.name = "box",
	.kind = OBJ_BOX,
	.read = box_read,
	.extent = box_extent,
	.dump = box_dump,
	.export_pov = box_export,
	.shape = &box_shape,
};
