/*
 * ev_file.c: POV-Ray's file directives, #fopen, #read, #write and #fclose.
 *
 *     #fopen HANDLE "file" read | write | append
 *     #read (HANDLE, Var1, Var2, ...)
 *     #write (HANDLE, item, item, ...)
 *     #fclose HANDLE
 *
 * A file is read where #include would find it, under the same restriction
 * (ev_access.c: the scene's directory, the current one, the include path
 * and --allow-read); it is written, as POV-Ray's I/O restrictions allow,
 * only under the scene's directory or the current one, relative to the
 * current one.  #read takes comma-separated floats, vectors <a, b, ...>
 * and "strings" and declares each variable (as #declare); when nothing but
 * blanks and commas is left, the file is closed and HANDLE undefined, so
 * that #while (defined(HANDLE)) reads a whole file, as in POV-Ray.  #write
 * writes strings as they are, floats as %g and vectors as "<a,b,c> ", as
 * POV-Ray 3.7 does (checked with povray on the same directives); the binary
 * forms (uint8, sint16le, ...) are reported as unsupported.  The handle is
 * an identifier holding the file's name; files still open at the end are
 * closed.
 */
#include "cscene.h"

#include <assert.h>
#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "lang/ev.h"
#include "lang/eval.h"
#include "lang/scope.h"

/* The longest string or number #read takes */
#define READ_TOKEN_MAX 4096

bool ev_is_file_directive(enum kw k)
{
	return k == KW_DIR_FOPEN || k == KW_DIR_FCLOSE || k == KW_DIR_READ ||
	       k == KW_DIR_WRITE;
}

static struct ev_file *find_file(struct ev *E, const char *handle)
{
	for (size_t i = 0; i < E->nfiles; i++)
		if (strcmp(E->files[i].handle, handle) == 0)
			return &E->files[i];
	return NULL;
}

static void close_file(struct ev *E, struct ev_file *f)
{
	fclose(f->fp);
	cs_free(f->handle);
	*f = E->files[--E->nfiles];
}

void ev_files_close(struct ev *E)
{
	while (E->nfiles)
		close_file(E, &E->files[E->nfiles - 1]);
	cs_free(E->files);
	E->files = NULL;
	E->files_cap = 0;
}

static void declare(struct ev *E, struct cs_span at, const char *name,
		    struct value v)
{
	struct sym *s = scope_declare_slot(&E->scope, name);
	if (s->kind == SYM_MACRO)
		ev_error(E, at, E->frame, "'%s' is a macro", name);
	s->kind = SYM_VALUE;
	s->val = ev_persist(E, at, v);
	s->deprecated = NULL;
	s->warned = false;
}

static FILE *open_for_reading(struct ev *E, const struct ast *n,
			      const char *name)
{
	char *path = eval_find_file(E->opt, name);
	if (!path)
		ev_error(E, n->a->span, E->frame, "#fopen: cannot find '%s' "
			 "to read", name);
	if (!ev_may_read(E, path))
		ev_error(E, n->a->span, E->frame, "#fopen: '%s' is outside the "
			 "directories a scene may read (see --allow-read)",
			 name);
	FILE *fp = fopen(path, "r");
	int err = errno;
	cs_free(path);
	if (!fp)
		ev_error(E, n->a->span, E->frame, "#fopen: cannot read '%s': "
			 "%s", name, strerror(err));
	return fp;
}

static FILE *open_for_writing(struct ev *E, const struct ast *n,
			      const char *name, const char *mode)
{
	if (!ev_may_write(E, name))
		ev_error(E, n->a->span, E->frame, "#fopen: '%s' is outside the "
			 "scene's directory and the current one, where a scene "
			 "may write", name);
	FILE *fp = fopen(name, mode);
	if (!fp)
		ev_error(E, n->a->span, E->frame, "#fopen: cannot write '%s': "
			 "%s", name, strerror(errno));
	return fp;
}

static void run_fopen(struct ev *E, const struct ast *n)
{
	struct value v = ev_expr(E, n->a);
	if (v.type != VT_STRING)
		ev_error(E, n->a->span, E->frame, "#fopen: a file name (a "
			 "string) expected");
	const char *mode = n->b->str;
	bool reading = strcmp(mode, "read") == 0;
	if (!reading && strcmp(mode, "write") != 0 &&
	    strcmp(mode, "append") != 0)
		ev_error(E, n->b->span, E->frame, "#fopen: 'read', 'write' or "
			 "'append' expected, not '%s'", mode);
	struct ev_file *old = find_file(E, n->str);
	if (old)
		close_file(E, old);
	FILE *fp = reading ? open_for_reading(E, n, v.u.s)
			   : open_for_writing(E, n, v.u.s,
					      mode[0] == 'a' ? "a" : "w");
	CS_GROW(E->files, E->files_cap, E->nfiles + 1);
	E->files[E->nfiles++] = (struct ev_file){ cs_strdup(n->str), fp,
						  !reading };
	declare(E, n->span, n->str, value_string(v.u.s));
}

/* The handle named by the first item of #read or #write. */
static struct ev_file *handle_of(struct ev *E, const struct ast *n,
				 const char *what, bool writing)
{
	const struct ast *h = n->list && n->list->n ? n->list->v[0] : NULL;
	if (!h || h->kind != AST_IDENT)
		ev_error(E, n->span, E->frame, "%s: a file handle expected "
			 "first", what);
	struct ev_file *f = find_file(E, h->str);
	if (!f)
		ev_error(E, h->span, E->frame, "%s: '%s' is no open file",
			 what, h->str);
	if (f->writing != writing)
		ev_error(E, h->span, E->frame, "%s: '%s' was opened for %s",
			 what, h->str, f->writing ? "writing" : "reading");
	return f;
}

static void run_fclose(struct ev *E, const struct ast *n)
{
	struct ev_file *f = find_file(E, n->str);
	/* POV-Ray closes a handle that reading already closed silently */
	if (f)
		close_file(E, f);
	scope_undef(&E->scope, n->str);
}

/* ---------------------------------------------------------------- #write */

static void write_item(struct ev *E, FILE *fp, const struct item *it)
{
	if (it->kind == IT_KEYWORD)
		ev_unsupported(E, it->span, it->frame, "a binary #write item");
	const struct value *v = &it->val;
	switch (it->kind == IT_VALUE ? v->type : VT_NONE) {
	case VT_STRING:
		fputs(v->u.s, fp);
		break;
	case VT_FLOAT:
		fprintf(fp, "%g", v->u.f);
		break;
	case VT_VECTOR:
		for (int i = 0; i < v->n; i++)
			fprintf(fp, "%c%g", i ? ',' : '<', v->u.v[i]);
		fputs("> ", fp);	/* POV-Ray's blank after it */
		break;
	default:
		ev_error_item(E, it, "#write: a string, float or vector "
			      "expected");
	}
}

/* The items after the handle are run as items are, so that directives
 * among them (shapes.inc's "#write(F, N, #while ... #end") leave theirs. */
static void run_write(struct ev *E, const struct ast *n)
{
	struct ev_file *f = handle_of(E, n, "#write", true);
	struct ast_list rest = { n->list->v + 1, n->list->n - 1,
				 n->list->n - 1 };
	struct item_list *l = ev_list_new(E);
	E->collecting++;
	if (ev_run(E, &rest, l))
		ev_error(E, n->span, E->frame,
			 "#break outside #switch, #while or #for");
	E->collecting--;
	for (size_t i = 0; i < l->n; i++)
		write_item(E, f->fp, &l->v[i]);
	if (ferror(f->fp))
		ev_error(E, n->span, E->frame, "#write: writing failed");
}

/* ----------------------------------------------------------------- #read */

/* The next character that is not blank or a comma, left unread. */
static int peek_value(FILE *fp)
{
	int c;
	while ((c = getc(fp)) != EOF && (isspace(c) || c == ','))
		;
	if (c != EOF)
		ungetc(c, fp);
	return c;
}

/* A number's characters into buf; false when there is none. */
static bool read_number(FILE *fp, double *out)
{
	char buf[64];
	size_t n = 0;
	int c;
	while ((c = getc(fp)) != EOF && n + 1 < sizeof buf &&
	       (isdigit(c) || strchr("+-.eE", c)))
		buf[n++] = (char)c;
	if (c != EOF)
		ungetc(c, fp);
	buf[n] = '\0';
	char *end;
	*out = strtod(buf, &end);
	return n > 0 && *end == '\0';
}

static _Noreturn void bad_value(struct ev *E, const struct ast *at)
{
	ev_error(E, at->span, E->frame, "#read: a float, vector or string "
		 "expected in the file");
}

static struct value read_value(struct ev *E, FILE *fp, const struct ast *at)
{
	int c = peek_value(fp);
	if (c == EOF)
		ev_error(E, at->span, E->frame, "#read: the file ends before "
			 "'%s'", at->str);
	if (c == '"') {
		getc(fp);
		char *s = ARENA_ARRAY(E->perm, char, READ_TOKEN_MAX);
		size_t n = 0;
		while ((c = getc(fp)) != EOF && c != '"') {
			if (n + 1 >= READ_TOKEN_MAX)
				ev_error(E, at->span, E->frame, "#read: a "
					 "string longer than %d bytes",
					 READ_TOKEN_MAX - 1);
			s[n++] = (char)c;
		}
		if (c != '"')
			bad_value(E, at);
		s[n] = '\0';
		return value_string(s);
	}
	if (c == '<') {
		getc(fp);
		double v[5];
		int n = 0;
		for (;;) {
			if (peek_value(fp) == '>') {
				getc(fp);
				break;
			}
			if (n == 5 || !read_number(fp, &v[n++]))
				bad_value(E, at);
		}
		if (n < 2)
			bad_value(E, at);
		return value_vector(n, v);
	}
	double f;
	if (!read_number(fp, &f))
		bad_value(E, at);
	return value_float(f);
}

static void run_read(struct ev *E, const struct ast *n)
{
	struct ev_file *f = handle_of(E, n, "#read", false);
	const char *handle = n->list->v[0]->str;
	for (uint32_t i = 1; i < n->list->n; i++) {
		const struct ast *a = n->list->v[i];
		if (a->kind != AST_IDENT)
			ev_error(E, a->span, E->frame, "#read: an identifier "
				 "to read into expected");
		declare(E, a->span, a->str, read_value(E, f->fp, a));
	}
	if (peek_value(f->fp) == EOF) {
		close_file(E, f);
		scope_undef(&E->scope, handle);
	}
}

void ev_file_directive(struct ev *E, const struct ast *n)
{
	switch (n->kw) {
	case KW_DIR_FOPEN:	run_fopen(E, n); break;
	case KW_DIR_FCLOSE:	run_fclose(E, n); break;
	case KW_DIR_WRITE:	run_write(E, n); break;
	case KW_DIR_READ:	run_read(E, n); break;
	default:		assert(!"not a file directive");
	}
}
