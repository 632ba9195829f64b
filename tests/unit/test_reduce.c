/*
 * test_reduce.c - dmreduce's operation against independent measurements:
 * the deviation reduce_measure reports agrees with brute force (every
 * sample point's nearest among 10000 points of the output curve, with
 * the segments between them; for a surface, a 250 x 250 grid) to 5%; the
 * bound is never below the distance at the same parameter found by dense
 * sampling; within TOL that distance stays within TOL; knots inserted
 * into a simpler curve go again, giving it back; a count equal to the
 * object's is the identity; the counts of a share; the naive way
 * reproduces a polynomial.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "knot.h"
#include "objects.h"
#include "reduce.h"
#include "surface.h"
#include "tap.h"

/* A wavy cubic: n control points along x, knots uneven; weights when rational. */
static void
wavy_curve(struct dm_curve *c, int n, int rational)
{
	double *U = malloc(sizeof *U * (size_t)(n + 4)), *P = malloc(sizeof *P * 4 * (size_t)n);
	int i;

	for (i = 0; i <= 3; i++) {
		U[i] = 0;
		U[n + i] = 1;
	}
	for (i = 4; i < n; i++)
		U[i] = (i - 3 + 0.3 * sin(i * 1.7)) / (n - 3);
	for (i = 0; i < n; i++) {
		P[4 * i] = i;
		P[4 * i + 1] = 2 * sin(i * 0.7) + 0.3 * sin(i * 2.1);
		P[4 * i + 2] = cos(i * 0.3);
		P[4 * i + 3] = rational ? 1 + 0.5 * sin(i * 1.1) * sin(i * 1.1) : 1;
	}
	make_curve(c, n, 3, U, P, rational);
	free(U);
	free(P);
}

/* in reduced as o says; the result's object and its report. */
static int
run(const struct dm_object *in, struct reduce_opts *o, struct dm_doc *out,
    struct reduce_report *rep)
{
	struct dm_doc d = { "t.dm", (struct dm_object *)in, 1, NULL, 0 };
	struct dm_err e;
	int rc;

	o->report = NULL;
	rc = reduce_doc(&d, o, out, &e);
	if (rc < 0)
		diag("reduce_doc: %s", e.msg);
	(void)rep;
	return rc;
}

/* Distance from x to the segment a b. */
static double
seg_dist(const double *x, const double *a, const double *b)
{
	double ab[3], ax[3], t = 0, l2 = 0, d = 0;
	int k;

	for (k = 0; k < 3; k++) {
		ab[k] = b[k] - a[k];
		ax[k] = x[k] - a[k];
		l2 += ab[k] * ab[k];
		t += ab[k] * ax[k];
	}
	t = l2 > 0 ? fmin(fmax(t / l2, 0), 1) : 0;
	for (k = 0; k < 3; k++)
		d += (ax[k] - t * ab[k]) * (ax[k] - t * ab[k]);
	return sqrt(d);
}

#define DENSE 10000

/*
 * Brute force for curves: 50 points on every span of in (the samples
 * reduce_measure takes), each one's distance to the polyline of DENSE
 * points of out; the largest and the rms.  Also the largest distance at
 * the same parameter over 100 points a span.
 */
static void
brute_curve(const struct dm_curve *in, const struct dm_curve *out, double *max, double *rms,
    double *par)
{
	double *Y = malloc(sizeof *Y * 3 * (DENSE + 1)), x[3], y[3], sum = 0;
	long m = 0;
	int s, j, i;

	for (i = 0; i <= DENSE; i++)
		curve_point(out, (double)i / DENSE, Y + 3 * i);
	*max = *par = 0;
	for (s = in->p; s < in->n; s++) {
		if (!(in->U[s] < in->U[s + 1]))
			continue;
		for (j = 0; j <= 100; j++) {
			double t = in->U[s] + (in->U[s + 1] - in->U[s]) * j / 100, d = INFINITY, pd = 0;
			int k;

			curve_point(in, t, x);
			curve_point(out, t, y);
			for (k = 0; k < 3; k++)
				pd += (x[k] - y[k]) * (x[k] - y[k]);
			*par = fmax(*par, sqrt(pd));
			if (j % 2 || (j == 100 && s + 1 < in->n && in->U[s + 1] < in->U[in->n]))
				continue;
			for (i = 0; i < DENSE; i++)
				d = fmin(d, seg_dist(x, Y + 3 * i, Y + 3 * i + 3));
			*max = fmax(*max, d);
			sum += d * d;
			m++;
		}
	}
	*rms = sqrt(sum / (double)m);
	free(Y);
}

static void
test_curve_measure(int rational)
{
	struct dm_object in;
	struct dm_doc out;
	struct reduce_opts o = { 12, 0, 0, 3, 0, NULL, NULL };
	struct reduce_report rep;
	struct reduce_dev d;
	double max, rms, par, bound;

	memset(&in, 0, sizeof in);
	in.kind = DM_OBJ_CURVE;
	wavy_curve(&in.curve, 30, rational);
	if (run(&in, &o, &out, &rep) < 0) {
		ok(0, "reduce 30 -> 12");
		return;
	}
	ok(out.obj[0].curve.n == 12, "30 control points reduced to %d (12)", out.obj[0].curve.n);
	reduce_measure(&in, &out.obj[0], &d);
	brute_curve(&in.curve, &out.obj[0].curve, &max, &rms, &par);
	ok(fabs(d.max - max) <= 0.05 * max && fabs(d.rms - rms) <= 0.05 * rms,
	    "%s curve: measured max %.6g rms %.6g, brute force %.6g %.6g", rational ? "rational" : "polynomial",
	    d.max, d.rms, max, rms);
	ok(d.m == 27L * 50 + 1, "the samples: 50 on each of 27 spans and the end (%ld)", d.m);
	/* the bound, through -e at a generous tolerance that is then spent */
	dm_doc_free(&out);
	o.n = 0;
	o.tol = par * 4;
	if (run(&in, &o, &out, &rep) < 0) {
		ok(0, "reduce within %g", o.tol);
		curve_free(&in.curve);
		return;
	}
	brute_curve(&in.curve, &out.obj[0].curve, &max, &rms, &bound);
	ok(bound <= o.tol && out.obj[0].curve.n < 30,
	    "%s curve within %.4g: %d control points, the distance at the same parameter %.4g",
	    rational ? "rational" : "polynomial", o.tol, out.obj[0].curve.n, bound);
	dm_doc_free(&out);
	curve_free(&in.curve);
}

/* The bound reported by the -v callback, kept for the checks. */
static double got_bound;
static void
keep_bound(void *arg, const struct reduce_report *r)
{
	(void)arg;
	got_bound = r->bound;
}

static void
test_bound(int rational)
{
	struct dm_object in;
	struct dm_doc d = { "t.dm", &in, 1, NULL, 0 }, out;
	struct reduce_opts o = { 0, 50, 0, 3, 0, keep_bound, NULL };
	double max, rms, par;
	struct dm_err e;
	int naive;

	memset(&in, 0, sizeof in);
	in.kind = DM_OBJ_CURVE;
	wavy_curve(&in.curve, 40, rational);
	for (naive = 0; naive < 2; naive++) {
		o.naive = naive;
		if (reduce_doc(&d, &o, &out, &e) < 0) {
			ok(0, "reduce: %s", e.msg);
			continue;
		}
		brute_curve(&in.curve, &out.obj[0].curve, &max, &rms, &par);
		ok(got_bound >= par && got_bound <= 2 * par,
		    "%s curve%s: the bound %.6g is at least the distance at the same parameter, %.6g, and within twice it",
		    rational ? "rational" : "polynomial", naive ? ", naive" : "", got_bound, par);
		dm_doc_free(&out);
	}
	curve_free(&in.curve);
}

/* Knots inserted into a simpler curve go again: -e and -n give it back. */
static void
test_removable(int rational)
{
	static const double X[] = { 0.1, 0.15, 0.3, 0.35, 0.6, 0.62, 0.9 };
	struct dm_object in;
	struct dm_curve c;
	struct dm_doc out;
	struct reduce_opts o = { 0, 0, 1e-9, 3, 0, NULL, NULL };
	struct reduce_report rep;
	struct dm_err e;
	double worst;
	int way, i, k;

	wavy_curve(&c, 8, rational);
	memset(&in, 0, sizeof in);
	in.kind = DM_OBJ_CURVE;
	if (knot_refine(&c, X, 7, &in.curve, &e) < 0) {
		ok(0, "knot_refine: %s", e.msg);
		return;
	}
	for (way = 0; way < 2; way++) {
		o.tol = way ? 0 : 1e-9;
		o.n = way ? 8 : 0;
		if (run(&in, &o, &out, &rep) < 0) {
			ok(0, "reduce");
			continue;
		}
		worst = out.obj[0].curve.n == 8 ? 0 : INFINITY;
		for (i = 0; i < 8 && worst == 0; i++)
			for (k = 0; k < 4; k++)
				worst = fmax(worst, fabs(out.obj[0].curve.P[4 * i + k] - c.P[4 * i + k]));
		for (i = 0; i < 12 && isfinite(worst); i++)
			worst = fmax(worst, fabs(out.obj[0].curve.U[i] - c.U[i]));
		ok(worst < 1e-12, "%s curve with 7 knots inserted, %s: %d control points, off the original by %.3g",
		    rational ? "rational" : "polynomial", way ? "-n 8" : "-e 1e-9", out.obj[0].curve.n, worst);
		dm_doc_free(&out);
	}
	curve_free(&c);
	curve_free(&in.curve);
}

/* -n N with N the count copies the object; the counts of shares. */
static void
test_counts(void)
{
	struct dm_object in;
	struct dm_doc out;
	struct reduce_opts o = { 29, 0, 0, 3, 0, NULL, NULL };
	struct reduce_report rep;
	static const double share[] = { 67, 50, 100, 1 };
	static const int want[] = { 19, 15, 29, 4 };
	int i;

	memset(&in, 0, sizeof in);
	in.kind = DM_OBJ_CURVE;
	wavy_curve(&in.curve, 29, 1);
	if (run(&in, &o, &out, &rep) == 0) {
		ok(out.obj[0].curve.n == 29 &&
		    memcmp(out.obj[0].curve.P, in.curve.P, sizeof(double) * 4 * 29) == 0 &&
		    memcmp(out.obj[0].curve.U, in.curve.U, sizeof(double) * 33) == 0,
		    "-n 29 on 29 control points is the identity");
		dm_doc_free(&out);
	}
	for (i = 0; i < 4; i++) {
		o.n = 0;
		o.share = share[i];
		if (run(&in, &o, &out, &rep) < 0) {
			ok(0, "share %g", share[i]);
			continue;
		}
		ok(out.obj[0].curve.n == want[i], "%g%% of 29 control points: %d (%d)", share[i],
		    out.obj[0].curve.n, want[i]);
		dm_doc_free(&out);
	}
	curve_free(&in.curve);
}

/* The naive way on a cubic polynomial (inserted knots): interpolation reproduces it. */
static void
test_naive_polynomial(void)
{
	static const double X[] = { 0.2, 0.4, 0.5, 0.7, 0.8 };
	struct dm_object in;
	struct dm_curve c;
	struct dm_doc out;
	struct reduce_opts o = { 6, 0, 0, 3, 1, NULL, NULL };
	struct reduce_report rep;
	struct dm_err e;
	double a[3], b[3], worst = 0;
	int i, k;

	wavy_curve(&c, 4, 0);
	memset(&in, 0, sizeof in);
	in.kind = DM_OBJ_CURVE;
	if (knot_refine(&c, X, 5, &in.curve, &e) < 0 || run(&in, &o, &out, &rep) < 0) {
		ok(0, "naive reduction");
		return;
	}
	for (i = 0; i <= 1000; i++) {
		curve_point(&c, i / 1000.0, a);
		curve_point(&out.obj[0].curve, i / 1000.0, b);
		for (k = 0; k < 3; k++)
			worst = fmax(worst, fabs(a[k] - b[k]));
	}
	ok(out.obj[0].curve.n == 6 && worst < 1e-12,
	    "naive: a cubic through 6 of its node points is the cubic (off by %.3g)", worst);
	dm_doc_free(&out);
	curve_free(&c);
	curve_free(&in.curve);
}

#define GRID 250

/* A wavy surface of nu x nv control points, cubic both ways. */
static void
wavy_surface(struct dm_surface *s, int nu, int nv, int rational)
{
	double U[64], V[64], *P = malloc(sizeof *P * 4 * (size_t)nu * (size_t)nv);
	int i, j;

	for (i = 0; i <= 3; i++) {
		U[i] = V[i] = 0;
		U[nu + i] = V[nv + i] = 1;
	}
	for (i = 4; i < nu; i++)
		U[i] = (double)(i - 3) / (nu - 3);
	for (j = 4; j < nv; j++)
		V[j] = (j - 3 + 0.2 * sin(j)) / (nv - 3);
	for (i = 0; i < nu; i++)
		for (j = 0; j < nv; j++) {
			double *q = P + 4 * ((size_t)i * nv + j);

			q[0] = i;
			q[1] = j;
			q[2] = sin(i * 0.9) * cos(j * 0.7) + 0.2 * sin(i * j * 0.5);
			q[3] = rational ? 1 + 0.3 * sin(i + j) * sin(i + j) : 1;
		}
	make_surface(s, nu, nv, 3, 3, U, V, P, rational);
	free(P);
}

/* Brute force: 10 x 10 points a patch of in, each one's nearest of a GRID^2 grid of out. */
static double
brute_surface(const struct dm_surface *in, const struct dm_surface *out)
{
	double *G = malloc(sizeof *G * 3 * (GRID + 1) * (GRID + 1)), x[3], big = 0;
	int a, b, i, si, sj;

	for (a = 0; a <= GRID; a++)
		for (b = 0; b <= GRID; b++)
			surface_point(out, (double)a / GRID, (double)b / GRID, G + 3 * (a * (GRID + 1) + b));
	for (si = in->p; si < in->nu; si++)
		for (a = 0; a <= 10; a += 1)
			for (sj = in->q; sj < in->nv; sj++)
				for (b = 0; b <= 10; b++) {
					double u = in->U[si] + (in->U[si + 1] - in->U[si]) * a / 10;
					double v = in->V[sj] + (in->V[sj + 1] - in->V[sj]) * b / 10, d = INFINITY;

					surface_point(in, u, v, x);
					for (i = 0; i < (GRID + 1) * (GRID + 1); i++) {
						double dx = x[0] - G[3 * i], dy = x[1] - G[3 * i + 1];
						double dz = x[2] - G[3 * i + 2];

						d = fmin(d, dx * dx + dy * dy + dz * dz);
					}
					big = fmax(big, sqrt(d));
				}
	free(G);
	return big;
}

static void
test_surface(int rational)
{
	struct dm_object in;
	struct dm_doc out;
	struct reduce_opts o = { 0, 50, 0, 2, 0, NULL, NULL };
	struct reduce_report rep;
	struct reduce_dev d;
	double max;

	memset(&in, 0, sizeof in);
	in.kind = DM_OBJ_SURFACE;
	wavy_surface(&in.surface, 7, 12, rational);
	if (run(&in, &o, &out, &rep) < 0) {
		ok(0, "surface reduction");
		return;
	}
	ok(out.obj[0].surface.nu == 7 && out.obj[0].surface.nv == 6,
	    "-D v at 50%%: 7 x 12 control points become %d x %d (7 x 6)",
	    out.obj[0].surface.nu, out.obj[0].surface.nv);
	reduce_measure(&in, &out.obj[0], &d);
	max = brute_surface(&in.surface, &out.obj[0].surface);
	ok(fabs(d.max - max) <= 0.05 * d.max,
	    "%s surface: measured max %.6g, brute force %.6g", rational ? "rational" : "polynomial",
	    d.max, max);
	dm_doc_free(&out);
	surface_free(&in.surface);
}

int
main(void)
{
	int r;

	for (r = 0; r < 2; r++) {
		test_curve_measure(r);
		test_bound(r);
		test_removable(r);
		test_surface(r);
	}
	test_counts();
	test_naive_polynomial();
	return tap_done("test_reduce");
}
