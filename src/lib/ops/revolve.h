/*
 * revolve.h - the exact NURBS surface of revolution of a curve (The NURBS
 * Book, sec. 8.5, A8.1).
 */
#ifndef DM_REVOLVE_H
#define DM_REVOLVE_H

#include "curve.h"
#include "doc.h"
#include "err.h"
#include "surface.h"

/*
 * Sweep c about the axis through point o with direction d (any length but
 * zero) through degrees in (0, 360], counter-clockwise seen from the tip
 * of d.  s gets the profile in u (c's degree and knots) and rational
 * quadratic circular arcs of at most 90 degrees each in v, on [0, 1]:
 * S(u, v) is C(u) rotated by an angle that grows from 0 to degrees, so
 * every point keeps its profile point's distance from the axis and its
 * height along it.  A profile point on the axis gives a pole; a profile
 * that crosses the axis is allowed (the surface then passes through the
 * axis, and a full turn covers itself).  The name is copied.  -1 with e
 * filled for a zero or non-finite axis, an angle out of range, or no
 * memory.
 */
int revolve_curve(const struct dm_curve *c, const double o[3], const double d[3],
    double degrees, struct dm_surface *s, struct dm_err *e);

/* 0, or -1 with e filled when revolve_curve would refuse o, d, degrees. */
int revolve_check(const double o[3], const double d[3], double degrees,
    struct dm_err *e);

/* The axis and the angle of a revolution, as revolve_curve takes them. */
struct revolve_opts {
	double o[3], d[3], degrees;
};

/*
 * The dm_transform (doc.h) of dmrevolve: every curve of in revolved by
 * revolve_curve with the struct revolve_opts opts; see sweep_doc.
 */
dm_transform revolve_doc;

#endif
