/*
 * surface.c - tensor-product B-spline and NURBS surfaces (The NURBS Book
 * A3.5, A3.6 SurfaceDerivsAlg1, A4.3, A4.4 RatSurfaceDerivs).
 */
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

void
surface_point(const struct dm_surface *s, double u, double v, double out[3])
{
	surface_derivs(s, u, v, 0, out);
}

#define IDX(k, l) (((k) + (l)) * ((k) + (l) + 1) / 2 + (l))

void
surface_derivs(const struct dm_surface *s, double u, double v, int d, double *out)
{
	double Nu[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)], Nv[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	double A[(DM_MAXDEG + 1) * (DM_MAXDEG + 2) / 2 * 4];	/* homogeneous SKL */
	double tmp[(DM_MAXDEG + 1) * 4];
	int su, sv, k, l, r, c, j, i, p = s->p, q = s->q;

	u = clamp(u, s->U[p], s->U[s->nu]);
	v = clamp(v, s->V[q], s->V[s->nv]);
	su = find_span(s->nu, p, u, s->U);
	sv = find_span(s->nv, q, v, s->V);
	basis_ders(su, u, p, d, s->U, Nu);
	basis_ders(sv, v, q, d, s->V, Nv);
	/* A3.6: SKL[k][l] = sum_r N^(k)_r(u) sum_c N^(l)_c(v) P_rc, in 4D */
	for (k = 0; k <= d; k++) {
		for (c = 0; c <= q; c++) {
			double *t = tmp + 4 * c;
			t[0] = t[1] = t[2] = t[3] = 0;
			for (r = 0; r <= p; r++) {
				const double *P = s->P + 4 * ((size_t)(su - p + r) * s->nv + (sv - q + c));
				double nw = Nu[k * (p + 1) + r] * P[3];
				t[0] += nw * P[0];
				t[1] += nw * P[1];
				t[2] += nw * P[2];
				t[3] += nw;
			}
		}
		for (l = 0; l <= d - k; l++) {
			double *a = A + 4 * IDX(k, l);
			a[0] = a[1] = a[2] = a[3] = 0;
			for (c = 0; c <= q; c++) {
				double nv = Nv[l * (q + 1) + c];
				for (j = 0; j < 4; j++)
					a[j] += nv * tmp[4 * c + j];
			}
		}
	}
	if (!s->rational) {
		for (k = 0; k <= d; k++)
			for (l = 0; l <= d - k; l++)
				memcpy(out + 3 * IDX(k, l), A + 4 * IDX(k, l), 3 * sizeof(double));
		return;
	}
	/* A4.4 (eq. 4.20) */
	for (k = 0; k <= d; k++) {
		for (l = 0; l <= d - k; l++) {
			double v3[3];
			for (j = 0; j < 3; j++)
				v3[j] = A[4 * IDX(k, l) + j];
			for (j = 1; j <= l; j++) {
				double bw = binomial(l, j) * A[4 * IDX(0, j) + 3];
				for (c = 0; c < 3; c++)
					v3[c] -= bw * out[3 * IDX(k, l - j) + c];
			}
			for (i = 1; i <= k; i++) {
				double bw = binomial(k, i) * A[4 * IDX(i, 0) + 3];
				double v2[3];
				for (c = 0; c < 3; c++) {
					v3[c] -= bw * out[3 * IDX(k - i, l) + c];
					v2[c] = 0;
				}
				for (j = 1; j <= l; j++) {
					double bw2 = binomial(l, j) * A[4 * IDX(i, j) + 3];
					for (c = 0; c < 3; c++)
						v2[c] += bw2 * out[3 * IDX(k - i, l - j) + c];
				}
				for (c = 0; c < 3; c++)
					v3[c] -= binomial(k, i) * v2[c];
			}
			for (c = 0; c < 3; c++)
				out[3 * IDX(k, l) + c] = v3[c] / A[3];
		}
	}
}
