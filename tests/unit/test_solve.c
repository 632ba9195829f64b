/*
 * test_solve.c - the manipulation against independent truths: a dense KKT
 * system written here (with K by brute-force integration), closed forms
 * (the straight segment), limits (penalty -> exact), symmetry and the 3D
 * constraints on the output evaluated by curve_derivs.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "basis.h"
#include "curve.h"
#include "format.h"
#include "solve.h"

#include "brute.h"
#include "objects.h"
#include "tap.h"

static const double U1[] = { 0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1 };
static const double P1[] = { 0, 0, 0, 1, 2, 0, 3, 3, 0, 5, 3, 0, 7, 2, 0, 8, 0, 0 };

static void
mkcurve(struct dm_curve *c, int n, int p, const double *U, const double *xyz, const double *w)
{
	int i;

	curve_alloc(c, n, p, NULL);
	memcpy(c->U, U, sizeof *U * (n + p + 1));
	for (i = 0; i < n; i++) {
		memcpy(c->P + 4 * i, xyz + 3 * i, 3 * sizeof(double));
		c->P[4 * i + 3] = w ? w[i] : 1;
	}
	c->rational = w != NULL;
	c->file = "test";
	c->line = 1;
}

static struct solve_opts
opts(double alpha, double beta)
{
	struct solve_opts o;

	memset(&o, 0, sizeof o);
	o.alpha = alpha;
	o.beta = beta;
	return o;
}

static int
run(struct dm_curve *c, struct dm_record *r, int nr, const struct solve_opts *o,
    struct dm_err *e)
{
	const struct dm_record *l[32];
	struct solve_report rep;
	int i, rc;

	for (i = 0; i < nr; i++)
		l[i] = &r[i];
	rc = solve_curve(c, NULL, l, nr, o, &rep, e);
	if (rc == 0)
		solve_report_free(&rep);
	return rc;
}

static double
maxdiff(const struct dm_curve *a, const struct dm_curve *b)
{
	double d = 0;
	int i;

	for (i = 0; i < 4 * a->n; i++)
		if (fabs(a->P[i] - b->P[i]) > d)
			d = fabs(a->P[i] - b->P[i]);
	return d;
}

/* The largest |C^(k)(T) - X| over the constraints, on curve c. */
static double
worst_residual(const struct dm_curve *c, const struct dm_record *r, int nr)
{
	double d[3 * (DM_MAXDEG + 1)], worst = 0;
	int i, j;

	for (i = 0; i < nr; i++) {
		int k = r[i].kind == DM_REC_POINT ? 0 : r[i].order;

		if (r[i].kind == DM_REC_FORCE)
			continue;
		curve_derivs(c, r[i].t, k, d);
		for (j = 0; j < 3; j++)
			if (fabs(d[3 * k + j] - r[i].x[j]) > worst)
				worst = fabs(d[3 * k + j] - r[i].x[j]);
	}
	return worst;
}

/*
 * The independent formulation: dense K by composite Simpson, the dense
 * KKT matrix [K B^T; B 0] solved by Gaussian elimination, one coordinate:
 * minimise 1/2 x^T K x subject to B x = t.  x gets n numbers.
 */
static void
dense_kkt(int n, int p, const double *U, double al, double be, const int *ord,
    const double *T, const double *tg, int m, double *x)
{
	int N = n + m, i, j, k;
	double *A = calloc((size_t)N * N, sizeof *A), *b = calloc((size_t)N, sizeof *b);

	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++)
			A[i * N + j] = abs(i - j) <= p ? brute(n, p, U, i, j, al, be, 0) : 0;
	for (k = 0; k < m; k++) {
		for (j = 0; j < n; j++) {
			double v = nder(n, p, U, j, ord[k], T[k]);

			A[(n + k) * N + j] = v;
			A[j * N + n + k] = v;
		}
		b[n + k] = tg[k];
	}
	gauss(N, A, b);
	memcpy(x, b, sizeof *x * n);
	free(A);
	free(b);
}

/*
 * The guard's true 1-norm condition, densely: H = K + 2 sum r_k B_k^T B_k
 * with K by composite Simpson, r_k = mean(diag K) / |B_k|^2 (dmsolve.1),
 * and |H^-1|_1 from the n solves H x = e_j.
 */
static double
dense_guard_cond(int n, int p, const double *U, double al, double be,
    const struct dm_record *r, int nr)
{
	double *H = calloc((size_t)n * n, sizeof *H), *A = malloc((size_t)n * n * sizeof *A);
	double *x = malloc((size_t)n * sizeof *x), *b = malloc((size_t)n * sizeof *b);
	double md = 0, hn = 0, in = 0, s;
	int i, j, k;

	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++)
			H[i * n + j] = abs(i - j) <= p ? brute(n, p, U, i, j, al, be, 0) : 0;
	for (i = 0; i < n; i++)
		md += H[i * n + i] / n;
	for (k = 0; k < nr; k++) {
		double nn = 0;

		for (j = 0; j < n; j++)
			b[j] = nder(n, p, U, j, r[k].order, r[k].t);
		for (j = 0; j < n; j++)
			nn += b[j] * b[j];
		for (i = 0; i < n; i++)
			for (j = 0; j < n; j++)
				H[i * n + j] += 2 * md / nn * b[i] * b[j];
	}
	for (j = 0; j < n; j++) {
		for (i = 0, s = 0; i < n; i++)
			s += fabs(H[i * n + j]);
		if (s > hn)
			hn = s;
		memcpy(A, H, (size_t)n * n * sizeof *A);
		for (i = 0; i < n; i++)
			x[i] = i == j;
		gauss(n, A, x);
		for (i = 0, s = 0; i < n; i++)
			s += fabs(x[i]);
		if (s > in)
			in = s;
	}
	free(H);
	free(A);
	free(x);
	free(b);
	return hn * in;
}

int
main(void)
{
	struct dm_curve c, ex, ref;
	struct dm_record r[16];
	struct solve_opts o;
	struct dm_err e;
	char what[200];
	int i;

	/* Example 1: five point constraints. */
	r[0] = make_record(DM_REC_POINT, 0, 0, 0, 0, 0);
	r[1] = make_record(DM_REC_POINT, 0, 0.25, 1.5, 2.5, 0);
	r[2] = make_record(DM_REC_POINT, 0, 0.5, 4, 4, 0);
	r[3] = make_record(DM_REC_POINT, 0, 0.75, 7, 2, 0);
	r[4] = make_record(DM_REC_POINT, 0, 1, 8, 0, 0);

	/* Exact: constraints to 1e-12 relative, and the dense KKT agrees. */
	mkcurve(&ex, 6, 3, U1, P1, NULL);
	o = opts(1, 1);
	o.exact = 1;
	ok(run(&ex, r, 5, &o, &e) == 0, "example 1 exact solves");
	snprintf(what, sizeof what, "exact constraints hold to 1e-12 relative (%.1e)", worst_residual(&ex, r, 5) / 8);
	ok(worst_residual(&ex, r, 5) <= 1e-12 * 8, "%s", what);
	{
		int ord[5] = { 0, 0, 0, 0, 0 }, cc;
		double T[5], tg[5], x[6], d = 0;

		for (i = 0; i < 5; i++)
			T[i] = r[i].t;
		for (cc = 0; cc < 3; cc++) {
			for (i = 0; i < 5; i++)
				tg[i] = r[i].x[cc];
			dense_kkt(6, 3, U1, 1, 1, ord, T, tg, 5, x);
			for (i = 0; i < 6; i++)
				if (fabs(x[i] - ex.P[4 * i + cc]) > d)
					d = fabs(x[i] - ex.P[4 * i + cc]);
		}
		snprintf(what, sizeof what, "exact solution equals the dense KKT solution (%.1e)", d);
		ok(d < 1e-9, "%s", what);
	}
	/* KKT: K P lies in the span of the constraint rows (least squares). */
	{
		double KP[6], G[25], Bg[5], resid = 0, size = 0;
		int j, k, cc;

		for (cc = 0; cc < 2; cc++) {
			for (i = 0; i < 6; i++) {
				KP[i] = 0;
				for (j = 0; j < 6; j++)
					KP[i] += brute(6, 3, U1, i, j, 1, 1, 0) * ex.P[4 * j + cc];
				if (fabs(KP[i]) > size)
					size = fabs(KP[i]);
			}
			for (k = 0; k < 5; k++) {
				Bg[k] = 0;
				for (j = 0; j < 6; j++)
					Bg[k] += nder(6, 3, U1, j, 0, r[k].t) * KP[j];
				for (i = 0; i < 5; i++) {
					G[k * 5 + i] = 0;
					for (j = 0; j < 6; j++)
						G[k * 5 + i] += nder(6, 3, U1, j, 0, r[k].t) * nder(6, 3, U1, j, 0, r[i].t);
				}
			}
			gauss(5, G, Bg);
			for (j = 0; j < 6; j++) {
				double v = KP[j];

				for (k = 0; k < 5; k++)
					v -= nder(6, 3, U1, j, 0, r[k].t) * Bg[k];
				if (fabs(v) > resid)
					resid = fabs(v);
			}
		}
		snprintf(what, sizeof what, "kkt: the energy gradient is in the span of the constraint rows (%.1e of |KP|)", resid / size);
		ok(resid / size < 1e-9, "%s", what);
	}

	/* Penalty converges to exact as a grows, about like 1/a. */
	{
		double prev = HUGE_VAL, d, k;
		int mono = 1;

		for (k = 1e4; k <= 1e10; k *= 100) {
			mkcurve(&c, 6, 3, U1, P1, NULL);
			o = opts(1, 1);
			o.penalty = k;
			if (run(&c, r, 5, &o, &e) != 0)
				mono = 0;
			d = maxdiff(&c, &ex);
			printf("# a = %g: %.3e from exact\n", k, d);
			if (!(d < prev / 50))
				mono = 0;
			prev = d;
			curve_free(&c);
		}
		snprintf(what, sizeof what, "penalty solution -> exact like 1/a (a = 1e10: %.1e)", prev);
		ok(mono && prev < 1e-6, "%s", what);
		mkcurve(&c, 6, 3, U1, P1, NULL);
		o = opts(1, 1);
		i = run(&c, r, 5, &o, &e);
		d = maxdiff(&c, &ex);
		snprintf(what, sizeof what, "default penalty is within 1e-7 of exact (%.1e)", d / 8);
		ok(i == 0 && d / 8 < 1e-7, "%s", what);
		curve_free(&c);
	}

	/* Degree 1, beta 0, two end constraints: the straight segment, at the knots. */
	{
		static const double U[] = { 0, 0, 0.1, 0.5, 0.6, 1, 1 };
		static const double P[] = { 0, 0, 0, 3, 1, 0, -2, 5, 1, 4, 4, 4, 1, 1, 1 };
		double d = 0;
		int j;

		r[10] = make_record(DM_REC_POINT, 0, 0, 1, 2, 3);
		r[11] = make_record(DM_REC_POINT, 0, 1, 5, -2, 7);
		for (j = 0; j < 2; j++) {
			d = 0;
			mkcurve(&c, 5, 1, U, P, NULL);
			o = opts(2, 0);
			o.exact = j;
			ok(run(&c, r + 10, 2, &o, &e) == 0, j ? "degree 1 exact" : "degree 1 penalty");
			for (i = 0; i < 5; i++) {
				double s = U[i + 1], want[3] = { 1 + 4 * s, 2 - 4 * s, 3 + 4 * s };
				int cc;

				for (cc = 0; cc < 3; cc++)
					if (fabs(c.P[4 * i + cc] - want[cc]) > d)
						d = fabs(c.P[4 * i + cc] - want[cc]);
			}
			snprintf(what, sizeof what, "%s: degree 1, alpha only: the straight segment, P_i at t = U_i+1 (%.1e)",
			    j ? "exact" : "penalty", d);
			ok(d < (j ? 1e-13 : 1e-6), "%s", what);
			curve_free(&c);
		}
	}

	/* Rest mode with no constraints returns the input, bit for bit. */
	mkcurve(&c, 6, 3, U1, P1, NULL);
	mkcurve(&ref, 6, 3, U1, P1, NULL);
	o = opts(1, 1);
	o.rest = 1;
	ok(run(&c, r, 0, &o, &e) == 0 && maxdiff(&c, &ref) == 0, "rest mode with no constraints returns the input");
	o.gamma = 3;
	ok(run(&c, r, 0, &o, &e) == 0 && maxdiff(&c, &ref) == 0, "rest mode -g with no constraints returns the input");
	/* Rest mode with constraints met by the input changes nothing. */
	{
		double pt[3];

		curve_point(&ref, 0.4, pt);
		r[12] = make_record(DM_REC_POINT, 0, 0.4, pt[0], pt[1], pt[2]);
		o.gamma = 0;
		o.exact = 1;
		i = run(&c, r + 12, 1, &o, &e);
		snprintf(what, sizeof what, "rest mode: a constraint the input meets leaves it (%.1e)", maxdiff(&c, &ref));
		ok(i == 0 && maxdiff(&c, &ref) < 1e-12, "%s", what);
	}
	curve_free(&c);
	curve_free(&ref);

	/* A force bends a straight beam held at its ends the way a beam bends. */
	{
		double line[3 * 9], lo[3], hi[3], mid[3], mid2[3], U[9 + 4];
		int j, sym, solved;

		for (i = 0; i < 9; i++) {
			line[3 * i] = i / 8.0;
			line[3 * i + 1] = line[3 * i + 2] = 0;
		}
		knots_clamped_uniform(9, 3, U);
		r[0] = make_record(DM_REC_POINT, 0, 0, 0, 0, 0);
		r[1] = make_record(DM_REC_POINT, 0, 1, 1, 0, 0);
		r[2] = make_record(DM_REC_FORCE, 0, 0.5, 0, -1, 0);
		mkcurve(&c, 9, 3, U, line, NULL);
		o = opts(0, 1);
		o.exact = 1;
		solved = run(&c, r, 3, &o, &e) == 0;
		ok(solved, "beam: ends held, a force down in the middle");
		curve_point(&c, 0.5, mid);
		ok(mid[1] < 0, "beam: the middle moves the way the force pushes");
		/* The input line is symmetric too: only a solved curve counts. */
		for (sym = solved, j = 1; j < 10; j++) {
			curve_point(&c, 0.5 - j / 20.0, lo);
			curve_point(&c, 0.5 + j / 20.0, hi);
			if (fabs(lo[1] - hi[1]) > 1e-12 || fabs(lo[0] + hi[0] - 1) > 1e-12 || lo[1] < mid[1] || lo[1] > 0)
				sym = 0;
		}
		ok(sym, "beam: deflection symmetric, largest in the middle, never above the line");
		curve_free(&c);
		r[2].x[1] = -2;
		mkcurve(&c, 9, 3, U, line, NULL);
		i = run(&c, r, 3, &o, &e);
		curve_point(&c, 0.5, mid2);
		snprintf(what, sizeof what, "beam: twice the force, twice the deflection (%.6g vs %.6g)", mid2[1], mid[1]);
		ok(solved && i == 0 && fabs(mid2[1] - 2 * mid[1]) < 1e-12, "%s", what);
		curve_free(&c);
	}

	/* NURBS with all weights equal gives the B-spline result. */
	{
		static const double W[] = { 2.5, 2.5, 2.5, 2.5, 2.5, 2.5 };
		int j;

		r[0] = make_record(DM_REC_POINT, 0, 0, 0, 0, 0);
		r[1] = make_record(DM_REC_POINT, 0, 0.25, 1.5, 2.5, 0);
		r[2] = make_record(DM_REC_POINT, 0, 0.5, 4, 4, 0);
		r[3] = make_record(DM_REC_TANGENT, 1, 0.75, 7, -2, 1);
		r[4] = make_record(DM_REC_POINT, 0, 1, 8, 0, 0);
		for (j = 0; j < 2; j++) {
			double d = 0;
			int rc;

			mkcurve(&c, 6, 3, U1, P1, W);
			mkcurve(&ref, 6, 3, U1, P1, NULL);
			o = opts(1, 1);
			o.exact = j;
			rc = run(&c, r, 5, &o, &e);
			rc |= run(&ref, r, 5, &o, &e);
			for (i = 0; i < 6; i++) {
				int cc;

				for (cc = 0; cc < 3; cc++)
					if (fabs(c.P[4 * i + cc] - ref.P[4 * i + cc]) > d)
						d = fabs(c.P[4 * i + cc] - ref.P[4 * i + cc]);
				if (fabs(c.P[4 * i + 3] - 2.5) > d)
					d = fabs(c.P[4 * i + 3] - 2.5);
			}
			/*
			 * Exact mode: to rounding.  The penalty system's rounding
			 * grows with a: at the default it is about 1e-8 of the
			 * curve's size, as large as the penalty error itself.
			 */
			snprintf(what, sizeof what, "%s: NURBS with equal weights = the B-spline manipulation (%.1e)",
			    j ? "exact" : "penalty", d);
			ok(rc == 0 && d < (j ? 1e-12 : 1e-6 * 8), "%s", what);
			curve_free(&c);
			curve_free(&ref);
		}
	}

	/*
	 * The 4D system against a direct homogeneous formulation: dense KKT
	 * for w with B w = W, then for each of x, y, z with B (w x) = X W.
	 */
	{
		static const double W[] = { 1, 0.9, 1.2, 1.1, 0.9, 1 };
		int ord[5] = { 0, 0, 0, 0, 0 }, cc;
		double T[5], tg[5], wsol[6], x[6], d = 0;

		r[0] = make_record(DM_REC_POINT, 0, 0, 0, 0, 0);
		r[1] = make_record(DM_REC_POINT, 0, 0.25, 1.5, 2.5, 0);
		r[2] = make_record(DM_REC_POINT, 0, 0.5, 4, 4, 0);
		r[3] = make_record(DM_REC_POINT, 0, 0.75, 7, 2, 0);
		r[4] = make_record(DM_REC_POINT, 0, 1, 8, 0, 0);
		r[2].has_w = 1;
		r[2].w = 1.4;
		mkcurve(&c, 6, 3, U1, P1, W);
		for (i = 0; i < 5; i++) {
			T[i] = r[i].t;
			tg[i] = r[i].has_w ? r[i].w : curve_weight(&c, r[i].t);
		}
		dense_kkt(6, 3, U1, 1, 1, ord, T, tg, 5, wsol);
		o = opts(1, 1);
		o.exact = 1;
		i = run(&c, r, 5, &o, &e);
		if (i < 0)
			printf("# %s\n", e.msg);
		ok(i == 0, "nurbs example solves exactly");
		for (i = 0; i < 6; i++)
			if (fabs(wsol[i] - c.P[4 * i + 3]) > d)
				d = fabs(wsol[i] - c.P[4 * i + 3]);
		for (cc = 0; cc < 3; cc++) {
			double t2[5];

			for (i = 0; i < 5; i++)
				t2[i] = r[i].x[cc] * tg[i];
			dense_kkt(6, 3, U1, 1, 1, ord, T, t2, 5, x);
			for (i = 0; i < 6; i++)
				if (fabs(x[i] / wsol[i] - c.P[4 * i + cc]) > d)
					d = fabs(x[i] / wsol[i] - c.P[4 * i + cc]);
		}
		snprintf(what, sizeof what, "4D solution equals the dense homogeneous formulation (%.1e)", d);
		ok(d < 1e-9, "%s", what);
		snprintf(what, sizeof what, "nurbs: every point constraint holds in 3D (%.1e)", worst_residual(&c, r, 5));
		ok(worst_residual(&c, r, 5) < 1e-11, "%s", what);
		ok(fabs(curve_weight(&c, 0.5) - 1.4) < 1e-12, "nurbs: w(T) is the constraint weight");
		curve_free(&c);
	}

	/* Rational tangent constraints hold in 3D to 1e-9: alone (iterated) and with a point at the same T. */
	{
		static const double W[] = { 1, 3, 0.5, 2, 0.7, 1 };
		int j;

		r[0] = make_record(DM_REC_POINT, 0, 0, 0, 0, 0);
		r[1] = make_record(DM_REC_TANGENT, 1, 0.3, 10, 10, 0);
		r[2] = make_record(DM_REC_POINT, 0, 0.6, 5, 3, 0);
		r[3] = make_record(DM_REC_TANGENT, 1, 0.6, 8, -3, 2);
		r[4] = make_record(DM_REC_POINT, 0, 1, 8, 0, 0);
		r[5] = make_record(DM_REC_DERIV, 2, 0.85, 0, -40, 0);
		for (j = 0; j < 2; j++) {
			double scale = 10;

			mkcurve(&c, 6, 3, U1, P1, W);
			o = opts(1, 1);
			o.exact = j;
			ok(run(&c, r, 6, &o, &e) == 0, "rational tangents and a second derivative solve");
			snprintf(what, sizeof what, "%s: rational derivative constraints hold in 3D (%.1e)",
			    j ? "exact" : "penalty", worst_residual(&c, r, 6) / scale);
			ok(worst_residual(&c, r, 6) / scale < (j ? 1e-9 : 1e-6), "%s", what);
			curve_free(&c);
		}
	}

	/* Weight positivity: constraint weights too far apart. */
	{
		static const double W[] = { 1, 1, 1, 1, 1, 1 };

		r[0] = make_record(DM_REC_POINT, 0, 0, 0, 0, 0);
		r[1] = make_record(DM_REC_POINT, 0, 0.3, 1.5, 2.5, 0);
		r[2] = make_record(DM_REC_POINT, 0, 0.4, 4, 4, 0);
		r[3] = make_record(DM_REC_POINT, 0, 1, 8, 0, 0);
		r[1].has_w = 1;
		r[1].w = 1;
		r[2].has_w = 1;
		r[2].w = 60;
		mkcurve(&c, 6, 3, U1, P1, W);
		mkcurve(&ref, 6, 3, U1, P1, W);
		o = opts(1, 1);
		o.exact = 1;
		i = run(&c, r, 4, &o, &e);
		printf("# %s\n", e.msg);
		ok(i == -1 && strstr(e.msg, "weight of control point") && strstr(e.msg, "60"),
		    "a weight driven <= 0 is an error naming the point and the weights");
		ok(maxdiff(&c, &ref) == 0, "the curve is left as it was on failure");
		curve_free(&c);
		curve_free(&ref);
	}

	/* Under-determined and conflicting cases. */
	{
		struct { int nr; double al, be; int exact; const char *want; } bad[] = {
			{ 0, 1, 1, 0, "no constraint" },
			{ 1, 0, 1, 0, "bending alone" },
			{ 2, 1, 1, 1, "conflict" },
		};
		int j;

		for (j = 0; j < 3; j++) {
			mkcurve(&c, 6, 3, U1, P1, NULL);
			r[0] = make_record(DM_REC_POINT, 0, 0.5, 0, 0, 0);
			r[1] = make_record(DM_REC_POINT, 0, 0.5, 1, 0, 0);
			o = opts(bad[j].al, bad[j].be);
			o.exact = bad[j].exact;
			i = run(&c, r, bad[j].nr, &o, &e);
			printf("# %s\n", e.msg);
			snprintf(what, sizeof what, "refused: %s", bad[j].want);
			ok(i == -1 && strstr(e.msg, bad[j].want) != NULL, "%s", what);
			curve_free(&c);
		}
		mkcurve(&c, 6, 3, U1, P1, NULL);
		r[0] = make_record(DM_REC_TANGENT, 1, 0.5, 1, 0, 0);
		o = opts(1, 1);
		i = run(&c, r, 1, &o, &e);
		ok(i == -1 && strstr(e.msg, "free to move") != NULL, "refused: tangent alone with stretching");
		curve_free(&c);
	}
	/*
	 * The condition estimate against the guard's true condition: exact
	 * mode estimates the guard from its own factor, the penalty method
	 * from the penalty matrix's (solve.c).  Both must be lower bounds
	 * within the estimator's factor 3, and where the condition matters
	 * (above 1e6) the penalty method's within 5% of exact mode's.
	 */
	{
		struct { double al, be; int nr; double lo, hi; int tangents; } cs[] = {
			{ 1, 0, 10, 0, 1, 0 },
			{ 0, 1, 2, 0, 1, 0 },
			{ 0, 1, 3, 0, 0.05, 0 },
			{ 1, 1, 6, 0.1, 0.9, 1 },
			{ 1e-6, 1, 2, 0, 0.02, 0 },
			{ 0, 1, 12, 0, 1, 1 },
		};
		double U[64], xyz[3 * 40], cond[2], truth;
		int n = 40, j, k, mode;

		knots_clamped_uniform(n, 3, U);
		for (i = 0; i < n; i++) {
			xyz[3 * i] = (double)i / (n - 1);
			xyz[3 * i + 1] = sin(3.0 * i / (n - 1));
			xyz[3 * i + 2] = 0;
		}
		for (j = 0; j < (int)(sizeof cs / sizeof cs[0]); j++) {
			for (k = 0; k < cs[j].nr; k++) {
				double t = cs[j].lo + (cs[j].hi - cs[j].lo) * k / (cs[j].nr - 1);

				r[k] = cs[j].tangents && k % 2 ? make_record(DM_REC_TANGENT, 1, t, 1, 0.5, 0) :
				    make_record(DM_REC_POINT, 0, t, t, cos(t), 0);
			}
			truth = dense_guard_cond(n, 3, U, cs[j].al, cs[j].be, r, cs[j].nr);
			for (mode = 0; mode < 2; mode++) {
				const struct dm_record *l[16];
				struct solve_report rep;

				for (k = 0; k < cs[j].nr; k++)
					l[k] = &r[k];
				mkcurve(&c, n, 3, U, xyz, NULL);
				o = opts(cs[j].al, cs[j].be);
				o.exact = mode;
				cond[mode] = 0;
				if (solve_curve(&c, NULL, l, cs[j].nr, &o, &rep, &e) == 0) {
					cond[mode] = rep.cond;
					solve_report_free(&rep);
				}
				curve_free(&c);
			}
			snprintf(what, sizeof what,
			    "case %d: condition estimates %.4g (penalty) %.4g (exact), guard's true %.4g",
			    j, cond[0], cond[1], truth);
			ok(cond[1] <= truth * (1 + 1e-9) && cond[1] >= truth / 3 &&
			    cond[0] <= truth * (1 + 1e-9) && cond[0] >= truth / 3 &&
			    (truth < 1e6 || cond[0] >= 0.95 * cond[1]), "%s", what);
		}
	}
	curve_free(&ex);
	return tap_done("test_solve");
}
