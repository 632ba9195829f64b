/*
 * diff.h - two documents compared object by object, as dmdiff(1) does:
 * their structure (kinds, names, degrees, control points and net sizes,
 * records, stiffness blocks), the distance between corresponding curves
 * and surfaces, and the differences of the numbers of their knots,
 * records and stiffness blocks, each against a tolerance.
 *
 * The distance is the Hausdorff distance of the two point sets, sampled:
 * each curve (surface) is sampled densely, per samples on every span (every
 * patch, per x per) of the union of the two knot vectors, and each sample
 * is carried by point inversion to its nearest point on the other; the
 * largest of those distances, both ways, is the distance.  It is exact to
 * the accuracy of the inversion at the samples, and below the true
 * distance by at most what the curves do between samples.
 */
#ifndef DM_DIFF_H
#define DM_DIFF_H

#include "doc.h"
#include "err.h"

/* Samples per span (and per direction of a patch) of the distance. */
#define DIFF_PER	16

/* The largest distance found between two curves or surfaces, and where. */
struct diff_far {
	double d;		/* the distance (NaN when one did not compute) */
	int onb;		/* the sample lay on B, its nearest point on A */
	double a[2], b[2];	/* the two points' parameters: t, or u v */
};

/*
 * The sampled Hausdorff distance between curves a and b (above): per
 * samples on each span of the union of a's knots and b's (b's carried to
 * a's domain by the affine map of one domain onto the other, and back),
 * each inverted on the other curve over the few spans about the mapped
 * parameter, and again over the whole curve when the distance found is
 * above lim (so a distance above lim is the nearest point's, and one at
 * or below lim is at least as large as it).  Into *far; of equal largest
 * distances the first sample's, a's samples before b's.  0, or -1 with e
 * filled when memory runs out.  O(per (n_a + n_b) p^2) while the curves
 * stay within lim, O(per (n_a + n_b) n p^2) at worst.
 */
int diff_curves(const struct dm_curve *a, const struct dm_curve *b, int per,
    double lim, struct diff_far *far, struct dm_err *e);

/*
 * The same for surfaces: a grid of per x per samples on every patch of
 * the union of the knot vectors in u and in v, each inverted by Newton's
 * method from the mapped parameters (surface_invert_near), and by the
 * global search (surface_invert) when that is farther than lim.  0, or
 * -1 with e filled (no memory).  O(per^2 patches p q) within lim; a
 * global search costs O(patches) more a sample.
 */
int diff_surfaces(const struct dm_surface *a, const struct dm_surface *b, int per,
    double lim, struct diff_far *far, struct dm_err *e);

/*
 * The largest side of the box of every control point of the document
 * (extent_size over all its objects): the size -r measures against.
 * 0 for a document without objects.  O(control points).
 */
double diff_size(const struct dm_doc *doc);

struct diff_opts {
	/*
	 * The tolerance.  With rel, each number is measured against the
	 * size of its kind in b: tol times b's model size (diff_size) for
	 * distances and record coordinates, times b's object's domain
	 * length for knots and record parameters (per direction), times 1
	 * for record weights, times the largest number of b's stiffness
	 * block for its entries; a size of 0 counts as 1.  Else tol itself.
	 */
	double tol;
	int rel;
	int geometry;		/* representation not compared (degrees, counts, knots, weights' presence, stiffness) */
	int verbose;		/* a note for every measure, within tol too */
	int per;		/* samples a span, >= 1 */
};

/*
 * One finding: a line of text, "object 3 \"mouth\" (A:12, B:14): degree
 * 3, 2", beyond when it is a difference (of structure, or a measure above
 * its tolerance), with the measure d (0 for a structural note).
 */
struct diff_note {
	int beyond;
	double d;
	const char *text;	/* valid during the call */
};
typedef void diff_emit(void *ctx, const struct diff_note *n);

/*
 * Compare a with b (dmdiff(1), DESCRIPTION): the number of objects and of
 * records before the first object, then object by object in order its
 * kind, name, degrees, control points, weights' presence, knots,
 * distance, stiffness block and records; emit gets each note in that
 * order (the measures within tolerance only when verbose).  Returns the
 * number of differences, or -1 with e filled when memory runs out.  Cost:
 * diff_curves and diff_surfaces per pair of objects (none for two objects
 * of the same numbers), O(size) for the rest.
 */
long diff_docs(const struct dm_doc *a, const struct dm_doc *b,
    const struct diff_opts *o, diff_emit *emit, void *ctx, struct dm_err *e);

#endif
