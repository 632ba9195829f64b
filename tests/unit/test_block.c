/*
 * test_block.c - the evaluations made faster by doing the same operations
 * in a cheaper frame (curve_points_at: a block of points, the cubic's
 * A2.2 written out) give the same doubles, bit for bit, as the plain
 * routines they stand for (curve_point: the general A2.2 loop, a binary
 * search for the span): random curves of degrees 1 to 5, rational or
 * not, with multiple knots, at parameters in order, out of order, at the
 * knots and beside them, and outside the domain.
 */
#include <math.h>
#include <string.h>

#include "basis.h"
#include "curve.h"
#include "objects.h"
#include "tap.h"

#define MAXN 40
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
	double U[MAXN + 8], P[4 * MAXN], t[NT], x[3 * NT], y[3];
	struct dm_curve c;
	int trial, i, nt, p, n, hint, bad = 0, bad3 = 0, ntrial = 400;

	for (trial = 0; trial < ntrial; trial++) {
		p = 1 + trial % 5;
		n = rnd_int(p + 1, MAXN);
		random_knots(n, p, U);
		random_points(P, n, trial % 2, rnd() < 0.2 ? 1e6 : 10);
		make_curve(&c, n, p, U, P, trial % 2);
		nt = params(&c, t);
		hint = trial % 3 == 0 ? -1 : rnd_int(-5, n + 5);
		/* in blocks of varied sizes, the hint carried across */
		for (i = 0; i < nt; ) {
			int m = rnd_int(1, 70);
			if (m > nt - i)
				m = nt - i;
			curve_points_at(&c, t + i, m, &hint, x + 3 * i);
			i += m;
		}
		for (i = 0; i < nt; i++) {
			curve_point(&c, t[i], y);
			if (memcmp(x + 3 * i, y, sizeof y) != 0) {
				if (!bad++)
					diag("degree %d, %d cp, rational %d, t %.17g: %.17g %.17g %.17g, "
					    "curve_point %.17g %.17g %.17g", p, n, c.rational, t[i],
					    x[3 * i], x[3 * i + 1], x[3 * i + 2], y[0], y[1], y[2]);
				bad3 += p == 3;
			}
		}
		curve_free(&c);
	}
	ok(bad == 0, "curve_points_at = curve_point, bit for bit: %d curves of degrees 1-5, %d parameters each",
	    ntrial, NT);
	ok(bad3 == 0, "the cubic's A2.2 written out = basis_funs's loop");
	return tap_done("test_block");
}
