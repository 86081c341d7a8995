/*
 * ev_object.c: objects as POV-Ray spells them: the parameters at the head
 * of each primitive's block (NAME { CENTRE, RADIUS ... }), CSG children,
 * object { Ident ... }, and the modifiers every object accepts
 * (Parse_Object_Mods), read by their rows (sch_object): transforms,
 * texture, pigment, finish, normal, interior, material, photons, and the
 * flags.  A primitive's own parameters are read by its kind (scene/kind.h,
 * geom/), or by ev_mesh.c for the kinds whose blocks stream; its 'open'
 * and hints here (kind_keyword), by the fields of its kind's row that the
 * schema makes their rows from; baking into the scene in ev_bake.c.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "lang/ev.h"
#include "lang/ev_image.h"
#include "lang/schema.h"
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
	case KW_DIFFERENCE: case KW_OBJECT: case KW_LIGHT_GROUP:
		return true;
	default:
		return primitive_of(k) != NULL;
	}
}

static enum sc_object_kind kind_of(enum kw k)
{
	switch (k) {
	case KW_UNION: case KW_LIGHT_GROUP: return OBJ_UNION;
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
	o->o.photons.collect = true;
	o->o.photons.spacing_mult = 1;
	/* a light_group is a union whose lights light only its objects */
	if (blk->kw == KW_LIGHT_GROUP)
		o->o.light_group = ++E->light_groups;
	return o;
}

/* ------------------------------------------------------------- modifiers */

/* after, then t, as a new xform in the scene arena */
static const struct xform *then_placed(struct ev *E, const struct xform *after,
				       const struct xform *t)
{
	struct xform x = xf_then(ev_xf_or_identity(after), *t);
	return arena_memdup(E->perm, &x, sizeof x);
}

static void apply_transform(struct ev *E, struct ev_object *o,
			    const struct xform *t)
{
	o->o.xf = xf_then(o->o.xf, *t);
	o->o.has_xf = !xf_is_identity(&o->o.xf);
	/* what follows a texture matters only once there is one: attaching
	 * one starts its transforms afresh */
	if (o->texture)
		o->tex_after = then_placed(E, o->tex_after, t);
	if (o->interior_texture)
		o->itex_after = then_placed(E, o->itex_after, t);
}

static struct sc_texture *own_texture(struct ev *E, struct ev_object *o);

static void set_texture(struct cursor *c, struct ev_object *o,
			struct sc_texture *t)
{
	/* a second texture is a layer over the first (POV-Ray) */
	if (o->uv_mapping)
		t = ev_texture_uv(c->E, t);
	if (o->texture)
		t = ev_texture_layered(c->E, t, own_texture(c->E, o));
	o->texture = t;
	o->texture_owner = NULL;
	o->tex_after = NULL;
}

/* The object's texture as a private copy that a pigment, finish or
 * normal may change: the default texture when it has none, with the
 * transforms applied since it was attached composed in. */
static struct sc_texture *own_texture(struct ev *E, struct ev_object *o)
{
	struct sc_texture *t;
	if (!o->texture)
		t = arena_memdup(E->perm, E->default_texture, sizeof *t);
	else if (o->tex_after && !xf_is_identity(o->tex_after))
		t = ev_texture_transformed(E, o->texture, o->tex_after);
	else if (o->texture_owner == o)
		return (struct sc_texture *)o->texture;
	else
		t = arena_memdup(E->perm, o->texture, sizeof *t);
	o->texture = t;
	o->texture_owner = o;
	o->tex_after = NULL;
	return t;
}

/* photons { target [SPACING_MULT] refraction B reflection B collect B
 * pass_through B }: refraction and reflection, when given, override what
 * a parent says (ev_bake.c). */
static void photons_target(struct cursor *c, const struct item *it, void *obj)
{
	(void)it;
	struct sc_photons *p = &((struct ev_object *)obj)->o.photons;
	p->spacing_mult = cur_opt_float(c, 1);
	p->target = p->spacing_mult > 0;
}

static void refraction_set(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	((struct ev_object *)obj)->refr_set = true;
}

static void reflection_set(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	((struct ev_object *)obj)->refl_set = true;
}

#define OBJ(field) offsetof(struct ev_object, o.field)

static const struct sch_param object_photons_rows[] = {
	{ KW_TARGET, SCH_CUSTOM, SCH_NO_FIELD, .after = photons_target,
	  .dflt = "off (1 when given)", .pov = "Photons" },
	{ KW_REFRACTION, SCH_BOOL, OBJ(photons.refraction),
	  .after = refraction_set, .dflt = "off", .pov = "Photons" },
	{ KW_REFLECTION, SCH_BOOL, OBJ(photons.reflection),
	  .after = reflection_set, .dflt = "off", .pov = "Photons" },
	{ KW_COLLECT, SCH_BOOL, OBJ(photons.collect), .dflt = "on",
	  .pov = "Photons" },
	{ KW_PASS_THROUGH, SCH_BOOL, OBJ(photons.pass_through), .dflt = "off",
	  .pov = "Photons" },
};
const struct sch_block sch_object_photons = {
	.name = "object.photons", .kw = KW_PHOTONS, .parent = KW__COUNT,
	.pov = "Reference:Object Modifiers", SCH_ROWS(object_photons_rows),
};

static void photons_block(struct cursor *oc, const struct item *blk,
			  void *obj)
{
	struct cursor c;
	cur_init(&c, oc->E, blk, "photons");
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_object_photons, &c, it, obj))
			cur_unexpected(&c, it);
}

static void texture(struct cursor *c, const struct item *it, void *obj)
{
	set_texture(c, obj, ev_texture(c->E, it, NULL));
}

static void pigment(struct cursor *c, const struct item *it, void *obj)
{
	struct ev_object *o = obj;
	struct sc_texture *t = own_texture(c->E, o);
	t->pigment = ev_pigment(c->E, it, t->pigment);
	if (o->uv_mapping) {
		o->texture = ev_texture_uv(c->E, t);
		o->texture_owner = NULL;
	}
}

static void finish(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_texture *t = own_texture(c->E, obj);
	t->finish = ev_finish(c->E, it, t->finish);
}

static void normal(struct cursor *c, const struct item *it, void *obj)
{
	struct ev_object *o = obj;
	struct sc_texture *t = own_texture(c->E, o);
	t->normal = ev_normal(c->E, it, t->normal);
	if (o->uv_mapping) {
		o->texture = ev_texture_uv(c->E, t);
		o->texture_owner = NULL;
	}
}

/* uv_mapping: the textures given after it are evaluated at the uv
 * coordinates (POV-Ray's object flag UV_FLAG) */
static void object_uv_mapping(struct cursor *c, const struct item *it,
			      void *obj)
{
	(void)c, (void)it;
	((struct ev_object *)obj)->uv_mapping = true;
}

/* interior_texture { TEXTURE_ITEMS }: a new texture, not a layer */
static void interior_texture(struct cursor *c, const struct item *it,
			     void *obj)
{
	struct ev_object *o = obj;
	o->interior_texture = ev_texture(c->E, it, NULL);
	o->itex_after = NULL;
}

static void interior(struct cursor *c, const struct item *it, void *obj)
{
	struct ev_object *o = obj;
	o->interior = ev_interior(c->E, it, o->interior);
}

static void material(struct cursor *c, const struct item *it, void *obj)
{
	struct ev_object *o = obj;
	struct ev_material base = { NULL, o->interior };
	struct ev_material *m = ev_material(c->E, it, &base);
	if (m->texture)
		set_texture(c, o, m->texture);
	o->interior = m->interior;
}

static void hollow_set(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	((struct ev_object *)obj)->hollow_set = true;
}

/* each inverse turns the object inside out again */
static void inverse(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	struct sc_object *s = &((struct ev_object *)obj)->o;
	s->inverse = !s->inverse;
}

/* a bounding hint: cscene builds its own bounds */
static void bounded_by(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it, (void)obj;
}

static void clipped_by(struct cursor *c, const struct item *it, void *obj)
{
	ev_clipped_by(c->E, it, obj);
}

static const struct sch_param object_rows[] = {
	{ KW_TEXTURE, SCH_BLOCK, SCH_NO_FIELD, .after = texture,
	  .pov = "Texture" },
	{ KW_PIGMENT, SCH_BLOCK, SCH_NO_FIELD, .after = pigment,
	  .pov = "Texture" },
	{ KW_FINISH, SCH_BLOCK, SCH_NO_FIELD, .after = finish,
	  .pov = "Texture" },
	{ KW_NORMAL, SCH_BLOCK, SCH_NO_FIELD, .after = normal,
	  .pov = "Texture" },
	{ KW_UV_MAPPING, SCH_CUSTOM, SCH_NO_FIELD, .after = object_uv_mapping,
	  .pov = "UV Mapping" },
	{ KW_INTERIOR, SCH_BLOCK, SCH_NO_FIELD, .after = interior,
	  .pov = "Interior" },
	{ KW_INTERIOR_TEXTURE, SCH_BLOCK, SCH_NO_FIELD,
	  .after = interior_texture, .pov = "Interior Texture" },
	{ KW_MATERIAL, SCH_BLOCK, SCH_NO_FIELD, .after = material,
	  .pov = "Material" },
	{ KW_PHOTONS, SCH_BLOCK, SCH_NO_FIELD, .after = photons_block,
	  .pov = "Photons" },
	{ KW_BOUNDED_BY, SCH_BLOCK, SCH_NO_FIELD, .after = bounded_by,
	  .pov = "Bounded_By" },
	{ KW_CLIPPED_BY, SCH_BLOCK, SCH_NO_FIELD, .after = clipped_by,
	  .pov = "Clipped_By" },
	{ KW_HOLLOW, SCH_BOOL, OBJ(hollow), .after = hollow_set,
	  .dflt = "off", .pov = "Hollow" },
	{ KW_NO_SHADOW, SCH_FLAG, OBJ(no_shadow), .pov = "No_Shadow" },
	{ KW_NO_IMAGE, SCH_BOOL, OBJ(no_image), .dflt = "off",
	  .pov = "No_Image" },
	{ KW_NO_REFLECTION, SCH_BOOL, OBJ(no_reflection), .dflt = "off",
	  .pov = "No_Reflection" },
	{ KW_DOUBLE_ILLUMINATE, SCH_BOOL, OBJ(double_illuminate),
	  .dflt = "off", .pov = "Double_Illuminate" },
	{ KW_INVERSE, SCH_CUSTOM, SCH_NO_FIELD, .after = inverse,
	  .pov = "Inverse" },
};
const struct sch_block sch_object = {
	.name = "object", .kw = KW__COUNT, .parent = KW__COUNT,
	.pov = "Reference:Object Modifiers",
	SCH_ROWS(object_rows), .transforms = true, .objects = true,
};

bool ev_object_modifier(struct cursor *c, const struct item *it,
			struct ev_object *o)
{
	struct xform t;
	if (ev_try_transform(c, it, &t)) {
		apply_transform(c->E, o, &t);
		ev_check_xform(c->E, it, c->what, &o->o.xf);
		return true;
	}
	return sch_apply(&sch_object, c, it, o);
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
	if (it->kw == KW_GLOBAL_LIGHTS && s->light_group) {
		s->global_lights = cur_opt_bool(c);
		return true;
	}
	if (hint)
		cur_opt_bool(c);
	return hint;
}

/* split_union is read by kind_keyword, and a primitive's 'open' and hints
 * too, whose rows the schema makes from the kinds' (schema.c). */
static const struct sch_param union_rows[] = {
	{ KW_SPLIT_UNION, SCH_BOOL, SCH_NO_FIELD, .dflt = "on",
	  .pov = "Split_Union" },
	{ KW_GLOBAL_LIGHTS, SCH_BOOL, SCH_NO_FIELD, .dflt = "off",
	  .pov = "Light Groups" },
};
const struct sch_block sch_union = {
	.name = "union", .kw = KW_UNION, .parent = KW__COUNT,
	.pov = "Reference:Union", SCH_ROWS(union_rows), .also = &sch_object,
	.names_only = true,
};

/* ------------------------------------------------------------ primitives */

/* Blocks a read hook may enter at once (contained_by { box { } }). */
#define READER_DEPTH 4

/* A cursor seen by a kind's read hook (scene/kind.h); c is the block's,
 * or the innermost entered block's, at inner[depth - 1]. */
struct reader {
	struct sc_reader r;
	struct cursor *c;
	struct cursor inner[READER_DEPTH];
	int depth;
};

static struct cursor *cursor_of(struct sc_reader *r)
{
	struct reader *rd = (struct reader *)r;
	return rd->depth ? &rd->inner[rd->depth - 1] : rd->c;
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

static void read_floats(struct sc_reader *r, cs_real *out, size_t n,
			const char *missing)
{
	struct cursor *c = cursor_of(r);
	const struct item *it = cur_peek(c);
	if (!it)
		cur_missing(c, missing);
	/* a short list may be a vector (Parse_Vector4D: a float fills it,
	 * missing components are 0) */
	if (n <= 5 && it->kind == IT_VALUE &&
	    (it->val.type == VT_FLOAT || it->val.type == VT_VECTOR)) {
		double v[5];
		if (it->val.type == VT_VECTOR && (size_t)it->val.n > n)
			ev_error_item(c->E, it, "%s: %s, found %d components",
				      c->what, missing, it->val.n);
		value_promote(&it->val, (int)n, v);
		for (size_t i = 0; i < n; i++)
			out[i] = v[i];
		c->i++;
		return;
	}
	const struct value_array *a = it->kind == IT_VALUE &&
		it->val.type == VT_ARRAY ? it->val.u.arr : NULL;
	if (a && a->ndims == 1 && a->n != n)
		ev_error_item(c->E, it, "%s: %s, found %zu", c->what, missing,
			      a->n);
	if (!a || a->ndims != 1)
		ev_error_item(c->E, it, "%s: %s, found %s", c->what, missing,
			      ev_describe(c->E, it));
	for (size_t i = 0; i < n; i++)
		out[i] = a->elems[i].u.f;
	c->i++;
}

static const char *read_string(struct sc_reader *r, const char *missing)
{
	return cur_string(cursor_of(r), missing);
}

static const char *read_file(struct sc_reader *r, const char *name,
			     const char *what)
{
	struct cursor *c = cursor_of(r);
	const struct item *it = &c->l->v[c->i - 1];
	char *path = ev_find_beside(c->E, name, it->span);
	if (!path)
		ev_error_item(c->E, it, "%s: cannot find %s '%s'", c->what,
			      what, name);
	/* a bare name was found in a folder the user chose (Debian's
	 * POV-Ray fonts are links from the include folder to the system's
	 * font folder); a path must lead where the scene may read */
	if (strchr(name, '/') && !ev_may_read(c->E, path)) {
		cs_free(path);
		ev_error_item(c->E, it, "%s: cannot read %s '%s': it is outside "
			      "the scene's directory, the current one and the "
			      "include path (see --allow-read)", c->what, what,
			      name);
	}
	const char *kept = arena_strdup(c->E->perm, path);
	cs_free(path);
	return kept;
}

static const struct fn_program *read_function(struct sc_reader *r,
					      const char *missing)
{
	struct cursor *c = cursor_of(r);
	const struct item *it = cur_peek(c);
	if (!it)
		cur_missing(c, missing);
	if (it->kind != IT_VALUE || it->val.type != VT_FUNCTION)
		ev_error_item(c->E, it, "%s: %s, found %s", c->what, missing,
			      ev_describe(c->E, it));
	c->i++;
	return it->val.u.p;
}

static bool read_enter(struct sc_reader *r, const char *word)
{
	struct reader *rd = (struct reader *)r;
	struct cursor *c = cursor_of(r);
	const struct item *it = cur_peek(c);
	if (!it || it->kind != IT_BLOCK || strcmp(kw_name(it->kw), word) != 0)
		return false;
	assert(rd->depth < READER_DEPTH);
	c->i++;
	cur_init(&rd->inner[rd->depth++], c->E, it, kw_name(it->kw));
	return true;
}

static void read_leave(struct sc_reader *r)
{
	struct reader *rd = (struct reader *)r;
	assert(rd->depth > 0);
	struct cursor *c = cursor_of(r);
	const struct item *it = cur_next(c);
	if (it)
		cur_unexpected(c, it);
	rd->depth--;
}

static bool read_opt_vector(struct sc_reader *r, struct vec3 *out)
{
	struct cursor *c = cursor_of(r);
	const struct item *it = cur_peek(c);
	if (!it || it->kind != IT_VALUE || it->val.type != VT_VECTOR ||
	    it->val.n > 3)
		return false;
	*out = cur_vector(c, "a vector expected");
	return true;
}

/* ------------------------------------------------------------ CSG, object */

static bool add_child(struct ev *E, struct ev_object *o, const struct item *it,
		      size_t *cap, size_t *lcap)
{
	const struct ev_object *child = NULL;
	const struct ev_light *light = NULL;
	if (it->kind == IT_BLOCK && ev_is_object_keyword(it->kw)) {
		struct ev_object *made = (struct ev_object *)ev_object(E, it);
		made->made_in = o;
		child = made;
	} else if (it->kind == IT_VALUE && it->val.type == VT_OBJECT)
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

/* union { OBJECT... MODIFIERS }: children first, as POV-Ray reads them;
 * cap and lcap are the room in o's arrays of children and lights. */
static void csg_body(struct cursor *c, struct ev_object *o, size_t *cap,
		     size_t *lcap)
{
	bool modified = false;
	for (const struct item *it; (it = cur_next(c));) {
		if (add_child(c->E, o, it, cap, lcap)) {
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

/* A CSG block written where its item goes straight to the scene or to a
 * #declare (nothing collects items: a CSG inside another is made whole
 * and taken by the outer one's stream) has its children made into
 * objects as its body emits them, so that their items are dropped as
 * they go: 40 000 spheres in a union (bench/speed) held 136 MB of items
 * at once.  The block's list keeps the rest, from the first item that is
 * no child on, for csg_body; objects after it are still an error there.
 * Only there: each streamed block sets aside the scratch it began in. */
struct csg_stream {
	struct ev_stream s;	/* first: the stream is the csg_stream */
	struct ev_object *o;
	size_t cap, lcap;	/* of o's children and lights */
	bool made;		/* ev_object has finished o */
};

static bool is_csg_keyword(enum kw k)
{
	return k == KW_UNION || k == KW_MERGE || k == KW_INTERSECTION ||
	       k == KW_DIFFERENCE || k == KW_LIGHT_GROUP;
}

bool ev_csg_streams(const struct ev *E, enum kw k)
{
	return E->collecting == 0 && is_csg_keyword(k);
}

static bool csg_take(struct ev *E, struct ev_stream *s, const struct item *it)
{
	struct csg_stream *cs = (struct csg_stream *)s;
	if (s->closed || !add_child(E, cs->o, it, &cs->cap, &cs->lcap)) {
		s->closed = true;
		return false;
	}
	return true;
}

struct ev_stream *ev_csg_stream_new(struct ev *E, const struct item *blk,
				    struct arena *keep)
{
	struct csg_stream *cs = ARENA_NEW(keep, struct csg_stream);
	cs->s.take = csg_take;
	cs->s.keep = keep;
	cs->o = new_object(E, blk);
	return &cs->s;
}

/* object { LIGHT MODIFIERS } (desk.pov's lamp): a light source is an
 * object in POV-Ray; here it is an empty union that holds the light, as
 * union { light_source { } } does, so the modifiers move it. */
static struct ev_object *light_object(struct cursor *c, const struct item *it)
{
	struct item as_union = *c->blk;
	as_union.kw = KW_UNION;
	struct ev_object *o = new_object(c->E, &as_union);
	o->lights = ARENA_ARRAY(c->E->perm, const struct ev_light *, 1);
	o->lights[0] = it->kind == IT_VALUE ? it->val.u.p
					    : ev_light(c->E, it);
	o->nlights = 1;
	return o;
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
		return light_object(c, it);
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
		ev_stream_kind_params(c, o, k);
		return;
	}
	struct reader r = {
		{ read_vector, read_real, read_opt_real, read_unit, warn_last,
		  read_uv, read_count, read_word, read_mark, error_at,
		  warn_block, read_alloc, read_floats, read_string,
		  read_file, read_function, read_enter, read_leave,
		  read_opt_vector },
		c, { { 0 } }, 0,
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
		struct ev_stream *s = blk->list->stream;
		if (is_csg_keyword(blk->kw) && s) {
			struct csg_stream *cs = (struct csg_stream *)s;
			assert(s->take == csg_take && !cs->made);
			cs->made = true;
			csg_body(&c, cs->o, &cs->cap, &cs->lcap);
			return cs->o;
		}
		o = new_object(E, blk);
		if (is_csg(o->o.kind)) {
			size_t cap = 0, lcap = 0;
			csg_body(&c, o, &cap, &lcap);
			return o;
		}
		primitive_params(&c, o, blk->kw);
	}
	for (const struct item *it; (it = cur_next(&c));)
		if (!ev_object_modifier(&c, it, o) && !kind_keyword(&c, it, o))
			cur_unexpected(&c, it);
	return o;
}
