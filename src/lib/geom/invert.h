/*
 * invert.h - point inversion: the curve point closest to a given point.
 */
#ifndef DM_INVERT_H
#define DM_INVERT_H

#include "curve.h"

/*
 * Point inversion: the parameter of the curve point closest to x, by a
 * global coarse search over every knot span and then safeguarded Newton
 * iteration (NURBS Book sec. 6.1) bracketed in the best sample's
 * neighbourhood.  *dist gets the distance (may be NULL).
 */
double curve_invert(const struct dm_curve *c, const double x[3], double *dist);

#endif
