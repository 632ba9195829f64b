/*
 * out.h - buffered output with atomic replacement of a named file.
 *
 * Tools write through one struct dm_out: large buffered writes (no stdio
 * call per number), one error check at the end, and "-o FILE" that
 * replaces FILE by rename only when the run succeeded (dm(5): nothing is
 * lost, nothing half-written reaches the next stage).  Only a regular
 * file is replaced: a symbolic link is followed to the file it names, and
 * a FIFO or a device is written in place, from the finished output, once
 * the run has succeeded.
 */
#ifndef DM_OUT_H
#define DM_OUT_H

#include <stddef.h>

#include "err.h"

struct dm_out {
	int fd;			/* descriptor written to, -1 for a dry run */
	char *buf;
	size_t len, cap;
	int failed;		/* a write failed: errno kept in err_no */
	int err_no;
	char *path;		/* -o FILE as given (for messages), else NULL */
	char *dest;		/* the file written: path, symbolic links followed */
	char *tmp;		/* temporary name to rename over dest, else NULL */
	int spool;		/* fd is an unlinked temporary file copied into dest */
};

/*
 * Open for writing to path, or to standard output when path is NULL or
 * "-".  Symbolic links in path's last component are followed (at most
 * 40).  A regular file, or a name that does not exist, is written to a
 * temporary file in the same directory (o->tmp) and renamed over it by
 * out_close(o, 1, e); a replaced file's mode is kept, and its owner and
 * group where the process may give them (root).  Anything else (a FIFO, a device) is written to an
 * unlinked temporary file in $TMPDIR or /tmp, copied into it by
 * out_close(o, 1, e).  O(1) system calls.  0, or -1 with e filled (no
 * memory, a symbolic link loop, the temporary file cannot be made); after
 * a failure o holds nothing and must not be closed.
 */
int out_open(struct dm_out *o, const char *path, struct dm_err *e);

/*
 * A dry run: everything written is discarded unformatted, and only a
 * number that is not finite is noted (o->failed).  A tool whose output is
 * computed while it is written runs its writer once dry, so that an
 * overflow is reported, with the input's file and line, before a byte
 * reaches standard output.  Close with out_close(o, 0, NULL).
 */
int out_open_dry(struct dm_out *o, struct dm_err *e);

/*
 * Flush and close.  commit = 1: the output is complete; a named file is
 * renamed into place, or a FIFO or device opened and the output copied
 * into it (O(output) bytes).  commit = 0: discard (the temporary file is
 * removed, an existing path is left as it was and not opened).  Returns
 * -1 with e filled when any write failed (a full disk, a closed pipe).
 */
int out_close(struct dm_out *o, int commit, struct dm_err *e);

void out_bytes(struct dm_out *o, const char *s, size_t n);
void out_str(struct dm_out *o, const char *s);
void out_char(struct dm_out *o, int c);
/* A number in the layout of num_format(). */
void out_num(struct dm_out *o, double x);
/* A decimal integer. */
void out_long(struct dm_out *o, long v);
/* Numbers separated by spaces, no newline. */
void out_nums(struct dm_out *o, const double *x, int n);

#endif
