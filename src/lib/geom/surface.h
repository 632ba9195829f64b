/*
 * surface.h - tensor-product B-spline and NURBS surfaces.
 */
#ifndef DM_SURFACE_H
#define DM_SURFACE_H

#include "curve.h"
#include "err.h"

/*
 * S(u,v) over a net of nu x nv control points, v index fastest, as the
 * format stores them: P[4 * (i * nv + j) + 0..3] = x, y, z, w of P(i,j).
 */
struct dm_surface {
	char *name;		/* as struct dm_head (curve.h): owned */
	const char *file;	/* borrowed */
	long line;
	int p, q;		/* degrees in u and v */
	int nu, nv;
	double *U, *V;		/* nu + p + 1 and nv + q + 1 knots */
	double *P;		/* 4 * nu * nv */
	int rational;
};

int surface_alloc(struct dm_surface *s, int nu, int nv, int p, int q, struct dm_err *e);
void surface_free(struct dm_surface *s);

double surface_umin(const struct dm_surface *s);
double surface_umax(const struct dm_surface *s);
double surface_vmin(const struct dm_surface *s);
double surface_vmax(const struct dm_surface *s);

void surface_point(const struct dm_surface *s, double u, double v, double out[3]);

/*
 * Partial derivatives up to total order d: out[3 * idx(k,l) ..] is
 * d^(k+l) S / du^k dv^l, with idx(k,l) = (k+l)(k+l+1)/2 + l, that is
 * S, Su, Sv, Suu, Suv, Svv, Suuu, ...  (A3.6 and A4.4).  d <= DM_MAXDEG.
 */
void surface_derivs(const struct dm_surface *s, double u, double v, int d, double *out);

/*
 * surface_point and surface_derivs for parameters taken in order: hint[0]
 * and hint[1] are the caller's span hints in u and v (find_span_hint,
 * basis.h; any ints the first time).  The same values as without them.
 */
void surface_point_at(const struct dm_surface *s, double u, double v, int hint[2],
    double out[3]);
void surface_derivs_at(const struct dm_surface *s, double u, double v, int d,
    int hint[2], double *out);

/*
 * surface_point and surface_derivs where the spans are known: su and sv
 * must be find_span's for u and v clamped to the domain (a grid's
 * parameters, each searched once).  The same values, with no search.
 */
void surface_point_in_spans(const struct dm_surface *s, int su, int sv, double u,
    double v, double out[3]);
void surface_derivs_in_spans(const struct dm_surface *s, int su, int sv, double u,
    double v, int d, double *out);

/*
 * Whether surface_point (d = 0) and surface_derivs up to total order d
 * are proven finite at every (u, v): as curve_bounded (curve.h).
 * O(nu nv + d^4).
 */
int surface_bounded(const struct dm_surface *s, int d);

#endif
