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
#include "scene/kind.h"

/* ------------------------------------------------------------ the blocks */

/* Every block: the blocks an item is most often misplaced from first,
 * since sch_owner names the first that takes it ('reflection' in a
 * sphere belongs in a finish, not in a light's photons). */
static const struct sch_block *const blocks[] = {
	&sch_object, &sch_texture, &sch_pigment, &sch_normal, &sch_finish,
	&sch_interior, &sch_material, &sch_camera, &sch_light, &sch_global,
	&sch_reflection, &sch_irid, &sch_glass, &sch_cosine_waves, &sch_object_photons,
	&sch_light_photons, &sch_global_photons, &sch_caustics,
	&sch_transforms, &sch_transform, &sch_pattern, &sch_patterns,
	&sch_default, &sch_union, &sch_sky_sphere, &sch_fog, &sch_rainbow,
	&sch_media, &sch_scattering, &sch_density, &sch_radiosity,
};
#define NBLOCKS (sizeof blocks / sizeof blocks[0])

/* ------------------------------------------------------ the kinds' blocks */

/* A primitive's block takes the object modifiers (also) and the rows made
 * from its kind's row (scene/kind.h): 'open' and the hints from the
 * fields that read them, so the two cannot differ, and the kind's words.
 * They are made once, when first asked for (the evaluator and the
 * printing run on one thread), since the kinds' table is another stage's
 * data (geom/kinds.c). */
#define KINDS_MAX 64
#define KIND_ROWS_MAX 12

struct kind_block {
	struct sch_block b;
	struct sch_param rows[KIND_ROWS_MAX];
	char pov[48];		/* "Reference:" and the name capitalised */
};

static struct kind_block kind_blocks[KINDS_MAX];
static size_t nkind_blocks;

static enum kw keyword(const char *name)
{
	int k = kw_lookup(name, strlen(name), NULL);
	assert(k >= 0);
	return (enum kw)k;
}

static void add_row(struct kind_block *kb, enum kw kw, enum sch_type type,
		    const char *dflt, const char *pov)
{
	assert(kb->b.nparams < KIND_ROWS_MAX);
	kb->rows[kb->b.nparams++] = (struct sch_param){
		kw, type, SCH_NO_FIELD, .dflt = dflt, .pov = pov,
	};
}

static enum sch_type word_type(enum sc_word_type t)
{
	switch (t) {
	case SC_WORD_FLAG: return SCH_FLAG;
	case SC_WORD_BOOL: return SCH_BOOL;
	case SC_WORD_VECTOR: return SCH_VECTOR;
	case SC_WORD_BLOCK: return SCH_BLOCK;
	}
	assert(!"a word type");
	return SCH_CUSTOM;
}

static void make_kind_block(struct kind_block *kb, const struct sc_kind *k)
{
	snprintf(kb->pov, sizeof kb->pov, "Reference:%c%s",
		 k->name[0] - 'a' + 'A', k->name + 1);
	kb->b = (struct sch_block){
		.name = k->name, .kw = keyword(k->name), .parent = KW__COUNT,
		.pov = kb->pov, .params = kb->rows, .also = &sch_object,
		.names_only = true,
	};
	if (k->open)
		add_row(kb, KW_OPEN, SCH_FLAG, NULL, "open");
	if (k->sturm)
		add_row(kb, KW_STURM, SCH_BOOL, "off", "sturm");
	if (k->hierarchy)
		add_row(kb, KW_HIERARCHY, SCH_BOOL, "on", "hierarchy");
	for (size_t i = 0; i < k->nwords; i++)
		add_row(kb, keyword(k->words[i].name),
			word_type(k->words[i].type), NULL, k->words[i].pov);
}

static void make_kind_blocks(void)
{
	if (nkind_blocks)
		return;
	const struct sc_kind *k;
	for (size_t i = 0; (k = sc_kind_at(i)); i++) {
		assert(i < KINDS_MAX);
		make_kind_block(&kind_blocks[nkind_blocks++], k);
	}
}

/* The static blocks, then the kinds' */
static const struct sch_block *block_at(size_t i)
{
	make_kind_blocks();
	if (i < NBLOCKS)
		return blocks[i];
	return i - NBLOCKS < nkind_blocks ? &kind_blocks[i - NBLOCKS].b : NULL;
}

/* The block of the primitive or CSG spelt k, or NULL. */
static const struct sch_block *object_block(enum kw k)
{
	if (k == KW_UNION)
		return &sch_union;
	make_kind_blocks();
	for (size_t i = 0; i < nkind_blocks; i++)
		if (kind_blocks[i].b.kw == k)
			return &kind_blocks[i].b;
	return NULL;
}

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
	const struct sch_block *ob = k < KW__COUNT ? object_block(k) : NULL;
	if (ob)
		return ob;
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
	const struct sch_block *b;
	for (size_t i = 0; (b = block_at(i)); i++) {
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
	return block_at(i);
}

void sch_print(FILE *out)
{
	const struct sch_block *b;
	for (size_t i = 0; (b = block_at(i)); i++) {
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
