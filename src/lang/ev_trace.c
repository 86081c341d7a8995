/*
 * ev_trace.c: POV-Ray's trace(Object, A, B [, N]): where the ray from A
 * along B first meets the object, <0, 0, 0> when it misses; N, an
 * identifier, is set to the surface's normal there (outward, also seen from inside), or to
 * <0, 0, 0> on a miss.  The object is baked as the scene's are and traced
 * through scene/tracer.h; the tracer of the last object traced is kept,
 * since scripts trace one object in loops.
 */
#include "cscene.h"

#include <string.h>

#include "lang/ev.h"
#include "scene/tracer.h"

static const struct sc_tracer *tracer_of(struct ev *E,
					 const struct ev_object *o)
{
	if (E->trace_obj != o) {
		sc_tracer_free(E->tracer);
		E->tracer = sc_tracer_new(ev_object_bake(E, o));
		E->trace_obj = o;
	}
	return E->tracer;
}

/* Sets the identifier n to v, as #declare would. */
static void set_normal(struct ev *E, const struct ast *n, struct value v)
{
	if (n->kind != AST_IDENT)
		ev_error(E, n->span, E->frame, "trace: the normal's identifier "
			 "expected as the fourth argument");
	if (builtin_is_reserved(n->str))
		ev_error(E, n->span, E->frame, "'%s' is a builtin and cannot be "
			 "redeclared", n->str);
	struct sym *s = scope_declare_slot(&E->scope, n->str);
	if (s->kind == SYM_MACRO)
		ev_error(E, n->span, E->frame, "'%s' is a macro and cannot be "
			 "redeclared as a value", n->str);
	value_release(&E->strings, &s->val);
	s->kind = SYM_VALUE;
	s->val = v;
	s->deprecated = NULL;
}

static struct vec3 vector_arg(struct ev *E, const struct ast *n,
			      const char *what)
{
	struct value v = ev_expr(E, n);
	if (v.type != VT_FLOAT && v.type != VT_VECTOR)
		ev_type_error(E, n, what, "vector", &v);
	double c[5];
	value_promote(&v, 3, c);
	return v3(c[0], c[1], c[2]);
}

struct value ev_trace(struct ev *E, const struct ast *call)
{
	const struct ast_list *a = call->list;
	if (!a || a->n < 3 || a->n > 4)
		ev_error(E, call->span, E->frame, "'trace' takes 3 or 4 "
			 "arguments, %u given", a ? (unsigned)a->n : 0);
	struct value ov = ev_expr(E, a->v[0]);
	if (ov.type != VT_OBJECT)
		ev_type_error(E, a->v[0], "trace", "object", &ov);
	struct vec3 org = vector_arg(E, a->v[1], "trace: the ray's origin");
	struct vec3 dir = vector_arg(E, a->v[2], "trace: the ray's direction");
	struct vec3 p = v3(0, 0, 0), n = v3(0, 0, 0);
	if (!sc_tracer_hit(tracer_of(E, ov.u.p), org, dir, &p, &n))
		p = n = v3(0, 0, 0);
	if (a->n == 4)
		set_normal(E, a->v[3], value_vec3(n));
	return value_vec3(p);
}

void ev_trace_fini(struct ev *E)
{
	sc_tracer_free(E->tracer);
	E->tracer = NULL;
	E->trace_obj = NULL;
}
