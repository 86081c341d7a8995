/*
 * ev_access.c: which files a scene may read, after POV-Ray's I/O
 * restrictions (povray.conf's read paths): the scene's own directory, the
 * current directory, the include path (-I, CSCENE_PATH, the stdlib) and
 * the directories given with --allow-read, each with everything below it.
 * Paths are compared after realpath, so neither "../../x" nor a symbolic
 * link leads out.  #include, file_exists() and #fopen obey it (#fopen
 * writes only under the first two); the scene file
 * itself, named on the command line, is always read.
 */
#include "cscene.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "lang/ev.h"

/* dir's realpath into the list; a directory that does not exist adds
 * nothing (it holds nothing to read). */
static void add_root(struct ev *E, const char *dir)
{
	char *real = realpath(dir, NULL);
	if (!real)
		return;
	CS_GROW(E->read_roots, E->read_roots_cap, E->nread_roots + 1);
	E->read_roots[E->nread_roots++] = cs_strdup(real);
	free(real);
}

void ev_access_init(struct ev *E, const char *scene)
{
	char *real = realpath(scene, NULL);
	char *slash = real ? strrchr(real, '/') : NULL;
	if (slash) {
		slash[slash == real] = '\0';	/* "/x.csc" keeps its "/" */
		add_root(E, real);
	}
	free(real);
	add_root(E, ".");
	E->nwrite_roots = E->nread_roots;
	for (size_t i = 0; i < E->opt->ninclude_dirs; i++)
		add_root(E, E->opt->include_dirs[i]);
	E->nown_roots = E->nread_roots;
	for (size_t i = 0; i < E->opt->nread_dirs; i++)
		add_root(E, E->opt->read_dirs[i]);
}

void ev_access_fini(struct ev *E)
{
	for (size_t i = 0; i < E->nread_roots; i++)
		cs_free(E->read_roots[i]);
	cs_free(E->read_roots);
	E->read_roots = NULL;
	E->nread_roots = E->read_roots_cap = 0;
}

static bool is_under(const char *path, const char *root)
{
	size_t n = strlen(root);
	return strncmp(path, root, n) == 0 &&
	       (path[n] == '/' || path[n] == '\0' || (n == 1 && *root == '/'));
}

/* Whether path is under one of the first n roots. */
static bool is_under_roots(const struct ev *E, const char *path, size_t n)
{
	char *real = realpath(path, NULL);
	/* a file that does not resolve cannot be read either: let the read
	 * say why */
	if (!real)
		return true;
	bool ok = false;
	for (size_t i = 0; i < n && !ok; i++)
		ok = is_under(real, E->read_roots[i]);
	free(real);
	return ok;
}

bool ev_may_write(const struct ev *E, const char *path)
{
	/* the directory the file is in, resolved: the file may be new */
	char *dir = cs_strdup(path);
	char *slash = strrchr(dir, '/');
	if (slash)
		slash[slash == dir] = '\0';
	char *real = realpath(slash ? dir : ".", NULL);
	cs_free(dir);
	if (!real)
		return false;
	bool ok = false;
	for (size_t i = 0; i < E->nwrite_roots && !ok; i++)
		ok = is_under(real, E->read_roots[i]);
	free(real);
	return ok;
}

bool ev_is_own_file(const struct ev *E, const char *path)
{
	return is_under_roots(E, path, E->nown_roots);
}

bool ev_may_read(const struct ev *E, const char *path)
{
	return is_under_roots(E, path, E->nread_roots);
}
