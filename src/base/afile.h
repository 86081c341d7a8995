/*
 * afile: atomic replacement of a file.  The data goes to a temporary beside
 * the target and is renamed over it only when complete, so a failed or
 * interrupted write leaves the old file or no file, never a partial one.
 * A symbolic link is followed (the file it names is replaced, the link
 * stays); a character device or a FIFO is written in place, in order, as
 * there is nothing to rename over; any other kind of file is refused.
 * Used by the image writers and the POV-Ray export.
 */
#ifndef CSCENE_AFILE_H
#define CSCENE_AFILE_H

#include "cscene.h"

/* Room for a reason, including its NUL. */
#define AFILE_WHY_MAX 256

struct afile {
	char *path;		/* the file written: the target, links resolved */
	char *tmp_path;		/* ".NAME.XXXXXX" beside path; NULL in place */
	int fd;
	uint64_t pos;		/* in place: bytes written (no seeking there) */
};

/* Creates the temporary beside path (or opens a device or FIFO). */
bool afile_open(struct afile *af, const char *path, char why[AFILE_WHY_MAX]);
/* Writes all n bytes at offset; false with errno set on failure.  In place
 * the offset must be where the last write ended (ESPIPE otherwise). */
bool afile_write_at(struct afile *af, const void *buf, size_t n,
		    uint64_t offset);
/* Flushes the data to disk and renames the temporary over the target; on
 * failure, or when a stop was requested (diag_stop_requested: a signal
 * came during the write), the temporary is removed.  Either way af is
 * finished with. */
bool afile_commit(struct afile *af, char why[AFILE_WHY_MAX]);
/* Closes and removes the temporary. */
void afile_discard(struct afile *af);
/* Removes the temporary of the write in progress, if any: for a fatal
 * exit (out of memory) that cannot unwind to afile_discard. */
void afile_remove_pending(void);

#endif
