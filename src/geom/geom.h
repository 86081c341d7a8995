/*
 * geom: the primitives of the scene, each intersected analytically (no
 * tessellation anywhere: spheres, tori, lathes and sors are exact surfaces,
 * so no facet can show in a caustic), their inside tests and bounds, and CSG
 * built on those.  world.c turns scene objects into shapes and puts them
 * under the BVH; this stage knows nothing of the BVH's node layout.
 *
 * Every shape lives in its own space with a transform to world space.  A
 * world ray goes to shape space with the inverse and its direction is not
 * renormalised, so t is the same in both spaces; normals come back with the
 * inverse transpose.  Primitive functions (sphere_intersect, ...) work in
 * shape space; shape_intersect and shape_inside take world rays and points.
 *
 * Each primitive file provides NAME_init (precompute from the scene object;
 * false: degenerate, skip it), NAME_intersect (closest hit with t strictly
 * inside (tmin, tmax), in shape space), NAME_inside (point-in-solid, shape
 * space) and NAME_bounds (shape-space box).  "Strictly" matters: CSG walks
 * all the hits along a ray by asking again from the last t found.
 *
 * Shading data is made only for the hit that is shaded: NAME_intersect
 * leaves the chart to NAME_chart (it keeps what the chart needs in
 * h->local), and a hit goes to world space only when it is the closest
 * (shape_intersect_local, shape_hit_finish, shape_hit_chart: the BVH tries
 * many candidates, shadow rays want none of it); spheres and boxes leave
 * the rest of their hit (root, clamp) to NAME_finish too.  Triangles and
 * meshes still make their chart in NAME_intersect.
 */
#ifndef CSCENE_GEOM_H
#define CSCENE_GEOM_H

#include "cscene.h"

#include "base/alloc.h"
#include "base/vec.h"
#include "base/xform.h"
#include "scene/scene.h"

struct bvh;

enum shape_kind {
	SHAPE_SPHERE, SHAPE_BOX, SHAPE_PLANE, SHAPE_CYLINDER, SHAPE_CONE,
	SHAPE_DISC, SHAPE_TORUS, SHAPE_TRIANGLE, SHAPE_POLYGON, SHAPE_MESH,
	SHAPE_PRISM, SHAPE_LATHE, SHAPE_SOR, SHAPE_CSG,
};

enum csg_op { CSG_UNION, CSG_MERGE, CSG_INTERSECTION, CSG_DIFFERENCE };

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
	uint32_t face;		/* which face (box 0..5, mesh triangle, ...) */
	const struct shape *leaf;	/* the primitive hit (set by shape_*) */
};

/* One 2D cubic piece of a prism or lathe outline:
 * x(s) = ((a.x s + b.x) s + c.x) s + d.x, likewise y, for s in [0, 1]. */
struct spline_seg {
	struct vec2 a, b, c, d;
	struct vec2 lo, hi;	/* bounds of the piece */
	cs_real orient;		/* +1: (y', -x') points out of the fill */
};

/* One sor piece: r^2 = ((a u + b) u + c) u + d with u = y - y0, y0..y1. */
struct sor_seg {
	cs_real a, b, c, d, y0, y1, rmax;
};

struct shape {
	enum shape_kind kind;
	bool inverse;		/* inside and outside swapped, normals flipped */
	bool has_xf;		/* false: shape space is world space */
	bool no_shadow;		/* effective flag (inherited from unions) */
	const struct sc_object *obj;	/* the scene object (texture, interior) */
	uint32_t id;		/* the world's primitive id */
	struct xform xf;	/* shape space -> world */
	cs_real uv_scale;	/* world length per shape-space length */
	union {
		struct { struct vec3 centre; cs_real radius; } sphere;
		struct { struct vec3 lo, hi; } box;
		struct { struct vec3 normal; cs_real d; } plane;	/* unit */
		/* cylinder and cone: axis z from 0 to len (the frame is in xf) */
		struct { cs_real len, r0, r1; bool open; } cone;
		struct { cs_real radius, hole; } disc;	/* plane z = 0, normal +z */
		struct { cs_real major, minor; } torus;
		/* world-space corners and normals (shape space is world) */
		struct { struct vec3 v[3], n[3]; bool smooth; } triangle;
		struct {
			struct vec3 origin, e1, e2, normal;	/* plane frame */
			struct vec2 *pts;	/* edges pts[2k] -> pts[2k+1] */
			size_t nedges;
			struct vec2 lo, hi;
		} polygon;
		struct {
			const struct sc_mesh *mesh;
			struct bvh *bvh;	/* own BVH (solids, CSG, far); else NULL */
			uint32_t first_tri;	/* flattened: first world triangle */
			bool solid;		/* inside_vector given */
			uint8_t *flip;		/* solid: face normal points in */
			struct vec3 inside_dir;	/* world space */
			/* own BVH of a far mesh (mesh_far): its corners are
			 * stored less this (the centre of the mesh's box), so
			 * that it keeps float precision of its size; else
			 * zero */
			struct vec3 centre;
		} mesh;
		struct {
			struct spline_seg *segs;
			size_t nsegs;
			cs_real h1, h2;
			bool conic, open;
			struct vec2 lo, hi;
		} prism;
		struct {
			struct spline_seg *segs;
			size_t nsegs;
			struct vec2 lo, hi;	/* (r, y) bounds */
		} lathe;
		struct {
			struct sor_seg *segs;
			size_t nsegs;
			cs_real ymin, ymax, rmax, base_r2, cap_r2;
			bool open;
		} sor;
		struct {
			enum csg_op op;
			struct shape **children;
			size_t nchildren;
		} csg;
	} u;
};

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
/* Whether world point p is inside the solid (inverse applied). */
bool shape_inside(const struct shape *s, struct vec3 p);
/* World-space bounds; false: unbounded (planes, inverse, ...). */
bool shape_bounds(const struct shape *s, struct aabb *out);
/* Sets the fields every shape has from obj; the kind's init does the rest. */
void shape_init_common(struct shape *s, enum shape_kind kind,
		       const struct sc_object *obj);
/* Makes s a shape for obj (any kind but CSG and mesh), in arena; false
 * when the object is degenerate and has no surface. */
bool shape_init_primitive(struct shape *s, const struct sc_object *obj,
			  struct arena *arena);
/* An orthonormal basis e1, e2 of the plane with unit normal n. */
void geom_basis(struct vec3 n, struct vec3 *e1, struct vec3 *e2);
/* Composes a canonical frame (frame space -> object space) before obj's
 * transform. */
void shape_set_frame(struct shape *s, const struct xform *frame);

/* --------------------------------------------------------- primitives */

bool sphere_init(struct shape *s, const struct sc_object *o);
bool sphere_intersect(const struct shape *s, const struct geom_ray *r,
		      struct geom_hit *h);
bool sphere_inside(const struct shape *s, struct vec3 p);
struct aabb sphere_bounds(const struct shape *s);
struct vec2 sphere_chart(const struct shape *s, const struct geom_hit *h);
void sphere_finish(const struct shape *s, struct geom_hit *h);

bool box_init(struct shape *s, const struct sc_object *o);
bool box_intersect(const struct shape *s, const struct geom_ray *r,
		   struct geom_hit *h);
bool box_inside(const struct shape *s, struct vec3 p);
struct aabb box_bounds(const struct shape *s);
struct vec2 box_chart(const struct shape *s, const struct geom_hit *h);
void box_finish(const struct shape *s, struct geom_hit *h);

bool plane_init(struct shape *s, const struct sc_object *o);
bool plane_intersect(const struct shape *s, const struct geom_ray *r,
		     struct geom_hit *h);
bool plane_inside(const struct shape *s, struct vec3 p);
struct vec2 plane_chart(const struct shape *s, const struct geom_hit *h);

/* cylinder.c: a cylinder is a cone with equal radii, in the same frame */
bool cylinder_init(struct shape *s, const struct sc_object *o);
bool cone_init(struct shape *s, const struct sc_object *o);
bool cone_intersect(const struct shape *s, const struct geom_ray *r,
		    struct geom_hit *h);
bool cone_inside(const struct shape *s, struct vec3 p);
struct aabb cone_bounds(const struct shape *s);
struct vec2 cone_chart(const struct shape *s, const struct geom_hit *h);
/* An orthonormal frame with z along axis from base: frame -> object. */
struct xform cone_frame(struct vec3 base, struct vec3 axis_unit);

bool disc_init(struct shape *s, const struct sc_object *o);
bool disc_intersect(const struct shape *s, const struct geom_ray *r,
		    struct geom_hit *h);
bool disc_inside(const struct shape *s, struct vec3 p);
struct aabb disc_bounds(const struct shape *s);
struct vec2 disc_chart(const struct shape *s, const struct geom_hit *h);

bool torus_init(struct shape *s, const struct sc_object *o);
bool torus_intersect(const struct shape *s, const struct geom_ray *r,
		     struct geom_hit *h);
bool torus_inside(const struct shape *s, struct vec3 p);
struct aabb torus_bounds(const struct shape *s);
struct vec2 torus_chart(const struct shape *s, const struct geom_hit *h);

/* triangle.c: triangle and smooth_triangle, in world space */
bool triangle_init(struct shape *s, const struct sc_object *o);
bool triangle_intersect(const struct shape *s, const struct geom_ray *r,
			struct geom_hit *h);
struct aabb triangle_bounds(const struct shape *s);
/* Woop, Benthin and Wald's watertight test (JCGT 2013) in double on the
 * corners a, b, c: t in (tmin, tmax) and barycentrics of b and c. */
bool triangle_hit_watertight(struct vec3 org, struct vec3 dir, struct vec3 a,
			     struct vec3 b, struct vec3 c, cs_real tmin,
			     cs_real tmax, cs_real *t, cs_real *u, cs_real *v);

/* Point, normals and chart (world space) of a hit at barycentrics (u, w)
 * of corners v; normals: corner normals of a smooth triangle, or NULL. */
void triangle_fill_hit(const struct vec3 v[3], const struct vec3 *normals,
		       cs_real u, cs_real w, struct geom_hit *h);

bool polygon_init(struct shape *s, const struct sc_object *o,
		  struct arena *arena);
bool polygon_intersect(const struct shape *s, const struct geom_ray *r,
		       struct geom_hit *h);
struct aabb polygon_bounds(const struct shape *s);
struct vec2 polygon_chart(const struct shape *s, const struct geom_hit *h);

/* mesh.c: meshes with their own BVH (solids and CSG children) */
bool mesh_init_own(struct shape *s, const struct sc_object *o,
		   struct arena *arena);
bool mesh_intersect(const struct shape *s, const struct geom_ray *r,
		    struct geom_hit *h);
bool mesh_inside(const struct shape *s, struct vec3 p);
void mesh_fini(struct shape *s);
/* Whether mesh or triangle object o is small for its distance from the
 * origin (its box's centre more than 8 half sizes away): world-space float
 * corners would quantise it, so world.c gives it its own BVH (a mesh, whose
 * corners are then stored relative to its centre) or keeps it analytic (a
 * triangle) instead of flattening it into the world BVH. */
bool mesh_far(const struct sc_object *o);
/* World-space corners of face f of mesh m under xf. */
void mesh_face_corners(const struct sc_mesh *m, const struct xform *xf,
		       bool has_xf, size_t f, struct vec3 v[3]);
/* Fills h (world) for a hit on face f at barycentrics (u, w): normals
 * (outward for solids), smooth normal, point, chart.  v are the corners
 * as stored, less s->u.mesh.centre (which is added back to the point). */
void mesh_face_hit(const struct shape *s, size_t f, const struct vec3 v[3],
		   cs_real u, cs_real w, struct geom_hit *h);
/* The texture of face f (face textures resolved). */
const struct sc_texture *mesh_face_texture(const struct shape *s, size_t f);

bool prism_init(struct shape *s, const struct sc_object *o,
		struct arena *arena);
bool prism_intersect(const struct shape *s, const struct geom_ray *r,
		     struct geom_hit *h);
bool prism_inside(const struct shape *s, struct vec3 p);
struct aabb prism_bounds(const struct shape *s);
struct vec2 prism_chart(const struct shape *s, const struct geom_hit *h);

bool lathe_init(struct shape *s, const struct sc_object *o,
		struct arena *arena);
bool lathe_intersect(const struct shape *s, const struct geom_ray *r,
		     struct geom_hit *h);
bool lathe_inside(const struct shape *s, struct vec3 p);
struct aabb lathe_bounds(const struct shape *s);
struct vec2 lathe_chart(const struct shape *s, const struct geom_hit *h);

bool sor_init(struct shape *s, const struct sc_object *o,
	      struct arena *arena);
bool sor_intersect(const struct shape *s, const struct geom_ray *r,
		   struct geom_hit *h);
bool sor_inside(const struct shape *s, struct vec3 p);
struct aabb sor_bounds(const struct shape *s);
struct vec2 sor_chart(const struct shape *s, const struct geom_hit *h);

/* spline.c: POV-Ray's linear, quadratic, cubic (Catmull-Rom) and bezier
 * splines as cubic pieces.  Lathe: consecutive pieces.  Prism: closed
 * sub-outlines, each ending where a point repeats its first point.
 * Returns the number of pieces written to segs (room for npoints). */
size_t spline_lathe_segments(enum sc_spline_kind kind, const struct vec2 *p,
			     size_t npoints, struct spline_seg *segs);
size_t spline_prism_segments(enum sc_spline_kind kind, const struct vec2 *p,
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

/* csg.c */
bool csg_intersect(const struct shape *s, const struct geom_ray *r,
		   struct geom_hit *h);
bool csg_inside(const struct shape *s, struct vec3 p);
bool csg_bounds(const struct shape *s, struct aabb *out);

/* poly.c: roots of c[0] + c[1] x + ... + c[n] x^n in [lo, hi], ascending;
 * returns how many (at most n).  n <= POLY_MAX_DEGREE. */
#define POLY_MAX_DEGREE 6
int poly_roots(const cs_real *c, int n, cs_real lo, cs_real hi,
	       cs_real *roots);
cs_real poly_eval(const cs_real *c, int n, cs_real x);

#endif
