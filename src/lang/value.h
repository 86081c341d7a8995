/*
 * value: the evaluator's values.  A value is a float, a vector of 2..5
 * components (five components are a colour: red green blue filter transmit,
 * as POV-Ray treats any 5-term expression), a string, an array, or one of
 * the scene things a script can hold in an identifier: objects, textures,
 * pigments, finishes, normals, interiors, materials, cameras, lights,
 * glasses, transforms and colour maps.  Values are small and copied by value; what
 * they point to lives in an arena and is never changed once shared.
 */
#ifndef CSCENE_VALUE_H
#define CSCENE_VALUE_H

#include "cscene.h"

#include "base/alloc.h"
#include "base/vec.h"
#include "base/xform.h"

enum value_type {
	VT_NONE,	/* no value: an array element never assigned */
	VT_FLOAT, VT_VECTOR, VT_STRING, VT_ARRAY,
	VT_OBJECT, VT_TEXTURE, VT_PIGMENT, VT_FINISH, VT_NORMAL,
	VT_INTERIOR, VT_MATERIAL, VT_CAMERA, VT_LIGHT, VT_GLASS,
	VT_TRANSFORM, VT_COLOUR_MAP, VT_SKY,
	VT_MEDIA, VT_DENSITY,	/* u.p: sc_media; a struct sc_pigment (ev_media.c) */
	VT_FUNCTION,	/* u.p: a struct fn_program (scene/fn.h) */
	VT_SPLINE,	/* u.p: a struct fn_spline (scene/fn.h) */
	/* a block of a kind cscene lacks (function { }, spline { } ...),
	 * declared so that an include file defining one still runs; using
	 * it is the error.  u.p: its AST_BLOCK node */
	VT_UNSUPPORTED,
};

struct value_array;

struct value {
	enum value_type type;
	/* VT_VECTOR: 2..5 components; VT_STRING: VALUE_OWNED when u.s is a
	 * string of a value_strings (a copy of the value shares it) */
	int n;
	union {
		double f;
		double v[5];
		const char *s;	/* VT_STRING, NUL-terminated */
		struct value_array *arr;
		const void *p;	/* scene things: see value_type */
	} u;
};

#define VALUE_MAX_DIMS 5
#define VALUE_OWNED 1

struct value_array {
	int ndims;
	size_t dims[VALUE_MAX_DIMS];
	size_t n;		/* product of dims */
	/* row-major; VT_NONE until assigned; NULL until the first element
	 * is, so that an array costs memory only once it is used */
	struct value *elems;
};


struct value value_float(double f);
struct value value_vector(int n, const double *v);
struct value value_vec3(struct vec3 a);
struct value value_string(const char *s);
struct value value_ptr(enum value_type type, const void *p);

/* The name used in messages: "float", "vector", "colour", "string"... */
const char *value_type_name(const struct value *v);

/* Copies v so that it outlives the scratch memory it may point into
 * (strings and arrays are copied deep into arena; scene things are
 * already permanent).  Returns the copy. */
struct value value_persist(struct arena *arena, struct value v);

/* The strings that symbols hold, each a heap block of its own, so that a
 * string replaced is given back: kept in the scene arena, every step of
 * S = concat(S, ...) in a loop stayed for good.  A string released may
 * still be in values in flight (an argument evaluated before a macro call
 * redeclared its symbol), so it is freed only by value_collect, which the
 * evaluator calls where no such value exists. */
struct value_strings {
	struct value_owned *live, *dead;
	size_t bytes;		/* of the live and the dead ones */
};

void value_strings_init(struct value_strings *vs);
/* Frees every string, live or dead. */
void value_strings_fini(struct value_strings *vs);
/* A copy of the string v that lives until released, as a VALUE_OWNED
 * value; what it takes of memory, for a budget checked before. */
struct value value_own(struct value_strings *vs, struct value v);
size_t value_own_bytes(const struct value *v);
/* v, a value a symbol held, is no longer held: a VALUE_OWNED string is
 * freed at the next value_collect.  Other values are left alone. */
void value_release(struct value_strings *vs, const struct value *v);
void value_collect(struct value_strings *vs);

/* Components as a 5-vector: floats fill every component (POV-Ray's
 * promotion), vectors are padded with zeros. */
void value_promote(const struct value *v, int n, double out[5]);

#endif
