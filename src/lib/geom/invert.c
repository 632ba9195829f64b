/*
 * invert.c - point inversion: the parameter of the curve point closest to a
 * given point (The NURBS Book sec. 6.1).
 *
 * Newton's iteration on f(t) = C'(t) . (C(t) - X) (eq. 6.3) converges to
 * whatever stationary point is near its start, so the starts come from a
 * global search: every non-empty knot span is sampled, and on each span
 * (one smooth polynomial or rational piece, its derivative taken from
 * that piece even at the span's ends) every pair of neighbouring samples
 * where f goes from negative to positive brackets a local minimum of the
 * distance.  Each bracket is refined by Newton's method safeguarded with
 * bisection, which keeps the iterate inside it (so a step never escapes to
 * another piece).  The samples themselves are candidates too: a minimum
 * at a domain end or at a corner of the curve (a knot where C' jumps) has
 * f != 0 and no bracket, and it is one of them.
 */
#include <float.h>
#include <math.h>

#include "invert.h"

/* Samples per non-empty knot span: f has at most 2p - 1 roots on a piece. */
#define SAMPLES_PER_SPAN(p) (4 * (p) + 4)

struct probe {
	double t, d, f;		/* parameter, distance, f(t) */
};

/* |r|, scaled so that a point at 1e300 does not overflow the square. */
static double
norm3(const double r[3])
{
	double m = fmax(fabs(r[0]), fmax(fabs(r[1]), fabs(r[2])));

	if (m == 0 || !isfinite(m))
		return m;
	return m * sqrt((r[0] / m) * (r[0] / m) + (r[1] / m) * (r[1] / m) +
	    (r[2] / m) * (r[2] / m));
}

static struct probe
probe(const struct dm_curve *c, int s, double t, const double x[3])
{
	double D[6], r[3];
	struct probe pr;
	int k;

	curve_derivs_in_span(c, s, t, 1, D);
	pr.t = t;
	pr.f = 0;
	for (k = 0; k < 3; k++) {
		r[k] = D[k] - x[k];
		pr.f += D[3 + k] * r[k];
	}
	pr.d = norm3(r);
	return pr;
}

/*
 * Safeguarded Newton on f in [a, b] of span s, f(a) < 0 < f(b): the
 * bracket shrinks by the sign of f at every iterate; a Newton step that
 * would leave it, or a non-positive f', is replaced by bisection.
 */
static struct probe
refine(const struct dm_curve *c, int s, const double x[3], double a, double b)
{
	struct probe pr;
	double D[9], r[3], df, t = (a + b) / 2, tn;
	int it, k;

	/*
	 * The root of f, not the iterate of least distance, is the answer:
	 * near a flat minimum the distance is lost in rounding long before f.
	 */
	for (it = 0; it < 200; it++) {
		curve_derivs_in_span(c, s, t, 2, D);
		pr.t = t;
		pr.f = df = 0;
		for (k = 0; k < 3; k++) {
			r[k] = D[k] - x[k];
			pr.f += D[3 + k] * r[k];
			df += D[6 + k] * r[k] + D[3 + k] * D[3 + k];
		}
		pr.d = norm3(r);
		if (pr.f > 0)
			b = t;
		else if (pr.f < 0)
			a = t;
		else
			break;
		tn = t - pr.f / df;
		if (!(df > 0 && tn > a && tn < b))
			tn = a + (b - a) / 2;
		if (tn == t || b - a <= 2 * DBL_EPSILON * fmax(fabs(a), fabs(b)))
			break;
		t = tn;
	}
	return pr;
}

double
curve_invert(const struct dm_curve *c, const double x[3], double *dist)
{
	struct probe best, prev, cur, r;
	int ns = SAMPLES_PER_SPAN(c->p), s, j;

	best.d = INFINITY;
	best.t = curve_tmin(c);
	for (s = c->p; s < c->n; s++) {
		double a = c->U[s], b = c->U[s + 1];
		if (!(a < b))
			continue;
		prev = probe(c, s, a, x);
		for (j = 0; j <= ns; j++) {
			cur = j == 0 ? prev : probe(c, s, j == ns ? b : a + (b - a) * j / ns, x);
			if (cur.d < best.d)
				best = cur;
			if (j > 0 && prev.f < 0 && cur.f > 0) {
				r = refine(c, s, x, prev.t, cur.t);
				if (r.d <= best.d)	/* a root beats a sample at a tie */
					best = r;
			}
			prev = cur;
		}
	}
	if (dist)
		*dist = best.d;
	return best.t;
}
