/*
 * kind: the one interface every stage reaches a kind of primitive through,
 * in the spirit of pbrt-v4's Shape and of Lua's per-type metatables.  A
 * kind is one file in src/geom/ (NAME.c holds everything NAME-specific:
 * how its block's parameters read, its boxes, its dump and POV-Ray export,
 * its geometry) and one row in src/geom/kinds.c; the evaluator, the scene
 * queries, the dump, the export and the world builder ask the row and name
 * no kind themselves.
 *
 * The interface lives here, in the scene model that every stage already
 * includes, so that no stage includes a later one: the evaluator (lang)
 * reads through struct sc_reader, which it implements; the dump (scene) and
 * the export (cli) write through struct sc_writer, which they implement;
 * the geometry is reached by the world builder (accel) through struct
 * shape_ops (geom/geom.h), opaque here.  sc_kind_of and sc_kind_named are
 * defined by the table in geom/kinds.c: the one place where a declaration
 * of an earlier stage is filled in by a later one, as a vtable is.
 */
#ifndef CSCENE_KIND_H
#define CSCENE_KIND_H

#include "cscene.h"

#include "base/vec.h"
#include "base/xform.h"
#include "scene/scene.h"

struct shape_ops;
struct fn_program;

/* What a kind's read hook reads its block's leading parameters with
 * (implemented by the evaluator, ev_object.c).  Errors do not return. */
struct sc_reader {
	/* a vector (a float fills all three components); missing: the
	 * message when there is none */
	struct vec3 (*vector)(struct sc_reader *r, const char *missing);
	cs_real (*real)(struct sc_reader *r, const char *missing);
	/* an optional float, dflt when the next item is not one */
	cs_real (*opt_real)(struct sc_reader *r, cs_real dflt);
	/* v, the vector just read, made unit; an error there when it is
	 * zero ("BLOCK: the WHAT is zero") */
	struct vec3 (*unit)(struct sc_reader *r, struct vec3 v,
			    const char *what);
	/* a warning at the parameter just read */
	void (*warn_last)(struct sc_reader *r, const char *msg);
	/* a 2-D vector (a float fills both components) */
	struct vec2 (*uv)(struct sc_reader *r, const char *missing);
	/* POV-Ray's count of the points that follow: an integer of at least
	 * min (else the error "BLOCK: too_few" there) and no more than the
	 * items left */
	int (*count)(struct sc_reader *r, int min, const char *too_few);
	/* whether the next item is the keyword word; then it is read */
	bool (*word)(struct sc_reader *r, const char *word);
	/* the place of the next item, for error_at */
	size_t (*mark)(struct sc_reader *r);
	/* an error at the item at mark; does not return */
	void (*error_at)(struct sc_reader *r, size_t mark, const char *fmt, ...)
		__attribute__((format(printf, 3, 4)));
	/* a warning at the whole block */
	void (*warn_block)(struct sc_reader *r, const char *msg);
	/* n bytes in the scene arena, for the object's arrays */
	void *(*alloc)(struct sc_reader *r, size_t n);
	/* a list of n floats <c0, c1, ...> (a polynomial's coefficients)
	 * into out; missing: the message when the next item is none */
	void (*floats)(struct sc_reader *r, cs_real *out, size_t n,
		       const char *missing);
	/* a string; missing: the message when the next item is none */
	const char *(*string)(struct sc_reader *r, const char *missing);
	/* the path of the file the string just read names, found as
	 * #include files are and readable under the scene's access rules
	 * (an error there otherwise; what: "font file") */
	const char *(*file)(struct sc_reader *r, const char *name,
			    const char *what);
	/* the function { } at the next item (a struct fn_program, scene/
	 * fn.h); missing: the message when the next item is none */
	const struct fn_program *(*function)(struct sc_reader *r,
					     const char *missing);
	/* whether the next item is the block word { ... }; then what is
	 * read next are its items, until leave (an error there when some
	 * are left unread) */
	bool (*enter)(struct sc_reader *r, const char *word);
	void (*leave)(struct sc_reader *r);
	/* whether the next item is a vector of up to three components;
	 * then it is read into *out */
	bool (*opt_vector)(struct sc_reader *r, struct vec3 *out);
};

/* Where a kind's dump and export hooks write (implemented by scene/dump.c
 * and cli/export_pov.c, which own spacing, numbers and indentation). */
struct sc_writer {
	/* text; a line's indentation comes first */
	void (*text)(struct sc_writer *w, const char *s);
	void (*num)(struct sc_writer *w, cs_real x);
	void (*vec3)(struct sc_writer *w, struct vec3 v);
	void (*vec2)(struct sc_writer *w, struct vec2 v);
	void (*end_line)(struct sc_writer *w);
	/* one level deeper (+1) or back (-1) */
	void (*nest)(struct sc_writer *w, int change);
	/* a texture block (per-face textures), on lines of its own; xf:
	 * the object's transform (what the export writes it relative to) */
	void (*texture)(struct sc_writer *w, const struct sc_texture *t,
			const struct xform *xf);
};

/* printf into w->text (short pieces: at most 255 bytes). */
void sc_write(struct sc_writer *w, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* A keyword of a kind's block besides its leading parameters and the
 * modifiers every object takes, as the block schema lists it (a section
 * of faces).  'open', sturm and hierarchy are not listed so: the schema
 * makes their rows from the fields of struct sc_kind that read them. */
enum sc_word_type {
	SC_WORD_FLAG,		/* nothing follows */
	SC_WORD_BOOL,		/* an optional on/off */
	SC_WORD_VECTOR,		/* a vector */
	SC_WORD_BLOCK,		/* KEYWORD { ... } */
};

struct sc_kind_word {
	const char *name;
	enum sc_word_type type;
	const char *pov;	/* the section of the kind's POV-Ray page */
};

struct sc_kind {
	const char *name;	/* the keyword that opens its block */
	enum sc_object_kind kind;
	/* The parameters at the head of the block (NAME { CENTRE,
	 * RADIUS ... }); NULL: read by the evaluator itself (ev_mesh.c,
	 * whose blocks stream their entries as they are evaluated). */
	void (*read)(struct sc_reader *r, struct sc_object *o);
	/* 'open': sets it; NULL: the kind has none */
	void (*open)(struct sc_object *o);
	bool sturm;		/* takes POV-Ray's sturm (a solver hint) */
	bool hierarchy;		/* takes POV-Ray's hierarchy (a BVH hint) */
	/* The box of the object in its own space, tight, for min_extent()
	 * and max_extent(); false (or NULL) when it is unbounded. */
	bool (*extent)(const struct sc_object *o, struct aabb *out);
	/* A conservative box in its own space for rays that aim at it (the
	 * light pass, the export's photon targets), with margins where a
	 * curve may bulge; NULL: extent's box. */
	struct aabb (*reach)(const struct sc_object *o);
	/* The parameters in --dump-scene's words, on lines of their own. */
	void (*dump)(struct sc_writer *w, const struct sc_object *o);
	/* The POV-Ray block's opening and geometry ("NAME { 2, 0.5"),
	 * leaving the block open one level deeper. */
	void (*export_pov)(struct sc_writer *w, const struct sc_object *o);
	/* The length scale of the chart's first coordinate against the
	 * surface's at world point p (a longitude shrinks towards the
	 * poles), for chart areas; NULL: 1. */
	cs_real (*chart_stretch)(const struct sc_object *o, struct vec3 p);
	/* Whether the object's faces continue one smooth surface (faces
	 * with normals), which the light pass follows as one wavefront;
	 * NULL: every face is a surface of its own. */
	bool (*smooth_faces)(const struct sc_object *o);
	/* The textures its faces may have besides the object's, in *out;
	 * returns how many.  NULL: none. */
	size_t (*face_textures)(const struct sc_object *o,
				struct sc_texture *const **out);
	/* For surfaces of faces (shape ops nfaces, face), which join the
	 * world's BVH as triangles: whether this one is an item of its own
	 * instead (one small for its distance from the origin, which float
	 * corners would quantise; a solid, whose inside test walks its
	 * hits); NULL for the others. */
	bool (*own_item)(const struct sc_object *o);
	const struct shape_ops *shape;	/* the geometry (geom/geom.h) */
	/* Its other keywords (struct sc_kind_word), for the block schema;
	 * read where its block is (ev_mesh.c for a NULL read). */
	const struct sc_kind_word *words;
	size_t nwords;
	/* The faces' own textures (face_textures) replaced by t, an array
	 * as long; NULL when face_textures is. */
	void (*set_face_textures)(struct sc_object *o, struct sc_texture **t);
};

/* The row of a primitive kind; NULL for CSG. */
const struct sc_kind *sc_kind_of(enum sc_object_kind kind);
/* The i-th row; NULL past the last. */
const struct sc_kind *sc_kind_at(size_t i);
/* The row whose block keyword is name (a kind spelt two ways has a row
 * for each); NULL: no primitive is spelt so. */
const struct sc_kind *sc_kind_named(const char *name);

#endif
