/*
 * knot.c - knot refinement (The NURBS Book A5.4) and Bezier decomposition
 * by refinement, in homogeneous space.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "basis.h"
#include "dmlimits.h"
#include "knot.h"
#include "mem.h"

/* X ascending, strictly inside (U[p], U[n]), no interior knot above p: O(n + nx). */
static int
refine_check(const struct dm_curve *c, const double *X, int nx, struct dm_err *e)
{
	const double *U = c->U;
	int i, j, k, mult;

	if ((long long)c->n + nx > DM_MAXCP)
		return dm_errc(e, DM_ELIMIT, c->file, c->line,
		    "%d control points after refinement exceed the limit of %ld",
		    c->n + nx, (long)DM_MAXCP);
	for (i = 0; i < nx; i++) {
		if (!(X[i] > U[c->p] && X[i] < U[c->n]))
			return dm_errf(e, c->file, c->line,
			    "knot to insert is not inside the domain");
		if (i > 0 && X[i] < X[i - 1])
			return dm_errf(e, c->file, c->line, "knots to insert are not ascending");
	}
	/* both ascending: one merged pass counts each value's multiplicity */
	for (i = 0, k = 0; i < nx; i = j) {
		for (j = i; j < nx && X[j] == X[i]; j++)
			;
		mult = j - i;
		for (; k < c->n + c->p + 1 && U[k] < X[i]; k++)
			;
		for (; k < c->n + c->p + 1 && U[k] == X[i]; k++)
			mult++;
		if (mult > c->p)
			return dm_errf(e, c->file, c->line,
			    "refinement would give an interior knot multiplicity %d, above the degree %d",
			    mult, c->p);
	}
	return 0;
}

int
knot_refine(const struct dm_curve *c, const double *X, int nx,
    struct dm_curve *out, struct dm_err *e)
{
	int n = c->n - 1, p = c->p, m = n + p + 1, r = nx - 1, a, b, i, j, k, l, q;
	const double *U = c->U;
	double *Pw, *Qw, *Ub;
	struct dm_curve t;

	if (refine_check(c, X, nx, e) < 0)
		return -1;
	if (curve_alloc(&t, c->n + nx, p, e) < 0)
		return -1;
	Pw = mem_alloc(4 * (size_t)c->n, sizeof *Pw);
	if (Pw == NULL) {
		curve_free(&t);
		return dm_errc(e, DM_ENOMEM, c->file, c->line, "out of memory");
	}
	for (i = 0; i <= n; i++) {
		double w = c->P[4 * i + 3];

		for (q = 0; q < 3; q++)
			Pw[4 * i + q] = c->P[4 * i + q] * w;
		Pw[4 * i + 3] = w;
	}
	Qw = t.P;
	Ub = t.U;
	if (nx == 0) {
		memcpy(Qw, Pw, 4 * (size_t)c->n * sizeof *Qw);
		memcpy(Ub, U, (size_t)(m + 1) * sizeof *Ub);
	} else {
		/* A5.4, with n the last index as the book writes it */
		a = find_span(c->n, p, X[0], U);
		b = find_span(c->n, p, X[r], U) + 1;
		for (j = 0; j <= a - p; j++)
			memcpy(Qw + 4 * j, Pw + 4 * j, 4 * sizeof *Qw);
		for (j = b - 1; j <= n; j++)
			memcpy(Qw + 4 * (j + r + 1), Pw + 4 * j, 4 * sizeof *Qw);
		for (j = 0; j <= a; j++)
			Ub[j] = U[j];
		for (j = b + p; j <= m; j++)
			Ub[j + r + 1] = U[j];
		i = b + p - 1;
		k = b + p + r;
		for (j = r; j >= 0; j--) {
			while (X[j] <= U[i] && i > a) {
				memcpy(Qw + 4 * (k - p - 1), Pw + 4 * (i - p - 1), 4 * sizeof *Qw);
				Ub[k] = U[i];
				k--;
				i--;
			}
			memcpy(Qw + 4 * (k - p - 1), Qw + 4 * (k - p), 4 * sizeof *Qw);
			for (l = 1; l <= p; l++) {
				int ind = k - p + l;
				double alfa = Ub[k + l] - X[j];

				if (alfa == 0)
					memcpy(Qw + 4 * (ind - 1), Qw + 4 * ind, 4 * sizeof *Qw);
				else {
					alfa /= Ub[k + l] - U[i - p + l];
					for (q = 0; q < 4; q++)
						Qw[4 * (ind - 1) + q] = alfa * Qw[4 * (ind - 1) + q] +
						    (1 - alfa) * Qw[4 * ind + q];
				}
			}
			Ub[k] = X[j];
			k--;
		}
	}
	free(Pw);
	/* back to Cartesian; a B-spline keeps w = 1 exactly */
	for (i = 0; i < t.n; i++) {
		double w = Qw[4 * i + 3];

		if (c->rational)
			for (q = 0; q < 3; q++)
				Qw[4 * i + q] /= w;
		else
			Qw[4 * i + 3] = 1;
	}
	t.rational = c->rational;
	t.file = c->file;
	t.line = c->line;
	if (c->name != NULL && (t.name = strdup(c->name)) == NULL) {
		curve_free(&t);
		return dm_errc(e, DM_ENOMEM, c->file, c->line, "out of memory");
	}
	*out = t;
	return 0;
}

int
knot_bezier(const struct dm_curve *c, struct dm_curve *out, struct dm_err *e)
{
	double *X;
	int i, j, nx = 0, mult, rc;

	if ((X = malloc(((size_t)c->n * (size_t)c->p + 1) * sizeof *X)) == NULL)
		return dm_errc(e, DM_ENOMEM, c->file, c->line, "out of memory");
	for (i = c->p + 1; i < c->n; i = j) {
		for (j = i; j < c->n && c->U[j] == c->U[i]; j++)
			;
		if (c->U[i] > c->U[c->p] && c->U[i] < c->U[c->n])
			for (mult = j - i; mult < c->p; mult++)
				X[nx++] = c->U[i];
	}
	rc = knot_refine(c, X, nx, out, e);
	free(X);
	return rc;
}
