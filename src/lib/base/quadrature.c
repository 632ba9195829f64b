/*
 * quadrature.c - Gauss-Legendre rules, for the element integrals of the
 * stiffness and mass matrices.
 */
#include <math.h>

#include "quadrature.h"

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
