/*
 * ev_object.c: objects as POV-Ray spells them: the parameters at the head
 * of each primitive's block (sphere { CENTRE, RADIUS ... }), CSG children,
 * object { Ident ... }, and the modifiers every object accepts
 * (Parse_Object_Mods): transforms, texture, pigment, finish, normal,
 * interior, material, photons, and the flags.  Meshes, polygons and the
 * spline objects are in ev_mesh.c; baking into the scene in ev_bake.c.
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "lang/ev.h"

bool ev_is_object_keyword(enum kw k)
{
	switch (k) {
	case KW_SPHERE: case KW_BOX: case KW_PLANE: case KW_CYLINDER:
	case KW_CONE: case KW_DISC: case KW_TORUS: case KW_TRIANGLE:
	case KW_SMOOTH_TRIANGLE: case KW_POLYGON: case KW_MESH: case KW_MESH2:
	case KW_PRISM: case KW_LATHE: case KW_SOR: case KW_UNION: case KW_MERGE:
	case KW_INTERSECTION: case KW_DIFFERENCE: case KW_OBJECT:
		return true;
	default:
		return false;
	}
}

static enum sc_object_kind kind_of(enum kw k)
{
	switch (k) {
	case KW_SPHERE: return OBJ_SPHERE;
	case KW_BOX: return OBJ_BOX;
	case KW_PLANE: return OBJ_PLANE;
	case KW_CYLINDER: return OBJ_CYLINDER;
	case KW_CONE: return OBJ_CONE;
	case KW_DISC: return OBJ_DISC;
	case KW_TORUS: return OBJ_TORUS;
	case KW_POLYGON: return OBJ_POLYGON;
	case KW_MESH: case KW_MESH2: return OBJ_MESH;
	case KW_PRISM: return OBJ_PRISM;
	case KW_LATHE: return OBJ_LATHE;
	case KW_SOR: return OBJ_SOR;
	case KW_UNION: return OBJ_UNION;
	case KW_MERGE: return OBJ_MERGE;
	case KW_INTERSECTION: return OBJ_INTERSECTION;
	case KW_DIFFERENCE: return OBJ_DIFFERENCE;
	default: return OBJ_TRIANGLE;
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

static void set_texture(struct cursor *c, const struct item *it,
			struct ev_object *o, struct sc_texture *t)
{
	if (o->texture && !ev_texture_is_opaque(t))
		ev_unsupported(c->E, it->span, it->frame,
			       "layering a texture that is not opaque over "
			       "another");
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
		set_texture(c, it, o, m->texture);
	o->interior = m->interior;
}

static bool block_modifier(struct cursor *c, const struct item *it,
			   struct ev_object *o)
{
	struct ev *E = c->E;
	switch (it->kw) {
	case KW_TEXTURE:
		set_texture(c, it, o, ev_texture(E, it, NULL));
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
 * (a mesh's bounding tree), split_union (how a union is bounded). */
static bool kind_keyword(struct cursor *c, const struct item *it,
			 struct ev_object *o)
{
	if (it->kind != IT_KEYWORD)
		return false;
	struct sc_object *s = &o->o;
	if (it->kw == KW_OPEN) {
		switch (s->kind) {
		case OBJ_CYLINDER: s->u.cylinder.open = true; return true;
		case OBJ_CONE: s->u.cone.open = true; return true;
		case OBJ_PRISM: s->u.prism.open = true; return true;
		case OBJ_SOR: s->u.lathe.open = true; return true;
		default: return false;
		}
	}
	bool hint = (it->kw == KW_STURM && (s->kind == OBJ_TORUS ||
					     s->kind == OBJ_LATHE ||
					     s->kind == OBJ_SOR ||
					     s->kind == OBJ_PRISM)) ||
		    (it->kw == KW_HIERARCHY && s->kind == OBJ_MESH) ||
		    (it->kw == KW_SPLIT_UNION && s->kind == OBJ_UNION);
	if (hint)
		cur_opt_bool(c);
	return hint;
}

/* ------------------------------------------------------------ primitives */

static struct vec3 unit(struct cursor *c, struct vec3 n, const char *what)
{
	double len = v3_length(n);
	if (!(len > 0))
		ev_error_item(c->E, &c->l->v[c->i - 1], "%s: the %s is zero",
			      c->what, what);
	return v3_scale(n, 1 / len);
}

static void sphere_params(struct cursor *c, struct sc_object *s)
{
	s->u.sphere.centre = cur_vector(c, "centre expected");
	s->u.sphere.radius = cur_float(c, "radius expected after the centre");
}

static void box_params(struct cursor *c, struct sc_object *s)
{
	s->u.box.corner1 = cur_vector(c, "first corner expected");
	s->u.box.corner2 = cur_vector(c, "second corner expected after the "
				      "first");
}

/* plane { NORMAL, D }: POV-Ray normalises the normal; the plane is
 * dot(p, normal) = D. */
static void plane_params(struct cursor *c, struct sc_object *s)
{
	struct vec3 n = cur_vector(c, "normal expected");
	s->u.plane.normal = unit(c, n, "normal");
	s->u.plane.distance = cur_float(c, "distance expected after the normal");
}

static void cylinder_params(struct cursor *c, struct sc_object *s)
{
	s->u.cylinder.base = cur_vector(c, "base point expected");
	s->u.cylinder.cap = cur_vector(c, "cap point expected after the base "
				       "point");
	s->u.cylinder.radius = cur_float(c, "radius expected after the cap "
					 "point");
}

static void cone_params(struct cursor *c, struct sc_object *s)
{
	s->u.cone.base = cur_vector(c, "base point expected");
	s->u.cone.base_radius = cur_float(c, "base radius expected after the "
					  "base point");
	s->u.cone.cap = cur_vector(c, "cap point expected after the base "
				   "radius");
	s->u.cone.cap_radius = cur_float(c, "cap radius expected after the "
					 "cap point");
}

static void disc_params(struct cursor *c, struct sc_object *s)
{
	s->u.disc.centre = cur_vector(c, "centre expected");
	struct vec3 n = cur_vector(c, "normal expected after the centre");
	s->u.disc.normal = unit(c, n, "normal");
	s->u.disc.radius = cur_float(c, "radius expected after the normal");
	s->u.disc.hole_radius = cur_opt_float(c, 0);
}

/* A negative radius inverts the torus, as POV-Ray does (with a warning). */
static double torus_radius(struct cursor *c, struct sc_object *s,
			   const char *msg)
{
	const struct item *it = cur_peek(c);
	double r = cur_float(c, msg);
	if (r < 0) {
		ev_warning(c->E, it->span, "torus: a negative radius inverts "
			   "the object; use 'inverse' instead");
		s->inverse = !s->inverse;
		r = -r;
	}
	return r;
}

static void torus_params(struct cursor *c, struct sc_object *s)
{
	s->u.torus.major = torus_radius(c, s, "major radius expected");
	s->u.torus.minor = torus_radius(c, s, "minor radius expected after "
					"the major radius");
}

static void triangle_params(struct cursor *c, struct sc_object *s)
{
	static const char *const msgs[3] = {
		"first corner expected", "second corner expected after the first",
		"third corner expected after the second",
	};
	for (int i = 0; i < 3; i++)
		s->u.triangle.v[i] = cur_vector(c, msgs[i]);
}

static void smooth_triangle_params(struct cursor *c, struct sc_object *s)
{
	static const char *const msgs[6] = {
		"first corner expected", "normal expected after the first corner",
		"second corner expected", "normal expected after the second corner",
		"third corner expected", "normal expected after the third corner",
	};
	for (int i = 0; i < 3; i++) {
		s->u.triangle.v[i] = cur_vector(c, msgs[2 * i]);
		struct vec3 n = cur_vector(c, msgs[2 * i + 1]);
		s->u.triangle.n[i] = unit(c, n, "normal");
	}
	s->u.triangle.smooth = true;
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

static void primitive_params(struct cursor *c, struct ev_object *o, enum kw k)
{
	struct sc_object *s = &o->o;
	switch (k) {
	case KW_SPHERE: sphere_params(c, s); break;
	case KW_BOX: box_params(c, s); break;
	case KW_PLANE: plane_params(c, s); break;
	case KW_CYLINDER: cylinder_params(c, s); break;
	case KW_CONE: cone_params(c, s); break;
	case KW_DISC: disc_params(c, s); break;
	case KW_TORUS: torus_params(c, s); break;
	case KW_TRIANGLE: triangle_params(c, s); break;
	case KW_SMOOTH_TRIANGLE: smooth_triangle_params(c, s); break;
	case KW_POLYGON: ev_polygon_params(c, o); break;
	case KW_MESH: ev_mesh_params(c, o); break;
	case KW_MESH2: ev_mesh2_params(c, o); break;
	case KW_PRISM: ev_prism_params(c, o); break;
	case KW_LATHE: ev_lathe_params(c, o); break;
	case KW_SOR: ev_sor_params(c, o); break;
	default: break;
	}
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
