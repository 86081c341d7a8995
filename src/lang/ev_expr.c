/*
 * ev_expr.c: expression values.  Arithmetic follows POV-Ray: a float meets
 * a vector by filling every component, a short vector meets a longer one
 * padded with zeros, and comparisons and logic work per component.  Two
 * extensions: the relational operators also compare two strings (by
 * strcmp, so #if (Quality = "high") works), and a division by zero is an
 * error rather than POV-Ray's warning.  A sum, difference, product or
 * quotient that overflows to infinity is an error at its operator, as a
 * builtin's non-finite result is: an infinity let into the scene reaches
 * the renderer as NaN rays.
 */
#include "cscene.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "base/diag.h"
#include "lang/ev.h"
#include "lang/parse.h"

_Noreturn void ev_type_error(struct ev *E, const struct ast *n,
			     const char *what, const char *expected,
			     const struct value *found)
{
	ev_error(E, n->span, E->frame, "%s: %s expected, found %s", what,
		 expected, value_type_name(found));
}

_Noreturn void ev_unknown(struct ev *E, struct cs_span span, const char *name)
{
	ev_error(E, span, E->frame, "'%s': unknown identifier", name);
}

double ev_float(struct ev *E, const struct ast *n, const char *what)
{
	struct value v = ev_expr(E, n);
	if (v.type != VT_FLOAT)
		ev_type_error(E, n, what, "float", &v);
	return v.u.f;
}

bool ev_truth(struct ev *E, const struct ast *n)
{
	return ev_float(E, n, "condition") != 0;
}

/* ------------------------------------------------------------ identifiers */

static struct value identifier(struct ev *E, const struct ast *n)
{
	struct sym *s = scope_find(&E->scope, n->str);
	if (s && s->deprecated && !(s->warned && s->deprecated->op)) {
		s->warned = true;
		ev_warning(E, n->span, "%s", s->deprecated->str);
	}
	if (s && s->kind == SYM_VALUE && s->val.type == VT_UNSUPPORTED)
		ev_use_unsupported(E, n->span, n->str, &s->val);
	if (s && s->kind == SYM_VALUE)
		return s->val;
	if (s)
		ev_error(E, n->span, E->frame,
			 "'%s' is a macro: call it as %s(...)", n->str, n->str);
	struct value v;
	if (builtin_constant(E, n->str, &v))
		return v;
	/* a word only function bodies know, as internal(N) */
	if (strcmp(n->str, "internal") == 0)
		ev_unsupported(E, n->span, E->frame, "'internal'");
	if (builtin_is_function(n->str))
		ev_error(E, n->span, E->frame,
			 "'%s' is a function: call it as %s(...)", n->str, n->str);
	ev_unknown(E, n->span, n->str);
}

/* matrix <v00, v01, ..., v32>: twelve floats become a transform value,
 * read by the 'matrix' keyword that precedes it. */
static struct value matrix_literal(struct ev *E, const struct ast *n)
{
	double c[12];
	for (int i = 0; i < 12; i++) {
		c[i] = ev_float(E, n->list->v[i], "matrix element");
		/* beyond float's range the determinant test says "singular" */
		if (fabs(c[i]) > 1e38)
			ev_error(E, n->list->v[i]->span, E->frame, "matrix "
				 "element %g is out of range (more than 1e38)",
				 c[i]);
	}
	struct xform *xf = ARENA_NEW(E->perm, struct xform);
	if (!xf_from_pov_matrix(c, xf))
		ev_error(E, n->span, E->frame, "the matrix is singular");
	return value_ptr(VT_TRANSFORM, xf);
}

/* Whether k floats are the coefficients of a POV-Ray polynomial of order
 * 2 to 6 ((n+1)(n+2)(n+3)/6 of them; 12 is a matrix's count, no order's). */
static bool is_poly_count(uint32_t k)
{
	return k == 10 || k == 20 || k == 35 || k == 56 || k == 84;
}

/* poly { N, <c, c, ...> }: the coefficients become a one-dimensional
 * array of floats, which the kind's read hook takes (geom/polynomial.c). */
static struct value coefficient_list(struct ev *E, const struct ast *n)
{
	struct value_array *a = ARENA_NEW(&E->scratch, struct value_array);
	a->ndims = 1;
	a->n = a->dims[0] = n->list->n;
	a->elems = ARENA_ARRAY(&E->scratch, struct value, a->n);
	for (size_t i = 0; i < a->n; i++)
		a->elems[i] = value_float(ev_float(E, n->list->v[i],
						   "coefficient"));
	return (struct value){ .type = VT_ARRAY, .u.arr = a };
}

/* <a, b, ...>: every component a float. */
static struct value vector_literal(struct ev *E, const struct ast *n)
{
	double c[5];
	uint32_t k = n->list->n;
	if (k == 12)
		return matrix_literal(E, n);
	if (is_poly_count(k))
		return coefficient_list(E, n);
	if (k < 2 || k > 5)
		ev_error(E, n->span, E->frame,
			 "a vector has 2 to 5 components (or 12 for a matrix), "
			 "not %u", k);
	for (uint32_t i = 0; i < k; i++)
		c[i] = ev_float(E, n->list->v[i], "vector component");
	return value_vector((int)k, c);
}

/* ------------------------------------------------------------- arithmetic */

static bool is_numeric(const struct value *v)
{
	return v->type == VT_FLOAT || v->type == VT_VECTOR;
}

static int terms(const struct value *v)
{
	return v->type == VT_FLOAT ? 1 : v->n;
}

static const char *op_name(int op)
{
	static char buf[2];
	switch (op) {
	case OP_LE: return "<=";
	case OP_GE: return ">=";
	case OP_NE: return "!=";
	}
	buf[0] = (char)op;
	return buf;
}

/* The inputs are finite (literals, builtins and this check see to it), so
 * a non-finite result is an overflow. */
static double checked(struct ev *E, const struct ast *n, double r)
{
	if (!isfinite(r))
		ev_error(E, n->span, E->frame, "operator '%s' overflows: the "
			 "result is not a finite number", op_name(n->op));
	return r;
}

static double apply(struct ev *E, const struct ast *n, double a, double b)
{
	switch (n->op) {
	case '+': return checked(E, n, a + b);
	case '-': return checked(E, n, a - b);
	case '*': return checked(E, n, a * b);
	case '/':
		if (b == 0)
			ev_error(E, n->span, E->frame, "division by zero");
		return checked(E, n, a / b);
	case '<': return a < b;
	case '>': return a > b;
	case OP_LE: return a <= b;
	case OP_GE: return a >= b;
	case '=': return a == b;
	case OP_NE: return a != b;
	case '&': return a != 0 && b != 0;
	case '|': return a != 0 || b != 0;
	}
	ev_error(E, n->span, E->frame, "unknown operator");
}

static bool compare_strings(const struct ast *n, int c)
{
	switch (n->op) {
	case '<': return c < 0;
	case '>': return c > 0;
	case OP_LE: return c <= 0;
	case OP_GE: return c >= 0;
	case '=': return c == 0;
	default: return c != 0;
	}
}

static bool is_relational(int op)
{
	return op == '<' || op == '>' || op == OP_LE || op == OP_GE ||
	       op == '=' || op == OP_NE;
}

/* n's operator applied to a and b, the values of its operands. */
static struct value binary_values(struct ev *E, const struct ast *n,
				  struct value a, struct value b)
{
	if (a.type == VT_STRING && b.type == VT_STRING && is_relational(n->op))
		return value_float(compare_strings(n, strcmp(a.u.s, b.u.s)));
	if (a.type == VT_FLOAT && b.type == VT_FLOAT)
		return value_float(apply(E, n, a.u.f, b.u.f));
	if (!is_numeric(&a) || !is_numeric(&b)) {
		char what[40];
		snprintf(what, sizeof what, "operator '%s'", op_name(n->op));
		ev_type_error(E, is_numeric(&a) ? n->b : n->a, what,
			      "float or vector", is_numeric(&a) ? &b : &a);
	}
	int k = terms(&a) > terms(&b) ? terms(&a) : terms(&b);
	double x[5], y[5], r[5];
	value_promote(&a, k, x);
	value_promote(&b, k, y);
	for (int i = 0; i < k; i++)
		r[i] = apply(E, n, x[i], y[i]);
	return value_vector(k, r);
}

static struct value binary(struct ev *E, const struct ast *n)
{
	struct value a = ev_expr(E, n->a);
	return binary_values(E, n, a, ev_expr(E, n->b));
}

static struct value unary(struct ev *E, const struct ast *n)
{
	struct value a = ev_expr(E, n->a);
	if (!is_numeric(&a)) {
		char what[40];
		snprintf(what, sizeof what, "operator '%c'", n->op);
		ev_type_error(E, n->a, what, "float or vector", &a);
	}
	int k = terms(&a);
	double *c = a.type == VT_FLOAT ? &a.u.f : a.u.v;
	for (int i = 0; i < k; i++)
		c[i] = n->op == '-' ? -c[i] : n->op == '!' ? c[i] == 0 : c[i];
	return a;
}

static struct value ternary(struct ev *E, const struct ast *n)
{
	return ev_expr(E, ev_truth(E, n->a) ? n->b : n->c);
}

/* ---------------------------------------------------- members and indices */

static int member_index(const char *name)
{
	static const char *const names[][3] = {
		{ "x", "u", "red" }, { "y", "v", "green" }, { "z", "blue", "" },
		{ "t", "filter", "" }, { "transmit", "", "" },
	};
	for (int i = 0; i < 5; i++)
		for (int j = 0; j < 3; j++)
			if (names[i][j][0] && strcmp(name, names[i][j]) == 0)
				return i;
	return -1;
}

/* v.x, v.red, c.gray ... */
static struct value member(struct ev *E, const struct ast *n)
{
	struct value v = ev_expr(E, n->a);
	if (v.type != VT_VECTOR)
		ev_type_error(E, n->a, "'.' component", "vector or colour", &v);
	if (strcmp(n->str, "gray") == 0 || strcmp(n->str, "grey") == 0) {
		if (v.n < 3)
			ev_error(E, n->span, E->frame,
				 "'.%s' needs a colour, found %s", n->str,
				 value_type_name(&v));
		return value_float(0.297 * v.u.v[0] + 0.589 * v.u.v[1] +
				   0.114 * v.u.v[2]);
	}
	int i = member_index(n->str);
	if (i < 0)
		ev_error(E, n->span, E->frame, "'.%s': unknown component",
			 n->str);
	if (i >= v.n)
		ev_error(E, n->span, E->frame,
			 "'.%s' needs at least %d components, found %s", n->str,
			 i + 1, value_type_name(&v));
	return value_float(v.u.v[i]);
}

/* A[i][j]: the chain of AST_INDEX nodes down to the array. */
static struct value index_value(struct ev *E, const struct ast *n)
{
	const struct ast *chain[VALUE_MAX_DIMS + 1];
	int depth = 0;
	const struct ast *base = n;
	for (; base->kind == AST_INDEX; base = base->a) {
		if (depth > VALUE_MAX_DIMS)
			ev_error(E, n->span, E->frame, "too many indices");
		chain[depth++] = base;
	}
	struct value v = ev_expr(E, base);
	if (v.type != VT_ARRAY)
		ev_type_error(E, base, "'[ ]'", "array", &v);
	const struct value_array *a = v.u.arr;
	if (depth != a->ndims)
		ev_error(E, n->span, E->frame,
			 "the array has %d dimensions, %d indices given",
			 a->ndims, depth);
	size_t k = 0;
	for (int d = 0; d < depth; d++) {
		const struct ast *ix = chain[depth - 1 - d]->b;
		double f = ev_float(E, ix, "array index");
		if (!(f >= 0) || f >= (double)a->dims[d])
			ev_error(E, ix->span, E->frame,
				 "index %g out of range 0..%zu", f,
				 a->dims[d] - 1);
		k = k * a->dims[d] + (size_t)f;
	}
	if (!a->elems || a->elems[k].type == VT_NONE)
		ev_error(E, n->span, E->frame,
			 "array element used before it was assigned");
	return a->elems[k];
}

/* ----------------------------------------------------------------- colours */

static double srgb_decode(double c)
{
	return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

/* Where rgb/rgbf/rgbt/rgbft put their operand's components: -1 unused. */
static void colour_layout(enum kw k, int *n, int slot[5])
{
	static const int layouts[4][5] = {
		{ 0, 1, 2, -1, -1 }, { 0, 1, 2, 3, -1 }, { 0, 1, 2, 4, -1 },
		{ 0, 1, 2, 3, 4 },
	};
	int which = 0;
	switch (k) {
	case KW_RGBF: case KW_SRGBF: which = 1; break;
	case KW_RGBT: case KW_SRGBT: which = 2; break;
	case KW_RGBFT: case KW_SRGBFT: which = 3; break;
	default: break;
	}
	*n = which == 0 ? 3 : which == 3 ? 5 : 4;
	memcpy(slot, layouts[which], sizeof layouts[which]);
}

static bool is_srgb(enum kw k)
{
	return k == KW_SRGB || k == KW_SRGBF || k == KW_SRGBT || k == KW_SRGBFT;
}

/* The operand of rgb.../color: a float fills its components (all five for
 * a bare 'color 0.5', as POV-Ray does). */
static void colour_operand(struct ev *E, const struct ast *n, double c[5])
{
	struct value v = ev_expr(E, n->a);
	if (!is_numeric(&v))
		ev_type_error(E, n->a, kw_name(n->kw), "float or vector", &v);
	if (n->kw == KW_COLOR || n->kw == KW_COLOUR) {
		if (v.type == VT_VECTOR && v.n < 3)
			ev_type_error(E, n->a, kw_name(n->kw), "colour", &v);
		value_promote(&v, 5, c);
		return;
	}
	int k, slot[5];
	colour_layout(n->kw, &k, slot);
	if (v.type == VT_VECTOR && v.n < 3)
		ev_type_error(E, n->a, kw_name(n->kw), "vector", &v);
	double src[5];
	value_promote(&v, k, src);
	for (int i = 0; i < k; i++)
		c[slot[i]] = src[i];
	if (is_srgb(n->kw))
		for (int i = 0; i < 3; i++)
			c[i] = srgb_decode(c[i]);
}

static void colour_component(struct ev *E, const struct ast *m, double c[5])
{
	double f = ev_float(E, m->a, kw_name(m->kw));
	switch (m->kw) {
	case KW_RED: c[0] = f; break;
	case KW_GREEN: c[1] = f; break;
	case KW_BLUE: c[2] = f; break;
	case KW_FILTER: c[3] = f; break;
	case KW_TRANSMIT: c[4] = f; break;
	default: c[0] = c[1] = c[2] = f; break;
	}
}

/* color/rgb... [operand] [red R green G ...]: always a 5-component colour. */
static struct value colour(struct ev *E, const struct ast *n)
{
	double c[5] = { 0, 0, 0, 0, 0 };
	if (n->a)
		colour_operand(E, n, c);
	for (uint32_t i = 0; n->list && i < n->list->n; i++)
		colour_component(E, n->list->v[i], c);
	return value_vector(5, c);
}

/* ------------------------------------------------------------------ arrays */

static void fill_array(struct ev *E, struct value_array *a, int d,
		       const struct ast *init, size_t *k)
{
	if (init->kind != AST_INIT || init->list->n != a->dims[d])
		ev_error(E, init->span, E->frame,
			 "array initialiser: %zu elements expected in "
			 "dimension %d", a->dims[d], d + 1);
	for (uint32_t i = 0; i < init->list->n; i++) {
		const struct ast *e = init->list->v[i];
		if (d + 1 < a->ndims) {
			fill_array(E, a, d + 1, e, k);
			continue;
		}
		if (e->kind == AST_INIT)
			ev_error(E, e->span, E->frame,
				 "array initialiser nested too deep");
		struct value v = ev_expr(E, e);
		if (v.type == VT_NONE)
			ev_error(E, e->span, E->frame, "array element has no value");
		a->elems[(*k)++] = v;
	}
}

/* array[n][m] [{ ... }] */
static struct value array(struct ev *E, const struct ast *n)
{
	struct value_array *a = ARENA_NEW(&E->scratch, struct value_array);
	if (n->list->n < 1 || n->list->n > VALUE_MAX_DIMS)
		ev_error(E, n->span, E->frame, "an array has 1 to %d dimensions",
			 VALUE_MAX_DIMS);
	a->ndims = (int)n->list->n;
	a->n = 1;
	for (int d = 0; d < a->ndims; d++) {
		double f = ev_float(E, n->list->v[d], "array size");
		if (!(f >= 1) || f > (double)E->max_array)
			ev_error(E, n->list->v[d]->span, E->frame,
				 "array size must be 1 to %zu, not %g",
				 E->max_array, f);
		a->dims[d] = (size_t)f;
		if (a->n > E->max_array / a->dims[d])
			ev_error(E, n->span, E->frame,
				 "array larger than %zu elements (the limit)",
				 E->max_array);
		a->n *= a->dims[d];
	}
	if (n->a) {
		ev_check_memory(E, n->span, a->n * sizeof *a->elems);
		a->elems = ARENA_ARRAY(&E->scratch, struct value, a->n);
		size_t k = 0;
		fill_array(E, a, 0, n->a, &k);
	}
	struct value v = { .type = VT_ARRAY };
	v.u.arr = a;
	return v;
}

/* ------------------------------------------------------------------ macros */

/* The macro argument a, into args[*k] and on.  POV-Ray ends an argument
 * where an object or another non-number ends, and commas are optional:
 * shapes.pov's "Align_Object(Center_Object(...) -y, <0, 0, 0>)" passes
 * the object and -y.  So while arguments are missing (split), "A - B"
 * whose A is no number is two arguments, A and -B. */
static void eval_argument(struct ev *E, const struct ast *a, bool split,
			  struct value *args, const struct ast **from,
			  uint32_t *k)
{
	struct value v;
	from[*k] = a;
	if (split && a->kind == AST_BINARY && (a->op == '+' || a->op == '-')) {
		struct value left = ev_expr(E, a->a);
		if (is_numeric(&left) || left.type == VT_STRING) {
			v = binary_values(E, a, left, ev_expr(E, a->b));
		} else {
			from[*k] = a->a;
			args[(*k)++] = ev_persist_held(E, a->a->span, left);
			from[*k] = NULL;
			struct ast neg = { .kind = AST_UNARY, .span = a->span,
					   .op = a->op, .a = a->b };
			neg.span.start = a->a->span.end;
			v = ev_expr(E, &neg);
		}
	} else {
		v = ev_expr(E, a);
	}
	args[*k] = ev_persist_held(E, a->span, v);
	if (args[*k].type == VT_NONE)
		ev_error(E, a->span, E->frame, "argument %u has no value",
			 *k + 1);
	++*k;
}

/* args[k] from the argument node from[k] (NULL: part of one). */
static void bind_arguments(struct ev *E, const struct ast *call,
			   const struct ast *m, struct value *args,
			   const struct ast **from)
{
	uint32_t nparams = m->list2 ? m->list2->n : 0;
	uint32_t nargs = call->list ? call->list->n : 0, k = 0;
	for (uint32_t i = 0; i < nargs && k < nparams; i++)
		eval_argument(E, call->list->v[i], nargs - i < nparams - k,
			      args, from, &k);
	if (k != nparams || nargs > nparams)
		ev_error(E, call->span, E->frame,
			 "macro '%s' takes %u argument%s, %u given", m->str,
			 nparams, nparams == 1 ? "" : "s",
			 k == nparams ? nargs : k);
}

/* POV-Ray passes an argument that is a lone identifier by reference: a
 * value the macro gave parameter i, or an array's elements, go back to
 * the caller's name when the call ends (copy in, copy out).  Taken from
 * the macro's table before it is popped; *v is then the caller's. */
static bool assigned_parameter(struct ev *E, const struct ast *m, uint32_t i,
			       const struct value *arg, struct value *v)
{
	struct sym *s = scope_find_top(&E->scope, m->list2->v[i]->str);
	if (!s || s->kind != SYM_VALUE ||
	    (s->val.type != VT_ARRAY && !memcmp(&s->val, arg, sizeof *arg)))
		return false;
	*v = s->val;
	s->kind = SYM_UNDEF;
	return true;
}

static void copy_out(struct ev *E, const struct ast *ident, struct value v)
{
	struct sym *s = scope_find(&E->scope, ident->str);
	if (s && s->kind == SYM_VALUE) {
		value_release(&E->strings, &s->val);
		s->val = v;
	} else {
		value_release(&E->strings, &v);	/* the macro undefined it */
	}
}

/* The macro gets its arguments in a new local table; those that are lone
 * identifiers are copied back when it returns (assigned_parameter). */
void ev_call_macro(struct ev *E, const struct ast *call, const struct ast *m,
		   struct item_list *out)
{
	uint32_t nparams = m->list2 ? m->list2->n : 0;
	struct value few[8];
	const struct ast *few_from[8];
	struct value *args = nparams <= 8 ? few
			   : ARENA_ARRAY(&E->scratch, struct value, nparams);
	const struct ast **from = nparams <= 8 ? few_from
			: ARENA_ARRAY(&E->scratch, const struct ast *, nparams);
	bind_arguments(E, call, m, args, from);
	/* kept past the body, whose safe points may drop scratch */
	size_t base = E->npassed;
	cs_grow((void **)&E->passed, &E->passed_cap, base + nparams,
		sizeof *E->passed);
	for (uint32_t i = 0; i < nparams; i++)
		E->passed[base + i] = (struct ev_passed){
			from[i] && from[i]->kind == AST_IDENT ? from[i] : NULL,
			args[i] };
	E->npassed = base + nparams;
	if (E->depth >= E->recursion_limit)
		ev_error(E, call->span, E->frame,
			 "macro calls nested deeper than %d (the limit) in '%s'",
			 E->recursion_limit, m->str);
	/* Deep expressions inside each of many nested calls can exhaust the C
	 * stack before the depth limit; stop with an error instead. */
	uintptr_t here = (uintptr_t)__builtin_frame_address(0);
	uintptr_t used = E->stack_base > here ? E->stack_base - here : here - E->stack_base;
	if (used > EV_STACK_BUDGET_BYTES)
		ev_error(E, call->span, E->frame,
			 "macro calls use more than %d MiB of stack in '%s'",
			 EV_STACK_BUDGET_BYTES >> 20, m->str);
	ev_tick(E, call->span);
	/* The items the body leaves in out name the frame in their messages
	 * (ev_frame says where it lives). */
	struct frame local;
	struct frame *f = ev_frame(E, out, &local,
				   (struct frame){ m->str, call->span, E->frame });
	scope_push(&E->scope);
	for (uint32_t i = 0; i < nparams; i++) {
		struct sym *s = scope_slot(&E->scope, E->scope.ntables - 1,
					   m->list2->v[i]->str);
		s->kind = SYM_VALUE;
		s->val = args[i];
	}
	const struct frame *saved = E->frame;
	E->frame = f;
	E->depth++;
	E->scene->nmacros_called++;
	const struct ast_list *body = m->op == 1 ? ev_split_body(E, call, m)
						 : m->list;
	if (ev_run(E, body, out))
		ev_error(E, call->span, saved,
			 "#break outside #switch, #while or #for in macro '%s'",
			 m->str);
	E->depth--;
	E->frame = saved;
	/* each passed entry becomes the value to copy out, or no ident
	 * (passed stays NULL while no macro with parameters has run) */
	struct ev_passed *p = nparams ? E->passed + base : NULL;
	for (uint32_t i = 0; i < nparams; i++)
		if (p[i].ident && !assigned_parameter(E, m, i, &p[i].val, &p[i].val))
			p[i].ident = NULL;
	ev_scope_pop(E);
	for (uint32_t i = 0; i < nparams; i++)
		if (p[i].ident)
			copy_out(E, p[i].ident, p[i].val);
	E->npassed = base;
}

/* (#if (c) A #else B #end), and #declare's "= #ifdef ... #end" and
 * "= #include F": what the directive runs must leave one value. */
static const char *directive_name(const struct ast *n)
{
	return n->kind == AST_INCLUDE ? "#include"
	     : n->kind == AST_IFDEF ? (n->op ? "#ifndef" : "#ifdef") : "#if";
}

static struct value directive_value(struct ev *E, const struct ast *n)
{
	struct item_list *l = ev_list_new(E);
	struct ast *node = (struct ast *)n;
	struct ast_list one = { &node, 1, 1 };
	E->collecting++;
	if (ev_run(E, &one, l))
		ev_error(E, n->span, E->frame,
			 "#break outside #switch, #while or #for");
	E->collecting--;
	if (l->n != 1)
		ev_error(E, n->span, E->frame,
			 "%s used as a value produced %zu items, not one",
			 directive_name(n), l->n);
	const struct item *it = &l->v[0];
	if (it->kind == IT_VALUE)
		return it->val;
	if (it->kind == IT_BLOCK)
		return ev_block_value(E, it);
	ev_error_item(E, it, "%s used as a value produced %s",
		      directive_name(n), ev_describe(E, it));
}

/* A macro called inside an expression must produce exactly one value. */
static struct value macro_value(struct ev *E, const struct ast *call,
				const struct ast *m)
{
	struct item_list *l = ev_list_new(E);
	E->collecting++;
	ev_call_macro(E, call, m, l);
	E->collecting--;
	if (l->n != 1)
		ev_error(E, call->span, E->frame,
			 "macro '%s' used as a value produced %zu items, not one",
			 m->str, l->n);
	const struct item *it = &l->v[0];
	if (it->kind == IT_VALUE)
		return it->val;
	if (it->kind == IT_BLOCK)
		return ev_block_value(E, it);
	ev_error_item(E, it, "macro '%s' used as a value produced %s",
		      m->str, ev_describe(E, it));
}

static struct value call(struct ev *E, const struct ast *n)
{
	if (builtin_is_function(n->str))
		return builtin_call(E, n);
	struct sym *s = scope_find(&E->scope, n->str);
	if (!s)
		ev_unknown(E, n->span, n->str);
	if (s->kind == SYM_VALUE && s->val.type == VT_UNSUPPORTED)
		ev_use_unsupported(E, n->span, n->str, &s->val);
	if (s->kind == SYM_VALUE && s->val.type == VT_FUNCTION)
		return ev_call_function(E, n, s->val.u.p);
	if (s->kind == SYM_VALUE && s->val.type == VT_SPLINE)
		return ev_call_spline(E, n, s->val.u.p);
	if (s->kind != SYM_MACRO)
		ev_error(E, n->span, E->frame, "'%s' is a %s, not a macro",
			 n->str, value_type_name(&s->val));
	return macro_value(E, n, s->macro);
}

/* --------------------------------------------------------------- the walk */

struct value ev_expr(struct ev *E, const struct ast *n)
{
	switch (n->kind) {
	case AST_NUMBER: return value_float(n->num);
	case AST_STRING: return value_string(n->str);
	case AST_IDENT: return identifier(E, n);
	case AST_VECTOR: return vector_literal(E, n);
	case AST_UNARY: return unary(E, n);
	case AST_BINARY: return binary(E, n);
	case AST_TERNARY: return ternary(E, n);
	case AST_CALL: return call(E, n);
	case AST_MEMBER: return member(E, n);
	case AST_INDEX: return index_value(E, n);
	case AST_COLOUR: return colour(E, n);
	case AST_ARRAY: return array(E, n);
	case AST_BLOCK:
		/* op 1: height_field's image of a function, not a function */
		if (n->kw == KW_FUNCTION && n->op != 1)
			return ev_function(E, n);
		return ev_block_value(E, ev_block_item(E, n));
	case AST_IF: case AST_IFDEF: case AST_INCLUDE:
		return directive_value(E, n);
	case AST_INIT:
		ev_error(E, n->span, E->frame,
			 "'{ ... }' is an array initialiser: 'array[N]' must "
			 "come before it");
	case AST_KEYWORD:
		ev_error(E, n->span, E->frame, "'%s' is not a value",
			 kw_name(n->kw));
	default:
		ev_error(E, n->span, E->frame, "a value was expected here");
	}
}
