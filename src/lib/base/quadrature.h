/*
 * quadrature.h - numerical integration on [-1, 1].
 */
#ifndef DM_QUADRATURE_H
#define DM_QUADRATURE_H

/*
 * The m-point Gauss-Legendre rule on [-1, 1], m >= 1: nodes x (ascending)
 * and weights w, m numbers each, by Newton's method on the Legendre
 * polynomial P_m (three-term recurrence, A&S 22.7.10).  Exact for
 * polynomials of degree 2m - 1.  O(m^2) per Newton step; no failure.
 */
void gauss_legendre(int m, double *x, double *w);

#endif
