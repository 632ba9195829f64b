/*
 * basis.h - knot vectors and B-spline basis functions.
 *
 * Knot vector U of m + 1 = n + p + 1 knots for n basis functions of degree
 * p; the domain is [U[p], U[n]].  Algorithms from Piegl & Tiller, The NURBS
 * Book, 2nd ed. (A2.1-A2.3).
 */
#ifndef DM_BASIS_H
#define DM_BASIS_H

#include "err.h"

/*
 * Check a knot vector for n functions of degree p against the rules of
 * dm(5): non-decreasing, a non-empty domain, no end knot of multiplicity
 * above p + 1, no interior knot above p.  Returns 0 or -1 with e filled
 * (line is the caller's).
 */
int knots_check(int n, int p, const double *U, struct dm_err *e,
    const char *file, long line);

/* Write the clamped uniform knot vector on [0, 1] for n functions, degree p. */
void knots_clamped_uniform(int n, int p, double *U);

/*
 * The binomial coefficient n over k, exact in a double for n <= DM_MAXDEG
 * (the rational derivative formulas, eqs. 4.8 and 4.20, need it).
 */
double binomial(int n, int k);

/*
 * A2.1: the span index s, p <= s <= n - 1, with U[s] <= u < U[s+1] and
 * U[s] < U[s+1].  u at or past U[n] gives the last non-empty span, u at or
 * before U[p] the first, so the ends of the domain are always evaluable.
 */
int find_span(int n, int p, double u, const double *U);

/* A2.2: the p + 1 non-zero basis functions N[s-p..s] at u in span s. */
void basis_funs(int s, double u, int p, const double *U, double *N);

/*
 * A2.3: ders[k * (p + 1) + j] = k-th derivative of N[s-p+j] at u, for
 * k = 0..nd.  Orders above p are zero.  nd <= DM_MAXDEG.
 */
void basis_ders(int s, double u, int p, int nd, const double *U, double *ders);

#endif
