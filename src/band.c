/*
 * band.c - symmetric banded matrices (see band.h for the layout).
 */
#include <math.h>
#include <stddef.h>

#include "band.h"

/*
 * Rounds of Hager's iteration: Higham reports convergence almost always
 * within 2 (each costs two solves); the alternating vector covers the rest.
 */
#define CONDEST_ITER	2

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

static void
solve_one(int n, int p, const double *u, double *x)
{
	size_t i, k, k0, np = (size_t)n, pp = (size_t)p;
	const double *row;
	double s;

	/* U^T y = b, forward: column i of U above the diagonal. */
	for (i = 0; i < np; i++) {
		k0 = i < pp ? 0 : i - pp;
		s = x[i];
		for (k = k0; k < i; k++)
			s -= u[i + k * pp] * x[k];
		x[i] = s / u[i * (pp + 1)];
	}
	/* U x = y, backward: row i of U. */
	for (i = np; i-- > 0;) {
		row = u + i * (pp + 1);
		s = x[i];
		for (k = 1; k <= pp && i + k < np; k++)
			s -= row[k] * x[i + k];
		x[i] = s / row[0];
	}
}

void
band_solve(int n, int p, const double *u, double *b, int nrhs)
{
	size_t i, k, k0, np = (size_t)n, pp = (size_t)p;
	const double *row;
	double d, s;
	int r;

	if (nrhs == 1) {
		solve_one(n, p, u, b);
		return;
	}
	/*
	 * All right-hand sides row by row, so that each entry of U is read
	 * from memory once for all of them.
	 */
	for (i = 0; i < np; i++) {
		k0 = i < pp ? 0 : i - pp;
		d = u[i * (pp + 1)];
		for (r = 0; r < nrhs; r++) {
			double *x = b + (size_t)r * np;

			s = x[i];
			for (k = k0; k < i; k++)
				s -= u[i + k * pp] * x[k];
			x[i] = s / d;
		}
	}
	for (i = np; i-- > 0;) {
		row = u + i * (pp + 1);
		for (r = 0; r < nrhs; r++) {
			double *x = b + (size_t)r * np;

			s = x[i];
			for (k = 1; k <= pp && i + k < np; k++)
				s -= row[k] * x[i + k];
			x[i] = s / row[0];
		}
	}
}

double
band_condest(int n, int p, const double *a, const double *u, double *work)
{
	double *y = work, *z = work + n, *sgn = work + 2 * (size_t)n;
	double est = 0, old = 0, alt, zx, zmax;
	int i, iter, jmax, unit = -1, same;

	if (n == 0)
		return 1;
	/* Higham alg. 15.4 for |A^-1|_1; A^-T = A^-1 as A is symmetric. */
	for (i = 0; i < n; i++)
		y[i] = 1.0 / n;
	for (iter = 0; iter < CONDEST_ITER; iter++) {
		solve_one(n, p, u, y);
		est = 0;
		for (i = 0; i < n; i++)
			est += fabs(y[i]);
		/* Stop when the sign pattern repeats or the estimate stalls. */
		if (iter > 0) {
			same = 1;
			for (i = 0; i < n && same; i++)
				if ((y[i] >= 0 ? 1 : -1) != sgn[i])
					same = 0;
			if (same || est <= old) {
				if (est < old)
					est = old;
				break;
			}
		}
		for (i = 0; i < n; i++)
			z[i] = sgn[i] = y[i] >= 0 ? 1 : -1;
		old = est;
		solve_one(n, p, u, z);
		jmax = 0;
		zmax = -1;
		for (i = 0; i < n; i++)
			if (fabs(z[i]) > zmax) {
				zmax = fabs(z[i]);
				jmax = i;
			}
		if (unit < 0) {
			zx = 0;
			for (i = 0; i < n; i++)
				zx += z[i] / n;
		} else
			zx = z[unit];
		if (iter > 0 && zmax <= zx)
			break;
		unit = jmax;
		for (i = 0; i < n; i++)
			y[i] = i == jmax ? 1 : 0;
	}
	/* The alternating vector guards against the estimator's blind spots. */
	for (i = 0; i < n; i++)
		y[i] = (i % 2 ? -1 : 1) * (1 + (n > 1 ? (double)i / (n - 1) : 0));
	solve_one(n, p, u, y);
	alt = 0;
	for (i = 0; i < n; i++)
		alt += fabs(y[i]);
	alt = 2 * alt / (3.0 * n);
	if (alt > est)
		est = alt;
	return est * band_norm1(n, p, a);
}
