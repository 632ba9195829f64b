/*
 * knotop.h - the knot operations of geom/knot.h over a document: what
 * dmknot does to every curve and surface of a stream.
 */
#ifndef DM_KNOTOP_H
#define DM_KNOTOP_H

#include <stddef.h>

#include "doc.h"
#include "err.h"

/* What was done to one object of the input, for the -v report. */
struct knotop_report {
	const struct dm_object *in;	/* the object as read */
	size_t before, after;		/* control points in and out (all pieces) */
	int removed;			/* knots removed (remove) */
	double bound;			/* their summed bound of the deviation */
	int pieces;			/* objects out (1 but for split) */
};
typedef void knotop_reporter(void *arg, const struct knotop_report *r);

/*
 * The operations, applied to each object in this order: insert the nx
 * knots X (ascending; a value twice is inserted twice), elevate to degree
 * deg (0: not), remove every knot that can go within tol (0: not), split
 * into Bezier pieces.  A surface is worked on in u when dirs has bit 1,
 * in v when it has bit 2; its removal spends tol in u first, what is
 * left of it in v, so the surface moves by at most tol in all.
 */
struct knotop_opts {
	const double *X;
	int nx;
	int deg;
	double tol;
	int split;
	int dirs;
	knotop_reporter *report;	/* called after each object; NULL: none */
	void *arg;
};

/*
 * The dm_transform (doc.h) of dmknot with the struct knotop_opts opts.
 * A curve keeps its records (a parameter still means the same point:
 * every operation keeps the parametrisation); split gives each record to
 * the piece whose span holds its parameter (the left one at a break; a
 * drag to the piece of the curve point nearest its start point).  A
 * stiffness block is kept when the object's degree and knots come out
 * unchanged, dropped else (it belongs to the basis).  Pieces are named
 * NAME.0, NAME.1 ... in order (u outer, v inner on a surface) when the
 * object has a name.  Errors, named by the object's file and line: a
 * knot outside the domain or above multiplicity p, deg below a degree,
 * past DM_MAXDEG, a piece's name past DM_MAXNAME, loose records (as
 * dm_doc_placed), no memory.  O(what the operations cost, geom/knot.h).
 */
dm_transform knotop_doc;

/*
 * The records of the curve in onto ob, made of it with the same
 * parametrisation, and its stiffness block when ob's degree and knots
 * are in's (it belongs to the basis); nothing for a surface.  -1 with e
 * filled when memory runs out.  O(records + block).
 */
int knotop_carry(const struct dm_object *in, struct dm_object *ob, struct dm_err *e);

#endif
