/*
 * world: the compiled scene the renderer traces against.  world_build
 * flattens the scene's objects into primitives (world-space triangles for
 * meshes, transformed analytic shapes, CSG compounds that classify their
 * children along the ray), puts the bounded ones under the in-house BVH and
 * keeps unbounded ones (planes, inverse objects) aside.
 *
 * Rays are in world space.  A hit reports the outward normal of the solid
 * that was hit (flipped for inverse and for the subtracted part of a
 * difference), so dot(ray.dir, hit.ng) < 0 means the ray enters it.
 */
#ifndef CSCENE_WORLD_H
#define CSCENE_WORLD_H

#include "cscene.h"

#include "base/vec.h"
#include "scene/scene.h"

struct shape;

struct ray {
	struct vec3 org, dir;	/* dir need not be unit length */
	cs_real tmin, tmax;	/* parametric, in units of |dir| */
	cs_real lambda_nm;	/* 0: an RGB ray; else its single wavelength */
};

struct hit {
	cs_real t;
	struct vec3 p;		/* world-space point */
	struct vec3 ng;		/* unit geometric normal, outward */
	struct vec3 ns;		/* unit shading normal (smooth triangles), outward */
	const struct sc_object *obj;	/* leaf object that was hit */
	const struct sc_texture *texture;	/* resolved (mesh face textures) */
	const struct sc_interior *interior;	/* NULL: not a solid with one */
	uint32_t prim_id;	/* index of the primitive: a surface's identity */
	/* Which face of the primitive, as its kind numbers them (the head
	 * comment of geom/KIND.c); a surface of faces gives the triangle's
	 * index (prim_id is then the whole surface); else 0.  A hit on CSG
	 * reports the leaf primitive it is on. */
	uint32_t face;
	/* Chart coordinates of the surface (prim_id, face), in world length
	 * units and roughly isometric, for illumination maps: planar
	 * surfaces use 2D coordinates in their plane (each triangle of a
	 * surface of faces in its own); curved surfaces an angle times radius
	 * and a height or second angle times radius. */
	struct vec2 uv;
	/* The magnitude of the numbers p was computed from (the corners of
	 * the triangle hit, the primitive's extent and its transform), which
	 * its rounding error is relative to: world_hit_origin's scale. */
	cs_real extent;
	/* world_intersect_nochart's: the primitive whose chart is still to
	 * be made by world_hit_chart, and what it needs; NULL: uv is set. */
	const struct shape *chart_leaf;
	struct vec3 chart_local;
	const struct shape *leaf;	/* the primitive hit, for world_hit_uv */
};

struct world_stats {
	size_t nprims, nbounded, nunbounded, ntriangles;
	size_t bvh_nodes, bvh_bytes;
	double build_seconds;
};

struct world;

/* Builds the world for scene (which must outlive it). */
struct world *world_build(const struct sc_scene *scene,
			  struct world_stats *stats);
void world_free(struct world *w);

/* Closest hit with t in (ray->tmin, ray->tmax); fills *h. */
bool world_intersect(const struct world *w, const struct ray *ray,
		     struct hit *h);
/* The same but for the chart: h->uv is made by world_hit_chart, only for
 * the hits that need it (the chart of a curved surface costs as much as
 * finding the hit; shadow walks and most shaded points never ask). */
bool world_intersect_nochart(const struct world *w, const struct ray *ray,
			     struct hit *h);
/* Sets h->uv of a hit of world_intersect_nochart (once; then nothing). */
void world_hit_chart(struct hit *h);
/* POV-Ray's uv coordinates of the hit (uv_mapping; geom's shape_uv). */
struct vec2 world_hit_uv(const struct hit *h);
/* Any hit in (tmin, tmax) by an object that casts shadows. */
bool world_occluded(const struct world *w, const struct ray *ray);
/* The same with an occluder cache (bvh_occluded_cached): *cache starts
 * as WORLD_NO_OCCLUDER, one per light and thread. */
#define WORLD_NO_OCCLUDER 0xffffffffu
bool world_occluded_cached(const struct world *w, const struct ray *ray,
			   uint32_t *cache);
/* Number of solids (objects with an interior) containing p, written to
 * out[0..max) innermost last as far as can be told (by the size of their
 * bounds); used to start eye rays inside water or glass.  For CSG the
 * object given is the leaf whose interior applies at p. */
size_t world_solids_containing(const struct world *w, struct vec3 p,
			       const struct sc_object **out, size_t max);

/* Number of the top-level objects without an interior and not hollow
 * containing p, written to out[0..max): POV-Ray gives every object an
 * interior, so a ray starting in one of these sees no media. */
size_t world_plain_solids_containing(const struct world *w, struct vec3 p,
				     const struct sc_object **out, size_t max);

/* Whether world point p is inside o (its inside test, inverse applied),
 * from a shape built for the question alone: POV-Ray's inside() while
 * the scene is read. */
bool world_object_inside(const struct sc_object *o, struct vec3 p);
/* The shape of o alone, in a world that holds it (world_free frees
 * both); *shape NULL when nothing of o is left (an empty union). */
struct world *world_build_shape(const struct sc_object *o,
				const struct shape **shape);

/* A ray origin just off the surface of hit h on the side that dir points
 * to, robust at every scene scale (Waechter & Binder, RTG ch. 6, adapted to
 * double: hit points are rebuilt on their surfaces, and the step is 2^-32
 * of the larger of p's largest coordinate and h->extent, at least 2^-40;
 * world.c).  Use it with tmin 0. */
struct vec3 world_hit_origin(const struct hit *h, struct vec3 dir);
/* The same for a point p with normal ng known to be exact to a few ulps of
 * its own largest coordinate (not a hit: those need world_hit_origin, as a
 * point near the origin on a huge primitive carries the error of the large
 * numbers it was computed from). */
struct vec3 world_offset_origin(struct vec3 p, struct vec3 ng, struct vec3 dir);

#endif
