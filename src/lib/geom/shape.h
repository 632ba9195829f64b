/*
 * shape.h - what a writer of a CAD format says of an object's shape
 * besides its numbers: its size, and whether it is closed (IGES's PROP
 * flags, STEP's closed_curve and u_closed, v_closed).
 */
#ifndef DM_SHAPE_H
#define DM_SHAPE_H

#include <stddef.h>

#include "curve.h"
#include "surface.h"

/*
 * The largest extent in any axis of the n points P (x, y, z of 4 numbers
 * each, the weight not looked at).  O(n).
 */
double shape_extent(const double *P, size_t n);

/* Whether the curve ends where it begins, to eps.  O(p^2). */
int shape_curve_closed(const struct dm_curve *c, double eps);

/*
 * Whether the surface is closed in u (dir 0) or v (dir 1): the boundary
 * curves at the two ends of that direction have the same Cartesian
 * control points to eps and proportional weights (to 1e-12), and so are
 * the same curve.  O(k p) for k control points across the direction.
 */
int shape_surface_closed(const struct dm_surface *s, int dir, double eps);

/*
 * A plane's unit normal n made the one of its two that the writers
 * choose: the largest component (the first of equals) positive, and no
 * component -0, so that the same plane gives the same numbers.  O(1).
 */
void shape_orient(double n[3]);

/*
 * Whether the n points P (x, y, z of 4 numbers each) lie within eps of
 * the plane through the first with unit normal nrm.  O(n).
 */
int shape_in_plane(const double *P, size_t n, const double nrm[3], double eps);

#endif
