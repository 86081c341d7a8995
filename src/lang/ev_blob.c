/*
 * ev_blob.c: the head of POV-Ray's blob block, which the evaluator reads
 * itself (its components are blocks of their own, with textures and
 * transforms):
 *     blob { [threshold F]
 *            sphere { CENTRE, RADIUS, [strength] S [MODIFIERS] }
 *            cylinder { END1, END2, RADIUS, [strength] S [MODIFIERS] }
 *            component S, RADIUS, CENTRE ...   then the object modifiers }
 * as POV-Ray's Parse_Blob does: the components come first, each with its
 * own texture, pigment, normal, finish and transforms (which move its
 * texture too).  The blob's geometry is geom/blob.c's.
 */
#include "cscene.h"

#include <string.h>

#include "lang/ev.h"

/* The blob's growing arrays, in perm. */
struct blob_read {
	struct sc_blob_component *c;
	size_t n, cap;
	struct sc_texture **tex;
	size_t ntex, tex_cap;
};

static struct sc_blob_component *new_component(struct ev *E,
					       struct blob_read *b)
{
	if (b->n == b->cap) {
		b->cap = b->cap ? 2 * b->cap : 8;
		struct sc_blob_component *v = ARENA_ARRAY(
			E->perm, struct sc_blob_component, b->cap);
		if (b->n)
			memcpy(v, b->c, b->n * sizeof *v);
		b->c = v;
	}
	struct sc_blob_component *c = &b->c[b->n++];
	memset(c, 0, sizeof *c);
	c->xf = xf_identity();
	c->texture = -1;
	return c;
}

static int add_texture(struct ev *E, struct blob_read *b, struct sc_texture *t)
{
	if (b->ntex == b->tex_cap) {
		b->tex_cap = b->tex_cap ? 2 * b->tex_cap : 4;
		struct sc_texture **v = ARENA_ARRAY(E->perm, struct sc_texture *,
						    b->tex_cap);
		if (b->ntex)
			memcpy(v, b->tex, b->ntex * sizeof *v);
		b->tex = v;
	}
	b->tex[b->ntex] = t;
	return (int)b->ntex++;
}

/* A texture, pigment, normal or finish of a component, into *t (a copy of
 * the default texture when it has none yet); false: not one. */
static bool texture_part(struct cursor *c, const struct item *it,
			 struct sc_texture **t)
{
	struct ev *E = c->E;
	bool block = it->kind == IT_BLOCK, value = it->kind == IT_VALUE;
	if ((block && it->kw == KW_TEXTURE) ||
	    (value && it->val.type == VT_TEXTURE)) {
		*t = block ? ev_texture(E, it, NULL)
			   : arena_memdup(E->perm, it->val.u.p, sizeof **t);
		return true;
	}
	bool part = (block && (it->kw == KW_PIGMENT || it->kw == KW_NORMAL ||
			       it->kw == KW_FINISH)) ||
		    (value && (it->val.type == VT_PIGMENT ||
			       it->val.type == VT_NORMAL ||
			       it->val.type == VT_FINISH));
	if (!part)
		return false;
	struct sc_texture *n = arena_memdup(E->perm, *t ? *t : E->default_texture,
					    sizeof *n);
	if (block && it->kw == KW_PIGMENT)
		n->pigment = ev_pigment(E, it, n->pigment);
	else if (block && it->kw == KW_NORMAL)
		n->normal = ev_normal(E, it, n->normal);
	else if (block)
		n->finish = ev_finish(E, it, n->finish);
	else if (it->val.type == VT_PIGMENT)
		n->pigment = (struct sc_pigment *)it->val.u.p;
	else if (it->val.type == VT_NORMAL)
		n->normal = (struct sc_normal *)it->val.u.p;
	else
		n->finish = (struct sc_finish *)it->val.u.p;
	*t = n;
	return true;
}

/* The modifiers of a sphere or cylinder component. */
static void component_modifiers(struct cursor *c, struct blob_read *b,
				struct sc_blob_component *k)
{
	struct sc_texture *t = NULL;
	for (const struct item *it; (it = cur_next(c));) {
		struct xform xf;
		if (ev_try_transform(c, it, &xf)) {
			k->xf = xf_then(k->xf, xf);
			ev_check_xform(c->E, it, c->what, &k->xf);
			if (t)
				t = ev_texture_transformed(c->E, t, &xf);
		} else if (!texture_part(c, it, &t)) {
			cur_unexpected(c, it);
		}
	}
	if (t)
		k->texture = add_texture(c->E, b, t);
}

/* RADIUS, [strength] S */
static void radius_strength(struct cursor *c, struct sc_blob_component *k)
{
	const struct item *at = cur_peek(c);
	k->radius = cur_float(c, "the radius expected");
	if (!(k->radius > 0))
		ev_error_item(c->E, at, "%s: the radius must be positive",
			      c->what);
	const struct item *it = cur_peek(c);
	if (it && it->kind == IT_KEYWORD && it->kw == KW_STRENGTH)
		c->i++;
	k->strength = cur_float(c, "the strength expected after the radius");
}

/* sphere { CENTRE, RADIUS, [strength] S MODIFIERS } */
static void sphere_component(struct ev *E, const struct item *blk,
			     struct blob_read *b)
{
	struct cursor c;
	cur_init(&c, E, blk, "blob sphere");
	struct sc_blob_component *k = new_component(E, b);
	k->a = k->b = cur_vector(&c, "the centre expected");
	radius_strength(&c, k);
	component_modifiers(&c, b, k);
}

/* cylinder { END1, END2, RADIUS, [strength] S MODIFIERS } */
static void cylinder_component(struct ev *E, const struct item *blk,
			       struct blob_read *b)
{
	struct cursor c;
	cur_init(&c, E, blk, "blob cylinder");
	struct sc_blob_component *k = new_component(E, b);
	k->cylinder = true;
	k->a = cur_vector(&c, "the first end expected");
	k->b = cur_vector(&c, "the second end expected");
	if (!(v3_length(v3_sub(k->a, k->b)) > 0))
		ev_error_item(E, blk, "blob cylinder: the ends are the same "
			      "point");
	radius_strength(&c, k);
	component_modifiers(&c, b, k);
}

/* component S, RADIUS, CENTRE (POV-Ray's first form of a sphere) */
static void old_component(struct cursor *c, struct blob_read *b)
{
	struct sc_blob_component *k = new_component(c->E, b);
	k->strength = cur_float(c, "component: the strength expected");
	const struct item *at = cur_peek(c);
	k->radius = cur_float(c, "component: the radius expected");
	if (!(k->radius > 0))
		ev_error_item(c->E, at, "blob: the radius must be positive");
	k->a = k->b = cur_vector(c, "component: the centre expected");
}

void ev_blob_params(struct cursor *c, struct ev_object *o)
{
	struct ev *E = c->E;
	struct blob_read b = { 0 };
	cs_real threshold = 1;
	for (const struct item *it; (it = cur_peek(c));) {
		if (it->kind == IT_KEYWORD && it->kw == KW_THRESHOLD) {
			c->i++;
			threshold = cur_float(c, "threshold: a float expected");
		} else if (it->kind == IT_KEYWORD && it->kw == KW_COMPONENT) {
			c->i++;
			old_component(c, &b);
		} else if (it->kind == IT_BLOCK && it->kw == KW_SPHERE) {
			c->i++;
			sphere_component(E, it, &b);
		} else if (it->kind == IT_BLOCK && it->kw == KW_CYLINDER) {
			c->i++;
			cylinder_component(E, it, &b);
		} else {
			break;
		}
	}
	if (!b.n)
		cur_missing(c, "at least one component (sphere { }, cylinder "
			    "{ } or component) expected");
	o->o.u.blob.c = b.c;
	o->o.u.blob.n = b.n;
	o->o.u.blob.threshold = threshold;
	o->o.u.blob.textures = b.tex;
	o->o.u.blob.ntextures = b.ntex;
}
