/*
 * sample.c - the chord-height sampler of curves and iso-parameter curves
 * (adaptive halving of the knot spans' pieces, with a convex-hull test
 * per span), the distance from a chord, and the extent of points.  The
 * writers' polylines come from here: sample.h says how.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "basis.h"
#include "sample.h"

void
extent_add(struct dm_extent *x, int dim, const double *P, size_t n,
    size_t stride)
{
	size_t i;
	int k;

	for (i = 0; i < n; i++, P += stride) {
		for (k = 0; k < dim; k++) {
			if (x->n == 0 || P[k] < x->lo[k])
				x->lo[k] = P[k];
			if (x->n == 0 || P[k] > x->hi[k])
				x->hi[k] = P[k];
		}
		x->n++;
	}
}

/* The vector from the closest point of the segment ab (a when a = b) to x. */
static void
seg_offset2(const double x[2], const double a[2], const double b[2], double off[2])
{
	double d[2] = { b[0] - a[0], b[1] - a[1] };
	double e[2] = { x[0] - a[0], x[1] - a[1] };
	double dd = d[0] * d[0] + d[1] * d[1], s;

	if (dd == 0) {
		off[0] = e[0];
		off[1] = e[1];
		return;
	}
	s = (e[0] * d[0] + e[1] * d[1]) / dd;
	if (s < 0)
		s = 0;
	if (s > 1)
		s = 1;
	off[0] = e[0] - s * d[0];
	off[1] = e[1] - s * d[1];
}

double
seg_dist2(const double x[2], const double a[2], const double b[2])
{
	double off[2];

	seg_offset2(x, a, b, off);
	return hypot(off[0], off[1]);
}

/*
 * Where no square under- or overflows (|offsets| <= 2^500, tol in
 * [2^-400, 2^400]), d2 = X X + Y Y is h^2 (1 + r), |r| < 2^-51, h the
 * exact distance, and tol tol is tol^2 (1 + r'), |r'| <= 2^-53: when d2
 * clears tol tol by a factor 1 +- 2^-40, h clears tol by more than
 * 2^-42 of it, far beyond hypot's error (under an ulp, 2^-52 of h), and
 * hypot's result is on the same side of tol as h.  Near tol, or outside
 * that range (nan and inf too), hypot itself decides.
 */
int
seg_beyond2(const double x[2], const double a[2], const double b[2], double tol)
{
	double off[2], d2, t2;

	seg_offset2(x, a, b, off);
	if (tol >= 0x1p-400 && tol <= 0x1p400 && fabs(off[0]) <= 0x1p500 &&
	    fabs(off[1]) <= 0x1p500) {
		d2 = off[0] * off[0] + off[1] * off[1];
		t2 = tol * tol;
		if (d2 > t2 * (1 + 0x1p-40))
			return 1;
		if (d2 < t2 * (1 - 0x1p-40))
			return 0;
	}
	return hypot(off[0], off[1]) > tol;
}

double
seg_dist3(const double x[3], const double a[3], const double b[3])
{
	double ab[3], ax[3], l2 = 0, s = 0, d = 0;
	int k;

	for (k = 0; k < 3; k++) {
		ab[k] = b[k] - a[k];
		ax[k] = x[k] - a[k];
		l2 += ab[k] * ab[k];
		s += ab[k] * ax[k];
	}
	/*
	 * fmin(1, fmax(0, s / l2)) without the calls: the same value but
	 * for the sign of a zero, which the squares below do not see.
	 */
	if (l2 > 0) {
		s /= l2;
		s = s > 0 ? (s < 1 ? s : 1) : 0;
	} else
		s = 0;
	for (k = 0; k < 3; k++)
		d += (ax[k] - s * ab[k]) * (ax[k] - s * ab[k]);
	return sqrt(d);
}

int
sample_nspans(const double *U, int n, int p)
{
	int i, ns = 0;

	for (i = p; i < n; i++)
		if (U[i] < U[i + 1])
			ns++;
	return ns;
}

/* Parameter j of per in the non-empty span i. */
static double
param(const double *U, int i, long j, long per)
{
	return U[i] + (U[i + 1] - U[i]) * (double)j / (double)per;
}

void
sample_params(const double *U, int n, int p, long per, double *t)
{
	long j, k = 0;
	int i;

	for (i = p; i < n; i++)
		if (U[i] < U[i + 1])
			for (j = 0; j < per; j++)
				t[k++] = param(U, i, j, per);
	t[k] = U[n];
}

/* ---- the walk ---- */

struct walk {
	const struct sample_src *f;
	const struct sample_opts *o;
	sample_emit *emit;
	void *ctx;
	int mindepth, maxdepth;
	const double *U;	/* the knots of the parameter that varies */
	int n, p;
	int *hint;		/* span hints in u and v: the walk goes in order */
};

static void
map(const struct walk *w, const double p[3], double *x)
{
	if (w->o->map != NULL)
		w->o->map(w->ctx, p, x);
	else
		memcpy(x, p, 3 * sizeof(double));
}

/* f at t, in the caller's coordinates. */
static void
point(const struct walk *w, double t, double *x)
{
	const struct sample_src *f = w->f;
	double p[3];

	if (f->c != NULL)
		curve_point_at(f->c, t, w->hint, p);
	else if (f->vary_v)
		surface_point_at(f->s, f->fixed, t, w->hint, p);
	else
		surface_point_at(f->s, t, f->fixed, w->hint, p);
	map(w, p, x);
}

/* Whether x is farther than the tolerance from the chord ab. */
static int
beyond_tol(const struct walk *w, const double *x, const double *a, const double *b)
{
	if (w->o->dim == 2)
		return seg_beyond2(x, a, b, w->o->tol);
	return seg_dist3(x, a, b) > w->o->tol;
}

/*
 * Clear the flags of the box's sides (below lo[k] at 2 k, above hi[k] at
 * 2 k + 1) that x is not beyond.
 */
static void
beyond(const struct walk *w, const double *x, int *side)
{
	const struct dm_extent *b = w->o->box;
	int k;

	for (k = 0; k < w->o->dim; k++) {
		side[2 * k] &= x[k] < b->lo[k];
		side[2 * k + 1] &= x[k] > b->hi[k];
	}
}

static int
any_side(const struct walk *w, const int *side)
{
	int k;

	for (k = 0; k < 2 * w->o->dim; k++)
		if (side[k])
			return 1;
	return 0;
}

/*
 * Whether span i needs no point inside: its control points, mapped, all
 * within tol of the chord ab, or all beyond one side of the box (the
 * test of sample_opts.hull).
 */
static int
hull_simple(const struct walk *w, int i, const double *a, const double *b)
{
	const struct sample_src *f = w->f;
	const struct dm_surface *s = f->s;
	const double *P;
	double x[3];
	int r0, r1, c0, c1, r, c, nv, flat = 1, side[6] = { 1, 1, 1, 1, 1, 1 };

	if (f->c != NULL) {
		P = f->c->P;
		nv = 1;
		r0 = i - f->c->p;
		r1 = i;
		c0 = c1 = 0;
	} else {
		P = s->P;
		nv = s->nv;
		if (f->vary_v) {
			r1 = find_span(s->nu, s->p, f->fixed, s->U);
			r0 = r1 - s->p;
			c0 = i - s->q;
			c1 = i;
		} else {
			r0 = i - s->p;
			r1 = i;
			c1 = find_span(s->nv, s->q, f->fixed, s->V);
			c0 = c1 - s->q;
		}
	}
	for (r = r0; r <= r1; r++)
		for (c = c0; c <= c1; c++) {
			map(w, P + 4 * ((long)r * nv + c), x);
			if (flat && beyond_tol(w, x, a, b))
				flat = 0;
			if (w->o->box != NULL)
				beyond(w, x, side);
		}
	return flat || (w->o->box != NULL && any_side(w, side));
}

/*
 * The piece [t0, t1] at depth, its ends x0 (already emitted) and x1:
 * emits the points after x0 up to and including x1.
 */
static int
piece(const struct walk *w, double t0, const double *x0, double t1,
    const double *x1, int depth)
{
	const struct sample_opts *o = w->o;
	double tq[3], q[3][3], tm;
	int np = o->probe == SAMPLE_MID ? 1 : 3, mid = np / 2, k, rc;
	/* the farthest probe against tol, as fmax from 0 would have it */
	int worse = 0 > o->tol;
	int side[6] = { 1, 1, 1, 1, 1, 1 }, far;

	/* nothing would be done with probes here */
	if (depth >= w->maxdepth && depth >= w->mindepth && !o->through)
		return w->emit(w->ctx, t1, x1);
	for (k = 0; k < np; k++) {
		tq[k] = o->probe == SAMPLE_MID ? 0.5 * (t0 + t1) :
		    t0 + (t1 - t0) * (k + 1) / 4;
		point(w, tq[k], q[k]);
		worse |= beyond_tol(w, q[k], x0, x1);
	}
	far = 0;
	if (o->box != NULL) {
		beyond(w, x0, side);
		beyond(w, x1, side);
		for (k = 0; k < np; k++)
			beyond(w, q[k], side);
		far = any_side(w, side);
	}
	if (depth < w->mindepth || (depth < w->maxdepth && !far && worse)) {
		tm = o->probe == SAMPLE_MID ? tq[0] : t0 + (t1 - t0) / 2;
		if ((rc = piece(w, t0, x0, tm, q[mid], depth + 1)) != 0)
			return rc;
		return piece(w, tm, q[mid], t1, x1, depth + 1);
	}
	for (k = 0; o->through && k < np; k++)
		if ((rc = w->emit(w->ctx, tq[k], q[k])) != 0)
			return rc;
	return w->emit(w->ctx, t1, x1);
}

/* The first non-empty span after span i, or n. */
static int
next_span(const double *U, int n, int i)
{
	for (i++; i < n && !(U[i] < U[i + 1]); i++)
		;
	return i;
}

int
sample_walk(const struct sample_src *f, const struct sample_opts *o,
    sample_emit *emit, void *ctx)
{
	int hint[2] = { -1, -1 };
	struct walk w = { f, o, emit, ctx, o->mindepth, o->maxdepth, NULL, 0, 0, hint };
	double a[3], b[3], e[3], ta, tb, te;
	long j;
	int i, next, rc;

	if (f->c != NULL) {
		w.U = f->c->U;
		w.n = f->c->n;
		w.p = f->c->p;
	} else {
		w.U = f->vary_v ? f->s->V : f->s->U;
		w.n = f->vary_v ? f->s->nv : f->s->nu;
		w.p = f->vary_v ? f->s->q : f->s->p;
	}
	if (w.mindepth > SAMPLE_DEPTHLIMIT)
		w.mindepth = SAMPLE_DEPTHLIMIT;
	if (w.maxdepth > SAMPLE_DEPTHLIMIT)
		w.maxdepth = SAMPLE_DEPTHLIMIT;
	/* sample_params' parameters, the first point's and the spans' ends too */
	i = next_span(w.U, w.n, w.p - 1);
	ta = i < w.n ? param(w.U, i, 0, o->per) : w.U[w.n];
	point(&w, ta, a);
	if ((rc = emit(ctx, ta, a)) != 0)
		return rc;
	for (; i < w.n; i = next) {
		next = next_span(w.U, w.n, i);
		te = next < w.n ? param(w.U, next, 0, o->per) : w.U[w.n];
		point(&w, te, e);
		if (o->hull && hull_simple(&w, i, a, e)) {
			if ((rc = emit(ctx, te, e)) != 0)
				return rc;
			ta = te;
			memcpy(a, e, sizeof a);
			continue;
		}
		for (j = 0; j < o->per; j++) {
			if (j + 1 < o->per) {
				tb = param(w.U, i, j + 1, o->per);
				point(&w, tb, b);
			} else {
				tb = te;
				memcpy(b, e, sizeof b);
			}
			if ((rc = piece(&w, ta, a, tb, b, 0)) != 0)
				return rc;
			ta = tb;
			memcpy(a, b, sizeof a);
		}
	}
	return 0;
}

double
extent_size(const double *P, size_t n)
{
	struct dm_extent x = { { 0 }, { 0 }, 0 };
	double size = 0;
	int k;

	extent_add(&x, 3, P, n, 4);
	for (k = 0; k < 3; k++)
		size = fmax(size, x.hi[k] / 2 - x.lo[k] / 2);
	return fmin(2 * size, DBL_MAX);
}

int
extent_bounded(const double *P, size_t n)
{
	struct dm_extent x = { { 0 }, { 0 }, 0 };
	double maxp = 0, maxw;
	int k;

	extent_add(&x, 4, P, n, 4);
	for (k = 0; k < 3; k++)
		maxp = fmax(maxp, fmax(fabs(x.lo[k]), fabs(x.hi[k])));
	maxw = fmax(0, x.hi[3]);
	return maxw * maxp <= DBL_MAX / 16 && maxw <= DBL_MAX / 16;
}
