/*
 * refbasis.h - an independent reference for the B-spline basis, for the
 * unit tests: the Cox-de Boor recursion on the full knot vector (The NURBS
 * Book eq. 2.5) and its derivative recurrence (eq. 2.9, applied k times),
 * a table over all functions and degrees rather than per span as A2.2 and
 * A2.3 do it.  Slow (O(k p m) per parameter) and simple on purpose.
 * Also the random knot vectors the tests evaluate on (make_knots).
 */
#ifndef DM_REFBASIS_H
#define DM_REFBASIS_H

#include "dmlimits.h"
#include "tap.h"

#define REF_MAXKNOTS 80

static double
ref_quot(double a, double b)
{
	return b == 0.0 ? 0.0 : a / b;
}

/*
 * The span by a linear scan: the last non-empty span [U_i, U_i+1), p <= i
 * <= n - 1, that starts at or before u (the first one when u is before
 * the domain), so the right end of the domain belongs to the last span.
 */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static int
ref_span(int n, int p, double u, const double *U)
{
	int i, s = -1;

	for (i = p; i <= n - 1; i++)
		if (U[i] < U[i + 1] && (U[i] <= u || s < 0))
			s = i;
	return s;
}

/*
 * out[k * n + i] = d^k/du^k N_{i,p}(u) for i = 0..n-1, k = 0..kmax
 * (n + p + 1 <= REF_MAXKNOTS, kmax <= DM_MAXDEG).  N_{i,0} is 1 on the
 * span ref_span gives, then
 *   N_{i,j} = (u-u_i)/(u_{i+j}-u_i) N_{i,j-1} + (u_{i+j+1}-u)/(u_{i+j+1}-u_{i+1}) N_{i+1,j-1}
 *   N^(k)_{i,j} = j (N^(k-1)_{i,j-1}/(u_{i+j}-u_i) - N^(k-1)_{i+1,j-1}/(u_{i+j+1}-u_{i+1}))
 * with 0/0 := 0.  ref_ders_span takes the span s instead: the polynomial
 * pieces of span s continued to u (at u = U[s+1], the limits from the left).
 */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static void
ref_ders_span(int n, int p, int kmax, double u, const double *U, int s, double *out)
{
	static double D[DM_MAXDEG + 1][DM_MAXDEG + 1][REF_MAXKNOTS];
	int m = n + p, i, j, k;

	/*
	 * Every entry read below is written first, but for the derivatives
	 * of the degree 0 functions, which are zero.
	 */
	for (i = 0; i < m; i++) {
		D[0][0][i] = i == s;
		for (k = 1; k <= kmax; k++)
			D[k][0][i] = 0;
	}
	for (j = 1; j <= p; j++)
		for (i = 0; i + j < m; i++)
			D[0][j][i] = ref_quot(u - U[i], U[i + j] - U[i]) * D[0][j - 1][i] +
			    ref_quot(U[i + j + 1] - u, U[i + j + 1] - U[i + 1]) * D[0][j - 1][i + 1];
	for (k = 1; k <= kmax; k++)
		for (j = 1; j <= p; j++)
			for (i = 0; i + j < m; i++)
				D[k][j][i] = j * (ref_quot(D[k - 1][j - 1][i], U[i + j] - U[i]) -
				    ref_quot(D[k - 1][j - 1][i + 1], U[i + j + 1] - U[i + 1]));
	for (k = 0; k <= kmax; k++)
		for (i = 0; i < n; i++)
			out[k * n + i] = D[k][p][i];
}

#if defined(__GNUC__)
__attribute__((unused))
#endif
static void
ref_ders(int n, int p, int kmax, double u, const double *U, double *out)
{
	ref_ders_span(n, p, kmax, u, U, ref_span(n, p, u, U), out);
}

enum kind { CLAMPED, UNCLAMPED, REPEATED, MIXED };
#if defined(__GNUC__)
__attribute__((unused))
#endif
static const char *kind_name[] = { "clamped", "unclamped", "repeated interior", "mixed ends" };

/*
 * A random knot vector of n + p + 1 knots for degree p: clamped (ends of
 * multiplicity p + 1), unclamped (all distinct), with repeated interior
 * knots (multiplicity up to p), or ends of multiplicity below p + 1.
 */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static void
make_knots(enum kind kind, int n, int p, double *U)
{
	int m = n + p, i, j, mult, endmult;
	double a = rnd_in(-3, 3), len = rnd_in(0.5, 10), x;

	if (kind == UNCLAMPED) {
		x = a;
		for (i = 0; i <= m; i++) {
			U[i] = x;
			x += rnd_in(0.05, 1.0) * len;
		}
		return;
	}
	endmult = kind == MIXED ? rnd_int(1, p + 1) : p + 1;
	/* the ends: knots 0..p and n..m, clamped to the end value as asked */
	for (i = 0; i <= p; i++) {
		U[p - i] = i < endmult ? a : a - (i - endmult + 1) * 0.3;
		U[n + i] = i < endmult ? a + len : a + len + (i - endmult + 1) * 0.3;
	}
	/* interior knots n - p - 1 of them, sorted, in runs */
	x = a;
	for (i = p + 1; i < n; i = j) {
		x += (a + len - x) * rnd_in(0.05, 0.5);
		mult = kind == REPEATED ? rnd_int(1, p) : 1;
		for (j = i; j < n && j < i + mult; j++)
			U[j] = x;
	}
}

#endif
