/*
 * geom: the primitives of the scene, each intersected analytically (no
 * tessellation anywhere: curved surfaces are exact, so no facet can show
 * in a caustic), their inside tests and bounds, and CSG built on those.
 * Each kind of primitive is one file here, reached through its row in
 * kinds.c (scene/kind.h) and its struct shape_ops below; accel/world.c
 * turns scene objects into shapes and puts them under the BVH, and this
 * stage knows nothing of the BVH (a surface of faces that needs a BVH of
 * its own gets it from accel, and holds it here only as an opaque
 * pointer in its data).
 *
 * Every shape lives in its own space with a transform to world space.  A
 * world ray goes to shape space with the inverse and its direction is not
 * renormalised, so t is the same in both spaces; normals come back with the
 * inverse transpose.  The operations of a kind work in shape space;
 * shape_intersect and shape_inside take world rays and points.
 *
 * intersect finds the closest hit with t strictly inside (tmin, tmax).
 * "Strictly" matters: CSG walks all the hits along a ray by asking again
 * from the last t found.  Shading data is made only for the hit that is
 * shaded: intersect leaves the chart to chart (keeping what it needs in
 * h->local), and a hit goes to world space only when it is the closest
 * (shape_intersect_local, shape_hit_finish, shape_hit_chart: the BVH tries
 * many candidates, shadow rays want none of it); a kind may leave the rest
 * of its hit (normal, point) to finish too.
 */
#ifndef CSCENE_GEOM_H
#define CSCENE_GEOM_H

#include "cscene.h"

#include <stddef.h>

#include "base/alloc.h"
#include "base/vec.h"
#include "base/xform.h"
#include "scene/kind.h"
#include "scene/scene.h"

/* CSG_CLIP: POV-Ray's clipped_by, two children: the object, and what
 * clips it (whose surface is never kept). */
enum csg_op { CSG_UNION, CSG_MERGE, CSG_INTERSECTION, CSG_DIFFERENCE,
	      CSG_CLIP };

/* A ray in shape space; t is shared with the world ray. */
struct geom_ray {
	struct vec3 org, dir;
	cs_real tmin, tmax;
};

struct shape;

struct geom_hit {
	cs_real t;
	/* Shape space from the primitive functions, world space after
	 * shape_intersect.  p is recomputed on the surface (not org + t*dir)
	 * so that its error is relative to its own size, which is what
	 * world_offset_origin assumes. */
	struct vec3 p;
	struct vec3 n;		/* outward geometric normal, any length */
	struct vec3 ns;		/* shading normal, any length; zero: same as n */
	struct vec2 uv;		/* chart coordinates, shape-space lengths */
	struct vec3 local;	/* shape space: what NAME_chart needs */
	uint32_t face;		/* which face, as the kind numbers them */
	const struct shape *leaf;	/* the primitive hit (set by shape_*) */
};

/* One 2D cubic piece of a spline outline (spline.c):
 * x(s) = ((a.x s + b.x) s + c.x) s + d.x, likewise y, for s in [0, 1]. */
struct spline_seg {
	struct vec2 a, b, c, d;
	struct vec2 lo, hi;	/* bounds of the piece */
	cs_real orient;		/* +1: (y', -x') points out of the fill */
};

/* What a kind of primitive does, in shape space (see the head comment).
 * A NULL operation means what its comment says. */
struct shape_ops {
	/* Precomputes s's data from o (shape_init_common has run); false:
	 * degenerate, no surface.  Arrays go in arena. */
	bool (*init)(struct shape *s, const struct sc_object *o,
		     struct arena *arena);
	bool (*intersect)(const struct shape *s, const struct geom_ray *r,
			  struct geom_hit *h);
	/* the rest of the kept hit (normal, point); NULL: intersect did it */
	void (*finish)(const struct shape *s, struct geom_hit *h);
	/* chart in shape-space lengths; NULL: intersect left it in h->uv */
	struct vec2 (*chart)(const struct shape *s, const struct geom_hit *h);
	/* POV-Ray's uv_mapping coordinates (its UVCoord) of a finished hit;
	 * NULL: the world point's x and y, POV-Ray's default */
	struct vec2 (*uv)(const struct shape *s, const struct geom_hit *h);
	/* point in the solid; NULL: a surface that encloses nothing */
	bool (*inside)(const struct shape *s, struct vec3 p);
	/* shape-space box; NULL: unbounded */
	struct aabb (*bounds)(const struct shape *s);
	/* the world box under a transform; NULL: bounds, transformed */
	struct aabb (*world_bounds)(const struct shape *s);
	/* the magnitude of the shape-space numbers a hit point is computed
	 * from; NULL: the largest coordinate of bounds (0 without) */
	cs_real (*magnitude)(const struct shape *s);
	/* Surfaces made of triangles, whose faces may join
	 * the world's BVH: how many, face f's world-space corners, a hit on
	 * it at barycentrics (u, w) of corners v as stored (world space,
	 * with normals and chart), and its texture (NULL: the object's). */
	size_t (*nfaces)(const struct shape *s);
	void (*face)(const struct shape *s, size_t f, struct vec3 v[3]);
	void (*face_hit)(const struct shape *s, size_t f,
			 const struct vec3 v[3], cs_real u, cs_real w,
			 struct geom_hit *h);
	const struct sc_texture *(*face_texture)(const struct shape *s,
						 size_t f);
};

/* Points of a block's list closer than this on every axis are the same
 * (POV-Ray's EPSILON): what closes an outline. */
#define GEOM_SAME_POINT 1e-10

/* Room for any kind's own data (its file defines the struct and checks
 * that it fits). */
#define SHAPE_DATA_BYTES 160

struct shape {
	const struct shape_ops *ops;	/* NULL for CSG */
	bool csg;		/* a CSG node (u.csg) */
	bool inverse;		/* inside and outside swapped, normals flipped */
	bool has_xf;		/* false: shape space is world space */
	bool no_shadow;		/* effective flag (inherited from unions) */
	const struct sc_object *obj;	/* the scene object (texture, interior) */
	uint32_t id;		/* the world's primitive id */
	struct xform xf;	/* shape space -> world */
	cs_real uv_scale;	/* world length per shape-space length */
	union {
		struct {
			enum csg_op op;
			struct shape **children;
			size_t nchildren;
		} csg;
		/* the kind's data, through shape_data */
		_Alignas(max_align_t) unsigned char data[SHAPE_DATA_BYTES];
	} u;
};

/* A kind's data in s (shapes live in arenas: allocated storage, whose
 * bytes take the type they are written with). */
static inline void *shape_data(const struct shape *s)
{
	return (void *)s->u.data;
}

/* ------------------------------------------------------ world-space API */

/* Closest hit of the world ray (org, dir) with t in (tmin, tmax): h in
 * world space with unit outward normals and chart, h->leaf the primitive
 * hit.  The same as the three steps below. */
bool shape_intersect(const struct shape *s, const struct geom_ray *ray,
		     struct geom_hit *h);
/* The hit alone: t, and the rest in shape space for shape_hit_finish (CSG:
 * finished already, from its kept child). */
bool shape_intersect_local(const struct shape *s, const struct geom_ray *ray,
			   struct geom_hit *h);
/* A hit of shape_intersect_local on s to world space, unit normals, leaf
 * set: all of shape_intersect but the chart. */
void shape_hit_finish(const struct shape *s, struct geom_hit *h);
/* The chart of a finished hit, h->uv in world lengths. */
void shape_hit_chart(struct geom_hit *h);
/* The angle of p about the y axis from +x towards +z, in turns [0, 1)
 * (POV-Ray's UVCoord longitude, acos-based as its code is); 0 on the
 * axis. */
cs_real geom_turns_about_y(struct vec3 p);
/* POV-Ray's uv_mapping coordinates of the finished hit h (ops->uv). */
struct vec2 shape_uv(const struct geom_hit *h);
/* Whether world point p is inside the solid (inverse applied). */
bool shape_inside(const struct shape *s, struct vec3 p);
/* World-space bounds; false: unbounded (an unbounded kind, inverse, ...). */
bool shape_bounds(const struct shape *s, struct aabb *out);
/* Sets the fields every shape has from obj; the kind's init does the rest. */
void shape_init_common(struct shape *s, const struct shape_ops *ops,
		       const struct sc_object *obj);
/* Makes s a CSG node for obj with no children yet. */
void shape_init_csg(struct shape *s, enum csg_op op,
		    const struct sc_object *obj);
/* Makes s a shape for primitive obj through its kind's row, in arena;
 * false when the object is degenerate and has no surface.  A surface of
 * faces made so is its faces only, as the world BVH takes them;
 * accel/mesh_bvh.h gives one its own BVH. */
bool shape_init_primitive(struct shape *s, const struct sc_object *obj,
			  struct arena *arena);
/* Whether s is a sphere in world space (no transform, not inverse), and
 * then its centre and radius: the world BVH intersects those itself
 * (accel/bvh.h), as sphere.c does. */
bool shape_world_sphere(const struct shape *s, struct vec3 *centre,
			cs_real *radius);
/* The unfinished hit shape_intersect_local gives for such a sphere at
 * root t of the ray (org, dir), made from the root the BVH found for it
 * (the same operations, so the same bits) instead of solving again. */
void shape_world_sphere_hit(const struct shape *s, struct vec3 org,
			    struct vec3 dir, cs_real t, struct geom_hit *h);
/* Whether a box is small for its distance from the origin (its centre
 * more than 8 half sizes away): world-space float corners would quantise
 * what it holds, so the world keeps such a surface of faces apart. */
bool geom_box_far(struct aabb b);
/* Boxes for the kinds' extents: a circle of radius r about c with unit
 * normal n; the discs at the ends a, b of an axis; points p[0..n). */
struct aabb geom_circle_box(struct vec3 c, struct vec3 n, cs_real r);
struct aabb geom_capped_box(struct vec3 a, struct vec3 b, cs_real ra,
			    cs_real rb);
struct aabb geom_points_box(const struct vec3 *p, size_t n);
/* An orthonormal basis e1, e2 of the plane with unit normal n. */
void geom_basis(struct vec3 n, struct vec3 *e1, struct vec3 *e2);
/* Composes a canonical frame (frame space -> object space) before obj's
 * transform. */
void shape_set_frame(struct shape *s, const struct xform *frame);

/* --------------------------------------------------- shared by kinds */

/* An orthonormal frame with z along axis from base: frame -> object
 * (for kinds solved about an axis). */
struct xform geom_axis_frame(struct vec3 base, struct vec3 axis_unit);

/* Roots t (ascending, at most four) of the ray (org, dir) with the torus
 * of major radius R and minor r about the y axis through the origin, both
 * branches of its quartic (a spindle torus's inner lemon too): torus.c's
 * well-conditioned solve.  They do not depend on tmin and tmax, so asking
 * again from a root skips it. */
int geom_torus_roots(cs_real R, cs_real r, struct vec3 org, struct vec3 dir,
		     cs_real *t);

/* Woop, Benthin and Wald's watertight test (JCGT 2013) in double on the
 * corners a, b, c: t in (tmin, tmax) and barycentrics of b and c; every
 * face of every surface of faces goes through it (facet.c). */
bool geom_facet_watertight(struct vec3 org, struct vec3 dir, struct vec3 a,
			     struct vec3 b, struct vec3 c, cs_real tmin,
			     cs_real tmax, cs_real *t, cs_real *u, cs_real *v);
/* Point, normals and chart (world space) of a hit at barycentrics (u, w)
 * of corners v; normals: corner normals of a smooth face, or NULL. */
void geom_facet_fill_hit(const struct vec3 v[3], const struct vec3 *normals,
		       cs_real u, cs_real w, struct geom_hit *h);

/* spline.c: POV-Ray's linear, quadratic, cubic (Catmull-Rom) and bezier
 * splines as cubic pieces.  A profile: consecutive pieces.  An outline:
 * closed sub-outlines, each ending where a point repeats its first point.
 * Returns the number of pieces written to segs (room for npoints). */
size_t spline_profile_segments(enum sc_spline_kind kind, const struct vec2 *p,
			       size_t npoints, struct spline_seg *segs);
size_t spline_outline_segments(enum sc_spline_kind kind, const struct vec2 *p,
			       size_t npoints, struct spline_seg *segs);
struct vec2 spline_at(const struct spline_seg *g, cs_real s);
struct vec2 spline_tangent(const struct spline_seg *g, cs_real s);
/* Even-odd test of q against the closed outline segs[0..n). */
bool spline_encloses(const struct spline_seg *segs, size_t n, struct vec2 q);
/* Sets each piece's orient from the even-odd fill. */
void spline_orient(struct spline_seg *segs, size_t n);
/* The 2D box holding the n segments' own boxes. */
void spline_bounds(const struct spline_seg *segs, size_t n, struct vec2 *lo,
		   struct vec2 *hi);

/* The keyword of a spline kind ("cubic_spline"), for dumps and exports. */
const char *spline_keyword(enum sc_spline_kind kind);
/* Points one per line, in the writer's numbers, each after prefix and
 * all but the last before sep. */
void spline_write_points(struct sc_writer *w, const char *prefix,
			 const struct vec2 *p, size_t n, const char *sep);
/* Reading a block's spline: one spline keyword if the next item is one
 * (then *kind is set); POV-Ray's point count checks (errors "BLOCK: ..."
 * at mark at); n 2-D points with room for one more, in the scene arena. */
bool spline_read_kind(struct sc_reader *r, enum sc_spline_kind *kind);
void spline_check_count(struct sc_reader *r, const char *block, size_t at,
			enum sc_spline_kind kind, int n, const int min[3]);
struct vec2 *spline_read_points(struct sc_reader *r, int n);
/* A conservative box of a (radius, height) profile revolved about y: its
 * splines may bulge past their points, hence a margin of a quarter of
 * its radius and height. */
struct aabb spline_profile_reach(const struct vec2 *p, size_t n);

/* csg.c */
bool csg_intersect(const struct shape *s, const struct geom_ray *r,
		   struct geom_hit *h);
bool csg_inside(const struct shape *s, struct vec3 p);
bool csg_bounds(const struct shape *s, struct aabb *out);

/* container.c: contained_by { box | sphere } (struct sc_container):
 * read from the block's items (after its enter), written, its box,
 * whether it holds p, and the ray's span [*t0, *t1] in it with its
 * outward normals there (false: the ray misses it). */
void container_read(struct sc_reader *r, struct sc_container *c);
void container_write(struct sc_writer *w, const struct sc_container *c);
struct aabb container_box(const struct sc_container *c);
bool container_holds(const struct sc_container *c, struct vec3 p);
bool container_span(const struct sc_container *c, const struct geom_ray *r,
		    cs_real *t0, cs_real *t1, struct vec3 *n0, struct vec3 *n1);

/* height_fn.c: height_field { function W, H { F } }: when the next item
 * is such a function, its heights and size into o, and true. */
bool height_fn_read(struct sc_reader *r, struct sc_object *o);

/* poly.c: roots of c[0] + c[1] x + ... + c[n] x^n in [lo, hi], ascending;
 * returns how many (at most n).  n <= POLY_ROOTS_MAX_DEGREE (a spline
 * sphere_sweep's tangency polynomial is of degree 10); POLY_MAX_DEGREE is
 * the highest order of a poly object. */
#define POLY_MAX_DEGREE 6
#define POLY_ROOTS_MAX_DEGREE 10
int poly_roots(const cs_real *c, int n, cs_real lo, cs_real hi,
	       cs_real *roots);
cs_real poly_eval(const cs_real *c, int n, cs_real x);

#endif
