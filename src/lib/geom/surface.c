/*
 * surface.c - tensor-product B-spline and NURBS surfaces (The NURBS Book
 * A3.5, A3.6 SurfaceDerivsAlg1, A4.3, A4.4 RatSurfaceDerivs).
 */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "basis.h"
#include "dmlimits.h"
#include "mem.h"
#include "surface.h"

int
surface_alloc(struct dm_surface *s, int nu, int nv, int p, int q, struct dm_err *e)
{
	memset(s, 0, sizeof *s);
	if (nu < 1 || nv < 1 || p < 1 || q < 1 || p > DM_MAXDEG || q > DM_MAXDEG ||
	    (long long)nu * nv > DM_MAXCP)
		return dm_errc(e, DM_ELIMIT, NULL, 0, "surface size out of range");
	s->nu = nu;
	s->nv = nv;
	s->p = p;
	s->q = q;
	s->U = mem_alloc((size_t)(nu + p + 1), sizeof(double));
	s->V = mem_alloc((size_t)(nv + q + 1), sizeof(double));
	s->P = mem_alloc(4 * (size_t)nu * (size_t)nv, sizeof(double));
	if (s->U == NULL || s->V == NULL || s->P == NULL) {
		surface_free(s);
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory for a surface of %d x %d control points", nu, nv);
	}
	return 0;
}

void
surface_free(struct dm_surface *s)
{
	free(s->name);
	free(s->U);
	free(s->V);
	free(s->P);
	memset(s, 0, sizeof *s);
}

double surface_umin(const struct dm_surface *s) { return s->U[s->p]; }
double surface_umax(const struct dm_surface *s) { return s->U[s->nu]; }
double surface_vmin(const struct dm_surface *s) { return s->V[s->q]; }
double surface_vmax(const struct dm_surface *s) { return s->V[s->nv]; }

static double
clamp(double x, double lo, double hi)
{
	return x < lo ? lo : x > hi ? hi : x;
}

/*
 * S(u, v) in the spans su, sv (A3.5, A4.3): the sums of surface_derivs at
 * order 0 in the same order, so the same doubles, without A2.3's
 * derivative tables.  point_in_spans inlines it with the commonest
 * degrees as constants (the loops unrolled: DM_UNROLL, basis.h); the
 * same operations in the same order.
 */
static DM_INLINE void
point_pq(const struct dm_surface *s, int p, int q, int su, int sv, double u,
    double v, double out[3])
{
	double Nu[DM_MAXDEG + 1], Nv[DM_MAXDEG + 1], tmp[(DM_MAXDEG + 1) * 4];
	double a[4] = { 0, 0, 0, 0 };
	int r, c, j;

	basis_funs(su, u, p, s->U, Nu);
	basis_funs(sv, v, q, s->V, Nv);
	DM_UNROLL for (c = 0; c <= q; c++) {
		double *t = tmp + 4 * c;
		t[0] = t[1] = t[2] = t[3] = 0;
		DM_UNROLL for (r = 0; r <= p; r++) {
			const double *P = s->P + 4 * ((size_t)(su - p + r) * s->nv + (sv - q + c));
			double nw = Nu[r] * P[3];
			t[0] += nw * P[0];
			t[1] += nw * P[1];
			t[2] += nw * P[2];
			t[3] += nw;
		}
	}
	DM_UNROLL for (c = 0; c <= q; c++)
		DM_UNROLL for (j = 0; j < 4; j++)
			a[j] += Nv[c] * tmp[4 * c + j];
	DM_UNROLL for (j = 0; j < 3; j++)
		out[j] = s->rational ? a[j] / a[3] : a[j];
}

static void
point_in_spans(const struct dm_surface *s, int su, int sv, double u, double v,
    double out[3])
{
	if (s->p == 3 && s->q == 3)
		point_pq(s, 3, 3, su, sv, u, v, out);
	else if (s->p == 3 && s->q == 2)
		point_pq(s, 3, 2, su, sv, u, v, out);
	else if (s->p == 2 && s->q == 3)
		point_pq(s, 2, 3, su, sv, u, v, out);
	else
		point_pq(s, s->p, s->q, su, sv, u, v, out);
}

void
surface_point(const struct dm_surface *s, double u, double v, double out[3])
{
	u = clamp(u, s->U[s->p], s->U[s->nu]);
	v = clamp(v, s->V[s->q], s->V[s->nv]);
	point_in_spans(s, find_span(s->nu, s->p, u, s->U),
	    find_span(s->nv, s->q, v, s->V), u, v, out);
}

void
surface_point_at(const struct dm_surface *s, double u, double v, int hint[2],
    double out[3])
{
	u = clamp(u, s->U[s->p], s->U[s->nu]);
	v = clamp(v, s->V[s->q], s->V[s->nv]);
	point_in_spans(s, find_span_hint(s->nu, s->p, u, s->U, &hint[0]),
	    find_span_hint(s->nv, s->q, v, s->V, &hint[1]), u, v, out);
}

void
surface_point_in_spans(const struct dm_surface *s, int su, int sv, double u,
    double v, double out[3])
{
	u = clamp(u, s->U[s->p], s->U[s->nu]);
	v = clamp(v, s->V[s->q], s->V[s->nv]);
	point_in_spans(s, su, sv, u, v, out);
}

#define IDX(k, l) (((k) + (l)) * ((k) + (l) + 1) / 2 + (l))

static void derivs_in_spans(const struct dm_surface *s, int su, int sv,
    double u, double v, int d, double *out);

void
surface_derivs(const struct dm_surface *s, double u, double v, int d, double *out)
{
	u = clamp(u, s->U[s->p], s->U[s->nu]);
	v = clamp(v, s->V[s->q], s->V[s->nv]);
	derivs_in_spans(s, find_span(s->nu, s->p, u, s->U),
	    find_span(s->nv, s->q, v, s->V), u, v, d, out);
}

void
surface_derivs_at(const struct dm_surface *s, double u, double v, int d,
    int hint[2], double *out)
{
	u = clamp(u, s->U[s->p], s->U[s->nu]);
	v = clamp(v, s->V[s->q], s->V[s->nv]);
	derivs_in_spans(s, find_span_hint(s->nu, s->p, u, s->U, &hint[0]),
	    find_span_hint(s->nv, s->q, v, s->V, &hint[1]), u, v, d, out);
}

void
surface_derivs_in_spans(const struct dm_surface *s, int su, int sv, double u,
    double v, int d, double *out)
{
	u = clamp(u, s->U[s->p], s->U[s->nu]);
	v = clamp(v, s->V[s->q], s->V[s->nv]);
	derivs_in_spans(s, su, sv, u, v, d, out);
}

/*
 * A3.6 and A4.4 in the spans su, sv, for derivs_in_spans, which inlines
 * it with the commonest degrees at order 1 as constants (the loops
 * unrolled: DM_UNROLL, basis.h); the same operations in the same order.
 */
static DM_INLINE void
derivs_pq(const struct dm_surface *s, int p, int q, int su, int sv, double u,
    double v, int d, double *out)
{
	double Nu[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)], Nv[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	double A[(DM_MAXDEG + 1) * (DM_MAXDEG + 2) / 2 * 4];	/* homogeneous SKL */
	double tmp[(DM_MAXDEG + 1) * 4];
	int k, l, r, c, j, i;

	basis_ders(su, u, p, d, s->U, Nu);
	basis_ders(sv, v, q, d, s->V, Nv);
	/* A3.6: SKL[k][l] = sum_r N^(k)_r(u) sum_c N^(l)_c(v) P_rc, in 4D */
	DM_UNROLL for (k = 0; k <= d; k++) {
		DM_UNROLL for (c = 0; c <= q; c++) {
			double *t = tmp + 4 * c;
			t[0] = t[1] = t[2] = t[3] = 0;
			DM_UNROLL for (r = 0; r <= p; r++) {
				const double *P = s->P + 4 * ((size_t)(su - p + r) * s->nv + (sv - q + c));
				double nw = Nu[k * (p + 1) + r] * P[3];
				t[0] += nw * P[0];
				t[1] += nw * P[1];
				t[2] += nw * P[2];
				t[3] += nw;
			}
		}
		DM_UNROLL for (l = 0; l <= d - k; l++) {
			double *a = A + 4 * IDX(k, l);
			a[0] = a[1] = a[2] = a[3] = 0;
			DM_UNROLL for (c = 0; c <= q; c++) {
				double nv = Nv[l * (q + 1) + c];
				DM_UNROLL for (j = 0; j < 4; j++)
					a[j] += nv * tmp[4 * c + j];
			}
		}
	}
	if (!s->rational) {
		DM_UNROLL for (k = 0; k <= d; k++)
			DM_UNROLL for (l = 0; l <= d - k; l++)
				memcpy(out + 3 * IDX(k, l), A + 4 * IDX(k, l), 3 * sizeof(double));
		return;
	}
	/* A4.4 (eq. 4.20) */
	DM_UNROLL for (k = 0; k <= d; k++) {
		DM_UNROLL for (l = 0; l <= d - k; l++) {
			double v3[3];
			DM_UNROLL for (j = 0; j < 3; j++)
				v3[j] = A[4 * IDX(k, l) + j];
			DM_UNROLL for (j = 1; j <= l; j++) {
				double bw = binomial(l, j) * A[4 * IDX(0, j) + 3];
				DM_UNROLL for (c = 0; c < 3; c++)
					v3[c] -= bw * out[3 * IDX(k, l - j) + c];
			}
			DM_UNROLL for (i = 1; i <= k; i++) {
				double bw = binomial(k, i) * A[4 * IDX(i, 0) + 3];
				double v2[3];
				DM_UNROLL for (c = 0; c < 3; c++) {
					v3[c] -= bw * out[3 * IDX(k - i, l) + c];
					v2[c] = 0;
				}
				DM_UNROLL for (j = 1; j <= l; j++) {
					double bw2 = binomial(l, j) * A[4 * IDX(i, j) + 3];
					DM_UNROLL for (c = 0; c < 3; c++)
						v2[c] += bw2 * out[3 * IDX(k - i, l - j) + c];
				}
				DM_UNROLL for (c = 0; c < 3; c++)
					v3[c] -= binomial(k, i) * v2[c];
			}
			DM_UNROLL for (c = 0; c < 3; c++)
				out[3 * IDX(k, l) + c] = v3[c] / A[3];
		}
	}
}

/* A3.6 and A4.4 in the spans su, sv: the meshes' normals are order 1. */
static void
derivs_in_spans(const struct dm_surface *s, int su, int sv, double u, double v,
    int d, double *out)
{
	if (d == 1 && s->p == 3 && s->q == 3)
		derivs_pq(s, 3, 3, su, sv, u, v, 1, out);
	else if (d == 1 && s->p == 3 && s->q == 2)
		derivs_pq(s, 3, 2, su, sv, u, v, 1, out);
	else if (d == 1 && s->p == 2 && s->q == 3)
		derivs_pq(s, 2, 3, su, sv, u, v, 1, out);
	else
		derivs_pq(s, s->p, s->q, su, sv, u, v, d, out);
}

/*
 * As curve_bounded, over the tensor product: A3.6's inner sums of p + 1
 * terms (tmp) and outer sums of q + 1, then A4.4 (eq. 4.20) with w(u, v)
 * > minw / 2.  Every bound is doubled for the rounding of its sum.
 */
int
surface_bounded(const struct dm_surface *s, int d)
{
	double Bu[DM_MAXDEG + 1], Bv[DM_MAXDEG + 1];
	double W[(DM_MAXDEG + 1) * (DM_MAXDEG + 2) / 2], A[(DM_MAXDEG + 1) * (DM_MAXDEG + 2) / 2];
	double C[(DM_MAXDEG + 1) * (DM_MAXDEG + 2) / 2];
	double maxp, maxw, minw, lim = DBL_MAX / 64;
	int k, l, i, j, p = s->p, q = s->q;

	if (points_limits(s->P, (size_t)s->nu * (size_t)s->nv, lim, &maxp, &maxw, &minw) < 0)
		return 0;
	basis_bounds(s->nu, p, d, s->U, Bu);
	basis_bounds(s->nv, q, d, s->V, Bv);
	for (k = 0; k <= d; k++) {
		double t = 2 * (p + 1) * Bu[k] * maxw;
		if (!(t <= lim && t * maxp <= lim))
			return 0;
		for (l = 0; l <= d - k; l++) {
			W[IDX(k, l)] = 2 * (q + 1) * Bv[l] * t;
			A[IDX(k, l)] = W[IDX(k, l)] * maxp;
			if (!(W[IDX(k, l)] <= lim && A[IDX(k, l)] <= lim))
				return 0;
		}
	}
	if (!s->rational)
		return 1;
	for (k = 0; k <= d; k++)
		for (l = 0; l <= d - k; l++) {
			double v = A[IDX(k, l)];
			for (j = 1; j <= l; j++)
				v += 2 * binomial(l, j) * W[IDX(0, j)] * C[IDX(k, l - j)];
			for (i = 1; i <= k; i++) {
				double v2 = W[IDX(i, 0)] * C[IDX(k - i, l)];
				for (j = 1; j <= l; j++)
					v2 += 2 * binomial(l, j) * W[IDX(i, j)] * C[IDX(k - i, l - j)];
				v += 4 * binomial(k, i) * v2;
			}
			C[IDX(k, l)] = 4 * v / minw;
			if (!(v <= lim && C[IDX(k, l)] <= lim))
				return 0;
		}
	return 1;
}
