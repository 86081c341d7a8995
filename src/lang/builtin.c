/*
 * builtin.c: POV-Ray's builtin constants and functions.  Formatting
 * matches POV-Ray 3.7 (str and vstr are printf %f with the width and
 * precision rules of Parse_Str), log is base 10 and ln natural as in
 * POV-Ray, and seed/rand use POV-Ray's generator so that scripts draw the
 * same numbers.  A result that is not finite (sqrt(-1), acos(2), pow(0,-1))
 * is an error at the call.
 */
#include "cscene.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "base/xform.h"
#include "lang/ev.h"
#include "scene/fn.h"
#include "scene/tracer.h"

typedef struct value (*builtin_fn)(struct ev *E, const struct ast *call,
				   const struct value *args, int nargs);

struct builtin {
	const char *name;
	int min_args, max_args;		/* max -1: any number */
	builtin_fn fn;			/* NULL: not supported by cscene */
};

/* ---------------------------------------------------------- argument help */

static const struct ast *arg_node(const struct ast *call, int i)
{
	return call->list->v[i];
}

static double arg_float(struct ev *E, const struct ast *call,
			const struct value *args, int i)
{
	if (args[i].type != VT_FLOAT)
		ev_type_error(E, arg_node(call, i), call->str, "float", &args[i]);
	return args[i].u.f;
}

static int arg_int(struct ev *E, const struct ast *call,
		   const struct value *args, int i)
{
	double f = arg_float(E, call, args, i);
	if (!(fabs(f) < 2147483647.0))
		ev_error(E, arg_node(call, i)->span, E->frame,
			 "%s: %g is out of range", call->str, f);
	return (int)f;
}

static struct vec3 arg_vec3(struct ev *E, const struct ast *call,
			    const struct value *args, int i)
{
	const struct value *v = &args[i];
	if (v->type == VT_FLOAT)
		return v3(v->u.f, v->u.f, v->u.f);
	if (v->type != VT_VECTOR || v->n > 3)
		ev_type_error(E, arg_node(call, i), call->str, "vector", v);
	return v3(v->u.v[0], v->u.v[1], v->u.v[2]);
}

static const char *arg_string(struct ev *E, const struct ast *call,
			      const struct value *args, int i)
{
	if (args[i].type != VT_STRING)
		ev_type_error(E, arg_node(call, i), call->str, "string", &args[i]);
	return args[i].u.s;
}

static const struct value_array *arg_array(struct ev *E, const struct ast *call,
					   const struct value *args, int i)
{
	if (args[i].type != VT_ARRAY)
		ev_type_error(E, arg_node(call, i), call->str, "array", &args[i]);
	return args[i].u.arr;
}

static struct value finite_result(struct ev *E, const struct ast *call, double r)
{
	if (!isfinite(r))
		ev_error(E, call->span, E->frame,
			 "%s is undefined for these arguments", call->str);
	return value_float(r);
}

/* --------------------------------------------------------- float functions */

static double deg_to_rad(double d) { return d * (CS_PI / 180); }
static double rad_to_deg(double r) { return r * (180 / CS_PI); }
/* trunc(-0.5) is -0, which str() would print as "-0"; POV-Ray prints 0. */
static double trunc_int(double f) { return trunc(f) + 0.0; }

static const struct {
	const char *name;
	double (*f)(double);
} unary_math[] = {
	{ "abs", fabs }, { "acos", acos }, { "acosh", acosh }, { "asin", asin },
	{ "asinh", asinh }, { "atan", atan }, { "atanh", atanh },
	{ "ceil", ceil }, { "cos", cos }, { "cosh", cosh },
	{ "degrees", rad_to_deg }, { "exp", exp }, { "floor", floor },
	{ "int", trunc_int }, { "ln", log }, { "log", log10 },
	{ "radians", deg_to_rad }, { "sin", sin }, { "sinh", sinh },
	{ "sqrt", sqrt }, { "tan", tan }, { "tanh", tanh },
};

static struct value fn_unary_math(struct ev *E, const struct ast *call,
				  const struct value *args, int nargs)
{
	(void)nargs;
	double x = arg_float(E, call, args, 0);
	for (size_t i = 0; i < sizeof unary_math / sizeof unary_math[0]; i++)
		if (strcmp(unary_math[i].name, call->str) == 0)
			return finite_result(E, call, unary_math[i].f(x));
	return value_float(0);
}

static struct value fn_atan2(struct ev *E, const struct ast *call,
			     const struct value *args, int nargs)
{
	(void)nargs;
	return finite_result(E, call, atan2(arg_float(E, call, args, 0),
				     arg_float(E, call, args, 1)));
}

static struct value fn_pow(struct ev *E, const struct ast *call,
			   const struct value *args, int nargs)
{
	(void)nargs;
	return finite_result(E, call, pow(arg_float(E, call, args, 0),
				   arg_float(E, call, args, 1)));
}

static double divisor(struct ev *E, const struct ast *call,
		      const struct value *args)
{
	double b = arg_float(E, call, args, 1);
	if (b == 0)
		ev_error(E, call->span, E->frame, "%s: division by zero",
			 call->str);
	return b;
}

static struct value fn_mod(struct ev *E, const struct ast *call,
			   const struct value *args, int nargs)
{
	(void)nargs;
	double b = divisor(E, call, args);
	return value_float(fmod(arg_float(E, call, args, 0), b));
}

static struct value fn_div(struct ev *E, const struct ast *call,
			   const struct value *args, int nargs)
{
	(void)nargs;
	double b = divisor(E, call, args);
	return value_float(trunc_int(arg_float(E, call, args, 0) / b));
}

static struct value fn_minmax(struct ev *E, const struct ast *call,
			      const struct value *args, int nargs)
{
	bool is_min = strcmp(call->str, "min") == 0;
	double r = arg_float(E, call, args, 0);
	for (int i = 1; i < nargs; i++) {
		double x = arg_float(E, call, args, i);
		r = is_min ? fmin(r, x) : fmax(r, x);
	}
	return value_float(r);
}

/* select(A, B, C [, D]): B when A < 0; else C, or with D: C when A = 0
 * and D when A > 0. */
static struct value fn_select(struct ev *E, const struct ast *call,
			      const struct value *args, int nargs)
{
	double a = arg_float(E, call, args, 0);
	if (a < 0)
		return args[1];
	if (nargs == 3 || a == 0)
		return args[2];
	return args[3];
}

static struct value fn_bitwise(struct ev *E, const struct ast *call,
			       const struct value *args, int nargs)
{
	unsigned r = (unsigned)arg_int(E, call, args, 0);
	for (int i = 1; i < nargs; i++) {
		unsigned x = (unsigned)arg_int(E, call, args, i);
		if (strcmp(call->str, "bitwise_and") == 0)
			r &= x;
		else if (strcmp(call->str, "bitwise_or") == 0)
			r |= x;
		else
			r ^= x;
	}
	return value_float((double)r);
}

/* -------------------------------------------------------- vector functions */

static struct value fn_vlength(struct ev *E, const struct ast *call,
			       const struct value *args, int nargs)
{
	(void)nargs;
	return value_float(v3_length(arg_vec3(E, call, args, 0)));
}

static struct value fn_vnormalize(struct ev *E, const struct ast *call,
				  const struct value *args, int nargs)
{
	(void)nargs;
	struct vec3 v = arg_vec3(E, call, args, 0);
	if (v3_length(v) == 0)
		ev_error(E, call->span, E->frame,
			 "vnormalize of a zero-length vector");
	return value_vec3(v3_normalize(v));
}

static struct value fn_vdot(struct ev *E, const struct ast *call,
			    const struct value *args, int nargs)
{
	(void)nargs;
	return value_float(v3_dot(arg_vec3(E, call, args, 0),
				  arg_vec3(E, call, args, 1)));
}

static struct value fn_vcross(struct ev *E, const struct ast *call,
			      const struct value *args, int nargs)
{
	(void)nargs;
	return value_vec3(v3_cross(arg_vec3(E, call, args, 0),
				   arg_vec3(E, call, args, 1)));
}

static struct value fn_vrotate(struct ev *E, const struct ast *call,
			       const struct value *args, int nargs)
{
	(void)nargs;
	struct xform r = xf_rotate(arg_vec3(E, call, args, 1));
	return value_vec3(xf_dir(&r.fwd, arg_vec3(E, call, args, 0)));
}

static struct value fn_vaxis_rotate(struct ev *E, const struct ast *call,
				    const struct value *args, int nargs)
{
	(void)nargs;
	struct vec3 axis = arg_vec3(E, call, args, 1);
	if (v3_length(axis) == 0)
		ev_error(E, call->span, E->frame,
			 "vaxis_rotate about a zero-length axis");
	struct xform r = xf_axis_rotate(axis, arg_float(E, call, args, 2));
	return value_vec3(xf_dir(&r.fwd, arg_vec3(E, call, args, 0)));
}

/* -------------------------------------------------------- string functions */

static char *scratch_string(struct ev *E, size_t n)
{
	return arena_alloc(&E->scratch, n + 1);
}

/* printf's %f with POV-Ray's width rule: w > 0 pads with spaces, w < 0
 * with zeros to -w; p < 0 means the default precision. */
static int format_float(char *buf, size_t size, double f, int w, int p)
{
	char fmt[32];
	int aw = w < 0 ? -w : w;
	if (p < 0)
		snprintf(fmt, sizeof fmt, w < 0 ? "%%0%df" : "%%%df", aw);
	else
		snprintf(fmt, sizeof fmt, w < 0 ? "%%0%d.%df" : "%%%d.%df", aw, p);
	return snprintf(buf, size, fmt, f);
}

static char *formatted(struct ev *E, double f, int w, int p)
{
	int n = format_float(NULL, 0, f, w, p);
	char *s = scratch_string(E, (size_t)n);
	format_float(s, (size_t)n + 1, f, w, p);
	return s;
}

/* str's and vstr's width (what is "width") or precision, -40 to 40. */
static int format_arg(struct ev *E, const struct ast *call,
		      const struct value *args, int i, const char *what)
{
	int p = arg_int(E, call, args, i);
	if (p > 40 || p < -40)
		ev_error(E, arg_node(call, i)->span, E->frame,
			 "%s: %s %d is out of range", call->str, what, p);
	return p;
}

static struct value fn_str(struct ev *E, const struct ast *call,
			   const struct value *args, int nargs)
{
	(void)nargs;
	return value_string(formatted(E, arg_float(E, call, args, 0),
				      format_arg(E, call, args, 1, "width"),
				      format_arg(E, call, args, 2, "precision")));
}

/* vstr(N, V, SEP, W, P): N components of V (promoted), each like str. */
static struct value fn_vstr(struct ev *E, const struct ast *call,
			    const struct value *args, int nargs)
{
	(void)nargs;
	int n = arg_int(E, call, args, 0);
	if (n < 1 || n > 5)
		ev_error(E, arg_node(call, 0)->span, E->frame,
			 "vstr: 1 to 5 components, not %d", n);
	const struct value *v = &args[1];
	if (v->type != VT_FLOAT && v->type != VT_VECTOR)
		ev_type_error(E, arg_node(call, 1), "vstr", "vector", v);
	const char *sep = arg_string(E, call, args, 2);
	int w = format_arg(E, call, args, 3, "width");
	int p = format_arg(E, call, args, 4, "precision");
	/* unlike arithmetic, vstr pads a float with zeros (POV-Ray 3.7) */
	double c[5] = { 0, 0, 0, 0, 0 };
	if (v->type == VT_FLOAT)
		c[0] = v->u.f;
	else
		value_promote(v, n, c);
	char *parts[5];
	size_t len = 0;
	for (int i = 0; i < n; i++) {
		parts[i] = formatted(E, c[i], w, p);
		len += strlen(parts[i]) + strlen(sep);
	}
	char *s = scratch_string(E, len);
	for (int i = 0; i < n; i++) {
		strcat(s, parts[i]);
		if (i + 1 < n)
			strcat(s, sep);
	}
	return value_string(s);
}

#define CONCAT_MAX_BYTES (1 << 24)

static struct value fn_concat(struct ev *E, const struct ast *call,
			      const struct value *args, int nargs)
{
	size_t len = 0;
	for (int i = 0; i < nargs; i++)
		len += strlen(arg_string(E, call, args, i));
	/* S = concat(S, S) in a loop doubles without bound */
	if (len > CONCAT_MAX_BYTES)
		ev_error(E, call->span, E->frame, "concat: the result would be "
			 "%zu bytes long, more than %d (the limit)", len,
			 CONCAT_MAX_BYTES);
	char *s = scratch_string(E, len), *end = s;
	for (int i = 0; i < nargs; i++) {
		size_t n = strlen(args[i].u.s);
		memcpy(end, args[i].u.s, n);
		end += n;
	}
	return value_string(s);
}

static struct value fn_chr(struct ev *E, const struct ast *call,
			   const struct value *args, int nargs)
{
	(void)nargs;
	int c = arg_int(E, call, args, 0);
	if (c < 1 || c > 255)
		ev_error(E, call->span, E->frame,
			 "chr: character code %d is not 1 to 255", c);
	char *s = scratch_string(E, 1);
	s[0] = (char)c;
	return value_string(s);
}

static struct value fn_asc(struct ev *E, const struct ast *call,
			   const struct value *args, int nargs)
{
	(void)nargs;
	return value_float((unsigned char)arg_string(E, call, args, 0)[0]);
}

static struct value fn_strlen(struct ev *E, const struct ast *call,
			      const struct value *args, int nargs)
{
	(void)nargs;
	return value_float((double)strlen(arg_string(E, call, args, 0)));
}

/* substr(S, P, L): L characters from position P (1-based). */
static struct value fn_substr(struct ev *E, const struct ast *call,
			      const struct value *args, int nargs)
{
	(void)nargs;
	const char *s = arg_string(E, call, args, 0);
	int p = arg_int(E, call, args, 1), l = arg_int(E, call, args, 2);
	size_t n = strlen(s);
	if (p < 1 || l < 0 || (size_t)p + (size_t)l - 1 > n)
		ev_error(E, call->span, E->frame,
			 "substr: start %d and length %d do not fit in a "
			 "string of %zu characters", p, l, n);
	return value_string(arena_strndup(&E->scratch, s + p - 1, (size_t)l));
}

static struct value fn_case(struct ev *E, const struct ast *call,
			    const struct value *args, int nargs)
{
	(void)nargs;
	char *s = arena_strdup(&E->scratch, arg_string(E, call, args, 0));
	bool upper = strcmp(call->str, "strupr") == 0;
	for (char *p = s; *p; p++)
		*p = (char)(upper ? toupper((unsigned char)*p)
				  : tolower((unsigned char)*p));
	return value_string(s);
}

/* POV-Ray's times are days since 2000-01-01 00:00 UTC (datetime, now). */
#define EPOCH_2000 946684800.0
#define SECONDS_PER_DAY 86400.0
#define DATETIME_MAX 256

/* datetime(DAYS [, FORMAT]): strftime of that UTC time; POV-Ray 3.7's
 * default format is "%Y-%m-%d %H:%M:%SZ". */
static struct value fn_datetime(struct ev *E, const struct ast *call,
				const struct value *args, int nargs)
{
	double days = arg_float(E, call, args, 0);
	const char *fmt = nargs > 1 ? arg_string(E, call, args, 1)
				    : "%Y-%m-%d %H:%M:%SZ";
	double secs = floor(EPOCH_2000 + days * SECONDS_PER_DAY);
	if (!(fabs(secs) < 1e15))
		ev_error(E, call->span, E->frame, "datetime: %g days is out of "
			 "range", days);
	time_t t = (time_t)secs;
	struct tm tm;
	char *out = arena_alloc(&E->scratch, DATETIME_MAX);
	if (!gmtime_r(&t, &tm) || (fmt[0] && !strftime(out, DATETIME_MAX, fmt, &tm)))
		ev_error(E, call->span, E->frame, "datetime: cannot write the "
			 "time with format \"%s\"", fmt);
	if (!fmt[0])
		out[0] = '\0';
	return value_string(out);
}

static struct value fn_val(struct ev *E, const struct ast *call,
			   const struct value *args, int nargs)
{
	(void)nargs;
	return value_float(strtod(arg_string(E, call, args, 0), NULL));
}

/* strcmp(A, B): -1, 0 or 1. */
static struct value fn_strcmp(struct ev *E, const struct ast *call,
			      const struct value *args, int nargs)
{
	(void)nargs;
	int c = strcmp(arg_string(E, call, args, 0),
		       arg_string(E, call, args, 1));
	return value_float(c < 0 ? -1 : c > 0);
}

static struct value fn_file_exists(struct ev *E, const struct ast *call,
				   const struct value *args, int nargs)
{
	(void)nargs;
	/* a file the scene may not read does not exist for it */
	char *path = eval_find_file(E->opt, arg_string(E, call, args, 0));
	bool found = path && ev_may_read(E, path);
	cs_free(path);
	return value_float(found);
}

static struct value fn_extent(struct ev *E, const struct ast *call,
			      const struct value *args, int nargs)
{
	(void)nargs;
	if (args[0].type != VT_OBJECT)
		ev_type_error(E, arg_node(call, 0), call->str, "object", &args[0]);
	struct aabb b;
	ev_object_bounds(args[0].u.p, &b);
	return value_vec3(strcmp(call->str, "min_extent") == 0 ? b.lo : b.hi);
}

/* inside(OBJECT, POINT): 1 when the point is inside the object, as the
 * scene would bake it now.  Baking adds the lights an object holds to the
 * scene; they are taken back. */
static struct value fn_inside(struct ev *E, const struct ast *call,
			      const struct value *args, int nargs)
{
	(void)nargs;
	if (args[0].type != VT_OBJECT)
		ev_type_error(E, arg_node(call, 0), "inside", "object", &args[0]);
	struct vec3 p = arg_vec3(E, call, args, 1);
	size_t nlights = E->scene->nlights;
	const struct sc_object *o = ev_object_bake(E, args[0].u.p);
	E->scene->nlights = nlights;
	return value_float(sc_object_inside(o, p));
}

/* -------------------------------------------------------- arrays, random */

static struct value fn_dimensions(struct ev *E, const struct ast *call,
				  const struct value *args, int nargs)
{
	(void)nargs;
	return value_float(arg_array(E, call, args, 0)->ndims);
}

static struct value fn_dimension_size(struct ev *E, const struct ast *call,
				      const struct value *args, int nargs)
{
	(void)nargs;
	const struct value_array *a = arg_array(E, call, args, 0);
	int d = arg_int(E, call, args, 1);
	if (d < 1 || d > a->ndims)
		ev_error(E, arg_node(call, 1)->span, E->frame,
			 "dimension_size: the array has no dimension %d", d);
	return value_float((double)a->dims[d - 1]);
}

/* POV-Ray's stream generator (POV_rand): a 32-bit LCG scaled to [0, 1]. */
static struct value fn_seed(struct ev *E, const struct ast *call,
			    const struct value *args, int nargs)
{
	(void)nargs;
	int s = arg_int(E, call, args, 0);
	CS_GROW(E->rand_streams, E->streams_cap, E->nstreams + 1);
	E->rand_streams[E->nstreams] = (unsigned)s;
	return value_float((double)E->nstreams++);
}

static struct value fn_rand(struct ev *E, const struct ast *call,
			    const struct value *args, int nargs)
{
	(void)nargs;
	int i = arg_int(E, call, args, 0);
	if (i < 0 || (size_t)i >= E->nstreams)
		ev_error(E, call->span, E->frame,
			 "rand: %d is not a stream made by seed()", i);
	uint32_t r = (uint32_t)(E->rand_streams[i] * 1812433253u + 12345u);
	E->rand_streams[i] = r;
	return value_float((double)r / 4294967295.0);
}

/* vturbulence(lambda, omega, octaves, P): the turbulence warp's
 * displacement, POV-Ray's values (render/noise.h) */
static struct value fn_vturbulence(struct ev *E, const struct ast *call,
				   const struct value *args, int nargs)
{
	(void)nargs;
	double lambda = arg_float(E, call, args, 0);
	double omega = arg_float(E, call, args, 1);
	int octaves = arg_int(E, call, args, 2);
	struct vec3 p = arg_vec3(E, call, args, 3);
	if (octaves < 1 || octaves > 10)
		ev_error(E, call->span, E->frame, "vturbulence: 1 to 10 "
			 "octaves expected, %d given", octaves);
	double q[3] = { p.x, p.y, p.z }, d[3];
	fn_vturbulence_at(lambda, omega, octaves, q, d);
	return value_vector(3, d);
}

/* ------------------------------------------------------------- the table */

static const struct builtin builtins[] = {
	{ "abs", 1, 1, fn_unary_math }, { "acos", 1, 1, fn_unary_math },
	{ "acosh", 1, 1, fn_unary_math }, { "asc", 1, 1, fn_asc },
	{ "asin", 1, 1, fn_unary_math }, { "asinh", 1, 1, fn_unary_math },
	{ "atan", 1, 1, fn_unary_math }, { "atan2", 2, 2, fn_atan2 },
	{ "atanh", 1, 1, fn_unary_math },
	{ "bitwise_and", 2, -1, fn_bitwise }, { "bitwise_or", 2, -1, fn_bitwise },
	{ "bitwise_xor", 2, -1, fn_bitwise },
	{ "ceil", 1, 1, fn_unary_math }, { "chr", 1, 1, fn_chr },
	{ "concat", 1, -1, fn_concat }, { "cos", 1, 1, fn_unary_math },
	{ "cosh", 1, 1, fn_unary_math }, { "datetime", 1, 2, fn_datetime },
	{ "defined", 1, 1, NULL }, { "degrees", 1, 1, fn_unary_math },
	{ "dimension_size", 2, 2, fn_dimension_size },
	{ "dimensions", 1, 1, fn_dimensions }, { "div", 2, 2, fn_div },
	{ "exp", 1, 1, fn_unary_math }, { "file_exists", 1, 1, fn_file_exists },
	{ "floor", 1, 1, fn_unary_math }, { "inside", 2, 2, fn_inside },
	{ "int", 1, 1, fn_unary_math }, { "ln", 1, 1, fn_unary_math },
	{ "log", 1, 1, fn_unary_math }, { "max", 1, -1, fn_minmax },
	{ "max_extent", 1, 1, fn_extent }, { "min", 1, -1, fn_minmax },
	{ "min_extent", 1, 1, fn_extent }, { "mod", 2, 2, fn_mod },
	{ "pow", 2, 2, fn_pow }, { "radians", 1, 1, fn_unary_math },
	{ "rand", 1, 1, fn_rand }, { "seed", 1, 1, fn_seed },
	{ "select", 3, 4, fn_select }, { "sin", 1, 1, fn_unary_math },
	{ "sinh", 1, 1, fn_unary_math }, { "sqrt", 1, 1, fn_unary_math },
	{ "str", 3, 3, fn_str }, { "strcmp", 2, 2, fn_strcmp },
	{ "strlen", 1, 1, fn_strlen }, { "strlwr", 1, 1, fn_case },
	{ "strupr", 1, 1, fn_case }, { "substr", 3, 3, fn_substr },
	{ "tan", 1, 1, fn_unary_math }, { "tanh", 1, 1, fn_unary_math },
	{ "trace", 3, 4, NULL }, { "val", 1, 1, fn_val },
	{ "vaxis_rotate", 3, 3, fn_vaxis_rotate }, { "vcross", 2, 2, fn_vcross },
	{ "vdot", 2, 2, fn_vdot }, { "vlength", 1, 1, fn_vlength },
	{ "vnormalize", 1, 1, fn_vnormalize }, { "vrotate", 2, 2, fn_vrotate },
	{ "vstr", 5, 5, fn_vstr }, { "vturbulence", 4, 4, fn_vturbulence },
};

#define NBUILTINS (sizeof builtins / sizeof builtins[0])

/* Every builtin is named in lower case: a macro call such as P(I, J) is
 * told from one without a search. */
static const struct builtin *find_builtin(const char *name)
{
	if (!(*name >= 'a' && *name <= 'z'))
		return NULL;
	size_t lo = 0, hi = NBUILTINS;
	while (lo < hi) {
		size_t mid = (lo + hi) / 2;
		int c = strcmp(name, builtins[mid].name);
		if (c == 0)
			return &builtins[mid];
		if (c < 0)
			hi = mid;
		else
			lo = mid + 1;
	}
	return NULL;
}

bool builtin_is_function(const char *name)
{
	return find_builtin(name) != NULL;
}

/* defined(IDENT): takes the identifier itself, not its value. */
static struct value call_defined(struct ev *E, const struct ast *call)
{
	return value_float(ev_is_defined(E, arg_node(call, 0)));
}

struct value builtin_call(struct ev *E, const struct ast *call)
{
	const struct builtin *b = find_builtin(call->str);
	int nargs = call->list ? (int)call->list->n : 0;
	if (nargs < b->min_args || (b->max_args >= 0 && nargs > b->max_args)) {
		if (b->min_args == b->max_args)
			ev_error(E, call->span, E->frame,
				 "'%s' takes %d argument%s, %d given", b->name,
				 b->min_args, b->min_args == 1 ? "" : "s", nargs);
		ev_error(E, call->span, E->frame,
			 "'%s' takes at least %d arguments, %d given", b->name,
			 b->min_args, nargs);
	}
	if (strcmp(b->name, "defined") == 0)
		return call_defined(E, call);
	if (strcmp(b->name, "trace") == 0)
		return ev_trace(E, call);
	if (!b->fn) {
		char what[48];
		snprintf(what, sizeof what, "the function '%s'", b->name);
		ev_unsupported(E, call->span, E->frame, what);
	}
	struct value *args = ARENA_ARRAY(&E->scratch, struct value,
					 nargs ? (size_t)nargs : 1);
	for (int i = 0; i < nargs; i++)
		args[i] = ev_expr(E, arg_node(call, i));
	struct value r = b->fn(E, call, args, nargs);
	/* every function at once: vlength of a huge vector, val("inf")... */
	int k = r.type == VT_FLOAT ? 1 : r.type == VT_VECTOR ? r.n : 0;
	for (int i = 0; i < k; i++)
		if (!isfinite(r.type == VT_FLOAT ? r.u.f : r.u.v[i]))
			ev_error(E, call->span, E->frame, "%s: the result is "
				 "not a finite number", call->str);
	return r;
}

/* ------------------------------------------------------------- constants */

static const char *const constant_names[] = {
	"clock", "clock_delta", "clock_on", "false", "final_clock",
	"final_frame", "frame_number", "image_height", "image_width",
	"initial_clock", "initial_frame", "no", "now", "off", "on", "pi", "t",
	"true",
	"u", "v", "version", "x", "y", "yes", "z",
};

static struct value axis(int n, int i)
{
	double c[4] = { 0, 0, 0, 0 };
	c[i] = 1;
	return value_vector(n, c);
}

bool builtin_constant(struct ev *E, const char *name, struct value *out)
{
	static const struct { const char *name; double value; } floats[] = {
		{ "false", 0 }, { "no", 0 }, { "off", 0 }, { "on", 1 }, { "pi", CS_PI }, { "true", 1 },
		{ "yes", 1 },
	};
	for (size_t i = 0; i < sizeof floats / sizeof floats[0]; i++)
		if (strcmp(name, floats[i].name) == 0)
			return *out = value_float(floats[i].value), true;
	if (name[0] && !name[1] && strchr("xyztuv", name[0])) {
		const char *p = strchr("xyzt", name[0]);
		*out = p ? axis(name[0] == 't' ? 4 : 3, (int)(p - "xyzt"))
			 : axis(2, name[0] == 'v');
		return true;
	}
	const struct eval_options *opt = E->opt;
	if (strcmp(name, "clock") == 0)
		*out = value_float(opt->clock);
	else if (strcmp(name, "clock_delta") == 0)
		*out = value_float(opt->clock_delta);
	else if (strcmp(name, "clock_on") == 0)
		*out = value_float(opt->clock_on);
	else if (strcmp(name, "initial_clock") == 0)
		*out = value_float(opt->initial_clock);
	else if (strcmp(name, "final_clock") == 0)
		*out = value_float(opt->final_clock);
	else if (strcmp(name, "frame_number") == 0)
		*out = value_float((double)opt->frame_number);
	else if (strcmp(name, "initial_frame") == 0)
		*out = value_float((double)opt->initial_frame);
	else if (strcmp(name, "final_frame") == 0)
		*out = value_float((double)opt->final_frame);
	else if (strcmp(name, "image_width") == 0)
		*out = value_float(E->opt->image_width);
	else if (strcmp(name, "image_height") == 0)
		*out = value_float(E->opt->image_height);
	else if (strcmp(name, "now") == 0)
		*out = value_float(((double)time(NULL) - EPOCH_2000) /
				   SECONDS_PER_DAY);
	else if (strcmp(name, "version") == 0)
		*out = value_float(E->scene->version);
	else
		return false;
	return true;
}

bool builtin_is_reserved(const char *name)
{
	for (size_t i = 0; i < sizeof constant_names / sizeof constant_names[0]; i++)
		if (strcmp(name, constant_names[i]) == 0)
			return true;
	return builtin_is_function(name);
}
