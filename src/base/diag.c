/*
 * diag.c: formatting of located messages.  A span is turned into line and
 * column here, the offending line is quoted with a caret underline, and
 * the include chain of the source is listed as notes.
 */
#include "cscene.h"

#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/diag.h"

static FILE *diag_stream;
static enum diag_level worst = DIAG_NOTE;
static int error_count;
/* lock-free, so a signal handler may set it and any thread read it */
static atomic_bool stop_requested;

static const char *const level_names[] = { "note", "warning", "error",
					   "fatal" };

void diag_set_stream(FILE *f)
{
	diag_stream = f;
}

static FILE *out(void)
{
	return diag_stream ? diag_stream : stderr;
}

enum diag_level diag_worst(void)
{
	return worst;
}

int diag_error_count(void)
{
	return error_count;
}

void diag_reset(void)
{
	worst = DIAG_NOTE;
	error_count = 0;
}

static void record(enum diag_level level)
{
	if (level > worst)
		worst = level;
	if (level >= DIAG_ERROR)
		error_count++;
}

void diag_line_col(const struct cs_source *src, uint32_t offset,
		   unsigned *line, unsigned *col)
{
	unsigned l = 1, c = 1;
	if (offset > src->len)
		offset = (uint32_t)src->len;
	for (uint32_t i = 0; i < offset; i++) {
		if (src->text[i] == '\n')
			l++, c = 1;
		else
			c++;
	}
	*line = l;
	*col = c;
}

/* Longest stretch of a line that is quoted; longer lines are shown as a
 * window around the error, marked with "...". */
#define QUOTE_MAX_BYTES 120

/* One source byte as quoted: NULs and other controls but tab become '?'. */
static int quoted_byte(char c)
{
	return c == '\t' || (unsigned char)c >= ' ' ? c : '?';
}

/* Longest token quoted from a source that quotes tokens only. */
#define TOKEN_QUOTE_MAX_BYTES 40

/* "   12 | ...Glas..." and its caret: the span's first line, cut. */
static void quote_token(const struct cs_span *span)
{
	const struct cs_source *src = span->src;
	uint32_t start = span->start > src->len ? (uint32_t)src->len : span->start;
	uint32_t end = start;
	while (end < src->len && end < span->end && src->text[end] != '\n' &&
	       end - start < TOKEN_QUOTE_MAX_BYTES)
		end++;
	unsigned line, col;
	diag_line_col(src, start, &line, &col);
	fprintf(out(), "%5u | ...", line);
	for (uint32_t i = start; i < end; i++)
		fputc(quoted_byte(src->text[i]), out());
	fputs("...\n      |    ^", out());
	for (uint32_t i = start + 1; i < end; i++)
		fputc('~', out());
	fputc('\n', out());
}

/* "   12 |   texture { Glas }" and "      |             ^~~~" */
static void quote_source(const struct cs_span *span)
{
	if (span->src->quote_token_only) {
		quote_token(span);
		return;
	}
	const struct cs_source *src = span->src;
	uint32_t start = span->start > src->len ? (uint32_t)src->len : span->start;
	uint32_t bol = start, eol = start;
	while (bol > 0 && src->text[bol - 1] != '\n')
		bol--;
	while (eol < src->len && src->text[eol] != '\n')
		eol++;
	uint32_t from = bol, to = eol;
	if (to - from > QUOTE_MAX_BYTES) {
		from = start - bol > QUOTE_MAX_BYTES / 2 ? start - QUOTE_MAX_BYTES / 2 : bol;
		to = eol - from > QUOTE_MAX_BYTES ? from + QUOTE_MAX_BYTES : eol;
	}
	unsigned line, col;
	diag_line_col(src, start, &line, &col);
	fprintf(out(), "%5u | %s", line, from > bol ? "..." : "");
	for (uint32_t i = from; i < to; i++)
		fputc(quoted_byte(src->text[i]), out());
	fputs(to < eol ? "...\n" : "\n", out());
	fprintf(out(), "      | %s", from > bol ? "   " : "");
	for (uint32_t i = from; i < start; i++)
		fputc(src->text[i] == '\t' ? '\t' : ' ', out());
	fputc('^', out());
	uint32_t end = span->end < to ? span->end : to;
	for (uint32_t i = start + 1; i < end; i++)
		fputc('~', out());
	fputc('\n', out());
}

/* Length of the terminal control sequence at s (ESC [ ... final, ESC ] ...
 * BEL or ESC \, ESC and one byte, another C0 control but tab and newline,
 * DEL, a UTF-8 C1 control), or 0 for printable text.  A scene's #debug,
 * #warning or #error text, or a name it chose, must not move the cursor,
 * retitle the window or rewrite the screen. */
static size_t control_length(const unsigned char *s)
{
	if (s[0] == 0x1b && s[1] == '[') {
		size_t n = 2;
		while (s[n] >= 0x20 && s[n] <= 0x3f)
			n++;
		return s[n] >= 0x40 && s[n] <= 0x7e ? n + 1 : n;
	}
	if (s[0] == 0x1b && s[1] == ']') {
		size_t n = 2;
		while (s[n] && s[n] != 0x07 && !(s[n] == 0x1b && s[n + 1] == '\\'))
			n++;
		return s[n] == 0x07 ? n + 1 : s[n] ? n + 2 : n;
	}
	if (s[0] == 0x1b)
		return s[1] ? 2 : 1;
	if ((s[0] < 0x20 && s[0] != '\t' && s[0] != '\n') || s[0] == 0x7f)
		return 1;
	if (s[0] == 0xc2 && s[1] >= 0x80 && s[1] <= 0x9f)
		return 2;
	return 0;
}

/* text to the stream without its control sequences */
static void put_clean(const char *text)
{
	const unsigned char *s = (const unsigned char *)text;
	while (*s) {
		size_t n = control_length(s);
		if (n)
			s += n;
		else
			fputc(*s++, out());
	}
}

/* A message, formatted, then written clean. */
static void put_message(const char *fmt, va_list ap)
{
	char small[512];
	va_list again;
	va_copy(again, ap);
	int n = vsnprintf(small, sizeof small, fmt, ap);
	if (n >= 0 && (size_t)n < sizeof small) {
		put_clean(small);
	} else if (n >= 0) {
		char *big = malloc((size_t)n + 1);
		if (big) {
			vsnprintf(big, (size_t)n + 1, fmt, again);
			put_clean(big);
			free(big);
		}
	}
	va_end(again);
}

/* Whether the include of at was noted already, nearer the error: a file
 * that includes itself (POV-Ray allows it, with a guard) would otherwise
 * give one note for each of up to 200 levels. */
static bool noted_before(const struct cs_source *first,
			 const struct cs_source *at)
{
	for (const struct cs_source *s = first; s != at; s = s->parent)
		if (s->parent_offset == at->parent_offset &&
		    strcmp(s->parent->path, at->parent->path) == 0)
			return true;
	return false;
}

/* One note for each include that led to src, a repeated one only once;
 * the scene's own include, the outermost, is always noted. */
static void print_include_chain(const struct cs_source *src)
{
	size_t skipped = 0;
	for (const struct cs_source *s = src; s && s->parent; s = s->parent) {
		if (s->parent->parent && noted_before(src, s)) {
			skipped++;
			continue;
		}
		if (skipped)
			fprintf(out(), "cscene: note: and %zu more includes of "
				"the files above\n", skipped);
		skipped = 0;
		unsigned line, col;
		diag_line_col(s->parent, s->parent_offset, &line, &col);
		fprintf(out(), "cscene: %s:%u:%u: note: included from here\n",
			s->parent->path, line, col);
	}
}

void diag_vat(enum diag_level level, struct cs_span span, const char *fmt,
	      va_list ap)
{
	record(level);
	if (!span.src) {
		fprintf(out(), "cscene: %s: ", level_names[level]);
		put_message(fmt, ap);
		fputc('\n', out());
		return;
	}
	unsigned line, col;
	diag_line_col(span.src, span.start, &line, &col);
	fprintf(out(), "cscene: %s:%u:%u: %s: ", span.src->path, line, col,
		level_names[level]);
	put_message(fmt, ap);
	fputc('\n', out());
	quote_source(&span);
	if (level != DIAG_NOTE)
		print_include_chain(span.src);
}

void diag_at(enum diag_level level, struct cs_span span, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vat(level, span, fmt, ap);
	va_end(ap);
}

void diag_plain(enum diag_level level, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vat(level, (struct cs_span){ 0 }, fmt, ap);
	va_end(ap);
}

void diag_text(const char *text)
{
	put_clean(text);
	fflush(out());
}

void diag_request_stop(void)
{
	atomic_store(&stop_requested, true);
}

bool diag_stop_requested(void)
{
	return atomic_load(&stop_requested);
}
