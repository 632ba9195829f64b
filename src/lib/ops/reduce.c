/*
 * reduce.c - dmreduce's document operation: fewer control points by the
 * L2 projection onto knots that knot removal chose, by knot removal
 * within a tolerance, or by the naive re-interpolation of every k-th
 * node point; and the deviation that costs, bounded (hs_deviation) and
 * measured by point inversion.
 *
 * Everything is done on the homogeneous block spline of hspline.h, so a
 * surface's rows (u) or columns (v) are reduced at once with the same
 * knots, as the curve whose points are the blocks: one code for curves
 * and both directions of surfaces, and rational objects reduced in
 * homogeneous space, where they are B-splines.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "band.h"
#include "basis.h"
#include "dmlimits.h"
#include "fit.h"
#include "hspline.h"
#include "invert.h"
#include "knotop.h"
#include "mem.h"
#include "quadrature.h"
#include "reduce.h"
#include "solve.h"

/* Doublings and halvings of the removal's tolerance searches: 2^64 of range. */
/*
 * Knots inside each span for the bound (hs_deviation): its excess over
 * the largest deviation shrinks as 1/(r + 1)^2 (on the face, r = 3 brings
 * a bound of 7.5 for 0.68 measured to 0.76), its memory as (r + 1); r is
 * the largest up to 3 whose refined difference stays within BOUND_POINTS
 * 4D points.
 */
#define BOUND_POINTS (1L << 22)

static int
bound_split(const struct hspline *h)
{
	double size = (double)h->n * h->k;
	int r;

	for (r = 3; r > 0; r--)
		if (size * (r + 1) <= BOUND_POINTS)
			break;
	return r;
}

/* Removals whose bound is below EXACT times the scale are exact but for rounding. */
#define EXACT 1e-12

/* The count asked for a direction of n points, degree p, in *N; -1 for n too small. */
static int
target(const struct reduce_opts *o, const struct hspline *h, int *N, struct dm_err *e)
{
	long want = o->n;

	if (want == 0)
		want = (long)floor((double)h->n * o->share / 100 + 0.5);
	if (o->n > h->n)
		return dm_errf(e, h->file, h->line,
		    "%ld control points asked, but there are only %d", o->n, h->n);
	if (o->n > 0 && o->n < h->p + 1)
		return dm_errf(e, h->file, h->line,
		    "%ld control points are too few for degree %d (at least %d)", o->n, h->p,
		    h->p + 1);
	if (want < h->p + 1)
		want = h->p + 1;
	*N = (int)(want < h->n ? want : h->n);
	return 0;
}

static int
copy(const struct hspline *h, struct hspline *out, struct dm_err *e)
{
	return hs_refine(h, NULL, 0, out, e);
}

/* out: h after removing every knot that goes within tau (hs_remove). */
static int
removal(const struct hspline *h, double tau, struct hspline *out, double *spent,
    struct dm_err *e)
{
	int removed;

	if (copy(h, out, e) < 0)
		return -1;
	if (hs_remove(out, NAN, 0, tau, &removed, spent, e) < 0) {
		hs_free(out);
		return -1;
	}
	return 0;
}

/* The largest Cartesian coordinate of h's points: the scale of its tolerances. */
static double
scale(const struct hspline *h)
{
	double s = 0;
	size_t i, D = (size_t)HS_DIM(h);

	for (i = 0; i < (size_t)h->n * D; i++)
		if (i % 4 != 3)
			s = fmax(s, fabs(h->P[i] / h->P[i - i % 4 + 3]));
	return s > 0 ? s : 1;
}

/*
 * U (N + p + 1 knots) from r's (r->n <= N, knots a sub-multiset of h's),
 * made up to N with N - r->n of the knots of h that r lacks, evenly
 * spread over them.  O(n).
 */
static void
pad_knots(const struct hspline *h, const struct hspline *r, int N, double *U)
{
	int nh = h->n + h->p + 1, nr = r->n + r->p + 1, i, j, nx = 0, need = N - r->n;
	int k = 0, take = 0, out = 0;

	/* how many r lacks, then a second merge taking the chosen ones */
	for (i = 0, j = 0; i < nh; ) {
		if (j < nr && r->U[j] < h->U[i])
			j++;
		else if (j < nr && r->U[j] == h->U[i])
			i++, j++;
		else
			i++, nx++;
	}
	for (i = 0, j = 0; i < nh; i++) {
		if (j < nr && r->U[j] == h->U[i]) {
			U[out++] = h->U[i];
			j++;
			continue;
		}
		/* missing: the take-th chosen is number (2 take + 1) nx / (2 need) of them */
		if (take < need && k == (int)(((long long)2 * take + 1) * nx / (2LL * need))) {
			U[out++] = h->U[i];
			take++;
		}
		k++;
	}
}

/* h's homogeneous point at t, in span s: D numbers into x. */
static void
hs_point(const struct hspline *h, int s, double t, double *x)
{
	double N[DM_MAXDEG + 1];
	int D = HS_DIM(h), j, r;

	basis_funs(s, t, h->p, h->U, N);
	memset(x, 0, sizeof *x * (size_t)D);
	for (j = 0; j <= h->p; j++)
		for (r = 0; r < D; r++)
			x[r] += N[j] * h->P[(size_t)D * (size_t)(s - h->p + j) + (size_t)r];
}

/* The p-th derivative's size on span s of h: constant there; the largest over the blocks. */
static double
top_deriv(const struct hspline *h, int s, double *ders, double *x)
{
	int p = h->p, D = HS_DIM(h), j, r, q;
	double big = 0;

	basis_ders(s, (h->U[s] + h->U[s + 1]) / 2, p, p, h->U, ders);
	memset(x, 0, sizeof *x * (size_t)D);
	for (j = 0; j <= p; j++)
		for (r = 0; r < D; r++)
			x[r] += ders[p * (p + 1) + j] * h->P[(size_t)D * (size_t)(s - p + j) + (size_t)r];
	for (q = 0; q < h->k; q++) {
		double sum = 0;

		for (r = 0; r < (h->rational ? 4 : 3); r++)
			sum += x[4 * q + r] * x[4 * q + r];
		big = fmax(big, sqrt(sum));
	}
	return big;
}

/*
 * Jump of the p-th derivative from span a to span b of h, the largest
 * over the blocks: x holds span a's derivative, y gets span b's.
 */
static double
top_jump(const struct hspline *h, int b, double *ders, const double *x, double *y)
{
	int q, r;
	double big = 0;

	top_deriv(h, b, ders, y);
	for (q = 0; q < h->k; q++) {
		double sum = 0;

		for (r = 0; r < (h->rational ? 4 : 3); r++)
			sum += (y[4 * q + r] - x[4 * q + r]) * (y[4 * q + r] - x[4 * q + r]);
		big = fmax(big, sqrt(sum));
	}
	return big;
}

/*
 * N knots equidistributing the error density of spline approximation
 * (de Boor, A Practical Guide to Splines, ch. XII, the idea of NEWNOT):
 * the error of the best approximation of order p + 1 on a span of length
 * l goes as l^(p+1) |f^(p+1)|, so the knots that share it equally split
 * int |f^(p+1)|^(1/(p+1)) into equal parts.  For the spline h, f^(p) is
 * constant on each span and f^(p+1) is its jumps, spread over the two
 * spans beside each knot; a floor of 1/100 of the mean keeps knots in
 * stretches where h is one polynomial.  The density is piecewise
 * constant, so its integral is inverted exactly.  O(n (p^2 + p D)).
 */
static int
equidistribute(const struct hspline *h, int N, double *U, struct dm_err *e)
{
	int p = h->p, D = HS_DIM(h), ns = 0, s, i, j, prev = -1;
	double *g, *x, *y, *ders, tot = 0, a = h->U[p], b = h->U[h->n];

	g = mem_work((size_t)h->n, 2, "reduction", e);	/* density, span start */
	x = mem_work((size_t)D, 2, "reduction", e);
	ders = mem_work((size_t)p + 1, (size_t)p + 1, "reduction", e);
	if (g == NULL || x == NULL || ders == NULL) {
		free(g);
		free(x);
		free(ders);
		return -1;
	}
	y = x + D;
	for (s = p; s < h->n; s++) {
		double len = h->U[s + 1] - h->U[s], jmp;

		if (!(len > 0))
			continue;
		g[2 * ns + 1] = h->U[s];
		if (prev < 0)
			top_deriv(h, s, ders, y);
		else {
			double plen = h->U[prev + 1] - h->U[prev];

			jmp = top_jump(h, s, ders, x, y) / (plen + len);
			g[2 * (ns - 1)] += jmp;
			g[2 * ns] = jmp;
		}
		if (prev < 0)
			g[0] = 0;
		memcpy(x, y, sizeof *x * (size_t)D);
		prev = s;
		ns++;
	}
	for (i = 0; i < ns; i++) {
		double len = (i + 1 < ns ? g[2 * i + 3] : b) - g[2 * i + 1];

		g[2 * i] = pow(g[2 * i], 1.0 / (p + 1));
		tot += g[2 * i] * len;
	}
	for (i = 0, tot = tot > 0 ? tot / (b - a) / 100 : 1, a = 0; i < ns; i++) {
		double len = (i + 1 < ns ? g[2 * i + 3] : b) - g[2 * i + 1];

		g[2 * i] = fmax(g[2 * i], tot);
		a += g[2 * i] * len;
	}
	/* a: the integral; the j-th knot where the running integral reaches j a / (N - p) */
	for (j = 0; j <= p; j++) {
		U[j] = h->U[p];
		U[N + j] = b;
	}
	for (i = 0, j = 1, tot = 0; j < N - p && i < ns; ) {
		double len = (i + 1 < ns ? g[2 * i + 3] : b) - g[2 * i + 1];
		double want = a * j / (N - p), piece = g[2 * i] * len;

		if (tot + piece >= want || i == ns - 1) {
			double u = g[2 * i + 1] + (want - tot) / g[2 * i];

			U[p + j] = u;
			j++;
		} else {
			tot += piece;
			i++;
		}
	}
	/* rounding could leave knots unordered or at the end: uniform ones then */
	for (j = 1; j < N - p; j++)
		if (!(U[p + j] > U[p + j - 1] && U[p + j] < b))
			break;
	for (i = 1; j < N - p && i < N - p; i++)
		U[p + i] = h->U[p] + (b - h->U[p]) * i / (N - p);
	free(g);
	free(x);
	free(ders);
	return 0;
}

/*
 * The knots of N control points for h (N < h->n), r being h with the
 * knots that go exactly removed (their removal costs a bound of rounding
 * size, as knots inserted into a simpler curve): when r has no more than
 * N points, its knots are kept and made up to N with knots that went
 * (pad_knots), so the shape is kept exactly; else the N knots
 * equidistribute the error density of r.  O(n p D).
 */
static int
choose_knots(const struct hspline *h, const struct hspline *r, int N, double *U,
    struct dm_err *e)
{
	if (r->n <= N) {
		pad_knots(h, r, N, U);
		return 0;
	}
	return equidistribute(r, N, U, e);
}

/*
 * Gauss-Legendre's sums for the projection of h onto the knots U: over
 * every piece between consecutive knots of either, where both are one
 * polynomial, p + 1 points; A's upper band and R = N^T X (row-major).
 */
static void
assemble(const struct hspline *h, const double *U, int N, double *a, double *R, double *X)
{
	double gx[DM_MAXDEG + 1], gw[DM_MAXDEG + 1], No[DM_MAXDEG + 1];
	int p = h->p, g = p + 1, D = HS_DIM(h), s, so = p, q, i, j, r;
	size_t w = (size_t)p + 1;

	gauss_legendre(g, gx, gw);
	for (s = p; s < h->n; s++) {
		double lo = h->U[s], hi;

		if (!(h->U[s] < h->U[s + 1]))
			continue;
		for (; lo < h->U[s + 1]; lo = hi) {
			double mid, half;

			while (so < N - 1 && U[so + 1] <= lo)
				so++;
			hi = fmin(h->U[s + 1], U[so + 1]);
			mid = (lo + hi) / 2;
			half = (hi - lo) / 2;
			for (q = 0; q < g && half > 0; q++) {
				double t = mid + half * gx[q], wt = half * gw[q];

				hs_point(h, s, t, X);
				basis_funs(so, t, p, U, No);
				for (i = 0; i <= p; i++) {
					double *row = a + (size_t)(so - p + i) * w;
					double *Rr = R + (size_t)D * (size_t)(so - p + i);

					for (j = i; j <= p; j++)
						row[j - i] += wt * No[i] * No[j];
					for (r = 0; r < D; r++)
						Rr[r] += wt * No[i] * X[r];
				}
			}
		}
	}
}

/*
 * out: the N control points on the knots U (a sub-multiset of h's, h
 * clamped) that minimise int |C_h - C_out|^2 over the domain (in 4D:
 * homogeneous), the ends P_0 and P_N-1 kept.  The integrand is a
 * polynomial of degree 2p on each span of h, so p + 1 Gauss-Legendre
 * points a span give the integral exactly; the normal equations are the
 * Gram matrix of the B-splines (banded, half bandwidth p) with the ends'
 * columns on the right-hand side, as fit.c's least squares.  -1 with e
 * filled: memory; class numeric when the system is singular or
 * ill-conditioned to working precision.  O(n p D + N p^2) time, O(N D).
 */
static int
project(const struct hspline *h, const double *U, int N, struct hspline *out,
    struct dm_err *e)
{
	int p = h->p, D = HS_DIM(h), bad, rc = -1;
	size_t w = (size_t)p + 1, ni = (size_t)N - 2, i, r;
	double *a, *R = NULL, *b = NULL, *X = NULL, cond;
	const double *P0 = h->P, *P1 = h->P + (size_t)D * (size_t)(h->n - 1);

	if (hs_alloc(out, N, p, h, e) < 0)
		return -1;
	memcpy(out->U, U, sizeof *U * (size_t)(N + p + 1));
	if ((a = mem_work((size_t)N, w, "reduction", e)) == NULL ||
	    (R = mem_work((size_t)N, (size_t)D, "reduction", e)) == NULL ||
	    (b = mem_work(ni + 1, (size_t)D + 3, "reduction", e)) == NULL ||
	    (X = mem_work((size_t)D, 1, "reduction", e)) == NULL)
		goto done;
	assemble(h, U, N, a, R, X);
	for (i = 1; i + 1 < (size_t)N; i++) {
		for (r = 0; r < (size_t)D; r++) {
			double v = R[(size_t)D * i + r];

			if (i < w)
				v -= a[i] * P0[r];
			if ((size_t)N - 1 - i < w)
				v -= a[i * w + (size_t)N - 1 - i] * P1[r];
			b[r * ni + i - 1] = v;
		}
		if ((size_t)N - 1 - i < w)
			a[i * w + (size_t)N - 1 - i] = 0;
	}
	if (ni > 0) {
		double norm = band_norm1((int)ni, p, a + w);

		if (band_cholesky((int)ni, p, a + w, &bad) < 0) {
			dm_errc(e, DM_ENUMERIC, h->file, h->line,
			    "the reduction's system is singular to working precision (control point %d)",
			    bad + 1);
			goto done;
		}
		cond = norm * band_inv_norm1((int)ni, p, a + w, b + (size_t)D * ni);
		if (!(cond <= DM_MAXCOND)) {
			dm_errc(e, DM_ENUMERIC, h->file, h->line,
			    "the reduction's system cannot be solved accurately: condition estimate ~1e%d",
			    isfinite(cond) ? (int)floor(log10(cond) + 0.5) : 999);
			goto done;
		}
		band_solve((int)ni, p, a + w, b, D);
	}
	memcpy(out->P, P0, sizeof *P0 * (size_t)D);
	memcpy(out->P + (size_t)D * (size_t)(N - 1), P1, sizeof *P1 * (size_t)D);
	for (i = 1; i + 1 < (size_t)N; i++)
		for (r = 0; r < (size_t)D; r++)
			out->P[(size_t)D * i + r] = h->rational || r % 4 != 3 ?
			    b[r * ni + i - 1] : 1;
	rc = 0;
done:
	free(a);
	free(R);
	free(b);
	free(X);
	if (rc < 0)
		hs_free(out);
	return rc;
}

/*
 * out: the naive reduction to N points: the node points C(xi_i), xi_i
 * = (U_i+1 + ... + U_i+p) / p (the Greville abscissae), of N indices
 * round(j (n - 1) / (N - 1)), j = 0 .. N - 1, interpolated at their own
 * abscissae with eq. 9.8's knots (fit_knots, fit_interpolate on [0, 1],
 * mapped back onto the domain).  O(n p + N p D).
 */
static int
naive(const struct hspline *h, int N, struct hspline *out, struct dm_err *e)
{
	int p = h->p, D = HS_DIM(h), j, r, idx, s = p, rc = -1;
	double a = h->U[p], len = h->U[h->n] - a, *t, *b = NULL, *x = NULL, *Un = NULL;

	if ((t = mem_work((size_t)N, 1, "reduction", e)) == NULL ||
	    (Un = mem_work((size_t)N + (size_t)p + 1, 1, "reduction", e)) == NULL ||
	    (b = mem_work((size_t)N, (size_t)D, "reduction", e)) == NULL ||
	    (x = mem_work((size_t)D, 1, "reduction", e)) == NULL)
		goto done;
	for (j = 0; j < N; j++) {
		double xi = 0;
		int k;

		idx = (int)(((long long)2 * j * (h->n - 1) + (N - 1)) / (2LL * (N - 1)));
		for (k = idx + 1; k <= idx + p; k++)
			xi += h->U[k];
		xi /= p;
		while (s < h->n - 1 && xi >= h->U[s + 1])
			s++;
		hs_point(h, s, xi, x);
		for (r = 0; r < D; r++)
			b[(size_t)r * (size_t)N + (size_t)j] = x[r];
		t[j] = j == 0 ? 0 : j == N - 1 ? 1 : (xi - a) / len;
	}
	fit_knots(t, N, N, p, Un);
	if (fit_interpolate(t, N, p, Un, b, D, e) < 0) {
		e->file = h->file;
		e->line = h->line;
		goto done;
	}
	if (hs_alloc(out, N, p, h, e) < 0)
		goto done;
	for (j = 0; j < N + p + 1; j++)
		out->U[j] = j <= p ? a : j >= N ? h->U[h->n] : a + len * Un[j];
	for (j = 0; j < N; j++)
		for (r = 0; r < D; r++)
			out->P[(size_t)D * (size_t)j + (size_t)r] = h->rational || r % 4 != 3 ?
			    b[(size_t)r * (size_t)N + (size_t)j] : 1;
	rc = 0;
done:
	free(t);
	free(Un);
	free(b);
	free(x);
	return rc;
}

/*
 * What the searches of one direction share: h, its cross-direction
 * refinement, the method, and h with its exact knots removed, made at
 * the first projection and kept (it is the same for every N).
 */
struct search {
	const struct hspline *h;
	const struct hs_cross *x;
	int naive;
	struct hspline exact;
};

/* A candidate within: kept in *best when fewer points, or as few and nearer. */
static void
consider(struct hspline *c, double dev, struct hspline *best, double *bdev)
{
	if (best->P == NULL || c->n < best->n || (c->n == best->n && dev < *bdev)) {
		hs_free(best);
		*best = *c;
		*bdev = dev;
	} else
		hs_free(c);
}

/* The candidate of N points by the search's method, and its bound into *dev. */
static int
candidate(struct search *sr, int N, struct hspline *out, double *dev, struct dm_err *e)
{
	const struct hspline *h = sr->h;
	double *U, spent;
	int rc;

	if (sr->naive)
		rc = naive(h, N, out, e);
	else {
		if (sr->exact.P == NULL &&
		    removal(h, scale(h) * EXACT, &sr->exact, &spent, e) < 0)
			return -1;
		if ((U = mem_work((size_t)N + (size_t)h->p + 1, 1, "reduction", e)) == NULL)
			return -1;
		rc = choose_knots(h, &sr->exact, N, U, e);
		if (rc == 0)
			rc = project(h, U, N, out, e);
		free(U);
	}
	if (rc == 0 && (rc = hs_deviation(h, out, sr->x, bound_split(h), dev, e)) < 0)
		hs_free(out);
	return rc;
}

/*
 * The least N with lo < N < hi whose candidate is within tol, by
 * bisection (the deviation falls with N but for rare steps, so a still
 * smaller N may be within too), into *best as consider says.  A candidate that cannot be
 * solved accurately counts as not within.  O(log (hi - lo)) candidates.
 */
static int
bisect(struct search *sr, int lo, int hi, double tol, struct hspline *best, double *bdev,
    struct dm_err *e)
{
	struct hspline f;
	struct dm_err e1;
	double d;
	int mid;

	while (hi - lo > 1) {
		mid = lo + (hi - lo) / 2;
		if (candidate(sr, mid, &f, &d, &e1) < 0) {
			if (e1.cls != DM_ENUMERIC) {
				*e = e1;
				return -1;
			}
			d = INFINITY;
			memset(&f, 0, sizeof f);
		}
		if (d <= tol) {
			consider(&f, d, best, bdev);
			hi = mid;
		} else {
			hs_free(&f);
			lo = mid;
		}
	}
	return 0;
}

/*
 * Within tol: the removal at tol (within by its bound) and the
 * bisection below its count; naively, the bisection below h's count, h
 * itself when no fewer points are within.  Into out, *dev its bound.
 */
static int
within_tol(struct search *sr, double tol, struct hspline *out, double *dev,
    struct dm_err *e)
{
	const struct hspline *h = sr->h;
	double spent;
	int hi = h->n;

	memset(out, 0, sizeof *out);
	*dev = 0;
	if (!sr->naive) {
		if (removal(h, tol, out, &spent, e) < 0)
			return -1;
		if (hs_deviation(h, out, sr->x, bound_split(h), dev, e) < 0) {
			hs_free(out);
			return -1;
		}
		*dev = fmin(*dev, spent);
		hi = out->n + 1;
	}
	if (bisect(sr, h->p, hi, tol, out, dev, e) < 0) {
		hs_free(out);
		return -1;
	}
	return out->P == NULL ? copy(h, out, e) : 0;
}

/*
 * One direction: h (clamped) reduced as o asks, tol the budget left,
 * into out, *dev its bound.
 */
static int
reduce_dir(const struct hspline *h, const struct hs_cross *x, const struct reduce_opts *o,
    double tol, struct hspline *out, double *dev, struct dm_err *e)
{
	struct search sr = { h, x, o->naive, { 0 } };
	int N = 0, rc;

	*dev = 0;
	if (o->tol > 0)
		rc = within_tol(&sr, tol, out, dev, e);
	else if (target(o, h, &N, e) < 0)
		rc = -1;
	else if (N == h->n)
		rc = copy(h, out, e);
	else
		rc = candidate(&sr, N, out, dev, e);
	hs_free(&sr.exact);
	return rc;
}

/* h (of a curve, or a surface in direction d) reduced: a clamped copy first. */
static int
reduce_hs(struct hspline *h, const struct hs_cross *x, const struct reduce_opts *o,
    double tol, struct hspline *out, double *dev, struct dm_err *e)
{
	struct hspline c;
	int rc;

	if (hs_clamp(h, &c, e) < 0)
		return -1;
	rc = reduce_dir(&c, x, o, tol, out, dev, e);
	hs_free(&c);
	return rc;
}

static int
reduce_curve(const struct dm_curve *c, const struct reduce_opts *o, struct dm_curve *out,
    struct reduce_report *rep, struct dm_err *e)
{
	struct hspline h, r;
	int rc;

	if (hs_from_curve(c, &h, e) < 0)
		return -1;
	rc = reduce_hs(&h, NULL, o, o->tol, &r, &rep->bound, e);
	hs_free(&h);
	if (rc < 0)
		return -1;
	rep->ru = r.n;
	if (r.n == c->n && o->tol == 0)
		rc = curve_copy(out, c, e);	/* nothing to do: the input as it is */
	else
		rc = hs_to_curve(&r, c, out, e);
	hs_free(&r);
	return rc;
}

static int
reduce_surface(const struct dm_surface *s, const struct reduce_opts *o,
    struct dm_surface *out, struct reduce_report *rep, struct dm_err *e)
{
	struct dm_surface cur, next;
	struct hspline h, r;
	struct hs_cross x;
	double dev;
	int d, rc;

	if (hs_from_surface(s, 0, &h, e) < 0)
		return -1;
	rc = hs_to_surface(&h, 0, s, &cur, e);	/* a copy to work on */
	hs_free(&h);
	if (rc < 0)
		return -1;
	for (d = 0; d < 2; d++) {
		if (!(o->dirs & (1 << d)) || (d ? cur.nv : cur.nu) == 1)
			continue;
		x.U = d ? cur.U : cur.V;
		x.p = d ? cur.p : cur.q;
		if (hs_from_surface(&cur, d, &h, e) < 0)
			goto fail;
		rc = reduce_hs(&h, &x, o, o->tol - rep->bound, &r, &dev, e);
		hs_free(&h);
		if (rc < 0)
			goto fail;
		rc = hs_to_surface(&r, d, &cur, &next, e);
		hs_free(&r);
		if (rc < 0)
			goto fail;
		surface_free(&cur);
		cur = next;
		rep->bound += dev;
	}
	rep->ru = cur.nu;
	rep->rv = cur.nv;
	*out = cur;
	return 0;
fail:
	surface_free(&cur);
	return -1;
}

int
reduce_doc(const struct dm_doc *in, const void *opts, struct dm_doc *out, struct dm_err *e)
{
	const struct reduce_opts *o = opts;
	int i, rc;

	memset(out, 0, sizeof *out);
	out->file = in->file;
	if (dm_doc_placed(in, e) < 0)
		return -1;
	if (in->nobj > 0 && (out->obj = mem_zalloc((size_t)in->nobj, sizeof *out->obj)) == NULL)
		return dm_errc(e, DM_ENOMEM, in->file, 0, "out of memory");
	for (i = 0; i < in->nobj; i++) {
		const struct dm_object *ob = &in->obj[i];
		struct dm_object *r = &out->obj[i];
		struct reduce_report rep;

		memset(&rep, 0, sizeof rep);
		rep.in = ob;
		rep.out = r;
		r->kind = ob->kind;
		if (ob->kind == DM_OBJ_CURVE) {
			rep.nu = ob->curve.n;
			rep.nv = rep.rv = 1;
			rc = reduce_curve(&ob->curve, o, &r->curve, &rep, e);
		} else {
			rep.nu = ob->surface.nu;
			rep.nv = ob->surface.nv;
			rc = reduce_surface(&ob->surface, o, &r->surface, &rep, e);
		}
		if (rc == 0)
			out->nobj++;
		if (rc < 0 || knotop_carry(ob, r, e) < 0) {
			dm_doc_free(out);
			return -1;
		}
		if (o->report != NULL)
			o->report(o->arg, &rep);
	}
	return 0;
}

/*
 * The sample parameters of a direction: REDUCE_SAMPLES evenly spaced on
 * every non-empty span, from its start, and the domain's end.
 */
struct samples {
	const double *U;
	int n, s, j, end;
};

static void
samples_init(struct samples *it, const double *U, int n, int p)
{
	it->U = U;
	it->n = n;
	it->s = p;
	it->j = 0;
	it->end = 0;
}

/* The next parameter into *t: 0 when there is none left.  O(1) amortised. */
static int
samples_next(struct samples *it, double *t)
{
	const double *U = it->U;

	for (; it->s < it->n; it->s++, it->j = 0)
		if (U[it->s] < U[it->s + 1] && it->j < REDUCE_SAMPLES) {
			*t = U[it->s] + (U[it->s + 1] - U[it->s]) * it->j++ / REDUCE_SAMPLES;
			return 1;
		}
	if (it->end)
		return 0;
	it->end = 1;
	*t = U[it->n];
	return 1;
}

/* x's distance from the curve c, looked for near t. */
static double
near_dist(const struct dm_curve *c, const double x[3], double t)
{
	int w = FIT_NEAR(c->p), s = find_span(c->n - 1, c->p, t, c->U);
	double d;

	curve_invert_spans(c, x, s - w, s + w, &d);
	return d;
}

static void
measure_curve(const struct dm_object *in, const struct dm_curve *out, struct reduce_dev *d)
{
	const struct dm_curve *c = &in->curve;
	struct samples it;
	double x[3], t, dist, sum = 0;
	int j;

	samples_init(&it, c->U, c->n, c->p);
	while (samples_next(&it, &t)) {
		curve_point(c, t, x);
		dist = near_dist(out, x, t);
		d->max = fmax(d->max, dist);
		sum += dist * dist;
		d->m++;
	}
	d->rms = d->m > 0 ? sqrt(sum / (double)d->m) : 0;
	sum = 0;
	for (j = 0; j < in->nrec; j++) {
		const struct dm_record *r = &in->rec[j];

		if (r->kind != DM_REC_POINT && r->kind != DM_REC_PIN)
			continue;
		if (r->kind == DM_REC_POINT)
			memcpy(x, r->x, sizeof x);
		else
			curve_point(c, r->t, x);
		dist = near_dist(out, x, r->t);
		d->rmax = fmax(d->rmax, dist);
		sum += dist * dist;
		d->mrec++;
	}
	d->rrms = d->mrec > 0 ? sqrt(sum / (double)d->mrec) : 0;
}

static void
measure_surface(const struct dm_surface *in, const struct dm_surface *out,
    struct reduce_dev *d)
{
	struct samples iu, iv;
	double u, v, x[3], ru, rv, dist, sum = 0;

	/*
	 * Each point is looked for from its own parameter and from where the
	 * last found its point, moved as the sample moved; the nearer is kept.
	 */
	samples_init(&iu, in->U, in->nu, in->p);
	while (samples_next(&iu, &u)) {
		double du = 0, dv = 0;

		samples_init(&iv, in->V, in->nv, in->q);
		while (samples_next(&iv, &v)) {
			surface_point(in, u, v, x);
			surface_invert_near(out, x, u + du, v + dv, &ru, &rv, &dist);
			if (du != 0 || dv != 0) {
				double cu, cv, cd;

				surface_invert_near(out, x, u, v, &cu, &cv, &cd);
				if (cd < dist) {
					ru = cu;
					rv = cv;
					dist = cd;
				}
			}
			du = ru - u;
			dv = rv - v;
			d->max = fmax(d->max, dist);
			sum += dist * dist;
			d->m++;
		}
	}
	d->rms = d->m > 0 ? sqrt(sum / (double)d->m) : 0;
}

void
reduce_measure(const struct dm_object *in, const struct dm_object *out, struct reduce_dev *d)
{
	memset(d, 0, sizeof *d);
	if (in->kind == DM_OBJ_CURVE)
		measure_curve(in, &out->curve, d);
	else
		measure_surface(&in->surface, &out->surface, d);
}
