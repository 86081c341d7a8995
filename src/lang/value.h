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
	VT_TRANSFORM, VT_COLOUR_MAP,
	/* a block of a kind cscene lacks (function { }, spline { } ...),
	 * declared so that an include file defining one still runs; using
	 * it is the error.  u.p: its AST_BLOCK node */
	VT_UNSUPPORTED,
};

struct value_array;

struct value {
	enum value_type type;
	int n;			/* VT_VECTOR: 2..5 components */
	union {
		double f;
		double v[5];
		const char *s;	/* VT_STRING, NUL-terminated */
		struct value_array *arr;
		const void *p;	/* scene things: see value_type */
	} u;
};

#define VALUE_MAX_DIMS 5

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

/* Components as a 5-vector: floats fill every component (POV-Ray's
 * promotion), vectors are padded with zeros. */
void value_promote(const struct value *v, int n, double out[5]);

#endif
