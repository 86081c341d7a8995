/*
 * ev_run.c: running an item list.  Directives are executed in order and
 * everything else becomes an evaluated item appended to the output list
 * (or handed to the scene at the top level).  POV-Ray's control flow is
 * reproduced here: #switch falls through from the first matching clause
 * until #break, #for bounds are inclusive, loops are limited, #break also
 * leaves #while and #for.
 */
#include "cscene.h"

#include <assert.h>
#include <errno.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

#include "base/diag.h"
#include "lang/ev.h"
#include "lang/parse.h"
#include "lang/schema.h"

/* POV-Ray's #for end test and #case equality allow for rounding in the
 * accumulated loop variable: #for (I, 0, 0.3, 0.1) runs four times. */
#define FOR_EPSILON 1e-10

struct item_list *ev_list_new(struct ev *E)
{
	return ARENA_NEW(&E->scratch, struct item_list);
}

struct item *ev_list_push(struct ev *E, struct item_list *l)
{
	if (l->n == l->cap) {
		size_t cap = l->cap ? l->cap * 2 : 8;
		struct arena *a = l->stream ? l->stream->keep : &E->scratch;
		struct item *v = ARENA_ARRAY(a, struct item, cap);
		if (l->n)
			memcpy(v, l->v, l->n * sizeof *v);
		l->v = v;
		l->cap = cap;
	}
	return &l->v[l->n++];
}

/* ------------------------------------------------------------ budgets */

/* Everything else an evaluation does is bounded by the size of the script
 * times these units, so one count bounds its run time: nested loops or a
 * macro calling itself twice cannot multiply a per-loop limit. */
void ev_tick(struct ev *E, struct cs_span span)
{
	/* every loop, macro call and include passes here: a signal stops a
	 * script that would run on (main turns it into status 2) */
	if (diag_stop_requested())
		ev_error(E, span, E->frame, "evaluation interrupted");
	if (++E->work > E->work_limit)
		ev_error(E, span, E->frame,
			 "evaluation stopped after %ld loop iterations, macro "
			 "calls and includes (the limit; see --loop-limit)",
			 E->work_limit);
	ev_check_memory(E, span, 0);
}

/* The memory scratch takes: blocks, not what was handed out of them. */
static size_t scratch_bytes(const struct ev *E)
{
	size_t n = E->scratch.block_bytes;
	for (const struct ev_retired *r = E->retired; r; r = r->next)
		n += r->arena.block_bytes;
	return n;
}

void ev_check_memory(struct ev *E, struct cs_span span, size_t more)
{
	size_t used = E->perm->block_bytes + E->parse.block_bytes +
		      scratch_bytes(E) + E->strings.bytes + E->stream_heap +
		      E->reserved;
	if (more > E->memory_limit || used > E->memory_limit - more)
		ev_error(E, span, E->frame,
			 "evaluation needs more than %zu MiB of memory (the "
			 "limit; see --memory-limit)", E->memory_limit >> 20);
}

/* What value_persist will allocate for v, counting the elements of an
 * array none of whose elements is assigned yet as if they were. */
static size_t persist_bytes(const struct value *v)
{
	if (v->type == VT_STRING)
		return strlen(v->u.s) + 1;
	if (v->type != VT_ARRAY)
		return 0;
	const struct value_array *a = v->u.arr;
	size_t n = sizeof *a + a->n * sizeof *a->elems;
	for (size_t i = 0; a->elems && i < a->n; i++)
		n += persist_bytes(&a->elems[i]);
	return n;
}

struct value ev_persist(struct ev *E, struct cs_span span, struct value v)
{
	size_t bytes = persist_bytes(&v), before = E->perm->used_bytes;
	ev_check_memory(E, span, bytes);
	v = value_persist(E->perm, v);
	/* the elements of empty arrays, allocated at their first assignment */
	size_t made = E->perm->used_bytes - before;
	E->reserved += bytes > made ? bytes - made : 0;
	return v;
}

struct value ev_persist_held(struct ev *E, struct cs_span span,
			     struct value v)
{
	if (v.type != VT_STRING)
		return ev_persist(E, span, v);
	ev_check_memory(E, span, value_own_bytes(&v));
	return value_own(&E->strings, v);
}

/* s no longer holds its value: replaced, undefined or popped. */
static void drop_value(struct ev *E, struct sym *s)
{
	if (s->kind == SYM_VALUE)
		value_release(&E->strings, &s->val);
}

void ev_scope_pop(struct ev *E)
{
	struct scope_table *t = &E->scope.tables[E->scope.ntables - 1];
	for (size_t i = 0; i < t->nsyms; i++)
		drop_value(E, &t->syms[i]);
	scope_pop(&E->scope);
}

/* Scratch is dropped once it holds this much: often enough to bound it,
 * seldom enough that the heap does not shrink and regrow per object.  A
 * sanitizer build may define it as 0 to drop scratch at every chance. */
#ifndef SCRATCH_RESET_BYTES
#define SCRATCH_RESET_BYTES (4u << 20)
#endif

/* Safe because nothing on the C stack points into scratch when the top
 * level is between items: directives keep only floats across their bodies
 * (#for bounds, the #switch value), macro arguments are persisted before
 * the body runs (so are the names of includes in progress), and while a block or a macro used as a value collects
 * items (collecting > 0) nothing is dropped. */
void ev_safe_point(struct ev *E)
{
	if (E->collecting)
		return;
	value_collect(&E->strings);
	if (scratch_bytes(E) >= SCRATCH_RESET_BYTES)
		ev_drop_scratch(E);
}

void ev_drop_scratch(struct ev *E)
{
	ev_stream_drop_open(E);
	arena_reset(&E->scratch);
	while (E->retired) {
		struct ev_retired *r = E->retired;
		E->retired = r->next;
		arena_fini(&r->arena);
		cs_free(r);
	}
}

/* An item taken by a stream was emitted straight into the streamed block
 * (out), so the C stack between the block and here holds no pointer into
 * scratch: the same reasoning as ev_safe_point's, with macro frames kept
 * in the stream (ev_frame).  Everything else in scratch was made since
 * the block began, for items already used up. */
static void stream_item(struct ev *E, struct item_list *out,
			const struct item *it)
{
	struct ev_stream *s = out->stream;
	if (!s->take(E, s, it)) {
		*ev_list_push(E, out) = *it;
		return;
	}
	if (!s->closed && E->scratch.used_bytes >= SCRATCH_RESET_BYTES)
		arena_reset(&E->scratch);
}

static void emit(struct ev *E, struct item_list *out, const struct item *it)
{
	if (out && out->stream) {
		stream_item(E, out, it);
		return;
	}
	if (out) {
		*ev_list_push(E, out) = *it;
		return;
	}
	ev_scene_item(E, it);
	ev_safe_point(E);
}

static bool same_frame(const struct frame *a, const struct frame *b)
{
	return a->macro == b->macro && a->parent == b->parent &&
	       a->call.src == b->call.src && a->call.start == b->call.start &&
	       a->call.end == b->call.end;
}

/* A macro called once per item of a streamed block from one place has
 * one frame. */
struct frame *ev_frame(struct ev *E, struct item_list *out,
		       struct frame *local, struct frame f)
{
	struct frame *p = local;
	struct ev_stream *s = out ? out->stream : NULL;
	if (s) {
		unsigned n = s->nframes < EV_STREAM_FRAMES ? s->nframes
							   : EV_STREAM_FRAMES;
		for (unsigned i = 0; i < n; i++)
			if (same_frame(s->frames[i], &f))
				return s->frames[i];
		p = ARENA_NEW(s->keep, struct frame);
		s->frames[s->nframes++ % EV_STREAM_FRAMES] = p;
	} else if (out) {
		p = ARENA_NEW(&E->scratch, struct frame);
	}
	*p = f;
	return p;
}

static struct item make_item(struct ev *E, enum item_kind kind,
			     const struct ast *n)
{
	struct item it;
	memset(&it, 0, sizeof it);
	it.kind = kind;
	it.kw = n->kw;
	it.span = n->span;
	it.frame = E->frame;
	return it;
}

static void check_supported(struct ev *E, const struct ast *n)
{
	if (kw_class_of(n->kw) == KWC_UNSUPPORTED) {
		char what[64];
		snprintf(what, sizeof what, "'%s'", kw_name(n->kw));
		ev_unsupported(E, n->span, E->frame, what);
	}
}

/* The items of list, evaluated into a new list; a #break may not leave. */
static struct item_list *run_nested(struct ev *E, const struct ast_list *list,
				    struct cs_span at)
{
	struct item_list *l = ev_list_new(E);
	E->collecting++;
	if (list && ev_run(E, list, l))
		ev_error(E, at, E->frame, "#break outside #switch, #while or #for");
	E->collecting--;
	return l;
}

/* A streamed block's items, taken by its stream as they come.  Scratch so far is put aside (it holds the lists this block
 * belongs to, and the block's item it), and the block's own list lives
 * there. */
static struct item_list *run_streamed(struct ev *E, const struct ast *blk,
				      const struct item *it)
{
	struct ev_retired *r = cs_malloc(sizeof *r);
	r->arena = E->scratch;
	r->next = E->retired;
	E->retired = r;
	arena_init(&E->scratch);
	struct item_list *l = ARENA_NEW(&r->arena, struct item_list);
	l->stream = ev_stream_new(E, it, &r->arena);
	E->collecting++;
	if (blk->list && ev_run(E, blk->list, l))
		ev_error(E, blk->span, E->frame,
			 "#break outside #switch, #while or #for");
	E->collecting--;
	return l;
}

struct item *ev_block_item(struct ev *E, const struct ast *blk)
{
	if (blk->kind == AST_BLOCK)
		check_supported(E, blk);
	struct ev_open open = { blk->kind == AST_BLOCK ? blk->kw : KW__COUNT,
				E->open };
	E->open = &open;
	struct item *it = ARENA_NEW(&E->scratch, struct item);
	*it = make_item(E, blk->kind == AST_BRACKET ? IT_BRACKET : IT_BLOCK,
			blk);
	bool block = blk->kind == AST_BLOCK;
	if (block && ev_streams(E, blk->kw)) {
		it->list = run_streamed(E, blk, it);
	} else if (block) {
		ev_stream_enter(E, blk->kw);
		it->list = run_nested(E, blk->list, blk->span);
		ev_stream_leave(E, blk->kw);
	} else {
		it->list = run_nested(E, blk->list, blk->span);
	}
	E->open = open.parent;
	ev_stream_block_done(E, it);
	return it;
}

/* ------------------------------------------------------------ #declare */

static void check_declarable(struct ev *E, const struct ast *n,
			     const struct sym *s)
{
	if (builtin_is_reserved(n->str))
		ev_error(E, n->span, E->frame,
			 "'%s' is a builtin and cannot be redeclared", n->str);
	if (s && s->kind == SYM_MACRO)
		ev_error(E, n->span, E->frame,
			 "'%s' is a macro and cannot be redeclared as a value",
			 n->str);
}

static size_t element_index(struct ev *E, const struct ast *n,
			    const struct value_array *a,
			    const struct ast_list *idx)
{
	if ((int)idx->n != a->ndims)
		ev_error(E, n->span, E->frame,
			 "'%s' has %d dimensions, %u indices given", n->str,
			 a->ndims, (unsigned)idx->n);
	size_t k = 0;
	for (uint32_t d = 0; d < idx->n; d++) {
		double f = ev_float(E, idx->v[d], "array index");
		if (!(f >= 0) || f >= (double)a->dims[d])
			ev_error(E, idx->v[d]->span, E->frame,
				 "index %g out of range: '%s' has %zu elements "
				 "in dimension %u", f, n->str, a->dims[d], d + 1);
		k = k * a->dims[d] + (size_t)f;
	}
	return k;
}

/* #declare A[i][j] = v: the array must exist (for #local, in this table). */
static void declare_element(struct ev *E, const struct ast *n, struct value v)
{
	struct sym *s = scope_find(&E->scope, n->str);
	if (!s)
		ev_unknown(E, n->span, n->str);
	if (s->kind != SYM_VALUE || s->val.type != VT_ARRAY)
		ev_error(E, n->span, E->frame, "'%s' is not an array", n->str);
	if (n->op && s != scope_find_top(&E->scope, n->str))
		ev_error(E, n->span, E->frame,
			 "#local cannot assign an element of the non-local "
			 "array '%s'", n->str);
	struct value_array *a = s->val.u.arr;
	size_t k = element_index(E, n, a, n->list);
	if (!a->elems) {
		/* its memory was counted when it was declared */
		size_t bytes = a->n * sizeof *a->elems;
		E->reserved -= bytes < E->reserved ? bytes : E->reserved;
		a->elems = ARENA_ARRAY(E->perm, struct value, a->n);
	}
	a->elems[k] = ev_persist(E, n->span, v);
}

/* A #declare'd block cscene cannot build, such as function { }, is an
 * error only where it is used (ev_use_unsupported). */
static struct value declared_value(struct ev *E, const struct ast *a)
{
	if (a->kind == AST_BLOCK && kw_class_of(a->kw) == KWC_UNSUPPORTED)
		return value_ptr(VT_UNSUPPORTED, a);
	return ev_expr(E, a);
}

_Noreturn void ev_use_unsupported(struct ev *E, struct cs_span span,
				  const char *name, const struct value *v)
{
	const struct ast *blk = v->u.p;
	char what[96];
	snprintf(what, sizeof what, "'%s' (the %s declared as '%s')",
		 kw_name(blk->kw), kw_name(blk->kw), name);
	ev_unsupported(E, span, E->frame, what);
}

static void run_declare(struct ev *E, const struct ast *n)
{
	struct value v = declared_value(E, n->a);
	if (v.type == VT_NONE)
		ev_error(E, n->a->span, E->frame, "no value to declare");
	if (n->list && n->list->n) {
		declare_element(E, n, v);
		return;
	}
	check_declarable(E, n, scope_find(&E->scope, n->str));
	v = ev_persist_held(E, n->span, v);
	struct sym *s = n->op ? scope_slot(&E->scope, E->scope.ntables - 1, n->str)
			      : scope_declare_slot(&E->scope, n->str);
	if (s->kind == SYM_MACRO)
		check_declarable(E, n, s);
	drop_value(E, s);
	s->kind = SYM_VALUE;
	s->val = v;
	s->deprecated = n->b;
	s->warned = false;
}

/* --------------------------------------------------- #ifdef, #undef */

bool ev_is_defined(struct ev *E, const struct ast *n)
{
	/* builtin constants are reserved words, not identifiers: POV-Ray's
	 * #ifdef (pi) is false */
	if (n->kind == AST_IDENT)
		return scope_find(&E->scope, n->str) != NULL;
	if (n->kind != AST_INDEX)
		ev_error(E, n->span, E->frame,
			 "#ifdef needs an identifier or an array element");
	const struct ast *base = n;
	size_t depth = 0;
	while (base->kind == AST_INDEX)
		base = base->a, depth++;
	if (base->kind != AST_IDENT)
		ev_error(E, n->span, E->frame,
			 "#ifdef needs an identifier or an array element");
	struct sym *s = scope_find(&E->scope, base->str);
	if (!s || s->kind != SYM_VALUE || s->val.type != VT_ARRAY)
		return false;
	const struct value_array *a = s->val.u.arr;
	if ((int)depth != a->ndims)
		return false;
	const struct ast *chain[VALUE_MAX_DIMS];
	const struct ast *p = n;
	for (size_t d = depth; d-- > 0; p = p->a)
		chain[d] = p->b;
	size_t k = 0;
	for (size_t d = 0; d < depth; d++) {
		double f = ev_float(E, chain[d], "array index");
		if (!(f >= 0) || f >= (double)a->dims[d])
			return false;
		k = k * a->dims[d] + (size_t)f;
	}
	return a->elems && a->elems[k].type != VT_NONE;
}

static void run_undef(struct ev *E, const struct ast *n)
{
	if (builtin_is_reserved(n->str))
		ev_error(E, n->span, E->frame,
			 "'%s' is a builtin and cannot be undefined", n->str);
	struct sym *s = scope_find(&E->scope, n->str);
	if (s)
		drop_value(E, s);
	if (!scope_undef(&E->scope, n->str))
		ev_warning(E, n->span, "#undef of '%s', which is not defined",
			   n->str);
}

/* ---------------------------------------------------------------- loops */

static void run_while(struct ev *E, const struct ast *n, struct item_list *out)
{
	while (ev_truth(E, n->a)) {
		ev_tick(E, n->span);
		if (ev_run(E, n->list, out))
			break;
		if (!out)
			ev_safe_point(E);
	}
}

static void set_for_variable(struct ev *E, const struct ast *n, double v)
{
	struct sym *s = scope_slot(&E->scope, E->scope.ntables - 1, n->str);
	if (s->kind == SYM_MACRO)
		ev_error(E, n->span, E->frame,
			 "'%s' is a macro and cannot be a loop variable", n->str);
	drop_value(E, s);
	s->kind = SYM_VALUE;
	s->val = value_float(v);
}

/* The loop variable as the body left it (the body may change it). */
static double get_for_variable(struct ev *E, const struct ast *n)
{
	struct sym *s = scope_find(&E->scope, n->str);
	if (!s || s->kind != SYM_VALUE || s->val.type != VT_FLOAT)
		ev_error(E, n->span, E->frame,
			 "#for variable '%s' no longer holds a float", n->str);
	return s->val.u.f;
}

/* #for (I, start, end [, step]): inclusive bounds; afterwards I holds the
 * first value past the end, as in POV-Ray. */
static void run_for(struct ev *E, const struct ast *n, struct item_list *out)
{
	if (builtin_is_reserved(n->str))
		ev_error(E, n->span, E->frame,
			 "'%s' is a builtin and cannot be a loop variable", n->str);
	double v = ev_float(E, n->a, "#for start");
	double end = ev_float(E, n->b, "#for end");
	double step = n->c ? ev_float(E, n->c, "#for step") : 1;
	if (step == 0)
		ev_error(E, n->c->span, E->frame, "#for step must not be zero");
	set_for_variable(E, n, v);
	while (step > 0 ? v <= end + FOR_EPSILON : v >= end - FOR_EPSILON) {
		ev_tick(E, n->span);
		if (ev_run(E, n->list, out))
			return;
		v = get_for_variable(E, n) + step;
		set_for_variable(E, n, v);
		if (!out)
			ev_safe_point(E);
	}
}

/* ---------------------------------------------------------------- #switch */

static bool case_matches(struct ev *E, const struct ast *c, double v)
{
	if (c->kind == AST_ELSE)
		return true;
	double lo = ev_float(E, c->a, "#case value");
	if (!c->b)
		return fabs(lo - v) < FOR_EPSILON;
	double hi = ev_float(E, c->b, "#range end");
	return v >= lo && v <= hi;
}

static void run_switch(struct ev *E, const struct ast *n, struct item_list *out)
{
	double v = ev_float(E, n->a, "#switch value");
	bool matched = false;
	for (uint32_t i = 0; i < n->list->n; i++) {
		const struct ast *c = n->list->v[i];
		if (!matched)
			matched = case_matches(E, c, v);
		if (matched && ev_run(E, c->list, out))
			return;
	}
}

/* ------------------------------------------------- macros, messages */

static void define_macro(struct ev *E, const struct ast *n)
{
	if (builtin_is_reserved(n->str) || builtin_is_function(n->str))
		ev_error(E, n->span, E->frame,
			 "'%s' is a builtin and cannot be a macro name", n->str);
	struct sym *s = scope_slot(&E->scope, 0, n->str);
	s->kind = SYM_MACRO;
	s->macro = n;
}

static const char *message_text(struct ev *E, const struct ast *n)
{
	struct value v = ev_expr(E, n->a);
	if (v.type != VT_STRING)
		ev_type_error(E, n->a, "message", "string", &v);
	return v.u.s;
}

static void run_message(struct ev *E, const struct ast *n)
{
	const char *text = message_text(E, n);
	switch (n->op) {
	case MSG_DEBUG:
		diag_text(text);
		break;
	case MSG_WARNING:
		ev_warning(E, n->span, "%s", text);
		break;
	default:
		ev_error(E, n->span, E->frame, "%s", text);
	}
}

static void run_include(struct ev *E, const struct ast *n, struct item_list *out)
{
	struct value v = ev_expr(E, n->a);
	if (v.type != VT_STRING)
		ev_type_error(E, n->a, "#include", "string", &v);
	ev_run_file(E, v.u.s, n->span, out);
}

/* #default { ... } has no keyword of its own; its items are read as one. */
static void run_default(struct ev *E, const struct ast *n)
{
	struct item it = make_item(E, IT_BLOCK, n);
	it.kw = KW__COUNT;
	it.list = run_nested(E, n->list, n->span);
	ev_default(E, &it);
}

static void run_call(struct ev *E, const struct ast *n, struct item_list *out)
{
	if (builtin_is_function(n->str)) {
		struct item it = make_item(E, IT_VALUE, n);
		it.val = builtin_call(E, n);
		emit(E, out, &it);
		return;
	}
	struct sym *s = scope_find(&E->scope, n->str);
	if (!s)
		ev_unknown(E, n->span, n->str);
	if (s->kind == SYM_VALUE && s->val.type == VT_UNSUPPORTED)
		ev_use_unsupported(E, n->span, n->str, &s->val);
	if (s->kind == SYM_VALUE &&
	    (s->val.type == VT_FUNCTION || s->val.type == VT_SPLINE)) {
		struct item it = make_item(E, IT_VALUE, n);
		it.val = s->val.type == VT_FUNCTION ?
			 ev_call_function(E, n, s->val.u.p) :
			 ev_call_spline(E, n, s->val.u.p);
		emit(E, out, &it);
		return;
	}
	if (s->kind != SYM_MACRO)
		ev_error(E, n->span, E->frame, "'%s' is a %s, not a macro",
			 n->str, value_type_name(&s->val));
	ev_call_macro(E, n, s->macro, out);
}

/* -------------------------------------------------------------- the walk */

static bool run_directive(struct ev *E, const struct ast *n,
			  struct item_list *out)
{
	switch (n->kind) {
	case AST_DECLARE: run_declare(E, n); break;
	case AST_UNDEF: run_undef(E, n); break;
	case AST_IF:
		return ev_run(E, ev_truth(E, n->a) ? n->list : n->list2, out);
	case AST_IFDEF:
		return ev_run(E, ev_is_defined(E, n->a) != (n->op != 0) ? n->list
								   : n->list2,
			      out);
	case AST_WHILE: run_while(E, n, out); break;
	case AST_FOR: run_for(E, n, out); break;
	case AST_SWITCH: run_switch(E, n, out); break;
	case AST_BREAK:
		E->break_span = n->span;
		return true;
	case AST_MACRO: define_macro(E, n); break;
	case AST_INCLUDE: run_include(E, n, out); break;
	case AST_VERSION:
		E->scene->version = ev_float(E, n->a, "#version");
		break;
	case AST_DEFAULT: run_default(E, n); break;
	case AST_MESSAGE: run_message(E, n); break;
	default:
		ev_error(E, n->span, E->frame, "misplaced directive");
	}
	return false;
}

/* A bare identifier among a block's items that names nothing, but is
 * near one of the block's parameters, is that parameter misspelt. */
static void check_parameter(struct ev *E, const struct ast *n)
{
	struct value v;
	if (!E->open || scope_find(&E->scope, n->str) ||
	    builtin_constant(E, n->str, &v) || builtin_is_function(n->str))
		return;
	const struct ev_open *o = E->open;
	const struct sch_block *b =
		sch_block_for(o->kw, o->parent ? o->parent->kw : KW__COUNT);
	const char *near = b ? sch_suggest(b, n->str) : NULL;
	if (near)
		ev_error(E, n->span, E->frame, "unknown parameter '%s' in %s "
			 "(did you mean '%s'?)", n->str, kw_name(o->kw), near);
}

/* One node of an item list; true when it was a #break. */
static bool run_node(struct ev *E, const struct ast *n, struct item_list *out)
{
	struct item it;
	switch (n->kind) {
	case AST_CALL:
		run_call(E, n, out);
		return false;
	case AST_BLOCK:
		/* op 1: function W, H { }, a block of three items */
		if (n->kw == KW_FUNCTION && n->op != 1) {
			it = make_item(E, IT_VALUE, n);
			it.val = ev_function(E, n);
			emit(E, out, &it);
			return false;
		}
		/* fall through */
	case AST_BRACKET:
		emit(E, out, ev_block_item(E, n));
		return false;
	case AST_KEYWORD:
		if (ev_is_file_directive(n->kw)) {
			ev_file_directive(E, n);
			return false;
		}
		check_supported(E, n);
		it = make_item(E, IT_KEYWORD, n);
		emit(E, out, &it);
		return false;
	case AST_ERROR:
		ev_fail(E);
	case AST_IDENT:
		check_parameter(E, n);
		/* fall through */
	case AST_NUMBER: case AST_STRING: case AST_VECTOR:
	case AST_UNARY: case AST_BINARY: case AST_TERNARY: case AST_MEMBER:
	case AST_INDEX: case AST_COLOUR: case AST_COMPONENT: case AST_ARRAY:
	case AST_INIT:
		it = make_item(E, IT_VALUE, n);
		it.val = ev_expr(E, n);
		emit(E, out, &it);
		return false;
	default:
		return run_directive(E, n, out);
	}
}

static bool is_texture_block(const struct ast *n)
{
	return n->kind == AST_BLOCK && n->kw == KW_TEXTURE;
}

/* #declare T = texture { } texture { } ...: POV-Ray's layered texture,
 * each texture a layer over the ones before it.  Returns the number of
 * nodes taken after the #declare. */
static uint32_t declare_layers(struct ev *E, const struct ast_list *list,
			       uint32_t i)
{
	const struct ast *n = list->v[i];
	struct value v = ev_expr(E, n->a);
	uint32_t j = i + 1;
	for (; j < list->n && is_texture_block(list->v[j]); j++) {
		struct value top = ev_expr(E, list->v[j]);
		assert(v.type == VT_TEXTURE && top.type == VT_TEXTURE);
		v = value_ptr(VT_TEXTURE, ev_texture_layered(
			E, top.u.p, (struct sc_texture *)v.u.p));
	}
	struct sym *s = n->op ? scope_slot(&E->scope, E->scope.ntables - 1,
					   n->str)
			      : scope_declare_slot(&E->scope, n->str);
	check_declarable(E, n, s);
	drop_value(E, s);
	s->kind = SYM_VALUE;
	s->val = ev_persist(E, n->span, v);
	s->deprecated = n->b;
	s->warned = false;
	return j - i - 1;
}

static bool is_layered_declare(const struct ast_list *list, uint32_t i)
{
	const struct ast *n = list->v[i];
	return n->kind == AST_DECLARE && !n->list && is_texture_block(n->a) &&
	       i + 1 < list->n && is_texture_block(list->v[i + 1]);
}

bool ev_run(struct ev *E, const struct ast_list *list, struct item_list *out)
{
	if (!list)
		return false;
	for (uint32_t i = 0; i < list->n; i++) {
		if (is_layered_declare(list, i))
			i += declare_layers(E, list, i);
		else if (run_node(E, list->v[i], out))
			return true;
		if (!out)
			ev_safe_point(E);
	}
	return false;
}

/* ------------------------------------------------------------- #include */

/* name relative to the directory of the including file, if it exists
 * there; else through the include path.  Returns a malloc'd path. */
static char *find_include(struct ev *E, const char *name, struct cs_span at)
{
	const char *from = at.src ? at.src->path : NULL;
	const char *slash = from ? strrchr(from, '/') : NULL;
	if (slash && name[0] != '/') {
		size_t dir = (size_t)(slash - from) + 1;
		char *p = cs_malloc(dir + strlen(name) + 1);
		memcpy(p, from, dir);
		strcpy(p + dir, name);
		if (access(p, F_OK) == 0 || errno == ELOOP)
			return p;
		cs_free(p);
	}
	return eval_find_file(E->opt, name);
}

static const struct ast_list *read_include(struct ev *E, const char *name,
					   struct cs_span at)
{
	char *path = find_include(E, name, at);
	if (!path)
		ev_error(E, at, E->frame, "cannot find include file '%s'", name);
	if (!ev_may_read(E, path)) {
		cs_free(path);
		ev_error(E, at, E->frame, "cannot read include file '%s': it is "
			 "outside the scene's directory, the current one and the "
			 "include path (see --allow-read)", name);
	}
	bool own = ev_is_own_file(E, path);
	const struct cs_source *src =
		source_from_file(E->perm, path, at.src, at.start);
	int e = errno;
	cs_free(path);
	/* made by source_from_file in perm, and not yet shared */
	if (src && !own)
		((struct cs_source *)src)->quote_token_only = true;
	if (!src)
		ev_error(E, at, E->frame, "cannot read include file '%s': %s",
			 name, e == ENODEV ? "it is not a regular file"
			 : strerror(e));
	int nerr = 0;
	struct ast_list *items = parse_source(&E->parse, src, &nerr);
	if (nerr)
		ev_fail(E);
	return items;
}

void ev_run_file(struct ev *E, const char *name, struct cs_span at,
		 struct item_list *out)
{
	if (E->depth >= E->recursion_limit)
		ev_error(E, at, E->frame,
			 "includes nested deeper than %d (the limit)",
			 E->recursion_limit);
	ev_tick(E, at);
	const struct ast_list *items = read_include(E, name, at);
	/* the include may free the string or scratch name was in */
	name = arena_strdup(&E->parse, name);
	E->depth++;
	scope_push(&E->scope);
	if (ev_run(E, items, out))
		ev_error(E, at, E->frame,
			 "#break outside #switch, #while or #for in '%s'", name);
	ev_scope_pop(E);
	E->depth--;
}
