/*
 * importance: where the image needs light-pass rays, and how densely
 * (issue 22).  A coarse grid of eye rays follows its specular chains
 * (reflection and refraction, as the eye pass does) to the diffuse
 * surfaces it sees; each such hit asks for a ray spacing of
 * IMP_RAYS_PER_PIXEL per side of the pixel's footprint there and holds
 * for the few footprints around it, in a sparse grid of cells whose side
 * is a power of two of the view unit (viewgrid.h), so that a scaled
 * scene asks for the same rays.  The light pass's pre-pass
 * (caustics_lights.c) asks the map where its probes land: it drops the
 * directions whose light no eye sample sees and shoots the rest no
 * denser than the image asks.  The specular chains of both sides are
 * followed here (imp_follow).
 */
#ifndef CSCENE_IMPORTANCE_H
#define CSCENE_IMPORTANCE_H

#include "cscene.h"

#include "accel/world.h"
#include "base/vec.h"
#include "render/viewgrid.h"
#include "scene/scene.h"

/* Light-pass rays per side of a pixel's footprint on a receiver: 2 puts
 * four splats in every pixel, whose tents join without ripple. */
#define IMP_RAYS_PER_PIXEL 2.0

/* A specular chain's walk (imp_follow).  is_caster NULL: every reflecting
 * or refracting surface bends the chain and every diffuse one receives it
 * (the eye's view); else only casters bend it, and it ends on the first
 * diffuse non-caster (the light pass's rule, wavefront.c). */
struct imp_chain {
	const struct world *w;
	int max_depth;		/* specular events at most */
	cs_real lambda_nm;	/* the wavelength refracted; 0: the nominal index */
	bool reflect, refract;	/* the events followed */
	bool (*is_caster)(const void *ctx, const struct sc_object *o);
	const void *ctx;
	/* a receiver hit h of a chain along dir, after length from its start
	 * and depth events, of path signature sig (surfaces and events) */
	void (*receive)(void *rctx, const struct hit *h, struct vec3 dir,
			double length, int depth, uint64_t sig);
	void *rctx;
};

/* Follows ray r's chain: receive is called for each receiver hit with
 * depth >= min_depth (the light pass's direct hits are no caustics).
 * Branches weaker than IMP_MIN_WEIGHT of the ray are dropped. */
#define IMP_MIN_WEIGHT 1e-2
void imp_follow(const struct imp_chain *c, struct ray r, int min_depth);

struct imp_map;

/* The importance of scene's camera through view, its chains max_depth
 * deep.  NULL when the camera sees no diffuse surface. */
struct imp_map *imp_build(const struct sc_scene *scene, const struct world *w,
			  const struct vg_view *view, int max_depth);
void imp_free(struct imp_map *m);

/* The receiver ray spacing the image asks for at world point p: the
 * smallest of the eye samples near p; 0 where none is near (unseen). */
double imp_spacing_at(const struct imp_map *m, struct vec3 p);

#endif
