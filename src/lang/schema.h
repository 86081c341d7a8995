/*
 * schema: the parameters each block of the language takes, one table of
 * rows per block (mandoc's mdoc_valids[], jq's builtin table).  A row
 * names the keyword, what follows it, the field it sets or the hook that
 * reads it, its default and the section of POV-Ray's reference page that
 * defines it.  A block's rows sit beside its evaluator (ev_texture.c holds
 * finish's), which reads its items through sch_apply: the hooks are that
 * file's static functions on its private structs (a camera being read,
 * a reflection block's grazing colour), so the rows and what they do are
 * read in one place.  schema.c lists the blocks, draws "did you mean"
 * suggestions from them and prints them for --list-parameters, which the
 * man page check compares with cscene.5.
 *
 * A primitive's block takes the object modifiers and rows that schema.c
 * makes from its kind's row (scene/kind.h: 'open', the hints, the kind's
 * words), so a kind's keywords are in the schema without a table here.
 *
 * A new parameter is one row in its block's table (finish_rows for a
 * finish), plus a hook when a field and a type cannot say it, and an .It
 * in the list of cscene.5 marked for the block; tests/cli/man_params.sh
 * fails until the manual has it.
 */
#ifndef CSCENE_SCHEMA_H
#define CSCENE_SCHEMA_H

#include "cscene.h"

#include <stddef.h>
#include <stdio.h>

#include "lang/keywords.h"

struct cursor;
struct item;

/* What follows the keyword, and the C type of the field it sets. */
enum sch_type {
	SCH_FLOAT,	/* a float: double */
	SCH_INT,	/* a float that must be an int: int */
	SCH_VECTOR,	/* a vector, a float promoted: struct vec3 */
	SCH_COLOUR,	/* a colour: struct rgbft */
	SCH_BOOL,	/* an optional float, on when > 0: bool */
	SCH_FLAG,	/* nothing; sets a bool */
	SCH_CHOICE,	/* nothing; stores the row's value in an int-sized enum */
	SCH_BLOCK,	/* KEYWORD { ... }: read by the row's after hook */
	SCH_CUSTOM,	/* arguments only the row's after hook knows */
};

/* A hook gets the cursor after the keyword item it, and the object the
 * block builds (the obj given to sch_apply). */
typedef void sch_hook(struct cursor *c, const struct item *it, void *obj);

#define SCH_NO_FIELD ((ptrdiff_t)-1)

struct sch_param {
	enum kw kw;
	enum sch_type type;
	ptrdiff_t field;	/* offsetof in obj, or SCH_NO_FIELD */
	int value;		/* SCH_CHOICE: what it stores */
	sch_hook *before;	/* a check before anything is read; or NULL */
	sch_hook *after;	/* after the store: limits, or the whole reading
				 * for SCH_BLOCK and SCH_CUSTOM; or NULL */
	const char *dflt;	/* the default as the manual states it; or NULL */
	const char *pov;	/* section of the block's POV-Ray page defining
				 * it; NULL: a cscene extension */
	const char *expect;	/* "rays per steradian expected": the message
				 * when the value is wrong; NULL: by type */
};

struct sch_block {
	/* "finish", "light_source.photons": as --list-parameters and the
	 * manual's markers name it (messages name the keyword written) */
	const char *name;
	enum kw kw;		/* the keyword that opens it; KW__COUNT: none,
				 * its rows are part of other blocks */
	enum kw parent;		/* the block it is in; KW__COUNT: any */
	const char *pov;	/* POV-Ray 3.7's reference page; NULL: cscene's own */
	const struct sch_param *params;
	size_t nparams;
	/* rows it takes as well, read through their own block (the pattern
	 * modifiers of a pigment): for names only */
	const struct sch_block *also;
	bool transforms;	/* takes translate, rotate, ... (sch_transforms) */
	bool objects;		/* opened by every object keyword instead */
	/* not read through sch_apply but by code that says what each row
	 * does (set_pattern): its rows name the parameters for messages and
	 * the manual */
	bool names_only;
};

#define SCH_ROWS(a) .params = (a), .nparams = sizeof (a) / sizeof (a)[0]

/* The blocks, each defined beside the code that reads it. */
extern const struct sch_block sch_finish, sch_reflection, sch_irid;
extern const struct sch_block sch_pattern, sch_patterns;
extern const struct sch_block sch_pigment, sch_normal, sch_texture;
extern const struct sch_block sch_cosine_waves, sch_default;
extern const struct sch_block sch_interior, sch_glass, sch_material;
extern const struct sch_block sch_light, sch_light_photons;
extern const struct sch_block sch_camera;
extern const struct sch_block sch_sky_sphere, sch_fog, sch_rainbow;
extern const struct sch_block sch_media, sch_scattering, sch_density;
extern const struct sch_block sch_radiosity;
extern const struct sch_block sch_global, sch_global_photons, sch_caustics;
extern const struct sch_block sch_transforms, sch_transform;
extern const struct sch_block sch_object, sch_object_photons, sch_union;

/* The row of b (not of b->also) for the item it: a keyword, or a block
 * for SCH_BLOCK rows; NULL when b has none. */
const struct sch_param *sch_find(const struct sch_block *b,
				 const struct item *it);
/* When b has a row for it, reads it into obj and returns true. */
bool sch_apply(const struct sch_block *b, struct cursor *c,
	       const struct item *it, void *obj);
/* The block opened by keyword k inside a block opened by parent (either
 * KW__COUNT when unknown); NULL when no schema describes it. */
const struct sch_block *sch_block_for(enum kw k, enum kw parent);
/* The parameter of b (with its also and transforms) nearest to word, when
 * it is near enough to be a misspelling of it; NULL otherwise. */
const char *sch_suggest(const struct sch_block *b, const char *word);
/* The keyword of another block than the one opened by k that takes the
 * item it ("interior" for 'ior'; "object" for an object modifier), or
 * NULL when none does. */
const char *sch_owner(const struct item *it, enum kw k);
/* The i-th of all blocks; NULL past the last. */
const struct sch_block *sch_block_at(size_t i);
/* One line per row, tab-separated: block, keyword, type, default ("-":
 * none) and POV-Ray's reference page#section ("cscene": an extension). */
void sch_print(FILE *out);

#endif
