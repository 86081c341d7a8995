/*
 * t_schema.c: the block schema's rows are well formed (a row that reads
 * a value has a field, a row no value has a hook; no row shadows another;
 * every keyword reaches the evaluator as a keyword), blocks are found by
 * their parent, and misspellings get the nearest parameter and nothing
 * far from them, by the distance the parser's suggestions use too.
 */
#include "cscene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "lang/ev.h"
#include "lang/schema.h"

static bool is_read_by_hook(enum sch_type t)
{
	return t == SCH_BLOCK || t == SCH_CUSTOM;
}

/* A row with a field stores what its type reads; a row without one is
 * read by its hooks, unless hand-written code reads the block. */
static void t_rows_have_fields_or_hooks(void **state)
{
	(void)state;
	const struct sch_block *b;
	for (size_t i = 0; (b = sch_block_at(i)); i++) {
		for (size_t j = 0; j < b->nparams; j++) {
			const struct sch_param *p = &b->params[j];
			if (b->names_only) {
				assert_true(p->field == SCH_NO_FIELD);
				continue;
			}
			assert_true(is_read_by_hook(p->type) ==
				    (p->field == SCH_NO_FIELD));
			if (is_read_by_hook(p->type))
				assert_true(p->before || p->after);
		}
	}
}

static bool same_item(const struct sch_param *a, const struct sch_param *b)
{
	return a->kw == b->kw &&
	       (a->type == SCH_BLOCK) == (b->type == SCH_BLOCK);
}

/* Rows of x after row j of b (all of them when x is not b) that read
 * the same item as that row. */
static void no_other_row(const struct sch_block *b, size_t j,
			 const struct sch_block *x)
{
	for (size_t k = x == b ? j + 1 : 0; k < x->nparams; k++)
		assert_false(same_item(&b->params[j], &x->params[k]));
}

/* Two rows for one item, in a block or in the blocks it takes rows of,
 * would leave one unread. */
static void t_no_row_shadows_another(void **state)
{
	(void)state;
	const struct sch_block *b;
	for (size_t i = 0; (b = sch_block_at(i)); i++)
		for (size_t j = 0; j < b->nparams; j++)
			for (const struct sch_block *x = b; x; x = x->also)
				no_other_row(b, j, x);
}

/* The lexer returns these as KEYWORD items, which is what rows match; a
 * colour component after a pigment's colour (filter 0.9) reaches the
 * pigment as a keyword item too (tests/eval/pigment_components). */
static void t_row_keywords_are_scene_keywords(void **state)
{
	(void)state;
	const struct sch_block *b;
	for (size_t i = 0; (b = sch_block_at(i)); i++)
		for (size_t j = 0; j < b->nparams; j++) {
			enum kw_class k = kw_class_of(b->params[j].kw);
			assert_true(k == KWC_SCENE ||
				    (k == KWC_COMPONENT && b == &sch_pigment));
		}
}

static void t_block_names_are_unique(void **state)
{
	(void)state;
	const struct sch_block *a, *b;
	for (size_t i = 0; (a = sch_block_at(i)); i++)
		for (size_t j = i + 1; (b = sch_block_at(j)); j++)
			assert_string_not_equal(a->name, b->name);
}

static void t_blocks_found_by_parent(void **state)
{
	(void)state;
	assert_ptr_equal(sch_block_for(KW_FINISH, KW_SPHERE), &sch_finish);
	assert_ptr_equal(sch_block_for(KW_PHOTONS, KW_LIGHT_SOURCE),
			 &sch_light_photons);
	assert_ptr_equal(sch_block_for(KW_PHOTONS, KW_GLOBAL_SETTINGS),
			 &sch_global_photons);
	assert_ptr_equal(sch_block_for(KW_PHOTONS, KW_SPHERE),
			 &sch_object_photons);
	assert_ptr_equal(sch_block_for(KW_PHOTONS, KW__COUNT),
			 &sch_object_photons);
	assert_ptr_equal(sch_block_for(KW_REFLECTION, KW_FINISH),
			 &sch_reflection);
	assert_null(sch_block_for(KW_REFLECTION, KW_LIGHT_SOURCE));
	/* a primitive's block takes the modifiers of every object */
	assert_ptr_equal(sch_block_for(KW_BOX, KW__COUNT)->also, &sch_object);
	assert_ptr_equal(sch_block_for(KW_UNION, KW__COUNT), &sch_union);
	assert_ptr_equal(sch_block_for(KW_OBJECT, KW__COUNT), &sch_object);
	assert_null(sch_block_for(KW__COUNT, KW_FINISH));
}

static void t_suggestions_are_near(void **state)
{
	(void)state;
	assert_string_equal(sch_suggest(&sch_finish, "ambeint"), "ambient");
	assert_string_equal(sch_suggest(&sch_finish, "diffuse_"), "diffuse");
	assert_string_equal(sch_suggest(&sch_finish, "phong_szie"),
			    "phong_size");
	assert_string_equal(sch_suggest(&sch_interior, "ior_"), "ior");
	/* through also: the pattern modifiers and the pattern keywords */
	assert_string_equal(sch_suggest(&sch_pigment, "turbulense"),
			    "turbulence");
	assert_string_equal(sch_suggest(&sch_normal, "ripple"), "ripples");
	/* transforms only where the block takes them */
	assert_string_equal(sch_suggest(&sch_texture, "tranlsate"),
			    "translate");
	assert_null(sch_suggest(&sch_finish, "tranlsate"));
	/* a different word, not a slip */
	assert_null(sch_suggest(&sch_finish, "Shiny"));
	assert_null(sch_suggest(&sch_finish, "amb"));
	assert_null(sch_suggest(&sch_camera, "Cam"));
}

/* A primitive's block has the rows its kind's row makes (open, the
 * hints, its words) and takes the object modifiers; a keyword of one
 * kind's block is named as such in another's. */
static void t_kind_blocks(void **state)
{
	(void)state;
	const struct sch_block *cyl = sch_block_for(KW_CYLINDER, KW__COUNT);
	assert_string_equal(cyl->name, "cylinder");
	assert_string_equal(sch_suggest(cyl, "opne"), "open");
	assert_string_equal(sch_suggest(cyl, "no_shadw"), "no_shadow");
	assert_string_equal(sch_suggest(cyl, "translat"), "translate");
	assert_int_equal(sch_block_for(KW_SPHERE, KW__COUNT)->nparams, 0);
	const struct sch_block *m2 = sch_block_for(KW_MESH2, KW__COUNT);
	assert_string_equal(sch_suggest(m2, "face_indises"), "face_indices");
	assert_null(sch_suggest(sch_block_for(KW_MESH, KW__COUNT),
				"face_indises"));
	struct item open = { .kind = IT_KEYWORD, .kw = KW_OPEN };
	assert_string_equal(sch_owner(&open, KW_SPHERE), "cylinder");
}

/* A swap of neighbours is one edit; one edit is a slip in a short word,
 * two in a long one, and more is another word. */
static void t_slip_distance(void **state)
{
	(void)state;
	assert_int_equal(kw_slip_distance("ambeint", "ambient"), 1);
	assert_int_equal(kw_slip_distance("pigmnet", "pigment"), 1);
	assert_int_equal(kw_slip_distance("sphre", "sphere"), 1);
	assert_int_equal(kw_slip_distance("ambient", "ambient"), 0);
	assert_int_equal(kw_slip_distance("diffsue_", "diffuse"), 2);
	assert_true(kw_slip_distance("bxo", "box") == 1);
	assert_true(kw_slip_distance("bax", "box") == 1);
	assert_true(kw_slip_distance("bzz", "box") == SIZE_MAX);
	assert_true(kw_slip_distance("phong", "emission") == SIZE_MAX);
	assert_true(kw_slip_distance("abcdefghij", "abcdefg") == SIZE_MAX);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_rows_have_fields_or_hooks),
		cmocka_unit_test(t_no_row_shadows_another),
		cmocka_unit_test(t_row_keywords_are_scene_keywords),
		cmocka_unit_test(t_block_names_are_unique),
		cmocka_unit_test(t_blocks_found_by_parent),
		cmocka_unit_test(t_slip_distance),
		cmocka_unit_test(t_suggestions_are_near),
		cmocka_unit_test(t_kind_blocks),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
