/*
 * diag: diagnostics in mandoc/gcc shape, "cscene: FILE:LINE:COL: error: msg",
 * followed by the source line and a caret under the span, then a note for each
 * include frame.  Line and column are computed only when printing.  The exit
 * status of the program is the worst level seen (STYLE.md section 4).
 */
#ifndef CSCENE_DIAG_H
#define CSCENE_DIAG_H

#include "cscene.h"

#include <stdarg.h>
#include <stdio.h>

enum diag_level { DIAG_NOTE, DIAG_WARNING, DIAG_ERROR, DIAG_FATAL };

/* Where messages go (stderr unless a test redirects) and the worst seen. */
void diag_set_stream(FILE *f);
enum diag_level diag_worst(void);
int diag_error_count(void);
void diag_reset(void);

/* A located message.  span.src may be NULL for a message with no place. */
void diag_at(enum diag_level level, struct cs_span span, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
void diag_vat(enum diag_level level, struct cs_span span, const char *fmt,
	      va_list ap);
/* "cscene: error: msg" with no place (usage and I/O errors). */
void diag_plain(enum diag_level level, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* Plain text to the diagnostic stream (#debug output). */
void diag_text(const char *text);

/* A stop asked for by a signal (SIGINT, SIGTERM, SIGHUP...): the handler
 * calls diag_request_stop, which is async-signal-safe; long work polls
 * diag_stop_requested (the evaluator's budget, afile_commit) and ends
 * with nothing written. */
void diag_request_stop(void);
bool diag_stop_requested(void);

/* 1-based line and column of byte offset in src (column counts bytes). */
void diag_line_col(const struct cs_source *src, uint32_t offset,
		   unsigned *line, unsigned *col);

#endif
