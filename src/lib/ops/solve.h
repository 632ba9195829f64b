/*
 * solve.h - direct manipulation of a B-spline or NURBS curve by energy
 * minimisation (paper secs. 2 and 3).
 *
 * The curve is handled in 4D homogeneous space, P^h_i = (w_i x_i, w_i y_i,
 * w_i z_i, w_i), where a NURBS curve is a B-spline curve (paper eq. 32);
 * a non-rational curve is the case w = 1, whose weight equation holds
 * trivially and is skipped.  Every coordinate minimises 1/2 P^T K P
 * - f^T P under the constraints B P = X, with one matrix and one
 * factorisation for all four coordinates:
 *
 *   penalty (default, paper eqs. 19-28): (K + 2 sum a_k B_k^T B_k) P
 *	= f + 2 sum a_k B_k^T X_k;
 *   exact (-x): Lagrange multipliers, by the Schur complement
 *	S = B H^-1 B^T over banded solves with the augmented matrix
 *	H = K + 2 sum r_k B_k^T B_k (r_k scaled to K), which is what makes
 *	H positive definite although K itself is singular (constants cost
 *	no energy).
 *
 * Each constraint row B_k holds the K-th derivative basis values at T:
 * p + 1 consecutive numbers, so B_k^T B_k stays inside the band.
 *
 * A rational curve's weights come from its point-type constraints alone
 * (point, pin, drag, move, each with its weight W: B w = W, eq. 34).  With only
 * those, x, y and z share w's rows (B P^h = W X).  A tangent or deriv
 * constraint holds in 3D, C^(K)(T) = X, and once w is known that is linear
 * in P^h too (Leibniz's rule on C = P^h / w): a row of p + 1 numbers like
 * the others, in a second system for x, y and z with every constraint.
 * No iteration either way.
 */
#ifndef DM_SOLVE_H
#define DM_SOLVE_H

#include "curve.h"
#include "err.h"
#include "doc.h"

/* Most constraints in exact mode: the Schur complement is a dense m x m. */
#define DM_MAXEXACT	1000

/*
 * The default penalty: a_k = DM_PENALTY * mean(diag K) / |B_k|^2, so that
 * each constraint weighs DM_PENALTY times a control point's stiffness
 * whatever the units, the knot spacing and the derivative order (see
 * man/dmsolve.1 for the measurements behind the choice).
 */
#define DM_PENALTY	1e8

/*
 * A system whose condition estimate exceeds this leaves fewer than two
 * correct digits in its worst direction (condition * 2^-53 > 0.01):
 * refused with a message rather than answered with noise.
 */
#define DM_MAXCOND	1e14

struct solve_opts {
	double alpha, beta;	/* stretching and bending stiffness */
	int alpha_set, beta_set; /* given by the user: checked against a stiffness block */
	double gamma;		/* rest mode's elastic foundation, 0 for none */
	double penalty;		/* -k: the penalty number a; 0 for the default */
	int exact;		/* -x */
	int rest;		/* -r: energy of the displacement D = P - P0 */
	const long *wk;		/* -W K=W: constraint numbers, 1-based */
	const double *wv;	/* and their weights */
	int nw;
	int energies;		/* fill energy_before/after (an O(n p^3) pass each) */
};

/* A constraint as applied, for the output and for -v. */
struct solve_con {
	int order;		/* derivative order, 0 for a point */
	double t;
	double x[3];		/* the target C^(order)(t) */
	double w;		/* rational, order 0: the constraint weight used */
	const struct dm_record *rec;
	double resid;		/* |C^(order)(t) - x| on the output curve */
};

struct solve_report {
	struct solve_con *con;
	int ncon;
	const struct dm_record **force;
	int nforce;
	double energy_before;	/* with opts.energies: 1/2 int alpha |C^h'|^2 + beta |C^h''|^2 */
	double energy_after;	/* over x, y, z and (rational) w */
	double cond;		/* condition estimate of the system */
	double penalty_max;	/* largest penalty number used (penalty mode) */
	int unchanged;		/* rest mode with nothing to do: the input */
};

/*
 * Manipulate c in place under the records rec[0..nrec) (constraints and
 * forces; others are ignored), each already checked against c.  st, when
 * not NULL, is the curve's stiffness block, used instead of computing K
 * (it must match n, p and any alpha/beta the user gave).  On success the
 * report is filled (free it with solve_report_free); on failure -1 with
 * e filled and c unchanged.
 */
int solve_curve(struct dm_curve *c, const struct dm_stiffness *st,
    const struct dm_record *const *rec, int nrec, const struct solve_opts *o,
    struct solve_report *r, struct dm_err *e);
void solve_report_free(struct solve_report *r);

#endif
