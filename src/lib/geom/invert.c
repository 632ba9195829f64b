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

#include "basis.h"
#include "dmlimits.h"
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
	return curve_invert_spans(c, x, c->p, c->n - 1, dist);
}

double
curve_invert_spans(const struct dm_curve *c, const double x[3], int s0, int s1,
    double *dist)
{
	struct probe best, prev, cur, r;
	int ns = SAMPLES_PER_SPAN(c->p), s, j;

	best.d = INFINITY;
	best.t = c->U[s0 < c->p ? c->p : s0];
	for (s = s0 < c->p ? c->p : s0; s < c->n && s <= s1; s++) {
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

/*
 * Surface point inversion (NURBS Book sec. 6.1, eqs. 6.6-6.8) as the
 * minimisation of phi(u, v) = |S(u, v) - x|^2 / 2 over each patch (a pair
 * of non-empty knot spans, where S is one polynomial or rational piece):
 * every sample of a grid on the patch that no neighbouring sample beats
 * starts a Newton iteration
 * on grad phi = (Su . r, Sv . r), r = S - x, whose Hessian is
 *	[ Su.Su + Suu.r   Su.Sv + Suv.r ]
 *	[ Su.Sv + Suv.r   Sv.Sv + Svv.r ],
 * projected onto the patch (a parameter held at a bound the step pushes
 * against is fixed there, so minima on an edge or at a corner are found
 * too) and with the step halved until phi decreases, so every iterate is
 * a better point than the last and the iteration cannot wander off.  The
 * answer is the best point of all patches, ties going to the smallest
 * (u, v).
 */

/* Grid intervals per patch and direction: S . r has at most 2p - 1 roots on a piece. */
#define SURF_SAMPLES(p) (2 * (p) + 2)

struct sprobe {
	double u, v, d;
};

/* b is better than a: nearer, or as near at a smaller (u, v). */
static int
better(const struct sprobe *b, const struct sprobe *a)
{
	if (b->d != a->d)
		return b->d < a->d;
	return b->u < a->u || (b->u == a->u && b->v < a->v);
}

static struct sprobe
sprobe(const struct dm_surface *s, double u, double v, const double x[3])
{
	double S[3], r[3];
	struct sprobe pr;
	int k;

	surface_point(s, u, v, S);
	for (k = 0; k < 3; k++)
		r[k] = S[k] - x[k];
	pr.u = u;
	pr.v = v;
	pr.d = norm3(r);
	return pr;
}

static double
dot3(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/*
 * Projected, damped Newton on phi in [u0, u1] x [v0, v1] from pr; a step
 * below rel times the box's sides in both parameters is the last (0:
 * only a step that lowers the distance no more ends it).
 */
static struct sprobe
srefine(const struct dm_surface *s, const double x[3], struct sprobe pr,
    const double box[4], double rel)
{
	double D[18], r[3], g[2], H[3], step[2];
	int it, k, half;

	for (it = 0; it < 100; it++) {
		struct sprobe nx;
		int fix[2] = {0, 0};
		double det;

		surface_derivs(s, pr.u, pr.v, 2, D);	/* S Su Sv Suu Suv Svv */
		for (k = 0; k < 3; k++)
			r[k] = D[k] - x[k];
		g[0] = dot3(D + 3, r);
		g[1] = dot3(D + 6, r);
		H[0] = dot3(D + 3, D + 3) + dot3(D + 9, r);
		H[1] = dot3(D + 3, D + 6) + dot3(D + 12, r);
		H[2] = dot3(D + 6, D + 6) + dot3(D + 15, r);
		/* a parameter at a bound with the descent pointing out stays there */
		fix[0] = (pr.u <= box[0] && g[0] > 0) || (pr.u >= box[1] && g[0] < 0);
		fix[1] = (pr.v <= box[2] && g[1] > 0) || (pr.v >= box[3] && g[1] < 0);
		if (fix[0] && fix[1])
			break;
		det = H[0] * H[2] - H[1] * H[1];
		if (!fix[0] && !fix[1] && H[0] > 0 && det > 0) {
			step[0] = -(H[2] * g[0] - H[1] * g[1]) / det;
			step[1] = -(H[0] * g[1] - H[1] * g[0]) / det;
		} else {
			/* one free parameter, or no convexity: Newton or gradient per parameter */
			for (k = 0; k < 2; k++) {
				double h = H[2 * k];
				double len = box[2 * k + 1] - box[2 * k];

				if (fix[k])
					step[k] = 0;
				else if (h > 0 && (fix[1 - k] || det > 0))
					step[k] = -g[k] / h;
				else
					step[k] = g[k] > 0 ? -len / 4 : g[k] < 0 ? len / 4 : 0;
			}
		}
		if (step[0] == 0 && step[1] == 0)
			break;
		if (fabs(step[0]) <= rel * (box[1] - box[0]) && fabs(step[1]) <= rel * (box[3] - box[2])) {
			nx = sprobe(s, fmin(fmax(pr.u + step[0], box[0]), box[1]),
			    fmin(fmax(pr.v + step[1], box[2]), box[3]), x);
			if (nx.d < pr.d)
				pr = nx;
			break;
		}
		for (half = 0; half < 60; half++) {
			nx = sprobe(s, fmin(fmax(pr.u + step[0], box[0]), box[1]),
			    fmin(fmax(pr.v + step[1], box[2]), box[3]), x);
			if (nx.d < pr.d)
				break;
			step[0] /= 2;
			step[1] /= 2;
		}
		if (!(nx.d < pr.d))
			break;	/* no step lowers the distance: a minimum to rounding */
		if (nx.u == pr.u && nx.v == pr.v)
			break;
		pr = nx;
	}
	return pr;
}

int
surface_invert(const struct dm_surface *s, const double x[3], double *u, double *v,
    double *dist)
{
	struct sprobe best, r, g[(SURF_SAMPLES(DM_MAXDEG) + 1) * (SURF_SAMPLES(DM_MAXDEG) + 1)];
	int mu = SURF_SAMPLES(s->p), mv = SURF_SAMPLES(s->q), i, j, a, b;

	best.d = INFINITY;
	best.u = surface_umin(s);
	best.v = surface_vmin(s);
	for (i = s->p; i < s->nu; i++) {
		double box[4];

		box[0] = s->U[i];
		box[1] = s->U[i + 1];
		if (!(box[0] < box[1]))
			continue;
		for (j = s->q; j < s->nv; j++) {
			box[2] = s->V[j];
			box[3] = s->V[j + 1];
			if (!(box[2] < box[3]))
				continue;
			for (a = 0; a <= mu; a++)
				for (b = 0; b <= mv; b++) {
					g[a * (mv + 1) + b] = sprobe(s,
					    a == mu ? box[1] : box[0] + (box[1] - box[0]) * a / mu,
					    b == mv ? box[3] : box[2] + (box[3] - box[2]) * b / mv, x);
					if (better(&g[a * (mv + 1) + b], &best))
						best = g[a * (mv + 1) + b];
				}
			/* Newton from every sample no neighbour of which is nearer */
			for (a = 0; a <= mu; a++)
				for (b = 0; b <= mv; b++) {
					double d = g[a * (mv + 1) + b].d;
					int da, db, low = 1;

					for (da = -1; da <= 1 && low; da++)
						for (db = -1; db <= 1 && low; db++)
							if (a + da >= 0 && a + da <= mu && b + db >= 0 &&
							    b + db <= mv && g[(a + da) * (mv + 1) + b + db].d < d)
								low = 0;
					if (!low)
						continue;
					r = srefine(s, x, g[a * (mv + 1) + b], box, 0);
					if (better(&r, &best))
						best = r;
				}
		}
	}
	*u = best.u;
	*v = best.v;
	if (dist)
		*dist = best.d;
	return isfinite(best.d) ? 0 : -1;
}

/*
 * surface_invert_near's last step: 1e-9 of the domain's sides.  The
 * distance is flat at its minimum, so it is then right to about 1e-18 of
 * the size; smaller steps only halve the line search down to rounding.
 */
#define NEAR_REL 1e-9

void
surface_invert_near(const struct dm_surface *s, const double x[3], double u0,
    double v0, double *u, double *v, double *dist)
{
	double box[4];
	struct sprobe r;

	box[0] = surface_umin(s);
	box[1] = surface_umax(s);
	box[2] = surface_vmin(s);
	box[3] = surface_vmax(s);
	r = srefine(s, x, sprobe(s, fmin(fmax(u0, box[0]), box[1]),
	    fmin(fmax(v0, box[2]), box[3]), x), box, NEAR_REL);
	*u = r.u;
	*v = r.v;
	if (dist)
		*dist = r.d;
}

void
curve_distances(const struct dm_curve *c, const double *Q, const double *t, long m,
    int w, double *max, double *rms)
{
	double d, big = 0, sum = 0;
	long k;
	int s;

	for (k = 0; k < m; k++) {
		s = find_span(c->n - 1, c->p, t[k], c->U);
		curve_invert_spans(c, Q + 3 * k, s - w, s + w, &d);
		if (d > big)
			big = d;
		sum += d * d;
	}
	*max = big;
	*rms = m > 0 ? sqrt(sum / (double)m) : 0;
}
