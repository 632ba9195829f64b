/*
 * reduce.h - fewer control points for curves and surfaces, with the
 * deviation that costs bounded and measured: what dmreduce does.
 *
 * Three ways, a direction at a time (a curve has one; a surface u, the
 * points of each section, and v, the sections), all keeping the domain
 * and, but for the naive way, the parametrisation:
 *
 *   to N control points: knots chosen by knot removal (A5.8: the N the
 *   greedy removal keeps at the smallest tolerance that leaves no more
 *   than N, made up to N with knots it removed), then the control points
 *   of the least-squares fit to the whole input, ends kept: the
 *   continuous L2 projection, integrated exactly by Gauss-Legendre on
 *   every span of the input;
 *
 *   within TOL: the fewest control points that knot removal within TOL
 *   keeps, or, fewer, the projection on the knots of a removal at a
 *   larger tolerance, searched, whose bound stays within TOL;
 *
 *   naive (the designer's reduction by hand): N of the input's node
 *   points C(xi_i) at its Greville abscissae, evenly spread with both
 *   ends, interpolated at their parameters (A9.1, knots by eq. 9.8).
 *
 * The bound of each is hs_deviation's: no point of the input is farther
 * than it from the output's point of the same parameter, anywhere.
 */
#ifndef DM_REDUCE_H
#define DM_REDUCE_H

#include "doc.h"
#include "err.h"

/* What was done to one object, for the -v report. */
struct reduce_report {
	const struct dm_object *in, *out;
	int nu, nv, ru, rv;	/* net before and after (a curve: n and 1) */
	double bound;		/* the deviation's bound, both directions summed */
};
typedef void reduce_reporter(void *arg, const struct reduce_report *r);

/*
 * The target, in every direction of dirs (bit 1 u, bit 2 v; a curve
 * ignores it): n control points; or, n 0, share per cent of them,
 * rounded to the nearest, halves up (29 at 67% is 19, at 50% 15), at
 * least p + 1; or, tol > 0, the fewest within tol, a surface spending
 * it in u first and what is left in v.  naive: the naive way.
 */
struct reduce_opts {
	long n;
	double share;
	double tol;
	int dirs;
	int naive;
	reduce_reporter *report;	/* called after each object; NULL: none */
	void *arg;
};

/*
 * The dm_transform (doc.h) of dmreduce with the struct reduce_opts opts.
 * A curve keeps its records (the parametrisation is kept); a stiffness
 * block is kept only when the curve is unchanged.  Errors, named by the
 * object's file and line: n above the control points there are, a
 * rational result with a weight <= 0 (the naive way and projection can
 * make one), a projection that cannot be solved accurately, loose
 * records, memory.  Cost a direction, n control points, k the points of
 * the other direction (1 for a curve): O(n p^2 k) a fit or bound, times
 * the O(log n) tries of the removal's tolerance search.
 */
dm_transform reduce_doc;

/* The deviation of out from in measured by point inversion (dmreduce -v). */
struct reduce_dev {
	long m;			/* points of the input sampled */
	double max, rms;	/* their distances from out */
	long mrec;		/* point and pin records of the input */
	double rmax, rrms;	/* their targets' distances from out */
};

/*
 * How far the object out lies from in (the same kind, domain and nearly
 * the same parametrisation, as reduce_doc makes them): REDUCE_SAMPLES
 * points on every span of in (every patch: that many squared), each
 * projected onto out by point inversion started at its own parameter
 * (curve_invert_spans over the FIT_NEAR spans about it;
 * surface_invert_near); and a curve's point and pin records' targets
 * the same way.  No allocation, no failure.  O(spans of in *
 * REDUCE_SAMPLES p^2) for a curve, O(patches * REDUCE_SAMPLES^2 p q) times
 * a few Newton steps for a surface.
 */
#define REDUCE_SAMPLES 50
void reduce_measure(const struct dm_object *in, const struct dm_object *out,
    struct reduce_dev *d);

#endif
