/*
 * parse.c: the front end's driver.  It reads sources, runs the flex
 * scanner and the bison parser over one source, and holds the scanner's
 * helpers: word and directive classification, string decoding, the stack
 * of open brackets and block directives (which turns a syntax error at
 * EOF into "'}' expected (to close '{' at line 3)", as Lua does), and the
 * reporting of syntax errors through diag.
 */
#include "cscene.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/alloc.h"
#include "base/diag.h"
#include "lang/ast.h"
#include "lang/builtin.h"
#include "lang/keywords.h"
#include "lang/parse.h"
#include "lang/parser_state.h"
#include "scene.tab.h"
#include "scene.lex.h"


/* ============================================================= sources */

static struct cs_source *make_source(struct arena *arena, const char *name,
				     const char *text, size_t len)
{
	struct cs_source *src = ARENA_NEW(arena, struct cs_source);
	src->path = arena_strdup(arena, name);
	char *copy = arena_alloc(arena, len + 1);
	memcpy(copy, text, len);
	src->text = copy;
	src->len = len;
	return src;
}

/* Reads all of f into a cs_malloc'd buffer; false (errno set) on error. */
static bool read_all(FILE *f, char **text, size_t *len)
{
	size_t cap = 0, n = 0;
	char *buf = NULL;
	for (;;) {
		CS_GROW(buf, cap, n + 65536);
		size_t got = fread(buf + n, 1, cap - n, f);
		n += got;
		if (got == 0)
			break;
		if (n > SOURCE_MAX_BYTES) {
			cs_free(buf);
			errno = EFBIG;
			return false;
		}
	}
	if (ferror(f)) {
		int e = errno ? errno : EIO;
		cs_free(buf);
		errno = e;
		return false;
	}
	*text = buf;
	*len = n;
	return true;
}

/* #include "/dev/zero" would read 2 GiB before failing, and a terminal or
 * a pipe would wait for input: a source is a regular file, as the main
 * scene is (main.c), opened without waiting (O_NONBLOCK: a FIFO without
 * a writer), and one too large to read is refused before it is read.
 * Returns the stream, or NULL with errno saying why not. */
static FILE *open_source(const char *path)
{
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
	if (fd < 0)
		return NULL;
	struct stat st;
	int e = fstat(fd, &st) != 0 ? errno
	      : S_ISDIR(st.st_mode) ? EISDIR
	      : !S_ISREG(st.st_mode) ? ENODEV
	      : (uint64_t)st.st_size > SOURCE_MAX_BYTES ? EFBIG : 0;
	int flags = e ? -1 : fcntl(fd, F_GETFL);
	if (!e && (flags < 0 || fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0))
		e = errno;
	FILE *f = e ? NULL : fdopen(fd, "rb");
	if (!f) {
		e = e ? e : errno;
		close(fd);
		errno = e;
	}
	return f;
}

const struct cs_source *source_from_file(struct arena *arena, const char *path,
					 const struct cs_source *parent,
					 uint32_t offset)
{
	FILE *f = open_source(path);
	if (!f)
		return NULL;
	errno = 0;
	char *text;
	size_t len;
	bool ok = read_all(f, &text, &len);
	int e = errno;
	fclose(f);
	if (!ok) {
		errno = e;
		return NULL;
	}
	/* a UTF-8 byte-order mark, as editors on Windows write, is no text:
	 * dropped, so that columns count from the first visible byte */
	size_t bom = len >= 3 && memcmp(text, "\xef\xbb\xbf", 3) == 0 ? 3 : 0;
	struct cs_source *src = make_source(arena, path, text + bom, len - bom);
	cs_free(text);
	src->parent = parent;
	src->parent_offset = offset;
	return src;
}

const struct cs_source *source_from_string(struct arena *arena,
					   const char *name, const char *text)
{
	return make_source(arena, name, text, strlen(text));
}

/* ============================================================== errors */

void parse_error(struct cs_parser *P, struct cs_span span, const char *fmt,
		 ...)
{
	if (P->nerr >= PARSE_MAX_ERRORS)
		return;
	if (P->quiet) {
		P->nerr++;
		return;
	}
	va_list ap;
	va_start(ap, fmt);
	diag_vat(DIAG_ERROR, span, fmt, ap);
	va_end(ap);
	P->nerr++;
	P->last_error = span.start;
}

/* Token names after which the text itself is quoted: "unexpected
 * identifier 'Glas'" says more than "unexpected identifier". */
static const char *const worded_tokens[] = {
	"identifier", "keyword", "number", "colour keyword",
	"colour component", "colour operator",
};

static bool is_worded(const char *name)
{
	for (size_t i = 0; i < sizeof worded_tokens / sizeof *worded_tokens; i++)
		if (strcmp(name, worded_tokens[i]) == 0)
			return true;
	return false;
}

/* One error per line: what bison finds right after an error on the same
 * line is almost always a consequence of it. */
static bool follows_error_on_line(const struct cs_parser *P,
				  struct cs_span at)
{
	if (P->nerr == 0 || at.start < P->last_error)
		return false;
	return !memchr(P->src->text + P->last_error, '\n',
		       at.start - P->last_error);
}

/* The lookahead is the end of the file (lex_eof's place for it). */
static bool is_at_eof(const struct cs_parser *P, struct cs_span at)
{
	return at.start == at.end && at.start + 1 >= P->src->len;
}

/* Operators that POV-Ray reads only inside parentheses (a '<' opens a
 * vector instead), so that an unexpected one is most likely a comparison
 * written without them: M(A = 2), <1, 2 > 1, 3>. */
static bool needs_parentheses(const char *token)
{
	static const char *const ops[] = { "'='", "'>'", "'&'", "'|'", "'?'",
					   "'<='", "'>='", "'!='" };
	for (size_t i = 0; i < sizeof ops / sizeof *ops; i++)
		if (strcmp(token, ops[i]) == 0)
			return true;
	return false;
}

/* "syntax error, unexpected X 'text', expecting A or B" into buf. */
static void phrase_syntax_error(const struct cs_parser *P, struct cs_span at,
				const char *unexpected,
				const char *const *expected, int n,
				char *buf, size_t size)
{
	size_t len = (size_t)snprintf(buf, size, "syntax error");
	if (!unexpected)
		return;
	len += (size_t)snprintf(buf + len, size - len, ", unexpected %s",
				unexpected);
	if (is_worded(unexpected))
		len += (size_t)snprintf(buf + len, size - len, " '%.*s'",
					(int)(at.end - at.start > 40 ? 40
					      : at.end - at.start),
					P->src->text + at.start);
	const char *unique[PARSE_MAX_EXPECTED];
	int nunique = 0;
	for (int i = 0; i < n; i++) {
		int j = 0;
		while (j < nunique && strcmp(unique[j], expected[i]) != 0)
			j++;
		if (j == nunique)
			unique[nunique++] = expected[i];
	}
	for (int i = 0; nunique <= 4 && i < nunique && len < size; i++)
		len += (size_t)snprintf(buf + len, size - len, "%s%s",
					i ? " or " : ", expecting ", unique[i]);
	/* only where nothing precise was expected: "#declare = 5" is no
	 * comparison */
	if ((nunique == 0 || nunique > 4) && needs_parentheses(unexpected) &&
	    len < size)
		snprintf(buf + len, size - len, " (comparisons and logical "
			 "operators need parentheses here, as in POV-Ray)");
}

void parse_syntax_error(struct cs_parser *P, struct cs_span at,
			const char *unexpected, const char *const *expected,
			int n)
{
	if (PARSE_STOPPED(P) || (P->lex.eof_error && is_at_eof(P, at)) ||
	    follows_error_on_line(P, at))
		return;
	const struct lex_opener *o = &P->lex.unclosed;
	if (o->open) {
		unsigned line, col;
		diag_line_col(P->src, o->offset, &line, &col);
		parse_error(P, at, "'%s' expected (to close '%s' at line %u)",
			    o->close, o->open, line);
		P->stopped = true;
		return;
	}
	char msg[512];
	phrase_syntax_error(P, at, unexpected, expected, n, msg, sizeof msg);
	parse_error(P, at, "%s", msg);
}

/* bison's own complaints: only "memory exhausted", when the parser's stack
 * outgrows YYMAXDEPTH. */
void yyerror(YYLTYPE *loc, void *scanner, struct cs_parser *P,
	     const char *msg)
{
	(void)scanner;
	if (strcmp(msg, "memory exhausted") == 0)
		msg = "too deeply nested";
	parse_error(P, *loc, "%s", msg);
}

/* The keyword nearest to word, or NULL if none is close enough to be a
 * likely slip (kw_slip_distance). */
static const char *suggest_keyword(const char *word)
{
	size_t best = SIZE_MAX;
	const char *near = NULL;
	for (int k = 0; k < KW__COUNT; k++) {
		if (kw_name((enum kw)k)[0] == '#')
			continue;
		size_t d = kw_slip_distance(word, kw_name((enum kw)k));
		if (d < best) {
			best = d;
			near = kw_name((enum kw)k);
		}
	}
	return near;
}

void parse_unknown_keyword(struct cs_parser *P, struct cs_span at,
			   const char *name)
{
	if (follows_error_on_line(P, at))
		return;
	const char *near = suggest_keyword(name);
	if (near)
		parse_error(P, at, "unknown keyword '%s' (did you mean '%s'?)",
			    name, near);
	else
		parse_error(P, at, "unknown keyword '%s'", name);
}

/* ================================================ the stack of openers */

static void push_opener(struct cs_lexstate *L, const char *open,
			const char *close, uint32_t offset)
{
	CS_GROW(L->open, L->capopen, L->nopen + 1);
	L->open[L->nopen++] = (struct lex_opener){ open, close, offset };
}

static const struct lex_opener *top_opener(const struct cs_lexstate *L)
{
	return L->nopen ? &L->open[L->nopen - 1] : NULL;
}

/* A closer ("}", ")", "]" or "#end") arrives.  If the innermost opener is
 * not its partner, that opener is what the error message must name; the
 * stack then unwinds to the nearest partner, if there is one. */
static void close_opener(struct cs_lexstate *L, const char *close)
{
	const struct lex_opener *top = top_opener(L);
	if (top && strcmp(top->close, close) == 0) {
		L->nopen--;
		return;
	}
	if (top) {
		L->unclosed = *top;
		L->crossed = true;
	}
	for (size_t i = L->nopen; i-- > 0;) {
		if (strcmp(L->open[i].close, close) == 0) {
			L->nopen = i;
			return;
		}
	}
}

/* A clause directive (#else, #case ...) fits only directly inside one of
 * the openers named in allowed (NULL-terminated). */
static void check_clause(struct cs_lexstate *L, const char *const *allowed)
{
	const struct lex_opener *top = top_opener(L);
	if (!top)
		return;
	for (; *allowed; allowed++)
		if (strcmp(top->open, *allowed) == 0)
			return;
	L->unclosed = *top;
	L->crossed = true;
}

int lex_open(struct cs_parser *P, int c, struct cs_span span)
{
	push_opener(&P->lex, c == '{' ? "{" : "(", c == '{' ? "}" : ")",
		    span.start);
	return c;
}

int lex_close(struct cs_parser *P, int c)
{
	close_opener(&P->lex, c == '}' ? "}" : c == ')' ? ")" : "]");
	return c;
}

/* '[' right after a name character or ']' (A[i], A[i][j], array[3]) is
 * an index; any other '[' opens a map entry such as [0 color Red]. */
int lex_bracket(struct cs_parser *P, struct cs_span span)
{
	push_opener(&P->lex, "[", "]", span.start);
	if (span.start == 0)
		return '[';
	unsigned char prev = (unsigned char)P->src->text[span.start - 1];
	return isalnum(prev) || prev == '_' || prev == ']' ? TOK_INDEX : '[';
}

/* The end of the source: located at the end of its last line. */
int lex_eof(struct cs_parser *P, struct cs_span *loc)
{
	uint32_t at = (uint32_t)P->src->len;
	if (at > 0 && P->src->text[at - 1] == '\n')
		at--;
	*loc = (struct cs_span){ P->src, at, at };
	const struct lex_opener *top = top_opener(&P->lex);
	P->lex.unclosed = top ? *top : (struct lex_opener){ 0 };
	return TOK_YYEOF;
}

/* ====================================================== words and text */

/* The word just scanned is followed by '(' (blanks between). */
static bool is_call(const struct cs_parser *P)
{
	const char *t = P->src->text;
	size_t i = P->lex.offset;
	while (i < P->src->len && strchr(" \t\r\n\f\v", t[i]) && t[i])
		i++;
	return i < P->src->len && t[i] == '(';
}

int lex_word(struct cs_parser *P, union YYSTYPE *val, const char *text,
	     size_t len)
{
	/* POV-Ray 3.1's "default { ... }", which 3.7 still reads, is #default */
	if (len == 7 && memcmp(text, "default", 7) == 0)
		return TOK_DEFAULT;
	enum kw_class cls;
	int k = kw_lookup(text, len, &cls);
	if (k < 0) {
		val->TOK_IDENT = arena_strndup(P->arena, text, len);
		return is_call(P) && builtin_is_function(val->TOK_IDENT)
			? TOK_BUILTIN : TOK_IDENT;
	}
	switch (cls) {
	case KWC_COLOR:
		val->TOK_COLOR = (enum kw)k;
		return TOK_COLOR;
	case KWC_COMPONENT:
		val->TOK_COMPONENT = (enum kw)k;
		return TOK_COMPONENT;
	case KWC_COLOUR_OP:
		val->TOK_COLOUR_OP = (enum kw)k;
		return TOK_COLOUR_OP;
	case KWC_ARRAY:
		return TOK_ARRAY;
	default:
		/* function (x, y) { ... } has a parameter list */
		if (k == KW_FUNCTION)
			return TOK_FUNCTION;
		if (k == KW_DEPRECATED)
			return TOK_DEPRECATED;
		val->TOK_KEYWORD = (enum kw)k;
		return TOK_KEYWORD;
	}
}

/* What a directive does to the opener stack. */
enum dir_role { DIR_PLAIN, DIR_OPENS, DIR_END, DIR_ELSE, DIR_ELSEIF, DIR_CASE };

static const struct directive {
	const char *name;
	int token;
	enum dir_role role;
} directives[] = {
	{ "#declare", TOK_DECLARE, DIR_PLAIN },
	{ "#local", TOK_LOCAL, DIR_PLAIN },
	{ "#undef", TOK_UNDEF, DIR_PLAIN },
	{ "#if", TOK_IF, DIR_OPENS },
	{ "#ifdef", TOK_IFDEF, DIR_OPENS },
	{ "#ifndef", TOK_IFNDEF, DIR_OPENS },
	{ "#elseif", TOK_ELSEIF, DIR_ELSEIF },
	{ "#else", TOK_ELSE, DIR_ELSE },
	{ "#end", TOK_END, DIR_END },
	{ "#switch", TOK_SWITCH, DIR_OPENS },
	{ "#case", TOK_CASE, DIR_CASE },
	{ "#range", TOK_RANGE, DIR_CASE },
	{ "#break", TOK_BREAK, DIR_PLAIN },
	{ "#while", TOK_WHILE, DIR_OPENS },
	{ "#for", TOK_FOR, DIR_OPENS },
	{ "#macro", TOK_MACRO, DIR_OPENS },
	{ "#include", TOK_INCLUDE, DIR_PLAIN },
	{ "#version", TOK_VERSION, DIR_PLAIN },
	{ "#default", TOK_DEFAULT, DIR_PLAIN },
	{ "#debug", TOK_DEBUG, DIR_PLAIN },
	{ "#warning", TOK_WARNING, DIR_PLAIN },
	{ "#error", TOK_ERROR, DIR_PLAIN },
	{ "#fopen", TOK_FOPEN, DIR_PLAIN },
	{ "#fclose", TOK_FCLOSE, DIR_PLAIN },
	{ "#read", TOK_READ, DIR_PLAIN },
	{ "#write", TOK_WRITE, DIR_PLAIN },
};

/* Where #elseif, #else and #case/#range may appear. */
static const char *const if_openers[] = { "#if", "#ifdef", "#ifndef", NULL };
static const char *const else_openers[] = { "#if", "#ifdef", "#ifndef",
					    "#switch", NULL };
static const char *const switch_openers[] = { "#switch", NULL };

/* POV-Ray 3.7's streams that it sends to #debug's, with a warning. */
static const char *const debug_streams[] = { "render", "statistics" };

static const struct directive *find_directive(const char *word, size_t len)
{
	for (size_t i = 0; i < sizeof directives / sizeof *directives; i++) {
		const char *name = directives[i].name + 1;
		if (strlen(name) == len && memcmp(name, word, len) == 0)
			return &directives[i];
	}
	return NULL;
}

static bool is_debug_stream(const char *word, size_t len)
{
	for (size_t i = 0; i < sizeof debug_streams / sizeof *debug_streams; i++)
		if (strlen(debug_streams[i]) == len &&
		    memcmp(debug_streams[i], word, len) == 0)
			return true;
	return false;
}

/* ------------------------------------- macro bodies that work on tokens */

static bool is_word_char(char c)
{
	return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
	       (c >= '0' && c <= '9');
}

size_t parse_skip_text(const char *t, size_t len, size_t i)
{
	if (t[i] == '"') {
		for (i++; i < len && t[i] != '"'; i++)
			if (t[i] == '\\' && i + 1 < len)
				i++;
		return i + 1;
	}
	if (t[i] == '/' && i + 1 < len && t[i + 1] == '/') {
		while (i < len && t[i] != '\n')
			i++;
		return i;
	}
	if (t[i] == '/' && i + 1 < len && t[i + 1] == '*') {
		int depth = 0;
		while (i + 1 < len) {
			if (t[i] == '/' && t[i + 1] == '*') {
				depth++;
				i += 2;
			} else if (t[i] == '*' && t[i + 1] == '/') {
				i += 2;
				if (--depth == 0)
					return i;
			} else {
				i++;
			}
		}
		return len;
	}
	return i;
}

const char *parse_directive_word(const char *t, size_t len, size_t i,
				  size_t *wlen)
{
	for (i++; i < len && (t[i] == ' ' || t[i] == '\t'); i++)
		;
	size_t n = 0;
	while (i + n < len && is_word_char(t[i + n]))
		n++;
	*wlen = n;
	return n ? t + i : NULL;
}

static bool word_is(const char *w, size_t n, const char *name)
{
	return strlen(name) == n && memcmp(w, name, n) == 0;
}

/* After "#macro" at from: the body of the macro, from past the ')' of its
 * parameters to the '#' of its #end, found token by token as POV-Ray
 * reads it.  False when there is none. */
static bool find_macro_body(const char *t, size_t len, size_t from,
			    uint32_t *start, uint32_t *end)
{
	size_t i = from;
	while (i < len && t[i] != ')' && t[i] != '{' && t[i] != '#') {
		size_t next = parse_skip_text(t, len, i);
		i = next != i ? next : i + 1;
	}
	if (i >= len || t[i] != ')')
		return false;
	*start = (uint32_t)(i + 1);
	int depth = 1;
	for (i++; i < len;) {
		size_t next = parse_skip_text(t, len, i);
		if (next != i) {
			i = next;
			continue;
		}
		size_t n;
		const char *w = t[i] == '#' ? parse_directive_word(t, len, i, &n)
					    : NULL;
		if (w && (word_is(w, n, "if") || word_is(w, n, "ifdef") ||
			  word_is(w, n, "ifndef") || word_is(w, n, "while") ||
			  word_is(w, n, "for") || word_is(w, n, "switch") ||
			  word_is(w, n, "macro")))
			depth++;
		else if (w && word_is(w, n, "end") && --depth == 0) {
			*end = (uint32_t)i;
			return true;
		}
		i++;
	}
	return false;
}

static int parse_range(struct cs_parser *Q, uint32_t start, uint32_t end)
{
	Q->lex.src = Q->src;
	Q->lex.offset = start;
	yyscan_t scanner;
	yylex_init_extra(&Q->lex, &scanner);
	YY_BUFFER_STATE buf = yy_scan_bytes(Q->src->text + start,
					    (int)(end - start), scanner);
	int rc = yyparse(scanner, Q);
	yy_delete_buffer(buf, scanner);
	yylex_destroy(scanner);
	cs_free(Q->lex.open);
	return rc != 0 && Q->nerr == 0 ? 1 : Q->nerr;
}

int parse_report_range(struct arena *arena, const struct cs_source *src,
		       uint32_t start, uint32_t end)
{
	struct cs_parser Q = { .arena = arena, .src = src };
	return parse_range(&Q, start, end);
}

struct ast_list *parse_items_range(struct arena *arena,
				   const struct cs_source *src, uint32_t start,
				   uint32_t end, int *nerr)
{
	struct cs_parser Q = { .arena = arena, .src = src, .quiet = true };
	*nerr = parse_range(&Q, start, end);
	return Q.items ? Q.items : ast_list_new(&Q);
}

static bool inside_macro(const struct cs_lexstate *L)
{
	for (size_t i = 0; i < L->nopen; i++)
		if (strcmp(L->open[i].open, "#macro") == 0)
			return true;
	return false;
}

/* POV-Ray reads a macro's body only when it is called, token by token, so
 * a body may split a block or an argument list across #if branches
 * (shapes.inc's HFCreate_).  Such a body, which a quiet trial parse does
 * not read as items because a bracket and a directive cross (a closer or
 * #else meets the wrong opener), is skipped here and is an error only
 * when called; any other syntax error, such as a brace left open at the
 * macro's #end, is reported where it is.  The outermost macro is
 * tried alone: a nested one was read with it. */
static void try_macro_body(struct cs_parser *P, struct cs_span at)
{
	struct cs_lexstate *L = &P->lex;
	uint32_t start, end;
	if (P->quiet || inside_macro(L) ||
	    !find_macro_body(P->src->text, P->src->len, at.end, &start, &end))
		return;
	struct cs_parser Q = { .arena = P->arena, .src = P->src,
			       .quiet = true };
	if (parse_range(&Q, start, end) == 0 || !Q.lex.crossed)
		return;
	L->skip_from = start;
	L->skip_to = end;
}

/* '#', optional blanks, a word.  An unknown directive is reported here and
 * handed to the parser as an error token, which it recovers from quietly. */
int lex_directive(struct cs_parser *P, struct cs_span span, const char *text,
		  size_t len)
{
	size_t skip = 1;
	while (text[skip] == ' ' || text[skip] == '\t')
		skip++;
	const char *word = text + skip;
	size_t wlen = len - skip;
	const struct directive *d = find_directive(word, wlen);
	if (!d && is_debug_stream(word, wlen)) {
		if (!P->quiet)
			diag_at(DIAG_WARNING, span, "'#%.*s' writes to #debug's "
				"stream, as in POV-Ray 3.7", (int)wlen, word);
		return TOK_DEBUG;
	}
	if (!d) {
		parse_error(P, span, "unknown directive '#%.*s'", (int)wlen,
			    word);
		return TOK_YYerror;
	}
	struct cs_lexstate *L = &P->lex;
	switch (d->role) {
	case DIR_OPENS:
		if (d->token == TOK_MACRO)
			try_macro_body(P, span);
		push_opener(L, d->name, "#end", span.start);
		break;
	case DIR_END:
		close_opener(L, "#end");
		break;
	case DIR_ELSE:
		check_clause(L, else_openers);
		break;
	case DIR_ELSEIF:
		check_clause(L, if_openers);
		break;
	case DIR_CASE:
		check_clause(L, switch_openers);
		break;
	case DIR_PLAIN:
		break;
	}
	return d->token;
}

double lex_number(struct cs_parser *P, struct cs_span span, const char *text)
{
	double v = strtod(text, NULL);
	if (isinf(v)) {
		/* quoted as syntax errors quote words: a number of a million
		 * digits made a message of a megabyte */
		size_t len = span.end - span.start;
		parse_error(P, span, "number '%.*s%s' is too large",
			    len > 40 ? 40 : (int)len, text, len > 40 ? "..." : "");
		return 0;
	}
	return v;
}

static int hex_value(int c)
{
	if (c >= '0' && c <= '9')
		return c - '0';
	if (c >= 'a' && c <= 'f')
		return c - 'a' + 10;
	if (c >= 'A' && c <= 'F')
		return c - 'A' + 10;
	return -1;
}

/* The code point of the 4 hex digits at p, or -1. */
static long hex4(const char *p, const char *end)
{
	long u = 0;
	for (int i = 0; i < 4; i++) {
		int h = p + i < end ? hex_value((unsigned char)p[i]) : -1;
		if (h < 0)
			return -1;
		u = u * 16 + h;
	}
	return u;
}

/* Writes code point u (below 0x10000) as UTF-8; returns the bytes used. */
static int put_utf8(char *out, long u)
{
	if (u < 0x80) {
		out[0] = (char)u;
		return 1;
	}
	if (u < 0x800) {
		out[0] = (char)(0xc0 | (u >> 6));
		out[1] = (char)(0x80 | (u & 0x3f));
		return 2;
	}
	out[0] = (char)(0xe0 | (u >> 12));
	out[1] = (char)(0x80 | ((u >> 6) & 0x3f));
	out[2] = (char)(0x80 | (u & 0x3f));
	return 3;
}

static char simple_escape(char c)
{
	static const char from[] = "\\\"'ntrabfv";
	static const char to[] = "\\\"'\n\t\r\a\b\f\v";
	const char *p = c ? strchr(from, c) : NULL;
	return p ? to[p - from] : 0;
}

/* Decodes POV-Ray's escapes (\\ \" \' \n \t \r \a \b \f \v \uXXXX) of the
 * quoted literal text[0..len).  A bad escape or a NUL byte is reported at
 * its place and left out.  Returns the text in the arena. */
const char *lex_string(struct cs_parser *P, struct cs_span span,
		       const char *text, size_t len)
{
	char *out = arena_alloc(P->arena, len), *o = out;
	const char *end = text + len - 1;
	for (const char *p = text + 1; p < end; p++) {
		uint32_t at = span.start + (uint32_t)(p - text);
		struct cs_span here = { span.src, at, at + 1 };
		if (*p == '\0') {
			parse_error(P, here, "NUL byte in string");
		} else if (*p != '\\') {
			*o++ = *p;
		} else if (simple_escape(p[1])) {
			*o++ = simple_escape(*++p);
		} else if (p[1] == 'u' && hex4(p + 2, end) > 0) {
			o += put_utf8(o, hex4(p + 2, end));
			p += 5;
		} else {
			here.end = at + 2;
			parse_error(P, here, "illegal escape sequence '\\%c' in "
				    "string", isprint((unsigned char)p[1]) ? p[1]
				    : '?');
			p++;
		}
	}
	*o = '\0';
	return out;
}

void lex_bad_char(struct cs_parser *P, struct cs_span span, const char *text,
		  size_t len)
{
	unsigned char c = (unsigned char)text[0];
	if (len > 1)
		parse_error(P, span, "invalid character '%.*s'", (int)len, text);
	else if (c == '#' && !P->quiet)
		/* POV-Ray 3.7 skips it (image_size.pov's "look_at <0,2,0>#") */
		diag_at(DIAG_WARNING, span, "'#' without a directive name is "
			"ignored");
	else if (c == '#')
		return;
	else if (isprint(c))
		parse_error(P, span, "invalid character '%c'", c);
	else
		parse_error(P, span, "invalid byte 0x%02x", c);
}

void lex_unterminated(struct cs_parser *P, uint32_t start, const char *what)
{
	struct cs_span span = { P->src, start,
				start + (what[0] == 'c' ? 2 : 1) };
	parse_error(P, span, "unterminated %s", what);
	P->lex.eof_error = true;
}

/* ============================================================= parsing */

struct ast_list *parse_source(struct arena *arena,
			      const struct cs_source *src, int *nerr)
{
	struct cs_parser P = { .arena = arena, .src = src };
	P.lex.src = src;
	if (src->len > SOURCE_MAX_BYTES) {
		parse_error(&P, (struct cs_span){ src, 0, 0 },
			    "file is too large");
		*nerr = P.nerr;
		return ast_list_new(&P);
	}
	yyscan_t scanner;
	yylex_init_extra(&P.lex, &scanner);
	YY_BUFFER_STATE buf = yy_scan_bytes(src->text, (int)src->len, scanner);
	int rc = yyparse(scanner, &P);
	yy_delete_buffer(buf, scanner);
	yylex_destroy(scanner);
	cs_free(P.lex.open);
	if (rc != 0 && P.nerr == 0)
		parse_error(&P, (struct cs_span){ src, 0, 0 }, "syntax error");
	*nerr = P.nerr;
	return P.items ? P.items : ast_list_new(&P);
}
