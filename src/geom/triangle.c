/*
 * triangle.c: POV-Ray's triangle and smooth_triangle, in world space, a
 * surface of one face: it joins the world BVH as a triangle, or stays an
 * analytic item (facet.c's watertight test, in double) when it is far from
 * the origin for its size.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

/* world-space corners and normals (shape space is world) */
struct triangle_data {
	struct vec3 v[3], n[3];
	bool smooth;
};
_Static_assert(sizeof(struct triangle_data) <= SHAPE_DATA_BYTES, "room");

static struct triangle_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

static void triangle_read(struct sc_reader *r, struct sc_object *o)
{
	static const char *const msgs[3] = {
		"first corner expected", "second corner expected after the first",
		"third corner expected after the second",
	};
	for (int i = 0; i < 3; i++)
		o->u.triangle.v[i] = r->vector(r, msgs[i]);
}

static void smooth_triangle_read(struct sc_reader *r, struct sc_object *o)
{
	static const char *const msgs[6] = {
		"first corner expected", "normal expected after the first corner",
		"second corner expected", "normal expected after the second corner",
		"third corner expected", "normal expected after the third corner",
	};
	for (int i = 0; i < 3; i++) {
		o->u.triangle.v[i] = r->vector(r, msgs[2 * i]);
		struct vec3 n = r->vector(r, msgs[2 * i + 1]);
		o->u.triangle.n[i] = r->unit(r, n, "normal");
	}
	o->u.triangle.smooth = true;
}

static bool triangle_extent(const struct sc_object *o, struct aabb *out)
{
	*out = geom_points_box(o->u.triangle.v, 3);
	return true;
}

static void triangle_dump(struct sc_writer *w, const struct sc_object *o)
{
	for (int i = 0; i < 3; i++) {
		w->text(w, "vertex ");
		w->vec3(w, o->u.triangle.v[i]);
		if (o->u.triangle.smooth) {
			w->text(w, " normal ");
			w->vec3(w, o->u.triangle.n[i]);
		}
		w->end_line(w);
	}
}

static void triangle_export(struct sc_writer *w, const struct sc_object *o)
{
	w->text(w, o->u.triangle.smooth ? "smooth_triangle { " : "triangle { ");
	for (int i = 0; i < 3; i++) {
		w->vec3(w, o->u.triangle.v[i]);
		if (o->u.triangle.smooth) {
			w->text(w, ", ");
			w->vec3(w, o->u.triangle.n[i]);
		}
		if (i < 2)
			w->text(w, ", ");
	}
	w->end_line(w);
	w->nest(w, 1);
}

/* A triangle small for its distance from the origin stays an analytic
 * item (in double) instead of joining the world BVH as float corners. */
static bool triangle_own_item(const struct sc_object *o)
{
	struct aabb b = aabb_empty();
	for (int k = 0; k < 3; k++)
		b = aabb_add_point(b, o->has_xf ?
			xf_point(&o->xf.fwd, o->u.triangle.v[k]) :
			o->u.triangle.v[k]);
	return b.lo.x <= b.hi.x && geom_box_far(b);
}

/* ---------------------------------------------------------- geometry */

static bool triangle_init(struct shape *s, const struct sc_object *o,
			  struct arena *arena)
{
	(void)arena;
	/* world-space corners: the same numbers as any surface of faces */
	for (int k = 0; k < 3; k++) {
		struct vec3 v = o->u.triangle.v[k], n = o->u.triangle.n[k];
		data(s)->v[k] = s->has_xf ? xf_point(&s->xf.fwd, v) : v;
		data(s)->n[k] = s->has_xf ? xf_normal(&s->xf, n) : n;
	}
	data(s)->smooth = o->u.triangle.smooth;
	s->has_xf = false;
	s->xf = xf_identity();
	s->uv_scale = 1;
	const struct vec3 *v = data(s)->v;
	struct vec3 n = v3_cross(v3_sub(v[1], v[0]), v3_sub(v[2], v[0]));
	return v3_dot(n, n) > 0;
}

static bool triangle_intersect(const struct shape *s, const struct geom_ray *r,
			       struct geom_hit *h)
{
	const struct vec3 *v = data(s)->v;
	cs_real t, u, w;
	if (!geom_facet_watertight(r->org, r->dir, v[0], v[1], v[2], r->tmin,
				     r->tmax, &t, &u, &w))
		return false;
	h->t = t;
	h->face = 0;
	geom_facet_fill_hit(v, data(s)->smooth ? data(s)->n : NULL, u,
			  w, h);
	return true;
}

static struct aabb triangle_bounds(const struct shape *s)
{
	struct aabb b = aabb_empty();
	for (int k = 0; k < 3; k++)
		b = aabb_add_point(b, data(s)->v[k]);
	return b;
}

static size_t triangle_nfaces(const struct shape *s)
{
	(void)s;
	return 1;
}

static void triangle_face(const struct shape *s, size_t f, struct vec3 v[3])
{
	(void)f;
	for (int k = 0; k < 3; k++)
		v[k] = data(s)->v[k];
}

static void triangle_face_hit(const struct shape *s, size_t f,
			      const struct vec3 v[3], cs_real u, cs_real w,
			      struct geom_hit *h)
{
	(void)f;
	geom_facet_fill_hit(v, data(s)->smooth ? data(s)->n : NULL, u, w, h);
}

static const struct shape_ops triangle_shape = {
	.init = triangle_init,
	.intersect = triangle_intersect,
	.bounds = triangle_bounds,
	.nfaces = triangle_nfaces,
	.face = triangle_face,
	.face_hit = triangle_face_hit,
};

const struct sc_kind triangle_kind = {
	.name = "triangle",
	.kind = OBJ_TRIANGLE,
	.read = triangle_read,
	.extent = triangle_extent,
	.dump = triangle_dump,
	.export_pov = triangle_export,
	.own_item = triangle_own_item,
	.shape = &triangle_shape,
};

const struct sc_kind smooth_triangle_kind = {
	.name = "smooth_triangle",
	.kind = OBJ_TRIANGLE,
	.read = smooth_triangle_read,
	.extent = triangle_extent,
	.dump = triangle_dump,
	.export_pov = triangle_export,
	.own_item = triangle_own_item,
	.shape = &triangle_shape,
};
