/*
 * ev_object.c: objects as POV-Ray spells them: the parameters at the head
 * of each primitive's block (NAME { CENTRE, RADIUS ... }), CSG children,
 * object { Ident ... }, and the modifiers every object accepts
 * (Parse_Object_Mods): transforms, texture, pigment, finish, normal,
 * interior, material, photons, and the flags.  A primitive's own
 * parameters are read by its kind (scene/kind.h, geom/), or by ev_mesh.c
 * for the kinds whose blocks stream; baking into the scene in ev_bake.c.
 */
#include "cscene.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "lang/ev.h"
#include "scene/kind.h"

/* The row of the primitive spelt by keyword k (geom/kinds.c); NULL for
 * CSG, object and every other keyword. */
static const struct sc_kind *primitive_of(enum kw k)
{
	if (k >= KW__COUNT)	/* "no keyword", as the schema passes it */
		return NULL;
	return sc_kind_named(kw_name(k));
}

bool ev_is_object_keyword(enum kw k)
{
	switch (k) {
	case KW_UNION: case KW_MERGE: case KW_INTERSECTION:
	case KW_DIFFERENCE: case KW_OBJECT:
		return true;
	default:
		return primitive_of(k) != NULL;
	}
}

static enum sc_object_kind kind_of(enum kw k)
{
	switch (k) {
	case KW_UNION: return OBJ_UNION;
	case KW_MERGE: return OBJ_MERGE;
	case KW_INTERSECTION: return OBJ_INTERSECTION;
	case KW_DIFFERENCE: return OBJ_DIFFERENCE;
	default: return primitive_of(k)->kind;
	}
}

static bool is_csg(enum sc_object_kind k)
{
	return k == OBJ_UNION || k == OBJ_MERGE || k == OBJ_INTERSECTION ||
	       k == OBJ_DIFFERENCE;
}

static struct ev_object *new_object(struct ev *E, const struct item *blk)
{
	struct ev_object *o = ARENA_NEW(E->perm, struct ev_object);
	o->o.kind = kind_of(blk->kw);
	o->o.span = blk->span;
	o->o.xf = xf_identity();
	o->tex_after = xf_identity();
	o->o.photons.collect = true;
	o->o.photons.spacing_mult = 1;
	return o;
}

/* ------------------------------------------------------------- modifiers */

static void apply_transform(struct ev_object *o, const struct xform *t)
{
	o->o.xf = xf_then(o->o.xf, *t);
	o->o.has_xf = !xf_is_identity(&o->o.xf);
	o->tex_after = xf_then(o->tex_after, *t);
}

static struct sc_texture *own_texture(struct ev *E, struct ev_object *o);

static void set_texture(struct cursor *c, struct ev_object *o,
			struct sc_texture *t)
{
	/* a second texture is a layer over the first (POV-Ray) */
	if (o->texture)
		t = ev_texture_layered(c->E, t, own_texture(c->E, o));
	o->texture = t;
	o->tex_after = xf_identity();
}

/* The object's texture as a private copy that a pigment, finish or
 * normal may change: the default texture when it has none, with the
 * transforms applied since it was attached composed in. */
static struct sc_texture *own_texture(struct ev *E, struct ev_object *o)
{
	struct sc_texture *t;
	if (!o->texture)
		t = arena_memdup(E->perm, E->default_texture, sizeof *t);
	else if (!xf_is_identity(&o->tex_after))
		t = ev_texture_transformed(E, o->texture, &o->tex_after);
	else
		t = arena_memdup(E->perm, o->texture, sizeof *t);
	o->texture = t;
	o->tex_after = xf_identity();
	return t;
}

static void photons_block(struct ev *E, const struct item *blk,
			  struct ev_object *o)
{
	struct cursor c;
	cur_init(&c, E, blk, "photons");
	struct sc_photons *p = &o->o.photons;
	for (const struct item *it; (it = cur_next(&c));) {
		switch (it->kind == IT_KEYWORD ? it->kw : KW__COUNT) {
		case KW_TARGET:
			p->spacing_mult = cur_opt_float(&c, 1);
			p->target = p->spacing_mult > 0;
			break;
		case KW_REFRACTION:
			p->refraction = cur_opt_bool(&c);
			o->refr_set = true;
			break;
		case KW_REFLECTION:
			p->reflection = cur_opt_bool(&c);
			o->refl_set = true;
			break;
		case KW_COLLECT:
			p->collect = cur_opt_bool(&c);
			break;
		case KW_PASS_THROUGH:
			p->pass_through = cur_opt_bool(&c);
			break;
		default:
			cur_unexpected(&c, it);
		}
	}
}

static void material_modifier(struct ev *E, struct cursor *c,
			      const struct item *it, struct ev_object *o)
{
	struct ev_material base = { NULL, o->interior };
	struct ev_material *m = ev_material(E, it, &base);
	if (m->texture)
		set_texture(c, o, m->texture);
	o->interior = m->interior;
}

static bool block_modifier(struct cursor *c, const struct item *it,
			   struct ev_object *o)
{
	struct ev *E = c->E;
	switch (it->kw) {
	case KW_TEXTURE:
		set_texture(c, o, ev_texture(E, it, NULL));
		return true;
	case KW_PIGMENT: {
		struct sc_texture *t = own_texture(E, o);
		t->pigment = ev_pigment(E, it, t->pigment);
		return true;
	}
	case KW_FINISH: {
		struct sc_texture *t = own_texture(E, o);
		t->finish = ev_finish(E, it, t->finish);
		return true;
	}
	case KW_NORMAL: {
		struct sc_texture *t = own_texture(E, o);
		t->normal = ev_normal(E, it, t->normal);
		return true;
	}
	case KW_INTERIOR:
		o->interior = ev_interior(E, it, o->interior);
		return true;
	case KW_MATERIAL:
		material_modifier(E, c, it, o);
		return true;
	case KW_PHOTONS:
		photons_block(E, it, o);
		return true;
	case KW_BOUNDED_BY:
		/* a bounding hint: cscene builds its own bounds */
		return true;
	case KW_CLIPPED_BY:
		ev_unsupported(E, it->span, it->frame, "'clipped_by'");
	default:
		return false;
	}
}

static bool flag_modifier(struct cursor *c, const struct item *it,
			  struct ev_object *o)
{
	struct sc_object *s = &o->o;
	switch (it->kw) {
	case KW_NO_SHADOW: s->no_shadow = true; return true;
	case KW_NO_IMAGE: s->no_image = cur_opt_bool(c); return true;
	case KW_NO_REFLECTION: s->no_reflection = cur_opt_bool(c); return true;
	case KW_DOUBLE_ILLUMINATE:
		s->double_illuminate = cur_opt_bool(c);
		return true;
	case KW_HOLLOW:
		s->hollow = cur_opt_bool(c);
		o->hollow_set = true;
		return true;
	case KW_INVERSE: s->inverse = !s->inverse; return true;
	default: return false;
	}
}

bool ev_object_modifier(struct cursor *c, const struct item *it,
			struct ev_object *o)
{
	struct xform t;
	if (ev_try_transform(c, it, &t)) {
		apply_transform(o, &t);
		ev_check_xform(c->E, it, c->what, &o->o.xf);
		return true;
	}
	if (it->kind == IT_BLOCK)
		return block_modifier(c, it, o);
	if (it->kind == IT_KEYWORD)
		return flag_modifier(c, it, o);
	return false;
}

/* 'open', and the hints that only steer POV-Ray's speed and mean nothing
 * to cscene where the kind takes them: sturm (a root solver), hierarchy
 * (a bounding tree of faces), split_union (how a union is bounded). */
static bool kind_keyword(struct cursor *c, const struct item *it,
			 struct ev_object *o)
{
	if (it->kind != IT_KEYWORD)
		return false;
	struct sc_object *s = &o->o;
	const struct sc_kind *k = sc_kind_of(s->kind);
	if (it->kw == KW_OPEN) {
		if (!k || !k->open)
			return false;
		k->open(s);
		return true;
	}
	bool hint = (it->kw == KW_STURM && k && k->sturm) ||
		    (it->kw == KW_HIERARCHY && k && k->hierarchy) ||
		    (it->kw == KW_SPLIT_UNION && s->kind == OBJ_UNION);
	if (hint)
		cur_opt_bool(c);
	return hint;
}

/* ------------------------------------------------------------ primitives */

/* A cursor seen by a kind's read hook (scene/kind.h). */
struct reader {
	struct sc_reader r;
	struct cursor *c;
};

static struct cursor *cursor_of(struct sc_reader *r)
{
	return ((struct reader *)r)->c;
}

static struct vec3 read_vector(struct sc_reader *r, const char *missing)
{
	return cur_vector(cursor_of(r), missing);
}

static cs_real read_real(struct sc_reader *r, const char *missing)
{
	return cur_float(cursor_of(r), missing);
}

static cs_real read_opt_real(struct sc_reader *r, cs_real dflt)
{
	return cur_opt_float(cursor_of(r), dflt);
}

static struct vec3 read_unit(struct sc_reader *r, struct vec3 n,
			     const char *what)
{
	struct cursor *c = cursor_of(r);
	double len = v3_length(n);
	if (!(len > 0))
		ev_error_item(c->E, &c->l->v[c->i - 1], "%s: the %s is zero",
			      c->what, what);
	return v3_scale(n, 1 / len);
}

static void warn_last(struct sc_reader *r, const char *msg)
{
	struct cursor *c = cursor_of(r);
	ev_warning(c->E, c->l->v[c->i - 1].span, "%s", msg);
}

static struct vec2 read_uv(struct sc_reader *r, const char *missing)
{
	return cur_uv(cursor_of(r), missing);
}

static int read_count(struct sc_reader *r, int min, const char *too_few)
{
	struct cursor *c = cursor_of(r);
	const struct item *it = cur_peek(c);
	int n = cur_int(c, "the number of points expected");
	if (n < min)
		ev_error_item(c->E, it, "%s: %s", c->what, too_few);
	/* the points are all items by now: no count may allocate beyond them */
	if ((size_t)n > c->l->n - c->i)
		cur_missing(c, "fewer points than announced");
	return n;
}

static bool read_word(struct sc_reader *r, const char *word)
{
	struct cursor *c = cursor_of(r);
	const struct item *it = cur_peek(c);
	if (!it || it->kind != IT_KEYWORD || strcmp(kw_name(it->kw), word) != 0)
		return false;
	c->i++;
	return true;
}

static size_t read_mark(struct sc_reader *r)
{
	return cursor_of(r)->i;
}

static void error_at(struct sc_reader *r, size_t mark, const char *fmt, ...)
{
	struct cursor *c = cursor_of(r);
	char msg[256];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	ev_error_item(c->E, &c->l->v[mark], "%s", msg);
}

static void warn_block(struct sc_reader *r, const char *msg)
{
	struct cursor *c = cursor_of(r);
	ev_warning(c->E, c->blk->span, "%s", msg);
}

static void *read_alloc(struct sc_reader *r, size_t n)
{
	return arena_alloc(cursor_of(r)->E->perm, n);
}

/* ------------------------------------------------------------ CSG, object */

static bool add_child(struct ev *E, struct ev_object *o, const struct item *it,
		      size_t *cap, size_t *lcap)
{
	const struct ev_object *child = NULL;
	const struct ev_light *light = NULL;
	if (it->kind == IT_BLOCK && ev_is_object_keyword(it->kw))
		child = ev_object(E, it);
	else if (it->kind == IT_VALUE && it->val.type == VT_OBJECT)
		child = it->val.u.p;
	else if (it->kind == IT_BLOCK && it->kw == KW_LIGHT_SOURCE)
		light = ev_light(E, it);
	else if (it->kind == IT_VALUE && it->val.type == VT_LIGHT)
		light = it->val.u.p;
	else
		return false;
	if (child) {
		if (o->nchildren == *cap) {
			size_t n = *cap ? *cap * 2 : 4;
			const struct ev_object **v = ARENA_ARRAY(
				E->perm, const struct ev_object *, n);
			if (o->nchildren)
				memcpy(v, o->children,
				       o->nchildren * sizeof *v);
			o->children = v;
			*cap = n;
		}
		o->children[o->nchildren++] = child;
	} else {
		if (o->nlights == *lcap) {
			size_t n = *lcap ? *lcap * 2 : 2;
			const struct ev_light **v = ARENA_ARRAY(
				E->perm, const struct ev_light *, n);
			if (o->nlights)
				memcpy(v, o->lights, o->nlights * sizeof *v);
			o->lights = v;
			*lcap = n;
		}
		o->lights[o->nlights++] = light;
	}
	return true;
}

/* union { OBJECT... MODIFIERS }: children first, as POV-Ray reads them. */
static void csg_body(struct cursor *c, struct ev_object *o)
{
	size_t cap = 0, lcap = 0;
	bool modified = false;
	for (const struct item *it; (it = cur_next(c));) {
		if (add_child(c->E, o, it, &cap, &lcap)) {
			if (modified)
				ev_error_item(c->E, it, "%s: objects must come "
					      "before the modifiers", c->what);
			continue;
		}
		if (!ev_object_modifier(c, it, o) && !kind_keyword(c, it, o))
			cur_unexpected(c, it);
		modified = true;
	}
}

/* object { OBJECT MODIFIERS }: a copy of OBJECT, then its modifiers. */
static struct ev_object *object_head(struct cursor *c)
{
	const struct item *it = cur_next(c);
	const struct ev_object *src = NULL;
	if (!it)
		cur_missing(c, "an object expected");
	if (it->kind == IT_BLOCK && ev_is_object_keyword(it->kw))
		src = ev_object(c->E, it);
	else if (it->kind == IT_VALUE && it->val.type == VT_OBJECT)
		src = it->val.u.p;
	else if ((it->kind == IT_VALUE && it->val.type == VT_LIGHT) ||
		 (it->kind == IT_BLOCK && it->kw == KW_LIGHT_SOURCE))
		ev_unsupported(c->E, it->span, it->frame,
			       "a light_source inside object { }");
	else
		ev_error_item(c->E, it, "object: an object expected, found %s",
			      ev_describe(c->E, it));
	struct ev_object *o = arena_memdup(c->E->perm, src, sizeof *src);
	o->o.span = c->blk->span;
	return o;
}

/* The parameters at the head of a primitive's block: its kind's read
 * hook, or ev_mesh.c for the kinds whose blocks stream. */
static void primitive_params(struct cursor *c, struct ev_object *o, enum kw k)
{
	const struct sc_kind *kind = primitive_of(k);
	if (!kind->read) {
		ev_mesh_kind_params(c, o, k);
		return;
	}
	struct reader r = {
		{ read_vector, read_real, read_opt_real, read_unit, warn_last,
		  read_uv, read_count, read_word, read_mark, error_at,
		  warn_block, read_alloc },
		c,
	};
	kind->read(&r.r, &o->o);
}

const struct ev_object *ev_object(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, kw_name(blk->kw));
	struct ev_object *o;
	if (blk->kw == KW_OBJECT) {
		o = object_head(&c);
	} else {
		o = new_object(E, blk);
		if (is_csg(o->o.kind)) {
			csg_body(&c, o);
			return o;
		}
		primitive_params(&c, o, blk->kw);
	}
	for (const struct item *it; (it = cur_next(&c));)
		if (!ev_object_modifier(&c, it, o) && !kind_keyword(&c, it, o))
			cur_unexpected(&c, it);
	return o;
}
