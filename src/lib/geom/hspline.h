/*
 * hspline.h - the working form of the knot operations (knot.c, elevate.c,
 * remove.c, knotsurf.c): a B-spline in homogeneous space whose control
 * "points" are blocks of k four-dimensional points (w x, w y, w z, w).
 * A curve is one with k = 1; a surface, in the direction u, is the curve
 * in u whose point i is row i of the net (k = nv), and in v the same of
 * the transposed net.  Every operation of ch. 5 is linear in the control
 * points with coefficients from the knots alone, so doing it on a block
 * does it on each row's curve at once: one code for curves and surfaces.
 */
#ifndef DM_HSPLINE_H
#define DM_HSPLINE_H

#include "curve.h"
#include "err.h"
#include "surface.h"

struct hspline {
	int p, n, k;		/* degree, control points, 4D points a block */
	double *U;		/* n + p + 1 knots */
	double *P;		/* n * 4k numbers, homogeneous */
	int rational;		/* else every w is 1 and distances are 3D */
	const char *file;	/* for messages: the object's; borrowed */
	long line;
};

/* Its dimension: the numbers of one control point (block). */
#define HS_DIM(h) (4 * (h)->k)

/*
 * Allocate n blocks of degree p like t (k, rational, file, line): -1 with
 * e filled (class limit past DM_MAXCP 4D points or DM_MAXDEG, memory).
 */
int hs_alloc(struct hspline *h, int n, int p, const struct hspline *t, struct dm_err *e);
void hs_free(struct hspline *h);

/* The homogeneous form of c (k = 1), or of s in u (dir 0) or v (dir 1).  O(size). */
int hs_from_curve(const struct dm_curve *c, struct hspline *h, struct dm_err *e);
int hs_from_surface(const struct dm_surface *s, int dir, struct hspline *h,
    struct dm_err *e);

/*
 * Back to Cartesian: out gets h as a curve (k must be 1), or as the
 * surface that replaces like's knots and net in direction dir, with the
 * name of like copied.  A non-rational object keeps w = 1 exactly.  -1
 * with e filled (memory, or class numeric when a weight is not positive
 * or a number not finite).  O(size).
 */
int hs_to_curve(const struct hspline *h, const struct dm_curve *like,
    struct dm_curve *out, struct dm_err *e);
int hs_to_surface(const struct hspline *h, int dir, const struct dm_surface *like,
    struct dm_surface *out, struct dm_err *e);

/* A5.4 refinement with X (checked by the caller: knot_check_insert).  O((n + nx) p k). */
int hs_refine(const struct hspline *h, const double *X, int nx, struct hspline *out,
    struct dm_err *e);

/*
 * out gets h with both ends clamped (the domain's end knots at
 * multiplicity p + 1, by A5.1 insertion; the control points outside
 * dropped): the same curve on the domain.  A clamped h is copied.
 * O((n + p^2) k).
 */
int hs_clamp(const struct hspline *h, struct hspline *out, struct dm_err *e);

/* A5.9: out gets h (clamped by hs_clamp first) raised by t degrees.  O(n p t k). */
int hs_elevate(const struct hspline *h, int t, struct hspline *out, struct dm_err *e);

/*
 * Removal within a budget (remove.c, A5.8 a removal at a time): the knot
 * u of h, up to num times, or (u NAN) every interior knot left to right,
 * each as often as it goes, while the sum of the removals' bounds of the
 * Cartesian deviation stays within tol.  h is changed in place (n and
 * the knots shrink); *removed and *spent get the count and that sum.
 * -1 with e filled only for a u that is no interior knot.  O(n p k) plus
 * O(p k) for each removal tried.
 */
int hs_remove(struct hspline *h, double u, int num, double tol, int *removed,
    double *spent, struct dm_err *e);

/*
 * The distance of the blocks a and b (HS_DIM numbers each): the largest
 * over their k points, in 4D when rational, else in 3D (w is 1).  O(k).
 */
double hs_block_dist(const double *a, const double *b, int k, int rational);

/*
 * The blocks' own spline, for a surface's rows (or columns): each block
 * of k points is a B-spline of degree p on the k + p + 1 knots U.
 */
struct hs_cross {
	const double *U;
	int p;
};

/*
 * A bound of how far b lies from a at the same parameter, over the whole
 * domain: both (same degree, k, rationality and domain, both clamped) are
 * refined (A5.4) to the union of their knots, where the difference is one
 * spline whose control points are the differences of theirs, so its
 * largest point bounds it everywhere (convex hull).  Refined further by r
 * knots inside each span, in the blocks' own direction too when cross is
 * not NULL (a surface, whose rows' control points bound it), the control
 * points close in on the difference, the bound's excess shrinking as
 * 1/(r + 1)^2.  A rational pair's bound is taken window by window (the
 * points in the support of one span, or patch): with c the mean of a's
 * points there, |C - C'| <= (|D_xyz - D_w c| + |D_w| |C - c|) / w', D the
 * homogeneous difference, each part bounded by the window's points (the
 * book's eq. 5.30 made rigorous and local).  *bound gets it (INFINITY
 * when a weight of b is not positive).  -1 with e filled: memory, limit.
 * O((na + nb) (r + 1)^2 p q k) time, three refined nets' memory when
 * rational, one else.
 */
int hs_deviation(const struct hspline *a, const struct hspline *b, const struct hs_cross *cross,
    int r, double *bound, struct dm_err *e);

#endif
