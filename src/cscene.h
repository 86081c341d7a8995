/*
 * cscene.h: the few types every stage shares.  Each source file includes this
 * header first (house style), then system headers, then project headers.
 */
#ifndef CSCENE_H
#define CSCENE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define CSCENE_VERSION "0.1.0"

/* pi to more digits than a double holds (glibc's M_PI, which strict C11
 * does not promise), so CS_PI is the double nearest pi, as M_PI is. */
#define CS_PI 3.14159265358979323846

/* The renderer's scalar.  Double keeps scenes from 1e-4 to 1e5 units robust. */
typedef double cs_real;

/* One source text: a scene file, an include, a -D definition or a macro body. */
struct cs_source {
	const char *path;	/* as the user or #include named it */
	const char *text;	/* whole contents, NUL-terminated */
	size_t len;
	/* Where this source was included from; NULL for the main file. */
	const struct cs_source *parent;
	uint32_t parent_offset;	/* byte offset of the #include in parent */
	/* A file read only because --allow-read let it (it may be anything,
	 * /etc/shadow): messages quote the offending token, not its lines. */
	bool quote_token_only;
};

/* A byte range [start, end) of a source: every token and AST node has one. */
struct cs_span {
	const struct cs_source *src;
	uint32_t start, end;
};

#endif
