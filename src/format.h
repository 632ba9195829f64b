/*
 * format.h - reading and writing the dm text format (dm(5)).
 *
 * A stream is read whole into a struct dm_doc: its curves and surfaces in
 * order, each with the constraint and force records and the stiffness
 * block that follow it, and the records that come before any object
 * ("loose" records: those of a "dmsolve -c FILE" file).
 */
#ifndef DM_FORMAT_H
#define DM_FORMAT_H

#include <stdio.h>

#include "curve.h"
#include "err.h"
#include "out.h"
#include "surface.h"

enum dm_rec_kind {
	DM_REC_POINT,		/* point T X Y Z [W]: deriv order 0 */
	DM_REC_TANGENT,		/* tangent T X Y Z: order 1 */
	DM_REC_DERIV,		/* deriv K T X Y Z */
	DM_REC_PIN,		/* pin T */
	DM_REC_DRAG,		/* drag X0 Y0 Z0 X Y Z [W] */
	DM_REC_FORCE		/* force T X Y Z */
};

struct dm_record {
	enum dm_rec_kind kind;
	int order;		/* derivative order: 0 point/pin/drag, 1 tangent, K deriv */
	double t;		/* parameter (not for drag) */
	double x[3];		/* target, or force */
	double from[3];		/* drag: the point picked */
	double w;		/* constraint weight, when has_w */
	int has_w;
	const char *file;
	long line;
};

struct dm_stiffness {
	double alpha, beta;
	int n, p;		/* band N P */
	double *K;		/* n * (p + 1): K[i*(p+1) + k] = K(i, i+k), 0 past the end */
	const char *file;
	long line;
};

enum dm_obj_kind { DM_OBJ_CURVE, DM_OBJ_SURFACE };

struct dm_object {
	enum dm_obj_kind kind;
	struct dm_curve curve;		/* kind == DM_OBJ_CURVE */
	struct dm_surface surface;	/* kind == DM_OBJ_SURFACE */
	struct dm_record *rec;		/* records after the object, in order */
	int nrec;
	struct dm_stiffness *stiff;	/* NULL when none followed */
};

struct dm_doc {
	const char *file;
	struct dm_object *obj;
	int nobj;
	struct dm_record *loose;	/* records before any object */
	int nloose;
};

/*
 * Read a whole stream.  name is what diagnostics call it ("<stdin>").
 * Every record is checked as dm(5) says: a record after a curve is also
 * checked against that curve (T in the domain, W only for a rational
 * curve); a record after a surface is an error.  -1 with e filled on the
 * first error; doc is then empty.
 */
int dm_read(FILE *f, const char *name, struct dm_doc *doc, struct dm_err *e);
/* Open path ("-" or NULL: standard input) and read it. */
int dm_read_path(const char *path, struct dm_doc *doc, struct dm_err *e);
void dm_doc_free(struct dm_doc *doc);

/* Check r against curve c (parameter in the domain, W only when rational). */
int dm_record_check(const struct dm_record *r, const struct dm_curve *c, struct dm_err *e);

/* Writers: exactly the records of dm(5), numbers through num_format(). */
void dm_write_header(struct dm_out *o);		/* "dm 1" */
void dm_write_curve(struct dm_out *o, const struct dm_curve *c);
void dm_write_surface(struct dm_out *o, const struct dm_surface *s);
void dm_write_record(struct dm_out *o, const struct dm_record *r);
void dm_write_stiffness(struct dm_out *o, const struct dm_stiffness *k);

/*
 * Parse a plain-columns parameter file (dmeval -f): one number per line,
 * or two ("U V") when dim is 2; '#' comments and blank lines allowed.
 * *vals gets dim * *count numbers and *linenos the line of each (both
 * malloc'd), so a caller can name the line of a parameter it rejects.
 */
int dm_read_params(const char *path, int dim, double **vals, long **linenos,
    long *count, struct dm_err *e);

#endif
