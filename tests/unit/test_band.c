/*
 * test_band.c - the banded Cholesky, solves and condition estimate against
 * dense Gaussian elimination written here.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "band.h"

#include "brute.h"
#include "tap.h"

/* Dense A from the band. */
static void
dense(int n, int p, const double *a, double *A)
{
	int i, j;

	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++)
			A[i * n + j] = band_get(n, p, a, i, j);
}

/* The exact 1-norm condition number, densely: columns of A^-1 one by one. */
static double
cond1(int n, int p, const double *a)
{
	double *A = malloc(sizeof *A * n * n), *col = malloc(sizeof *col * n);
	double inv = 0, nrm = 0, s;
	int i, j;

	for (j = 0; j < n; j++) {
		dense(n, p, a, A);
		for (i = 0; i < n; i++)
			col[i] = i == j ? 1 : 0;
		gauss(n, A, col);
		s = 0;
		for (i = 0; i < n; i++)
			s += fabs(col[i]);
		if (s > inv)
			inv = s;
	}
	dense(n, p, a, A);
	for (j = 0; j < n; j++) {
		s = 0;
		for (i = 0; i < n; i++)
			s += fabs(A[i * n + j]);
		if (s > nrm)
			nrm = s;
	}
	free(A);
	free(col);
	return inv * nrm;
}

/* A random symmetric positive definite band (diagonally dominant + scale). */
static void
spd(int n, int p, double *a, double dom)
{
	int i, k;

	for (i = 0; i < n * (p + 1); i++)
		a[i] = 0;
	for (i = 0; i < n; i++)
		for (k = 1; k <= p && i + k < n; k++)
			a[i * (p + 1) + k] = rnd_in(-0.5, 0.5);
	for (i = 0; i < n; i++) {
		double s = 0;

		for (k = -p; k <= p; k++)
			if (k != 0)
				s += fabs(band_get(n, p, a, i, i + k));
		a[i * (p + 1)] = s * dom + 1e-3 + fabs(rnd_in(-0.5, 0.5));
	}
}

int
main(void)
{
	enum { N = 40 };
	double a[N * 8], u[N * 8], A[N * N], b[3 * N], x[3 * N], y[N], work[3 * N];
	int n = N, p, i, r, bad;
	double err, est, truth;

	for (p = 1; p <= 7; p += 2) {
		char what[128];

		spd(n, p, a, 1.01);
		for (i = 0; i < n * (p + 1); i++)
			u[i] = a[i];
		ok(band_cholesky(n, p, u, &bad) == 0, "cholesky of an spd band");
		for (r = 0; r < 3; r++)
			for (i = 0; i < n; i++)
				b[r * n + i] = x[r * n + i] = rnd_in(-0.5, 0.5);
		band_solve(n, p, u, x, 3);
		err = 0;
		for (r = 0; r < 3; r++) {
			dense(n, p, a, A);
			gauss(n, A, b + r * n);
			for (i = 0; i < n; i++)
				if (fabs(x[r * n + i] - b[r * n + i]) > err)
					err = fabs(x[r * n + i] - b[r * n + i]);
		}
		snprintf(what, sizeof what, "p=%d three right-hand sides agree with dense elimination (%.1e)", p, err);
		ok(err < 1e-11, "%s", what);

		/* band_mul against the dense product. */
		band_mul(n, p, a, x, y);
		dense(n, p, a, A);
		err = 0;
		for (i = 0; i < n; i++) {
			double s = 0;
			int j;

			for (j = 0; j < n; j++)
				s += A[i * n + j] * x[j];
			if (fabs(s - y[i]) > err)
				err = fabs(s - y[i]);
		}
		ok(err < 1e-13, "band_mul is the dense product");

		/* The condition estimate is a lower bound within a factor 3. */
		est = band_condest(n, p, a, u, work);
		truth = cond1(n, p, a);
		snprintf(what, sizeof what, "p=%d condition estimate %.4g vs true %.4g", p, est, truth);
		ok(est <= truth * (1 + 1e-9) && est >= truth / 3, "%s", what);
	}

	/* An ill-conditioned band: the 1D Laplacian with one end held, cond ~ n^2. */
	{
		p = 1;
		for (i = 0; i < n; i++) {
			a[i * 2] = 2;
			a[i * 2 + 1] = i + 1 < n ? -1 : 0;
		}
		a[(n - 1) * 2] = 1;	/* free end */
		for (i = 0; i < n * 2; i++)
			u[i] = a[i];
		ok(band_cholesky(n, p, u, &bad) == 0, "held laplacian factors");
		est = band_condest(n, p, a, u, work);
		truth = cond1(n, p, a);
		ok(est <= truth * (1 + 1e-9) && est >= truth / 3,
		    "laplacian condition estimate within a factor 3");
		/* Free at both ends: the constants are a null vector. */
		a[0] = 1;
		for (i = 0; i < n * 2; i++)
			u[i] = a[i];
		ok(band_cholesky(n, p, u, &bad) == -1 && bad == n - 1,
		    "singular band (constants in the null space) is refused at the last row");
	}
	{
		/* A negative diagonal is refused at once. */
		double m[4] = { -1, 0, 1, 0 };

		ok(band_cholesky(2, 1, m, &bad) == -1 && bad == 0, "indefinite band refused");
	}
	return tap_done("test_band");
}
