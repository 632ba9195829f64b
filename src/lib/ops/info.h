/*
 * info.h - what dminfo(1) says of an object: the box of its control
 * points, its weights, whether it is closed, its deformation energy (a
 * curve's), and how far each constraint record is from holding on it.
 */
#ifndef DM_INFO_H
#define DM_INFO_H

#include "doc.h"
#include "err.h"
#include "sample.h"

/*
 * How near the ends of a closed object are: within this fraction of the
 * size of its control box (rounding in the evaluation of an unclamped
 * end; a clamped end is its control point, exactly).
 */
#define INFO_CLOSED	1e-12

struct info {
	struct dm_extent box;	/* of the control points' x y z: it holds the object */
	double size;		/* the box's largest side (extent_size) */
	double wmin, wmax;	/* the weights (1 and 1 when not rational) */
	int closed[2];		/* a curve's ends meet (closed[0]); a surface's in u, in v */
	double energy;		/* a curve's, with alpha, beta; NaN for a surface */
};

/*
 * The information on ob.  A curve's energy, stiffness_energy_quad's
 *	U = 1/2 int alpha |C'|^2 + beta |C''|^2 dt
 * over the domain, of the homogeneous curve (w x, w y, w z, w) when it
 * is rational (what dmstiff -e writes and dmsolve minimises).  A curve is
 * closed when C at the two ends of its domain is within INFO_CLOSED of
 * the size; a surface in u when S(u0, v) and S(u1, v) are, at 4 values v
 * a span and the end (in v likewise).  0, or -1 with e filled when memory
 * runs out (a rational curve's homogeneous columns).  O(n p^2) for a
 * curve, O((nu + nv) p q) for a surface.
 */
int info_object(const struct dm_object *ob, double alpha, double beta,
    struct info *inf, struct dm_err *e);

/*
 * How far record r is from holding on curve c, the curve before it:
 * |C^(K)(T) - X| for point (K = 0), tangent (1) and deriv K, the
 * derivative from the span to the right of T (curve_derivs); for drag the
 * distance of the target X from the curve (point inversion); 0 for pin,
 * whose target is the curve's own point; for move |D|, its target being
 * this curve's point plus D; for direction the sine of the angle between
 * C'(T) and the direction, |C' x d| / (|C'| |d|) (1 where C'(T) = 0);
 * NaN for force, which is no
 * constraint.  Weights play no part: the residual is in 3D.  O(p^2), a
 * drag O(n p^2).
 */
double info_residual(const struct dm_record *r, const struct dm_curve *c);

#endif
