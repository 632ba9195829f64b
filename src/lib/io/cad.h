/*
 * cad.h - what the CAD exchange formats (IGES, STEP) share: the length
 * unit a file declares, the names and date of its header, the largest
 * coordinate its resolution is measured against, and the shape of their
 * readers and writers, so that one tool main serves each direction.
 */
#ifndef DM_CAD_H
#define DM_CAD_H

#include <stdio.h>

#include "doc.h"
#include "err.h"
#include "out.h"

/* The length unit a file declares its coordinates in. */
enum cad_unit { CAD_MM, CAD_CM, CAD_M, CAD_IN, CAD_NUNIT };

/* What a writer puts in the file's header besides the geometry. */
struct cad_opts {
	enum cad_unit unit;
	long long date;		/* of the file and the model: seconds since 1970 UTC */
	const char *product;	/* the product's (sender's) name */
	const char *file;	/* the file's own name */
};

/* The unit named "mm", "cm", "m" or "in": its enum value, or -1.  O(1). */
int cad_unit_parse(const char *s);

/*
 * The largest |coordinate| of a control point of doc (0 for no points),
 * from the extent of all of them.  O(points); no failure.
 */
double cad_max_coord(const struct dm_doc *doc);

/* Write doc as one file of the format; -1 with e filled on failure. */
typedef int cad_writer(struct dm_out *o, const struct dm_doc *doc,
    const struct cad_opts *opt, struct dm_err *e);

/*
 * A warning of a reader: an entity or instance it does not convert, in
 * the form of a dm_err's file, line and message (the caller decides
 * whether it prints).  ctx is the caller's.
 */
typedef void cad_warn_fn(void *ctx, const char *file, long line, const char *msg);

/* Read a file from f (named name in messages) into doc; -1 with e filled. */
typedef int cad_reader(FILE *f, const char *name, struct dm_doc *doc,
    cad_warn_fn *warn, void *ctx, struct dm_err *e);

#endif
