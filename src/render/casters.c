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
#include "render/beams.h"
#include "render/casters.h"
#include "render/mesh_atlas.h"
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

/* Whether convex leaf o is seen from inside by some light (a light in its
 * box, conservatively), where its surface is a concave mirror. */
static bool light_inside(const struct sc_scene *scene,
			 const struct sc_object *o)
{
	struct aabb b = sc_object_bounds(o);
	for (size_t i = 0; i < scene->nlights; i++) {
		struct vec3 p = scene->lights[i].location;
		if (p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y &&
		    p.y <= b.hi.y && p.z >= b.lo.z && p.z <= b.hi.z)
			return true;
	}
	return false;
}

/*
 * Whether mirror leaf o can make light converge: only then does the
 * light it reflects onto a receiver exceed that receiver's share of the
 * mirror's own direct light, which is what makes a caustic worth a pass.
 * Flat faces (box, plane, disc, polygon, flat triangle) keep a wavefront's
 * divergence; a convex solid (sphere, closed cylinder or cone, under any
 * transform, as affine maps keep convexity) spreads it, its virtual focus
 * inside it.  Either adds at most the mirror's reflectance times the
 * light's direct irradiance, and for a sphere of radius r, d away, only
 * about (r / 2d)^2 of that.  A convex leaf turned inside out (flipped: an
 * inverse, a difference's subtracted part) or with a light inside is a
 * concave mirror; every other kind may have concave parts.
 */
static bool mirror_may_focus(const struct sc_scene *scene,
			     const struct sc_object *o, bool flipped)
{
	switch (o->kind) {
	case OBJ_BOX: case OBJ_PLANE: case OBJ_DISC: case OBJ_POLYGON:
		return false;
	case OBJ_TRIANGLE:	/* interpolated normals bend like a curve */
		return o->u.triangle.smooth;
	case OBJ_SPHERE:
		break;
	case OBJ_CYLINDER:
		if (o->u.cylinder.open)
			return true;
		break;
	case OBJ_CONE:
		if (o->u.cone.open)
			return true;
		break;
	default:
		return true;
	}
	return flipped || light_inside(scene, o);
}

bool casters_is_caster(const struct sc_scene *scene,
		       const struct sc_object *o, bool flipped)
{
	if (sc_refracts(o))
		return true;
	return sc_is_specular(o) && mirror_may_focus(scene, o, flipped);
}

/* inherited: a CSG above o is a target, with multiplier mult; flipped:
 * o's surface is turned inside out (mirror_may_focus). */
static void collect_casters(struct casters *c, const struct sc_scene *scene,
			    const struct sc_object *o, bool targets_only,
			    bool inherited, double mult, bool flipped)
{
	bool target = inherited || o->photons.target;
	if (o->photons.target && o->photons.spacing_mult > 0)
		mult = o->photons.spacing_mult;
	flipped ^= o->inverse;
	if (sc_is_csg(o)) {
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			collect_casters(c, scene, o->u.csg.children[i],
					targets_only, target, mult,
					flipped ^ (o->kind == OBJ_DIFFERENCE &&
						   i > 0));
		return;
	}
	if (targets_only ? target : casters_is_caster(scene, o, flipped)) {
		int g = group_of(c, mult);
		add_caster(c, o, g);
		add_bound(c, sc_object_bounds(o), g);
	}
}

/* Whether some leaf under o that is not a caster has a diffuse finish
 * (or none, which is POV-Ray's diffuse 0.6): a receiver of the light
 * pass. */
static bool has_receiver(const struct casters *c, const struct sc_object *o)
{
	if (sc_is_csg(o)) {
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			if (has_receiver(c, o->u.csg.children[i]))
				return true;
		return false;
	}
	if (find(c, o) != TABLE_NONE)
		return false;
	const struct sc_texture *tex = o->texture;
	return !tex || !tex->finish || tex->finish->diffuse > 0;
}

static bool is_caster(const void *ctx, const struct sc_object *o)
{
	return find(ctx, o) != TABLE_NONE;
}

void casters_find(const struct sc_scene *scene, struct casters *c)
{
	memset(c, 0, sizeof *c);
	table_init(&c->index);
	bool targets = false;
	for (size_t i = 0; i < scene->nobjects; i++)
		targets |= sc_any_photon_target(scene->objects[i]);
	for (size_t i = 0; i < scene->nobjects; i++)
		collect_casters(c, scene, scene->objects[i], targets, false, 1,
				false);
	bool receiver = false;
	for (size_t i = 0; i < scene->nobjects && !receiver; i++)
		receiver = has_receiver(c, scene->objects[i]);
	if (!receiver && !bm_scene_has_media(scene)) {	/* nowhere to put
							 * the power: no pass */
		casters_fini(c);
		memset(c, 0, sizeof *c);
		table_init(&c->index);
		return;
	}
	c->atlases = mesh_atlases_build(scene, is_caster, c);
}

void casters_fini(struct casters *c)
{
	mesh_atlases_free(c->atlases);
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
