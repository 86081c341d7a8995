/*
 * fn_text.c: a compiled function written back as POV-Ray's function
 * text, for --dump-scene and --export-pov.  The stack code is replayed on
 * a stack of strings; every operation is parenthesised, so no precedence
 * is needed.  A call of a declared function is written inline, its body
 * with the arguments in place of its parameters; an internal function by
 * the name functions.inc gives it (the export must include that file).
 * A pattern or pigment function has no text: it is written as 0, with a
 * comment, since its pattern cannot stand inside an expression.
 */
#include "cscene.h"

#include <assert.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "base/strbuf.h"
#include "scene/fn.h"
#include "scene/kind.h"

static char *take(struct strbuf *b)
{
	char *s = cs_malloc(b->len + 1);
	memcpy(s, b->s ? b->s : "", b->len + 1);
	strbuf_fini(b);
	return s;
}

static char *text_of(const struct fn_program *f, char *const *args);

/* v in the fewest digits that read back as v; a negative one in
 * parentheses, as a term of any operator. */
static void number(struct strbuf *b, double v)
{
	char s[32];
	for (int digits = 1; digits <= 17; digits++) {
		snprintf(s, sizeof s, "%.*g", digits, v);
		if (strtod(s, NULL) == v)
			break;
	}
	strbuf_printf(b, v < 0 ? "(%s)" : "%s", s);
}

bool fn_uses_internal(const struct fn_program *f)
{
	for (uint32_t pc = 0; f->code && pc < f->ncode; pc++)
		if (f->code[pc].op == FN_INTERNAL)
			return true;
	for (uint32_t pc = 0; f->code && pc < f->ncode; pc++)
		if ((f->code[pc].op == FN_CALL ||
		     f->code[pc].op == FN_CALL_COMP) &&
		    fn_uses_internal(f->subs[f->code[pc].arg]))
			return true;
	return false;
}

static const char *op_text(enum fn_opcode op)
{
	static const char *const ops[] = {
		[FN_ADD] = "+", [FN_SUB] = "-", [FN_MUL] = "*", [FN_DIV] = "/",
		[FN_LT] = "<", [FN_LE] = "<=", [FN_EQ] = "=", [FN_GE] = ">=",
		[FN_GT] = ">", [FN_NE] = "!=", [FN_AND] = "&", [FN_OR] = "|",
	};
	return ops[op];
}

/* The text of a call: name(args), or a sub inlined. */
static char *call_text(const struct fn_program *f, const struct fn_op *o,
		       char **st, int *sp)
{
	struct strbuf b;
	strbuf_init(&b);
	if (o->op == FN_INTERNAL) {
		const struct fn_internal *in = fn_internal_at(o->arg);
		*sp -= in->nargs;
		strbuf_printf(&b, "%s(", in->name);
		for (int i = 0; i < in->nargs; i++) {
			strbuf_printf(&b, "%s%s", i ? ", " : "", st[*sp + i]);
			free(st[*sp + i]);
		}
		strbuf_add(&b, ")");
		return take(&b);
	}
	const struct fn_program *g = f->subs[o->arg];
	*sp -= g->nparams;
	char *s = text_of(g, &st[*sp]);
	for (int i = 0; i < g->nparams; i++)
		free(st[*sp + i]);
	return s;
}

/* The text of f with args (texts) for its parameters; on the heap. */
static char *text_of(const struct fn_program *f, char *const *args)
{
	if (!f->code)
		return strcpy(cs_malloc(40), "0 /* a pattern function */");
	char *st[FN_MAX_STACK];
	int sp = 0;
	/* a ?: is replayed straight, both branches, as the compiler laid
	 * them out; where it ends (the target of the jump over its else
	 * branch) the three texts become one */
	int cond_at[FN_MAX_STACK], nconds = 0;
	uint32_t cond_end[FN_MAX_STACK];
	for (uint32_t pc = 0; pc < f->ncode; pc++) {
		const struct fn_op *o = &f->code[pc];
		struct strbuf b;
		strbuf_init(&b);
		switch ((enum fn_opcode)o->op) {
		case FN_CONST: number(&b, f->k[o->arg]); break;
		case FN_ARG: strbuf_add(&b, args[o->arg]); break;
		case FN_NEG: case FN_NOT:
			strbuf_printf(&b, o->op == FN_NEG ? "(-%s)" : "(%s = 0)",
				      st[sp - 1]);
			free(st[--sp]);
			break;
		case FN_MATH1:
			strbuf_printf(&b, "%s(%s)", fn_math1_name(o->arg),
				      st[sp - 1]);
			free(st[--sp]);
			break;
		case FN_MATH2:
			strbuf_printf(&b, "%s(%s, %s)", fn_math2_name(o->arg),
				      st[sp - 2], st[sp - 1]);
			free(st[--sp]), free(st[--sp]);
			break;
		case FN_SELECT3: case FN_SELECT4: {
			int n = o->op == FN_SELECT3 ? 3 : 4;
			strbuf_add(&b, "select(");
			for (int i = 0; i < n; i++) {
				strbuf_printf(&b, "%s%s", i ? ", " : "",
					      st[sp - n + i]);
				free(st[sp - n + i]);
			}
			strbuf_add(&b, ")");
			sp -= n;
			break;
		}
		case FN_JUMP_IF0:
			cond_end[nconds] = (uint32_t)f->code[o->arg - 1].arg;
			cond_at[nconds++] = sp - 1;
			continue;
		case FN_JUMP:
			continue;
		case FN_CALL: case FN_INTERNAL: {
			char *t = call_text(f, o, st, &sp);
			st[sp++] = t;
			goto joined;
		}
		case FN_CALL_COMP:
			strbuf_add(&b, "0 /* a pigment function */");
			sp -= f->subs[o->arg]->nparams;
			for (int i = 0; i < f->subs[o->arg]->nparams; i++)
				free(st[sp + i]);
			break;
		default:
			strbuf_printf(&b, "(%s %s %s)", st[sp - 2],
				      op_text((enum fn_opcode)o->op), st[sp - 1]);
			free(st[--sp]), free(st[--sp]);
			break;
		}
		st[sp++] = take(&b);
	joined:
		/* a ?: whose both branches are on the stack: a select on
		 * the condition's truth, POV-Ray having no ?: in functions */
		while (nconds > 0 && pc + 1 == cond_end[nconds - 1]) {
			int c = cond_at[--nconds];
			struct strbuf s;
			strbuf_init(&s);
			strbuf_printf(&s, "select(-((%s) != 0), %s, %s)", st[c],
				      st[c + 1], st[c + 2]);
			free(st[c]), free(st[c + 1]), free(st[c + 2]);
			st[c] = take(&s);
			assert(sp == c + 3);
			sp = c + 1;
		}
	}
	assert(sp == 1);
	return st[0];
}

char *fn_text(const struct fn_program *f)
{
	static char names[3][2] = { "x", "y", "z" };
	char *args[FN_MAX_PARAMS];
	char more[FN_MAX_PARAMS][12];
	for (int i = 0; i < f->nparams; i++) {
		if (i < 3) {
			args[i] = names[i];
		} else {
			snprintf(more[i], sizeof more[i], "p%d", i);
			args[i] = more[i];
		}
	}
	return text_of(f, args);
}

void fn_write(struct sc_writer *w, const struct fn_program *f)
{
	char *s = fn_text(f);
	w->text(w, s);
	free(s);
}
