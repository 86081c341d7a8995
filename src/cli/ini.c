/*
 * ini.c: POV-Ray's .ini files.  A line is a Key=Value option, switches
 * (+W640 -D, several to a line), a [Section] label, or the name of
 * another .ini file to read there (".ini" assumed, as POV-Ray does);
 * ';' and '//' start comments.  The lines before the first label are
 * always read; FILE.ini[Section] adds that section's lines (labels match
 * without regard to case).  A mistake is reported at FILE:LINE:COL with
 * the line and a caret, as the scene's are.
 */
#include "cscene.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "base/alloc.h"
#include "base/diag.h"
#include "cli/pov_options.h"

#define INI_MAX_BYTES (1u << 20)
#define INI_MAX_DEPTH 10

/* The file's text, NUL-terminated, in a malloc'd cs_source whose text
 * follows it; NULL with errno set. */
static struct cs_source *read_source(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	char *buf = cs_malloc(INI_MAX_BYTES + 1);
	size_t n = fread(buf, 1, INI_MAX_BYTES + 1, f);
	bool bad = ferror(f) || n > INI_MAX_BYTES;
	fclose(f);
	if (bad) {
		cs_free(buf);
		errno = EFBIG;
		return NULL;
	}
	buf[n] = '\0';
	struct cs_source *src = cs_malloc(sizeof *src);
	*src = (struct cs_source){ .path = cs_strdup(path), .text = buf, .len = n };
	return src;
}

static void free_source(struct cs_source *src)
{
	cs_free((void *)src->path);
	cs_free((void *)src->text);
	cs_free(src);
}

static bool exists(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (f)
		fclose(f);
	return f != NULL;
}

/* name as given, then beside the .ini file that named it, then in the
 * Library_Path (-I) directories; with ".ini" added when it has no
 * extension.  Returns a malloc'd path or NULL. */
static char *find_ini(const struct cli_options *o, const char *name,
		      const char *beside)
{
	const char *base = strrchr(name, '/');
	bool bare = !strchr(base ? base : name, '.');
	size_t ndirs = o->ninclude_dirs + 2;
	for (size_t d = 0; d < ndirs; d++) {
		const char *dir = d == 0 ? NULL : d == 1 ? beside
				: o->include_dirs[d - 2];
		if (d > 0 && (!dir || name[0] == '/'))
			continue;
		for (int ext = 0; ext < (bare ? 2 : 1); ext++) {
			size_t n = (dir ? strlen(dir) : 0) + strlen(name) + 8;
			char *path = cs_malloc(n);
			snprintf(path, n, "%s%s%s%s", dir ? dir : "", dir ? "/" : "",
				 name, ext ? ".ini" : "");
			if (exists(path))
				return path;
			cs_free(path);
		}
	}
	return NULL;
}

static struct cs_span span_of(const struct cs_source *src, const char *from,
			      const char *to)
{
	return (struct cs_span){ src, (uint32_t)(from - src->text),
				 (uint32_t)(to - src->text) };
}

/* Where the comment of the line [p, end) starts, or end. */
static const char *comment_start(const char *p, const char *end)
{
	bool quoted = false;
	for (; p < end; p++) {
		if (*p == '"')
			quoted = !quoted;
		else if (!quoted && (*p == ';' || (*p == '/' && p + 1 < end && p[1] == '/')))
			return p;
	}
	return end;
}

static const char *skip_space(const char *p, const char *end)
{
	while (p < end && isspace((unsigned char)*p))
		p++;
	return p;
}

static const char *trim_end(const char *start, const char *end)
{
	while (end > start && isspace((unsigned char)end[-1]))
		end--;
	return end;
}

static char *copy(const char *from, const char *to)
{
	char *s = cs_malloc((size_t)(to - from) + 1);
	memcpy(s, from, (size_t)(to - from));
	s[to - from] = '\0';
	return s;
}

/* The directory of path, malloc'd, or NULL for the current one. */
static char *dir_of(const char *path)
{
	const char *slash = strrchr(path, '/');
	return slash ? copy(path, slash == path ? slash + 1 : slash) : NULL;
}

static bool read_line(struct cli_options *o, const struct cs_source *src,
		      const char *p, const char *end, int depth);

static bool read_key_value(struct cli_options *o, const struct cs_source *src,
			   const char *p, const char *eq, const char *end)
{
	const char *kend = trim_end(p, eq);
	char *key = copy(p, kend);
	const char *v = skip_space(eq + 1, end);
	const char *vend = end;
	/* a bad value is shown at the value, an unknown key at the key */
	o->where = pov_is_key(key) && v < end ? span_of(src, v, end)
					      : span_of(src, p, kend);
	if (vend - v >= 2 && *v == '"' && vend[-1] == '"')
		v++, vend--;	/* Library_Path="/usr/share/povray-3.7" */
	char *value = copy(v, vend);
	bool ok = pov_apply_key(o, key, value);
	cs_free(key);
	cs_free(value);
	return ok;
}

static bool read_switches(struct cli_options *o, const struct cs_source *src,
			  const char *p, const char *end)
{
	while (p < end) {
		const char *q = p;
		while (q < end && !isspace((unsigned char)*q))
			q++;
		o->where = span_of(src, p, q);
		char *sw = copy(p, q);
		bool ok;
		if ((*sw == '+' || *sw == '-') && sw[1]) {
			ok = pov_apply_switch(o, sw);
		} else {
			cli_error(o, "'%s' is not a switch (+X or -X) of POV-Ray", sw);
			ok = false;
		}
		cs_free(sw);
		if (!ok)
			return false;
		p = skip_space(q, end);
	}
	return true;
}

/* One line's text without its comment, trimmed, not empty. */
static bool read_line(struct cli_options *o, const struct cs_source *src,
		      const char *p, const char *end, int depth)
{
	const char *eq = memchr(p, '=', (size_t)(end - p));
	if (*p == '+' || *p == '-')
		return read_switches(o, src, p, end);
	if (eq)
		return read_key_value(o, src, p, eq, end);
	/* another .ini file, read here */
	char *name = copy(p, end);
	char *dir = dir_of(src->path);
	char *path = find_ini(o, name, dir);
	o->where = span_of(src, p, end);
	bool ok;
	if (!path) {
		cli_error(o, "cannot find the .ini file '%s'", name);
		ok = false;
	} else if (depth >= INI_MAX_DEPTH) {
		cli_error(o, "'%s': .ini files name each other more than %d deep",
			  name, INI_MAX_DEPTH);
		ok = false;
	} else {
		ok = pov_read_ini(o, path, depth + 1);
	}
	cs_free(name);
	cs_free(dir);
	cs_free(path);
	return ok;
}

/* The label of "[Name]" lines, or NULL; *n its length. */
static const char *label_of(const char *p, const char *end, size_t *n)
{
	if (*p != '[' || end[-1] != ']')
		return NULL;
	*n = (size_t)(end - p) - 2;
	return p + 1;
}

static bool read_lines(struct cli_options *o, const struct cs_source *src,
		       const char *section, int depth, bool *found)
{
	bool active = true;	/* before the first label */
	const char *text = src->text, *stop = text + src->len;
	for (const char *line = text; line < stop;) {
		const char *eol = memchr(line, '\n', (size_t)(stop - line));
		const char *end = eol ? eol : stop;
		const char *p = skip_space(line, end);
		const char *q = trim_end(p, comment_start(p, end));
		line = eol ? eol + 1 : stop;
		if (p == q)
			continue;
		size_t n;
		const char *label = label_of(p, q, &n);
		if (label) {
			active = section && strlen(section) == n &&
				 strncasecmp(label, section, n) == 0;
			*found |= active;
			continue;
		}
		if (active && !read_line(o, src, p, q, depth))
			return false;
	}
	return true;
}

bool pov_read_ini(struct cli_options *o, const char *arg, int depth)
{
	char *name = cs_strdup(arg), *section = NULL;
	size_t n = strlen(name);
	char *bracket = strchr(name, '[');
	if (bracket && name[n - 1] == ']') {
		*bracket = '\0';
		name[n - 1] = '\0';
		section = bracket + 1;
	}
	struct cs_span outer = o->where;
	struct cs_source *src = read_source(name);
	bool ok = src != NULL, found = false;
	if (!src)
		cli_error(o, "cannot read the .ini file '%s': %s", name,
			  strerror(errno));
	else
		ok = read_lines(o, src, section, depth, &found);
	o->where = outer;
	if (ok && section && !found) {
		cli_error(o, "the .ini file '%s' has no section [%s]", name, section);
		ok = false;
	}
	if (src)
		free_source(src);
	cs_free(name);
	return ok;
}
