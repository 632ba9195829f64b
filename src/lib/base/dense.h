/*
 * dense.h - small dense linear systems: LU with partial pivoting for a
 * general square matrix, Cholesky for a symmetric positive definite one.
 *
 * For the systems that have no band to exploit: the Newton matrix of the
 * rational derivative iteration (one unknown per lower derivative) and the
 * Schur complement of exact constraints (one row per constraint).  Their
 * orders are bounded by the callers (hundreds, a thousand), so O(n^3) is
 * the price of the few unknowns, never of the control points.
 *
 * An n x n matrix is row-major, a[i * n + j] = A(i, j); every routine
 * works in place and allocates nothing.
 */
#ifndef DM_DENSE_H
#define DM_DENSE_H

/*
 * PA = LU by Gaussian elimination with partial pivoting (Golub & Van Loan,
 * Matrix Computations, sec. 3.4), in place: L (unit lower, its ones not stored) below the
 * diagonal, U on and above it, whole rows interchanged as they are
 * chosen, piv[k] the row swapped with row k at step k (n ints).
 * O(2/3 n^3).  A pivot that is not above 1e-13 of the largest |A(i, j)|
 * (a zero matrix, a NaN, or A singular to working precision) stops it: -1,
 * with a and piv partly overwritten.  0 on success.
 */
int dense_lu_factor(double *a, int n, int *piv);

/*
 * Solve A x = b with the factors of dense_lu_factor: x holds b on entry
 * and x on return.  O(2 n^2).
 */
void dense_lu_solve(const double *a, const int *piv, int n, double *x);

/*
 * Cholesky A = R^T R of a symmetric n x n A, in place: R upper triangular
 * on and above the diagonal, the strict lower triangle read as A's and
 * left alone (only the upper triangle is read), computed a row of R at a
 * time by inner products (Golub & Van Loan, sec. 4.2).  O(n^3 / 3).  A
 * squared pivot that keeps no more than 1e-10 of its diagonal A(i, i)
 * (not positive, NaN, or all but cancelled: row i is within rounding a
 * combination of the rows before it) stops it: -1 with *bad = i, rows
 * 0..i-1 of R complete, so that column i above the diagonal holds
 * R(0..i, 0..i)^-T A(0..i, i) (see dense_chol_depend).  0 on success.
 */
int dense_chol_factor(double *a, int n, int *bad);

/* Solve R^T R x = b, x holding b on entry and x on return.  O(2 n^2). */
void dense_chol_solve(const double *r, int n, double *x);

/*
 * After dense_chol_factor failed at row bad (0 <= bad < n), r its
 * partial factor: the bad coefficients y of the combination of rows
 * 0..bad-1 that row bad leans on, y = A(0..bad, 0..bad)^-1 A(0..bad, bad)
 * (ranges exclusive of bad; when A is a Gram matrix B B^T, the least
 * squares fit of B's row bad by the rows before it, exact when it is
 * their combination).  One back substitution: O(bad^2).
 */
void dense_chol_depend(const double *r, int n, int bad, double *y);

#endif
