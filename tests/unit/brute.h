/*
 * brute.h - brute-force integrals of basis function products for the unit
 * tests: an independent truth for the stiffness matrix (no Gauss rule),
 * and dense Gaussian elimination, the reference for the banded solvers.
 */
#ifndef DM_TEST_BRUTE_H
#define DM_TEST_BRUTE_H

#include "basis.h"
#include "dmlimits.h"

#include <math.h>

/* d-th derivative of N_i at u, 0 outside its support. */
static inline double
nder(int n, int p, const double *U, int i, int d, double u)
{
	double ders[3 * (DM_MAXDEG + 1)];
	int s = find_span(n, p, u, U);

	if (i < s - p || i > s || d > p)
		return 0;
	basis_ders(s, u, p, d, U, ders);
	return ders[d * (p + 1) + i - (s - p)];
}

/*
 * Brute force: composite Simpson with M panels on every span (the basis is
 * smooth inside a span, so the error is O(h^4) of the integrand).
 */
static inline double
brute(int n, int p, const double *U, int i, int j, double al, double be, double ga)
{
	int s, k, M = 400;
	double sum = 0, a, b, h, u, f, wk;

	for (s = p; s < n; s++) {
		a = U[s];
		b = U[s + 1];
		if (!(b > a))
			continue;
		h = (b - a) / (2 * M);
		for (k = 0; k <= 2 * M; k++) {
			/* Nudge the span ends inward so find_span picks this span. */
			u = a + h * k;
			if (k == 0)
				u = a + 1e-13 * (b - a);
			if (k == 2 * M)
				u = b - 1e-13 * (b - a);
			f = al * nder(n, p, U, i, 1, u) * nder(n, p, U, j, 1, u)
			    + be * nder(n, p, U, i, 2, u) * nder(n, p, U, j, 2, u)
			    + ga * nder(n, p, U, i, 0, u) * nder(n, p, U, j, 0, u);
			wk = (k == 0 || k == 2 * M) ? 1 : (k % 2 ? 4 : 2);
			sum += wk * f * h / 3;
		}
	}
	return sum;
}

/* Solve A x = b densely by Gaussian elimination with partial pivoting. */
static inline void
gauss(int n, double *A, double *b)
{
	int i, j, k, piv;
	double t;

	for (k = 0; k < n; k++) {
		piv = k;
		for (i = k + 1; i < n; i++)
			if (fabs(A[i * n + k]) > fabs(A[piv * n + k]))
				piv = i;
		for (j = 0; j < n; j++) {
			t = A[k * n + j];
			A[k * n + j] = A[piv * n + j];
			A[piv * n + j] = t;
		}
		t = b[k];
		b[k] = b[piv];
		b[piv] = t;
		for (i = k + 1; i < n; i++) {
			t = A[i * n + k] / A[k * n + k];
			for (j = k; j < n; j++)
				A[i * n + j] -= t * A[k * n + j];
			b[i] -= t * b[k];
		}
	}
	for (i = n - 1; i >= 0; i--) {
		for (j = i + 1; j < n; j++)
			b[i] -= A[i * n + j] * b[j];
		b[i] /= A[i * n + i];
	}
}

#endif
