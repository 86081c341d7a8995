/*
 * ast: the syntax tree the parser builds and the evaluator walks.  The grammar
 * is deliberately generic about scene items: a block is "keyword { items }"
 * and an item list is a sequence of expressions, bare keywords, blocks,
 * bracketed lists and directives.  Which items a `sphere` or a `finish`
 * accepts, and in what order, is decided by the evaluator.  That is what
 * lets a #macro body, an #if branch or an #include emit a fragment such as
 * "translate x" anywhere, as POV-Ray's token-level macros do.
 *
 * Every node lives in the parse arena and carries the span it covers.
 * Fields are shared by kinds; the comment on each kind says which it uses.
 */
#ifndef CSCENE_AST_H
#define CSCENE_AST_H

#include "cscene.h"

#include <stdio.h>

#include "base/alloc.h"
#include "lang/keywords.h"

struct ast;

/* A growable array of nodes, in the parse arena. */
struct ast_list {
	struct ast **v;
	uint32_t n, cap;
};

/* Binary and unary operators beyond single characters. */
enum ast_op {
	OP_LE = 256,	/* <= */
	OP_GE,		/* >= */
	OP_NE,		/* != */
	/* '+', '-', '*', '/', '<', '>', '=', '&', '|', '!' are themselves */
};

/* Message directives. */
enum ast_message { MSG_DEBUG, MSG_WARNING, MSG_ERROR };

enum ast_kind {
	/* ---------------------------------------------------- expressions */
	AST_NUMBER,	/* num */
	AST_STRING,	/* str: the decoded text (escapes applied) */
	AST_IDENT,	/* str: the name as written */
	AST_VECTOR,	/* list: 2..5 component expressions of <...> */
	AST_UNARY,	/* op ('-', '+', '!'), a */
	AST_BINARY,	/* op, a, b */
	AST_TERNARY,	/* a ? b : c */
	AST_CALL,	/* str: function or macro name; list: arguments
			 * (expressions or blocks), may be empty */
	AST_MEMBER,	/* a . str (x y z t u v red green blue filter
			 * transmit gray, as written) */
	AST_INDEX,	/* a [ b ] */
	AST_COLOUR,	/* kw: KW_RGB..KW_SRGBFT, or KW_COLOR for a bare
			 * 'color'/'colour' prefix; a: operand (NULL for
			 * 'color red 1 ...' with no base); list: component
			 * settings (AST_COMPONENT), may be empty */
	AST_COMPONENT,	/* kw: KW_RED..KW_GREY; a: value ('color ... red a') */
	AST_ARRAY,	/* list: dimension expressions; a: initialiser
			 * (AST_INIT) or NULL */
	AST_INIT,	/* list: elements, each an expression, a block or
			 * a nested AST_INIT ('{ ... }' of an array) */

	/* ---------------------------------------------------------- items */
	AST_BLOCK,	/* kw '{' list '}': kw is the keyword, list the items;
			 * op 1: "function W, H { ... }" (height_field's
			 * image of a function): W, H and the function */
	AST_KEYWORD,	/* a bare keyword item such as 'hollow' or 'ambient'
			 * (its argument, if any, is the next item): kw;
			 * kw KW_DIR_* stands for a file directive (#fopen,
			 * #read, ...), an error only when it runs */
	AST_BRACKET,	/* '[' list ']': a map entry in colour_map etc. */

	/* ----------------------------------------------------- directives */
	AST_DECLARE,	/* #declare (op 0) or #local (op 1): str is the
			 * name, list the index expressions of 'A[i][j] ='
			 * (NULL when none), a the value (expression or
			 * block); b: 'deprecated' message (a string
			 * expression whose op is 1 for 'once') or NULL */
	AST_UNDEF,	/* str */
	AST_IF,		/* #if (a) list [#else list2] #end; #elseif
			 * becomes a nested AST_IF alone in list2; also an
			 * expression, '(#if (c) x #else y #end)' */
	AST_IFDEF,	/* #ifdef (op 0) / #ifndef (op 1) (a) list [#else
			 * list2] #end; a is an AST_IDENT or AST_INDEX */
	AST_WHILE,	/* #while (a) list #end */
	AST_FOR,	/* #for (str, a, b [, c]) list #end; c NULL: step 1 */
	AST_SWITCH,	/* #switch (a) list #end; list holds AST_CASE and
			 * AST_ELSE clauses in order (an AST_ELSE anywhere
			 * but first, as POV-Ray allows) */
	AST_CASE,	/* #case (a) list, or #range (a, b) list (b NULL for
			 * #case); the list runs until #break or the next
			 * clause (POV-Ray falls through; see eval) */
	AST_ELSE,	/* #else list, inside #switch */
	AST_BREAK,	/* #break */
	AST_MACRO,	/* #macro str (list2: AST_IDENT parameters) list #end;
			 * op 1: a body whose brackets and directives cross
			 * (token-level), kept unparsed with its span in a
			 * (an AST_ERROR) and reported when called */
	AST_INCLUDE,	/* #include a */
	AST_VERSION,	/* #version a */
	AST_DEFAULT,	/* #default { list } */
	AST_MESSAGE,	/* op: MSG_DEBUG/WARNING/ERROR; a: the text */
	AST_ERROR,	/* a syntax error already reported; evaluation does
			 * not run when the parse had errors */
};

struct ast {
	enum ast_kind kind;
	struct cs_span span;
	int op;
	enum kw kw;
	double num;
	const char *str;
	struct ast *a, *b, *c;
	struct ast_list *list, *list2;
};

/* Builders used by the grammar's actions.  All results are in P's arena. */
struct cs_parser;
struct ast_list *ast_list_new(struct cs_parser *P);
struct ast_list *ast_list_append(struct cs_parser *P, struct ast_list *l,
				 struct ast *n);
struct ast *ast_new(struct cs_parser *P, enum ast_kind kind,
		    struct cs_span span);

/* Writes n as an S-expression, one node per line, indented (the tests'
 * tests/parse/NAME.ast format). */
void ast_dump(FILE *f, const struct ast_list *items);

#endif
