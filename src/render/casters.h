/*
 * casters: the objects the light pass shoots at (the rule is caustics.h's:
 * the photons { target } objects when there are any, else the refracting
 * ones and the mirrors that may focus light), each with a stable id, its spacing group and a bounding sphere
 * for the item buffers.  Found once per pass, read by every thread.
 */
#ifndef CSCENE_CASTERS_H
#define CSCENE_CASTERS_H

#include "cscene.h"

#include "base/table.h"
#include "base/vec.h"
#include "render/itembuf.h"
#include "scene/scene.h"

/* Casters with different photons { target M } multipliers are shot as
 * separate wavefronts, each at its own density (1 / M^2 of the light's):
 * groups, one per distinct multiplier. */
#define CASTERS_MAX_GROUPS 16

struct caster {
	const struct sc_object *obj;
	int group;		/* index of its spacing multiplier */
};

struct casters {
	struct caster *list;	/* by id: scene order */
	size_t n, cap;
	struct table index;	/* object -> id */
	bool dispersive;	/* some caster's index varies with lambda */
	/* one sphere per leaf found (a leaf met twice has two) */
	struct itembuf_bound *bounds;
	int *bound_group;
	size_t nbounds, cap_bounds, cap_bound_group;
	double mult[CASTERS_MAX_GROUPS];
	int ngroups;
	/* the receiving meshes' charts (mesh_atlas.h); NULL: none */
	struct mesh_atlases *atlases;
};

/* Whether leaf o is a caster in a scene without photons { target }: it
 * refracts, or it is a mirror that may focus light (casters.c; flipped:
 * its surface is turned inside out by inverse or a difference). */
bool casters_is_caster(const struct sc_scene *scene,
		       const struct sc_object *o, bool flipped);

/* Fills c with the casters of the scene (c need not be initialised);
 * casters_fini frees it. */
void casters_find(const struct sc_scene *scene, struct casters *c);
void casters_fini(struct casters *c);

/* The id of caster o, or -1: not a caster (o NULL neither).  ctx is the
 * struct casters, as struct lp_scene's callbacks have it. */
int casters_id(const void *ctx, const struct sc_object *o);
/* The spacing group of caster o, or -1. */
int casters_group(const void *ctx, const struct sc_object *o);

/* Centre of the casters' bounded boxes; false when they have none. */
bool casters_centre(const struct casters *c, struct vec3 *centre);

/* The box around the scene's bounded objects, to which an unbounded
 * caster is cut. */
struct aabb casters_scene_box(const struct sc_scene *scene);

#endif
