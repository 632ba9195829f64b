/*
 * test_spanhint.c - the span hint (find_span_hint, curve_point_at and the
 * like): the same span as find_span's binary search for every parameter
 * (knots, multiple knots, the ends, past them, nan) and every hint
 * (right, one off, far off, out of range); and evaluation with hints is
 * the caller's state only: two curves evaluated alternately give the
 * same doubles, bit for bit, as each alone and as without a hint.
 */
#include <limits.h>
#include <math.h>
#include <string.h>

#include "basis.h"
#include "curve.h"
#include "surface.h"
#include "objects.h"
#include "tap.h"

/* The parameters worth trying on U: each knot, its neighbours, midpoints. */
static int
probes(const double *U, int m, double *t)
{
	int i, k = 0;

	for (i = 0; i <= m; i++) {
		t[k++] = U[i];
		t[k++] = nextafter(U[i], -INFINITY);
		t[k++] = nextafter(U[i], INFINITY);
		if (i < m)
			t[k++] = 0.5 * (U[i] + U[i + 1]);
	}
	t[k++] = U[0] - 1;
	t[k++] = U[m] + 1;
	t[k++] = NAN;
	return k;
}

static void
check_spans(const char *what, int n, int p, const double *U)
{
	double t[4 * 64];
	int nt = probes(U, n + p, t), i, h, bad = 0;
	int odd[] = { INT_MIN, -1, 0, INT_MAX, n + p + 1, n, n - 1, p - 1 };

	for (i = 0; i < nt; i++) {
		int s = find_span(n, p, t[i], U);
		for (h = -2; h < n + 3 + (int)(sizeof odd / sizeof odd[0]); h++) {
			int hint = h < n + 3 ? h : odd[h - n - 3], got;
			got = find_span_hint(n, p, t[i], U, &hint);
			if (got != s || hint != s) {
				if (!bad++)
					diag("%s: t %.17g hint %d: %d (hint left %d), find_span %d",
					    what, t[i], h < n + 3 ? h : odd[h - n - 3], got, hint, s);
			}
		}
	}
	ok(bad == 0, "%s: find_span_hint = find_span at %d parameters, every hint", what, nt);
}

/* The walk dmeval takes: N uniform parameters, each from the last hint. */
static int
walk_same(const struct dm_curve *c, int d, long n)
{
	double a = curve_tmin(c), b = curve_tmax(c), x[3 * 4], y[3 * 4];
	int hint = 12345, bad = 0;
	long i;

	for (i = 0; i < n; i++) {
		double t = i == n - 1 ? b : a + (b - a) * ((double)i / (double)(n - 1));
		if (d == 0) {
			curve_point(c, t, x);
			curve_point_at(c, t, &hint, y);
		} else {
			curve_derivs(c, t, d, x);
			curve_derivs_at(c, t, d, &hint, y);
		}
		bad += memcmp(x, y, sizeof(double) * 3 * (d + 1)) != 0;
	}
	return bad;
}

int
main(void)
{
	static const double U1[] = { 0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 4 };
	static const double U2[] = { -1, -0.5, 0, 0.25, 0.25, 1, 1.5, 2, 3 };	/* unclamped */
	static const double U3[] = { 0, 0, 1, 1 };
	static const double U4[] = { 0, 0, 0, 0, 1e-300, 1e-300, 0.5, 1, 1, 1, 1 };
	double P1[4 * 10], P2[4 * 10], x[2][3 * 3], y[2][3 * 3], S[4 * 6 * 5];
	struct dm_curve c1, c2;
	struct dm_surface s;
	int i, j, h1 = -1, h2 = -1, bad, hs[2] = { -1, -1 };

	check_spans("double and triple knots, clamped", 10, 3, U1);
	check_spans("unclamped, a double knot", 6, 2, U2);
	check_spans("one span", 2, 1, U3);
	check_spans("a span of 1e-300 at the start", 7, 3, U4);

	for (i = 0; i < 10; i++) {
		P1[4 * i] = i;
		P1[4 * i + 1] = sin(i);
		P1[4 * i + 2] = cos(3 * i);
		P1[4 * i + 3] = 1 + 0.1 * i;
		P2[4 * i] = -i;
		P2[4 * i + 1] = i * i;
		P2[4 * i + 2] = 0.5;
		P2[4 * i + 3] = 1;
	}
	make_curve(&c1, 10, 3, U1, P1, 1);
	make_curve(&c2, 6, 2, U2, P2, 0);
	/* c2's domain is [U2[2], U2[6]] = [0, 1.5] */
	ok(walk_same(&c1, 0, 1000) == 0, "rational, multiple knots: curve_point_at = curve_point");
	ok(walk_same(&c1, 2, 1000) == 0, "rational: curve_derivs_at = curve_derivs, d = 2");
	ok(walk_same(&c2, 0, 777) == 0, "unclamped: curve_point_at = curve_point");
	ok(walk_same(&c2, 1, 777) == 0, "unclamped: curve_derivs_at = curve_derivs, d = 1");

	/* Alternately, each with its own hint, against one after the other. */
	bad = 0;
	for (i = 0; i < 500; i++) {
		double t1 = 4.0 * i / 499, t2 = 1.5 * (499 - i) / 499;
		curve_derivs_at(&c1, t1, 2, &h1, x[0]);
		curve_derivs_at(&c2, t2, 2, &h2, x[1]);
		curve_derivs(&c1, t1, 2, y[0]);
		curve_derivs(&c2, t2, 2, y[1]);
		bad += memcmp(x, y, sizeof x) != 0;
	}
	ok(bad == 0, "two curves evaluated alternately = each evaluated alone");

	for (i = 0; i < 6 * 5; i++) {
		S[4 * i] = i % 5;
		S[4 * i + 1] = i / 5;
		S[4 * i + 2] = sin(i);
		S[4 * i + 3] = 1 + 0.01 * i;
	}
	{
		static const double SU[] = { 0, 0, 0, 1, 1, 2, 3, 3, 3 };
		static const double SV[] = { 0, 0, 0.5, 1, 1.5, 2, 2 };
		make_surface(&s, 6, 5, 2, 1, SU, SV, S, 1);
	}
	bad = 0;
	for (i = 0; i <= 40; i++)
		for (j = 0; j <= 30; j++) {
			double u = 3.0 * i / 40, v = 2.0 * j / 30, a[3 * 6], b[3 * 6];
			surface_derivs(&s, u, v, 0, a);
			surface_point_at(&s, u, v, hs, b);
			bad += memcmp(a, b, 3 * sizeof(double)) != 0;
			surface_point(&s, u, v, b);
			bad += memcmp(a, b, 3 * sizeof(double)) != 0;
			surface_derivs(&s, u, v, 2, a);
			surface_derivs_at(&s, u, v, 2, hs, b);
			bad += memcmp(a, b, sizeof a) != 0;
		}
	ok(bad == 0, "surface_point(_at) = surface_derivs at order 0, bit for bit; _at = plain at order 2");
	curve_free(&c1);
	curve_free(&c2);
	surface_free(&s);
	return tap_done("test_spanhint");
}
