/*
 * basis.c - knot vectors and B-spline basis functions (The NURBS Book,
 * A2.1 FindSpan, A2.2 BasisFuns, A2.3 DersBasisFuns).
 */
#include <float.h>
#include <math.h>

#include "basis.h"
#include "dmlimits.h"
#include "num.h"

int
knots_check(int n, int p, const double *U, struct dm_err *e,
    const char *file, long line)
{
	int m = n + p, i, j;

	for (i = 0; i < m; i++) {
		if (U[i + 1] < U[i])
			return dm_errf(e, file, line,
			    "knots decrease: knot %d is %s, knot %d is %s",
			    i, num_text(U[i]).s, i + 1, num_text(U[i + 1]).s);
	}
	if (!(U[p] < U[n]))
		return dm_errf(e, file, line,
		    "empty domain: knots %d and %d are both %s", p, n, num_text(U[p]).s);
	/*
	 * A2.2 and A2.3 divide by differences of knots: one that overflows
	 * (knots from -1e308 to 1e308) makes every basis value nan.
	 */
	if (!isfinite(U[m] - U[0]))
		return dm_errf(e, file, line,
		    "knots span %s to %s, a length above the largest double",
		    num_text(U[0]).s, num_text(U[m]).s);
	for (i = 0; i <= m; i = j) {
		int mult, interior;

		for (j = i; j <= m && U[j] == U[i]; j++)
			;
		mult = j - i;
		/* a run reaching into the domain's inside is interior */
		interior = U[i] > U[p] && U[i] < U[n];
		if (interior && mult > p)
			return dm_errf(e, file, line,
			    "interior knot %s has multiplicity %d, above the degree %d",
			    num_text(U[i]).s, mult, p);
		if (mult > p + 1)
			return dm_errf(e, file, line,
			    "knot %s has multiplicity %d, above degree + 1 = %d",
			    num_text(U[i]).s, mult, p + 1);
	}
	return 0;
}

void
knots_clamped_uniform(int n, int p, double *U)
{
	int i, spans = n - p;

	for (i = 0; i <= p; i++) {
		U[i] = 0.0;
		U[n + i] = 1.0;
	}
	for (i = 1; i < spans; i++)
		U[p + i] = (double)i / spans;
}

/*
 * Pascal's triangle to n = DM_MAXDEG, row n from n (n + 1) / 2: the
 * rational derivatives (A4.2, A4.4) take a few at every point, and the
 * loop below divides for each.  The same values: both are exact.
 */
static const double PASCAL[] = {
	1,
	1, 1,
	1, 2, 1,
	1, 3, 3, 1,
	1, 4, 6, 4, 1,
	1, 5, 10, 10, 5, 1,
	1, 6, 15, 20, 15, 6, 1,
	1, 7, 21, 35, 35, 21, 7, 1,
	1, 8, 28, 56, 70, 56, 28, 8, 1,
	1, 9, 36, 84, 126, 126, 84, 36, 9, 1,
	1, 10, 45, 120, 210, 252, 210, 120, 45, 10, 1,
	1, 11, 55, 165, 330, 462, 462, 330, 165, 55, 11, 1,
	1, 12, 66, 220, 495, 792, 924, 792, 495, 220, 66, 12, 1,
	1, 13, 78, 286, 715, 1287, 1716, 1716, 1287, 715, 286, 78, 13, 1,
	1, 14, 91, 364, 1001, 2002, 3003, 3432, 3003, 2002, 1001, 364, 91,
	    14, 1,
	1, 15, 105, 455, 1365, 3003, 5005, 6435, 6435, 5005, 3003, 1365, 455,
	    105, 15, 1,
	1, 16, 120, 560, 1820, 4368, 8008, 11440, 12870, 11440, 8008, 4368,
	    1820, 560, 120, 16, 1,
	1, 17, 136, 680, 2380, 6188, 12376, 19448, 24310, 24310, 19448,
	    12376, 6188, 2380, 680, 136, 17, 1,
	1, 18, 153, 816, 3060, 8568, 18564, 31824, 43758, 48620, 43758,
	    31824, 18564, 8568, 3060, 816, 153, 18, 1,
	1, 19, 171, 969, 3876, 11628, 27132, 50388, 75582, 92378, 92378,
	    75582, 50388, 27132, 11628, 3876, 969, 171, 19, 1,
	1, 20, 190, 1140, 4845, 15504, 38760, 77520, 125970, 167960, 184756,
	    167960, 125970, 77520, 38760, 15504, 4845, 1140, 190, 20, 1,
	1, 21, 210, 1330, 5985, 20349, 54264, 116280, 203490, 293930, 352716,
	    352716, 293930, 203490, 116280, 54264, 20349, 5985, 1330, 210,
	    21, 1,
	1, 22, 231, 1540, 7315, 26334, 74613, 170544, 319770, 497420, 646646,
	    705432, 646646, 497420, 319770, 170544, 74613, 26334, 7315, 1540,
	    231, 22, 1,
	1, 23, 253, 1771, 8855, 33649, 100947, 245157, 490314, 817190,
	    1144066, 1352078, 1352078, 1144066, 817190, 490314, 245157,
	    100947, 33649, 8855, 1771, 253, 23, 1,
	1, 24, 276, 2024, 10626, 42504, 134596, 346104, 735471, 1307504,
	    1961256, 2496144, 2704156, 2496144, 1961256, 1307504, 735471,
	    346104, 134596, 42504, 10626, 2024, 276, 24, 1,
};
_Static_assert(sizeof PASCAL / sizeof PASCAL[0] == (DM_MAXDEG + 1) * (DM_MAXDEG + 2) / 2,
    "PASCAL holds the rows to DM_MAXDEG");

double
binomial(int n, int k)
{
	double b = 1;
	int i;

	if (n >= 0 && n <= DM_MAXDEG && k >= 0 && k <= n)
		return PASCAL[n * (n + 1) / 2 + k];
	/* each partial product is itself a binomial coefficient: exact */
	for (i = 1; i <= k; i++)
		b = b * (n - k + i) / i;
	return b;
}

int
find_span(int n, int p, double u, const double *U)
{
	int lo = p, hi = n, mid;

	/* The ends: the first and the last non-empty span of the domain. */
	if (u >= U[n]) {
		for (mid = n - 1; mid > p && !(U[mid] < U[mid + 1]); mid--)
			;
		return mid;
	}
	if (u <= U[p]) {
		for (mid = p; mid < n - 1 && !(U[mid] < U[mid + 1]); mid++)
			;
		return mid;
	}
	/* Binary search for U[lo] <= u < U[hi] with hi = lo + 1 (A2.1). */
	while (hi - lo > 1) {
		mid = lo + (hi - lo) / 2;
		if (u < U[mid])
			hi = mid;
		else
			lo = mid;
	}
	return lo;
}

int
find_span_hint(int n, int p, double u, const double *U, int *hint)
{
	int s = *hint;

	/*
	 * U[s] <= u < U[s+1] names one span only (the knots do not
	 * decrease), the one the binary search finds; at or before U[p] it
	 * is also find_span's first non-empty span.  u at or past U[n], or
	 * nan, passes neither test and takes find_span's own ends.
	 */
	if (s >= p && s < n && U[s] <= u && u < U[s + 1])
		return s;
	if (s >= p && s < n - 1 && U[s + 1] <= u && u < U[s + 2])
		return *hint = s + 1;
	return *hint = find_span(n, p, u, U);
}

void
basis_funs(int s, double u, int p, const double *U, double *N)
{
	double left[DM_MAXDEG + 1], right[DM_MAXDEG + 1], saved, temp;
	int j, r;

	if (p == 3) {
		basis_funs3(s, u, U, N);
		return;
	}
	N[0] = 1.0;
	for (j = 1; j <= p; j++) {
		left[j] = u - U[s + 1 - j];
		right[j] = U[s + j] - u;
		saved = 0.0;
		for (r = 0; r < j; r++) {
			temp = N[r] / (right[r + 1] + left[j - r]);
			N[r] = saved + right[r + 1] * temp;
			saved = left[j - r] * temp;
		}
		N[j] = saved;
	}
}

/*
 * A2.3's body for basis_ders, which inlines it with the degree and the
 * order of the commonest calls as constants: the compiler then unrolls
 * its loops (DM_UNROLL) into straight code for them.  The operations and
 * their order are those written here, whatever is unrolled, so the bits
 * are the same for every call (tests/unit/test_block.c holds them to a
 * copy of the loops).  The cubic's first and second derivatives took
 * 115 ns a point through the loops, 53 ns unrolled.
 */
static DM_INLINE void
ders_p(int s, double u, int p, int nd, const double *U, double *ders)
{
	double ndu[DM_MAXDEG + 1][DM_MAXDEG + 1], a[2][DM_MAXDEG + 1];
	double left[DM_MAXDEG + 1], right[DM_MAXDEG + 1], saved, temp, d;
	int j, r, k, s1, s2, rk, pk, j1, j2, kmax = nd < p ? nd : p;

	/* ndu: the basis functions (upper triangle) and knot differences. */
	ndu[0][0] = 1.0;
	DM_UNROLL for (j = 1; j <= p; j++) {
		left[j] = u - U[s + 1 - j];
		right[j] = U[s + j] - u;
		saved = 0.0;
		DM_UNROLL for (r = 0; r < j; r++) {
			ndu[j][r] = right[r + 1] + left[j - r];
			temp = ndu[r][j - 1] / ndu[j][r];
			ndu[r][j] = saved + right[r + 1] * temp;
			saved = left[j - r] * temp;
		}
		ndu[j][j] = saved;
	}
	DM_UNROLL for (j = 0; j <= p; j++)
		ders[j] = ndu[j][p];
	DM_UNROLL for (r = 0; r <= p; r++) {
		s1 = 0;
		s2 = 1;
		a[0][0] = 1.0;
		DM_UNROLL for (k = 1; k <= kmax; k++) {
			d = 0.0;
			rk = r - k;
			pk = p - k;
			if (r >= k) {
				a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
				d = a[s2][0] * ndu[rk][pk];
			}
			j1 = rk >= -1 ? 1 : -rk;
			j2 = r - 1 <= pk ? k - 1 : p - r;
			DM_UNROLL for (j = j1; j <= j2; j++) {
				a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
				d += a[s2][j] * ndu[rk + j][pk];
			}
			if (r <= pk) {
				a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
				d += a[s2][k] * ndu[r][pk];
			}
			ders[k * (p + 1) + r] = d;
			j = s1;
			s1 = s2;
			s2 = j;
		}
	}
	/* Multiply by p!/(p-k)! (eq. 2.10), kept in a double: 24! overflows int. */
	d = p;
	DM_UNROLL for (k = 1; k <= kmax; k++) {
		DM_UNROLL for (j = 0; j <= p; j++)
			ders[k * (p + 1) + j] *= d;
		d *= p - k;
	}
	DM_UNROLL for (k = kmax + 1; k <= nd; k++)
		DM_UNROLL for (j = 0; j <= p; j++)
			ders[k * (p + 1) + j] = 0.0;
}

void
basis_ders(int s, double u, int p, int nd, const double *U, double *ders)
{
	/* dmeval -d 1 and -d 2 on cubics, the normals of surfaces of degrees 3 and 2 */
	if (p == 3 && nd == 1)
		ders_p(s, u, 3, 1, U, ders);
	else if (p == 3 && nd == 2)
		ders_p(s, u, 3, 2, U, ders);
	else if (p == 2 && nd == 1)
		ders_p(s, u, 2, 1, U, ders);
	else if (p == 2 && nd == 2)
		ders_p(s, u, 2, 2, U, ders);
	else
		ders_p(s, u, p, nd, U, ders);
}

/*
 * The bound of basis_bounds.  Every divisor of A2.2 and A2.3 is a sum
 * right + left = U[s+r+1] - U[s+r+1-j] over j >= 1 consecutive knot
 * intervals, the span s among them, each term rounded once: at least
 * h (1 - 2^-52) > h / 2, h the shortest non-empty span of the domain.
 * The basis values of every degree lie in [0, 1] up to rounding (so
 * below 2), a quotient of A2.2 below 2 / (h / 2) = 4 / h; A2.3's a[k]
 * grow by at most 2 / (h / 2) an order, |a[k]| <= (4 / h)^k, and the k-th
 * derivative sums k + 1 products a ndu before the factor p! / (p - k)!
 * <= p^k: |N^(k)| <= 2 (k + 1) (4 p / h)^k, which bounds the values
 * on the way too.  Each bound is doubled once more for the rounding of
 * this computation itself.
 */
void
basis_bounds(int n, int p, int nd, const double *U, double *B)
{
	double h = INFINITY, lim = DBL_MAX / 64;
	int s, k, ok;

	for (s = p; s < n; s++)
		if (U[s] < U[s + 1])
			h = fmin(h, U[s + 1] - U[s]);
	ok = 4 / h <= lim;
	B[0] = ok ? 4 : INFINITY;
	for (k = 1; k <= nd; k++) {
		B[k] = k > p ? 0 : 4 * (k + 1) * pow(4 * p / h, k);
		if (!ok || !(B[k] <= lim))
			B[k] = INFINITY;
	}
}
