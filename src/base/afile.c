/*
 * afile.c: atomic replacement of a file.  The data goes to a temporary in
 * the target's own directory (rename is atomic only within a file system),
 * is flushed with fsync, and is renamed over the target only when complete,
 * so a failed or interrupted write leaves either the old file or no file,
 * never a truncated one.  What the target is decides how it is written
 * (afile.h): rename over a link or a device would put a regular file in
 * its place, /dev/null included.
 */
#include "cscene.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/alloc.h"
#include "base/afile.h"
#include "base/diag.h"

/* "dir/.name.XXXXXX" for "dir/name"; a dot file keeps it out of listings. */
static char *temp_name(const char *path)
{
	const char *slash = strrchr(path, '/');
	size_t dir_len = slash ? (size_t)(slash - path) + 1 : 0;
	size_t len = strlen(path);
	char *tmp = cs_malloc(len + sizeof "..XXXXXX");
	memcpy(tmp, path, dir_len);
	tmp[dir_len] = '.';
	memcpy(tmp + dir_len + 1, path + dir_len, len - dir_len);
	memcpy(tmp + len + 1, ".XXXXXX", sizeof ".XXXXXX");
	return tmp;
}

/* The temporary being written, for afile_remove_pending.  The program
 * writes one file at a time. */
static const char *volatile pending;

void afile_remove_pending(void)
{
	const char *p = pending;
	if (p)
		unlink(p);
}

/* mkstemp makes the file 0600; an image should get the usual 0666 & ~umask.
 * umask can only be read by setting it. */
static mode_t default_mode(void)
{
	mode_t mask = umask(022);
	umask(mask);
	return 0666 & ~mask;
}

static void set_why(char why[AFILE_WHY_MAX], const char *path,
		    const char *what)
{
	snprintf(why, AFILE_WHY_MAX, "'%s' %s", path, what);
}

/* The target with a link resolved: realpath's (malloc'd), or a copy.  A
 * link to what is no regular file stays as given: /dev/stdout leads to
 * /proc/self/fd/1, which may be a pipe that realpath cannot name. */
static char *resolve(const char *path, char why[AFILE_WHY_MAX])
{
	struct stat st;
	if (lstat(path, &st) != 0 || !S_ISLNK(st.st_mode))
		return cs_strdup(path);
	if (stat(path, &st) == 0 && !S_ISREG(st.st_mode))
		return cs_strdup(path);
	char *real = realpath(path, NULL);
	if (!real) {
		if (errno == ENOENT)
			set_why(why, path, "is a symbolic link to a file that "
				"does not exist");
		else
			snprintf(why, AFILE_WHY_MAX, "%s", strerror(errno));
		return NULL;
	}
	char *copy = cs_strdup(real);
	free(real);
	return copy;
}

/* A device or FIFO, opened for writing in place.  O_NONBLOCK so that a
 * FIFO without a reader fails (ENXIO) instead of waiting for ever. */
static bool open_in_place(struct afile *af, char why[AFILE_WHY_MAX])
{
	af->fd = open(af->path, O_WRONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
	int flags = af->fd >= 0 ? fcntl(af->fd, F_GETFL) : -1;
	if (flags >= 0 && fcntl(af->fd, F_SETFL, flags & ~O_NONBLOCK) == 0)
		return true;
	if (errno == ENXIO)
		set_why(why, af->path, "is a FIFO that no process reads");
	else
		snprintf(why, AFILE_WHY_MAX, "%s", strerror(errno));
	afile_discard(af);
	return false;
}

bool afile_open(struct afile *af, const char *path, char why[AFILE_WHY_MAX])
{
	*af = (struct afile){ NULL, NULL, -1, 0 };
	af->path = resolve(path, why);
	if (!af->path)
		return false;
	struct stat st;
	if (stat(af->path, &st) == 0 && !S_ISREG(st.st_mode)) {
		if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))
			return open_in_place(af, why);
		set_why(why, af->path, S_ISDIR(st.st_mode) ? "is a directory"
			: "is not a regular file, a character device or a FIFO");
		afile_discard(af);
		return false;
	}
	af->tmp_path = temp_name(af->path);
	af->fd = mkstemp(af->tmp_path);
	if (af->fd < 0) {
		/* Nothing was created: the name must not be unlinked. */
		snprintf(why, AFILE_WHY_MAX, "%s", strerror(errno));
		cs_free(af->tmp_path);
		af->tmp_path = NULL;
		afile_discard(af);
		return false;
	}
	pending = af->tmp_path;
	if (fchmod(af->fd, default_mode()) != 0) {
		snprintf(why, AFILE_WHY_MAX, "%s", strerror(errno));
		afile_discard(af);
		return false;
	}
	return true;
}

/* In place: in order, with write(2) (a FIFO cannot seek); a signal that
 * asked to stop ends it. */
static bool write_in_place(struct afile *af, const char *p, size_t n,
			   uint64_t offset)
{
	if (offset != af->pos) {
		errno = ESPIPE;
		return false;
	}
	while (n > 0) {
		ssize_t done = write(af->fd, p, n);
		if (done < 0 && errno == EINTR && !diag_stop_requested())
			continue;
		if (done <= 0) {
			if (done == 0)
				errno = EIO;
			return false;
		}
		p += done;
		n -= (size_t)done;
		af->pos += (uint64_t)done;
	}
	return true;
}

bool afile_write_at(struct afile *af, const void *buf, size_t n,
		    uint64_t offset)
{
	const char *p = buf;
	if (!af->tmp_path)
		return write_in_place(af, p, n, offset);
	while (n > 0) {
		ssize_t done = pwrite(af->fd, p, n, (off_t)offset);
		if (done < 0 && errno == EINTR)
			continue;
		if (done <= 0) {
			if (done == 0)
				errno = EIO;
			return false;
		}
		p += done;
		n -= (size_t)done;
		offset += (uint64_t)done;
	}
	return true;
}

/* The rename itself is made durable by syncing the directory; a failure
 * there cannot be undone any more, so it is not reported.  No allocation:
 * an out-of-memory exit after the rename would report a written image as
 * failed. */
static void sync_directory(const char *path)
{
	char dir[PATH_MAX];
	const char *slash = strrchr(path, '/');
	size_t n = slash ? (size_t)(slash - path) + 1 : 0;
	if (n >= sizeof dir)
		return;
	memcpy(dir, path, n);
	strcpy(dir + n, n ? "" : ".");
	int fd = open(dir, O_RDONLY | O_DIRECTORY);
	if (fd >= 0) {
		fsync(fd);
		close(fd);
	}
}

bool afile_commit(struct afile *af, char why[AFILE_WHY_MAX])
{
	int err = 0;
	if (af->tmp_path && fsync(af->fd) != 0)
		err = errno;
	if (close(af->fd) != 0 && !err && af->tmp_path)
		err = errno;
	af->fd = -1;
	/* the last moment at which a signal can still keep the image out */
	if (!err && diag_stop_requested())
		err = EINTR;
	if (!err && af->tmp_path && rename(af->tmp_path, af->path) != 0)
		err = errno;
	if (err) {
		snprintf(why, AFILE_WHY_MAX, "%s", err == EINTR ? "interrupted"
			 : strerror(err));
		afile_discard(af);
		return false;
	}
	if (af->tmp_path)
		sync_directory(af->path);
	pending = NULL;
	cs_free(af->tmp_path);
	af->tmp_path = NULL;
	cs_free(af->path);
	af->path = NULL;
	return true;
}

void afile_discard(struct afile *af)
{
	if (af->fd >= 0)
		close(af->fd);
	af->fd = -1;
	if (af->tmp_path)
		unlink(af->tmp_path);
	if (pending == af->tmp_path)
		pending = NULL;
	cs_free(af->tmp_path);
	af->tmp_path = NULL;
	cs_free(af->path);
	af->path = NULL;
}
