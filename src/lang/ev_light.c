/*
 * ev_light.c: light_source { LOCATION, COLOUR modifiers } as POV-Ray 3.7
 * reads it (Parse_Light_Source): spotlight and cylinder set their own
 * radius, falloff and tightness defaults when named, point_at, radius,
 * falloff and tightness only where they mean something, area_light with
 * jitter, adaptive, circular and orient, fades, shadowless, photons {},
 * looks_like { OBJECT } (moved to the light, no shadow), projected_through
 * { OBJECT }, and transforms, which move the location, point_at, the area
 * axes and both objects.
 */
#include "cscene.h"

#include <stddef.h>
#include <string.h>

#include "lang/ev.h"
#include "lang/schema.h"

static void move_light(struct ev_light *el, const struct xform *t)
{
	struct sc_light *l = &el->l;
	l->location = xf_point(&t->fwd, l->location);
	l->point_at = xf_point(&t->fwd, l->point_at);
	l->area_axis1 = xf_dir(&t->fwd, l->area_axis1);
	l->area_axis2 = xf_dir(&t->fwd, l->area_axis2);
	el->looks_like_xf = xf_then(el->looks_like_xf, *t);
	el->projected_xf = xf_then(el->projected_xf, *t);
}

static bool is_spot_or_cylinder(const struct sc_light *l)
{
	return l->kind == LIGHT_SPOT || l->kind == LIGHT_CYLINDER;
}

static void need_spot(struct cursor *c, const struct item *it, void *obj)
{
	if (!is_spot_or_cylinder(&((struct ev_light *)obj)->l))
		ev_error_item(c->E, it, "light_source: '%s' needs a spotlight "
			      "or cylinder light", kw_name(it->kw));
}

static int area_size(struct cursor *c, const char *msg)
{
	const struct item *it = cur_peek(c);
	int n = cur_int(c, msg);
	if (n <= 0)
		ev_error_item(c->E, it, "light_source: an area size must be "
			      "greater than zero");
	return n;
}

static void area_light(struct cursor *c, const struct item *it, void *obj)
{
	(void)it;
	struct sc_light *l = &((struct ev_light *)obj)->l;
	l->area_axis1 = cur_vector(c, "area_light: first axis expected");
	l->area_axis2 = cur_vector(c, "area_light: second axis expected");
	l->area_size1 = area_size(c, "area_light: size along the first axis "
				  "expected");
	l->area_size2 = area_size(c, "area_light: size along the second axis "
				  "expected");
}

#define PHO(field) offsetof(struct sc_light, field)

static const struct sch_param light_photons_rows[] = {
	{ KW_REFRACTION, SCH_BOOL, PHO(photons_refraction), .dflt = "on",
	  .pov = "Photons" },
	{ KW_REFLECTION, SCH_BOOL, PHO(photons_reflection), .dflt = "on",
	  .pov = "Photons" },
};
const struct sch_block sch_light_photons = {
	.name = "light_source.photons", .kw = KW_PHOTONS,
	.parent = KW_LIGHT_SOURCE,
	.pov = "Reference:Light Source", SCH_ROWS(light_photons_rows),
};

static void photons_block(struct cursor *lc, const struct item *blk,
			  void *obj)
{
	struct sc_light *l = &((struct ev_light *)obj)->l;
	struct cursor c;
	cur_init(&c, lc->E, blk, "photons");
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind == IT_KEYWORD && it->kw == KW_AREA_LIGHT)
			ev_unsupported(c.E, it->span, it->frame,
				       "'area_light' in a light's photons");
		else if (!sch_apply(&sch_light_photons, &c, it, l))
			cur_unexpected(&c, it);
	}
}

/* BLOCK { OBJECT [TRANSFORMS] }: the object of looks_like or
 * projected_through; *mods gets the transforms after it (NULL: none
 * taken). */
static const struct ev_object *light_object(struct cursor *c,
					    const struct item *blk,
					    const char *what,
					    struct xform *mods)
{
	struct cursor lc;
	cur_init(&lc, c->E, blk, what);
	const struct item *it = cur_next(&lc);
	const struct ev_object *o = NULL;
	if (!it)
		cur_missing(&lc, "an object expected");
	if (it->kind == IT_BLOCK && ev_is_object_keyword(it->kw))
		o = ev_object(c->E, it);
	else if (it->kind == IT_VALUE && it->val.type == VT_OBJECT)
		o = it->val.u.p;
	else
		ev_error_item(c->E, it, "%s: an object expected, found %s",
			      what, ev_describe(c->E, it));
	struct xform t;
	while (mods && (it = cur_next(&lc))) {
		if (!ev_try_transform(&lc, it, &t))
			cur_unexpected(&lc, it);
		*mods = xf_then(*mods, t);
	}
	if (!cur_done(&lc))
		cur_unexpected(&lc, cur_peek(&lc));
	return o;
}

/* looks_like { OBJECT [MODIFIERS] }: read as object { OBJECT translate
 * LOCATION MODIFIERS }, since POV-Ray moves the object to the light
 * before it reads the modifiers after it (Parse_Light_Source). */
static void looks_like(struct cursor *c, const struct item *blk, void *obj)
{
	struct ev_light *el = obj;
	const struct item_list *in = blk->list;
	struct item_list *l = ev_list_new(c->E);
	for (size_t i = 0; i < in->n; i++) {
		*ev_list_push(c->E, l) = in->v[i];
		if (i > 0)
			continue;
		struct item t = { .kind = IT_KEYWORD, .kw = KW_TRANSLATE,
				  .span = blk->span, .frame = blk->frame };
		*ev_list_push(c->E, l) = t;
		t.kind = IT_VALUE;
		t.val = value_vec3(el->l.location);
		*ev_list_push(c->E, l) = t;
	}
	struct item as_object = *blk;
	as_object.kw = KW_OBJECT;
	as_object.list = l;
	el->looks_like = ev_object(c->E, &as_object);
	el->looks_like_xf = xf_identity();
}

/* projected_through { OBJECT [TRANSFORMS] }: where it is; the light's
 * later transforms move it. */
static void projected_through(struct cursor *c, const struct item *blk,
			      void *obj)
{
	struct ev_light *el = obj;
	el->projected_xf = xf_identity();
	el->projected = light_object(c, blk, "projected_through",
				     &el->projected_xf);
}

/* spotlight and cylinder bring their own radius, falloff and tightness */
static void spotlight(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	struct sc_light *l = &((struct ev_light *)obj)->l;
	l->kind = LIGHT_SPOT;
	l->radius = 30, l->falloff = 45, l->tightness = 0;
}

static void cylinder(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	struct sc_light *l = &((struct ev_light *)obj)->l;
	l->kind = LIGHT_CYLINDER;
	l->radius = 0.75, l->falloff = 1, l->tightness = 0;
}

static void parallel(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_light *l = &((struct ev_light *)obj)->l;
	if (l->kind == LIGHT_SPOT)
		ev_unsupported(c->E, it->span, it->frame, "a parallel spotlight");
	if (l->kind == LIGHT_POINT)
		l->kind = LIGHT_PARALLEL;
}

static void need_direction(struct cursor *c, const struct item *it,
			   void *obj)
{
	if (((struct ev_light *)obj)->l.kind == LIGHT_POINT)
		ev_error_item(c->E, it, "light_source: 'point_at' needs a "
			      "spotlight, cylinder or parallel light");
}

#define LIGHT(field) offsetof(struct ev_light, l.field)

static const struct sch_param light_rows[] = {
	{ KW_SPOTLIGHT, SCH_CUSTOM, SCH_NO_FIELD, .after = spotlight,
	  .pov = "Spotlights" },
	{ KW_CYLINDER, SCH_CUSTOM, SCH_NO_FIELD, .after = cylinder,
	  .pov = "Cylindrical Lights" },
	{ KW_PARALLEL, SCH_CUSTOM, SCH_NO_FIELD, .after = parallel,
	  .pov = "Parallel Lights" },
	{ KW_POINT_AT, SCH_VECTOR, LIGHT(point_at), .before = need_direction,
	  .dflt = "<0, 0, 1>", .pov = "Spotlights" },
	{ KW_RADIUS, SCH_FLOAT, LIGHT(radius), .before = need_spot,
	  .dflt = "30 (cylinder 0.75)", .pov = "Spotlights" },
	{ KW_FALLOFF, SCH_FLOAT, LIGHT(falloff), .before = need_spot,
	  .dflt = "45 (cylinder 1)", .pov = "Spotlights" },
	{ KW_TIGHTNESS, SCH_FLOAT, LIGHT(tightness), .before = need_spot,
	  .dflt = "0", .pov = "Spotlights" },
	{ KW_FADE_DISTANCE, SCH_FLOAT, LIGHT(fade_distance), .dflt = "0",
	  .pov = "Light Fading" },
	{ KW_FADE_POWER, SCH_FLOAT, LIGHT(fade_power), .dflt = "0",
	  .pov = "Light Fading" },
	{ KW_AREA_LIGHT, SCH_CUSTOM, SCH_NO_FIELD, .after = area_light,
	  .pov = "Area Lights" },
	{ KW_JITTER, SCH_FLAG, LIGHT(jitter), .pov = "Area Lights" },
	{ KW_ORIENT, SCH_FLAG, LIGHT(orient), .pov = "Area Lights" },
	{ KW_CIRCULAR, SCH_FLAG, LIGHT(circular), .pov = "Area Lights" },
	{ KW_ADAPTIVE, SCH_INT, LIGHT(adaptive), .dflt = "0",
	  .pov = "Area Lights" },
	{ KW_SHADOWLESS, SCH_FLAG, LIGHT(shadowless),
	  .pov = "Shadowless Lights" },
	{ KW_MEDIA_ATTENUATION, SCH_BOOL, LIGHT(media_attenuation),
	  .dflt = "off", .pov = "Media Interaction and Media Attenuation" },
	{ KW_MEDIA_INTERACTION, SCH_BOOL, LIGHT(media_interaction),
	  .dflt = "on", .pov = "Media Interaction and Media Attenuation" },
	{ KW_PHOTONS, SCH_BLOCK, SCH_NO_FIELD, .after = photons_block,
	  .pov = "Photons" },
	{ KW_LOOKS_LIKE, SCH_BLOCK, SCH_NO_FIELD, .after = looks_like,
	  .pov = "Looks_like" },
	{ KW_PROJECTED_THROUGH, SCH_BLOCK, SCH_NO_FIELD,
	  .after = projected_through, .pov = "Projected_through" },
};
const struct sch_block sch_light = {
	.name = "light_source", .kw = KW_LIGHT_SOURCE, .parent = KW__COUNT,
	.pov = "Reference:Light Source", SCH_ROWS(light_rows),
	.transforms = true,
};

static void light_items(struct cursor *c, struct ev_light *el)
{
	struct xform t;
	for (const struct item *it; (it = cur_next(c));) {
		if (ev_try_transform(c, it, &t))
			move_light(el, &t);
		else if (!sch_apply(&sch_light, c, it, el))
			cur_unexpected(c, it);
	}
}

/* POV-Ray's checks after the block: circular needs more than one point per
 * axis, and orient makes an area light circular. */
static void check_area(struct cursor *c, struct sc_light *l)
{
	if (l->orient && l->area_size1)
		l->circular = true;
	if (l->circular && l->area_size1 && (l->area_size1 <= 1 ||
					     l->area_size2 <= 1))
		ev_error(c->E, c->blk->span, c->blk->frame,
			 "light_source: a circular area light needs more than "
			 "one point per axis");
}

const struct ev_light *ev_light(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "light_source");
	struct ev_light *el = ARENA_NEW(E->perm, struct ev_light);
	const struct item *first = cur_peek(&c);
	if (first && first->kind == IT_VALUE && first->val.type == VT_LIGHT) {
		*el = *(const struct ev_light *)first->val.u.p;
		c.i++;
		struct xform t;
		for (const struct item *it; (it = cur_next(&c));) {
			if (!ev_try_transform(&c, it, &t))
				cur_unexpected(&c, it);
			move_light(el, &t);
		}
		return el;
	}
	el->l = sc_light_default();
	el->l.span = blk->span;
	el->looks_like_xf = xf_identity();
	el->projected_xf = xf_identity();
	el->l.location = cur_vector(&c, "location expected");
	el->l.colour = cur_colour(&c, "colour expected after the location");
	light_items(&c, el);
	check_area(&c, &el->l);
	return el;
}

/* A light's object baked where the light's transforms moved it. */
static struct sc_object *moved_object(struct ev *E,
				      const struct ev_object *from,
				      struct xform xf, bool no_shadow)
{
	struct ev_object *o = arena_memdup(E->perm, from, sizeof *o);
	o->o.xf = xf_then(o->o.xf, xf);
	struct xform after = xf_then(ev_xf_or_identity(o->tex_after), xf);
	o->tex_after = arena_memdup(E->perm, &after, sizeof after);
	if (no_shadow)
		o->o.no_shadow = true;
	return ev_object_bake(E, o);
}

void ev_add_light(struct ev *E, const struct ev_light *el,
		  const struct xform *world)
{
	struct ev_light moved = *el;
	if (world)
		move_light(&moved, world);
	/* drawn as any object is, as POV-Ray draws it */
	if (moved.looks_like) {
		moved.l.looks_like = moved_object(E, moved.looks_like,
						  moved.looks_like_xf, true);
		ev_add_object(E, moved.l.looks_like);
	}
	if (moved.projected)
		moved.l.projected_through = moved_object(E, moved.projected,
							 moved.projected_xf,
							 false);
	struct sc_scene *s = E->scene;
	size_t n = s->nlights;
	if (n == 0 || (n >= 8 && (n & (n - 1)) == 0))
		s->lights = cs_realloc(s->lights,
				       (n ? 2 * n : 8) * sizeof *s->lights);
	s->lights[s->nlights++] = moved.l;
}
