/*
 * test_dense.c - the dense LU and Cholesky against known solutions: random
 * systems built from a chosen x (b = A x, then x again, and A x = b
 * multiplied back), systems that need the pivoting, ill-conditioned ones
 * (Hilbert matrices: the residual stays small where x cannot), and the
 * singular ones each must refuse, with the dependence the Cholesky
 * reports.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dense.h"

#include "tap.h"

enum { NMAX = 40 };

/* The largest |A x - b| over the largest |A| |x| (inf-norms): backward error. */
static double
backward(int n, const double *A, const double *x, const double *b)
{
	double r = 0, an = 0, xn = 0;
	int i, j;

	for (i = 0; i < n; i++) {
		double s = -b[i], row = 0;

		for (j = 0; j < n; j++) {
			s += A[i * n + j] * x[j];
			row += fabs(A[i * n + j]);
		}
		if (fabs(s) > r)
			r = fabs(s);
		if (row > an)
			an = row;
		if (fabs(x[i]) > xn)
			xn = fabs(x[i]);
	}
	return r / (an * xn);
}

/* The largest |x - y|. */
static double
maxdiff(int n, const double *x, const double *y)
{
	double d = 0;
	int i;

	for (i = 0; i < n; i++)
		if (fabs(x[i] - y[i]) > d)
			d = fabs(x[i] - y[i]);
	return d;
}

/* b = A x. */
static void
mul(int n, const double *A, const double *x, double *b)
{
	int i, j;

	for (i = 0; i < n; i++) {
		b[i] = 0;
		for (j = 0; j < n; j++)
			b[i] += A[i * n + j] * x[j];
	}
}

/*
 * A = B B^T for the m x k B: symmetric, positive definite when the rows
 * of B are independent.
 */
static void
gram(int m, int k, const double *B, double *A)
{
	int i, j, l;

	for (i = 0; i < m; i++)
		for (j = 0; j < m; j++) {
			A[i * m + j] = 0;
			for (l = 0; l < k; l++)
				A[i * m + j] += B[i * k + l] * B[j * k + l];
		}
}

static void
hilbert(int n, double *A)
{
	int i, j;

	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++)
			A[i * n + j] = 1.0 / (i + j + 1);
}

/* Solve A x = b by LU; 0, or -1 when refused.  A is kept. */
static int
lu(int n, const double *A, const double *b, double *x)
{
	double F[NMAX * NMAX];
	int piv[NMAX];

	memcpy(F, A, sizeof *F * n * n);
	if (dense_lu_factor(F, n, piv) < 0)
		return -1;
	memcpy(x, b, sizeof *x * n);
	dense_lu_solve(F, piv, n, x);
	return 0;
}

/* The same by Cholesky; *bad as dense_chol_factor. */
static int
chol(int n, const double *A, const double *b, double *x, int *bad)
{
	double F[NMAX * NMAX];

	memcpy(F, A, sizeof *F * n * n);
	if (dense_chol_factor(F, n, bad) < 0)
		return -1;
	memcpy(x, b, sizeof *x * n);
	dense_chol_solve(F, n, x);
	return 0;
}

static void
test_lu(void)
{
	static const int sizes[] = { 1, 2, 5, 17, 40 };
	double A[NMAX * NMAX], x[NMAX], b[NMAX], y[NMAX];
	char what[200];
	int s, n, i, j;

	/* Random systems with a known solution. */
	for (s = 0; s < (int)(sizeof sizes / sizeof sizes[0]); s++) {
		double fw = 0, bw = 0;
		int t, refused = 0;

		n = sizes[s];
		for (t = 0; t < 20; t++) {
			for (i = 0; i < n * n; i++)
				A[i] = rnd_in(-1, 1);
			for (i = 0; i < n; i++)
				x[i] = rnd_in(-1, 1);
			mul(n, A, x, b);
			if (lu(n, A, b, y) < 0) {
				refused++;
				continue;
			}
			if (maxdiff(n, x, y) > fw)
				fw = maxdiff(n, x, y);
			if (backward(n, A, y, b) > bw)
				bw = backward(n, A, y, b);
		}
		snprintf(what, sizeof what, "lu: random %dx%d, 20 systems: x back to %.1e, A x = b to %.1e",
		    n, n, fw, bw);
		ok(refused == 0 && fw < 1e-10 && bw < 1e-15 * n, "%s", what);
	}

	/* Pivoting: a zero and a tiny leading entry. */
	{
		double P[4] = { 0, 1, 1, 0 }, T[4] = { 1e-20, 1, 1, 1 }, one[2] = { 1, 1 };

		mul(2, P, one, b);
		ok(lu(2, P, b, y) == 0 && maxdiff(2, y, one) == 0, "lu: a zero leading entry is pivoted past");
		mul(2, T, one, b);
		i = lu(2, T, b, y);
		snprintf(what, sizeof what, "lu: a tiny leading entry does not swamp the rest (%.1e)", maxdiff(2, y, one));
		ok(i == 0 && maxdiff(2, y, one) < 1e-15, "%s", what);
	}

	/*
	 * Ill-conditioned: Hilbert 10 (condition 1.6e13).  x is lost to a few
	 * digits, but partial pivoting is backward stable: A y = b to
	 * rounding, and y still much nearer x than the condition allows.
	 */
	n = 10;
	hilbert(n, A);
	for (i = 0; i < n; i++)
		x[i] = 1;
	mul(n, A, x, b);
	i = lu(n, A, b, y);
	snprintf(what, sizeof what, "lu: hilbert 10: A x = b to %.1e, x to %.1e", backward(n, A, y, b), maxdiff(n, x, y));
	ok(i == 0 && backward(n, A, y, b) < 1e-15 && maxdiff(n, x, y) < 1e-2, "%s", what);

	/* Singular: refused, not answered. */
	{
		double Z[9] = { 0 }, D[4] = { 1, 2, 2, 4 }, N[4] = { 1, 0, 0, NAN };

		n = 6;
		for (i = 0; i < n * n; i++)
			A[i] = rnd_in(-1, 1);
		/* Row 4 = 2 row 0 - row 1 + 0.5 row 3: singular, to rounding only. */
		for (j = 0; j < n; j++)
			A[4 * n + j] = 2 * A[j] - A[n + j] + 0.5 * A[3 * n + j];
		for (i = 0; i < n; i++)
			b[i] = 1;
		ok(lu(n, A, b, y) == -1, "lu: a row that is a combination of others is refused");
		ok(lu(3, Z, b, y) == -1, "lu: the zero matrix is refused");
		ok(lu(2, D, b, y) == -1, "lu: [1 2; 2 4] is refused");
		ok(lu(2, N, b, y) == -1, "lu: a NaN pivot is refused");
	}
}

static void
test_chol(void)
{
	static const int sizes[] = { 1, 3, 12, 40 };
	double A[NMAX * NMAX], B[NMAX * (NMAX + 2)], F[NMAX * NMAX], x[NMAX], b[NMAX], y[NMAX];
	char what[200];
	int s, n, i, j, k, bad;

	/* Random Gram matrices (condition ~ n^2 and worse) with a known solution. */
	for (s = 0; s < (int)(sizeof sizes / sizeof sizes[0]); s++) {
		double fw = 0, bw = 0, rr = 0;
		int t, refused = 0;

		n = sizes[s];
		for (t = 0; t < 20; t++) {
			for (i = 0; i < n * (n + 2); i++)
				B[i] = rnd_in(-1, 1);
			gram(n, n + 2, B, A);
			for (i = 0; i < n; i++)
				x[i] = rnd_in(-1, 1);
			mul(n, A, x, b);
			if (chol(n, A, b, y, &bad) < 0) {
				refused++;
				continue;
			}
			if (maxdiff(n, x, y) > fw)
				fw = maxdiff(n, x, y);
			if (backward(n, A, y, b) > bw)
				bw = backward(n, A, y, b);
			/* R^T R gives A back (R: the upper triangle of the factor). */
			memcpy(F, A, sizeof *F * n * n);
			dense_chol_factor(F, n, &bad);
			for (i = 0; i < n; i++)
				for (j = i; j < n; j++) {
					double v = 0;

					for (k = 0; k <= i; k++)
						v += F[k * n + i] * F[k * n + j];
					if (fabs(v - A[i * n + j]) / A[i * n + i] > rr)
						rr = fabs(v - A[i * n + j]) / A[i * n + i];
				}
		}
		snprintf(what, sizeof what,
		    "cholesky: random spd %dx%d, 20 systems: x back to %.1e, A x = b to %.1e, R^T R = A to %.1e",
		    n, n, fw, bw, rr);
		ok(refused == 0 && fw < 1e-8 && bw < 1e-15 * n && rr < 1e-15 * n, "%s", what);
	}

	/* Ill-conditioned but within the 1e-10 pivot test: Hilbert 6 (1.5e7). */
	n = 6;
	hilbert(n, A);
	for (i = 0; i < n; i++)
		x[i] = 1;
	mul(n, A, x, b);
	i = chol(n, A, b, y, &bad);
	snprintf(what, sizeof what, "cholesky: hilbert 6: A x = b to %.1e, x to %.1e",
	    backward(n, A, y, b), maxdiff(n, x, y));
	ok(i == 0 && backward(n, A, y, b) < 1e-15 && maxdiff(n, x, y) < 1e-8, "%s", what);
	/* Hilbert 12 (1.7e16): a pivot keeps less than 1e-10 of its diagonal. */
	hilbert(12, A);
	i = chol(12, A, b, y, &bad);
	ok(i == -1 && bad > 0 && bad < 12,
	    "cholesky: hilbert 12 is refused as numerically dependent (at row %d)", bad);

	/*
	 * Dependent rows of a Gram matrix: row 3 of B is 2 b0 - b1 + 0.5 b2,
	 * so S = B B^T fails at row 3 and the dependence is (2, -1, 0.5).
	 */
	{
		double want[3] = { 2, -1, 0.5 };
		int m = 5, kk = 8;

		for (i = 0; i < m * kk; i++)
			B[i] = rnd_in(-1, 1);
		for (j = 0; j < kk; j++)
			B[3 * kk + j] = 2 * B[j] - B[kk + j] + 0.5 * B[2 * kk + j];
		gram(m, kk, B, A);
		memcpy(F, A, sizeof *F * m * m);
		i = dense_chol_factor(F, m, &bad);
		ok(i == -1 && bad == 3, "cholesky: a dependent row is refused at that row (%d)", bad);
		if (i == -1 && bad == 3) {
			dense_chol_depend(F, m, bad, y);
			snprintf(what, sizeof what, "cholesky: the dependence found is (%.15g, %.15g, %.15g)",
			    y[0], y[1], y[2]);
			ok(maxdiff(3, y, want) < 1e-9, "%s", what);
		} else
			ok(0, "cholesky: no dependence to find");
		/* A duplicate of row 1 leans on row 1 alone. */
		for (j = 0; j < kk; j++)
			B[3 * kk + j] = B[kk + j];
		gram(m, kk, B, A);
		memcpy(F, A, sizeof *F * m * m);
		i = dense_chol_factor(F, m, &bad);
		if (i == -1 && bad == 3)
			dense_chol_depend(F, m, bad, y);
		ok(i == -1 && bad == 3 && fabs(y[0]) < 1e-9 && fabs(y[1] - 1) < 1e-9 &&
		    fabs(y[2]) < 1e-9,
		    "cholesky: a repeated row leans on its twin");
	}

	/* Not positive definite: refused at the first bad pivot. */
	{
		double neg[4] = { -1, 0, 0, 1 }, zero[4] = { 1, 0, 0, 0 }, ind[4] = { 1, 2, 2, 1 };
		double nan[4] = { NAN, 0, 0, 1 };

		ok(dense_chol_factor(neg, 2, &bad) == -1 && bad == 0,
		    "cholesky: a negative diagonal is refused at row 0");
		ok(dense_chol_factor(zero, 2, &bad) == -1 && bad == 1, "cholesky: a zero row is refused at that row");
		ok(dense_chol_factor(ind, 2, &bad) == -1 && bad == 1, "cholesky: an indefinite matrix is refused");
		ok(dense_chol_factor(nan, 2, &bad) == -1 && bad == 0, "cholesky: a NaN is refused");
	}
}

int
main(void)
{
	test_lu();
	test_chol();
	return tap_done("test_dense");
}
