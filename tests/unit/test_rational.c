/*
 * test_rational.c - derivative constraints on NURBS curves against
 * independent truths.  The fairest curve is computed here from dense KKT
 * systems: first the weights, min 1/2 w^T K w with N(T) w = W at the
 * point constraints; then each homogeneous coordinate a = (w_i x_i),
 * min 1/2 a^T K a under the 3D conditions written out by the quotient
 * rule, C(T) = A(T) / w(T) = X and C'(T) = (A' w - A w') / w^2 = V, rows
 * that are linear in a once w is known.  solve_curve's exact answer must
 * match it; no step that keeps every constraint (a null-space direction
 * of the rows) may lower its energy, to first or second order; every
 * constraint of order 1, 2, 3 on random degree 3-5 NURBS with weights
 * from 0.1 to 10 holds in 3D on the output; equal weights give the
 * B-spline's answer (exact mode to 1e-12).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "basis.h"
#include "brute.h"
#include "curve.h"
#include "doc.h"
#include "objects.h"
#include "solve.h"
#include "stiffness.h"
#include "tap.h"

#define NCP 8
#define DEG 3

static const double U8[NCP + DEG + 1] = {0, 0, 0, 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1, 1};

/* r with the constraint weight W (a point, pin or drag of a rational curve). */
static struct dm_record
weighted(struct dm_record r, double w)
{
	r.has_w = 1;
	r.w = w;
	return r;
}

static int
solve(struct dm_curve *c, struct dm_record *r, int nr, int exact, struct solve_report *rep)
{
	const struct dm_record *l[16];
	struct solve_opts o;
	struct dm_err e;
	int i, rc;

	memset(&o, 0, sizeof o);
	o.alpha = o.beta = 1;
	o.exact = exact;
	o.energies = 1;
	for (i = 0; i < nr; i++)
		l[i] = &r[i];
	rc = solve_curve(c, NULL, l, nr, &o, rep, &e);
	if (rc < 0)
		diag("solve_curve: %s", e.msg);
	return rc;
}

/* K of alpha = beta = 1 as a dense n x n matrix. */
static void
dense_k(int n, int p, const double *U, double *Kd)
{
	double *band = calloc((size_t)n * (p + 1), sizeof *band);
	int i, j;

	stiffness_add(n, p, U, 1, 1, 0, band);
	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++) {
			int a = i < j ? i : j, b = i < j ? j : i;

			Kd[i * n + j] = b - a <= p ? band[a * (p + 1) + b - a] : 0;
		}
	free(band);
}

/* min 1/2 x^T K x with R x = t (m rows): the dense KKT system by Gauss. */
static void
kkt(int n, const double *Kd, int m, const double *R, const double *t, double *x)
{
	int s = n + m, i, j;
	double *A = calloc((size_t)s * s, sizeof *A), *b = calloc((size_t)s, sizeof *b);

	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++)
			A[i * s + j] = Kd[i * n + j];
	for (i = 0; i < m; i++)
		for (j = 0; j < n; j++)
			A[(n + i) * s + j] = A[j * s + n + i] = R[i * n + j];
	for (i = 0; i < m; i++)
		b[n + i] = t[i];
	gauss(s, A, b);
	memcpy(x, b, (size_t)n * sizeof *x);
	free(A);
	free(b);
}

/* Row of N_j^(d)(t), j = 0..n-1 (brute.h's nder, zero off the support). */
static void
nrow(int n, int p, const double *U, int d, double t, double *row)
{
	int j;

	for (j = 0; j < n; j++)
		row[j] = nder(n, p, U, j, d, t);
}

static double
dot(int n, const double *a, const double *b)
{
	double s = 0;
	int i;

	for (i = 0; i < n; i++)
		s += a[i] * b[i];
	return s;
}

static double
quad(int n, const double *Kd, const double *x)
{
	double s = 0;
	int i, j;

	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++)
			s += x[i] * Kd[i * n + j] * x[j];
	return s / 2;
}

/* The case of the header: a point with its weight, a tangent, a point. */
static void
kkt_case(void)
{
	static const double w0[NCP] = {1, 0.4, 3, 0.7, 5, 1.5, 0.3, 1};
	double xyz[3 * NCP], Kd[NCP * NCP], R[3 * NCP], t[3], wsol[NCP], a[3][NCP], Pref[4 * NCP];
	double tw[2], Rw[2 * NCP], Nt[NCP], Nd[NCP], big = 0, diff = 0, wdiff = 0;
	struct dm_record r[3];
	struct solve_report rep;
	struct dm_curve c;
	int i, cc, k;

	for (i = 0; i < NCP; i++) {
		xyz[3 * i] = i;
		xyz[3 * i + 1] = sin(i);
		xyz[3 * i + 2] = 0.3 * i * i - 1;
	}
	make_curve_xyz(&c, NCP, DEG, U8, xyz);
	for (i = 0; i < NCP; i++)
		c.P[4 * i + 3] = w0[i];
	c.rational = 1;
	r[0] = weighted(make_record(DM_REC_POINT, 0, 0.1, 0.5, 1, -1), 2);
	r[1] = make_record(DM_REC_TANGENT, 1, 0.55, 4, -3, 2);
	r[2] = make_record(DM_REC_POINT, 0, 0.9, 6, 0.5, 1);

	/* weights: N(T) w = W at the two points (the second's W: w0(0.9)) */
	dense_k(NCP, DEG, U8, Kd);
	nrow(NCP, DEG, U8, 0, 0.1, Rw);
	nrow(NCP, DEG, U8, 0, 0.9, Rw + NCP);
	tw[0] = 2;
	tw[1] = dot(NCP, Rw + NCP, w0);
	kkt(NCP, Kd, 2, Rw, tw, wsol);

	/* x, y, z: the quotient rule at T = 0.55, the points divided by w(T) */
	nrow(NCP, DEG, U8, 0, 0.1, R);
	for (i = 0; i < NCP; i++)
		R[i] /= dot(NCP, Rw, wsol);
	nrow(NCP, DEG, U8, 0, 0.55, Nt);
	nrow(NCP, DEG, U8, 1, 0.55, Nd);
	{
		double wt = dot(NCP, Nt, wsol), wdt = dot(NCP, Nd, wsol);

		for (i = 0; i < NCP; i++)
			R[NCP + i] = (Nd[i] * wt - Nt[i] * wdt) / (wt * wt);
	}
	nrow(NCP, DEG, U8, 0, 0.9, R + 2 * NCP);
	for (i = 0; i < NCP; i++)
		R[2 * NCP + i] /= dot(NCP, Rw + NCP, wsol);
	for (cc = 0; cc < 3; cc++) {
		for (k = 0; k < 3; k++)
			t[k] = r[k].x[cc];
		kkt(NCP, Kd, 3, R, t, a[cc]);
	}
	for (i = 0; i < NCP; i++) {
		for (cc = 0; cc < 3; cc++) {
			Pref[4 * i + cc] = a[cc][i] / wsol[i];
			if (fabs(Pref[4 * i + cc]) > big)
				big = fabs(Pref[4 * i + cc]);
		}
		Pref[4 * i + 3] = wsol[i];
	}

	if (!ok(solve(&c, r, 3, 1, &rep) == 0, "exact: a point with W, a tangent, a point")) {
		curve_free(&c);
		return;
	}
	for (i = 0; i < NCP; i++) {
		for (cc = 0; cc < 3; cc++)
			diff = fmax(diff, fabs(c.P[4 * i + cc] - Pref[4 * i + cc]));
		wdiff = fmax(wdiff, fabs(c.P[4 * i + 3] - wsol[i]) / wsol[i]);
	}
	ok(wdiff <= 1e-12, "the weights are the dense KKT's of the point constraints (%.2g relative)", wdiff);
	ok(diff <= 1e-12 * big, "x, y, z are the dense KKT's of the 3D conditions (%.2g of %.3g)", diff, big);

	/*
	 * No feasible step lowers the energy: d in the null space of R (a step
	 * of one coordinate's a that keeps all three constraints) is
	 * orthogonal to K a (first order), and E(a + e d) > E(a) (second).
	 */
	{
		double Ka[NCP], d[NCP], RRt[9], Rd[3], y[3], e0, worst1 = 0, nKa = 0;
		int trial, bad2 = 0;

		for (cc = 0; cc < 3; cc++) {
			for (i = 0; i < NCP; i++)
				a[cc][i] = c.P[4 * i + cc] * c.P[4 * i + 3];
			for (i = 0; i < NCP; i++)
				Ka[i] = dot(NCP, Kd + i * NCP, a[cc]);
			nKa = fmax(nKa, sqrt(dot(NCP, Ka, Ka)));
			e0 = quad(NCP, Kd, a[cc]);
			for (trial = 0; trial < 20; trial++) {
				for (i = 0; i < NCP; i++)
					d[i] = rnd_in(-1, 1);
				/* d -= R^T (R R^T)^-1 R d */
				for (k = 0; k < 3; k++) {
					int l;

					Rd[k] = dot(NCP, R + k * NCP, d);
					for (l = 0; l < 3; l++)
						RRt[k * 3 + l] = dot(NCP, R + k * NCP, R + l * NCP);
				}
				memcpy(y, Rd, sizeof y);
				gauss(3, RRt, y);
				for (i = 0; i < NCP; i++)
					for (k = 0; k < 3; k++)
						d[i] -= R[k * NCP + i] * y[k];
				worst1 = fmax(worst1, fabs(dot(NCP, d, Ka)) / sqrt(dot(NCP, d, d)));
				for (i = 0; i < NCP; i++)
					d[i] = a[cc][i] + 1e-3 * d[i];
				bad2 += !(quad(NCP, Kd, d) > e0);
			}
		}
		ok(worst1 <= 1e-9 * nKa, "first order: K a is orthogonal to every feasible step (%.2g of |K a| %.3g)",
		    worst1, nKa);
		ok(bad2 == 0, "second order: 60 feasible steps all raise the energy (%d do not)", bad2);
	}
	solve_report_free(&rep);
	curve_free(&c);

	/* Penalty mode reaches the same curve, to the penalty's accuracy. */
	make_curve_xyz(&c, NCP, DEG, U8, xyz);
	for (i = 0; i < NCP; i++)
		c.P[4 * i + 3] = w0[i];
	c.rational = 1;
	if (ok(solve(&c, r, 3, 0, &rep) == 0, "penalty: the same case")) {
		diff = 0;
		for (i = 0; i < NCP; i++)
			for (cc = 0; cc < 3; cc++)
				diff = fmax(diff, fabs(c.P[4 * i + cc] - Pref[4 * i + cc]));
		ok(diff <= 1e-6 * big, "penalty: within 1e-6 of the exact curve (%.2g)", diff);
	}
	solve_report_free(&rep);
	curve_free(&c);
}

/* Random NURBS of degree 3-5, weights 0.1-10: every constraint holds in 3D. */
static void
random_cases(void)
{
	int trial, bad = 0, failed = 0, runs = 0;

	for (trial = 0; trial < 60; trial++) {
		int p = rnd_int(3, 5), n = p + 1 + rnd_int(2, 6), i, nr = 0, k, K;
		double U[40], xyz[3 * 20], scale = 0, worst = 0;
		struct dm_record r[8];
		struct solve_report rep;
		struct dm_curve c;

		for (i = 0; i <= p; i++) {
			U[i] = 0;
			U[n + i] = 1;
		}
		for (i = p + 1; i < n; i++)
			U[i] = (double)(i - p) / (n - p);
		for (i = 0; i < 3 * n; i++)
			xyz[i] = rnd_in(-5, 5);
		make_curve_xyz(&c, n, p, U, xyz);
		for (i = 0; i < n; i++)
			c.P[4 * i + 3] = exp(rnd_in(log(0.1), log(10)));
		c.rational = 1;
		r[nr++] = make_record(DM_REC_POINT, 0, 0, rnd_in(-5, 5), rnd_in(-5, 5), 0);
		r[nr++] = weighted(make_record(DM_REC_POINT, 0, 1, rnd_in(-5, 5), rnd_in(-5, 5), 0), rnd_in(0.5, 2));
		for (K = 1; K <= 3; K++)
			r[nr++] = make_record(K == 1 ? DM_REC_TANGENT : DM_REC_DERIV, K, rnd_in(0.05, 0.95),
			    rnd_in(-20, 20), rnd_in(-20, 20), rnd_in(-20, 20));
		runs++;
		if (solve(&c, r, nr, trial % 2, &rep) < 0) {
			failed++;
			curve_free(&c);
			continue;
		}
		for (i = 0; i < 4 * n; i++)
			if (i % 4 != 3)
				scale = fmax(scale, fabs(c.P[i]));
		for (k = 0; k < rep.ncon; k++) {
			double d[3 * (DM_MAXDEG + 1)], e = 0;
			int cc, o = rep.con[k].order;

			/* independently of the report: A4.2 on the output */
			curve_derivs(&c, rep.con[k].t, o, d);
			for (cc = 0; cc < 3; cc++)
				e = fmax(e, fabs(d[3 * o + cc] - r[k].x[cc]));
			worst = fmax(worst, e / fmax(scale, 1));
		}
		if (worst > (trial % 2 ? 1e-9 : 1e-5)) {
			bad++;
			diag("trial %d (degree %d, %d points, %s): worst relative residual %.3g", trial, p, n,
			    trial % 2 ? "exact" : "penalty", worst);
		}
		solve_report_free(&rep);
		curve_free(&c);
	}
	ok(failed == 0, "%d random degree 3-5 NURBS with orders 1, 2, 3: every one solved (%d refused)", runs, failed);
	ok(bad == 0, "every constraint holds in 3D: exact to 1e-9, penalty to 1e-5 of the size (%d do not)", bad);
}

/* Equal weights: the weight function is that constant, the curve the B-spline's. */
static void
equal_weights(void)
{
	double xyz[3 * NCP], diff = 0, big = 0;
	struct dm_record r[3];
	struct solve_report rep;
	struct dm_curve c, b;
	int i, cc, exact;

	for (i = 0; i < NCP; i++) {
		xyz[3 * i] = i;
		xyz[3 * i + 1] = cos(i);
		xyz[3 * i + 2] = 0;
	}
	r[0] = make_record(DM_REC_POINT, 0, 0, 0, 0, 0);
	r[1] = make_record(DM_REC_TANGENT, 1, 0.35, 5, 5, 0);
	r[2] = make_record(DM_REC_DERIV, 2, 0.7, 0, -40, 0);
	for (exact = 0; exact <= 1; exact++) {
		make_curve_xyz(&b, NCP, DEG, U8, xyz);
		make_curve_xyz(&c, NCP, DEG, U8, xyz);
		for (i = 0; i < NCP; i++)
			c.P[4 * i + 3] = 2.5;
		c.rational = 1;
		if (ok(solve(&b, r, 3, exact, &rep) == 0, "%s: the B-spline", exact ? "exact" : "penalty"))
			solve_report_free(&rep);
		if (ok(solve(&c, r, 3, exact, &rep) == 0, "%s: the NURBS of weights 2.5", exact ? "exact" : "penalty"))
			solve_report_free(&rep);
		diff = big = 0;
		for (i = 0; i < NCP; i++)
			for (cc = 0; cc < 3; cc++) {
				diff = fmax(diff, fabs(c.P[4 * i + cc] - b.P[4 * i + cc]));
				big = fmax(big, fabs(b.P[4 * i + cc]));
			}
		/*
		 * Exact: to rounding.  Penalty: the two systems are the same to
		 * rounding, which the penalty's condition (~1e9 here) lifts to
		 * its own accuracy, about 1e-7 of the curve's size.
		 */
		ok(diff <= (exact ? 1e-12 : 1e-6) * big, "%s: equal weights give the B-spline's curve (%.2g of %.3g)",
		    exact ? "exact" : "penalty", diff, big);
		for (diff = 0, i = 0; i < NCP; i++)
			diff = fmax(diff, fabs(c.P[4 * i + 3] - 2.5));
		ok(diff == 0, "%s: and keep their weights exactly (%.2g)", exact ? "exact" : "penalty", diff);
		curve_free(&b);
		curve_free(&c);
	}
}

int
main(void)
{
	kkt_case();
	random_cases();
	equal_weights();
	return tap_done("test_rational");
}
