/*
 * stiffness.h - the deformation energy of a B-spline curve as a banded
 * matrix (paper sec. 2, eqs. 19-28).
 *
 * With C(t) = sum N_i(t) P_i the energy
 *	U = 1/2 int alpha |C'|^2 + beta |C''|^2 dt
 * is 1/2 P^T K P per coordinate with
 *	K_ij = int alpha N_i' N_j' + beta N_i'' N_j'' dt.
 * N_i and N_j overlap only when |i - j| <= p, so K is banded with half
 * bandwidth p and is kept as its upper band (band.h).  The elastic
 * foundation of rest mode adds gamma int N_i N_j (the mass matrix).
 */
#ifndef DM_STIFFNESS_H
#define DM_STIFFNESS_H

#include <stddef.h>

#include "err.h"

/* The default stiffnesses of dmstiff and dmsolve (-a, -b). */
#define DM_ALPHA	1.0
#define DM_BETA		1.0

/*
 * Add alpha int N'N' + beta int N''N'' + gamma int N N to the upper band K
 * (n * (p + 1) numbers, see band.h), element by element: one element per
 * non-empty knot span, Gauss-Legendre with p points when gamma is 0 (the
 * integrand has degree 2p - 2) and p + 1 points otherwise (degree 2p), so
 * every integral is exact up to rounding.  O(n p^3).
 */
void stiffness_add(int n, int p, const double *U, double alpha, double beta,
    double gamma, double *K);

/*
 * 0 when every one of the len entries of K is finite, else -1 with e
 * filled at file:line: stiffnesses near the largest double, or knot spans
 * near the smallest (K grows as 1 / h^3), overflow.
 */
int stiffness_finite(const double *K, size_t len, const char *file, long line,
    struct dm_err *e);

/* 1/2 x^T K x, for x of n numbers taken every stride doubles. */
double stiffness_energy(int n, int p, const double *K, const double *x, int stride);

/*
 * The same energy, 1/2 int alpha (sum N_i' x_i)^2 + beta (sum N_i'' x_i)^2,
 * summed over ncol columns x + c * cstride (entries stride apart), by
 * quadrature of the curve's own derivatives: no K, and none of the
 * cancellation of x^T K x when K's entries (beta / h^3) dwarf the energy.
 */
double stiffness_energy_quad(int n, int p, const double *U, double alpha,
    double beta, const double *x, int stride, int ncol, size_t cstride);

#endif
