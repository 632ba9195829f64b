/*
 * invert.c - point inversion: the parameter of the curve point closest to a
 * given point (The NURBS Book sec. 6.1).
 *
 * A Newton iteration on f(t) = C'(t) . (C(t) - X) (eq. 6.3) converges to
 * whatever stationary point is near its start, so the start comes from a
 * global coarse search over every knot span, and each Newton step is
 * safeguarded: it is kept inside a bracket that shrinks by the sign of f
 * (the derivative of half the squared distance), with bisection when Newton
 * would leave it.  That keeps the ends of an open curve (where the minimum
 * sits on the domain's boundary with f != 0) and nearly straight pieces
 * (where f' is |C'|^2 and tiny curvature does not matter) robust.
 */
#include <float.h>
#include <math.h>

#include "basis.h"
#include "curve.h"

/* Samples per non-empty knot span in the coarse search. */
#define SAMPLES_PER_SPAN(p) (2 * (p) + 2)
/* Candidates of the coarse search refined by Newton. */
#define NCAND 3

static double
dist2(const double a[3], const double b[3])
{
	double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];

	return dx * dx + dy * dy + dz * dz;
}

/* Safeguarded Newton for min |C(t) - x|^2 on [a, b], starting at t. */
static double
refine(const struct dm_curve *c, const double x[3], double a, double b, double t)
{
	double D[9], r[3], f, df, step, tn;
	int it;

	for (it = 0; it < 100; it++) {
		curve_derivs(c, t, 2, D);
		r[0] = D[0] - x[0];
		r[1] = D[1] - x[1];
		r[2] = D[2] - x[2];
		f = D[3] * r[0] + D[4] * r[1] + D[5] * r[2];
		df = D[6] * r[0] + D[7] * r[1] + D[8] * r[2] +
		    D[3] * D[3] + D[4] * D[4] + D[5] * D[5];
		/* the minimum lies on the side where the distance decreases */
		if (f > 0)
			b = t;
		else if (f < 0)
			a = t;
		else
			break;
		if (df > 0 && (tn = t - f / df) > a && tn < b)
			step = tn - t;
		else
			step = (f > 0 ? a : b) - t, step /= 2;	/* bisect toward descent */
		tn = t + step;
		if (tn == t || fabs(step) <= 4 * DBL_EPSILON * (fabs(t) + fabs(b - a)))
			break;
		t = tn;
	}
	return t;
}

double
curve_invert(const struct dm_curve *c, const double x[3], double *dist)
{
	double cand_t[NCAND], cand_d[NCAND], pt[3];
	double best_t, best_d, t0 = curve_tmin(c), t1 = curve_tmax(c);
	int ns = SAMPLES_PER_SPAN(c->p), i, k, j, m;

	for (k = 0; k < NCAND; k++) {
		cand_t[k] = t0;
		cand_d[k] = INFINITY;
	}
	/* coarse search: every non-empty span, ends included */
	for (i = c->p; i < c->n; i++) {
		double a = c->U[i], b = c->U[i + 1];
		if (!(a < b))
			continue;
		for (j = 0; j <= ns; j++) {
			double t = j == ns ? b : a + (b - a) * j / ns, d;
			curve_point(c, t, pt);
			d = dist2(pt, x);
			/* keep the NCAND best, sorted */
			for (k = NCAND; k > 0 && d < cand_d[k - 1]; k--)
				;
			if (k < NCAND) {
				for (m = NCAND - 1; m > k; m--) {
					cand_t[m] = cand_t[m - 1];
					cand_d[m] = cand_d[m - 1];
				}
				cand_t[k] = t;
				cand_d[k] = d;
			}
		}
	}
	best_t = cand_t[0];
	best_d = cand_d[0];
	for (k = 0; k < NCAND; k++) {
		double h, a, b, t, d;
		if (!isfinite(cand_d[k]))
			continue;
		/* the bracket: one sample step either side, inside the domain */
		i = find_span(c->n, c->p, cand_t[k], c->U);
		h = (c->U[i + 1] - c->U[i]) / ns;
		a = fmax(t0, cand_t[k] - h);
		b = fmin(t1, cand_t[k] + h);
		t = refine(c, x, a, b, cand_t[k]);
		curve_point(c, t, pt);
		d = dist2(pt, x);
		if (d < best_d || (d == best_d && t < best_t)) {
			best_d = d;
			best_t = t;
		}
	}
	if (dist)
		*dist = sqrt(best_d);
	return best_t;
}
