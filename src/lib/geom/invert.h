/*
 * invert.h - point inversion: the curve or surface point closest to a
 * given point.
 */
#ifndef DM_INVERT_H
#define DM_INVERT_H

#include "curve.h"
#include "surface.h"

/*
 * Point inversion: the parameter of the curve point closest to x, by a
 * global coarse search over every knot span and then safeguarded Newton
 * iteration (NURBS Book sec. 6.1) bracketed in the best sample's
 * neighbourhood.  *dist gets the distance (may be NULL).
 */
double curve_invert(const struct dm_curve *c, const double x[3], double *dist);

/*
 * The same search over the knot spans s0 .. s1 only (clipped to p .. n - 1;
 * the domain's start when none is left): the nearest point of that
 * stretch of the curve, in O((s1 - s0 + 1) p^2) rather than O(n p^2), for
 * a caller that knows where to look (a data point near its parameter).
 */
double curve_invert_spans(const struct dm_curve *c, const double x[3], int s0, int s1,
    double *dist);

/*
 * How far the m points Q (3 numbers each) lie from the curve: each
 * point's distance by point inversion over the 2 w + 1 knot spans about
 * its parameter t[k] (w >= p keeps the nearest point when the curve does
 * not come back near itself), the largest into *max and the root mean
 * square into *rms.  O(m w p^2), no allocation.
 */
void curve_distances(const struct dm_curve *c, const double *Q, const double *t, long m,
    int w, double *max, double *rms);

/*
 * The same for a surface: (*u, *v) of the surface point closest to x, by
 * a grid of samples on every patch (pair of non-empty knot spans), then
 * Newton's method on the two-variable problem (sec. 6.1, eq. 6.6),
 * projected onto the patch and damped so the distance falls at every
 * step; both parameters stay in the domain, and of two points equally
 * near the one of smaller (u, v) is taken.  *dist gets the distance (may
 * be NULL).  0, or -1 when no distance is finite (coordinates near the
 * largest double).  O(patches * (p + 1)(q + 1) evaluations).
 */
int surface_invert(const struct dm_surface *s, const double x[3], double *u,
    double *v, double *dist);

/*
 * The nearest surface point to x near a point of the surface known to be
 * close, (u0, v0): the projected, damped Newton iteration of
 * surface_invert from there, over the whole domain, without the global
 * search; for a caller that knows where to look (a point of another
 * surface of nearly the same parametrisation).  The distance falls at
 * every step, so the answer is never farther than S(u0, v0).  *dist may
 * be NULL.  O(p q) an iteration, a few iterations from a close start.
 */
void surface_invert_near(const struct dm_surface *s, const double x[3], double u0,
    double v0, double *u, double *v, double *dist);

#endif
