/*
 * test_sample.c - the chord-height sampler and the extents of sample.h:
 *  - the distance from a segment and the extent of points, against hand
 *    values (ties keep the first value, a later NaN is passed over);
 *  - the first-piece parameters against their formula;
 *  - on random curves (clamped, unclamped, repeated knots, degrees 1 to 7,
 *    rational or not) and iso-curves of random surfaces, in model space
 *    and through a plane map: every point is the curve's at its
 *    parameter, the parameters increase from U_p to U_n, every span's end
 *    is emitted, and every chord lies within the tolerance of the curve
 *    densely evaluated between its ends;
 *  - the depth limits (exact point counts at tol 0 and at a huge tol),
 *    the callback's stop (the walk ends at once with its value), and the
 *    span shortcuts (a straight curve, a curve beyond the box).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "curve.h"
#include "sample.h"
#include "surface.h"

#include "refbasis.h"
#include "tap.h"

#define MAXPTS	200000
#define DENSE	64	/* curve points per chord for the chord-height check */

/* What a walk emitted, and when to stop it. */
struct rec {
	double *t, *x;		/* MAXPTS parameters, 3 * MAXPTS coordinates */
	long n;
	long limit;		/* refuse the point after this many, with code */
	int code;
	long calls;
};

static int
rec_emit(void *ctx, double t, const double *x)
{
	struct rec *r = ctx;

	r->calls++;
	if (r->n >= r->limit || r->n >= MAXPTS)
		return r->code;
	r->t[r->n] = t;
	memcpy(r->x + 3 * r->n, x, 3 * sizeof(double));
	r->n++;
	return 0;
}

static void
rec_reset(struct rec *r)
{
	r->n = 0;
	r->calls = 0;
	r->limit = MAXPTS;
	r->code = 7;
}

/* The plane map of the tests: an affine map that stretches and shears. */
static void
plane_map(void *ctx, const double p[3], double *x)
{
	(void)ctx;
	x[0] = 2 * p[0] + 0.5 * p[2];
	x[1] = 3 * p[1] - p[2];
	x[2] = 0;
}

/* The test's own distance of x from segment ab, in dim coordinates. */
static double
ref_dist(int dim, const double *x, const double *a, const double *b)
{
	double ab = 0, ax = 0, s, d = 0, e;
	int k;

	for (k = 0; k < dim; k++) {
		ab += (b[k] - a[k]) * (b[k] - a[k]);
		ax += (b[k] - a[k]) * (x[k] - a[k]);
	}
	s = ab > 0 ? ax / ab : 0;
	s = s < 0 ? 0 : s > 1 ? 1 : s;
	for (k = 0; k < dim; k++) {
		e = x[k] - a[k] - s * (b[k] - a[k]);
		d += e * e;
	}
	return sqrt(d);
}

static void
src_point(const struct sample_src *f, const struct sample_opts *o, double t, double *x)
{
	double p[3];

	if (f->c)
		curve_point(f->c, t, p);
	else if (f->vary_v)
		surface_point(f->s, f->fixed, t, p);
	else
		surface_point(f->s, t, f->fixed, p);
	if (o->map)
		o->map(NULL, p, x);
	else
		memcpy(x, p, sizeof p);
}

static void
src_knots(const struct sample_src *f, const double **U, int *n, int *p)
{
	if (f->c) {
		*U = f->c->U;
		*n = f->c->n;
		*p = f->c->p;
	} else {
		*U = f->vary_v ? f->s->V : f->s->U;
		*n = f->vary_v ? f->s->nv : f->s->nu;
		*p = f->vary_v ? f->s->q : f->s->p;
	}
}

/*
 * The chord heights of r's polyline against f at DENSE points between
 * each chord's ends, the worst over tol.
 */
static double
dense_height(const struct sample_src *f, const struct sample_opts *o, const struct rec *r)
{
	double x[3], t, d, worst = 0;
	long i, k;

	for (i = 1; i < r->n; i++)
		for (k = 1; k < DENSE; k++) {
			t = r->t[i - 1] + (r->t[i] - r->t[i - 1]) * k / DENSE;
			src_point(f, o, t, x);
			d = ref_dist(o->dim, x, r->x + 3 * (i - 1), r->x + 3 * i);
			if (d / o->tol > worst)
				worst = d / o->tol;
		}
	return worst;
}

/*
 * The sampler's own test, of a walk where each chord is a piece that
 * stood (not through, no hull): the curve at the piece's probes lies
 * within tol of the chord.  The worst over tol.
 */
static double
probe_height(const struct sample_src *f, const struct sample_opts *o, const struct rec *r)
{
	double x[3], t, d, worst = 0, t0, t1;
	long i;
	int k, np = o->probe == SAMPLE_MID ? 1 : 3;

	for (i = 1; i < r->n; i++)
		for (k = 0; k < np; k++) {
			t0 = r->t[i - 1];
			t1 = r->t[i];
			t = np == 1 ? 0.5 * (t0 + t1) : t0 + (t1 - t0) * (k + 1) / 4;
			src_point(f, o, t, x);
			d = ref_dist(o->dim, x, r->x + 3 * (i - 1), r->x + 3 * i);
			if (d / o->tol > worst)
				worst = d / o->tol;
		}
	return worst;
}

/*
 * The dense chord heights allowed over tol.  The probes are a test at
 * points, not a bound: between them a curve may stray farther (random
 * curves of degree up to 7 here: 1.08 tol with the quarters, 3.0 with the
 * middle, at the worst of 4000).
 */
#define SLACK_QUARTERS	1.25
#define SLACK_MID	4.0

/*
 * Walk f with o and check the polyline: each point is f's at its
 * parameter (the same doubles), the parameters rise from U_p to U_n and
 * hit every span's end, each stood piece passed its probe test, and
 * every chord is near f at DENSE points between its ends.  Returns the
 * worst dense chord height over tol.
 */
static double
check_walk(const struct sample_src *f, const struct sample_opts *o, struct rec *r,
    const char *what)
{
	const double *U;
	double x[3], worst, slack;
	long i, k, bad_pt = -1, bad_t = -1;
	int n, p, s, missed = -1;

	src_knots(f, &U, &n, &p);
	rec_reset(r);
	if (!ok(sample_walk(f, o, rec_emit, r) == 0 && r->n < MAXPTS, "%s: walk ends, %ld points",
	    what, r->n))
		return HUGE_VAL;
	for (i = 0; i < r->n; i++) {
		src_point(f, o, r->t[i], x);
		if (bad_pt < 0 && memcmp(x, r->x + 3 * i, o->dim * sizeof(double)) != 0)
			bad_pt = i;
		if (bad_t < 0 && i > 0 && !(r->t[i] > r->t[i - 1]))
			bad_t = i;
	}
	ok(bad_pt < 0, "%s: every point is the curve's at its parameter", what);
	ok(bad_t < 0 && r->t[0] == U[p] && r->t[r->n - 1] == U[n],
	    "%s: parameters rise from U_p to U_n", what);
	for (s = p, k = 0; s < n && missed < 0; s++) {
		if (!(U[s] < U[s + 1]))
			continue;
		while (k < r->n && r->t[k] < U[s + 1])
			k++;
		if (k == r->n || r->t[k] != U[s + 1])
			missed = s;
	}
	ok(missed < 0, "%s: every span's end is emitted (first missed: %d)", what, missed);
	if (!o->through && !o->hull) {
		worst = probe_height(f, o, r);
		ok(worst <= 1 + 1e-12, "%s: every piece's probes within tol of its chord (worst %.3f tol)",
		    what, worst);
	}
	slack = o->probe == SAMPLE_MID ? SLACK_MID : SLACK_QUARTERS;
	worst = dense_height(f, o, r);
	ok(worst <= slack, "%s: every chord within %g tol of the curve (worst %.3f tol)", what,
	    slack, worst);
	return worst;
}

static void
make_curve(struct dm_curve *c, int n, int p, int rational, enum kind kind)
{
	struct dm_err e;
	int i, k;

	if (curve_alloc(c, n, p, &e) != 0) {
		ok(0, "curve_alloc: %s", e.msg);
		exit(1);
	}
	make_knots(kind, n, p, c->U);
	for (i = 0; i < n; i++) {
		for (k = 0; k < 3; k++)
			c->P[4 * i + k] = rnd_in(-1, 1);
		c->P[4 * i + 3] = rational ? rnd_in(0.3, 3) : 1;
	}
	c->rational = rational;
}

static void
test_dist_extent(void)
{
	static const double a[3] = { 0, 0, 0 }, b[3] = { 4, 0, 0 };
	static const double x1[3] = { 1, 3, 0 }, x2[3] = { -3, 4, 0 }, x3[3] = { 7, 0, 4 };
	static const double P[] = {
		1, -0.0, 5, 1,   -2, 0.0, 5, 2,   3, 7, -1, 0.5,   1, -9, 5, 1
	};
	struct dm_extent x = { { 0 }, { 0 }, 0 };
	double nan3[3] = { NAN, 100, -100 };

	ok(seg_dist2(x1, a, b) == 3 && seg_dist3(x1, a, b) == 3, "seg_dist: above the inside");
	ok(seg_dist2(x2, a, b) == 5 && seg_dist3(x2, a, b) == 5, "seg_dist: beyond a, to a");
	ok(seg_dist2(x3, a, b) == 3 && seg_dist3(x3, a, b) == 5, "seg_dist: beyond b, plane and space");
	ok(seg_dist2(x2, a, a) == 5 && seg_dist3(x2, a, a) == 5, "seg_dist: a point segment");

	extent_add(&x, 3, P, 4, 4);
	ok(x.n == 4 && x.lo[0] == -2 && x.hi[0] == 3 && x.lo[1] == -9 && x.hi[1] == 7 &&
	    x.lo[2] == -1 && x.hi[2] == 5, "extent: 4 points of stride 4, 3 coordinates");
	memset(&x, 0, sizeof x);
	extent_add(&x, 2, P, 2, 4);
	ok(signbit(x.lo[1]) && signbit(x.hi[1]), "extent: a tie keeps the first -0");
	memset(&x, 0, sizeof x);
	extent_add(&x, 3, P, 1, 4);
	extent_add(&x, 3, nan3, 1, 3);
	ok(x.n == 2 && x.lo[0] == 1 && x.hi[0] == 1 && x.hi[1] == 100 && x.lo[2] == -100,
	    "extent: a later NaN is passed over, the rest of its point counts");
}

/*
 * seg_beyond2 against seg_dist2 > tol: random segments at every scale,
 * the tolerance the distance itself and a few ulps around it (where the
 * squares cannot decide), and the edges: under- and overflowing squares,
 * zero, negative, nan and inf tolerances, nan and inf coordinates.
 */
/* seg_dist3 as it was written, with fmin and fmax. */
static double
ref_dist3(const double x[3], const double a[3], const double b[3])
{
	double ab[3], ax[3], l2 = 0, s = 0, d = 0;
	int k;

	for (k = 0; k < 3; k++) {
		ab[k] = b[k] - a[k];
		ax[k] = x[k] - a[k];
		l2 += ab[k] * ab[k];
		s += ab[k] * ax[k];
	}
	s = l2 > 0 ? fmin(1, fmax(0, s / l2)) : 0;
	for (k = 0; k < 3; k++)
		d += (ax[k] - s * ab[k]) * (ax[k] - s * ab[k]);
	return sqrt(d);
}

static void
test_beyond(void)
{
	static const double odd[] = { 0, -1, NAN, INFINITY, 0x1p-401, 0x1p-400, 0x1p400,
	    0x1p401, 1e-310, 1e300, DBL_MAX };
	double x[2], a[2], b[2], d, tol;
	long n = 0, near = 0, bad = 0;
	int i, k, j;

	for (i = 0; i < 20000; i++) {
		double sc = ldexp(1, rnd_int(-560, 560));
		for (k = 0; k < 2; k++) {
			x[k] = rnd_in(-1, 1) * sc;
			a[k] = rnd_in(-1, 1) * sc;
			b[k] = i % 7 == 0 ? a[k] : rnd_in(-1, 1) * sc;
		}
		if (i % 97 == 0)
			x[i % 2] = i % 3 ? NAN : -INFINITY;
		d = seg_dist2(x, a, b);
		for (j = -3; j <= 3 + (int)(sizeof odd / sizeof odd[0]); j++) {
			if (j <= 3) {
				tol = d;
				for (k = 0; k < abs(j); k++)
					tol = nextafter(tol, j < 0 ? 0 : INFINITY);
				near++;
			} else if (j - 4 < (int)(sizeof odd / sizeof odd[0]))
				tol = odd[j - 4];
			else
				tol = d * rnd_in(0.5, 2);
			n++;
			bad += seg_beyond2(x, a, b, tol) != (seg_dist2(x, a, b) > tol);
		}
	}
	ok(bad == 0, "seg_beyond2 = seg_dist2 > tol at %ld cases, %ld of them within 3 ulps of the distance",
	    n, near);
	bad = 0;
	for (i = 0; i < 20000; i++) {
		double x3[3], a3[3], b3[3], u, v;
		for (k = 0; k < 3; k++) {
			a3[k] = rnd_int(-2, 2) * (i % 5 ? rnd() : 1);
			b3[k] = i % 6 == 0 ? a3[k] : rnd_int(-2, 2) * (i % 3 ? rnd() : 1);
			x3[k] = i % 4 == 0 ? (k ? a3[k] : -0.0) : rnd_int(-3, 3) * rnd();
		}
		if (i % 101 == 0)
			x3[i % 3] = NAN;
		u = seg_dist3(x3, a3, b3);
		v = ref_dist3(x3, a3, b3);
		bad += memcmp(&u, &v, sizeof u) != 0;
	}
	ok(bad == 0, "seg_dist3 = as written with fmin and fmax, bit for bit, ends and zeros included");
}

static void
test_params(void)
{
	static const double U[] = { 0, 0, 0, 0.25, 0.25, 0.5, 1.5, 1.5, 1.5 };
	double t[3 * 3 + 1];

	ok(sample_nspans(U, 6, 2) == 3, "nspans: a double knot, 3 non-empty spans");
	sample_params(U, 6, 2, 3, t);
	ok(t[0] == 0 && t[1] == 0.25 / 3 && t[2] == 0.25 * 2 / 3 && t[3] == 0.25 &&
	    t[6] == 0.5 && t[7] == 0.5 + 1.0 / 3 && t[9] == 1.5,
	    "params: 3 pieces per span, then U_n");
}

/* Random curves through every mode of the sampler. */
static void
test_random(struct rec *r)
{
	static const enum kind kinds[] = { CLAMPED, UNCLAMPED, REPEATED, MIXED };
	struct dm_curve c;
	char what[128];
	double worst = 0, w;
	int trial, p, n, mode;

	for (trial = 0; trial < (tap_full() ? 4000 : 48); trial++) {
		p = 1 + trial % 7;
		n = p + 1 + rnd_int(0, 6);
		make_curve(&c, n, p, trial % 3 == 0, kinds[trial % 4]);
		for (mode = 0; mode < 4; mode++) {
			struct sample_src f = { &c, NULL, 0, 0 };
			/* the writers' uses: dmsvg's (mode 0), dmdxf's -e (mode 1) */
			struct sample_opts o = { 2, plane_map, 0.01, 1, 3, 24, SAMPLE_MID, 1, 1, NULL };

			if (mode == 1 || mode == 3) {
				o.dim = 3;
				o.map = NULL;
				o.per = p;
				o.mindepth = 0;
				o.probe = SAMPLE_QUARTERS;
				o.through = 0;
				o.hull = 0;
				o.tol = 1e-3;
			}
			if (mode == 2) {
				o.through = 0;
				o.hull = 0;
				o.per = 3;
			}
			if (mode == 3)
				o.through = 1;
			snprintf(what, sizeof what, "%s curve, degree %d, %d points, %s, mode %d",
			    kind_name[kinds[trial % 4]], p, n, c.rational ? "rational" : "polynomial", mode);
			w = check_walk(&f, &o, r, what);
			if (w > worst)
				worst = w;
		}
		curve_free(&c);
	}
	diag("worst chord height of the random curves: %.3f tol", worst);
}

/* Iso-curves of a random rational bicubic with a double knot in u. */
static void
test_isocurves(struct rec *r)
{
	static const double U[] = { 0, 0, 0, 0, 0.3, 0.3, 0.8, 1, 1, 1, 1 };
	static const double V[] = { -1, -1, -1, 0, 0.5, 2, 2, 2 };
	struct dm_surface s;
	struct dm_err e;
	char what[96];
	int i, vary;

	if (surface_alloc(&s, 7, 5, 3, 2, &e) != 0) {
		ok(0, "surface_alloc: %s", e.msg);
		return;
	}
	memcpy(s.U, U, sizeof U);
	memcpy(s.V, V, sizeof V);
	for (i = 0; i < 7 * 5; i++) {
		s.P[4 * i] = rnd_in(-1, 1);
		s.P[4 * i + 1] = rnd_in(-1, 1);
		s.P[4 * i + 2] = rnd_in(-1, 1);
		s.P[4 * i + 3] = rnd_in(0.5, 2);
	}
	s.rational = 1;
	for (vary = 0; vary < 2; vary++) {
		static const double fixed[2][3] = { { -1, 0.25, 2 }, { 0, 0.3, 1 } };

		for (i = 0; i < 3; i++) {
			struct sample_src f = { NULL, &s, vary, fixed[vary][i] };
			struct sample_opts o = { 2, plane_map, 0.005, 1, 3, 20, SAMPLE_MID, 1, 1, NULL };

			snprintf(what, sizeof what, "iso-curve %s = %g", vary ? "u" : "v", f.fixed);
			check_walk(&f, &o, r, what);
			o.dim = 3;
			o.map = NULL;
			o.probe = SAMPLE_QUARTERS;
			o.per = 2;
			o.mindepth = 0;
			o.through = 0;
			snprintf(what, sizeof what, "iso-curve %s = %g, quarters in space", vary ? "u" : "v", f.fixed);
			check_walk(&f, &o, r, what);
		}
	}
	surface_free(&s);
}

/* The limits: depths, the callback's stop, the span shortcuts. */
static void
test_limits(struct rec *r)
{
	/* a quarter of a parabola per span: curved everywhere */
	static const double U[] = { 0, 0, 0, 0.1, 0.7, 1, 1, 1 };
	static const double P[] = {
		0, 0, 0, 1,   1, 2, 0, 1,   2, 1, 0, 1,   3, 3, 0, 1,   4, 0, 0, 1
	};
	/*
	 * A straight cubic Bezier, its points unevenly spaced along the
	 * chord: the hull test passes (a straight span whose control points
	 * reach past its chord's ends does not, being a test of the hull).
	 */
	static const double L[] = {
		0, 0, 0, 1,   0.1, 0.2, 0.3, 1,   1, 2, 3, 1,   3, 6, 9, 1
	};
	static const double UL[] = { 0, 0, 0, 0, 1, 1, 1, 1 };
	struct dm_curve c = { NULL, NULL, 0, 2, 5, (double *)U, (double *)P, 0 };
	struct dm_curve l = { NULL, NULL, 0, 3, 4, (double *)UL, (double *)L, 0 };
	struct sample_src f = { &c, NULL, 0, 0 }, fl = { &l, NULL, 0, 0 };
	struct sample_opts o = { 3, NULL, 0, 2, 0, 5, SAMPLE_QUARTERS, 0, 0, NULL };
	struct dm_extent box = { { 10, 10 }, { 11, 11 }, 0 };
	double step, h = 0.1 / 2 / 32;
	long i, k, spans = 3;
	int rc, good;

	/*
	 * An S whose middle lies on its chord: the middle alone takes it for
	 * straight, the quarters do not (and mindepth, dmsvg's remedy, cuts
	 * it first).
	 */
	{
		static const double SP[] = { 0, 0, 0, 1,   1, 1, 0, 1,   2, -1, 0, 1,   3, 0, 0, 1 };
		static const double SU[] = { 0, 0, 0, 0, 1, 1, 1, 1 };
		struct dm_curve sc = { NULL, NULL, 0, 3, 4, (double *)SU, (double *)SP, 0 };
		struct sample_src fs = { &sc, NULL, 0, 0 };
		struct sample_opts so = { 3, NULL, 0.01, 1, 0, 20, SAMPLE_MID, 0, 0, NULL };

		rec_reset(r);
		sample_walk(&fs, &so, rec_emit, r);
		ok(r->n == 2, "S curve: the middle alone stands at once (%ld points)", r->n);
		so.probe = SAMPLE_QUARTERS;
		check_walk(&fs, &so, r, "S curve, quarters");
		so.probe = SAMPLE_MID;
		so.mindepth = 3;
		check_walk(&fs, &so, r, "S curve, middle after 3 halvings");
	}

	/* tol 0: every piece of the curved spans halves maxdepth times */
	rec_reset(r);
	sample_walk(&f, &o, rec_emit, r);
	good = r->n == 1 + spans * 2 * 32;
	for (i = 1; good && i < r->n; i++) {
		step = r->t[i] - r->t[i - 1];
		good = step >= h * (1 - 1e-9);
	}
	ok(good, "depth: tol 0, maxdepth 5, 2 pieces a span: %ld points, none closer than span / 64",
	    r->n);
	o.through = 1;
	o.probe = SAMPLE_MID;
	rec_reset(r);
	sample_walk(&f, &o, rec_emit, r);
	ok(r->n == 1 + spans * 2 * 32 * 2, "depth: the same through the middle: %ld points", r->n);
	o.through = 0;
	o.probe = SAMPLE_QUARTERS;
	o.maxdepth = 0;
	rec_reset(r);
	sample_walk(&f, &o, rec_emit, r);
	ok(r->n == 1 + spans * 2, "depth: maxdepth 0 is the first pieces (%ld points)", r->n);
	o.tol = 1e300;
	o.maxdepth = 10;
	o.mindepth = 3;
	o.through = 1;
	rec_reset(r);
	sample_walk(&f, &o, rec_emit, r);
	ok(r->n == 1 + spans * 2 * 8 * 4,
	    "depth: huge tol, mindepth 3, through the quarters (%ld points)", r->n);
	o.probe = SAMPLE_MID;
	rec_reset(r);
	sample_walk(&f, &o, rec_emit, r);
	ok(r->n == 1 + spans * 2 * 8 * 2,
	    "depth: huge tol, mindepth 3, through the middle (%ld points)", r->n);

	/* the callback's stop: no point after it, its value returned */
	o.tol = 0.001;
	for (k = 0; k < 40; k += 13) {
		rec_reset(r);
		r->limit = k;
		r->code = 5 + (int)k;
		rc = sample_walk(&f, &o, rec_emit, r);
		ok(rc == 5 + k && r->n == k && r->calls == k + 1,
		    "stop: refused after %ld points, the walk returns %d at once (%ld calls)", k, rc, r->calls);
	}

	/* the span shortcuts: a straight curve, a curve beyond the box */
	o.tol = 1e-9;
	o.hull = 1;
	rec_reset(r);
	sample_walk(&fl, &o, rec_emit, r);
	ok(r->n == 2, "hull: a straight curve is its ends (%ld points)", r->n);
	o.hull = 0;
	rec_reset(r);
	sample_walk(&fl, &o, rec_emit, r);
	ok(r->n == 1 + 2 * 8 * 2, "hull: off, the straight curve to mindepth (%ld points)", r->n);
	o.dim = 2;
	o.map = plane_map;
	o.box = &box;
	o.hull = 1;
	rec_reset(r);
	sample_walk(&f, &o, rec_emit, r);
	ok(r->n == 1 + spans, "box: a curve beyond it is its span ends (%ld points)", r->n);
	o.hull = 0;
	o.mindepth = 2;
	rec_reset(r);
	sample_walk(&f, &o, rec_emit, r);
	ok(r->n == 1 + spans * 2 * 4 * 2,
	    "box: no hull, pieces beyond it stop at mindepth (%ld points)", r->n);
	o.box = NULL;
	rec_reset(r);
	sample_walk(&f, &o, rec_emit, r);
	ok(r->n > 1 + spans * 2 * 4 * 2, "box: without it the same curve is refined (%ld points)", r->n);
}

int
main(void)
{
	struct rec r;

	r.t = malloc(sizeof(double) * MAXPTS);
	r.x = malloc(3 * sizeof(double) * MAXPTS);
	if (r.t == NULL || r.x == NULL)
		return 1;
	test_dist_extent();
	test_beyond();
	test_params();
	test_random(&r);
	test_isocurves(&r);
	test_limits(&r);
	free(r.t);
	free(r.x);
	return tap_done("test_sample");
}
