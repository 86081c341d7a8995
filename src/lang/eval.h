/*
 * eval: runs a parsed scene script (directives, macros, includes, -D
 * definitions) and builds the scene model of scene/scene.h.  Errors are
 * reported through diag with the span of the offending construct and a
 * note for each macro frame and include; evaluation stops at the first
 * error and the scene is then incomplete.
 */
#ifndef CSCENE_EVAL_H
#define CSCENE_EVAL_H

#include "cscene.h"

#include "scene/scene.h"

struct eval_define {
	const char *name;
	const char *value;	/* a number if it reads as one, else a string */
};

struct eval_options {
	const char *const *include_dirs;	/* searched in order */
	size_t ninclude_dirs;
	/* --allow-read: read from these too (ev_access.c says what else) */
	const char *const *read_dirs;
	size_t nread_dirs;
	const struct eval_define *defines;
	size_t ndefines;
	/* The whole evaluation's work: loop iterations, macro calls and
	 * includes together; 0: default */
	long loop_limit;
	int recursion_limit;	/* macro and include depth; 0: default */
	size_t max_array_elements;	/* one array; 0: default */
	/* Bytes the evaluation may hold: values, arrays, strings, meshes,
	 * evaluated items and syntax trees; 0: default */
	size_t memory_limit;
	cs_real clock;
	/* POV-Ray's animation identifiers; all 0 and clock_on false (but
	 * for a clock given) in a still, as in POV-Ray */
	cs_real initial_clock, final_clock, clock_delta;
	long frame_number, initial_frame, final_frame;
	bool clock_on;
	int image_width, image_height;	/* values of image_width/height */
};

#define EVAL_DEFAULT_LOOP_LIMIT 10000000L
#define EVAL_DEFAULT_RECURSION_LIMIT 200
#define EVAL_DEFAULT_MAX_ARRAY 50000000
#define EVAL_DEFAULT_MEMORY_LIMIT ((size_t)4 << 30)

/* Finds name: as given when it contains a '/' or exists relative to the
 * current directory, else in include_dirs in order.  Returns a malloc'd
 * path (cs_free it) or NULL. */
char *eval_find_file(const struct eval_options *opt, const char *name);

/* Whether a scene can #declare name (-D checks it as a usage error). */
bool eval_is_declarable(const char *name);

/* Parses and evaluates the scene file at path into scene (initialised by
 * the caller with sc_scene_init).  Returns true when no error was
 * reported.  #debug output goes to the diagnostic stream. */
bool eval_scene_file(const char *path, const struct eval_options *opt,
		     struct sc_scene *scene);

#endif
