/*
 * parse: source texts and the front end's entry point.  A source is read
 * whole into the arena; parsing builds its item list or reports located
 * syntax errors (at most PARSE_MAX_ERRORS, then it stops).
 */
#ifndef CSCENE_PARSE_H
#define CSCENE_PARSE_H

#include "cscene.h"

#include <limits.h>

#include "base/alloc.h"
#include "lang/ast.h"

#define PARSE_MAX_ERRORS 20

/* A source must fit the 32-bit offsets of struct cs_span and flex's int;
 * a larger file is refused before it is read (EFBIG). */
#define SOURCE_MAX_BYTES ((size_t)INT_MAX - 2)

/* Reads path into a new source in arena; NULL (errno set) if unreadable.
 * parent/offset record the #include that asked for it (NULL, 0 for none). */
const struct cs_source *source_from_file(struct arena *arena, const char *path,
					 const struct cs_source *parent,
					 uint32_t offset);
/* A source from text (a -D value, a test); text is copied into arena. */
const struct cs_source *source_from_string(struct arena *arena,
					   const char *name, const char *text);

/* Parses src into an item list in arena.  Syntax errors are reported
 * through diag; *nerr receives their count (the list is then partial and
 * must not be evaluated). */
struct ast_list *parse_source(struct arena *arena,
			      const struct cs_source *src, int *nerr);

/* Parses the bytes [start, end) of src as a list of items, reporting its
 * syntax errors as parse_source does; returns how many there were.  For
 * the message about a macro body that is no list of whole items. */
int parse_report_range(struct arena *arena, const struct cs_source *src,
		       uint32_t start, uint32_t end);

/* The same, quietly: the items, or a partial list and *nerr > 0.  For a
 * macro body that works on tokens, once its #if directives that split a
 * bracket are resolved (ev_split.c). */
struct ast_list *parse_items_range(struct arena *arena,
				   const struct cs_source *src, uint32_t start,
				   uint32_t end, int *nerr);

/* Text helpers for such bodies: past the string or comment starting at
 * t[i], if one does (else i); the directive word after t[i] == '#' (blanks
 * may come between), or NULL, its length in *wlen. */
size_t parse_skip_text(const char *t, size_t len, size_t i);
const char *parse_directive_word(const char *t, size_t len, size_t i,
				 size_t *wlen);

#endif
