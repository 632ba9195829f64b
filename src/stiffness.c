/*
 * stiffness.c - assembly of the stiffness and mass matrices, span by span
 * (paper eqs. 19-28), with Gauss-Legendre quadrature exact for the degree.
 */
#include <math.h>
#include <stddef.h>

#include "basis.h"
#include "dmlimits.h"
#include "stiffness.h"

static const double pi = 3.14159265358979323846;

void
gauss_legendre(int m, double *x, double *w)
{
	int i, j, it;
	double z, p0, p1, p2, dp = 1;

	/* The roots are symmetric: find the m/2 largest and mirror them. */
	for (i = 0; i < (m + 1) / 2; i++) {
		/* Tricomi's first guess, then Newton on P_m (A&S 22.7.10). */
		z = cos(pi * (i + 0.75) / (m + 0.5));
		for (it = 0; it < 100; it++) {
			p0 = 1;
			p1 = z;
			for (j = 2; j <= m; j++) {
				p2 = ((2 * j - 1) * z * p1 - (j - 1) * p0) / j;
				p0 = p1;
				p1 = p2;
			}
			/* P_m'(z) = m (z P_m - P_{m-1}) / (z^2 - 1). */
			dp = m * (z * p1 - p0) / (z * z - 1);
			{
				double dz = p1 / dp;

				z -= dz;
				if (fabs(dz) < 1e-16)
					break;
			}
		}
		x[m - 1 - i] = z;
		x[i] = -z;
		w[i] = w[m - 1 - i] = 2 / ((1 - z * z) * dp * dp);
	}
	if (m % 2)
		x[m / 2] = 0;
}

void
stiffness_add(int n, int p, const double *U, double alpha, double beta,
    double gamma, double *K)
{
	double gx[DM_MAXDEG + 1], gw[DM_MAXDEG + 1];
	double ders[3 * (DM_MAXDEG + 1)];
	double E[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	double a, b, h, u, wt, ai, bi, gi, *Krow;
	const double *N0 = ders, *N1 = ders + (p + 1), *N2 = ders + 2 * (p + 1);
	int g, s, q, i, j, nd;

	g = gamma != 0 ? p + 1 : p;
	gauss_legendre(g, gx, gw);
	nd = p < 2 ? p : 2;
	for (s = p; s < n; s++) {
		a = U[s];
		b = U[s + 1];
		if (!(b > a))
			continue;	/* an empty span carries no element */
		h = (b - a) / 2;
		/* Element matrix of the p + 1 functions N[s-p..s], upper half. */
		for (i = 0; i <= p; i++)
			for (j = i; j <= p; j++)
				E[i * (p + 1) + j] = 0;
		for (q = 0; q < g; q++) {
			u = a + h * (gx[q] + 1);
			wt = h * gw[q];
			basis_ders(s, u, p, nd, U, ders);
			for (i = 0; i <= p; i++) {
				gi = wt * gamma * N0[i];
				ai = p >= 1 ? wt * alpha * N1[i] : 0;
				bi = p >= 2 ? wt * beta * N2[i] : 0;
				for (j = i; j <= p; j++) {
					double v = gi * N0[j];

					if (p >= 1)
						v += ai * N1[j];
					if (p >= 2)
						v += bi * N2[j];
					E[i * (p + 1) + j] += v;
				}
			}
		}
		for (i = 0; i <= p; i++) {
			Krow = K + (size_t)(s - p + i) * (size_t)(p + 1);
			for (j = i; j <= p; j++)
				Krow[j - i] += E[i * (p + 1) + j];
		}
	}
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
