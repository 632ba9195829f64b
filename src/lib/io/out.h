/*
 * out.h - buffered output with atomic replacement of a named file.
 *
 * Tools write through one struct dm_out: large buffered writes (no stdio
 * call per number), one error check at the end, and "-o FILE" that
 * replaces FILE by rename only when the run succeeded (dm(5): nothing is
 * lost, nothing half-written reaches the next stage).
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
	char *path;		/* final name with -o, else NULL */
	char *tmp;		/* temporary name with -o, else NULL */
};

/*
 * Open for writing to path, or to standard output when path is NULL or
 * "-".  A named file is written to a temporary file in the same directory
 * and renamed over path by out_close(o, 1, e).  0, or -1 with e filled
 * (no memory, the temporary file cannot be made); after a failure o holds
 * nothing and must not be closed.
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
 * renamed into place.  commit = 0: discard (the temporary file is removed,
 * an existing path is left as it was).  Returns -1 with e filled when any
 * write failed (a full disk, a closed pipe).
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
