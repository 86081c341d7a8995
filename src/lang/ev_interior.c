/*
 * ev_interior.c: interior { }, material { } and cscene's glass:
 *     glass 635577                 six-digit glass code: n_d = 1.635, V_d = 57.7
 *     glass "N-BK7"                a catalogue glass by name
 *     glass IDENT                  a declared glass
 *     glass { nd 2.4175 abbe 55.3 }
 *     glass { sellmeier { <B1, B2, B3>, <C1, C2, C3> } }   (C in um^2)
 * A glass block with name "X" registers itself in the catalogue when it is
 * evaluated.  An unknown name first includes "glass.inc" from the include
 * path (once), then looks again.  A glass also sets the interior's ior to
 * its n_d, so that anything reading only ior sees the right index.
 */
#include "cscene.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "lang/ev.h"
#include "lang/schema.h"

#define GLASS_INC "glass.inc"

/* Fraunhofer lines (um) defining n_d and the Abbe number V_d. */
#define LAMBDA_D_UM 0.58756
#define LAMBDA_F_UM 0.48613
#define LAMBDA_C_UM 0.65627

static double sellmeier_index(const struct sc_glass *g, double um)
{
	double l2 = um * um, n2 = 1;
	for (int i = 0; i < 3; i++)
		n2 += g->sellmeier_b[i] * l2 / (l2 - g->sellmeier_c[i]);
	return sqrt(n2);
}

/* ---------------------------------------------------------- the catalogue */

static void register_glass(struct ev *E, const struct sc_glass *g)
{
	for (struct ev_glass *e = E->glasses; e; e = e->next) {
		if (strcmp(e->name, g->name) == 0) {
			e->glass = g;
			return;
		}
	}
	struct ev_glass *e = ARENA_NEW(E->perm, struct ev_glass);
	*e = (struct ev_glass){ g->name, g, E->glasses };
	E->glasses = e;
}

static const struct sc_glass *find_glass(struct ev *E, const char *name)
{
	for (struct ev_glass *e = E->glasses; e; e = e->next)
		if (strcmp(e->name, name) == 0)
			return e->glass;
	return NULL;
}

/* Reads glass.inc from the include path into the catalogue. */
static void load_catalogue(struct ev *E, const struct item *at)
{
	E->glass_inc_tried = true;
	char *path = eval_find_file(E->opt, GLASS_INC);
	if (!path)
		return;
	cs_free(path);
	struct item_list *l = ev_list_new(E);
	E->collecting++;
	ev_run_file(E, GLASS_INC, at->span, l);
	E->collecting--;
	if (l->n)
		ev_error_item(E, &l->v[0], GLASS_INC " may only declare glasses, "
			      "not make %s", ev_describe(E, &l->v[0]));
}

static const struct sc_glass *catalogue_glass(struct ev *E,
					      const struct item *at,
					      const char *name)
{
	const struct sc_glass *g = find_glass(E, name);
	if (!g && !E->glass_inc_tried) {
		load_catalogue(E, at);
		g = find_glass(E, name);
	}
	if (!g)
		ev_error_item(E, at, "unknown glass '%s' (not declared, and not "
			      "in " GLASS_INC ")", name);
	return g;
}

/* -------------------------------------------------------------- glasses */

/* abcdef: n_d = 1.abc, V_d = de.f */
static void glass_code(struct ev *E, const struct item *at, double code,
		       struct sc_glass *g)
{
	if (code != floor(code) || code < 100000 || code > 999999)
		ev_error_item(E, at, "a glass code has six digits (n_d = 1.abc, "
			      "V_d = de.f), not %g", code);
	long n = (long)code;
	g->kind = GLASS_ND_ABBE;
	g->nd = 1 + (double)(n / 1000) / 1000;
	g->abbe = (double)(n % 1000) / 10;
}

static void sellmeier_block(struct ev *E, const struct item *blk,
			    struct sc_glass *g)
{
	struct cursor c;
	cur_init(&c, E, blk, "sellmeier");
	struct vec3 b = cur_vector(&c, "<B1, B2, B3> expected");
	struct vec3 cc = cur_vector(&c, "<C1, C2, C3> (um^2) expected after "
				    "the B coefficients");
	if (!cur_done(&c))
		cur_unexpected(&c, cur_peek(&c));
	double bv[3] = { b.x, b.y, b.z }, cv[3] = { cc.x, cc.y, cc.z };
	memcpy(g->sellmeier_b, bv, sizeof bv);
	memcpy(g->sellmeier_c, cv, sizeof cv);
	g->kind = GLASS_SELLMEIER;
	double nd = sellmeier_index(g, LAMBDA_D_UM);
	double dn = sellmeier_index(g, LAMBDA_F_UM) - sellmeier_index(g, LAMBDA_C_UM);
	if (!isfinite(nd) || !(dn > 0))
		ev_error_item(E, blk, "sellmeier: these coefficients give no "
			      "normal dispersion across the visible range");
	g->nd = nd;
	g->abbe = (nd - 1) / dn;
}

/* The glass a glass { } block builds, and which of nd and abbe it gave. */
struct glass_read {
	struct sc_glass g;
	bool has_nd, has_abbe;
};
#define GLS(field) offsetof(struct glass_read, field)

static void glass_name(struct cursor *c, const struct item *it, void *obj)
{
	(void)it;
	struct glass_read *r = obj;
	r->g.name = arena_strdup(c->E->perm, cur_string(c, "name: a string "
							  "expected"));
}

static void nd_given(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	((struct glass_read *)obj)->has_nd = true;
}

static void abbe_given(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	((struct glass_read *)obj)->has_abbe = true;
}

static void sellmeier(struct cursor *c, const struct item *it, void *obj)
{
	sellmeier_block(c->E, it, &((struct glass_read *)obj)->g);
}

static const struct sch_param glass_rows[] = {
	{ KW_NAME, SCH_CUSTOM, SCH_NO_FIELD, .after = glass_name },
	{ KW_ND, SCH_FLOAT, GLS(g.nd), .after = nd_given },
	{ KW_ABBE, SCH_FLOAT, GLS(g.abbe), .after = abbe_given },
	{ KW_SELLMEIER, SCH_BLOCK, SCH_NO_FIELD, .after = sellmeier },
};
const struct sch_block sch_glass = {
	.name = "glass", .kw = KW_GLASS, .parent = KW__COUNT,
	SCH_ROWS(glass_rows),
};

/* glass { [IDENT] [CODE] [name "X"] [nd N abbe V] [sellmeier {...}] } */
const struct sc_glass *ev_glass_block(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "glass");
	struct sc_glass *g = ARENA_NEW(E->perm, struct sc_glass);
	const struct item *first = cur_peek(&c);
	if (first && first->kind == IT_VALUE && first->val.type == VT_GLASS) {
		*g = *(const struct sc_glass *)first->val.u.p;
		c.i++;
	}
	struct glass_read r = { *g, false, false };
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind == IT_VALUE && it->val.type == VT_FLOAT)
			glass_code(E, it, it->val.u.f, &r.g);
		else if (!sch_apply(&sch_glass, &c, it, &r))
			cur_unexpected(&c, it);
	}
	*g = r.g;
	if (r.has_nd != r.has_abbe)
		cur_missing(&c, r.has_nd ? "abbe expected with nd"
					 : "nd expected with abbe");
	if (r.has_nd) {
		if (!(g->nd > 1) || !(g->abbe > 0))
			ev_error_item(E, blk, "glass: nd must exceed 1 and abbe "
				      "be positive");
		g->kind = GLASS_ND_ABBE;
	}
	if (g->kind == GLASS_NONE)
		cur_missing(&c, "a glass code, nd and abbe, or sellmeier { } "
			    "expected");
	if (g->name)
		register_glass(E, g);
	return g;
}

/* glass CODE | glass "NAME" | glass IDENT (the keyword form). */
static const struct sc_glass *glass_argument(struct cursor *c)
{
	struct ev *E = c->E;
	const struct item *it = cur_next(c);
	if (!it)
		cur_missing(c, "glass: a glass code, name or identifier expected");
	if (it->kind == IT_VALUE && it->val.type == VT_FLOAT) {
		struct sc_glass *g = ARENA_NEW(E->perm, struct sc_glass);
		glass_code(E, it, it->val.u.f, g);
		return g;
	}
	if (it->kind == IT_VALUE && it->val.type == VT_STRING)
		return catalogue_glass(E, it, it->val.u.s);
	if (it->kind == IT_VALUE && it->val.type == VT_GLASS)
		return it->val.u.p;
	ev_error_item(E, it, "glass: a glass code, name or identifier "
		      "expected, found %s", ev_describe(E, it));
}

/* ---------------------------------------------------------------- interior */

#define INTERIOR(field) offsetof(struct sc_interior, field)

/* POV-Ray traces at least two wavelengths */
static void at_least_two(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	struct sc_interior *in = obj;
	if (in->dispersion_samples < 2)
		in->dispersion_samples = 2;
}

static void glass_keyword(struct cursor *c, const struct item *it, void *obj)
{
	(void)it;
	((struct sc_interior *)obj)->glass = *glass_argument(c);
}

static void glass_block(struct cursor *c, const struct item *it, void *obj)
{
	((struct sc_interior *)obj)->glass = *ev_glass_block(c->E, it);
}

static const struct sch_param interior_rows[] = {
	{ KW_IOR, SCH_FLOAT, INTERIOR(ior), .dflt = "1", .pov = "Refraction" },
	{ KW_DISPERSION, SCH_FLOAT, INTERIOR(dispersion), .dflt = "1",
	  .pov = "Dispersion" },
	{ KW_DISPERSION_SAMPLES, SCH_INT, INTERIOR(dispersion_samples),
	  .after = at_least_two, .dflt = "7", .pov = "Dispersion" },
	{ KW_FADE_DISTANCE, SCH_FLOAT, INTERIOR(fade_distance), .dflt = "0",
	  .pov = "Attenuation" },
	{ KW_FADE_POWER, SCH_FLOAT, INTERIOR(fade_power), .dflt = "0",
	  .pov = "Attenuation" },
	{ KW_FADE_COLOUR, SCH_COLOUR, INTERIOR(fade_colour), .dflt = "0",
	  .pov = "Attenuation" },
	{ KW_FADE_COLOR, SCH_COLOUR, INTERIOR(fade_colour), .dflt = "0",
	  .pov = "Attenuation" },
	{ KW_CAUSTICS, SCH_FLOAT, INTERIOR(caustics), .dflt = "0",
	  .pov = "Faked Caustics" },
	{ KW_MEDIA, SCH_BLOCK, SCH_NO_FIELD, .after = ev_interior_media,
	  .pov = "Media" },
	{ KW_GLASS, SCH_CUSTOM, SCH_NO_FIELD, .after = glass_keyword },
	{ KW_GLASS, SCH_BLOCK, SCH_NO_FIELD, .after = glass_block },
};
const struct sch_block sch_interior = {
	.name = "interior", .kw = KW_INTERIOR, .parent = KW__COUNT,
	.pov = "Reference:Interior", SCH_ROWS(interior_rows),
};

struct sc_interior *ev_interior(struct ev *E, const struct item *blk,
				const struct sc_interior *base)
{
	struct cursor c;
	cur_init(&c, E, blk, "interior");
	struct sc_interior *in = ARENA_NEW(E->perm, struct sc_interior);
	*in = base ? *base : sc_interior_default();
	const struct item *first = cur_peek(&c);
	if (first && first->kind == IT_VALUE && first->val.type == VT_INTERIOR) {
		*in = *(const struct sc_interior *)first->val.u.p;
		c.i++;
	}
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_interior, &c, it, in))
			cur_unexpected(&c, it);
	if (in->glass.kind != GLASS_NONE)
		in->ior = in->glass.nd;
	return in;
}

/* ---------------------------------------------------------------- material */

static void material_texture(struct cursor *c, const struct item *it,
			     void *obj)
{
	((struct ev_material *)obj)->texture = ev_texture(c->E, it, NULL);
}

static void material_interior(struct cursor *c, const struct item *it,
			      void *obj)
{
	struct ev_material *m = obj;
	m->interior = ev_interior(c->E, it, m->interior);
}

static const struct sch_param material_rows[] = {
	{ KW_TEXTURE, SCH_BLOCK, SCH_NO_FIELD, .after = material_texture,
	  .pov = "Material" },
	{ KW_INTERIOR, SCH_BLOCK, SCH_NO_FIELD, .after = material_interior,
	  .pov = "Material" },
};
const struct sch_block sch_material = {
	.name = "material", .kw = KW_MATERIAL, .parent = KW__COUNT,
	.pov = "Reference:Material", SCH_ROWS(material_rows),
	.transforms = true,
};

/* material { [IDENT] texture {...} interior {...} transforms } */
struct ev_material *ev_material(struct ev *E, const struct item *blk,
				const struct ev_material *base)
{
	struct cursor c;
	cur_init(&c, E, blk, "material");
	struct ev_material *m = ARENA_NEW(E->perm, struct ev_material);
	if (base)
		*m = *base;
	const struct item *first = cur_peek(&c);
	if (first && first->kind == IT_VALUE && first->val.type == VT_MATERIAL) {
		*m = *(const struct ev_material *)first->val.u.p;
		c.i++;
	}
	struct xform xf;
	for (const struct item *it; (it = cur_next(&c));) {
		if (sch_apply(&sch_material, &c, it, m))
			continue;
		if (!ev_try_transform(&c, it, &xf))
			cur_unexpected(&c, it);
		else if (m->texture)
			m->texture = ev_texture_transformed(E, m->texture, &xf);
	}
	return m;
}
