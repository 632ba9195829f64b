/*
 * curve.h - B-spline and NURBS curves and their evaluation.
 */
#ifndef DM_CURVE_H
#define DM_CURVE_H

#include <stddef.h>

#include "err.h"

/*
 * What every object (curve or surface) starts with, in this order, so a
 * document can name any object through one type (model/doc.h): its name
 * (malloc'd and owned by the object, NULL when it has none), the file it
 * was read from (borrowed from the reader's caller, NULL when made in
 * memory) and the line of its first record (0 when made).
 */
struct dm_head {
	char *name;
	const char *file;
	long line;
};

/*
 * A curve C(t) = sum N_i,p(t) w_i P_i / sum N_i,p(t) w_i.  Control points
 * are kept Cartesian, as the format writes them, so that reading and
 * writing gives back the same doubles: P[4*i .. 4*i+3] = x, y, z, w, with
 * w = 1 for a non-rational curve.
 */
struct dm_curve {
	char *name;		/* NULL when the curve has none; owned */
	const char *file;	/* file the curve was read from; borrowed */
	long line;		/* line of the "curve" record, 0 if made */
	int p;			/* degree */
	int n;			/* number of control points */
	double *U;		/* n + p + 1 knots */
	double *P;		/* 4 * n numbers */
	int rational;		/* cp records had a weight */
};

/* Allocate a curve of n points, degree p (knots and points uninitialised). */
int curve_alloc(struct dm_curve *c, int n, int p, struct dm_err *e);
void curve_free(struct dm_curve *c);
/* Deep copy. */
int curve_copy(struct dm_curve *dst, const struct dm_curve *src, struct dm_err *e);

/* The domain [U[p], U[n]]. */
double curve_tmin(const struct dm_curve *c);
double curve_tmax(const struct dm_curve *c);

/* C(t); t outside the domain is clamped to it. */
void curve_point(const struct dm_curve *c, double t, double out[3]);

/*
 * curve_point and curve_derivs for parameters taken in order: *hint is
 * the caller's span hint (find_span_hint, basis.h; any int the first
 * time, then left to these calls).  The same values as without the hint;
 * O(p^2) per call while t stays in the hinted span or the next, instead
 * of O(p^2 + log n).
 */
void curve_point_at(const struct dm_curve *c, double t, int *hint, double out[3]);
void curve_derivs_at(const struct dm_curve *c, double t, int d, int *hint, double *out);

/*
 * curve_point_at at n parameters t[0..n) into out[3 i .. 3 i + 2]: the
 * same bits, point by point, as n calls, with the loop's set-up paid
 * once and the cubic's basis (A2.2) written out, its divisions of
 * consecutive points free to overlap.  O(n p^2) while the parameters
 * stay in the hinted span or the next.
 */
void curve_points_at(const struct dm_curve *c, const double *t, int n, int *hint,
    double *out);

/*
 * C and its derivatives up to order d (d <= DM_MAXDEG): out[3*k .. 3*k+2]
 * is the k-th derivative.  A3.2 for non-rational, A4.2 for rational curves.
 * No allocation.
 */
void curve_derivs(const struct dm_curve *c, double t, int d, double *out);

/*
 * The same, of the polynomial (or rational) piece of span s, p <= s < n:
 * at a knot t = U[s+1] it gives the left-hand derivatives, which
 * curve_derivs (taking the span to the right) does not.
 */
void curve_derivs_in_span(const struct dm_curve *c, int s, double t, int d, double *out);

/* The weight function w(t) = sum N_i(t) w_i (1 for a non-rational curve). */
double curve_weight(const struct dm_curve *c, double t);

/*
 * Whether curve_point (d = 0) and curve_derivs up to order d are proven
 * finite at every t: 1 when the control points, the weights and the
 * basis bounds (basis_bounds, basis.h) bound every value those compute
 * below DBL_MAX / 64, 0 when they do not prove it (a value may still be
 * finite).  Lets a writer stream its output with no dry run.  O(n + d^2).
 */
int curve_bounded(const struct dm_curve *c, int d);

/*
 * For curve_bounded and surface_bounded: the largest |coordinate| (maxp)
 * and weight (maxw), the least weight (minw) of n points x y z w; 0 when
 * maxp and maxw are at most lim and minw at least 1024 DBL_MIN, -1 else.
 * O(n).
 */
int points_limits(const double *P, size_t n, double lim, double *maxp, double *maxw,
    double *minw);

#endif
