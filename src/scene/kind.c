/*
 * kind.c: what the writers of kind.h share.  The rows themselves are in
 * geom/kinds.c.
 */
#include "cscene.h"

#include <assert.h>
#include <stdarg.h>
#include <stdio.h>

#include "scene/kind.h"

void sc_write(struct sc_writer *w, const char *fmt, ...)
{
	char buf[256];
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	assert(n >= 0 && (size_t)n < sizeof buf);
	(void)n;
	w->text(w, buf);
}
