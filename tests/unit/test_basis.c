/*
 * test_basis.c - knot spans and B-spline basis functions (basis.h)
 * against independent truths:
 *  - the Cox-de Boor recursion on the full knot vector (NURBS Book
 *    eq. 2.5) and its derivative recurrence (eq. 2.9, applied k times),
 *    written here as a table over all functions, not per span as A2.2/A2.3;
 *  - partition of unity, non-negativity, local support, and the sum of
 *    the k-th derivatives being zero;
 *  - central differences of the lower order;
 *  - the Bernstein polynomials for the Bezier knot vector;
 *  - the worked examples 2.3 and 2.4 of The NURBS Book.
 */
#include <math.h>
#include <string.h>

#include "basis.h"
#include "dmlimits.h"
#include "refbasis.h"
#include "tap.h"

#define MAXKNOTS REF_MAXKNOTS
#define EPS 2.220446049250313e-16

/* The reference's table: R[k * n + i] = k-th derivative of N_{i,p}. */
static double R[(DM_MAXDEG + 1) * REF_MAXKNOTS];

static double
binom(int n, int k)
{
	double r = 1.0;
	int i;

	for (i = 1; i <= k; i++)
		r = r * (n - k + i) / i;
	return r;
}

/* basis_funs/basis_ders against the reference at u, with tolerances. */
static int
check_at(int n, int p, double u, const double *U, int kmax, double *worst_val,
    double *worst_der)
{
	double N[DM_MAXDEG + 1], ders[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	double sum, scale, err;
	int s = find_span(n, p, u, U), i, j, k, good = 1;

	if (s != ref_span(n, p, u, U)) {
		diag("span %d, the linear scan says %d at u = %.17g", s, ref_span(n, p, u, U), u);
		return 0;
	}
	basis_funs(s, u, p, U, N);
	basis_ders(s, u, p, kmax, U, ders);
	ref_ders(n, p, kmax, u, U, R);
	sum = 0.0;
	for (j = 0; j <= p; j++) {
		i = s - p + j;
		/* non-negative, and u inside the support [u_i, u_{i+p+1}] */
		if (!(N[j] >= 0.0) || u < U[i] || u > U[i + p + 1])
			good = 0;
		err = fabs(N[j] - R[i]);
		if (err > *worst_val)
			*worst_val = err;
		/* A2.2 and A2.3 give the same function values */
		if (ders[j] != N[j] && fabs(ders[j] - N[j]) > 4 * (p + 1) * EPS)
			good = 0;
		sum += N[j];
	}
	if (fabs(sum - 1.0) > 4 * (p + 1) * EPS)
		good = 0;
	/* local support: the reference is zero for every other function */
	for (i = 0; i < n; i++)
		if ((i < s - p || i > s) && R[i] != 0.0)
			good = 0;
	for (k = 1; k <= kmax; k++) {
		scale = 0.0;
		for (j = 0; j <= p; j++)
			if (fabs(R[k * n + s - p + j]) > scale)
				scale = fabs(R[k * n + s - p + j]);
		sum = 0.0;
		for (j = 0; j <= p; j++) {
			double d = ders[k * (p + 1) + j], r = k <= p ? R[k * n + s - p + j] : 0.0;

			sum += d;
			err = scale > 0.0 ? fabs(d - r) / scale : fabs(d);
			if (err > *worst_der)
				*worst_der = err;
		}
		/* sum of the k-th derivatives of a partition of unity is 0 */
		if (fabs(sum) > 1e-9 * (scale > 1.0 ? scale : 1.0))
			good = 0;
	}
	return good;
}

static void
test_random_vectors(void)
{
	static double U[MAXKNOTS];
	int trials = tap_full() ? 100 : 5, kind, p, t, q, n, kmax;

	for (kind = CLAMPED; kind <= MIXED; kind++) {
		for (p = 1; p <= DM_MAXDEG; p++) {
			double worst_val = 0.0, worst_der = 0.0;
			int good = 1;

			/* one order past p (must be zero), within nd <= DM_MAXDEG */
			kmax = p < DM_MAXDEG ? p + 1 : DM_MAXDEG;
			for (t = 0; t < trials; t++) {
				n = p + 1 + rnd_int(0, MAXKNOTS - 2 * p - 2);
				make_knots(kind, n, p, U);
				if (knots_check(n, p, U, NULL, "x", 1) != 0) {
					diag("made an invalid knot vector (test bug)");
					good = 0;
					continue;
				}
				for (q = 0; q < 20; q++)
					good &= check_at(n, p, rnd_in(U[p], U[n]), U, kmax,
					    &worst_val, &worst_der);
				/* the ends of the domain and each knot inside it */
				good &= check_at(n, p, U[p], U, kmax, &worst_val, &worst_der);
				good &= check_at(n, p, U[n], U, kmax, &worst_val, &worst_der);
				for (q = p + 1; q < n; q++)
					good &= check_at(n, p, U[q], U, kmax, &worst_val, &worst_der);
			}
			/*
			 * Values in [0, 1] from sums of p + 1 positive terms:
			 * a few ulps per level.  Derivatives, relative to the
			 * largest of their order: the recurrences divide by
			 * knot differences as small as 0.05 of the length and
			 * differ in the order of subtraction, so cancellation
			 * grows with the order; 1e-10 is far above what they
			 * show (under 1e-12 at degree 24) and far below any
			 * wrong coefficient (>= 1/p).
			 */
			ok(good && worst_val <= 8 * (p + 1) * EPS && worst_der <= 1e-10,
			    "%s knots, degree %d: unity, >= 0, support, ders vs eq. 2.9 (val err %.2g, der err %.2g)",
			    kind_name[kind], p, worst_val, worst_der);
		}
	}
}

/* basis_ders order k against the central difference of order k - 1. */
static void
test_central_differences(void)
{
	static double U[MAXKNOTS];
	double dp[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)], dm[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	double d0[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	int p, t, n, s, j, k;

	for (p = 1; p <= 8; p++) {
		double worst = 0.0;

		for (t = 0; t < 50; t++) {
			double u, h, lo, hi, up, um;

			n = p + 1 + rnd_int(0, 20);
			make_knots(t % 2 ? REPEATED : CLAMPED, n, p, U);
			u = rnd_in(U[p], U[n]);
			s = find_span(n, p, u, U);
			lo = U[s];
			hi = U[s + 1];
			/* a polynomial on the span: keep u +- h inside it */
			u = lo + (hi - lo) * rnd_in(0.25, 0.75);
			h = (hi - lo) * 1e-4;
			basis_ders(s, u, p, p, U, d0);
			/* the steps as represented, so rounding of u +- h cancels */
			up = u + h;
			um = u - h;
			basis_ders(s, up, p, p, U, dp);
			basis_ders(s, um, p, p, U, dm);
			ref_ders(n, p, p, u, U, R);
			for (k = 1; k <= p; k++) {
				/*
				 * Error of the central difference of f = N^(k-1):
				 * h^2/6 f^(3)(u) + h^4/120 f^(5)(u) (f is a
				 * polynomial on the span, so the series ends)
				 * plus rounding (p + 1) eps |f| / h (A2.3 sums
				 * p + 1 terms of that size); the derivatives
				 * of order k+2 and k+4 come from the reference.
				 */
				double sm = 0, tol;

				for (j = 0; j <= p; j++)
					if (fabs(d0[(k - 1) * (p + 1) + j]) > sm)
						sm = fabs(d0[(k - 1) * (p + 1) + j]);
				for (j = 0; j <= p; j++) {
					double cd = (dp[(k - 1) * (p + 1) + j] - dm[(k - 1) * (p + 1) + j]) / (up - um);
					double f3 = k + 2 <= p ? fabs(R[(k + 2) * n + s - p + j]) : 0;
					double f5 = k + 4 <= p ? fabs(R[(k + 4) * n + s - p + j]) : 0;
					double e;

					tol = 2 * (h * h / 6 * f3 + h * h * h * h / 120 * f5) + 4 * (p + 1) * EPS * sm / h;
					e = fabs(cd - d0[k * (p + 1) + j]) / tol;
					if (e > worst)
						worst = e;
				}
			}
		}
		ok(worst <= 1.0, "degree %d: basis_ders order k vs central differences of order k-1 (err/tol %.2g)",
		    p, worst);
	}
}

/* Bezier knots {0^(p+1), 1^(p+1)}: N_{i,p} = B_{i,p}(u) = C(p,i) u^i (1-u)^(p-i). */
static void
test_bernstein(void)
{
	double U[2 * DM_MAXDEG + 2], ders[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	int p, i, t, s;

	for (p = 1; p <= DM_MAXDEG; p++) {
		double worst = 0.0, worst1 = 0.0;

		for (i = 0; i <= p; i++) {
			U[i] = 0.0;
			U[p + 1 + i] = 1.0;
		}
		for (t = 0; t <= 100; t++) {
			double u = t == 100 ? rnd() : t / 99.0;

			s = find_span(p + 1, p, u, U);
			if (s != p) {
				worst = 1;
				continue;
			}
			basis_ders(s, u, p, 1, U, ders);
			for (i = 0; i <= p; i++) {
				double b = binom(p, i) * pow(u, i) * pow(1 - u, p - i);
				/* B'_{i,p} = p (B_{i-1,p-1} - B_{i,p-1}) */
				double b1 = p * ((i > 0 ? binom(p - 1, i - 1) * pow(u, i - 1) * pow(1 - u, p - i) : 0) -
				    (i < p ? binom(p - 1, i) * pow(u, i) * pow(1 - u, p - 1 - i) : 0));

				if (fabs(ders[i] - b) > worst)
					worst = fabs(ders[i] - b);
				if (fabs(ders[p + 1 + i] - b1) / p > worst1)
					worst1 = fabs(ders[p + 1 + i] - b1) / p;
			}
		}
		ok(worst <= 1e-14 && worst1 <= 1e-12,
		    "degree %d: Bezier knots give the Bernstein polynomials and their derivatives (err %.2g, %.2g)",
		    p, worst, worst1);
	}
}

/*
 * The NURBS Book Ex. 2.3 and 2.4: U = {0,0,0,1,2,3,4,4,5,5,5}, p = 2.
 * On [2,3): N_{2,2} = (3-u)^2/2, N_{3,2} = (u-1)(3-u)/2 + (4-u)(u-2)/2,
 * N_{4,2} = (u-2)^2/2.  At u = 5/2: 1/8, 6/8, 1/8; first derivatives
 * -(3-u) = -1/2, 5-2u = 0, u-2 = 1/2; second derivatives 1, -2, 1.
 */
static void
test_book_example(void)
{
	static const double U[] = { 0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5 };
	static const double want[3][3] = {
		{ 1.0 / 8, 6.0 / 8, 1.0 / 8 },
		{ -0.5, 0.0, 0.5 },
		{ 1.0, -2.0, 1.0 },
	};
	double N[3], ders[4 * 3];
	int s = find_span(8, 2, 2.5, U), j, k, good = 1;

	ok(s == 4, "Ex. 2.3: span of u = 5/2 is 4 (got %d)", s);
	basis_funs(4, 2.5, 2, U, N);
	for (j = 0; j < 3; j++)
		good &= fabs(N[j] - want[0][j]) <= 1e-15;
	ok(good, "Ex. 2.3: N_{2,2}, N_{3,2}, N_{4,2} at 5/2 = 1/8, 6/8, 1/8 (got %.17g %.17g %.17g)",
	    N[0], N[1], N[2]);
	basis_ders(4, 2.5, 2, 3, U, ders);
	for (k = 0; k <= 2; k++) {
		good = 1;
		for (j = 0; j < 3; j++)
			good &= fabs(ders[k * 3 + j] - want[k][j]) <= 1e-14;
		ok(good, "Ex. 2.4: derivative %d at 5/2 = %g %g %g (got %.17g %.17g %.17g)", k,
		    want[k][0], want[k][1], want[k][2], ders[k * 3], ders[k * 3 + 1], ders[k * 3 + 2]);
	}
	ok(ders[9] == 0.0 && ders[10] == 0.0 && ders[11] == 0.0,
	    "basis_ders: order 3 > p = 2 is zero");
}

static void
test_find_span(void)
{
	/* Ex. 2.3's vector, n = 8: spans 2..7, knot 4 doubled (U[6] = U[7]) */
	static const double U[] = { 0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5 };
	static const struct { double u; int s; } c[] = {
		{ 0.0, 2 }, { -1.0, 2 }, { 0.5, 2 }, { 1.0, 3 }, { 2.5, 4 },
		{ 3.0, 5 }, { 3.999, 5 }, { 4.0, 7 }, { 4.5, 7 }, { 5.0, 7 },
		{ 6.0, 7 }, { 5.0 - 5.0 * EPS / 2, 7 }, { 4.0 - 4.0 * EPS / 2, 5 },
	};
	/* unclamped, domain [U[2], U[5]] = [2, 5]; clamped with doubled end run */
	static const double V[] = { 0, 1, 2, 3, 4, 5, 6, 7 };
	static const double W[] = { 0, 0, 0, 0, 0.5, 1, 1, 1, 1 };
	size_t i;
	int s;

	for (i = 0; i < sizeof c / sizeof c[0]; i++) {
		s = find_span(8, 2, c[i].u, U);
		ok(s == c[i].s, "find_span(u = %.17g) on Ex. 2.3's knots is %d (got %d)", c[i].u, c[i].s, s);
	}
	ok(find_span(5, 2, 2.0, V) == 2 && find_span(5, 2, 5.0, V) == 4 &&
	    find_span(5, 2, 4.5, V) == 4 && find_span(5, 2, 1.0, V) == 2 &&
	    find_span(5, 2, 3.0, V) == 3,
	    "find_span on unclamped knots: domain ends [2, 5] map to spans 2 and 4");
	ok(find_span(5, 3, 0.0, W) == 3 && find_span(5, 3, 0.5, W) == 4 &&
	    find_span(5, 3, 1.0, W) == 4 && find_span(5, 3, 0.25, W) == 3,
	    "find_span on a cubic with one interior knot");
}

static void
test_knots_check(void)
{
	static const double good[] = { 0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5 };
	static const double decr[] = { 0, 0, 0, 0.5, 0.4, 1, 1, 1 };
	static const double empty[] = { 0, 1, 1, 2 };
	static const double interior[] = { 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1 };
	static const double endleft[] = { 0, 0, 0, 0, 1, 1, 1 };
	static const double endright[] = { 0, 0, 0, 1, 1, 1, 1 };
	static const double unclamped[] = { 0, 1, 2, 3, 4, 5, 6, 7 };
	static const double triple[] = { 0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1 };
	struct dm_err e;

	ok(knots_check(8, 2, good, &e, "f", 3) == 0, "knots_check accepts Ex. 2.3's vector");
	ok(knots_check(5, 2, unclamped, &e, "f", 3) == 0, "knots_check accepts unclamped knots");
	memset(&e, 0, sizeof e);
	ok(knots_check(5, 2, decr, &e, "some.dm", 7) == -1 && strstr(e.msg, "decrease") != NULL &&
	    e.line == 7 && e.file != NULL && strcmp(e.file, "some.dm") == 0,
	    "knots_check: decreasing knots, file and line kept (\"%s\")", e.msg);
	memset(&e, 0, sizeof e);
	ok(knots_check(2, 1, empty, &e, "f", 9) == -1 && strstr(e.msg, "empty") != NULL && e.line == 9,
	    "knots_check: empty domain (\"%s\")", e.msg);
	memset(&e, 0, sizeof e);
	ok(knots_check(6, 2, interior, &e, "f", 4) == -1 && strstr(e.msg, "interior") != NULL &&
	    strstr(e.msg, "multiplicity") != NULL,
	    "knots_check: interior knot of multiplicity p + 1 (\"%s\")", e.msg);
	ok(knots_check(7, 3, triple, &e, "f", 4) == 0,
	    "knots_check: the same knot of multiplicity p is fine for p = 3");
	memset(&e, 0, sizeof e);
	ok(knots_check(4, 2, endleft, &e, "f", 5) == -1 && strstr(e.msg, "multiplicity") != NULL,
	    "knots_check: first knot of multiplicity p + 2 (\"%s\")", e.msg);
	memset(&e, 0, sizeof e);
	ok(knots_check(4, 2, endright, &e, "f", 5) == -1 && strstr(e.msg, "multiplicity") != NULL,
	    "knots_check: last knot of multiplicity p + 2 (\"%s\")", e.msg);
	ok(knots_check(5, 2, decr, NULL, "f", 1) == -1, "knots_check with a NULL error still fails");
}

static void
test_clamped_uniform(void)
{
	double U[64];
	int n, p, i, good = 1;

	for (p = 1; p <= 10; p++)
		for (n = p + 1; n < 40; n += 3) {
			knots_clamped_uniform(n, p, U);
			for (i = 0; i <= p; i++)
				good &= U[i] == 0.0 && U[n + i] == 1.0;
			/* interior knots i / (n - p), exactly as the division gives */
			for (i = 1; i < n - p; i++)
				good &= U[p + i] == (double)i / (n - p);
			good &= knots_check(n, p, U, NULL, "f", 1) == 0;
		}
	ok(good, "knots_clamped_uniform: p + 1 zeros, i/(n-p), p + 1 ones, and valid");
}

int
main(void)
{
	test_book_example();
	test_find_span();
	test_knots_check();
	test_clamped_uniform();
	test_bernstein();
	test_central_differences();
	test_random_vectors();
	return tap_done("test_basis");
}
