/*
 * dense.c - small dense systems by LU and Cholesky (see dense.h).
 */
#include <math.h>
#include <stddef.h>

#include "dense.h"

#define AT(a, n, i, j)	((a)[(size_t)(i) * (size_t)(n) + (size_t)(j)])

int
dense_lu_factor(double *a, int n, int *piv)
{
	size_t nn = (size_t)n * (size_t)n, q;
	int i, j, k, b;
	double t, big = 0;

	/* The pivot test is relative to the whole matrix, not to a column. */
	for (q = 0; q < nn; q++)
		if (fabs(a[q]) > big)
			big = fabs(a[q]);
	for (k = 0; k < n; k++) {
		for (b = k, i = k + 1; i < n; i++)
			if (fabs(AT(a, n, i, k)) > fabs(AT(a, n, b, k)))
				b = i;
		piv[k] = b;
		if (!(fabs(AT(a, n, b, k)) > 1e-13 * big))
			return -1;
		for (j = 0; j < n; j++) {
			t = AT(a, n, k, j);
			AT(a, n, k, j) = AT(a, n, b, j);
			AT(a, n, b, j) = t;
		}
		for (i = k + 1; i < n; i++) {
			AT(a, n, i, k) /= AT(a, n, k, k);
			for (j = k + 1; j < n; j++)
				AT(a, n, i, j) -= AT(a, n, i, k) * AT(a, n, k, j);
		}
	}
	return 0;
}

void
dense_lu_solve(const double *a, const int *piv, int n, double *x)
{
	int i, j;
	double t;

	/*
	 * Swap k touches only entries k and piv[k] >= k, so each can be made
	 * just before its row of the forward substitution.
	 */
	for (i = 0; i < n; i++) {
		t = x[piv[i]];
		x[piv[i]] = x[i];
		x[i] = t;
		for (j = 0; j < i; j++)
			x[i] -= AT(a, n, i, j) * x[j];
	}
	for (i = n - 1; i >= 0; i--) {
		for (j = i + 1; j < n; j++)
			x[i] -= AT(a, n, i, j) * x[j];
		x[i] /= AT(a, n, i, i);
	}
}

int
dense_chol_factor(double *a, int n, int *bad)
{
	int i, j, k;
	double d;

	for (i = 0; i < n; i++) {
		d = AT(a, n, i, i);
		for (k = 0; k < i; k++)
			d -= AT(a, n, k, i) * AT(a, n, k, i);
		if (!(d > 1e-10 * AT(a, n, i, i))) {
			*bad = i;
			return -1;
		}
		d = sqrt(d);
		AT(a, n, i, i) = d;
		for (j = i + 1; j < n; j++) {
			double v = AT(a, n, i, j);

			for (k = 0; k < i; k++)
				v -= AT(a, n, k, i) * AT(a, n, k, j);
			AT(a, n, i, j) = v / d;
		}
	}
	return 0;
}

void
dense_chol_solve(const double *r, int n, double *x)
{
	int i, k;

	for (i = 0; i < n; i++) {
		for (k = 0; k < i; k++)
			x[i] -= AT(r, n, k, i) * x[k];
		x[i] /= AT(r, n, i, i);
	}
	for (i = n - 1; i >= 0; i--) {
		for (k = i + 1; k < n; k++)
			x[i] -= AT(r, n, i, k) * x[k];
		x[i] /= AT(r, n, i, i);
	}
}

void
dense_chol_depend(const double *r, int n, int bad, double *y)
{
	int i, k;

	/*
	 * The failed row's column already holds z = R^-T A(0..bad, bad):
	 * rows 0..bad-1 of the factorisation updated it.  What is left is
	 * y = R^-1 z.
	 */
	for (k = 0; k < bad; k++)
		y[k] = AT(r, n, k, bad);
	for (i = bad - 1; i >= 0; i--) {
		for (k = i + 1; k < bad; k++)
			y[i] -= AT(r, n, i, k) * y[k];
		y[i] /= AT(r, n, i, i);
	}
}
