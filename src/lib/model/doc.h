/*
 * doc.h - the document model: what a dm(5) stream holds once read, and
 * what the tools transform.  No text here: io/format.h reads and writes
 * it, ops/ computes with it.
 *
 * A document is its curves and surfaces in order, each with the
 * constraint and force records and the stiffness block that follow it,
 * and the records that come before any object ("loose" records: those of
 * a "dmsolve -c FILE" file).
 *
 * Ownership: a document owns its objects, their records and stiffness
 * blocks (dm_doc_free frees them).  Every `file` string is borrowed: it
 * is the name the reader was given, and must outlive the document.
 */
#ifndef DM_DOC_H
#define DM_DOC_H

#include "curve.h"
#include "err.h"
#include "surface.h"

enum dm_rec_kind {
	DM_REC_POINT,		/* point T X Y Z [W]: deriv order 0 */
	DM_REC_TANGENT,		/* tangent T X Y Z: order 1 */
	DM_REC_DERIV,		/* deriv K T X Y Z */
	DM_REC_PIN,		/* pin T */
	DM_REC_DRAG,		/* drag X0 Y0 Z0 X Y Z [W] */
	DM_REC_FORCE,		/* force T X Y Z */
	DM_REC_MOVE,		/* move T DX DY DZ [W]: order 0, x the vector */
	DM_REC_DIRECTION,	/* direction T X Y Z: order 1, x the direction */
	DM_REC_NKIND
};

struct dm_record {
	enum dm_rec_kind kind;
	int order;		/* derivative order: 0 point/pin/drag/move, 1 tangent/direction, K deriv */
	double t;		/* parameter (not for drag) */
	double x[3];		/* target, or force */
	double from[3];		/* drag: the point picked */
	double w;		/* constraint weight, when has_w */
	int has_w;
	const char *file;	/* borrowed, see above */
	long line;
};

/*
 * Each record kind's dm(5) keyword and the form of its line, one table
 * for the reader, the writer and the messages.  kind < DM_REC_NKIND.
 */
const char *dm_rec_keyword(enum dm_rec_kind kind);
const char *dm_rec_form(enum dm_rec_kind kind);

struct dm_stiffness {
	double alpha, beta;
	int n, p;		/* band N P */
	double *K;		/* n * (p + 1): K[i*(p+1) + k] = K(i, i+k), 0 past the end */
	const char *file;
	long line;
};

enum dm_obj_kind { DM_OBJ_CURVE, DM_OBJ_SURFACE };

/*
 * An object of the document.  head is the start that a curve and a
 * surface share (their name, file and line, curve.h), so ob->head.file
 * is right whatever the kind (C11 6.5.2.3: the common initial sequence
 * of a union's structures may be read through any of them).
 */
struct dm_object {
	enum dm_obj_kind kind;
	union {
		struct dm_head head;
		struct dm_curve curve;		/* kind == DM_OBJ_CURVE */
		struct dm_surface surface;	/* kind == DM_OBJ_SURFACE */
	};
	struct dm_record *rec;		/* records after the object, in order */
	int nrec;
	struct dm_stiffness *stiff;	/* NULL when none followed */
};

/* "curve" or "surface", for messages. */
const char *dm_obj_kind_name(enum dm_obj_kind kind);

/*
 * The object's control points, 4 numbers (x, y, z, w) each, and in *n
 * their number: a curve's n, a surface's nu * nv.  O(1).
 */
const double *dm_obj_points(const struct dm_object *ob, size_t *n);

struct dm_doc {
	const char *file;		/* borrowed: the name it was read as */
	struct dm_object *obj;
	int nobj;
	struct dm_record *loose;	/* records before any object */
	int nloose;
};

/*
 * What every document-to-document operation looks like (revolve,
 * extrude, and the operations to come): it reads in, and on success
 * fills out with a new document that owns its objects (in keeps its own;
 * out's file strings are borrowed from in's, so in must outlive out) and
 * returns 0; on failure -1 with e filled, out left empty.  opts is the
 * operation's own options struct, named in its header.
 */
typedef int dm_transform(const struct dm_doc *in, const void *opts,
    struct dm_doc *out, struct dm_err *e);

/* Free everything doc owns and leave it empty.  O(size). */
void dm_doc_free(struct dm_doc *doc);

/*
 * 0 when r may follow curve c (dm(5)): its parameter in c's domain (a
 * drag has none), a constraint weight only on a rational curve; else -1
 * with e filled at r's line.  O(1).
 */
int dm_record_check(const struct dm_record *r, const struct dm_curve *c, struct dm_err *e);

/*
 * In a stream a record applies to the curve before it (dm(5)): -1 with e
 * filled at the first loose record when doc has any (loose records
 * belong in a dmsolve -c file), else 0.  O(1).
 */
int dm_doc_placed(const struct dm_doc *doc, struct dm_err *e);

#endif
