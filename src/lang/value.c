/*
 * value.c: making, naming and persisting values.  Arithmetic lives with
 * the expression evaluator; this file only knows the representation.
 */
#include "cscene.h"

#include <string.h>

#include "lang/value.h"

struct value value_float(double f)
{
	struct value v = { .type = VT_FLOAT };
	v.u.f = f;
	return v;
}

struct value value_vector(int n, const double *c)
{
	struct value v = { .type = VT_VECTOR, .n = n };
	for (int i = 0; i < 5; i++)
		v.u.v[i] = i < n ? c[i] : 0;
	return v;
}

struct value value_vec3(struct vec3 a)
{
	double c[3] = { a.x, a.y, a.z };
	return value_vector(3, c);
}

struct value value_string(const char *s)
{
	struct value v = { .type = VT_STRING };
	v.u.s = s;
	return v;
}

struct value value_ptr(enum value_type type, const void *p)
{
	struct value v = { .type = type };
	v.u.p = p;
	return v;
}

const char *value_type_name(const struct value *v)
{
	static const char *const vector_names[6] = {
		"vector", "vector", "2-D vector", "vector", "4-D vector",
		"colour"
	};
	switch (v->type) {
	case VT_NONE: return "nothing";
	case VT_FLOAT: return "float";
	case VT_VECTOR: return vector_names[v->n];
	case VT_STRING: return "string";
	case VT_ARRAY: return "array";
	case VT_OBJECT: return "object";
	case VT_TEXTURE: return "texture";
	case VT_PIGMENT: return "pigment";
	case VT_FINISH: return "finish";
	case VT_NORMAL: return "normal";
	case VT_INTERIOR: return "interior";
	case VT_MATERIAL: return "material";
	case VT_CAMERA: return "camera";
	case VT_LIGHT: return "light_source";
	case VT_GLASS: return "glass";
	case VT_TRANSFORM: return "transform";
	case VT_COLOUR_MAP: return "colour_map";
	case VT_UNSUPPORTED: return "unsupported block";
	}
	return "value";
}

static struct value_array *persist_array(struct arena *arena,
					 const struct value_array *a)
{
	struct value_array *c = arena_memdup(arena, a, sizeof *a);
	if (!a->elems)
		return c;
	c->elems = ARENA_ARRAY(arena, struct value, a->n ? a->n : 1);
	for (size_t i = 0; i < a->n; i++)
		c->elems[i] = value_persist(arena, a->elems[i]);
	return c;
}

struct value value_persist(struct arena *arena, struct value v)
{
	if (v.type == VT_STRING)
		v.u.s = arena_strdup(arena, v.u.s);
	else if (v.type == VT_ARRAY)
		v.u.arr = persist_array(arena, v.u.arr);
	return v;
}

void value_promote(const struct value *v, int n, double out[5])
{
	for (int i = 0; i < 5; i++) {
		if (v->type == VT_FLOAT)
			out[i] = i < n ? v->u.f : 0;
		else
			out[i] = i < v->n ? v->u.v[i] : 0;
	}
}
