/*
 * value.c: making, naming and persisting values.  Arithmetic lives with
 * the expression evaluator; this file only knows the representation.
 */
#include "cscene.h"

#include <assert.h>
#include <stddef.h>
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
	case VT_SKY: return "sky_sphere";
	case VT_DENSITY: return "density";
	case VT_FUNCTION: return "function";
	case VT_SPLINE: return "spline";
	case VT_MEDIA: return "media";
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
		v.u.s = arena_strdup(arena, v.u.s), v.n = 0;
	else if (v.type == VT_ARRAY)
		v.u.arr = persist_array(arena, v.u.arr);
	return v;
}

/* ---------------------------------------------------------- owned strings */

struct value_owned {
	struct value_owned *prev, *next;	/* in live, or next in dead */
	size_t bytes;
	char s[];
};

void value_strings_init(struct value_strings *vs)
{
	vs->live = vs->dead = NULL;
	vs->bytes = 0;
}

static void free_list(struct value_strings *vs, struct value_owned *o)
{
	while (o) {
		struct value_owned *next = o->next;
		vs->bytes -= o->bytes;
		cs_free(o);
		o = next;
	}
}

void value_strings_fini(struct value_strings *vs)
{
	free_list(vs, vs->live);
	free_list(vs, vs->dead);
	assert(vs->bytes == 0);
	value_strings_init(vs);
}

size_t value_own_bytes(const struct value *v)
{
	return v->type == VT_STRING
		       ? sizeof(struct value_owned) + strlen(v->u.s) + 1 : 0;
}

struct value value_own(struct value_strings *vs, struct value v)
{
	assert(v.type == VT_STRING);
	size_t bytes = value_own_bytes(&v);
	struct value_owned *o = cs_malloc(bytes);
	memcpy(o->s, v.u.s, bytes - sizeof *o);
	o->bytes = bytes;
	o->prev = NULL;
	o->next = vs->live;
	if (vs->live)
		vs->live->prev = o;
	vs->live = o;
	vs->bytes += bytes;
	v.u.s = o->s;
	v.n = VALUE_OWNED;
	return v;
}

void value_release(struct value_strings *vs, const struct value *v)
{
	if (v->type != VT_STRING || v->n != VALUE_OWNED)
		return;
	struct value_owned *o = (struct value_owned *)
		(v->u.s - offsetof(struct value_owned, s));
	if (o->prev)
		o->prev->next = o->next;
	else
		vs->live = o->next;
	if (o->next)
		o->next->prev = o->prev;
	o->prev = NULL;
	o->next = vs->dead;
	vs->dead = o;
}

void value_collect(struct value_strings *vs)
{
	free_list(vs, vs->dead);
	vs->dead = NULL;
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
