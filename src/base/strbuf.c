/*
 * strbuf.c: vsnprintf into the free space, and again after growing when
 * the text did not fit.
 */
#include "cscene.h"

#include <stdio.h>
#include <string.h>

#include "base/alloc.h"
#include "base/strbuf.h"

void strbuf_init(struct strbuf *b)
{
	b->s = NULL;
	b->len = b->cap = 0;
}

void strbuf_fini(struct strbuf *b)
{
	cs_free(b->s);
	strbuf_init(b);
}

void strbuf_vprintf(struct strbuf *b, const char *fmt, va_list ap)
{
	va_list again;
	va_copy(again, ap);
	size_t room = b->cap - b->len;
	int n = vsnprintf(room ? b->s + b->len : NULL, room, fmt, ap);
	if (n < 0) {		/* an encoding error: nothing is added */
		va_end(again);
		return;
	}
	if ((size_t)n >= room) {
		CS_GROW(b->s, b->cap, b->len + (size_t)n + 1);
		vsnprintf(b->s + b->len, b->cap - b->len, fmt, again);
	}
	va_end(again);
	b->len += (size_t)n;
}

void strbuf_printf(struct strbuf *b, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	strbuf_vprintf(b, fmt, ap);
	va_end(ap);
}

void strbuf_add(struct strbuf *b, const char *s)
{
	strbuf_printf(b, "%s", s);
}

const char *strbuf_str(const struct strbuf *b)
{
	return b->s ? b->s : "";
}
