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

/* 1 / (U[hi] - U[lo]), or 0 for an empty support (the function is 0). */
static double
inv_gap(const double *U, int hi, int lo)
{
	double d = U[hi] - U[lo];

	return d > 0 ? 1 / d : 0;
}

/* The terms of the element integrand: mass, stretching, bending. */
enum { MASS = 1, STRETCH = 2, BEND = 4 };

/* Room for the m = p + 1 values of a span at each of up to p + 1 points. */
#define TABLE	((DM_MAXDEG + 1) * (DM_MAXDEG + 1))
/* Room for basis_gaps() of degree up to p. */
#define GAPS	(DM_MAXDEG * (DM_MAXDEG + 1) / 2 + 1)

/*
 * The derivatives come from the lower-degree functions (NURBS Book eq.
 * 2.7): N'_{i,p} = p (N_{i,p-1} / (U_{i+p} - U_i) - N_{i+1,p-1} /
 * (U_{i+p+1} - U_{i+1})), applied once for N' and twice for N''.  With the
 * knot gaps of a span worked out once (their reciprocals, for A2.2 too:
 * basis_gaps), each Gauss point costs the A2.2 recurrences of degrees
 * p - 1 and p - 2 without a division, cheaper than A2.3 at degree p.
 *
 * A span's values at all its Gauss points are tabulated first (row q,
 * N*[q m + j]); each element entry is then one sum over q kept in a
 * register.  Only the terms in use are summed: a term left out is exactly
 * 0, so the doubles added, and their order, are those of the full sum.
 */
void
stiffness_add(int n, int p, const double *U, double alpha, double beta,
    double gamma, double *K)
{
	double gx[DM_MAXDEG + 1], gw[DM_MAXDEG + 1];
	double c[DM_MAXDEG + 2], d[DM_MAXDEG + 2];
	double g0[GAPS], g1[GAPS], g2[GAPS];
	double L[DM_MAXDEG + 3], M[DM_MAXDEG + 3], D1[DM_MAXDEG + 3];
	double N0[TABLE], N1[TABLE], N2[TABLE], A0[TABLE], A1[TABLE], A2[TABLE];
	double a, b, h, u, wt, e, *Krow, *n1, *n2;
	int g, s, q, i, j, m = p + 1;
	int bend = beta != 0 && p >= 2, mass = gamma != 0;
	int terms = (mass ? MASS : 0) | (alpha != 0 ? STRETCH : 0) | (bend ? BEND : 0);

	g = mass ? p + 1 : p;
	gauss_legendre(g, gx, gw);
	/* Entries no span writes stay 0: c and d at their ends, unused terms. */
	for (j = 0; j < DM_MAXDEG + 2; j++)
		c[j] = d[j] = 0;
	for (i = 0; i < g * m; i++)
		N0[i] = N1[i] = N2[i] = A0[i] = A1[i] = A2[i] = 0;
	for (j = 0; j < DM_MAXDEG + 3; j++)
		L[j] = M[j] = D1[j] = 0;
	for (s = p; s < n; s++) {
		a = U[s];
		b = U[s + 1];
		if (!(b > a))
			continue;	/* an empty span carries no element */
		h = (b - a) / 2;
		/*
		 * Function j of the span is N_{s-p+j}: its degree p - 1 part
		 * N_{s-p+j,p-1} has support [U[s-p+j], U[s+j]], its degree
		 * p - 2 part N_{s-p+j,p-2} [U[s-p+j], U[s+j-1]].
		 */
		for (j = 1; j <= p; j++)
			c[j] = inv_gap(U, s + j, s - p + j);
		for (j = 2; bend && j <= p; j++)
			d[j] = inv_gap(U, s + j - 1, s - p + j);
		basis_gaps(s, p - 1, U, g1);
		if (bend)
			basis_gaps(s, p - 2, U, g2);
		if (mass)
			basis_gaps(s, p, U, g0);
		for (q = 0; q < g; q++) {
			u = a + h * (gx[q] + 1);
			wt = h * gw[q];
			n1 = N1 + q * m;
			n2 = N2 + q * m;
			/* L[j] = N_{s-p+j,p-1}, nonzero for j = 1..p. */
			basis_funs_gaps(s, u, p - 1, U, g1, L + 1);
			for (j = 0; j < m; j++)
				n1[j] = p * (c[j] * L[j] - c[j + 1] * L[j + 1]);
			if (bend) {
				/* M[j] = N_{s-p+j,p-2}, nonzero for j = 2..p. */
				basis_funs_gaps(s, u, p - 2, U, g2, M + 2);
				for (j = 1; j <= p; j++)
					D1[j] = (p - 1) * (d[j] * M[j] - d[j + 1] * M[j + 1]);
				for (j = 0; j < m; j++)
					n2[j] = p * (c[j] * D1[j] - c[j + 1] * D1[j + 1]);
			}
			if (mass)
				basis_funs_gaps(s, u, p, U, g0, N0 + q * m);
			for (j = 0; j < m; j++)
				A1[q * m + j] = wt * alpha * n1[j];
			for (j = 0; bend && j < m; j++)
				A2[q * m + j] = wt * beta * n2[j];
			for (j = 0; mass && j < m; j++)
				A0[q * m + j] = wt * gamma * N0[q * m + j];
		}
		for (i = 0; i < m; i++) {
			Krow = K + (size_t)(s - p + i) * (size_t)m;
			for (j = i; j < m; j++) {
				e = 0;
				switch (terms) {
				case STRETCH:
					for (q = 0; q < g * m; q += m)
						e += A1[q + i] * N1[q + j];
					break;
				case STRETCH | BEND:
					for (q = 0; q < g * m; q += m)
						e += A1[q + i] * N1[q + j] + A2[q + i] * N2[q + j];
					break;
				default:
					for (q = 0; q < g * m; q += m)
						e += A0[q + i] * N0[q + j] + A1[q + i] * N1[q + j] +
						    A2[q + i] * N2[q + j];
				}
				Krow[j - i] += e;
			}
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
			return dm_errf(e, file, line,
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
