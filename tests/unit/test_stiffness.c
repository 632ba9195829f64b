/*
 * test_stiffness.c - K_ij = int alpha N_i'N_j' + beta N_i''N_j'' (+ gamma
 * N_i N_j) against brute-force composite integration, the energies of
 * polynomials reproduced exactly by the spline (Marsden's identity), the
 * null space (constants; linear functions for bending), and the band;
 * and the assembly's four-span A2.2 (lane.h) against basis_funs.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "basis.h"
#include "dmlimits.h"
#include "lane.h"
#include "quadrature.h"
#include "stiffness.h"

#include "brute.h"
#include "refbasis.h"
#include "tap.h"

static double
kget(int n, int p, const double *K, int i, int j)
{
	if (i > j) {
		int t = i;
		i = j;
		j = t;
	}
	if (j - i > p || j >= n)
		return 0;
	return K[i * (p + 1) + j - i];
}

/*
 * 1/2 sum |K_ij x_i x_j|: the size of the terms that cancel in x^T K x, the
 * scale its rounding error is measured against.
 */
static double
escale(int n, int p, const double *K, const double *x)
{
	double s = 0;
	int i, j;

	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++)
			s += fabs(kget(n, p, K, i, j) * x[i] * x[j]);
	return s / 2;
}

/* Room for the reciprocal gaps of lane_gaps at degree up to DM_MAXDEG. */
#define NGAPS	(DM_MAXDEG * (DM_MAXDEG + 1) / 2 + 1)

/*
 * lane_basis (lane.h), the assembly's A2.2 four spans at a time with
 * lane_gaps' reciprocals for divisions, against basis_funs (basis.c):
 * every degree d <= p of every p up to DM_MAXDEG, on random knot vectors
 * of each kind (clamped, unclamped, repeated interior knots, mixed ends),
 * every non-empty span in the groups stiffness_add makes (a short group's
 * spare lanes repeat its first span), at the span's ends and its p Gauss
 * points.  The two round differently (a product by a reciprocal for a
 * quotient): the values, in [0, 1] and sums of positive terms, agree to
 * a few units in the last place per degree.
 */
static void
test_lane_basis(void)
{
	static const enum kind kinds[] = { CLAMPED, UNCLAMPED, REPEATED, MIXED };
	double U[REF_MAXKNOTS], gx[DM_MAXDEG + 1], gw[DM_MAXDEG + 1], Nref[DM_MAXDEG + 1];
	double u[LANES], a, b, diff, worst = 0;
	lane W[2 * DM_MAXDEG + 2], g[NGAPS], N[DM_MAXDEG + 1];
	long values = 0, bad = 0;
	int span[LANES], p, n, kind, s, nl, l, d, q, j, groups = 0;

	for (p = 1; p <= DM_MAXDEG; p++)
		for (kind = 0; kind < 4; kind++) {
			n = p + 1 + rnd_int(0, 12);
			make_knots(kinds[kind], n, p, U);
			gauss_legendre(p, gx, gw);
			s = p;
			while ((nl = lane_group(U, n, p, &s, span, W)) > 0) {
				groups++;
				for (d = 0; d <= p; d++) {
					lane_gaps(d, p, W, g);
					/* q = -1 and p: the span's ends; else Gauss point q */
					for (q = -1; q <= p; q++) {
						for (l = 0; l < LANES; l++) {
							a = W[p][l];
							b = W[p + 1][l];
							u[l] = q < 0 ? a : q == p ? b : a + (b - a) / 2 * (gx[q] + 1);
						}
						lane_basis(d, p, W, u, g, N);
						for (l = 0; l < LANES; l++) {
							basis_funs(span[l < nl ? l : 0], u[l], d, U, Nref);
							for (j = 0; j <= d; j++, values++) {
								diff = fabs(N[j][l] - Nref[j]);
								if (diff > worst)
									worst = diff;
								if (!(diff <= 4 * (d + 1) * DBL_EPSILON))
									bad++;
							}
						}
					}
				}
			}
		}
	ok(bad == 0, "lane_basis = basis_funs to 4 (d + 1) ulp: degrees 1..%d, %d groups, "
	    "%ld values (%ld off, worst %.1e)", DM_MAXDEG, groups, values, bad, worst);
}

int
main(void)
{
	double gx[DM_MAXDEG + 1], gw[DM_MAXDEG + 1];
	char what[160];
	int m, k, q;

	/* Gauss-Legendre: exact for x^k, k <= 2m - 1. */
	for (m = 1; m <= DM_MAXDEG + 1; m++) {
		double worst = 0;

		gauss_legendre(m, gx, gw);
		for (k = 0; k <= 2 * m - 1; k++) {
			double s = 0, exact = k % 2 ? 0 : 2.0 / (k + 1);

			for (q = 0; q < m; q++)
				s += gw[q] * pow(gx[q], k);
			if (fabs(s - exact) > worst)
				worst = fabs(s - exact);
		}
		if (m == 1 || m == 3 || m == 4 || m == DM_MAXDEG + 1) {
			snprintf(what, sizeof what, "gauss-legendre %d points exact to degree %d (%.1e)", m, 2 * m - 1, worst);
			ok(worst < 1e-13, "%s", what);
		} else if (worst >= 1e-13)
			ok(0, "gauss-legendre exactness");
	}

	/* The paper's Example 1 knot vector and a non-uniform one with a double knot. */
	{
		static const double U1[] = { 0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1 };
		static const double U2[] = { 0, 0, 0, 0, 0.1, 0.25, 0.25, 0.6, 0.9, 1.5, 1.5, 1.5, 1.5 };
		/* Spans in groups of four, short groups, empty spans, degrees 2 to 5. */
		static const double U3[] = { 0, 0, 0, 0.05, 0.2, 0.2, 0.35, 0.5, 0.6, 0.8, 0.9, 1, 1, 1 };
		static const double U4[] = { 0, 0, 0, 0, 0, 0, 0.1, 0.15, 0.3, 0.3, 0.3, 0.45, 0.5,
		    0.7, 0.85, 0.95, 1, 1, 1, 1, 1, 1 };
		struct { const double *U; int n, p; } cs[] = {
			{ U1, 6, 3 }, { U2, 9, 3 }, { U3, 11, 2 }, { U4, 16, 5 },
		};
		int c;

		for (c = 0; c < 4; c++) {
			int n = cs[c].n, p = cs[c].p, i, j;
			const double *U = cs[c].U;
			double *K = calloc(n * (p + 1), sizeof *K), err = 0, scale = 0, e0 = 0;

			stiffness_add(n, p, U, 0.7, 1.3, 0.4, K);
			for (i = 0; i < n; i++)
				for (j = 0; j < n; j++) {
					double bf = brute(n, p, U, i, j, 0.7, 1.3, 0.4);

					if (fabs(bf) > scale)
						scale = fabs(bf);
					if (fabs(bf - kget(n, p, K, i, j)) > err)
						err = fabs(bf - kget(n, p, K, i, j));
					if (abs(i - j) > p && fabs(bf) > e0)
						e0 = fabs(bf);
				}
			snprintf(what, sizeof what, "knots %d: K (+gamma M) matches composite simpson (rel %.1e)", c + 1, err / scale);
			ok(err / scale < 1e-10, "%s", what);
			ok(e0 == 0, "brute force is zero outside the band |i-j| <= p");
			/* Symmetry: the brute force (j, i) equals (i, j) = the band. */
			err = 0;
			for (i = 0; i < n; i++)
				for (j = i + 1; j <= i + p && j < n; j++) {
					double d = brute(n, p, U, j, i, 0.7, 1.3, 0.4) - kget(n, p, K, i, j);

					if (fabs(d) > err)
						err = fabs(d);
				}
			ok(err / scale < 1e-10, "K(j,i) by brute force equals the stored K(i,j)");
			free(K);
		}
	}

	/* Null space and the energy of t and t^2 by Marsden's identity, for
	 * every degree up to DM_MAXDEG. */
	for (q = 1; q <= DM_MAXDEG; q++) {
		int p = q, n = p + 4, i, j, kk;
		double *U = malloc(sizeof *U * (n + p + 1));
		double *K = calloc(n * (p + 1), sizeof *K), *one = malloc(sizeof *one * n);
		double *lin = malloc(sizeof *lin * n), *sq = malloc(sizeof *sq * n);
		double a, b, worst = 0, diag = 0, e, exact, tol;

		/* Clamped, non-uniform interior knots on [0.5, 2]. */
		for (i = 0; i <= p; i++) {
			U[i] = 0.5;
			U[n + i] = 2;
		}
		for (i = p + 1; i < n; i++)
			U[i] = 0.5 + 1.5 * (i - p) * (i - p + 0.5) / ((n - p) * (n - p + 0.5));
		a = U[p];
		b = U[n];
		for (i = 0; i < n; i++) {
			double s1 = 0, s2 = 0;

			one[i] = 1;
			/* Greville abscissa: t = sum N_i xi_i. */
			for (j = 1; j <= p; j++)
				s1 += U[i + j];
			lin[i] = s1 / p;
			/* Marsden: t^2 = sum N_i (2 / (p (p-1))) sum_{j<k} U_{i+j} U_{i+k}. */
			for (j = 1; j <= p; j++)
				for (kk = j + 1; kk <= p; kk++)
					s2 += U[i + j] * U[i + kk];
			sq[i] = p > 1 ? 2 * s2 / (p * (p - 1.0)) : 0;
		}
		stiffness_add(n, p, U, 1, 1, 0, K);
		for (i = 0; i < n; i++) {
			double r = 0;

			for (j = 0; j < n; j++)
				r += kget(n, p, K, i, j) * one[j];
			if (fabs(r) > worst)
				worst = fabs(r);
			if (K[i * (p + 1)] > diag)
				diag = K[i * (p + 1)];
		}
		if (p == 1 || p == 3 || p == DM_MAXDEG || worst > 1e-11 * diag) {
			snprintf(what, sizeof what, "degree %d: K 1 = 0 (%.1e of the diagonal)", p, worst / diag);
			ok(worst <= 1e-11 * diag, "%s", what);
		}
		/* 1/2 int alpha |t'|^2 = (b - a) / 2 (and no bending). */
		e = stiffness_energy(n, p, K, lin, 1);
		exact = (b - a) / 2;
		tol = 1e-13 * escale(n, p, K, lin);
		if (p == 1 || p == 3 || p == DM_MAXDEG || fabs(e - exact) > tol) {
			snprintf(what, sizeof what, "degree %d: energy of C(t) = t is (b-a)/2 (%.17g)", p, e);
			ok(fabs(e - exact) <= tol, "%s", what);
		}
		if (p >= 2) {
			/* 1/2 int (2t)^2 + 2^2 dt = 2 (b^3 - a^3) / 3 + 2 (b - a). */
			e = stiffness_energy(n, p, K, sq, 1);
			exact = 2 * (b * b * b - a * a * a) / 3 + 2 * (b - a);
			tol = 1e-13 * escale(n, p, K, sq);
			if (p == 2 || p == 3 || p == DM_MAXDEG || fabs(e - exact) > tol) {
				snprintf(what, sizeof what, "degree %d: energy of C(t) = t^2 (%.17g vs %.17g)", p, e, exact);
				ok(fabs(e - exact) <= tol, "%s", what);
			}
		}
		/* Bending alone: linear functions cost nothing. */
		for (i = 0; i < n * (p + 1); i++)
			K[i] = 0;
		stiffness_add(n, p, U, 0, 1, 0, K);
		if (p >= 2) {
			double t1 = 1e-13 * escale(n, p, K, lin), t2 = 1e-13 * escale(n, p, K, sq);

			e = stiffness_energy(n, p, K, lin, 1);
			exact = stiffness_energy(n, p, K, sq, 1);	/* = 2 (b - a) */
			if (p == 3 || p == DM_MAXDEG || fabs(e) > t1 || fabs(exact - 2 * (b - a)) > t2) {
				snprintf(what, sizeof what, "degree %d: bending energy of t is 0 (%.1e), of t^2 is 2(b-a)", p, e);
				ok(fabs(e) <= t1 && fabs(exact - 2 * (b - a)) <= t2, "%s", what);
			}
		}
		free(U);
		free(K);
		free(one);
		free(lin);
		free(sq);
	}

	/* Degree 1, uniform knots: the closed form alpha/h [1 -1; -1 2 -1; ...]. */
	{
		static const double U[] = { 0, 0, 0.25, 0.5, 0.75, 1, 1 };
		double K[5 * 2] = { 0 };
		int good = 1, i;

		stiffness_add(5, 1, U, 2, 7, 0, K);
		for (i = 0; i < 5; i++) {
			double d = (i == 0 || i == 4) ? 8 : 16;

			if (fabs(K[i * 2] - d) > 1e-13 || (i < 4 && fabs(K[i * 2 + 1] + 8) > 1e-13))
				good = 0;
		}
		ok(good, "degree 1: K = alpha/h tridiag(-1, 2, -1), beta has no effect");
	}
	test_lane_basis();
	return tap_done("test_stiffness");
}
