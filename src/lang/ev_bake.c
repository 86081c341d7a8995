/*
 * ev_bake.c: from the script's objects to the scene's.  A CSG's transform
 * is composed into every child (children carry world transforms, the CSG
 * node the identity), textures are composed with every transform applied
 * after them and pushed down to children that have none, interiors too,
 * and POV-Ray's Post_Process flags (no_shadow, no_image, no_reflection,
 * photons settings, hollow, double_illuminate) are promoted from parents.
 * An object with no texture anywhere gets the #default texture, untouched
 * by its transforms, as POV-Ray attaches it after parsing.
 */
#include "cscene.h"

#include <assert.h>
#include <string.h>

#include "lang/ev.h"
#include "scene/kind.h"

struct inherit {
	struct xform world;			/* the parent's, to world */
	const struct sc_texture *texture;	/* baked, or NULL */
	const struct sc_texture *interior_texture;	/* baked, or NULL */
	struct sc_interior *interior;
	bool no_shadow, no_image, no_reflection, double_illuminate;
	bool hollow_set, hollow;
	bool refl_set, refr_set;
	struct sc_photons photons;
	int light_group;		/* 0: none */
	bool global_lights;
};

static const struct sc_texture *bake_texture(struct ev *E,
					     const struct sc_texture *t,
					     const struct xform *xf)
{
	return xf_is_identity(xf) ? t : ev_texture_transformed(E, t, xf);
}

static void inherit_flags(struct sc_object *s, const struct ev_object *o,
			  const struct inherit *in)
{
	s->no_shadow |= in->no_shadow;
	s->no_image |= in->no_image;
	s->no_reflection |= in->no_reflection;
	s->double_illuminate |= in->double_illuminate;
	/* the innermost light_group's lights light it */
	if (!s->light_group) {
		s->light_group = in->light_group;
		s->global_lights = in->global_lights;
	}
	if (!o->hollow_set && in->hollow_set)
		s->hollow = in->hollow;
	struct sc_photons *p = &s->photons;
	if (in->photons.target) {
		p->target = true;
		p->spacing_mult = in->photons.spacing_mult;
	}
	p->pass_through |= in->photons.pass_through;
	if (in->refl_set)
		p->reflection = in->photons.reflection;
	if (in->refr_set)
		p->refraction = in->photons.refraction;
	if (!in->photons.collect)
		p->collect = false;
}

/* What s passes on to its children. */
static struct inherit child_inherit(const struct sc_object *s,
				    const struct ev_object *o,
				    const struct inherit *in,
				    const struct xform *world,
				    const struct sc_texture *tex,
				    struct sc_interior *interior)
{
	struct inherit c = *in;
	c.world = *world;
	c.texture = tex;
	c.interior = interior;
	c.no_shadow = s->no_shadow;
	c.no_image = s->no_image;
	c.no_reflection = s->no_reflection;
	c.double_illuminate = s->double_illuminate;
	c.hollow_set = o->hollow_set || in->hollow_set;
	c.hollow = s->hollow;
	c.refl_set = o->refl_set || in->refl_set;
	c.refr_set = o->refr_set || in->refr_set;
	c.photons = s->photons;
	c.light_group = s->light_group;
	c.global_lights = s->global_lights;
	return c;
}

/* The faces' own textures (the kind's face_textures) move with the
 * object as its own texture does. */
static void bake_face_textures(struct ev *E, struct sc_object *s,
			       const struct xform *world)
{
	const struct sc_kind *k = sc_kind_of(s->kind);
	struct sc_texture *const *old;
	size_t n = k && k->face_textures ? k->face_textures(s, &old) : 0;
	if (!n)
		return;
	assert(k->set_face_textures);
	struct sc_texture **t = ARENA_ARRAY(E->perm, struct sc_texture *, n);
	for (size_t i = 0; i < n; i++)
		t[i] = (struct sc_texture *)bake_texture(E, old[i], world);
	k->set_face_textures(s, t);
}

static struct sc_object *bake(struct ev *E, const struct ev_object *o,
			      const struct inherit *in, struct sc_object *into);

/* in_place: o is baked into its own storage, and so is every child its
 * block wrote, which nothing else holds (bench/speed's 40 000 spheres
 * would otherwise each leave a copy of 440 bytes behind). */
static void bake_children(struct ev *E, struct sc_object *s,
			  const struct ev_object *o, const struct inherit *c,
			  bool in_place)
{
	struct sc_object **v = ARENA_ARRAY(E->perm, struct sc_object *,
					   o->nchildren ? o->nchildren : 1);
	for (size_t i = 0; i < o->nchildren; i++) {
		const struct ev_object *k = o->children[i];
		struct sc_object *into = in_place && k->made_in == o
			? &((struct ev_object *)k)->o : NULL;
		v[i] = bake(E, k, c, into);
	}
	s->u.csg.children = v;
	s->u.csg.nchildren = o->nchildren;
	for (size_t i = 0; i < o->nlights; i++) {
		ev_add_light(E, o->lights[i], &c->world);
		E->scene->lights[E->scene->nlights - 1].light_group =
			c->light_group;
	}
}

/* into: where to build the result (o's own storage when o is not shared),
 * or NULL for a new copy. */
static struct sc_object *bake(struct ev *E, const struct ev_object *o,
			      const struct inherit *in, struct sc_object *into)
{
	struct sc_object *s = into ? into : arena_memdup(E->perm, &o->o,
							 sizeof o->o);
	struct xform world = xf_then(o->o.xf, in->world);
	const struct sc_texture *tex = in->texture;
	if (o->texture) {
		struct xform tw = xf_then(ev_xf_or_identity(o->tex_after),
					  in->world);
		tex = bake_texture(E, o->texture, &tw);
		ev_texture_check_layers(E, o->o.span, o->texture);
	}
	const struct sc_texture *itex = in->interior_texture;
	if (o->interior_texture) {
		struct xform tw = xf_then(ev_xf_or_identity(o->itex_after),
					  in->world);
		itex = bake_texture(E, o->interior_texture, &tw);
	}
	s->interior_texture = (struct sc_texture *)itex;
	inherit_flags(s, o, in);
	/* media move with the object that was given them */
	struct sc_interior *interior = o->interior
		? ev_interior_placed(E, o->interior, &world, s->hollow)
		: in->interior;
	s->texture = (struct sc_texture *)(tex ? tex : E->default_texture);
	s->interior = interior;
	switch (s->kind) {
	case OBJ_UNION: case OBJ_MERGE: case OBJ_INTERSECTION:
	case OBJ_DIFFERENCE: {
		struct inherit c = child_inherit(s, o, in, &world, tex, interior);
		c.interior_texture = itex;
		s->xf = xf_identity();
		s->has_xf = false;
		bake_children(E, s, o, &c, into != NULL);
		break;
	}
	default:
		bake_face_textures(E, s, &world);
		s->xf = world;
		s->has_xf = !xf_is_identity(&world);
	}
	if (o->clip) {
		struct inherit c = *in;
		c.world = xf_then(*o->clip_undo, world);
		s->clip = bake(E, o->clip, &c, NULL);
	}
	return s;
}

static struct inherit top_inherit(void)
{
	struct inherit in;
	memset(&in, 0, sizeof in);
	in.world = xf_identity();
	in.photons.collect = true;
	in.photons.spacing_mult = 1;
	return in;
}

struct sc_object *ev_object_bake(struct ev *E, const struct ev_object *o)
{
	struct inherit in = top_inherit();
	return bake(E, o, &in, NULL);
}

struct sc_object *ev_object_bake_owned(struct ev *E, struct ev_object *o)
{
	struct inherit in = top_inherit();
	return bake(E, o, &in, &o->o);
}
