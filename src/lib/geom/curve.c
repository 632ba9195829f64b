/*
 * curve.c - B-spline and NURBS curve evaluation (The NURBS Book A3.1,
 * A3.2 CurveDerivsAlg1, A4.1, A4.2 RatCurveDerivs).
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "basis.h"
#include "curve.h"
#include "dmlimits.h"
#include "mem.h"

int
curve_alloc(struct dm_curve *c, int n, int p, struct dm_err *e)
{
	memset(c, 0, sizeof *c);
	if (n < 1 || p < 1 || p > DM_MAXDEG || n > DM_MAXCP)
		return dm_errc(e, DM_ELIMIT, NULL, 0, "curve size out of range");
	c->n = n;
	c->p = p;
	c->U = mem_alloc((size_t)(n + p + 1), sizeof(double));
	c->P = mem_alloc(4 * (size_t)n, sizeof(double));
	if (c->U == NULL || c->P == NULL) {
		curve_free(c);
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory for a curve of %d control points", n);
	}
	return 0;
}

void
curve_free(struct dm_curve *c)
{
	free(c->name);
	free(c->U);
	free(c->P);
	memset(c, 0, sizeof *c);
}

int
curve_copy(struct dm_curve *dst, const struct dm_curve *src, struct dm_err *e)
{
	if (curve_alloc(dst, src->n, src->p, e) < 0)
		return -1;
	if (src->name && (dst->name = strdup(src->name)) == NULL) {
		curve_free(dst);
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory");
	}
	memcpy(dst->U, src->U, sizeof(double) * (size_t)(src->n + src->p + 1));
	memcpy(dst->P, src->P, sizeof(double) * 4 * (size_t)src->n);
	dst->rational = src->rational;
	dst->line = src->line;
	dst->file = src->file;
	return 0;
}

double
curve_tmin(const struct dm_curve *c)
{
	return c->U[c->p];
}

double
curve_tmax(const struct dm_curve *c)
{
	return c->U[c->n];
}

static double
clamp_domain(const struct dm_curve *c, double t)
{
	if (t < c->U[c->p])
		return c->U[c->p];
	if (t > c->U[c->n])
		return c->U[c->n];
	return t;
}

/* C(t) in span s (A3.1, or A4.1 in homogeneous coordinates w x, w y, w z, w). */
static void
point_in_span_p(const struct dm_curve *c, int s, double t, double out[3])
{
	double N[DM_MAXDEG + 1], h[4] = { 0, 0, 0, 0 };
	const double *P;
	int j, p = c->p;

	basis_funs(s, t, p, c->U, N);
	P = c->P + 4 * (s - p);
	for (j = 0; j <= p; j++, P += 4) {
		double nw = N[j] * P[3];
		h[0] += nw * P[0];
		h[1] += nw * P[1];
		h[2] += nw * P[2];
		h[3] += nw;
	}
	if (c->rational) {
		out[0] = h[0] / h[3];
		out[1] = h[1] / h[3];
		out[2] = h[2] / h[3];
	} else {
		out[0] = h[0];
		out[1] = h[1];
		out[2] = h[2];
	}
}

/*
 * point_in_span_p for p = 3 with A2.2 inline (basis_funs3) and the sums
 * written out: its operations on the same operands in the same order (so
 * the same bits), on values kept in registers instead of N[], left[] and
 * right[] in memory behind loops of variable bounds.  The sums start
 * from 0 as there (0 + -0 is +0).
 */
static void
point_in_span3(const struct dm_curve *c, int s, double u, double out[3])
{
	const double *U = c->U, *P = c->P + 4 * (s - 3);
	double N[4], n0, n1, n2, n3, h0, h1, h2, h3;

	basis_funs3(s, u, U, N);
	n0 = N[0];
	n1 = N[1];
	n2 = N[2];
	n3 = N[3];
	n0 *= P[3];
	n1 *= P[7];
	n2 *= P[11];
	n3 *= P[15];
	h0 = 0.0 + n0 * P[0] + n1 * P[4] + n2 * P[8] + n3 * P[12];
	h1 = 0.0 + n0 * P[1] + n1 * P[5] + n2 * P[9] + n3 * P[13];
	h2 = 0.0 + n0 * P[2] + n1 * P[6] + n2 * P[10] + n3 * P[14];
	if (!c->rational) {
		out[0] = h0;
		out[1] = h1;
		out[2] = h2;
		return;
	}
	h3 = 0.0 + n0 + n1 + n2 + n3;
	out[0] = h0 / h3;
	out[1] = h1 / h3;
	out[2] = h2 / h3;
}

/* C(t) in span s: the cubic's own code, or any degree's. */
static void
point_in_span(const struct dm_curve *c, int s, double t, double out[3])
{
	if (c->p == 3)
		point_in_span3(c, s, t, out);
	else
		point_in_span_p(c, s, t, out);
}

void
curve_points_at(const struct dm_curve *c, const double *t, int n, int *hint,
    double *out)
{
	const double *U = c->U;
	int i, s;

	for (i = 0; i < n; i++, out += 3) {
		double u = clamp_domain(c, t[i]);
		/* find_span_hint's first test, taken here without the call */
		s = *hint;
		if (!(s >= c->p && s < c->n && U[s] <= u && u < U[s + 1]))
			s = find_span_hint(c->n, c->p, u, U, hint);
		point_in_span(c, s, u, out);
	}
}

void
curve_point(const struct dm_curve *c, double t, double out[3])
{
	t = clamp_domain(c, t);
	point_in_span(c, find_span(c->n, c->p, t, c->U), t, out);
}

void
curve_point_at(const struct dm_curve *c, double t, int *hint, double out[3])
{
	t = clamp_domain(c, t);
	point_in_span(c, find_span_hint(c->n, c->p, t, c->U, hint), t, out);
}

double
curve_weight(const struct dm_curve *c, double t)
{
	double N[DM_MAXDEG + 1], w = 0;
	int s, j, p = c->p;

	if (!c->rational)
		return 1.0;
	t = clamp_domain(c, t);
	s = find_span(c->n, p, t, c->U);
	basis_funs(s, t, p, c->U, N);
	for (j = 0; j <= p; j++)
		w += N[j] * c->P[4 * (s - p + j) + 3];
	return w;
}

void
curve_derivs(const struct dm_curve *c, double t, int d, double *out)
{
	t = clamp_domain(c, t);
	curve_derivs_in_span(c, find_span(c->n, c->p, t, c->U), t, d, out);
}

void
curve_derivs_at(const struct dm_curve *c, double t, int d, int *hint, double *out)
{
	t = clamp_domain(c, t);
	curve_derivs_in_span(c, find_span_hint(c->n, c->p, t, c->U, hint), t, d, out);
}

/*
 * A3.2 and A4.2 in span s, for curve_derivs_in_span, which inlines it
 * with the cubic's degree and orders 1 and 2 as constants (the loops
 * unrolled: DM_UNROLL, basis.h); the same operations in the same order.
 */
static DM_INLINE void
derivs_p(const struct dm_curve *c, int p, int s, double t, int d, double *out)
{
	double ders[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	double A[(DM_MAXDEG + 1) * 4];	/* homogeneous derivatives (A4.2's Aders, wders) */
	const double *P;
	int j, k, i;

	basis_ders(s, t, p, d, c->U, ders);
	/* A3.2: C^(k)(t) = sum_j N^(k)_{s-p+j}(t) P_{s-p+j}, in 4D when rational */
	DM_UNROLL for (k = 0; k <= d; k++) {
		double *a = A + 4 * k;
		a[0] = a[1] = a[2] = a[3] = 0;
		P = c->P + 4 * (s - p);
		DM_UNROLL for (j = 0; j <= p; j++, P += 4) {
			double nw = ders[k * (p + 1) + j] * P[3];
			a[0] += nw * P[0];
			a[1] += nw * P[1];
			a[2] += nw * P[2];
			a[3] += nw;
		}
	}
	if (!c->rational) {
		DM_UNROLL for (k = 0; k <= d; k++)
			memcpy(out + 3 * k, A + 4 * k, 3 * sizeof(double));
		return;
	}
	/* A4.2 (eq. 4.8): C^(k) = (A^(k) - sum_{i=1..k} binom(k,i) w^(i) C^(k-i)) / w */
	DM_UNROLL for (k = 0; k <= d; k++) {
		double v[3];
		DM_UNROLL for (j = 0; j < 3; j++)
			v[j] = A[4 * k + j];
		DM_UNROLL for (i = 1; i <= k; i++) {
			double bw = binomial(k, i) * A[4 * i + 3];
			DM_UNROLL for (j = 0; j < 3; j++)
				v[j] -= bw * out[3 * (k - i) + j];
		}
		DM_UNROLL for (j = 0; j < 3; j++)
			out[3 * k + j] = v[j] / A[3];
	}
}

void
curve_derivs_in_span(const struct dm_curve *c, int s, double t, int d, double *out)
{
	if (c->p == 3 && d == 1)
		derivs_p(c, 3, s, t, 1, out);
	else if (c->p == 3 && d == 2)
		derivs_p(c, 3, s, t, 2, out);
	else
		derivs_p(c, c->p, s, t, d, out);
}

/*
 * The extremes of n control points P (x y z w each): the largest |x|,
 * |y|, |z| and w, the least w.  0 when every one is within lim and the
 * least weight is a normal double with room (so that N w keeps its
 * precision), -1 else (nan included).
 */
int
points_limits(const double *P, size_t n, double lim, double *maxp, double *maxw,
    double *minw)
{
	double mp = 0, mw = 0, lw = INFINITY, a;
	size_t i;
	int k;

	/*
	 * fmax and fmin by comparisons, no calls: a nan is passed over the
	 * same; of two zeros the first is kept (fmin may give either), which
	 * only a zero weight has, refused below whatever its sign.
	 */
	for (i = 0; i < n; i++, P += 4) {
		for (k = 0; k < 3; k++)
			if ((a = fabs(P[k])) > mp)
				mp = a;
		if (P[3] > mw)
			mw = P[3];
		if (P[3] < lw)
			lw = P[3];
	}
	*maxp = mp;
	*maxw = mw;
	*minw = lw;
	return *maxp <= lim && *maxw <= lim && *minw >= 1024 * DBL_MIN ? 0 : -1;
}

int
curve_bounded(const struct dm_curve *c, int d)
{
	double B[DM_MAXDEG + 1], A[DM_MAXDEG + 1], W[DM_MAXDEG + 1], C[DM_MAXDEG + 1];
	double maxp, maxw, minw, lim = DBL_MAX / 64;
	int k, i, p = c->p;

	if (points_limits(c->P, (size_t)c->n, lim, &maxp, &maxw, &minw) < 0)
		return 0;
	basis_bounds(c->n, p, d, c->U, B);
	/* A3.2's sums of p + 1 terms N w P and N w, doubled for rounding */
	for (k = 0; k <= d; k++) {
		W[k] = 2 * (p + 1) * B[k] * maxw;
		A[k] = W[k] * maxp;
		if (!(W[k] <= lim && A[k] <= lim))
			return 0;
	}
	if (!c->rational)
		return 1;
	/*
	 * A4.2: w(t) = sum N w >= minw (1 - (p + 1) 2^-53) > minw / 2, the
	 * basis being non-negative and a partition of unity; C^(k) then
	 * at most (|A^(k)| + sum binom(k, i) |w^(i)| |C^(k-i)|) / (minw / 2).
	 */
	for (k = 0; k <= d; k++) {
		double v = A[k];
		for (i = 1; i <= k; i++)
			v += 2 * binomial(k, i) * W[i] * C[k - i];
		C[k] = 4 * v / minw;
		if (!(v <= lim && C[k] <= lim))
			return 0;
	}
	return 1;
}
