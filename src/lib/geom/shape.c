/*
 * shape.c - an object's size and closedness, as the CAD writers state
 * them.
 */
#include <math.h>
#include <string.h>

#include "basis.h"
#include "dmlimits.h"
#include "shape.h"

double
shape_extent(const double *P, size_t n)
{
	double lo, hi, size = 0;
	size_t i;
	int k;

	for (k = 0; k < 3; k++) {
		lo = hi = P[k];
		for (i = 1; i < n; i++) {
			lo = fmin(lo, P[4 * i + k]);
			hi = fmax(hi, P[4 * i + k]);
		}
		size = fmax(size, hi - lo);
	}
	return size;
}

int
shape_curve_closed(const struct dm_curve *c, double eps)
{
	double a[3], b[3];

	curve_point(c, curve_tmin(c), a);
	curve_point(c, curve_tmax(c), b);
	return hypot(hypot(a[0] - b[0], a[1] - b[1]), a[2] - b[2]) <= eps;
}

/*
 * The point of net column j (nodes P + j sj + i si, i < n, a curve of
 * degree p on knots U) at the domain's start (end 0) or end (end 1), in
 * homogeneous form x w, y w, z w, w.  O(p).
 */
static void
column_end(const double *P, int n, size_t si, size_t sj, int j, int p,
    const double *U, int end, double h[4])
{
	double N[DM_MAXDEG + 1], u = end ? U[n] : U[p];
	int s = find_span(n, p, u, U), i, k;
	const double *q;

	basis_funs(s, u, p, U, N);
	memset(h, 0, 4 * sizeof *h);
	for (i = 0; i <= p; i++) {
		q = P + (size_t)(s - p + i) * si + (size_t)j * sj;
		for (k = 0; k < 3; k++)
			h[k] += N[i] * q[3] * q[k];
		h[3] += N[i] * q[3];
	}
}

/*
 * The same for the net's index i (n of them, si apart; m columns sj
 * apart) in the direction of degree p and knots U.  O(m p).
 */
static int
closed_dir(const double *P, int n, int m, size_t si, size_t sj, int p,
    const double *U, double eps)
{
	double a[4], b[4], ratio = 0;
	int j, k;

	for (j = 0; j < m; j++) {
		column_end(P, n, si, sj, j, p, U, 0, a);
		column_end(P, n, si, sj, j, p, U, 1, b);
		for (k = 0; k < 3; k++)
			if (!(fabs(a[k] / a[3] - b[k] / b[3]) <= eps))
				return 0;
		if (j == 0)
			ratio = a[3] / b[3];
		else if (!(fabs(a[3] / b[3] - ratio) <= 1e-12 * ratio))
			return 0;
	}
	return 1;
}

int
shape_surface_closed(const struct dm_surface *s, int dir, double eps)
{
	if (dir == 0)
		return closed_dir(s->P, s->nu, s->nv, 4 * (size_t)s->nv, 4, s->p, s->U, eps);
	return closed_dir(s->P, s->nv, s->nu, 4, 4 * (size_t)s->nv, s->q, s->V, eps);
}

void
shape_orient(double n[3])
{
	int big = 0, k;

	for (k = 1; k < 3; k++)
		if (fabs(n[k]) > fabs(n[big]))
			big = k;
	if (n[big] < 0)
		for (k = 0; k < 3; k++)
			n[k] = -n[k];
	for (k = 0; k < 3; k++)
		if (n[k] == 0)
			n[k] = 0;	/* no -0 */
}

int
shape_in_plane(const double *P, size_t n, const double nrm[3], double eps)
{
	double d;
	size_t i;
	int k;

	for (i = 0; i < n; i++) {
		for (d = 0, k = 0; k < 3; k++)
			d += (P[4 * i + (size_t)k] - P[k]) * nrm[k];
		if (fabs(d) > eps)
			return 0;
	}
	return 1;
}
