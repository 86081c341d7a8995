/*
 * ev_fn.c: function { } blocks compiled into scene/fn.h's bytecode, and
 * their calls from the scene language.  POV-Ray's function language: one
 * expression over the parameters (x, y, z, with u and v for x and y, when
 * no list is given), numbers, declared floats (their values when the
 * function is made), +, -, *, /, comparisons, & | ! and ?:, the builtins
 * fn_math1/fn_math2 name, select(), and calls of declared functions; or a
 * pattern or pigment block.  A part that names no parameter is a constant
 * and is evaluated here once by the scene language's own evaluator, which
 * is what POV-Ray's function compiler's constant folding amounts to.
 */
#include "cscene.h"

#include <string.h>

#include "base/diag.h"
#include "lang/ev.h"
#include "scene/fn.h"

struct fnc {
	struct ev *E;
	const struct ast_list *params;	/* NULL: x, y, z */
	struct fn_op *code;
	size_t ncode, code_cap;
	double *k;
	size_t nk, k_cap;
	const struct fn_program **subs;
	size_t nsubs, subs_cap;
	int depth, max_depth;
};

/* The index of parameter name, -1 when it is none. */
static int param_index(const struct fnc *c, const char *name)
{
	if (!c->params) {
		static const char names[] = "xyzuv";
		if (!name[0] || name[1] || !strchr(names, name[0]))
			return -1;
		int i = (int)(strchr(names, name[0]) - names);
		return i < 3 ? i : i - 3;
	}
	for (uint32_t i = 0; i < c->params->n; i++)
		if (strcmp(c->params->v[i]->str, name) == 0)
			return (int)i;
	return -1;
}

/* Whether n reads a parameter (so cannot be folded to a constant). */
static bool uses_params(const struct fnc *c, const struct ast *n)
{
	if (!n)
		return false;
	if (n->kind == AST_IDENT && param_index(c, n->str) >= 0)
		return true;
	if (n->kind == AST_CALL || n->kind == AST_VECTOR)
		for (uint32_t i = 0; n->list && i < n->list->n; i++)
			if (uses_params(c, n->list->v[i]))
				return true;
	return uses_params(c, n->a) || uses_params(c, n->b) ||
	       uses_params(c, n->c);
}

/* CS_GROW in the scratch arena: an error unwinds the compile with
 * longjmp, which would leak heap arrays (found by fuzz_render). */
static void grow(struct fnc *c, void **arr, size_t *cap, size_t need,
		 size_t elem)
{
	if (need <= *cap)
		return;
	size_t n = *cap ? 2 * *cap : 16;
	while (n < need)
		n *= 2;
	void *p = arena_alloc(&c->E->scratch, n * elem);
	if (*cap)
		memcpy(p, *arr, *cap * elem);
	*arr = p;
	*cap = n;
}
#define GROW(c, arr, cap, need) \
	grow((c), (void **)&(arr), &(cap), (need), sizeof *(arr))

static void emit(struct fnc *c, enum fn_opcode op, int32_t arg, int pushes)
{
	GROW(c, c->code, c->code_cap, c->ncode + 1);
	c->code[c->ncode++] = (struct fn_op){ .op = (uint16_t)op, .arg = arg };
	c->depth += pushes;
	if (c->depth > c->max_depth)
		c->max_depth = c->depth;
}

static void constant(struct fnc *c, double v)
{
	GROW(c, c->k, c->k_cap, c->nk + 1);
	c->k[c->nk] = v;
	emit(c, FN_CONST, (int32_t)c->nk++, 1);
}

static int32_t sub_index(struct fnc *c, const struct fn_program *f)
{
	for (size_t i = 0; i < c->nsubs; i++)
		if (c->subs[i] == f)
			return (int32_t)i;
	GROW(c, c->subs, c->subs_cap, c->nsubs + 1);
	c->subs[c->nsubs] = f;
	return (int32_t)c->nsubs++;
}

static void compile(struct fnc *c, const struct ast *n);

static void check_depth(struct fnc *c, const struct ast *n)
{
	if (c->max_depth > FN_MAX_STACK - FN_MAX_PARAMS)
		ev_error(c->E, n->span, c->E->frame, "function: the expression "
			 "is nested too deeply");
}

static const struct fn_program *declared_function(struct fnc *c,
						  const struct ast *call)
{
	struct sym *s = scope_find(&c->E->scope, call->str);
	if (s && s->kind == SYM_VALUE && s->val.type == VT_UNSUPPORTED)
		ev_use_unsupported(c->E, call->span, call->str, &s->val);
	if (!s || s->kind != SYM_VALUE || s->val.type != VT_FUNCTION)
		ev_error(c->E, call->span, c->E->frame, "'%s': a function "
			 "expected in a function body", call->str);
	return s->val.u.p;
}

/* The arguments of a call of f, checked against its parameters. */
static void arguments(struct fnc *c, const struct ast *call,
		      const struct fn_program *f, const char *name)
{
	int n = call->list ? (int)call->list->n : 0;
	if (n != f->nparams)
		ev_error(c->E, call->span, c->E->frame, "'%s' takes %d "
			 "argument%s, %d given", name, f->nparams,
			 f->nparams == 1 ? "" : "s", n);
	for (int i = 0; i < n; i++)
		compile(c, call->list->v[i]);
}

static void call_builtin(struct fnc *c, const struct ast *n, int nargs)
{
	int i1 = fn_math1_index(n->str), i2 = fn_math2_index(n->str);
	bool minmax = strcmp(n->str, "min") == 0 || strcmp(n->str, "max") == 0;
	bool select = strcmp(n->str, "select") == 0;
	int want = i1 >= 0 ? 1 : i2 >= 0 && !minmax ? 2 : -1;
	if (i1 < 0 && i2 < 0 && !select)
		ev_error(c->E, n->span, c->E->frame, "'%s' is not a function of "
			 "function bodies", n->str);
	if ((want > 0 && nargs != want) || (minmax && nargs < 1) ||
	    (select && nargs != 3 && nargs != 4))
		ev_error(c->E, n->span, c->E->frame, "'%s' takes %s argument%s, "
			 "%d given", n->str, select ? "3 or 4" : want == 1 ?
			 "1" : minmax ? "at least 1" : "2",
			 want == 1 ? "" : "s", nargs);
	for (int i = 0; i < nargs; i++) {
		compile(c, n->list->v[i]);
		if (minmax && i > 0)
			emit(c, FN_MATH2, i2, -1);
	}
	if (i1 >= 0)
		emit(c, FN_MATH1, i1, 0);
	else if (select)
		emit(c, nargs == 3 ? FN_SELECT3 : FN_SELECT4, 0, 1 - nargs);
	else if (!minmax)
		emit(c, FN_MATH2, i2, -1);
}

static void call(struct fnc *c, const struct ast *n, int comp)
{
	int nargs = n->list ? (int)n->list->n : 0;
	if (comp < 0 && builtin_is_function(n->str)) {
		call_builtin(c, n, nargs);
		return;
	}
	const struct fn_program *f = declared_function(c, n);
	if (fn_is_colour(f) && comp < 0 && !f->pigment)
		ev_error(c->E, n->span, c->E->frame, "'%s' gives a vector: "
			 "take a component, as %s(...).x", n->str, n->str);
	if (fn_is_colour(f) && comp < 0)
		ev_error(c->E, n->span, c->E->frame, "'%s' gives a colour: "
			 "take a component, as %s(...).red", n->str, n->str);
	arguments(c, n, f, n->str);
	int32_t i = sub_index(c, f);
	if (comp < 0) {
		emit(c, FN_CALL, i, 1 - f->nparams);
	} else {
		emit(c, FN_CALL_COMP, i, 1 - f->nparams);
		c->code[c->ncode - 1].arg2 = (uint16_t)comp;
	}
}

/* F(...).red: the component's index (5: gray), -1 when it is none. */
static int component_index(const char *name)
{
	static const char *const names[] = {
		"red", "green", "blue", "filter", "transmit", "gray",
		"x", "y", "z", "t", "grey", "u", "v",
	};
	static const int index[] = { 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 5, 0, 1 };
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
		if (strcmp(names[i], name) == 0)
			return index[i];
	return -1;
}

static void binary(struct fnc *c, const struct ast *n)
{
	static const struct { int op; enum fn_opcode code; } ops[] = {
		{ '+', FN_ADD }, { '-', FN_SUB }, { '*', FN_MUL },
		{ '/', FN_DIV }, { '<', FN_LT }, { OP_LE, FN_LE },
		{ '=', FN_EQ }, { OP_GE, FN_GE }, { '>', FN_GT },
		{ OP_NE, FN_NE }, { '&', FN_AND }, { '|', FN_OR },
	};
	compile(c, n->a);
	compile(c, n->b);
	for (size_t i = 0; i < sizeof ops / sizeof ops[0]; i++)
		if (ops[i].op == n->op) {
			emit(c, ops[i].code, 0, -1);
			return;
		}
	ev_error(c->E, n->span, c->E->frame, "function: this operator is not "
		 "one of function bodies");
}

/* a ? b : c, with jumps: only the branch taken runs. */
static void ternary(struct fnc *c, const struct ast *n)
{
	compile(c, n->a);
	emit(c, FN_JUMP_IF0, 0, -1);
	size_t to_else = c->ncode - 1;
	compile(c, n->b);
	emit(c, FN_JUMP, 0, -1);
	size_t to_end = c->ncode - 1;
	c->code[to_else].arg = (int32_t)c->ncode;
	compile(c, n->c);
	c->code[to_end].arg = (int32_t)c->ncode;
}

static void compile(struct fnc *c, const struct ast *n)
{
	check_depth(c, n);
	if (!uses_params(c, n) && n->kind != AST_CALL &&
	    !(n->kind == AST_MEMBER && n->a->kind == AST_CALL)) {
		constant(c, ev_float(c->E, n, "function"));
		return;
	}
	switch (n->kind) {
	case AST_IDENT:
		emit(c, FN_ARG, param_index(c, n->str), 1);
		return;
	case AST_UNARY:
		compile(c, n->a);
		if (n->op != '+')
			emit(c, n->op == '-' ? FN_NEG : FN_NOT, 0, 0);
		return;
	case AST_BINARY: binary(c, n); return;
	case AST_TERNARY: ternary(c, n); return;
	case AST_CALL: call(c, n, -1); return;
	case AST_MEMBER:
		if (n->a->kind == AST_CALL && component_index(n->str) >= 0 &&
		    !builtin_is_function(n->a->str)) {
			call(c, n->a, component_index(n->str));
			return;
		}
		/* fall through */
	default:
		ev_error(c->E, n->span, c->E->frame, "function: a float "
			 "expression expected");
	}
}

/* function { internal(N) }: POV-Ray's internal function N; false when
 * the body is none, or one cscene lacks (then an error where used). */
static bool internal_call(struct fnc *c, const struct ast *n)
{
	if (n->kind != AST_CALL || strcmp(n->str, "internal") != 0)
		return false;
	if (!n->list || n->list->n != 1)
		ev_error(c->E, n->span, c->E->frame, "internal: one number "
			 "expected");
	double id = ev_float(c->E, n->list->v[0], "internal");
	/* the range first: a double past int's is no int to convert */
	const struct fn_internal *in = id >= 0 && id <= 1e6 && id == (int)id
		? fn_internal_at((int)id) : NULL;
	if (!in)
		ev_error(c->E, n->span, c->E->frame, "internal(%g) names no "
			 "internal function", id);
	if (!in->fn)
		return false;
	for (int i = 0; i < in->nargs; i++)
		emit(c, FN_ARG, i, 1);
	emit(c, FN_INTERNAL, (int32_t)id, 1 - in->nargs);
	return true;
}

/* function { pattern { ... } }, function { pigment { ... } },
 * function { spline { ... } } and function { transform { ... } } */
static struct fn_program *block_function(struct ev *E, const struct ast *b)
{
	struct fn_program *f = ARENA_NEW(E->perm, struct fn_program);
	f->nparams = 3;
	struct item *it = ev_block_item(E, b);
	if (b->kw == KW_SPLINE) {
		f->nparams = 1;
		f->spline = ev_spline(E, it).u.p;
		return f;
	}
	if (b->kw == KW_PIGMENT || b->kw == KW_PATTERN) {
		struct sc_pigment *p = ev_pigment(E, it, NULL);
		if (b->kw == KW_PIGMENT)
			f->pigment = p;
		else
			f->pattern = &p->pattern;
		return f;
	}
	if (b->kw == KW_TRANSFORM) {
		struct xform *xf = ARENA_NEW(E->perm, struct xform);
		*xf = ev_transform_block(E, it);
		f->transform = xf;
		return f;
	}
	ev_error(E, b->span, E->frame, "function: an expression, a pattern, "
		 "a pigment, a spline or a transform expected, found %s",
		 ev_describe(E, it));
}

/* Whether a pattern or pigment block names a pattern cscene lacks
 * (functions.inc's f_boxed = function { pattern { boxed } }): then the
 * function is declared, and an error only where it is used. */
static bool lacks_pattern(struct ev *E, const struct ast *b)
{
	struct value v;
	for (uint32_t i = 0; b->list && i < b->list->n; i++) {
		const struct ast *n = b->list->v[i];
		if ((n->kind == AST_KEYWORD || n->kind == AST_BLOCK) &&
		    kw_class_of(n->kw) == KWC_UNSUPPORTED)
			return true;
		if (n->kind == AST_IDENT && !scope_find(&E->scope, n->str) &&
		    !builtin_constant(E, n->str, &v))
			return true;
	}
	return false;
}

struct value ev_function(struct ev *E, const struct ast *blk)
{
	const struct ast *body = blk->list->v[0];
	if (body->kind == AST_BLOCK && lacks_pattern(E, body))
		return value_ptr(VT_UNSUPPORTED, blk);
	if (body->kind == AST_BLOCK)
		return value_ptr(VT_FUNCTION, block_function(E, body));
	struct fnc c = { .E = E, .params = blk->list2 };
	if (c.params && c.params->n > FN_MAX_PARAMS)
		ev_error(E, blk->span, E->frame, "function: more than %d "
			 "parameters", FN_MAX_PARAMS);
	struct fn_program *f = ARENA_NEW(E->perm, struct fn_program);
	f->nparams = c.params ? (int)c.params->n : 3;
	if (internal_call(&c, body))
		f->nparams = fn_internal_at((int)c.code[c.ncode - 1].arg)->nargs;
	else if (body->kind == AST_CALL && strcmp(body->str, "internal") == 0)
		return value_ptr(VT_UNSUPPORTED, blk);
	else
		compile(&c, body);
	f->code = arena_memdup(E->perm, c.code, c.ncode * sizeof *c.code);
	f->ncode = (uint32_t)c.ncode;
	f->k = c.nk ? arena_memdup(E->perm, c.k, c.nk * sizeof *c.k) : NULL;
	f->subs = c.nsubs ? arena_memdup(E->perm, c.subs,
					 c.nsubs * sizeof *c.subs) : NULL;
	f->max_stack = c.max_depth;
	return value_ptr(VT_FUNCTION, f);
}

struct value ev_call_function(struct ev *E, const struct ast *call,
			      const struct fn_program *f)
{
	int n = call->list ? (int)call->list->n : 0;
	if (n != f->nparams)
		ev_error(E, call->span, E->frame, "'%s' takes %d argument%s, "
			 "%d given", call->str, f->nparams,
			 f->nparams == 1 ? "" : "s", n);
	double args[FN_MAX_PARAMS];
	for (int i = 0; i < n; i++)
		args[i] = ev_float(E, call->list->v[i], "function argument");
	if (fn_is_colour(f)) {
		double c[5];
		fn_eval_colour(f, args, c);
		return value_vector(f->spline ? f->spline->dims :
				    f->transform ? 3 : 5, c);
	}
	return value_float(fn_eval(f, args));
}
