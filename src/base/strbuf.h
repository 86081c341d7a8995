/*
 * strbuf: a growable NUL-terminated string on the heap, for text built
 * piece by piece (a dump line's optional parts) with no fixed buffer to
 * overrun or truncate.
 */
#ifndef CSCENE_STRBUF_H
#define CSCENE_STRBUF_H

#include "cscene.h"

#include <stdarg.h>

struct strbuf {
	char *s;		/* NULL until something is added */
	size_t len, cap;
};

void strbuf_init(struct strbuf *b);
void strbuf_fini(struct strbuf *b);
/* Appends printf-formatted text. */
void strbuf_printf(struct strbuf *b, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
void strbuf_vprintf(struct strbuf *b, const char *fmt, va_list ap);
void strbuf_add(struct strbuf *b, const char *s);
/* The text so far ("" when empty); valid until the next change. */
const char *strbuf_str(const struct strbuf *b);

#endif
