/*
 * t_scope.c: the evaluator's symbol tables against a brute-force list,
 * and POV-Ray's scoping rules (#local writes the top table, #declare the
 * innermost table holding the name, else the global one).
 */
#include "cscene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "lang/scope.h"

#define NNAMES 5000

static char names[NNAMES][24];

static void make_names(void)
{
	unsigned r = 12345;
	for (int i = 0; i < NNAMES; i++) {
		r = r * 1103515245u + 12345u;
		snprintf(names[i], sizeof names[i], "N%u_%d", r % 1000, i);
	}
}

static void define(struct scope *s, size_t table, const char *name, double v)
{
	struct sym *sym = scope_slot(s, table, name);
	sym->kind = SYM_VALUE;
	sym->val = value_float(v);
}

/* Every name inserted is found with its value after the table grew many
 * times; undefined ones are gone and the others untouched. */
static void t_many_names_match_brute_force(void **state)
{
	(void)state;
	make_names();
	struct scope s;
	scope_init(&s);
	bool gone[NNAMES];
	for (int i = 0; i < NNAMES; i++) {
		define(&s, 0, names[i], i);
		gone[i] = false;
	}
	for (int i = 0; i < NNAMES; i += 3) {
		assert_true(scope_undef(&s, names[i]));
		gone[i] = true;
	}
	for (int i = 0; i < NNAMES; i++) {
		struct sym *sym = scope_find(&s, names[i]);
		if (gone[i]) {
			assert_null(sym);
		} else {
			assert_non_null(sym);
			assert_true(sym->val.u.f == i);
		}
	}
	assert_null(scope_find(&s, "not_there"));
	assert_false(scope_undef(&s, "not_there"));
	scope_fini(&s);
}

/* An undefined name can be defined again in its old slot. */
static void t_redefine_after_undef(void **state)
{
	(void)state;
	struct scope s;
	scope_init(&s);
	define(&s, 0, "A", 1);
	assert_true(scope_undef(&s, "A"));
	define(&s, 0, "A", 2);
	assert_true(scope_find(&s, "A")->val.u.f == 2);
	scope_fini(&s);
}

/* Lookup runs from the top table down; popping restores the outer view. */
static void t_inner_tables_shadow(void **state)
{
	(void)state;
	struct scope s;
	scope_init(&s);
	define(&s, 0, "L", 5);
	scope_push(&s);
	define(&s, s.ntables - 1, "L", 6);
	assert_true(scope_find(&s, "L")->val.u.f == 6);
	assert_non_null(scope_find_top(&s, "L"));
	scope_push(&s);
	assert_null(scope_find_top(&s, "L"));
	assert_true(scope_find(&s, "L")->val.u.f == 6);
	scope_pop(&s);
	scope_pop(&s);
	assert_true(scope_find(&s, "L")->val.u.f == 5);
	scope_fini(&s);
}

/* #declare writes the innermost table that holds the name (a caller's
 * local), and a new name goes to the global table. */
static void t_declare_writes_innermost(void **state)
{
	(void)state;
	struct scope s;
	scope_init(&s);
	define(&s, 0, "L", 5);
	scope_push(&s);
	define(&s, 1, "L", 6);
	scope_push(&s);
	struct sym *d = scope_declare_slot(&s, "L");
	d->val = value_float(7);
	assert_true(scope_find(&s, "L")->val.u.f == 7);
	struct sym *g = scope_declare_slot(&s, "G");
	g->kind = SYM_VALUE;
	g->val = value_float(1);
	scope_pop(&s);
	scope_pop(&s);
	assert_true(scope_find(&s, "L")->val.u.f == 5);
	assert_non_null(scope_find(&s, "G"));
	scope_fini(&s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_many_names_match_brute_force),
		cmocka_unit_test(t_redefine_after_undef),
		cmocka_unit_test(t_inner_tables_shadow),
		cmocka_unit_test(t_declare_writes_innermost),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
