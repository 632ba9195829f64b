/*
 * iges.h - IGES 5.3 (ANSI US PRO/IPO-100-1996), the fixed-form ASCII
 * file: curves as rational B-spline curves (entity 126), surfaces as
 * rational B-spline surfaces (128), and back.
 *
 * A file is 80-column lines in five sections, each line ending in its
 * section letter (column 73) and its sequence number in the section
 * (74-80): Start (free text), Global (26 parameters of the sender),
 * Directory (two lines of ten 8-column fields for each entity), Parameter
 * (columns 1-64 the entity's data, 66-72 the first line of its
 * directory entry) and Terminate (the four sections' line counts).
 */
#ifndef DM_IGES_H
#define DM_IGES_H

#include <stdio.h>

#include "cad.h"
#include "doc.h"
#include "err.h"
#include "out.h"

#define IGES_MAXSEQ	9999999L	/* a section's lines: the 7 digits of the field */

/*
 * Write doc as one IGES file: each curve one entity 126, each surface
 * one 128, and each named object's name as a name property (406, form
 * 15) that the entity points to (its label field holds the name's first
 * eight characters).  The numbers are doc's doubles, in the shortest
 * decimal that reads back to each.  The file is laid out in a counting
 * pass first, so nothing is written when it would not fit: -1 with e
 * filled (class limit) when a section would need more than IGES_MAXSEQ
 * lines.  O(size) time, O(objects) memory besides the output buffer.
 */
int iges_write(struct dm_out *o, const struct dm_doc *doc, const struct cad_opts *opt,
    struct dm_err *e);

/*
 * Read an IGES file from f (named name in messages) into doc: entities
 * 126 and 128, whatever their subordinate status, as curves and surfaces
 * in the order of the directory, named from their name property (406,
 * form 15) or else their label; 110 (line segment) and 100 (circular
 * arc) as exact NURBS curves, 102 (composite curve) as its curves of
 * those types joined into one, exactly (degrees raised, C0 at the
 * joints, each curve meeting the next within the file's resolution, else
 * an error); the transformation matrix (124) an entity names applied to
 * its control points.  Every other entity is skipped
 * with one call of warn naming its type and directory line.  The file is
 * checked as it streams: 80 columns, the sections in order with their
 * sequence numbers, each directory entry's parameter lines where it says
 * they are, the Terminate section's counts, the Hollerith strings'
 * counts, the entities' parameter counts, the dm(5) rules for knots and
 * weights.  -1 with e filled at the file's line on the first error, doc
 * then empty.  Memory: the directory (40 bytes an entity) and the
 * largest converted entity, besides doc.  O(size) time.
 */
int iges_read(FILE *f, const char *name, struct dm_doc *doc, cad_warn_fn *warn,
    void *ctx, struct dm_err *e);

#endif
