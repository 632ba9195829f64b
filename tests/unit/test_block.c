/*
 * test_block.c - the evaluations made faster by doing the same operations
 * in a cheaper frame (the cubic's A2.2 written out, basis_funs3 and
 * basis_funs at p = 3; curve_point, curve_point_at and curve_points_at,
 * a block of points, on top) give the same doubles, bit for bit, as the
 * general loops they stand for, copied here as they were (A2.2 and
 * A4.1, the span by a binary search; binomial's product loop): random curves of degrees 1 to 5,
 * rational or not, with multiple knots, at parameters in order, out of
 * order, at the knots and beside them, and outside the domain.
 */
#include <math.h>
#include <string.h>

#include "basis.h"
#include "curve.h"
#include "dmlimits.h"
#include "objects.h"
#include "tap.h"

#define MAXN 40

/* A2.2's loop, as basis.c has it for every degree. */
static void
ref_funs(int s, double u, int p, const double *U, double *N)
{
	double left[DM_MAXDEG + 1], right[DM_MAXDEG + 1], saved, temp;
	int j, r;

	N[0] = 1.0;
	for (j = 1; j <= p; j++) {
		left[j] = u - U[s + 1 - j];
		right[j] = U[s + j] - u;
		saved = 0.0;
		for (r = 0; r < j; r++) {
			temp = N[r] / (right[r + 1] + left[j - r]);
			N[r] = saved + right[r + 1] * temp;
			saved = left[j - r] * temp;
		}
		N[j] = saved;
	}
}

/* A4.1 on ref_funs, the domain clamped and the span searched as curve.c does. */
static void
ref_point(const struct dm_curve *c, double t, double out[3])
{
	double N[DM_MAXDEG + 1], h[4] = { 0, 0, 0, 0 };
	const double *P;
	int j, s, p = c->p;

	if (t < c->U[p])
		t = c->U[p];
	if (t > c->U[c->n])
		t = c->U[c->n];
	s = find_span(c->n, p, t, c->U);
	ref_funs(s, t, p, c->U, N);
	P = c->P + 4 * (s - p);
	for (j = 0; j <= p; j++, P += 4) {
		double nw = N[j] * P[3];
		h[0] += nw * P[0];
		h[1] += nw * P[1];
		h[2] += nw * P[2];
		h[3] += nw;
	}
	for (j = 0; j < 3; j++)
		out[j] = c->rational ? h[j] / h[3] : h[j];
}
#define NT 600

/* Knots for n functions of degree p: clamped or not, some repeated. */
static void
random_knots(int n, int p, double *U)
{
	int i, m = n + p, clamped = rnd() < 0.5;

	U[0] = rnd_in(-3, 3);
	for (i = 1; i <= m; i++) {
		int repeat = (clamped && (i <= p || i > n)) ||
		    (i > p && i < n && rnd() < 0.15 && U[i - 1] > U[p]);
		U[i] = repeat ? U[i - 1] : U[i - 1] + rnd_in(0.01, 2);
	}
}

/* Parameters: a walk in order, knots and their neighbours, a shuffle. */
static int
params(const struct dm_curve *c, double *t)
{
	double a = curve_tmin(c), b = curve_tmax(c);
	int i, k = 0, m = c->n + c->p;

	for (i = 0; i < 300; i++)
		t[k++] = i == 299 ? b : a + (b - a) * ((double)i / 299);
	for (i = 0; i <= m && k < NT - 60; i++) {
		t[k++] = c->U[i];
		t[k++] = nextafter(c->U[i], -INFINITY);
		t[k++] = nextafter(c->U[i], INFINITY);
	}
	t[k++] = a - 1;
	t[k++] = b + 1;
	t[k++] = -0.0;
	while (k < NT)
		t[k++] = rnd_in(a - 0.1, b + 0.1);
	return k;
}

int
main(void)
{
	double U[MAXN + 8], P[4 * MAXN], t[NT], x[3 * NT], y[3], z[3], w[3];
	double N[DM_MAXDEG + 1], R[DM_MAXDEG + 1];
	struct dm_curve c;
	int trial, i, nt, p, n, hint, hint1, bad = 0, bad3 = 0, badf = 0, ntrial = 400;

	for (trial = 0; trial < ntrial; trial++) {
		p = 1 + trial % 5;
		n = rnd_int(p + 1, MAXN);
		random_knots(n, p, U);
		random_points(P, n, trial % 2, rnd() < 0.2 ? 1e6 : 10);
		make_curve(&c, n, p, U, P, trial % 2);
		nt = params(&c, t);
		hint = hint1 = trial % 3 == 0 ? -1 : rnd_int(-5, n + 5);
		/* in blocks of varied sizes, the hint carried across */
		for (i = 0; i < nt; ) {
			int m = rnd_int(1, 70);
			if (m > nt - i)
				m = nt - i;
			curve_points_at(&c, t + i, m, &hint, x + 3 * i);
			i += m;
		}
		for (i = 0; i < nt; i++) {
			ref_point(&c, t[i], y);
			curve_point(&c, t[i], z);
			curve_point_at(&c, t[i], &hint1, w);
			if (memcmp(x + 3 * i, y, sizeof y) != 0 || memcmp(z, y, sizeof y) != 0 ||
			    memcmp(w, y, sizeof y) != 0) {
				if (!bad++)
					diag("degree %d, %d cp, rational %d, t %.17g: %.17g %.17g %.17g, "
					    "the loops' %.17g %.17g %.17g", p, n, c.rational, t[i],
					    x[3 * i], x[3 * i + 1], x[3 * i + 2], y[0], y[1], y[2]);
				bad3 += p == 3;
			}
		}
		/* the basis itself, in every non-empty span, at and between its ends */
		for (i = 0; i < 40; i++) {
			int s = rnd_int(p, n - 1);
			double u;
			if (!(U[s] < U[s + 1]))
				continue;
			u = i % 4 == 0 ? U[s] : i % 4 == 1 ? U[s + 1] : rnd_in(U[s], U[s + 1]);
			basis_funs(s, u, p, U, N);
			ref_funs(s, u, p, U, R);
			badf += memcmp(N, R, sizeof(double) * (size_t)(p + 1)) != 0;
			if (p == 3) {
				basis_funs3(s, u, U, N);
				badf += memcmp(N, R, 4 * sizeof(double)) != 0;
			}
		}
		curve_free(&c);
	}
	ok(bad == 0, "curve_points_at, curve_point_at, curve_point = A2.2 and A4.1's loops, bit for bit: "
	    "%d curves of degrees 1-5, %d parameters each", ntrial, NT);
	ok(bad3 == 0, "the cubic's points written out = the loops'");
	ok(badf == 0, "basis_funs, and basis_funs3 at p = 3, = A2.2's loop, bit for bit");
	/* binomial's table against the loop it replaced, and past its end */
	badf = 0;
	for (n = 0; n <= DM_MAXDEG + 6; n++)
		for (p = 0; p <= n; p++) {
			double b = 1;
			for (i = 1; i <= p; i++)
				b = b * (n - p + i) / i;
			badf += binomial(n, p) != b;
		}
	ok(badf == 0, "binomial(n, k) = the product loop, n to DM_MAXDEG + 6");
	return tap_done("test_block");
}
