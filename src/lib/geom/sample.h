/*
 * sample.h - curves as polylines for the writers: the chord-height
 * sampler of a curve or of a surface's iso-parameter curve, the distance
 * of a point from a chord, and the extent (bounding box) of points.
 *
 * The sampler walks the non-empty knot spans of the domain, cuts each
 * into equal first pieces and halves a piece until its chord lies within
 * a tolerance of the curve at the piece's probe points, or a depth limit
 * is reached.  It measures in the caller's coordinates: an optional map
 * takes each model point there first (a view's pixels, say), so that the
 * tolerance means what the output means by a distance.  Every point goes
 * to the caller's callback in order, with its parameter; the callback
 * may stop the walk (a point budget, a failed allocation).
 */
#ifndef DM_SAMPLE_H
#define DM_SAMPLE_H

#include <stddef.h>

#include "curve.h"
#include "surface.h"

/* Most halvings of a first piece (depths above are taken as this). */
#define SAMPLE_DEPTHLIMIT	30

/*
 * A box: lo[k] <= x[k] <= hi[k] for the coordinates k < 4 in use; n
 * counts the points extent_add has put in it, 0 when it is empty (lo and
 * hi then mean nothing).  A box that is not grown from points (a clip
 * rectangle) sets lo and hi itself.
 */
struct dm_extent {
	double lo[4], hi[4];
	size_t n;
};

/*
 * Grow x by n points of dim <= 4 coordinates at P, P + stride, ... (a
 * curve's control points: dim 3 or 4, stride 4).  The first point of an
 * empty box sets it; later points widen it where a coordinate is below
 * lo or above hi, so a tie keeps the first value (and its sign of zero)
 * and a NaN coordinate after the first point is passed over.  O(n dim);
 * no failure.
 */
void extent_add(struct dm_extent *x, int dim, const double *P, size_t n,
    size_t stride);

/*
 * Of n control points x y z w at P: the largest side of their box,
 * measured in halves so that it does not overflow (DBL_MAX at most), the
 * size a tolerance is compared with; and whether no point of the curve
 * or surface can overflow: max |P| * max w well inside a double (a point
 * is a convex combination of its control points, and the homogeneous
 * sums of A4.1 and A4.3 are bounded by max w max |P| and max w), so that
 * no point need be evaluated to know.  O(n).
 */
double extent_size(const double *P, size_t n);
int extent_bounded(const double *P, size_t n);

/*
 * The distance of x from the segment ab (from a when a = b), in the plane
 * (hypot: no overflow before the distance itself overflows) and in space
 * (the root of a sum of squares).  O(1).
 */
double seg_dist2(const double x[2], const double a[2], const double b[2]);
double seg_dist3(const double x[3], const double a[3], const double b[3]);

/*
 * seg_dist2(x, a, b) > tol, the same answer for every input (nan, inf
 * and tiny tolerances too), decided from squares where they are far
 * enough apart and by hypot only near the tolerance.  O(1).
 */
int seg_beyond2(const double x[2], const double a[2], const double b[2], double tol);

/* The number of non-empty spans [U_i, U_i+1), p <= i < n.  O(n). */
int sample_nspans(const double *U, int n, int p);

/*
 * The parameters that cut each non-empty span of [U_p, U_n] into per
 * equal pieces, the walk's first pieces: U_i + (U_i+1 - U_i) j / per for
 * j = 0 .. per - 1 and each span in order, then U_n; per *
 * sample_nspans() + 1 values into t.  O(n + per spans).
 */
void sample_params(const double *U, int n, int p, long per, double *t);

/* What is sampled: a curve, or an iso-parameter curve of a surface. */
struct sample_src {
	const struct dm_curve *c;	/* the curve; NULL for s's iso-curve */
	const struct dm_surface *s;
	int vary_v;		/* s: v varies at u = fixed, else u at v = fixed */
	double fixed;
};

/*
 * Where a piece is probed.  SAMPLE_MID: at its middle, 0.5 (t0 + t1).
 * SAMPLE_QUARTERS: at t0 + (t1 - t0) k / 4, k = 1, 2, 3, which also sees
 * an S-shaped piece whose middle lies on the chord; a piece halves at
 * t0 + (t1 - t0) / 2.
 */
enum sample_probe { SAMPLE_MID, SAMPLE_QUARTERS };

/*
 * The caller's callbacks; both get the ctx given to sample_walk.  map:
 * a model point p into the caller's coordinates x (dim of them).  emit:
 * the next point x, at parameter t; non-zero stops the walk, which
 * returns that value.
 */
typedef void sample_map(void *ctx, const double p[3], double *x);
typedef int sample_emit(void *ctx, double t, const double *x);

struct sample_opts {
	int dim;		/* the caller's coordinates: 2 or 3 */
	sample_map *map;	/* NULL: the model point itself (dim 3) */
	double tol;		/* chord height, in the caller's coordinates */
	long per;		/* first pieces of a span, >= 1 */
	int mindepth;		/* halvings of a first piece, whatever the test */
	int maxdepth;		/* most halvings; 0: the first pieces as they are */
	enum sample_probe probe;
	int through;		/* a piece that stands is drawn through its probes */
	/*
	 * Whether a span whose control points (mapped) all lie within tol
	 * of its chord, or all beyond one side of box, is drawn as the
	 * chord: the span lies in their convex hull (positive weights,
	 * NURBS Book P4.4 and its tensor-product form) and a distance to a
	 * segment is convex, largest at a vertex of the hull, so the test
	 * is exact.  It costs (p + 1) maps per span (a curve), (p + 1)(q +
	 * 1) for an iso-curve.
	 */
	int hull;
	/*
	 * NULL, or a box of the caller's coordinates (a clip rectangle): a
	 * piece whose ends and probes lie beyond one side of it is not
	 * halved further (past mindepth), since none of it shows.
	 */
	const struct dm_extent *box;
};

/*
 * Walk f's non-empty knot spans in order and hand emit its polyline: the
 * point at U_p first, then each piece's points after its start, its end
 * last, so every span's end is among them.  Within the first pieces
 * (sample_params), a piece [t0, t1] with ends x0, x1 is probed
 * (o->probe) and halved while its depth is below o->mindepth, or below
 * o->maxdepth while it is not beyond o->box and a probe lies farther
 * than o->tol from the chord x0 x1 (a NaN distance counts as near); a
 * piece that stands gives its probes (o->through) and then x1.  Returns
 * 0, or the first non-zero value of emit, at once.  Cost: at most
 * per * spans * 2^maxdepth pieces, each 1 or 3 evaluations of f (O(p^2)
 * for a curve) and as many maps; recursion depth maxdepth.
 */
int sample_walk(const struct sample_src *f, const struct sample_opts *o,
    sample_emit *emit, void *ctx);

#endif
