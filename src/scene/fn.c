/*
 * fn.c: the machine that runs compiled functions (scene/fn.h): one loop
 * over a stack of doubles on the C stack, a switch per instruction, as
 * Lua's luaV_execute.  It checks nothing the compiler has proved: the
 * stack depth and every index are asserted, not tested.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <string.h>

#include "scene/fn.h"

/* ------------------------------------------------------------- builtins */

static double fn_int(double a) { return trunc(a) + 0.0; }
static double fn_degrees(double a) { return a * (180 / CS_PI); }
static double fn_radians(double a) { return a * (CS_PI / 180); }

static const struct { const char *name; double (*fn)(double); } math1[] = {
	{ "abs", fabs }, { "acos", acos }, { "acosh", acosh },
	{ "asin", asin }, { "asinh", asinh }, { "atan", atan },
	{ "atanh", atanh }, { "ceil", ceil }, { "cos", cos }, { "cosh", cosh },
	{ "degrees", fn_degrees }, { "exp", exp }, { "floor", floor },
	{ "int", fn_int }, { "ln", log }, { "log", log10 },
	{ "radians", fn_radians }, { "sin", sin }, { "sinh", sinh },
	{ "sqrt", sqrt }, { "tan", tan }, { "tanh", tanh },
};

static double fn_min(double a, double b) { return a < b ? a : b; }
static double fn_max(double a, double b) { return a > b ? a : b; }
static double fn_div(double a, double b) { return fn_int(a / b); }

static const struct { const char *name; double (*fn)(double, double); } math2[] = {
	{ "atan2", atan2 }, { "div", fn_div }, { "max", fn_max },
	{ "min", fn_min }, { "mod", fmod }, { "pow", pow },
};

#define COUNT(a) (int)(sizeof a / sizeof a[0])

int fn_math1_index(const char *name)
{
	for (int i = 0; i < COUNT(math1); i++)
		if (strcmp(math1[i].name, name) == 0)
			return i;
	return -1;
}

int fn_math2_index(const char *name)
{
	for (int i = 0; i < COUNT(math2); i++)
		if (strcmp(math2[i].name, name) == 0)
			return i;
	return -1;
}

const char *fn_math1_name(int i)
{
	assert(i >= 0 && i < COUNT(math1));
	return math1[i].name;
}

const char *fn_math2_name(int i)
{
	assert(i >= 0 && i < COUNT(math2));
	return math2[i].name;
}

/* ------------------------------------------------------------- the loop */

/* POV-Ray's gray: its weights of red, green and blue. */
static double component(const double c[5], int i)
{
	if (i < 5)
		return c[i];
	return 0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2];
}

static double run(const struct fn_program *f, const double *args)
{
	double st[FN_MAX_STACK];
	int sp = 0;
	const struct fn_op *code = f->code;
	assert(f->max_stack <= FN_MAX_STACK);
	for (uint32_t pc = 0; pc < f->ncode; pc++) {
		const struct fn_op *o = &code[pc];
		switch ((enum fn_opcode)o->op) {
		case FN_CONST: st[sp++] = f->k[o->arg]; break;
		case FN_ARG: st[sp++] = args[o->arg]; break;
		case FN_ADD: sp--; st[sp - 1] += st[sp]; break;
		case FN_SUB: sp--; st[sp - 1] -= st[sp]; break;
		case FN_MUL: sp--; st[sp - 1] *= st[sp]; break;
		case FN_DIV: sp--; st[sp - 1] /= st[sp]; break;
		case FN_LT: sp--; st[sp - 1] = st[sp - 1] < st[sp]; break;
		case FN_LE: sp--; st[sp - 1] = st[sp - 1] <= st[sp]; break;
		case FN_EQ: sp--; st[sp - 1] = st[sp - 1] == st[sp]; break;
		case FN_GE: sp--; st[sp - 1] = st[sp - 1] >= st[sp]; break;
		case FN_GT: sp--; st[sp - 1] = st[sp - 1] > st[sp]; break;
		case FN_NE: sp--; st[sp - 1] = st[sp - 1] != st[sp]; break;
		case FN_AND:
			sp--;
			st[sp - 1] = st[sp - 1] != 0 && st[sp] != 0;
			break;
		case FN_OR:
			sp--;
			st[sp - 1] = st[sp - 1] != 0 || st[sp] != 0;
			break;
		case FN_NEG: st[sp - 1] = -st[sp - 1]; break;
		case FN_NOT: st[sp - 1] = st[sp - 1] == 0; break;
		case FN_MATH1: st[sp - 1] = math1[o->arg].fn(st[sp - 1]); break;
		case FN_MATH2:
			sp--;
			st[sp - 1] = math2[o->arg].fn(st[sp - 1], st[sp]);
			break;
		case FN_SELECT3:
			sp -= 2;
			st[sp - 1] = st[sp - 1] < 0 ? st[sp] : st[sp + 1];
			break;
		case FN_SELECT4: {
			sp -= 3;
			double a = st[sp - 1];
			st[sp - 1] = a < 0 ? st[sp] : a == 0 ? st[sp + 1]
							     : st[sp + 2];
			break;
		}
		case FN_JUMP: pc = (uint32_t)o->arg - 1; break;
		case FN_JUMP_IF0:
			if (st[--sp] == 0)
				pc = (uint32_t)o->arg - 1;
			break;
		case FN_CALL: {
			const struct fn_program *g = f->subs[o->arg];
			sp -= g->nparams;
			st[sp] = fn_eval(g, &st[sp]);
			sp++;
			break;
		}
		case FN_CALL_COMP: {
			const struct fn_program *g = f->subs[o->arg];
			double c[5];
			sp -= g->nparams;
			fn_eval_colour(g, &st[sp], c);
			st[sp++] = component(c, o->arg2);
			break;
		}
		case FN_INTERNAL: {
			const struct fn_internal *in = fn_internal_at(o->arg);
			sp -= in->nargs;
			st[sp] = in->fn(&st[sp]);
			sp++;
			break;
		}
		}
	}
	assert(sp == 1);
	return st[0];
}

double fn_eval(const struct fn_program *f, const double *args)
{
	if (f->code)
		return run(f, args);
	if (f->pattern)
		return fn_pattern_at(f->pattern, args);
	double c[5];
	fn_eval_colour(f, args, c);
	return c[0];
}

void fn_eval_colour(const struct fn_program *f, const double *args,
		    double out[5])
{
	if (f->pigment) {
		fn_pigment_at(f->pigment, args, out);
		return;
	}
	if (f->spline) {
		fn_spline_at(f->spline, args[0], out);
		return;
	}
	if (f->transform) {
		struct vec3 q = xf_point(&f->transform->fwd,
					 v3(args[0], args[1], args[2]));
		out[0] = q.x, out[1] = q.y, out[2] = q.z;
		out[3] = out[4] = 0;
		return;
	}
	double v = fn_eval(f, args);
	for (int i = 0; i < 5; i++)
		out[i] = i < 3 ? v : 0;
}
