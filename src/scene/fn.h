/*
 * fn: POV-Ray's user functions as cscene runs them.  The evaluator
 * (lang/ev_fn.c) compiles a function { } block once into a struct
 * fn_program, a small stack bytecode kept in the scene arena; fn_eval runs
 * it wherever a function is used: calls in the scene language, function
 * patterns (render) and isosurfaces (geom).  A program is plain data,
 * never changed once built, so any thread may run it.
 *
 * A function of a pattern or a pigment (function { pigment { ... } }) has
 * no code: it evaluates its pattern at (x, y, z).  The pattern engine
 * lives in render, a later stage, so fn_pattern_at, fn_pigment_at and
 * fn_noise_at are declared here and defined in render/pattern_fn.c, as
 * geom/kinds.c defines scene/kind.h's sc_kind_of.
 */
#ifndef CSCENE_FN_H
#define CSCENE_FN_H

#include "cscene.h"

#include <stdint.h>

#include "base/xform.h"
#include "scene/scene.h"

enum fn_opcode {
	FN_CONST,	/* push k[arg] */
	FN_ARG,		/* push args[arg] */
	FN_ADD, FN_SUB, FN_MUL, FN_DIV,	/* pop b, a; push a op b */
	FN_LT, FN_LE, FN_EQ, FN_GE, FN_GT, FN_NE,	/* 1 or 0 */
	FN_AND, FN_OR,	/* 1 or 0: both / either non-zero */
	FN_NEG, FN_NOT,	/* the top replaced */
	FN_MATH1,	/* the top replaced by fn_math1[arg](top) */
	FN_MATH2,	/* pop b, a; push fn_math2[arg](a, b) */
	FN_SELECT3,	/* pop c, b, a; push a < 0 ? b : c */
	FN_SELECT4,	/* pop d, c, b, a; push a < 0 ? b : a = 0 ? c : d */
	FN_JUMP,	/* pc = arg */
	FN_JUMP_IF0,	/* pop; when it is 0, pc = arg */
	FN_CALL,	/* pop the arguments of subs[arg]; push its value */
	FN_CALL_COMP,	/* the same, for a colour-valued sub: push its
			 * component arg2 (0..4 red..transmit, 5 gray) */
	FN_INTERNAL,	/* pop fn_internals[arg]'s arguments; push its value */
};

struct fn_op {
	uint16_t op;	/* enum fn_opcode */
	uint16_t arg2;
	int32_t arg;
};

/* The deepest stack a program may need; the compiler refuses more. */
#define FN_MAX_STACK 64
/* The most parameters a function may take (POV-Ray's internals take up
 * to 13: x, y, z and ten more). */
#define FN_MAX_PARAMS 16

struct fn_program {
	const struct fn_op *code;	/* NULL for a pattern or pigment */
	uint32_t ncode;
	const double *k;		/* constants */
	const struct fn_program *const *subs;	/* functions it calls */
	int nparams;			/* how many args fn_eval reads */
	int max_stack;
	/* function { pattern { } }: its value at (x, y, z) */
	const struct sc_pattern *pattern;
	/* function { pigment { } }: colour-valued */
	const struct sc_pigment *pigment;
	/* function { spline { } }: a vector of t */
	const struct fn_spline *spline;
	/* function { transform { } }: the point (x, y, z) transformed */
	const struct xform *transform;
};

/* POV-Ray's spline { }: entries (t, value) sorted by t, each value a
 * float promoted or a vector padded to five components (fn_spline.c). */
enum fn_spline_kind { FN_SPLINE_LINEAR, FN_SPLINE_QUADRATIC,
		      FN_SPLINE_CUBIC, FN_SPLINE_NATURAL };
struct fn_spline {
	enum fn_spline_kind kind;
	size_t n;
	double *t;
	double (*v)[5];
	int dims;		/* of the values it gives: the longest vector's */
	double (*d2)[5];	/* natural: second derivatives; NULL: linear */
};
/* The spline's value at t, in out. */
void fn_spline_at(const struct fn_spline *s, double t, double out[5]);

/* The value of f at args (f->nparams of them).  A colour-valued f gives
 * its red component; fn_eval_colour gives all five. */
double fn_eval(const struct fn_program *f, const double *args);
void fn_eval_colour(const struct fn_program *f, const double *args,
		    double out[5]);
static inline bool fn_is_colour(const struct fn_program *f)
{
	return f->pigment != NULL || f->spline != NULL || f->transform != NULL;
}

/* The builtin functions of function bodies: one argument (fn_math1) and
 * two (fn_math2), by name, with POV-Ray's meaning (log is base 10, ln
 * natural, int truncates, mod is fmod).  Returns the index or -1. */
int fn_math1_index(const char *name);
int fn_math2_index(const char *name);
const char *fn_math1_name(int i);
const char *fn_math2_name(int i);

/* f as POV-Ray's function text, its parameters x, y, z (fn_text.c);
 * calls of declared functions inlined. */
struct sc_writer;
void fn_write(struct sc_writer *w, const struct fn_program *f);
/* The same text, on the heap (the caller frees it). */
char *fn_text(const struct fn_program *f);
/* Whether f or a function it calls uses an internal function (whose
 * text needs functions.inc). */
bool fn_uses_internal(const struct fn_program *f);

/* POV-Ray's internal functions, internal(N) of functions.inc. */
struct fn_internal {
	const char *name;	/* as functions.inc declares it */
	int nargs;		/* x, y, z and the parameters */
	double (*fn)(const double *a);	/* NULL: not built (yet) */
};
/* The row of internal(id), NULL when id names none. */
const struct fn_internal *fn_internal_at(int id);

/* Defined in render/pattern_fn.c: pattern value, pigment colour and
 * POV-Ray's noise at the world point p (generator 1, 2 or 3; others act
 * as 1, as in POV-Ray). */
double fn_pattern_at(const struct sc_pattern *pat, const double p[3]);
void fn_pigment_at(const struct sc_pigment *pig, const double p[3],
		   double out[5]);
double fn_noise_at(const double p[3], int generator);
/* global_settings' noise_generator, the one f_noise3d uses: POV-Ray's 2
 * until a scene sets one. */
void fn_set_noise_generator(int generator);
int fn_scene_noise_generator(void);
/* POV-Ray's vturbulence(lambda, omega, octaves, p): the turbulence warp's
 * displacement at p, in out. */
void fn_vturbulence_at(double lambda, double omega, int octaves,
		       const double p[3], double out[3]);

#endif
