/*
 * t_parse: the front end against laws that do not depend on the dump
 * format: parentheses that restate the precedence change nothing, nor do
 * blanks and comments between tokens; spans nest and cover their text;
 * numbers and escapes decode as C does; every directive makes the node
 * kind ast.h promises; an unclosed opener is reported at its own line;
 * and no input, however broken, crashes, hangs or exceeds the error limit.
 */
#include "cscene.h"

#include <errno.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "base/alloc.h"
#include "base/diag.h"
#include "lang/ast.h"
#include "lang/keywords.h"
#include "lang/parse.h"

/* Parses text with diagnostics going to *messages (a malloc'd string the
 * caller frees) when messages is not NULL, else to /dev/null. */
static struct ast_list *parse_text(struct arena *a, const char *text,
				   int *nerr, char **messages)
{
	size_t size;
	FILE *f = messages ? open_memstream(messages, &size)
			   : fopen("/dev/null", "w");
	assert_non_null(f);
	diag_set_stream(f);
	const struct cs_source *src = source_from_string(a, "test", text);
	struct ast_list *items = parse_source(a, src, nerr);
	diag_set_stream(NULL);
	fclose(f);
	return items;
}

/* ast_dump of text's parse, which must succeed; free() the result. */
static char *dump_of(const char *text)
{
	struct arena a;
	arena_init(&a);
	int nerr = -1;
	struct ast_list *items = parse_text(&a, text, &nerr, NULL);
	assert_int_equal(nerr, 0);
	char *out;
	size_t size;
	FILE *f = open_memstream(&out, &size);
	ast_dump(f, items);
	fclose(f);
	arena_fini(&a);
	return out;
}

static void assert_same_tree(const char *a, const char *b)
{
	char *da = dump_of(a), *db = dump_of(b);
	if (strcmp(da, db) != 0)
		fail_msg("'%s' and '%s' parse differently:\n%s\n%s", a, b, da, db);
	free(da);
	free(db);
}

/* Precedence and associativity as POV-Ray 3.7 applies them (checked with
 * its #debug output; see tests/parse/precedence.csc): each left side must
 * parse exactly as its fully parenthesised right side.  Both sit inside
 * parentheses, where alone POV-Ray allows relational operators. */
static void t_parentheses_restate_precedence(void **state)
{
	(void)state;
	static const char *const pairs[][2] = {
		{ "1 + 2 * 3", "1 + (2 * 3)" },
		{ "1 * 2 + 3", "(1 * 2) + 3" },
		{ "5 - 2 - 1", "(5 - 2) - 1" },
		{ "6 / 2 * 3", "(6 / 2) * 3" },
		{ "-2 * 3", "(-2) * 3" },
		{ "!1 = 0", "(!1) = 0" },
		{ "1 + 2 < 4", "(1 + 2) < 4" },
		{ "2 = 2 = 1", "(2 = 2) = 1" },
		{ "0 & 0 | 1", "(0 & 0) | 1" },
		{ "1 | 1 & 0", "(1 | 1) & 0" },
		{ "1 | 0 < 0", "1 | (0 < 0)" },
		{ "a <= b != c", "(a <= b) != c" },
		{ "1 ? 0 : 1 ? 2 : 3", "1 ? 0 : (1 ? 2 : 3)" },
		{ "a | b ? c : d", "(a | b) ? c : d" },
		{ "- V.y", "-(V.y)" },
		{ "A[1].x", "(A[1]).x" },
		{ "rgb <1, 0, 0> * 0.5 + 0.25", "rgb (<1, 0, 0> * 0.5 + 0.25)" },
		{ "rgb 1 < 2", "(rgb 1) < 2" },
		{ "color red 1 + 1 green 2", "color red (1 + 1) green 2" },
		{ "<1, (2 > 1)>", "<(1), ((2 > 1))>" },
	};
	char a[128], b[128];
	for (size_t i = 0; i < sizeof pairs / sizeof *pairs; i++) {
		snprintf(a, sizeof a, "#declare X = (%s);", pairs[i][0]);
		snprintf(b, sizeof b, "#declare X = (%s);", pairs[i][1]);
		assert_same_tree(a, b);
	}
	/* Greedy items: "scale 2 -x" scales by 2 - x, as in POV-Ray. */
	assert_same_tree("sphere { 0, 1 scale 2 -x }",
			 "sphere { 0, 1 scale (2 - x) }");
	assert_same_tree("sphere { 0, 1 translate <1, 0, 0> -x }",
			 "sphere { 0, 1 translate (<1, 0, 0> - x) }");
}

/* Commas between items are separators, not items. */
static void t_commas_separate_items(void **state)
{
	(void)state;
	assert_same_tree("sphere { 0, 1, translate -x, }",
			 "sphere { 0 1 translate -x }");
	/* '<' outside parentheses starts a vector, never a comparison */
	assert_same_tree("box { <0, 0, 0>, <1, 1, 1> }",
			 "box { <0,0,0> <1,1,1> }");
}

/* A sample with a blank between every two tokens that may be separated. */
static const char sample[] =
	"#version 3.7 ; #declare A = array [ 2 ] { 1 , 2 } ; "
	"#macro M ( P , Q ) translate P * Q #end "
	"#if ( A[0] < 2 & ! 0 ) #debug \"x\" #elseif ( 1 ) #else #end "
	"#for ( I , 0 , 3 , 1 ) sphere { < I , 0 , 0 > , 0.5 "
	"pigment { color rgb < 1 , 0 , 0 > filter 0.5 } M ( 1 , 2 ) } #end "
	"#switch ( 2 ) #case ( 1 ) #break #range ( 2 , 3 ) #else #end "
	"#while ( 0 ) #end #ifdef ( A ) #end #ifndef ( B ) #end "
	"#declare C = V . x + - 1 * 2 / 3 - C . red ; #undef C "
	"color_map { [ 0 color Red ] [ 1 color red 1 ] } "
	"#default { finish { ambient 0.1 } } #include \"x.inc\" "
	"#local D = ( 1 ? 2 : 3 ) ; #warning \"w\" #error \"e\"";

/* Replaces every blank of sample with sep. */
static char *relayout(const char *sep)
{
	size_t n = 0;
	for (const char *p = sample; *p; p++)
		n += *p == ' ' ? strlen(sep) : 1;
	char *out = cs_malloc(n + 1), *o = out;
	for (const char *p = sample; *p; p++) {
		if (*p == ' ')
			o = strcpy(o, sep) + strlen(sep);
		else
			*o++ = *p;
	}
	*o = '\0';
	return out;
}

static void t_blanks_and_comments_change_nothing(void **state)
{
	(void)state;
	static const char *const seps[] = {
		"\n", " \t\r\n ", " /* c */ ", " /* a /* nested */ one */ ",
		" // line comment\n", "\f\v",
	};
	for (size_t i = 0; i < sizeof seps / sizeof *seps; i++) {
		char *text = relayout(seps[i]);
		assert_same_tree(sample, text);
		cs_free(text);
	}
}

/* Every child's span lies inside its parent's, every span inside the
 * source, and leaves span exactly their own text. */
static void check_spans(const struct ast *n, struct cs_span outer,
			const char *text)
{
	assert_true(n->span.start <= n->span.end);
	assert_true(n->span.start >= outer.start && n->span.end <= outer.end);
	const char *s = text + n->span.start;
	int len = (int)(n->span.end - n->span.start);
	if (n->kind == AST_NUMBER)
		assert_true(strtod(s, NULL) == n->num);
	if (n->kind == AST_IDENT && n->span.end - n->span.start > 0)
		assert_true(len == (int)strlen(n->str) &&
			    memcmp(s, n->str, (size_t)len) == 0);
	const struct ast *kids[] = { n->a, n->b, n->c };
	for (int i = 0; i < 3; i++)
		if (kids[i])
			check_spans(kids[i], n->span, text);
	const struct ast_list *lists[] = { n->list, n->list2 };
	for (int l = 0; l < 2; l++)
		for (uint32_t i = 0; lists[l] && i < lists[l]->n; i++)
			check_spans(lists[l]->v[i], n->span, text);
}

static void t_spans_nest(void **state)
{
	(void)state;
	struct arena a;
	arena_init(&a);
	int nerr;
	struct ast_list *items = parse_text(&a, sample, &nerr, NULL);
	assert_int_equal(nerr, 0);
	struct cs_span all = { NULL, 0, (uint32_t)strlen(sample) };
	for (uint32_t i = 0; i < items->n; i++)
		check_spans(items->v[i], all, sample);
	arena_fini(&a);
}

/* The number the parser records for text, which must be one item. */
static double number_of(struct arena *a, const char *text)
{
	int nerr;
	struct ast_list *items = parse_text(a, text, &nerr, NULL);
	assert_int_equal(nerr, 0);
	assert_int_equal(items->n, 1);
	assert_int_equal(items->v[0]->kind, AST_NUMBER);
	return items->v[0]->num;
}

static void t_numbers_read_as_strtod(void **state)
{
	(void)state;
	struct arena a;
	arena_init(&a);
	static const char *const forms[] = { "0", "42", ".5", "2.", "1e3",
					     "2.5E-2", "1e+20", "0.1",
					     "123456789012345678" };
	for (size_t i = 0; i < sizeof forms / sizeof *forms; i++)
		assert_true(number_of(&a, forms[i]) == strtod(forms[i], NULL));
	srand(7);
	for (int i = 0; i < 1000; i++) {
		double v = (double)rand() / RAND_MAX * 1e6 / (1 + rand() % 1000);
		char buf[40];
		snprintf(buf, sizeof buf, "%.17g", v);
		assert_true(number_of(&a, buf) == v);
	}
	arena_fini(&a);
}

/* The decoded text of the string literal lit. */
static const char *string_of(struct arena *a, const char *lit)
{
	int nerr;
	struct ast_list *items = parse_text(a, lit, &nerr, NULL);
	assert_int_equal(nerr, 0);
	assert_int_equal(items->v[0]->kind, AST_STRING);
	return items->v[0]->str;
}

static void t_string_escapes_decode_as_in_c(void **state)
{
	(void)state;
	struct arena a;
	arena_init(&a);
	assert_string_equal(string_of(&a, "\"\\\\ \\\" \\' \\n\\t\\r\\a\\b\\f\\v\""),
			    "\\ \" ' \n\t\r\a\b\f\v");
	/* \uXXXX becomes UTF-8 */
	assert_string_equal(string_of(&a, "\"\\u0041\\u00e9\\u20AC\""),
			    "A\xc3\xa9\xe2\x82\xac");
	assert_string_equal(string_of(&a, "\"/* no */ // comment\""),
			    "/* no */ // comment");
	assert_string_equal(string_of(&a, "\"a\nb\""), "a\nb");
	int nerr;
	parse_text(&a, "\"\\q\"", &nerr, NULL);
	assert_int_equal(nerr, 1);
	parse_text(&a, "\"\\u00\"", &nerr, NULL);
	assert_int_equal(nerr, 1);
	parse_text(&a, "\"\\u0000\"", &nerr, NULL);
	assert_int_equal(nerr, 1);
	arena_fini(&a);
}

/* text's top-level items must be of kinds[0..n). */
static void assert_kinds(const char *text, const enum ast_kind *kinds,
			 uint32_t n)
{
	struct arena a;
	arena_init(&a);
	int nerr;
	struct ast_list *items = parse_text(&a, text, &nerr, NULL);
	assert_int_equal(nerr, 0);
	assert_int_equal(items->n, n);
	for (uint32_t i = 0; i < n; i++)
		assert_int_equal(items->v[i]->kind, kinds[i]);
	arena_fini(&a);
}

#define KINDS(text, ...)                                                     \
	do {                                                                 \
		static const enum ast_kind k_[] = { __VA_ARGS__ };           \
		assert_kinds(text, k_, sizeof k_ / sizeof *k_);              \
	} while (0)

/* A '[' glued to a name or ']' indexes; any other opens a bracket list. */
static void t_index_versus_map_entry(void **state)
{
	(void)state;
	KINDS("A[1]", AST_INDEX);
	KINDS("A[1][2]", AST_INDEX);
	KINDS("A [1]", AST_IDENT, AST_BRACKET);
	KINDS("[0 color Red] [1 color Blue]", AST_BRACKET, AST_BRACKET);
	KINDS("[0 color Red][1 color Blue]", AST_BRACKET, AST_BRACKET);
	KINDS("array[3]", AST_ARRAY);
	KINDS("array [3] [4]", AST_ARRAY);
	KINDS("f(1)", AST_CALL);
	KINDS("f (1)", AST_CALL);
	KINDS("1 (1)", AST_NUMBER, AST_NUMBER);
}

/* Each directive makes the node ast.h describes for it. */
static void t_directive_kinds(void **state)
{
	(void)state;
	KINDS("#declare A = 1 #local B = 2; #undef A", AST_DECLARE,
	      AST_DECLARE, AST_UNDEF);
	KINDS("#if (1) #end #ifdef (A) #end #ifndef (A[1]) #end", AST_IF,
	      AST_IFDEF, AST_IFDEF);
	KINDS("#while (0) #end #for (I, 1, 2) #end #switch (1) #end",
	      AST_WHILE, AST_FOR, AST_SWITCH);
	KINDS("#macro M() #end #include \"a\" #version 3.7", AST_MACRO,
	      AST_INCLUDE, AST_VERSION);
	KINDS("#default { } #debug \"a\" #warning \"b\" #error \"c\" #break",
	      AST_DEFAULT, AST_MESSAGE, AST_MESSAGE, AST_MESSAGE, AST_BREAK);
	KINDS("hollow sphere { } rgb 1 color red 1, red", AST_KEYWORD,
	      AST_BLOCK, AST_COLOUR, AST_COLOUR, AST_KEYWORD);
}

/* The fields the evaluator relies on, per ast.h. */
static void t_directive_fields(void **state)
{
	(void)state;
	struct arena a;
	arena_init(&a);
	int nerr;
	struct ast_list *l = parse_text(
		&a,
		"#local A[1][2] = 3 "
		"#if (a) 1 #elseif (b) 2 #else 3 #end "
		"#for (I, 1, 9) #end "
		"#switch (x) #case (1) #range (2, 3) #else #end "
		"#ifndef (Q) #end "
		"#debug \"m\" #error \"e\" "
		"#macro M(P, Q) translate x #end",
		&nerr, NULL);
	assert_int_equal(nerr, 0);
	const struct ast *d = l->v[0], *i = l->v[1], *f = l->v[2];
	const struct ast *s = l->v[3], *nd = l->v[4], *m = l->v[7];
	assert_int_equal(d->op, 1);
	assert_string_equal(d->str, "A");
	assert_int_equal(d->list->n, 2);
	assert_int_equal(i->list2->n, 1);
	assert_int_equal(i->list2->v[0]->kind, AST_IF);
	assert_non_null(i->list2->v[0]->list2);
	assert_null(f->c);
	assert_string_equal(f->str, "I");
	assert_int_equal(s->list->n, 3);
	assert_null(s->list->v[0]->b);
	assert_non_null(s->list->v[1]->b);
	assert_int_equal(s->list->v[2]->kind, AST_ELSE);
	assert_int_equal(nd->op, 1);
	assert_int_equal(l->v[5]->op, MSG_DEBUG);
	assert_int_equal(l->v[6]->op, MSG_ERROR);
	assert_int_equal(m->list2->n, 2);
	assert_int_equal(m->list->n, 2);
	assert_int_equal(m->list->v[0]->kw, KW_TRANSLATE);
	arena_fini(&a);
}

/* The line named by "(to close 'open' at line N)" in the diagnostics for
 * text, or 0. */
static unsigned closing_line(const char *text, const char *open, int *nerr)
{
	struct arena a;
	arena_init(&a);
	char *msg;
	parse_text(&a, text, nerr, &msg);
	char needle[64];
	snprintf(needle, sizeof needle, "(to close '%s' at line ", open);
	const char *p = strstr(msg, needle);
	unsigned line = p ? (unsigned)atoi(p + strlen(needle)) : 0;
	free(msg);
	arena_fini(&a);
	return line;
}

static void t_unclosed_opener_names_its_line(void **state)
{
	(void)state;
	static const char *const openers[][2] = {
		{ "sphere {", "{" }, { "#if (1)", "#if" },
		{ "#while (1)", "#while" }, { "#macro M()", "#macro" },
		{ "#for (I, 0, 1)", "#for" }, { "f(1,", "(" },
		{ "color_map { [0", "[" },
	};
	char text[256];
	for (size_t i = 0; i < sizeof openers / sizeof *openers; i++) {
		for (unsigned k = 1; k <= 4; k++) {
			int len = 0;
			for (unsigned j = 1; j < k; j++)
				len += snprintf(text + len, sizeof text - (size_t)len,
						"box { 0, 1 }\n");
			snprintf(text + len, sizeof text - (size_t)len,
				 "%s\n  sphere { 0, 1 }\n", openers[i][0]);
			int nerr;
			assert_int_equal(closing_line(text, openers[i][1], &nerr),
					 k);
			assert_int_equal(nerr, 1);
		}
	}
	/* A closer of the wrong kind gives up there. */
	int nerr;
	assert_int_equal(closing_line("#if (1)\nbox { 0\n#end", "{", &nerr), 2);
	assert_int_equal(closing_line("box {\n#if (1) 0\n}", "#if", &nerr), 2);
	assert_int_equal(closing_line("#if (1) box {\n#else #end", "{", &nerr),
			 1);
}

/* A name before '{' is a misspelt keyword: one error, naming the keyword
 * meant when it is a typing slip away, and parsing goes on after it. */
static void t_misspelt_keyword_is_named(void **state)
{
	(void)state;
	static const char *const slips[][2] = {
		{ "sphre", "sphere" }, { "boxx", "box" },
		{ "pigmnet", "pigment" }, { "light_sorce", "light_source" },
		{ "interiour", "interior" }, { "Camera", "camera" },
	};
	for (size_t i = 0; i < sizeof slips / sizeof *slips; i++) {
		char text[128], want[128];
		snprintf(text, sizeof text, "union { %s { 0, 1 }\nbox { 0 1 } }\n",
			 slips[i][0]);
		snprintf(want, sizeof want, "unknown keyword '%s' (did you mean "
			 "'%s'?)", slips[i][0], slips[i][1]);
		struct arena a;
		arena_init(&a);
		char *msg;
		int nerr;
		parse_text(&a, text, &nerr, &msg);
		assert_int_equal(nerr, 1);
		assert_non_null(strstr(msg, want));
		free(msg);
		arena_fini(&a);
	}
}

/* Recovery at item boundaries: one error per broken item, up to the limit. */
static void t_errors_accumulate_then_stop(void **state)
{
	(void)state;
	struct arena a;
	arena_init(&a);
	for (int lines = 1; lines <= 3 * PARSE_MAX_ERRORS; lines += 7) {
		size_t cap = (size_t)lines * 32 + 1, len = 0;
		char *text = cs_malloc(cap);
		for (int i = 0; i < lines; i++)
			len += (size_t)snprintf(text + len, cap - len,
						"sphere { 0, 1 + } box { 1 }\n");
		int nerr;
		parse_text(&a, text, &nerr, NULL);
		assert_int_equal(nerr, lines < PARSE_MAX_ERRORS
					       ? lines : PARSE_MAX_ERRORS);
		cs_free(text);
	}
	arena_fini(&a);
}

/* Arbitrary bytes, NULs included, and mutations of a valid sample: the
 * parser returns, reports at most PARSE_MAX_ERRORS, and a clean parse
 * dumps. */
static void t_any_input_is_survived(void **state)
{
	(void)state;
	static const char *const pieces[] = {
		"{", "}", "(", ")", "[", "]", "<", ">", "#if", "#end", "#else",
		"\"", "/*", "*/", "\\", "rgb", "red", "array", "A[", ",", ";",
		"#declare", "?", ":", ".", "\n", "#macro", "#fopen",
	};
	size_t npieces = sizeof pieces / sizeof *pieces;
	srand(11);
	char buf[1024];
	for (int iter = 0; iter < 600; iter++) {
		size_t n;
		if (iter % 2) {
			n = (size_t)(rand() % 200);
			for (size_t i = 0; i < n; i++)
				buf[i] = (char)(rand() % 256);
		} else {
			n = strlen(sample);
			memcpy(buf, sample, n);
			for (int k = rand() % 6 + 1; k > 0; k--) {
				const char *p = pieces[(size_t)rand() % npieces];
				size_t at = (size_t)rand() % n, pl = strlen(p);
				if (n + pl < sizeof buf) {
					memmove(buf + at + pl, buf + at, n - at);
					memcpy(buf + at, p, pl);
					n += pl;
				}
			}
		}
		struct arena a;
		arena_init(&a);
		char *text = arena_memdup(&a, buf, n + 1);
		text[n] = '\0';
		struct cs_source src = { "fuzz", text, n, NULL, 0, false };
		FILE *null = fopen("/dev/null", "w");
		diag_set_stream(null);
		int nerr = -1;
		struct ast_list *items = parse_source(&a, &src, &nerr);
		assert_non_null(items);
		assert_true(nerr >= 0 && nerr <= PARSE_MAX_ERRORS);
		if (nerr == 0)
			ast_dump(null, items);
		diag_set_stream(NULL);
		fclose(null);
		arena_fini(&a);
	}
}

/* Nesting beyond the parser's stack is one located error, not a crash;
 * nesting within it parses. */
static void t_deep_nesting(void **state)
{
	(void)state;
	enum { DEEP = 100000, FINE = 1000 };
	char *text = cs_malloc(2 * DEEP + 1);
	memset(text, '(', DEEP);
	text[DEEP] = '\0';
	struct arena a;
	arena_init(&a);
	int nerr;
	parse_text(&a, text, &nerr, NULL);
	assert_int_equal(nerr, 1);
	memset(text, '(', FINE);
	text[FINE] = '1';
	memset(text + FINE + 1, ')', FINE);
	text[2 * FINE + 1] = '\0';
	struct ast_list *items = parse_text(&a, text, &nerr, NULL);
	assert_int_equal(nerr, 0);
	assert_int_equal(items->v[0]->kind, AST_NUMBER);
	arena_fini(&a);
	cs_free(text);
}

/* A file is read whole, NUL bytes included; a missing one sets errno. */
static void t_source_from_file(void **state)
{
	(void)state;
	char path[] = "/tmp/t_parse_XXXXXX";
	int fd = mkstemp(path);
	assert_true(fd >= 0);
	static const char bytes[] = "sphere\0{ 1 }\n";
	FILE *f = fdopen(fd, "wb");
	fwrite(bytes, 1, sizeof bytes - 1, f);
	fclose(f);
	struct arena a;
	arena_init(&a);
	const struct cs_source *src = source_from_file(&a, path, NULL, 7);
	assert_non_null(src);
	assert_int_equal(src->len, sizeof bytes - 1);
	assert_memory_equal(src->text, bytes, sizeof bytes);
	assert_int_equal(src->parent_offset, 7);
	assert_string_equal(src->path, path);
	remove(path);
	errno = 0;
	assert_null(source_from_file(&a, path, NULL, 0));
	assert_int_equal(errno, ENOENT);
	arena_fini(&a);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_parentheses_restate_precedence),
		cmocka_unit_test(t_commas_separate_items),
		cmocka_unit_test(t_blanks_and_comments_change_nothing),
		cmocka_unit_test(t_spans_nest),
		cmocka_unit_test(t_numbers_read_as_strtod),
		cmocka_unit_test(t_string_escapes_decode_as_in_c),
		cmocka_unit_test(t_index_versus_map_entry),
		cmocka_unit_test(t_directive_kinds),
		cmocka_unit_test(t_directive_fields),
		cmocka_unit_test(t_unclosed_opener_names_its_line),
		cmocka_unit_test(t_misspelt_keyword_is_named),
		cmocka_unit_test(t_errors_accumulate_then_stop),
		cmocka_unit_test(t_any_input_is_survived),
		cmocka_unit_test(t_deep_nesting),
		cmocka_unit_test(t_source_from_file),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
