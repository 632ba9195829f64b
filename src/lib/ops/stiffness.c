/*
 * stiffness.c - assembly of the stiffness and mass matrices, span by span
 * (paper eqs. 19-28), with Gauss-Legendre quadrature exact for the degree.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "basis.h"
#include "dmlimits.h"
#include "lane.h"
#include "quadrature.h"
#include "stiffness.h"

/* The terms of the element integrand: mass, stretching, bending. */
enum { MASS = 1, STRETCH = 2, BEND = 4 };

/* 1 / d, or 0 for an empty support (the function is 0). */
static double
inv_gap(double d)
{
	return d > 0 ? 1 / d : 0;
}

/*
 * Entry (i, j) of each span's element: the sum over the Gauss points q of
 * the terms in use (row q of the tables at q m).
 */
static void
element_entry(int terms, int g, int m, int i, int j, lane *restrict A0,
    lane *restrict N0, lane *restrict A1, lane *restrict N1, lane *restrict A2,
    lane *restrict N2, double *restrict e)
{
	lane sum;
	int q, l;

	for (l = 0; l < LANES; l++)
		sum[l] = 0;
	switch (terms) {
	case STRETCH:
		for (q = 0; q < g * m; q += m)
			for (l = 0; l < LANES; l++)
				sum[l] += A1[q + i][l] * N1[q + j][l];
		break;
	case STRETCH | BEND:
		for (q = 0; q < g * m; q += m)
			for (l = 0; l < LANES; l++)
				sum[l] += A1[q + i][l] * N1[q + j][l] + A2[q + i][l] * N2[q + j][l];
		break;
	default:
		for (q = 0; q < g * m; q += m)
			for (l = 0; l < LANES; l++)
				sum[l] += A0[q + i][l] * N0[q + j][l] + A1[q + i][l] * N1[q + j][l] +
				    A2[q + i][l] * N2[q + j][l];
	}
	for (l = 0; l < LANES; l++)
		e[l] = sum[l];
}

/* Room for a span's m = p + 1 values at each of up to p + 1 points. */
#define TABLE	((DM_MAXDEG + 1) * (DM_MAXDEG + 1))
/* Room for the gaps of degree up to p. */
#define GAPS	(DM_MAXDEG * (DM_MAXDEG + 1) / 2 + 1)

/*
 * The derivatives come from the lower-degree functions (NURBS Book eq.
 * 2.7): N'_{i,p} = p (N_{i,p-1} / (U_{i+p} - U_i) - N_{i+1,p-1} /
 * (U_{i+p+1} - U_{i+1})), applied once for N' and twice for N''.  With the
 * knot gaps of a span worked out once (their reciprocals, for A2.2 too),
 * each Gauss point costs the A2.2 recurrences of degrees p - 1 and p - 2
 * without a division, cheaper than A2.3 at degree p.
 *
 * The non-empty spans go LANES at a time, in order.  A group's values at
 * all its Gauss points are tabulated first (row q, N*[q m + j]), then each
 * element entry is one sum over q, and the elements are added to K span
 * by span in order: every span's doubles, and the order they are added
 * in, are those of working the spans one by one, so K does not depend on
 * how they were grouped.  Only the terms in use are summed: a term left
 * out is exactly 0.
 */
void
stiffness_add(int n, int p, const double *U, double alpha, double beta,
    double gamma, double *K)
{
	double gx[DM_MAXDEG + 1], gw[DM_MAXDEG + 1];
	lane W[2 * DM_MAXDEG + 2], c[DM_MAXDEG + 2], d[DM_MAXDEG + 2];
	lane g0[GAPS], g1[GAPS], g2[GAPS];
	lane L[DM_MAXDEG + 3], M[DM_MAXDEG + 3], D1[DM_MAXDEG + 3];
	lane N0[TABLE], N1[TABLE], N2[TABLE], A0[TABLE], A1[TABLE], A2[TABLE];
	lane E[TABLE], a, h, u, wt;
	double *Krow;
	int span[LANES], g, s, q, i, j, l, nl, m = p + 1;
	int bend = beta != 0 && p >= 2, mass = gamma != 0;
	int terms = (mass ? MASS : 0) | (alpha != 0 ? STRETCH : 0) | (bend ? BEND : 0);

	g = mass ? p + 1 : p;
	gauss_legendre(g, gx, gw);
	/* Entries no group writes stay 0: c and d at their ends, unused terms. */
	memset(c, 0, sizeof c);
	memset(d, 0, sizeof d);
	memset(L, 0, sizeof L);
	memset(M, 0, sizeof M);
	memset(D1, 0, sizeof D1);
	memset(N0, 0, sizeof N0);
	memset(N2, 0, sizeof N2);
	memset(A0, 0, sizeof A0);
	memset(A2, 0, sizeof A2);
	s = p;
	while ((nl = lane_group(U, n, p, &s, span, W)) > 0) {
		/*
		 * Function j of a span is N_{s-p+j}: its degree p - 1 part
		 * N_{s-p+j,p-1} has support [U[s-p+j], U[s+j]], its degree
		 * p - 2 part N_{s-p+j,p-2} [U[s-p+j], U[s+j-1]].
		 */
		for (l = 0; l < LANES; l++) {
			a[l] = W[p][l];
			h[l] = (W[p + 1][l] - W[p][l]) / 2;
		}
		for (j = 1; j <= p; j++)
			for (l = 0; l < LANES; l++)
				c[j][l] = inv_gap(W[p + j][l] - W[j][l]);
		for (j = 2; bend && j <= p; j++)
			for (l = 0; l < LANES; l++)
				d[j][l] = inv_gap(W[p + j - 1][l] - W[j][l]);
		lane_gaps(p - 1, p, W, g1);
		if (bend)
			lane_gaps(p - 2, p, W, g2);
		if (mass)
			lane_gaps(p, p, W, g0);
		for (q = 0; q < g; q++) {
			lane *n0 = N0 + q * m, *n1 = N1 + q * m, *n2 = N2 + q * m;

			for (l = 0; l < LANES; l++) {
				u[l] = a[l] + h[l] * (gx[q] + 1);
				wt[l] = h[l] * gw[q];
			}
			/* L[j] = N_{s-p+j,p-1}, nonzero for j = 1..p. */
			lane_basis(p - 1, p, W, u, g1, L + 1);
			for (j = 0; j < m; j++)
				for (l = 0; l < LANES; l++)
					n1[j][l] = p * (c[j][l] * L[j][l] - c[j + 1][l] * L[j + 1][l]);
			if (bend) {
				/* M[j] = N_{s-p+j,p-2}, nonzero for j = 2..p. */
				lane_basis(p - 2, p, W, u, g2, M + 2);
				for (j = 1; j <= p; j++)
					for (l = 0; l < LANES; l++)
						D1[j][l] = (p - 1) * (d[j][l] * M[j][l] - d[j + 1][l] * M[j + 1][l]);
				for (j = 0; j < m; j++)
					for (l = 0; l < LANES; l++)
						n2[j][l] = p * (c[j][l] * D1[j][l] - c[j + 1][l] * D1[j + 1][l]);
			}
			if (mass)
				lane_basis(p, p, W, u, g0, n0);
			for (j = 0; j < m; j++)
				for (l = 0; l < LANES; l++)
					A1[q * m + j][l] = wt[l] * alpha * n1[j][l];
			for (j = 0; bend && j < m; j++)
				for (l = 0; l < LANES; l++)
					A2[q * m + j][l] = wt[l] * beta * n2[j][l];
			for (j = 0; mass && j < m; j++)
				for (l = 0; l < LANES; l++)
					A0[q * m + j][l] = wt[l] * gamma * n0[j][l];
		}
		for (i = 0; i < m; i++)
			for (j = i; j < m; j++)
				element_entry(terms, g, m, i, j, A0, N0, A1, N1, A2, N2, E[i * m + j]);
		for (l = 0; l < nl; l++)
			for (i = 0; i < m; i++) {
				Krow = K + (size_t)(span[l] - p + i) * (size_t)m;
				for (j = i; j < m; j++)
					Krow[j - i] += E[i * m + j][l];
			}
	}
}

int
stiffness_finite(const double *K, size_t len, const char *file, long line,
    struct dm_err *e)
{
	size_t i;

	for (i = 0; i < len; i++)
		if (!isfinite(K[i]))
			return dm_errc(e, DM_ENUMERIC, file, line,
			    "the stiffness matrix overflows a double (stiffness too large or knot spans too short)");
	return 0;
}

double
stiffness_energy(int n, int p, const double *K, const double *x, int stride)
{
	double e = 0, r;
	int i, k;

	/* x^T K x from the upper band: the diagonal once, the rest twice. */
	for (i = 0; i < n; i++) {
		r = K[(size_t)i * (size_t)(p + 1)] * x[(size_t)i * stride];
		for (k = 1; k <= p && i + k < n; k++)
			r += 2 * K[(size_t)i * (size_t)(p + 1) + k] * x[(size_t)(i + k) * stride];
		e += r * x[(size_t)i * stride];
	}
	return e / 2;
}

double
stiffness_energy_quad(int n, int p, const double *U, double alpha,
    double beta, const double *x, int stride, int ncol, size_t cstride)
{
	double gx[DM_MAXDEG + 1], gw[DM_MAXDEG + 1];
	double ders[3 * (DM_MAXDEG + 1)];
	double a, b, h, u, d1, d2, e = 0;
	int s, q, j, c, nd = p < 2 ? p : 2;

	gauss_legendre(p, gx, gw);
	for (s = p; s < n; s++) {
		a = U[s];
		b = U[s + 1];
		if (!(b > a))
			continue;
		h = (b - a) / 2;
		for (q = 0; q < p; q++) {
			u = a + h * (gx[q] + 1);
			basis_ders(s, u, p, nd, U, ders);
			for (c = 0; c < ncol; c++) {
				const double *xc = x + c * cstride;

				d1 = d2 = 0;
				for (j = 0; j <= p; j++) {
					double xj = xc[(size_t)(s - p + j) * stride];

					d1 += ders[(p + 1) + j] * xj;
					if (p >= 2)
						d2 += ders[2 * (p + 1) + j] * xj;
				}
				e += h * gw[q] * (alpha * d1 * d1 + beta * d2 * d2);
			}
		}
	}
	return e / 2;
}
