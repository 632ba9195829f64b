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
 * For a routine inlined with its degree and order as constants: forced
 * inline, and its loops unrolled (GCC and Clang; elsewhere plain loops).
 * Unrolling changes no operation and no order: the same bits.
 */
#if defined(__GNUC__)
#define DM_UNROLL _Pragma("GCC unroll 8")
#define DM_INLINE __attribute__((always_inline)) inline
#else
#define DM_UNROLL
#define DM_INLINE inline
#endif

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
 * (the rational derivative formulas, eqs. 4.8 and 4.20, need it): a table
 * look-up there, O(1); O(k) beyond.
 */
double binomial(int n, int k);

/*
 * A2.1: the span index s, p <= s <= n - 1, with U[s] <= u < U[s+1] and
 * U[s] < U[s+1].  u at or past U[n] gives the last non-empty span, u at or
 * before U[p] the first, so the ends of the domain are always evaluable.
 */
int find_span(int n, int p, double u, const double *U);

/*
 * find_span for samples taken in order: *hint, the span a call returned
 * before (any value the first time), and the span after it are tried
 * before the binary search, and *hint is set to the span returned.  The
 * same span as find_span for every u and every hint; O(1) when u is in
 * the hinted span or the next, O(log n) else.  The hint is the caller's
 * (no state is kept here): evaluations of several curves may interleave.
 */
int find_span_hint(int n, int p, double u, const double *U, int *hint);

/* A2.2: the p + 1 non-zero basis functions N[s-p..s] at u in span s. */
void basis_funs(int s, double u, int p, const double *U, double *N);

/*
 * basis_funs for p = 3 written out, inline: the loop's operations on the
 * same operands in the same order (so the same bits; tests/unit/
 * test_block.c holds it to the loop), with no loop bounds to test and,
 * inlined into a caller whose N is local, no N, left or right in memory.
 * The cubic is most of what the tools evaluate.  O(1).
 */
static inline void
basis_funs3(int s, double u, const double *U, double *N)
{
	double l1, l2, l3, r1, r2, r3, n0, n1, n2, t, sv;

	l1 = u - U[s];
	r1 = U[s + 1] - u;
	t = 1.0 / (r1 + l1);	/* N[0] = 1 over the first divisor */
	n0 = 0.0 + r1 * t;	/* saved starts at 0: 0 + -0 is +0 */
	n1 = l1 * t;
	l2 = u - U[s - 1];
	r2 = U[s + 2] - u;
	t = n0 / (r1 + l2);
	n0 = 0.0 + r1 * t;
	sv = l2 * t;
	t = n1 / (r2 + l1);
	n1 = sv + r2 * t;
	n2 = l1 * t;
	l3 = u - U[s - 2];
	r3 = U[s + 3] - u;
	t = n0 / (r1 + l3);
	N[0] = 0.0 + r1 * t;
	sv = l3 * t;
	t = n1 / (r2 + l2);
	N[1] = sv + r2 * t;
	sv = l2 * t;
	t = n2 / (r3 + l1);
	N[2] = sv + r3 * t;
	N[3] = l1 * t;
}

/*
 * A2.3: ders[k * (p + 1) + j] = k-th derivative of N[s-p+j] at u, for
 * k = 0..nd.  Orders above p are zero.  nd <= DM_MAXDEG.
 */
void basis_ders(int s, double u, int p, int nd, const double *U, double *ders);

/*
 * Bounds on A2.2 and A2.3 over the whole domain of the knots U of n
 * functions of degree p: B[k], k = 0..nd, is at least |N^(k)_j(u)| for
 * every u in [U[p], U[n]] and every j, and at least every value computed
 * on the way to it for k >= 1; those of order 0 are below DBL_MAX / 64.
 * B[k] is inf when no such bound below DBL_MAX / 64 is found (a span so
 * short that 1 / span overflows): then nothing is proven, not that a
 * value overflows.  Orders above p are zero (B[k] = 0).  O(n + nd).
 */
void basis_bounds(int n, int p, int nd, const double *U, double *B);

#endif
