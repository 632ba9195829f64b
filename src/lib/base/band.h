/*
 * band.h - symmetric banded matrices: storage, Cholesky factorisation,
 * solves and a condition estimate, all O(n p) or O(n p^2).
 *
 * A symmetric n x n matrix of half bandwidth p is kept as its upper band,
 * the layout of struct dm_stiffness (format.h):
 *
 *	a[i * (p + 1) + k] = A(i, i + k),  0 <= k <= p,
 *
 * with the entries past column n - 1 zero.  No n x n array is ever made.
 */
#ifndef DM_BAND_H
#define DM_BAND_H

#include <stddef.h>

/* A(i, j) for any i, j (0 outside the band). */
double band_get(int n, int p, const double *a, int i, int j);
/* A(i, j) += v, for |i - j| <= p. */
void band_add(int n, int p, double *a, int i, int j, double v);

/* y = A x (x and y distinct). */
void band_mul(int n, int p, const double *a, const double *x, double *y);
/* The 1-norm (= infinity norm, A is symmetric). */
double band_norm1(int n, int p, const double *a);

/*
 * Cholesky A = U^T U in place (U upper triangular, same band), Golub & Van
 * Loan alg. 4.3.5 restricted to the band: O(n p^2).  A pivot that is not
 * positive, or that keeps less than a relative 1e-14 of its row's diagonal
 * (everything else cancelled), means A is singular to working precision:
 * -1 with *bad set to that row.  0 on success.
 */
int band_cholesky(int n, int p, double *a, int *bad);

/*
 * Solve U^T U x = b for nrhs right-hand sides, b[r * n + i] (column r),
 * overwritten by x.  O(n p) per right-hand side.
 */
void band_solve(int n, int p, const double *u, double *b, int nrhs);

/*
 * An estimate of |A^-1|_1 from the factor U: Hager's method as refined by
 * Higham (Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed.,
 * alg. 15.4, with the extra alternating-sign vector), three banded solves:
 * O(n p).  It is a lower bound that is almost always within a factor 3 of
 * the truth.  work: 3 n doubles.
 */
double band_inv_norm1(int n, int p, const double *u, double *work);
/* The 1-norm condition number |A|_1 |A^-1|_1, estimated as above. */
double band_condest(int n, int p, const double *a, const double *u, double *work);

#endif
