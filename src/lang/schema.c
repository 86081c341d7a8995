/*
 * schema.c: reading a block's parameters by its rows, the list of blocks,
 * the suggestions for misspelt parameters and the printed schema.  The
 * rows themselves live beside each block's evaluator; what a row cannot
 * say (a spotlight's defaults, a limit) is in its hooks there.
 */
#include "cscene.h"

#include <assert.h>
#include <stdint.h>
#include <string.h>

#include "lang/ev.h"
#include "lang/schema.h"

/* ------------------------------------------ rows read by hand-written code */

/* Object modifiers, per-object photons and transforms are still read by
 * switch statements in ev_object.c and ev_xform.c; until those read
 * these rows, the rows give names to messages and to the manual check
 * only, and must be kept in step with that code by hand. */
static const struct sch_param object_rows[] = {
	{ KW_TEXTURE, SCH_BLOCK, SCH_NO_FIELD, .pov = "Texture" },
	{ KW_PIGMENT, SCH_BLOCK, SCH_NO_FIELD, .pov = "Texture" },
	{ KW_FINISH, SCH_BLOCK, SCH_NO_FIELD, .pov = "Texture" },
	{ KW_NORMAL, SCH_BLOCK, SCH_NO_FIELD, .pov = "Texture" },
	{ KW_INTERIOR, SCH_BLOCK, SCH_NO_FIELD, .pov = "Interior" },
	{ KW_MATERIAL, SCH_BLOCK, SCH_NO_FIELD, .pov = "Material" },
	{ KW_PHOTONS, SCH_BLOCK, SCH_NO_FIELD, .pov = "Photons" },
	{ KW_BOUNDED_BY, SCH_BLOCK, SCH_NO_FIELD, .pov = "Bounded_By" },
	{ KW_CLIPPED_BY, SCH_BLOCK, SCH_NO_FIELD, .pov = "Clipped_By" },
	{ KW_HOLLOW, SCH_BOOL, SCH_NO_FIELD, .dflt = "off", .pov = "Hollow" },
	{ KW_NO_SHADOW, SCH_FLAG, SCH_NO_FIELD, .pov = "No_Shadow" },
	{ KW_NO_IMAGE, SCH_BOOL, SCH_NO_FIELD, .dflt = "off", .pov = "No_Image" },
	{ KW_NO_REFLECTION, SCH_BOOL, SCH_NO_FIELD, .dflt = "off",
	  .pov = "No_Reflection" },
	{ KW_DOUBLE_ILLUMINATE, SCH_BOOL, SCH_NO_FIELD, .dflt = "off",
	  .pov = "Double_Illuminate" },
	{ KW_INVERSE, SCH_FLAG, SCH_NO_FIELD, .pov = "Inverse" },
};
const struct sch_block sch_object = {
	.name = "object", .kw = KW__COUNT, .parent = KW__COUNT,
	.pov = "Reference:Object Modifiers",
	SCH_ROWS(object_rows), .transforms = true, .objects = true,
	.names_only = true,
};

static const struct sch_param object_photons_rows[] = {
	{ KW_TARGET, SCH_CUSTOM, SCH_NO_FIELD, .dflt = "off (1 when given)",
	  .pov = "Photons" },
	{ KW_REFRACTION, SCH_BOOL, SCH_NO_FIELD, .dflt = "off", .pov = "Photons" },
	{ KW_REFLECTION, SCH_BOOL, SCH_NO_FIELD, .dflt = "off", .pov = "Photons" },
	{ KW_COLLECT, SCH_BOOL, SCH_NO_FIELD, .dflt = "on", .pov = "Photons" },
	{ KW_PASS_THROUGH, SCH_BOOL, SCH_NO_FIELD, .dflt = "off", .pov = "Photons" },
};
const struct sch_block sch_object_photons = {
	.name = "object.photons", .kw = KW_PHOTONS, .parent = KW__COUNT,
	.pov = "Reference:Object Modifiers",
	SCH_ROWS(object_photons_rows), .names_only = true,
};

static const struct sch_param transform_rows[] = {
	{ KW_TRANSLATE, SCH_VECTOR, SCH_NO_FIELD, .pov = "Translate" },
	{ KW_ROTATE, SCH_VECTOR, SCH_NO_FIELD, .pov = "Rotate" },
	{ KW_SCALE, SCH_VECTOR, SCH_NO_FIELD, .pov = "Scale" },
	{ KW_MATRIX, SCH_CUSTOM, SCH_NO_FIELD, .pov = "Matrix Keyword" },
	{ KW_TRANSFORM, SCH_CUSTOM, SCH_NO_FIELD, .pov = "Transform" },
	{ KW_TRANSFORM, SCH_BLOCK, SCH_NO_FIELD, .pov = "Transform" },
};
const struct sch_block sch_transforms = {
	.name = "transforms", .kw = KW_TRANSFORM, .parent = KW__COUNT,
	.pov = "Reference:Transformations",
	SCH_ROWS(transform_rows), .names_only = true,
};

/* ------------------------------------------------------------ the blocks */

/* Every block: the blocks an item is most often misplaced from first,
 * since sch_owner names the first that takes it ('reflection' in a
 * sphere belongs in a finish, not in a light's photons). */
static const struct sch_block *const blocks[] = {
	&sch_object, &sch_texture, &sch_pigment, &sch_normal, &sch_finish,
	&sch_interior, &sch_material, &sch_camera, &sch_light, &sch_global,
	&sch_reflection, &sch_glass, &sch_cosine_waves, &sch_object_photons,
	&sch_light_photons, &sch_global_photons, &sch_caustics,
	&sch_transforms, &sch_pattern, &sch_patterns, &sch_default,
	&sch_sky_sphere, &sch_fog,
};
#define NBLOCKS (sizeof blocks / sizeof blocks[0])

/* ------------------------------------------------------------- reading */

static bool row_matches(const struct sch_param *p, const struct item *it)
{
	if (p->kw != it->kw)
		return false;
	return p->type == SCH_BLOCK ? it->kind == IT_BLOCK
				    : it->kind == IT_KEYWORD;
}

const struct sch_param *sch_find(const struct sch_block *b,
				 const struct item *it)
{
	for (size_t i = 0; i < b->nparams; i++)
		if (row_matches(&b->params[i], it))
			return &b->params[i];
	return NULL;
}

/* "ambient: colour expected": the keyword as written, and what its type
 * (or the row) says is expected.  In buf. */
static const char *expected(const struct sch_param *p, char *buf, size_t size)
{
	static const char *const by_type[] = {
		[SCH_FLOAT] = "a float expected",
		[SCH_INT] = "a number expected",
		[SCH_VECTOR] = "vector expected",
		[SCH_COLOUR] = "colour expected",
	};
	assert(p->type < sizeof by_type / sizeof by_type[0]);
	const char *what = p->expect ? p->expect : by_type[p->type];
	assert(what);
	snprintf(buf, size, "%s: %s", kw_name(p->kw), what);
	return buf;
}

static void read_value(struct cursor *c, const struct sch_param *p,
		       void *field)
{
	char buf[96];
	switch (p->type) {
	case SCH_FLOAT:
		*(double *)field = cur_float(c, expected(p, buf, sizeof buf));
		break;
	case SCH_INT:
		*(int *)field = cur_int(c, expected(p, buf, sizeof buf));
		break;
	case SCH_VECTOR:
		*(struct vec3 *)field = cur_vector(c, expected(p, buf, sizeof buf));
		break;
	case SCH_COLOUR:
		*(struct rgbft *)field = cur_colour(c, expected(p, buf, sizeof buf));
		break;
	case SCH_BOOL: *(bool *)field = cur_opt_bool(c); break;
	case SCH_FLAG: *(bool *)field = true; break;
	case SCH_CHOICE:
		/* enums of these fields are int-sized (C11 6.7.2.2) */
		*(int *)field = p->value;
		break;
	case SCH_BLOCK:
	case SCH_CUSTOM:
		assert(!"SCH_BLOCK and SCH_CUSTOM rows have no field");
	}
}

bool sch_apply(const struct sch_block *b, struct cursor *c,
	       const struct item *it, void *obj)
{
	const struct sch_param *p = sch_find(b, it);
	if (!p)
		return false;
	assert(!b->names_only);
	assert((p->type == SCH_BLOCK || p->type == SCH_CUSTOM) ==
	       (p->field == SCH_NO_FIELD));
	if (p->before)
		p->before(c, it, obj);
	if (p->field != SCH_NO_FIELD)
		read_value(c, p, (char *)obj + p->field);
	if (p->after)
		p->after(c, it, obj);
	return true;
}

/* ------------------------------------------------------------- lookup */

static bool opens(const struct sch_block *b, enum kw k)
{
	if (b->objects)
		return ev_is_object_keyword(k);
	return b->kw != KW__COUNT && b->kw == k;
}

/* The block made for parent, else one for any parent; a block whose
 * parent is not known (a #declare'd photons { }) is taken to be the first
 * one the keyword opens. */
const struct sch_block *sch_block_for(enum kw k, enum kw parent)
{
	const struct sch_block *any = NULL, *first = NULL;
	for (size_t i = 0; i < NBLOCKS; i++) {
		const struct sch_block *b = blocks[i];
		if (!opens(b, k))
			continue;
		if (b->parent == parent)
			return b;
		if (b->parent == KW__COUNT && !any)
			any = b;
		if (!first)
			first = b;
	}
	return any ? any : parent == KW__COUNT ? first : NULL;
}

static bool takes(const struct sch_block *b, const struct item *it)
{
	for (const struct sch_block *x = b; x; x = x->also)
		if (sch_find(x, it))
			return true;
	return b->transforms && sch_find(&sch_transforms, it);
}

/* Rows of blocks opened by no keyword (the pattern rows) are named after
 * the blocks that take them. */
const char *sch_owner(const struct item *it, enum kw k)
{
	if (it->kind != IT_KEYWORD && it->kind != IT_BLOCK)
		return NULL;
	for (size_t i = 0; i < NBLOCKS; i++) {
		const struct sch_block *b = blocks[i];
		if ((b->kw == KW__COUNT && !b->objects) || opens(b, k) ||
		    !takes(b, it))
			continue;
		return b->objects ? "an object" : kw_name(b->kw);
	}
	return NULL;
}

/* ---------------------------------------------------------- suggestions */

struct nearest {
	const char *word;
	const char *name;
	size_t distance;
};

static void consider(struct nearest *n, const struct sch_block *b)
{
	for (size_t i = 0; i < b->nparams; i++) {
		const char *name = kw_name(b->params[i].kw);
		size_t d = kw_slip_distance(n->word, name);
		if (d < n->distance) {
			n->distance = d;
			n->name = name;
		}
	}
}

const char *sch_suggest(const struct sch_block *b, const char *word)
{
	struct nearest n = { word, NULL, SIZE_MAX };
	bool transforms = false;
	for (const struct sch_block *x = b; x; x = x->also) {
		consider(&n, x);
		transforms |= x->transforms;
	}
	if (transforms)
		consider(&n, &sch_transforms);
	return n.name;
}

/* ------------------------------------------------------------ printing */

static const char *type_name(enum sch_type t)
{
	static const char *const names[] = {
		[SCH_FLOAT] = "float", [SCH_INT] = "int",
		[SCH_VECTOR] = "vector", [SCH_COLOUR] = "colour",
		[SCH_BOOL] = "bool", [SCH_FLAG] = "flag",
		[SCH_CHOICE] = "flag", [SCH_BLOCK] = "block",
		[SCH_CUSTOM] = "items",
	};
	return names[t];
}

const struct sch_block *sch_block_at(size_t i)
{
	return i < NBLOCKS ? blocks[i] : NULL;
}

void sch_print(FILE *out)
{
	for (size_t i = 0; i < NBLOCKS; i++) {
		const struct sch_block *b = blocks[i];
		for (size_t j = 0; j < b->nparams; j++) {
			const struct sch_param *p = &b->params[j];
			fprintf(out, "%s\t%s\t%s\t%s\t", b->name, kw_name(p->kw),
				type_name(p->type), p->dflt ? p->dflt : "-");
			if (p->pov)
				fprintf(out, "%s#%s\n", b->pov, p->pov);
			else
				fputs("cscene\n", out);
		}
	}
}
