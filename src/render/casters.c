/*
 * casters.c: the caster table.  Casters are kept in the order the scene
 * lists them (an id is an index into that list) and found from an object
 * pointer through base/table, keyed by the pointer's hash_mix64, which
 * is a bijection: the hash is the key.
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "render/casters.h"
#include "scene/query.h"
#include "spectral/optics.h"

static uint64_t object_hash(const struct sc_object *o)
{
	return hash_mix64((uint64_t)(uintptr_t)o);
}

static uint32_t find(const struct casters *c, const struct sc_object *o)
{
	return o ? table_find(&c->index, object_hash(o), NULL, NULL)
		 : TABLE_NONE;
}

int casters_id(const void *ctx, const struct sc_object *o)
{
	uint32_t id = find(ctx, o);
	return id == TABLE_NONE ? -1 : (int)id;
}

int casters_group(const void *ctx, const struct sc_object *o)
{
	const struct casters *c = ctx;
	uint32_t id = find(c, o);
	return id == TABLE_NONE ? -1 : c->list[id].group;
}

/* The group of multiplier m (the last one takes any beyond
 * CASTERS_MAX_GROUPS). */
static int group_of(struct casters *c, double m)
{
	for (int g = 0; g < c->ngroups; g++)
		if (c->mult[g] == m)
			return g;
	if (c->ngroups == CASTERS_MAX_GROUPS)
		return CASTERS_MAX_GROUPS - 1;
	c->mult[c->ngroups] = m;
	return c->ngroups++;
}

static void add_caster(struct casters *c, const struct sc_object *o,
		       int group)
{
	if (table_insert(&c->index, object_hash(o), NULL, NULL,
			 (uint32_t)c->n) != TABLE_NONE)
		return;
	CS_GROW(c->list, c->cap, c->n + 1);
	c->list[c->n++] = (struct caster){ o, group };
	if (o->interior && optics_is_dispersive(o->interior))
		c->dispersive = true;
}

static void add_bound(struct casters *c, struct aabb b, int group)
{
	CS_GROW(c->bounds, c->cap_bounds, c->nbounds + 1);
	CS_GROW(c->bound_group, c->cap_bound_group, c->nbounds + 1);
	c->bound_group[c->nbounds] = group;
	struct itembuf_bound *bd = &c->bounds[c->nbounds++];
	if (!sc_bounds_finite(b)) {
		*bd = (struct itembuf_bound){ v3(0, 0, 0), HUGE_VAL };
		return;
	}
	bd->centre = v3_scale(v3_add(b.lo, b.hi), 0.5);
	bd->radius = 0.5 * v3_length(v3_sub(b.hi, b.lo));
}

/* inherited: a CSG above o is a target, with multiplier mult. */
static void collect_casters(struct casters *c, const struct sc_object *o,
			    bool targets_only, bool inherited, double mult)
{
	bool target = inherited || o->photons.target;
	if (o->photons.target && o->photons.spacing_mult > 0)
		mult = o->photons.spacing_mult;
	if (sc_is_csg(o)) {
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			collect_casters(c, o->u.csg.children[i], targets_only,
					target, mult);
		return;
	}
	if (targets_only ? target : sc_is_specular(o)) {
		int g = group_of(c, mult);
		add_caster(c, o, g);
		add_bound(c, sc_object_bounds(o), g);
	}
}

void casters_find(const struct sc_scene *scene, struct casters *c)
{
	memset(c, 0, sizeof *c);
	table_init(&c->index);
	bool targets = false;
	for (size_t i = 0; i < scene->nobjects; i++)
		targets |= sc_any_photon_target(scene->objects[i]);
	for (size_t i = 0; i < scene->nobjects; i++)
		collect_casters(c, scene->objects[i], targets, false, 1);
}

void casters_fini(struct casters *c)
{
	table_fini(&c->index);
	cs_free(c->list);
	cs_free(c->bounds);
	cs_free(c->bound_group);
}

struct aabb casters_scene_box(const struct sc_scene *scene)
{
	struct aabb b = aabb_empty();
	for (size_t i = 0; i < scene->nobjects; i++) {
		struct aabb o = sc_object_bounds(scene->objects[i]);
		if (sc_bounds_finite(o))
			b = aabb_union(b, o);
	}
	return b;
}

/* Centre of the casters' bounded boxes, toward which an orient area
 * light turns (the eye pass turns it toward each point it lights). */
bool casters_centre(const struct casters *c, struct vec3 *centre)
{
	struct aabb b = aabb_empty();
	for (size_t i = 0; i < c->nbounds; i++)
		if (isfinite(c->bounds[i].radius))
			b = aabb_union(b, aabb_around(c->bounds[i].centre,
						 c->bounds[i].radius));
	*centre = v3_scale(v3_add(b.lo, b.hi), 0.5);
	return sc_bounds_finite(b);
}
