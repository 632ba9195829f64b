/*
 * band.c - symmetric banded matrices (see band.h for the layout).
 */
#include <math.h>
#include <stddef.h>

#include "band.h"

#define AT(a, p, i, k)	((a)[(size_t)(i) * (size_t)((p) + 1) + (size_t)(k)])

double
band_get(int n, int p, const double *a, int i, int j)
{
	if (i > j) {
		int t = i;
		i = j;
		j = t;
	}
	if (i < 0 || j >= n || j - i > p)
		return 0;
	return AT(a, p, i, j - i);
}

void
band_add(int n, int p, double *a, int i, int j, double v)
{
	(void)n;
	if (i > j) {
		int t = i;
		i = j;
		j = t;
	}
	AT(a, p, i, j - i) += v;
}

void
band_mul(int n, int p, const double *a, const double *x, double *y)
{
	int i, k;

	for (i = 0; i < n; i++)
		y[i] = 0;
	for (i = 0; i < n; i++) {
		y[i] += AT(a, p, i, 0) * x[i];
		for (k = 1; k <= p && i + k < n; k++) {
			y[i] += AT(a, p, i, k) * x[i + k];
			y[i + k] += AT(a, p, i, k) * x[i];
		}
	}
}

double
band_norm1(int n, int p, const double *a)
{
	double best = 0, s;
	size_t i, k, np = (size_t)n, pp = (size_t)p;

	/* Row i: A(i, i..i+p) in its own row, A(i-k, i) in the rows above. */
	for (i = 0; i < np; i++) {
		s = 0;
		for (k = 0; k <= pp && i + k < np; k++)
			s += fabs(a[i * (pp + 1) + k]);
		for (k = 1; k <= pp && k <= i; k++)
			s += fabs(a[(i - k) * (pp + 1) + k]);
		if (s > best)
			best = s;
	}
	return best;
}

/*
 * U(k, i) lives at a[k (p + 1) + (i - k)] = a[i + k p]: the column of U
 * above the diagonal is a stride-p walk, which the loops below use.
 */
int
band_cholesky(int n, int p, double *a, int *bad)
{
	size_t i, j, k, k0, np = (size_t)n, pp = (size_t)p;
	double d, s, piv;

	for (i = 0; i < np; i++) {
		/* U(i,i)^2 = A(i,i) - sum over the rows k above that reach column i. */
		k0 = i < pp ? 0 : i - pp;
		d = a[i * (pp + 1)];
		s = d;
		for (k = k0; k < i; k++)
			s -= a[i + k * pp] * a[i + k * pp];
		/*
		 * A pivot that keeps less than 1e-14 of the diagonal is all
		 * rounding: the matrix is singular to working precision.
		 */
		if (!(s > 1e-14 * fabs(d)) || !(d > 0)) {
			if (bad)
				*bad = (int)i;
			return -1;
		}
		piv = sqrt(s);
		a[i * (pp + 1)] = piv;
		for (j = i + 1; j <= i + pp && j < np; j++) {
			k0 = j < pp ? 0 : j - pp;
			s = a[i * (pp + 1) + (j - i)];
			for (k = k0; k < i; k++)
				s -= a[i + k * pp] * a[j + k * pp];
			a[i * (pp + 1) + (j - i)] = s / piv;
		}
	}
	return 0;
}

/*
 * Solve U^T U x = b for nrhs columns whose entries before first are all
 * zero (the forward pass leaves them zero, so it starts there).  A pass
 * is bound by the latency of its recurrence, x_i waiting on x_(i-1)
 * (forward) or x_(i+1) (backward), not by its arithmetic: so the columns
 * go row by row together, each entry of U read once for all of them; the
 * neighbour a row waits on is subtracted last; and the pivot is applied
 * as its reciprocal, whose division does not wait on x.
 */
static void
solve_cols(int n, int p, const double *u, double *b, int nrhs, size_t first)
{
	size_t i, k, k0, kn, np = (size_t)n, pp = (size_t)p;
	const double *row;
	double *x, inv, s;
	int r;

	/* U^T y = b, forward: column i of U above the diagonal. */
	for (i = first; i < np; i++) {
		k0 = i < pp ? 0 : i - pp;
		inv = 1 / u[i * (pp + 1)];
		for (r = 0, x = b; r < nrhs; r++, x += np) {
			s = x[i];
			for (k = k0; k < i; k++)
				s -= u[i + k * pp] * x[k];
			x[i] = s * inv;
		}
	}
	/* U x = y, backward: row i of U, its far end first. */
	for (i = np; i-- > 0;) {
		row = u + i * (pp + 1);
		kn = np - 1 - i < pp ? np - 1 - i : pp;
		inv = 1 / row[0];
		for (r = 0, x = b; r < nrhs; r++, x += np) {
			s = x[i];
			for (k = kn; k >= 1; k--)
				s -= row[k] * x[i + k];
			x[i] = s * inv;
		}
	}
}

void
band_solve(int n, int p, const double *u, double *b, int nrhs)
{
	solve_cols(n, p, u, b, nrhs, 0);
}

/*
 * Higham alg. 15.4 for |A^-1|_1 (A^-T = A^-1, A is symmetric), stopped
 * after two rounds, where Higham finds it has almost always converged:
 *	y = A^-1 (1/n, ..., 1/n), z = A^-1 sign(y), j = argmax |z_j|,
 *	y' = A^-1 e_j; the estimate is the larger of |y|_1 and |y'|_1.
 * Round 2's sign test and its solve for z' could only lead to a third
 * round, so neither is made.  The alternating vector
 * b_i = (-1)^i (1 + i / (n - 1)) guards against the estimator's blind
 * spots; it rides in the first solve, which costs little more with two
 * right-hand sides than with one (a pass is bound by the latency of the
 * recurrence, not by its arithmetic), and e_j's forward pass starts at j.
 * Three passes where the textbook order makes five.
 */
double
band_inv_norm1(int n, int p, const double *u, double *work)
{
	double *y = work, *v = work + n, *z = work + 2 * (size_t)n;
	double est, est2, alt, zmax;
	int i, jmax;

	if (n == 0)
		return 0;
	for (i = 0; i < n; i++) {
		y[i] = 1.0 / n;
		v[i] = (i % 2 ? -1 : 1) * (1 + (n > 1 ? (double)i / (n - 1) : 0));
	}
	band_solve(n, p, u, y, 2);
	est = alt = 0;
	for (i = 0; i < n; i++) {
		est += fabs(y[i]);
		alt += fabs(v[i]);
		z[i] = y[i] >= 0 ? 1 : -1;
	}
	alt = 2 * alt / (3.0 * n);
	solve_cols(n, p, u, z, 1, 0);
	jmax = 0;
	zmax = -1;
	for (i = 0; i < n; i++)
		if (fabs(z[i]) > zmax) {
			zmax = fabs(z[i]);
			jmax = i;
		}
	for (i = 0; i < n; i++)
		y[i] = i == jmax ? 1 : 0;
	solve_cols(n, p, u, y, 1, (size_t)jmax);
	est2 = 0;
	for (i = 0; i < n; i++)
		est2 += fabs(y[i]);
	if (est2 > est)
		est = est2;
	if (alt > est)
		est = alt;
	return est;
}

double
band_condest(int n, int p, const double *a, const double *u, double *work)
{
	return n == 0 ? 1 : band_inv_norm1(n, p, u, work) * band_norm1(n, p, a);
}
