/*
 * format.h - the dm(5) codec: a stream read whole into a document
 * (model/doc.h) and a document written back, number for number.
 */
#ifndef DM_FORMAT_H
#define DM_FORMAT_H

#include <stdio.h>

#include "doc.h"
#include "err.h"
#include "out.h"

/*
 * Read a whole stream.  name is what diagnostics call it ("<stdin>").
 * Every record is checked as dm(5) says: a record after a curve is also
 * checked against that curve (T in the domain, W only for a rational
 * curve); a record after a surface is an error.  -1 with e filled on the
 * first error; doc is then empty.
 */
int dm_read(FILE *f, const char *name, struct dm_doc *doc, struct dm_err *e);
/* The same, the first len bytes of f already read into head (lines_open_head). */
int dm_read_head(FILE *f, const char *name, const char *head, size_t len,
    struct dm_doc *doc, struct dm_err *e);
/* Open path ("-" or NULL: standard input) and read it. */
int dm_read_path(const char *path, struct dm_doc *doc, struct dm_err *e);

/* Writers: exactly the records of dm(5), numbers through num_format(). */
void dm_write_header(struct dm_out *o);		/* "dm 1" */
void dm_write_curve(struct dm_out *o, const struct dm_curve *c);
void dm_write_surface(struct dm_out *o, const struct dm_surface *s);
void dm_write_record(struct dm_out *o, const struct dm_record *r);
void dm_write_stiffness(struct dm_out *o, const struct dm_stiffness *k);
/*
 * The whole document: "dm 1", then each object followed by its stiffness
 * block and its records, as dm(5) places them.  The loose records are not
 * written (they have no place in a stream).  O(size).
 */
void dm_write_doc(struct dm_out *o, const struct dm_doc *doc);

#endif
