/*
 * ast.c: the builders the grammar's actions call, and ast_dump.  Builders
 * only record what was written; names are resolved, types checked and
 * values computed by the evaluator.  Everything is allocated in the parse
 * arena, so a failed parse leaks nothing.
 *
 * The dump format (tests/parse/NAME.ast, read by tests and by people):
 * one node per line, "(" kind, then the node's scalar fields on the same
 * line, then each child on its own line indented two more spaces; the
 * closing ")" ends the node's last line.  Numbers are written with the
 * shortest %.Ng (N <= 17) that reads back exactly; strings in double
 * quotes with C escapes (\\ \" \n \t \r \a \b \f \v, other control bytes
 * as \ooo, bytes >= 0x80 as they are); names and keywords bare.
 *
 *   (number 1.5)  (string "a\n")  (ident Foo)  (keyword hollow)
 *   (vector C...)  (unary - A)  (binary <= A B)  (ternary A B C)
 *   (call NAME ARG...)  (member x A)  (index A I)
 *   (colour rgb [A] (component filter V)...)  (component red V)
 *   (array DIM... [(init ELEM...)])
 *   (block sphere ITEM...)  (bracket ITEM...)
 *   (declare NAME [(indices I...)] VALUE)   "local" for #local
 *   (undef NAME)  (if C (then ITEM...) [(else ITEM...)])
 *   (ifdef REF (then ...) [(else ...)])     "ifndef" likewise
 *   (while C (do ITEM...))  (for NAME FROM TO [STEP] (do ITEM...))
 *   (switch C CLAUSE...) with (case A (do ...)), (range A B (do ...)),
 *   (else ITEM...)  (break)  (macro NAME (params (ident P)...) (do ...))
 *   (include A)  (version A)  (default ITEM...)
 *   (debug A)  (warning A)  (error A)  (syntax-error)
 * Binary operators are written as in the source: + - * / < <= = >= > !=
 * & |.  A #elseif appears as an (if ...) alone in the (else ...) of the
 * #if before it.
 */
#include "cscene.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/diag.h"
#include "lang/ast.h"
#include "lang/parser_state.h"

/* ===================================================== lists and nodes */

struct ast_list *ast_list_new(struct cs_parser *P)
{
	return ARENA_NEW(P->arena, struct ast_list);
}

/* Appends n to l (a new list when l is NULL) and returns the list.  The
 * array doubles in the arena; the old copy stays there until arena_fini. */
struct ast_list *ast_list_append(struct cs_parser *P, struct ast_list *l,
				 struct ast *n)
{
	if (!l)
		l = ast_list_new(P);
	if (l->n == l->cap) {
		uint32_t cap = l->cap ? 2 * l->cap : 4;
		struct ast **v = ARENA_ARRAY(P->arena, struct ast *, cap);
		if (l->n)
			memcpy(v, l->v, l->n * sizeof *v);
		l->v = v;
		l->cap = cap;
	}
	l->v[l->n++] = n;
	return l;
}

/* Every node carries its depth, the longest chain of nodes below it.
 * Left-associative chains (1+1+...+1, A.x.x..., A[0][0]...) do not grow
 * bison's stack, so without a limit a long one overflowed the C stack of
 * the recursive walks over the tree (ev_expr, ast_dump). */
#define AST_MAX_DEPTH 1000

struct node {
	struct ast ast;		/* first: a struct ast * is a struct node * */
	uint32_t depth;
};

static uint32_t depth_of(const struct ast *n)
{
	return n ? ((const struct node *)n)->depth : 0;
}

static uint32_t list_depth(const struct ast_list *l)
{
	uint32_t d = 0;
	for (uint32_t i = 0; l && i < l->n; i++)
		if (depth_of(l->v[i]) > d)
			d = depth_of(l->v[i]);
	return d;
}

/* Records that n sits on top of a chain depth nodes long; the first node
 * too deep is reported and stops the parse. */
static void set_depth(struct cs_parser *P, struct ast *n, uint32_t depth)
{
	((struct node *)n)->depth = depth;
	if (depth > AST_MAX_DEPTH && !P->stopped) {
		parse_error(P, n->span, "too deeply nested (more than %d "
			    "levels)", AST_MAX_DEPTH);
		P->stopped = true;
	}
}

/* n's depth from its children, once they are all attached. */
static struct ast *with_depth(struct cs_parser *P, struct ast *n)
{
	uint32_t d = depth_of(n->a);
	uint32_t sub[] = { depth_of(n->b), depth_of(n->c), list_depth(n->list),
			   list_depth(n->list2) };
	for (size_t i = 0; i < sizeof sub / sizeof *sub; i++)
		if (sub[i] > d)
			d = sub[i];
	set_depth(P, n, d + 1);
	return n;
}

struct ast *ast_new(struct cs_parser *P, enum ast_kind kind,
		    struct cs_span span)
{
	struct node *node = ARENA_NEW(P->arena, struct node);
	struct ast *n = &node->ast;
	n->kind = kind;
	n->span = span;
	node->depth = 1;
	return n;
}

static struct ast *new_a(struct cs_parser *P, enum ast_kind kind,
			 struct cs_span span, struct ast *a)
{
	struct ast *n = ast_new(P, kind, span);
	n->a = a;
	return n;
}

static struct ast *new_list(struct cs_parser *P, enum ast_kind kind,
			    struct cs_span span, struct ast_list *list)
{
	struct ast *n = ast_new(P, kind, span);
	n->list = list ? list : ast_list_new(P);
	return n;
}

/* ========================================================= expressions */

struct ast *ast_number(struct cs_parser *P, struct cs_span span, double v)
{
	struct ast *n = ast_new(P, AST_NUMBER, span);
	n->num = v;
	return n;
}

struct ast *ast_string(struct cs_parser *P, struct cs_span span,
		       const char *s)
{
	struct ast *n = ast_new(P, AST_STRING, span);
	n->str = s;
	return n;
}

struct ast *ast_ident(struct cs_parser *P, struct cs_span span,
		      const char *name)
{
	struct ast *n = ast_new(P, AST_IDENT, span);
	n->str = name;
	return n;
}

/* primary -> '<' vcomps '>'.  At least two components; the upper bound
 * depends on the use (5 for a colour, 12 for matrix) and is eval's. */
struct ast *ast_vector(struct cs_parser *P, struct cs_span span,
		       struct ast_list *components)
{
	if (components->n < 2)
		parse_error(P, span, "a vector needs at least 2 components");
	return with_depth(P, new_list(P, AST_VECTOR, span, components));
}

struct ast *ast_unary(struct cs_parser *P, struct cs_span span, int op,
		      struct ast *a)
{
	struct ast *n = new_a(P, AST_UNARY, span, a);
	n->op = op;
	return with_depth(P, n);
}

struct ast *ast_binary(struct cs_parser *P, struct cs_span span, int op,
		       struct ast *a, struct ast *b)
{
	struct ast *n = new_a(P, AST_BINARY, span, a);
	n->op = op;
	n->b = b;
	return with_depth(P, n);
}

struct ast *ast_ternary(struct cs_parser *P, struct cs_span span,
			struct ast *a, struct ast *b, struct ast *c)
{
	struct ast *n = new_a(P, AST_TERNARY, span, a);
	n->b = b;
	n->c = c;
	return with_depth(P, n);
}

struct ast *ast_call(struct cs_parser *P, struct cs_span span,
		     const char *name, struct ast_list *args)
{
	struct ast *n = new_list(P, AST_CALL, span, args);
	n->str = name;
	return with_depth(P, n);
}

struct ast *ast_member(struct cs_parser *P, struct cs_span span,
		       struct ast *a, const char *name)
{
	struct ast *n = new_a(P, AST_MEMBER, span, a);
	n->str = name;
	return with_depth(P, n);
}

/* postfix -> postfix '.' COMPONENT: .red is a member named "red". */
struct ast *ast_member_component(struct cs_parser *P, struct cs_span span,
				 struct ast *a, enum kw component)
{
	return ast_member(P, span, a, kw_name(component));
}

struct ast *ast_index(struct cs_parser *P, struct cs_span span,
		      struct ast *a, struct ast *b)
{
	struct ast *n = new_a(P, AST_INDEX, span, a);
	n->b = b;
	return with_depth(P, n);
}

/* colour -> COLOUR_OP arith | COLOR arith.  'colour' is recorded as
 * KW_COLOR, and "color rgb 1" is the same node as "rgb 1", so that
 * components written after it land in one list. */
struct ast *ast_colour(struct cs_parser *P, struct cs_span span, enum kw op,
		       struct ast *a)
{
	if (op == KW_COLOUR)
		op = KW_COLOR;
	if (op == KW_COLOR && a->kind == AST_COLOUR) {
		a->span = span;
		return a;
	}
	struct ast *n = new_list(P, AST_COLOUR, span, NULL);
	n->kw = op;
	n->a = a;
	return with_depth(P, n);
}

/* colour -> COLOR COMPONENT arith | colour COMPONENT arith: appends the
 * setting "component value" (written at comp) to colour, or to a new
 * base-less colour when colour is NULL. */
struct ast *ast_colour_part(struct cs_parser *P, struct cs_span span,
			    struct ast *colour, struct cs_span comp,
			    enum kw component, struct ast *value)
{
	if (!colour) {
		colour = new_list(P, AST_COLOUR, span, NULL);
		colour->kw = KW_COLOR;
	}
	comp.end = value->span.end;
	struct ast *c = new_a(P, AST_COMPONENT, comp, value);
	c->kw = component;
	with_depth(P, c);
	ast_list_append(P, colour->list, c);
	colour->span = span;
	/* the list only grows: its new entry is the one to weigh */
	if (depth_of(c) >= depth_of(colour))
		set_depth(P, colour, depth_of(c) + 1);
	return colour;
}

struct ast *ast_array(struct cs_parser *P, struct cs_span span,
		      struct ast_list *dims, struct ast *init)
{
	struct ast *n = new_list(P, AST_ARRAY, span, dims);
	n->a = init;
	return with_depth(P, n);
}

struct ast *ast_init(struct cs_parser *P, struct cs_span span,
		     struct ast_list *elements)
{
	return with_depth(P, new_list(P, AST_INIT, span, elements));
}

/* =============================================================== items */

struct ast *ast_block(struct cs_parser *P, struct cs_span span, enum kw kw,
		      struct ast_list *items)
{
	struct ast *n = new_list(P, AST_BLOCK, span, items);
	n->kw = kw;
	return with_depth(P, n);
}

/* value -> KEYWORD postfix: "transform T" is "transform { T }", as POV-Ray
 * reads it; no other block takes its one value without braces. */
struct ast *ast_bare_block(struct cs_parser *P, struct cs_span span,
			   enum kw kw, struct ast *value)
{
	if (kw != KW_TRANSFORM)
		parse_error(P, span, "'{' expected after '%s'", kw_name(kw));
	return ast_block(P, span, kw, ast_list_append(P, NULL, value));
}

/* block -> FUNCTION NUMBER ',' arith '{' fbody '}': a function block of
 * op 1 whose items are the width, the height and the function. */
struct ast *ast_function_image(struct cs_parser *P, struct cs_span span,
			       struct ast *width, struct ast *height,
			       struct ast *body)
{
	struct ast_list *l = ast_list_append(P, NULL, width);
	ast_list_append(P, l, height);
	ast_list_append(P, l, ast_function(P, span, NULL, body));
	struct ast *n = ast_block(P, span, KW_FUNCTION, l);
	n->op = 1;
	return n;
}

struct ast *ast_function(struct cs_parser *P, struct cs_span span,
			 struct ast_list *params, struct ast *body)
{
	struct ast *n = ast_block(P, span, KW_FUNCTION,
				  ast_list_append(P, NULL, body));
	n->list2 = params;
	return n;
}

struct ast *ast_keyword(struct cs_parser *P, struct cs_span span, enum kw kw)
{
	struct ast *n = ast_new(P, AST_KEYWORD, span);
	n->kw = kw;
	return n;
}

struct ast *ast_file(struct cs_parser *P, struct cs_span span, enum kw kw,
		     const char *handle, struct ast *file, struct ast *mode,
		     struct ast_list *items)
{
	struct ast *n = ast_keyword(P, span, kw);
	n->str = handle;
	n->a = file;
	n->b = mode;
	n->list = items;
	return n;
}

struct ast *ast_unknown_block(struct cs_parser *P, struct cs_span name_span,
			      const char *name)
{
	parse_unknown_keyword(P, name_span, name);
	return ast_new(P, AST_ERROR, name_span);
}

struct ast *ast_bracket(struct cs_parser *P, struct cs_span span,
			struct ast_list *items)
{
	return with_depth(P, new_list(P, AST_BRACKET, span, items));
}

/* items -> items error: the error becomes an AST_ERROR item, so that a
 * partial tree still shows where recovery happened. */
struct ast_list *ast_error_item(struct cs_parser *P, struct ast_list *items,
				struct cs_span span)
{
	return ast_list_append(P, items, ast_new(P, AST_ERROR, span));
}

/* ========================================================== directives */

struct ast *ast_declare(struct cs_parser *P, struct cs_span span, bool local,
			const char *name, struct ast_list *indices,
			struct ast *value)
{
	struct ast *n = new_a(P, AST_DECLARE, span, value);
	n->op = local;
	n->str = name;
	n->list = indices;
	return with_depth(P, n);
}

struct ast *ast_deprecated(struct cs_parser *P, struct cs_span span,
			   bool local, struct ast *message, const char *name,
			   struct ast_list *indices, struct ast *value)
{
	struct ast *n = ast_declare(P, span, local, name, indices, value);
	n->b = message;
	return n;
}

struct ast *ast_once(struct cs_parser *P, struct cs_span span, enum kw kw,
		     struct ast *message)
{
	if (kw != KW_ONCE)
		parse_error(P, span, "'once' or a string expected after "
			    "'deprecated', found '%s'", kw_name(kw));
	message->op = 1;
	return message;
}

struct ast *ast_undef(struct cs_parser *P, struct cs_span span,
		      const char *name)
{
	struct ast *n = ast_new(P, AST_UNDEF, span);
	n->str = name;
	return n;
}

struct ast *ast_if(struct cs_parser *P, struct cs_span span, struct ast *cond,
		   struct ast_list *then, struct ast_list *otherwise)
{
	struct ast *n = new_list(P, AST_IF, span, then);
	n->a = cond;
	n->list2 = otherwise;
	return with_depth(P, n);
}

struct ast *ast_if_split(struct cs_parser *P, struct cs_span span,
			 struct ast *cond, struct ast_list *before,
			 struct cs_span span1, enum kw kw1,
			 struct cs_span span2, enum kw kw2,
			 struct ast_list *body)
{
	struct ast_list *then = ast_list_append(P, before,
						ast_block(P, span1, kw1, body));
	struct ast_list *otherwise =
		ast_list_append(P, NULL, ast_block(P, span2, kw2, body));
	return ast_if(P, span, cond, then, otherwise);
}

/* else_part -> ELSEIF cond items else_part: a list holding one AST_IF. */
struct ast_list *ast_elseif(struct cs_parser *P, struct cs_span span,
			    struct ast *cond, struct ast_list *then,
			    struct ast_list *otherwise)
{
	return ast_list_append(P, NULL, ast_if(P, span, cond, then, otherwise));
}

struct ast *ast_ifdef(struct cs_parser *P, struct cs_span span, bool negate,
		      struct ast *name, struct ast_list *then,
		      struct ast_list *otherwise)
{
	struct ast *n = ast_if(P, span, name, then, otherwise);
	n->kind = AST_IFDEF;
	n->op = negate;
	return n;
}

struct ast *ast_while(struct cs_parser *P, struct cs_span span,
		      struct ast *cond, struct ast_list *body)
{
	struct ast *n = new_list(P, AST_WHILE, span, body);
	n->a = cond;
	return with_depth(P, n);
}

struct ast *ast_for(struct cs_parser *P, struct cs_span span, const char *name,
		    struct ast *from, struct ast *to, struct ast *step,
		    struct ast_list *body)
{
	struct ast *n = new_list(P, AST_FOR, span, body);
	n->str = name;
	n->a = from;
	n->b = to;
	n->c = step;
	return with_depth(P, n);
}

struct ast *ast_switch(struct cs_parser *P, struct cs_span span,
		       struct ast *cond, struct ast_list *clauses,
		       struct ast *otherwise)
{
	if (otherwise)
		clauses = ast_list_append(P, clauses, otherwise);
	struct ast *n = new_list(P, AST_SWITCH, span, clauses);
	n->a = cond;
	return with_depth(P, n);
}

struct ast *ast_case(struct cs_parser *P, struct cs_span span, struct ast *lo,
		     struct ast *hi, struct ast_list *body)
{
	struct ast *n = new_list(P, AST_CASE, span, body);
	n->a = lo;
	n->b = hi;
	return with_depth(P, n);
}

struct ast *ast_else(struct cs_parser *P, struct cs_span span,
		     struct ast_list *body)
{
	return with_depth(P, new_list(P, AST_ELSE, span, body));
}

struct ast *ast_break(struct cs_parser *P, struct cs_span span)
{
	return ast_new(P, AST_BREAK, span);
}

struct ast *ast_macro(struct cs_parser *P, struct cs_span span,
		      const char *name, struct ast_list *params,
		      struct ast_list *body)
{
	struct ast *n = new_list(P, AST_MACRO, span, body);
	n->str = name;
	n->list2 = params;
	return with_depth(P, n);
}

struct ast *ast_macro_tokens(struct cs_parser *P, struct cs_span span,
			     const char *name, struct ast_list *params,
			     struct cs_span body)
{
	struct ast *n = ast_macro(P, span, name, params, ast_list_new(P));
	n->op = 1;
	n->a = ast_new(P, AST_ERROR, body);
	return n;
}

/* param_list -> IDENT | param_list ',' IDENT */
struct ast_list *ast_param(struct cs_parser *P, struct ast_list *params,
			   struct cs_span span, const char *name)
{
	return ast_list_append(P, params, ast_ident(P, span, name));
}

/* #include and #version: a node of kind with its one operand. */
struct ast *ast_directive(struct cs_parser *P, struct cs_span span,
			  enum ast_kind kind, struct ast *a)
{
	return with_depth(P, new_a(P, kind, span, a));
}

struct ast *ast_default(struct cs_parser *P, struct cs_span span,
			struct ast_list *items)
{
	return with_depth(P, new_list(P, AST_DEFAULT, span, items));
}

struct ast *ast_message(struct cs_parser *P, struct cs_span span,
			enum ast_message level, struct ast *text)
{
	struct ast *n = new_a(P, AST_MESSAGE, span, text);
	n->op = (int)level;
	return with_depth(P, n);
}

/* ================================================================ dump */

static void dump_node(FILE *f, const struct ast *n, int depth);

static void newline(FILE *f, int depth)
{
	fprintf(f, "\n%*s", 2 * depth, "");
}

static void dump_children(FILE *f, const struct ast_list *l, int depth)
{
	for (uint32_t i = 0; l && i < l->n; i++) {
		newline(f, depth);
		dump_node(f, l->v[i], depth);
	}
}

/* "(name" child... ")" for a list that is not a node: (then ...) etc. */
static void dump_group(FILE *f, const char *name, const struct ast_list *l,
		       int depth)
{
	newline(f, depth);
	fprintf(f, "(%s", name);
	dump_children(f, l, depth + 1);
	fputc(')', f);
}

static void dump_child(FILE *f, const struct ast *n, int depth)
{
	if (!n)
		return;
	newline(f, depth);
	dump_node(f, n, depth);
}

/* The shortest %.Ng that reads back as v, without an exponent unless v
 * is very large or small (100, not 1e+02). */
static void dump_number(FILE *f, double v)
{
	char buf[32];
	double mag = v < 0 ? -v : v;
	bool plain = mag >= 1e-5 && mag < 1e17;
	for (int prec = 1; prec <= 17; prec++) {
		snprintf(buf, sizeof buf, "%.*g", prec, v);
		if (strtod(buf, NULL) == v && !(plain && strchr(buf, 'e')))
			break;
	}
	fputs(buf, f);
}

static void dump_string(FILE *f, const char *s)
{
	static const char plain[] = "\\\"\n\t\r\a\b\f\v";
	static const char named[] = "\\\"ntrabfv";
	fputc('"', f);
	for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
		const char *e = strchr(plain, *p);
		if (e)
			fprintf(f, "\\%c", named[e - plain]);
		else if (*p < 0x20 || *p == 0x7f)
			fprintf(f, "\\%03o", *p);
		else
			fputc(*p, f);
	}
	fputc('"', f);
}

static void dump_op(FILE *f, int op)
{
	if (op == OP_LE)
		fputs("<=", f);
	else if (op == OP_GE)
		fputs(">=", f);
	else if (op == OP_NE)
		fputs("!=", f);
	else
		fputc(op, f);
}

static const char *const kind_names[] = {
	[AST_NUMBER] = "number",	[AST_STRING] = "string",
	[AST_IDENT] = "ident",		[AST_VECTOR] = "vector",
	[AST_UNARY] = "unary",		[AST_BINARY] = "binary",
	[AST_TERNARY] = "ternary",	[AST_CALL] = "call",
	[AST_MEMBER] = "member",	[AST_INDEX] = "index",
	[AST_COLOUR] = "colour",	[AST_COMPONENT] = "component",
	[AST_ARRAY] = "array",		[AST_INIT] = "init",
	[AST_BLOCK] = "block",		[AST_KEYWORD] = "keyword",
	[AST_BRACKET] = "bracket",	[AST_DECLARE] = "declare",
	[AST_UNDEF] = "undef",		[AST_IF] = "if",
	[AST_IFDEF] = "ifdef",		[AST_WHILE] = "while",
	[AST_FOR] = "for",		[AST_SWITCH] = "switch",
	[AST_CASE] = "case",		[AST_ELSE] = "else",
	[AST_BREAK] = "break",		[AST_MACRO] = "macro",
	[AST_INCLUDE] = "include",	[AST_VERSION] = "version",
	[AST_DEFAULT] = "default",	[AST_MESSAGE] = "debug",
	[AST_ERROR] = "syntax-error",
};

static const char *node_name(const struct ast *n)
{
	static const char *const messages[] = { "debug", "warning", "error" };
	if (n->kind == AST_DECLARE && n->op)
		return "local";
	if (n->kind == AST_IFDEF && n->op)
		return "ifndef";
	if (n->kind == AST_CASE && n->b)
		return "range";
	if (n->kind == AST_MESSAGE)
		return messages[n->op];
	return kind_names[n->kind];
}

/* The scalar fields written on the node's own line. */
static void dump_head(FILE *f, const struct ast *n)
{
	fprintf(f, "(%s", node_name(n));
	switch (n->kind) {
	case AST_NUMBER:
		fputc(' ', f);
		dump_number(f, n->num);
		break;
	case AST_STRING:
		fputc(' ', f);
		dump_string(f, n->str);
		break;
	case AST_IDENT: case AST_CALL: case AST_MEMBER: case AST_DECLARE:
	case AST_UNDEF: case AST_FOR: case AST_MACRO:
		fprintf(f, " %s", n->str);
		break;
	case AST_UNARY: case AST_BINARY:
		fputc(' ', f);
		dump_op(f, n->op);
		break;
	case AST_COLOUR: case AST_COMPONENT: case AST_BLOCK: case AST_KEYWORD:
		fprintf(f, " %s", kw_name(n->kw));
		break;
	default:
		break;
	}
}

static void dump_node(FILE *f, const struct ast *n, int depth)
{
	dump_head(f, n);
	switch (n->kind) {
	case AST_IF: case AST_IFDEF:
		dump_child(f, n->a, depth + 1);
		dump_group(f, "then", n->list, depth + 1);
		if (n->list2)
			dump_group(f, "else", n->list2, depth + 1);
		break;
	case AST_DECLARE:
		if (n->list)
			dump_group(f, "indices", n->list, depth + 1);
		dump_child(f, n->a, depth + 1);
		break;
	case AST_WHILE: case AST_FOR: case AST_CASE:
		dump_child(f, n->a, depth + 1);
		dump_child(f, n->b, depth + 1);
		dump_child(f, n->c, depth + 1);
		dump_group(f, "do", n->list, depth + 1);
		break;
	case AST_MACRO:
		dump_group(f, "params", n->list2, depth + 1);
		dump_group(f, "do", n->list, depth + 1);
		break;
	case AST_ARRAY:
		dump_children(f, n->list, depth + 1);
		dump_child(f, n->a, depth + 1);
		break;
	default:
		/* expressions and the rest: a, b, c, then the list */
		dump_child(f, n->a, depth + 1);
		dump_child(f, n->b, depth + 1);
		dump_child(f, n->c, depth + 1);
		dump_children(f, n->list, depth + 1);
		break;
	}
	fputc(')', f);
}

void ast_dump(FILE *f, const struct ast_list *items)
{
	for (uint32_t i = 0; items && i < items->n; i++) {
		dump_node(f, items->v[i], 0);
		fputc('\n', f);
	}
}
