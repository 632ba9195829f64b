/*
 * params.h - the parameter file of dmeval -f: plain columns, one
 * parameter (or one "U V" pair) a line, '#' comments and blank lines
 * allowed.  A format of its own beside dm(5), hence a reader of its own.
 */
#ifndef DM_PARAMS_H
#define DM_PARAMS_H

#include "err.h"

/*
 * Read path ("-": standard input): dim numbers a line (1, or 2 for U V).
 * *vals gets dim * *count numbers and *linenos the line of each (both
 * malloc'd, the caller frees them), so a caller can name the line of a
 * parameter it rejects.  At most DM_MAXCP parameters.  0, or -1 with e
 * filled at the offending line and nothing allocated.  O(size of file).
 */
int dm_read_params(const char *path, int dim, double **vals, long **linenos,
    long *count, struct dm_err *e);

#endif
