/*
 * step.h - STEP, ISO 10303-21 (the exchange structure, "clear text
 * encoding") of AP214 geometry: curves as B_SPLINE_CURVE_WITH_KNOTS,
 * surfaces as B_SPLINE_SURFACE_WITH_KNOTS, rational ones as the complex
 * instances that add RATIONAL_B_SPLINE_CURVE or _SURFACE, and back.
 *
 * A file is a HEADER section (FILE_DESCRIPTION, FILE_NAME, FILE_SCHEMA)
 * and a DATA section of entity instances "#N=TYPE(parameters);" or, for
 * a complex instance, "#N=(TYPE1(...)TYPE2(...)...);"; a parameter is an
 * integer, a real (always with a point: "1.", "1.E-05"), a string
 * ('...', '' for a quote), an enumeration (.T.), a reference #M (to an
 * instance before or after), $ (unset), * (derived) or a list (...).
 */
#ifndef DM_STEP_H
#define DM_STEP_H

#include <stdio.h>

#include "cad.h"
#include "doc.h"
#include "err.h"
#include "out.h"

/*
 * Write doc as one STEP file: each object's control points as
 * CARTESIAN_POINTs and the object as a B-spline instance named after it;
 * the objects the elements, in order, of a GEOMETRIC_CURVE_SET in a
 * GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION when all are
 * curves, else of a GEOMETRIC_SET in a
 * GEOMETRICALLY_BOUNDED_SURFACE_SHAPE_REPRESENTATION; its context (units,
 * uncertainty) and the product it is the shape of.  No forward
 * references: every instance refers to instances before it.  Numbers are
 * doc's doubles in the shortest decimal that reads back to each.  O(size)
 * time, O(objects) memory besides the output buffer; -1 with e filled
 * (no memory) on failure.
 */
int step_write(struct dm_out *o, const struct dm_doc *doc, const struct cad_opts *opt,
    struct dm_err *e);

/*
 * Read a STEP file from f (named name in messages) into doc: the B-spline
 * curves and surfaces (simple or complex instances, rational or not) that
 * the file's shape representations hold, through geometric sets, shell
 * based surface models, shells, faces (their surface, untrimmed),
 * manifold solids and trimmed curves (their basis, whole), and every
 * other one except those a face's edges are made of (what an EDGE_CURVE,
 * SURFACE_CURVE, SEAM_CURVE, PCURVE or DEFINITIONAL_REPRESENTATION refers
 * to: parts of the face); in the order of the file, named after their
 * name.  Every other instance the
 * representations hold, and every one no instance refers to, is skipped
 * with one call of warn naming its type, id and line, except the
 * product, context and placement structure that carries no geometry.
 * Errors (-1 with e filled at the line of the instance, doc then empty):
 * the syntax, a file that ends early, an id defined twice, a reference
 * to an instance the file lacks, a cycle of references among what is
 * read, a control point that is not a CARTESIAN_POINT, multiplicities
 * whose sum is not the knots' count, knots that break dm(5)'s rules,
 * weights <= 0.  Memory: about 60 bytes an instance, 32 a point, 24 a
 * parameter of the B-splines and the structure read (those of the
 * instances skipped are scanned, not kept).  O(size) time.
 */
int step_read(FILE *f, const char *name, struct dm_doc *doc, cad_warn_fn *warn,
    void *ctx, struct dm_err *e);

#endif
