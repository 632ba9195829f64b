/*
 * knot.h - exact knot operations on B-spline and NURBS curves: the curve
 * stays the same point set and parametrisation, only its representation
 * changes (The NURBS Book ch. 5).  Rational curves are worked on in
 * homogeneous space (w x, w y, w z, w), where they are B-spline curves.
 */
#ifndef DM_KNOT_H
#define DM_KNOT_H

#include "curve.h"
#include "err.h"

/*
 * Knot refinement (A5.4): out gets c with the nx knots X inserted (X
 * ascending, each strictly inside the domain), n + nx control points.
 * Knot insertion of u r times is X = {u, ..., u}.  The name is copied.
 * -1 with e filled (class input) when X is not ascending, leaves the open
 * domain, or would raise an interior knot's multiplicity above the degree;
 * class memory or limit when out cannot be had.  out is untouched on
 * failure.  O((n + nx) p) time.
 */
int knot_refine(const struct dm_curve *c, const double *X, int nx,
    struct dm_curve *out, struct dm_err *e);

/*
 * Decomposition into Bezier pieces (A5.6, as a refinement): every
 * interior knot raised to multiplicity p, so that control points
 * p k .. p k + p of out are the k-th non-empty span's Bezier points.
 * Errors as knot_refine.  O(n p^2) time.
 */
int knot_bezier(const struct dm_curve *c, struct dm_curve *out, struct dm_err *e);

#endif
