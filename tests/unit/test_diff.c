/*
 * test_diff.c - the comparison of ops/diff.h and the figures of
 * ops/info.h against closed forms:
 *  - a planar curve (surface) and the same moved by d normal to its
 *    plane are at Hausdorff distance d exactly (every point's nearest
 *    point on the other is its own translate); concentric circles of
 *    radii 1 and 1 + delta at delta; a quadratic arch and its chord 1/2
 *    apart, at the middle of their one span (between knots);
 *  - a curve and the same with knots inserted, and a curve (surface)
 *    and the same reversed, are at distance 0 to rounding: the second
 *    only by the global search, as its parameters run the other way;
 *  - diff_docs' notes: a degree, a record's number changed by 1e-6 (the
 *    note's measure is that 1e-6), the counts of differences;
 *  - info: the energy 1/2 L^2 / (b - a) of a uniformly parametrised
 *    straight line of length L on [a, b], with alpha 1 and any beta; the
 *    residuals of point, tangent, deriv, drag, pin and force records on
 *    it; the circle's control box, weights and closedness.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "diff.h"
#include "info.h"
#include "knot.h"

#include "files.h"
#include "objects.h"
#include "tap.h"

/* A random planar (z = 0) clamped curve of n points, degree p; rational or not. */
static void
planar_curve(struct dm_curve *c, int n, int p, int rational)
{
	double U[64], P[4 * 40];
	int i;

	for (i = 0; i <= p; i++) {
		U[i] = 0;
		U[n + i] = 1;
	}
	for (i = p + 1; i < n; i++)
		U[i] = (double)(i - p) / (n - p) + rnd_in(-0.2, 0.2) / (n - p);
	/*
	 * x increasing along the polygon: no near-cusp, where the samples of
	 * curve_invert's search could miss a root of its bracket
	 */
	random_points(P, n, rational, 1);
	for (i = 0; i < n; i++) {
		P[4 * i] = i + rnd_in(-0.3, 0.3);
		P[4 * i + 2] = 0;
	}
	make_curve(c, n, p, U, P, rational);
}

/* c reversed: the same points, t -> 1 - t (knots mirrored, points in reverse). */
static void
reversed(struct dm_curve *r, const struct dm_curve *c)
{
	int i, m = c->n + c->p + 1;
	struct dm_err e;

	if (curve_copy(r, c, &e) < 0)
		exit(1);
	for (i = 0; i < m; i++)
		r->U[i] = 1 - c->U[m - 1 - i];
	for (i = 0; i < c->n; i++)
		memcpy(r->P + 4 * i, c->P + 4 * (c->n - 1 - i), 4 * sizeof(double));
}

static void
test_curves(void)
{
	struct dm_curve a, b, r, k;
	struct diff_far far;
	struct dm_err e;
	double X[2] = { 0.37, 0.61 }, worst = 0, rev = 0, ins = 0, d;
	int trial, i;

	for (trial = 0; trial < 40; trial++) {
		int p = 1 + trial % 5, n = p + 2 + trial % 7;

		planar_curve(&a, n, p, trial % 2);
		curve_copy(&b, &a, &e);
		d = rnd_in(0.01, 2);
		for (i = 0; i < n; i++)
			b.P[4 * i + 2] = d;
		diff_curves(&a, &b, DIFF_PER, 0, &far, &e);
		worst = fmax(worst, fabs(far.d - d) / d);
		reversed(&r, &a);
		diff_curves(&a, &r, DIFF_PER, 0, &far, &e);
		rev = fmax(rev, far.d);
		knot_refine(&a, X, 2, &k, &e);
		diff_curves(&a, &k, DIFF_PER, 1e-9, &far, &e);
		ins = fmax(ins, far.d);
		curve_free(&a);
		curve_free(&b);
		curve_free(&r);
		curve_free(&k);
	}
	ok(worst < 1e-14, "a planar curve moved by d normal to its plane is at d (worst %.3g of d)", worst);
	ok(rev < 1e-12, "a curve and itself reversed are at 0 (worst %.3g)", rev);
	ok(ins < 1e-12, "a curve and itself with knots inserted are at 0 (worst %.3g)", ins);
}

/* The rational unit circle (NURBS Book Ex. 7.2) scaled by s. */
static void
circle(struct dm_curve *c, double s)
{
	static const double U[12] = { 0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1 };
	static const double xy[9][2] = { {1,0}, {1,1}, {0,1}, {-1,1}, {-1,0}, {-1,-1}, {0,-1}, {1,-1}, {1,0} };
	double P[36];
	int i;

	for (i = 0; i < 9; i++) {
		P[4 * i] = s * xy[i][0];
		P[4 * i + 1] = s * xy[i][1];
		P[4 * i + 2] = 0;
		P[4 * i + 3] = i % 2 ? sqrt(0.5) : 1;
	}
	make_curve(c, 9, 2, U, P, 1);
}

static void
test_circles(void)
{
	struct dm_curve a, b;
	struct diff_far far;
	struct dm_err e;
	double delta = 1e-3;

	/* a quadratic arch and its chord: 1/2 apart at the middle of their one span */
	{
		static const double U[6] = { 0, 0, 0, 1, 1, 1 }, V[4] = { 0, 0, 1, 1 };
		static const double arch[9] = { 0, 0, 0, 1, 1, 0, 2, 0, 0 }, chord[6] = { 0, 0, 0, 2, 0, 0 };

		make_curve_xyz(&a, 3, 2, U, arch);
		make_curve_xyz(&b, 2, 1, V, chord);
		diff_curves(&a, &b, DIFF_PER, 0, &far, &e);
		ok(fabs(far.d - 0.5) < 1e-15 && far.a[0] == 0.5 && far.b[0] == 0.5,
		    "an arch and its chord: 1/2 at the middle of the span (%.17g at %g, %g)",
		    far.d, far.a[0], far.b[0]);
		curve_free(&a);
		curve_free(&b);
	}
	circle(&a, 1);
	circle(&b, 1 + delta);
	diff_curves(&a, &b, DIFF_PER, 0, &far, &e);
	ok(fabs(far.d - delta) < 1e-14, "circles of radii 1 and 1 + 1e-3 are at 1e-3 (%.17g)", far.d);
	ok(far.a[0] >= 0 && far.a[0] <= 1 && fabs(far.a[0] - far.b[0]) < 1e-9,
	    "at corresponding parameters (%.17g, %.17g)", far.a[0], far.b[0]);
	curve_free(&a);
	curve_free(&b);
}

/* A random surface of nu x nv points, degrees p, q, with z = 0: a plane patch. */
static void
planar_surface(struct dm_surface *s, int nu, int nv, int p, int q)
{
	double U[32], V[32], P[4 * 100];
	int i;

	for (i = 0; i <= p; i++) {
		U[i] = 0;
		U[nu + i] = 1;
	}
	for (i = p + 1; i < nu; i++)
		U[i] = (double)(i - p) / (nu - p);
	for (i = 0; i <= q; i++) {
		V[i] = 0;
		V[nv + i] = 1;
	}
	for (i = q + 1; i < nv; i++)
		V[i] = (double)(i - q) / (nv - q);
	for (i = 0; i < nu * nv; i++) {
		P[4 * i] = i / nv + rnd_in(-0.3, 0.3);
		P[4 * i + 1] = i % nv + rnd_in(-0.3, 0.3);
		P[4 * i + 2] = 0;
		P[4 * i + 3] = rnd_in(0.5, 2);
	}
	make_surface(s, nu, nv, p, q, U, V, P, 1);
}

static void
test_surfaces(void)
{
	struct dm_surface a, b, r;
	struct diff_far far;
	struct dm_err e;
	double d = 0.3, worst = 0, rev = 0;
	int trial, i, j, m;

	for (trial = 0; trial < 6; trial++) {
		int p = 1 + trial % 3, q = 1 + (trial + 1) % 3;

		planar_surface(&a, p + 2, q + 3, p, q);
		surface_alloc(&b, a.nu, a.nv, p, q, &e);
		surface_alloc(&r, a.nu, a.nv, p, q, &e);
		memcpy(b.U, a.U, sizeof(double) * (size_t)(a.nu + p + 1));
		memcpy(b.V, a.V, sizeof(double) * (size_t)(a.nv + q + 1));
		memcpy(b.P, a.P, sizeof(double) * 4 * (size_t)(a.nu * a.nv));
		b.rational = r.rational = 1;
		for (i = 0; i < a.nu * a.nv; i++)
			b.P[4 * i + 2] = d;
		diff_surfaces(&a, &b, 4, 0, &far, &e);
		worst = fmax(worst, fabs(far.d - d) / d);
		/* reversed in u: rows in reverse, U mirrored */
		m = a.nu + p + 1;
		for (i = 0; i < m; i++)
			r.U[i] = 1 - a.U[m - 1 - i];
		memcpy(r.V, a.V, sizeof(double) * (size_t)(a.nv + q + 1));
		for (i = 0; i < a.nu; i++)
			for (j = 0; j < a.nv; j++)
				memcpy(r.P + 4 * (i * a.nv + j), a.P + 4 * ((a.nu - 1 - i) * a.nv + j),
				    4 * sizeof(double));
		diff_surfaces(&a, &r, 4, 0, &far, &e);
		rev = fmax(rev, far.d);
		surface_free(&a);
		surface_free(&b);
		surface_free(&r);
	}
	ok(worst < 1e-14, "a plane patch moved by d normal to it is at d (worst %.3g of d)", worst);
	ok(rev < 1e-9, "a surface and itself reversed in u are at 0 (worst %.3g)", rev);
}

/* What diff_docs said: the notes' lines and their measures. */
struct heard {
	char text[8][256];
	double d[8];
	int beyond[8];
	int n;
};

static void
hear(void *ctx, const struct diff_note *n)
{
	struct heard *h = ctx;

	if (h->n < 8) {
		snprintf(h->text[h->n], sizeof h->text[0], "%s", n->text);
		h->d[h->n] = n->d;
		h->beyond[h->n] = n->beyond;
	}
	h->n++;
}

static void
test_docs(void)
{
	static const char A[] = "curve c\ndegree 2\ncp 0 0 0\ncp 1 1 0\ncp 2 0 0\nend\n"
	    "point 0.5 1 0 0\npin 0.25\n";
	static const char B[] = "curve c\ndegree 2\ncp 0 0 0\ncp 1 1 0\ncp 2 0 0\nend\n"
	    "point 0.5 1 1e-06 0\npin 0.25\n";
	static const char C[] = "curve c\ndegree 1\ncp 0 0 0\ncp 1 1 0\ncp 2 0 0\nend\n"
	    "point 0.5 1 0 0\ndrag 0 0 0 1 1 1\n";
	struct diff_opts o = { 1e-9, 1, 0, 0, DIFF_PER };
	struct dm_doc a, b, c;
	struct heard h;
	struct dm_err e;
	long nd;

	doc_of_text(A, &a, NULL);
	doc_of_text(B, &b, NULL);
	doc_of_text(C, &c, NULL);
	memset(&h, 0, sizeof h);
	nd = diff_docs(&a, &a, &o, hear, &h, &e);
	ok(nd == 0 && h.n == 0, "a document and itself: no note (%ld, %d)", nd, h.n);
	memset(&h, 0, sizeof h);
	nd = diff_docs(&a, &b, &o, hear, &h, &e);
	ok(nd == 1 && h.n == 1 && h.d[0] == 1e-06 &&
	    strcmp(h.text[0], "object 1 \"c\" record 1 (A:7, B:7): point 1e-06 at y") == 0,
	    "a record's y changed by 1e-6: one note of 1e-6 (%ld: %s)", nd, h.text[0]);
	memset(&h, 0, sizeof h);
	o.tol = 1e-6;
	o.rel = 0;
	nd = diff_docs(&a, &b, &o, hear, &h, &e);
	ok(nd == 0 && h.n == 0, "within an absolute tolerance of 1e-6: none (%ld)", nd);
	o.verbose = 1;
	memset(&h, 0, sizeof h);
	nd = diff_docs(&a, &b, &o, hear, &h, &e);
	ok(nd == 0 && h.n == 4 && !h.beyond[3], "-v: knots, distance and both records said (%d)", h.n);
	o.verbose = 0;
	memset(&h, 0, sizeof h);
	nd = diff_docs(&a, &c, &o, hear, &h, &e);
	/* the quadratic's peak is at height 1/2, the polyline's at 1 */
	ok(nd == 3 && strcmp(h.text[0], "object 1 \"c\" (A:1, B:1): degree 2, 1") == 0 &&
	    strcmp(h.text[1], "object 1 \"c\" (A:1, B:1): distance 0.5 at A(0.5) B(0.5)") == 0 &&
	    strcmp(h.text[2], "object 1 \"c\" record 2 (A:8, B:8): kind pin, drag") == 0,
	    "degree and record kind: said as such (%ld: %s | %s | %s)", nd, h.text[0],
	    h.text[1], h.text[2]);
	o.geometry = 1;
	memset(&h, 0, sizeof h);
	nd = diff_docs(&a, &c, &o, hear, &h, &e);
	ok(nd == 2 && strcmp(h.text[0], "object 1 \"c\" (A:1, B:1): distance 0.5 at A(0.5) B(0.5)") == 0,
	    "-g: the distance and the record kind only (%ld: %s)", nd, h.text[0]);
	dm_doc_free(&a);
	dm_doc_free(&b);
	dm_doc_free(&c);
}

static void
test_info(void)
{
	static const double U[8] = { 1, 1, 1, 1, 3, 3, 3, 3 };
	static const double xyz[12] = { 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0 };
	struct dm_object ob;
	struct dm_record r;
	struct info inf;
	struct dm_err e;

	memset(&ob, 0, sizeof ob);
	ob.kind = DM_OBJ_CURVE;
	make_curve_xyz(&ob.curve, 4, 3, U, xyz);
	info_object(&ob, 1, 0, &inf, &e);
	ok(fabs(inf.energy - 0.5 * 9 / 2) < 1e-14, "a line of length 3 on [1, 3]: energy 9/4 (%.17g)", inf.energy);
	info_object(&ob, 1, 5, &inf, &e);
	ok(fabs(inf.energy - 0.5 * 9 / 2) < 1e-14, "bending adds nothing to it (%.17g)", inf.energy);
	ok(inf.box.lo[0] == 0 && inf.box.hi[0] == 3 && inf.box.hi[1] == 0 && inf.size == 3 &&
	    !inf.closed[0] && inf.wmin == 1 && inf.wmax == 1, "its box, size, weights, open");
	/* C(t) = (1.5 (t - 1), 0, 0): C' = (1.5, 0, 0), C'' = 0 */
	r = make_record(DM_REC_POINT, 0, 2, 1.5, 0.25, 0);
	ok(info_residual(&r, &ob.curve) == 0.25, "point residual 0.25");
	r = make_record(DM_REC_TANGENT, 1, 1.5, 1.5, 1, 0);
	ok(fabs(info_residual(&r, &ob.curve) - 1) < 1e-15, "tangent residual 1 (%.17g)",
	    info_residual(&r, &ob.curve));
	r = make_record(DM_REC_DERIV, 2, 2.5, 0, 0, 2);
	ok(fabs(info_residual(&r, &ob.curve) - 2) < 1e-14, "deriv 2 residual 2");
	r = make_record(DM_REC_DRAG, 0, 0, 4, 0, 0);
	r.from[0] = 1;
	ok(fabs(info_residual(&r, &ob.curve) - 1) < 1e-15, "drag to 1 past the end: 1");
	r = make_record(DM_REC_PIN, 0, 2, 0, 0, 0);
	ok(info_residual(&r, &ob.curve) == 0, "pin: 0");
	r = make_record(DM_REC_FORCE, 0, 2, 0, 1, 0);
	ok(isnan(info_residual(&r, &ob.curve)), "force: none");
	curve_free(&ob.curve);
	circle(&ob.curve, 1);
	info_object(&ob, 1, 1, &inf, &e);
	ok(inf.closed[0] && inf.box.lo[0] == -1 && inf.box.lo[1] == -1 && inf.box.hi[0] == 1 &&
	    inf.box.hi[1] == 1 && inf.box.lo[2] == 0 && inf.box.hi[2] == 0 &&
	    inf.wmin == sqrt(0.5) && inf.wmax == 1, "the circle: closed, its polygon's box, its weights");
	curve_free(&ob.curve);
}

int
main(void)
{
	test_curves();
	test_circles();
	test_surfaces();
	test_docs();
	test_info();
	return tap_done("test_diff");
}
