/*
 * hspline.c - the homogeneous block spline of the knot operations: its
 * conversions from and to curves and surfaces, knot refinement (The NURBS
 * Book A5.4), the clamping of the ends by knot insertion (A5.1), and
 * the bound of the distance of two such splines by refinement to the
 * union of their knots.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "basis.h"
#include "dmlimits.h"
#include "hspline.h"
#include "mem.h"

int
hs_alloc(struct hspline *h, int n, int p, const struct hspline *t, struct dm_err *e)
{
	memset(h, 0, sizeof *h);
	h->k = t->k;
	h->rational = t->rational;
	h->file = t->file;
	h->line = t->line;
	if (p > DM_MAXDEG)
		return dm_errc(e, DM_ELIMIT, t->file, t->line,
		    "degree %d exceeds the limit of %d", p, DM_MAXDEG);
	if ((long long)n * t->k > DM_MAXCP)
		return dm_errc(e, DM_ELIMIT, t->file, t->line,
		    "%lld control points exceed the limit of %ld",
		    (long long)n * t->k, (long)DM_MAXCP);
	h->n = n;
	h->p = p;
	h->U = mem_alloc((size_t)(n + p + 1), sizeof *h->U);
	h->P = mem_alloc((size_t)n * (size_t)HS_DIM(t), sizeof *h->P);
	if (h->U == NULL || h->P == NULL) {
		hs_free(h);
		return dm_errc(e, DM_ENOMEM, t->file, t->line, "out of memory");
	}
	return 0;
}

void
hs_free(struct hspline *h)
{
	free(h->U);
	free(h->P);
	h->U = h->P = NULL;
}

static void
to_homogeneous(double *q, const double *c)
{
	q[0] = c[0] * c[3];
	q[1] = c[1] * c[3];
	q[2] = c[2] * c[3];
	q[3] = c[3];
}

/* Cartesian from homogeneous; 0, or -1 for a weight <= 0 or a number not finite. */
static int
to_cartesian(double *c, const double *q, int rational)
{
	int i;

	if (!(q[3] > 0))
		return -1;
	for (i = 0; i < 3; i++)
		c[i] = rational ? q[i] / q[3] : q[i];
	c[3] = rational ? q[3] : 1;
	for (i = 0; i < 4; i++)
		if (!isfinite(c[i]))
			return -1;
	return 0;
}

int
hs_from_curve(const struct dm_curve *c, struct hspline *h, struct dm_err *e)
{
	struct hspline t = { .k = 1, .rational = c->rational, .file = c->file, .line = c->line };
	int i;

	if (hs_alloc(h, c->n, c->p, &t, e) < 0)
		return -1;
	memcpy(h->U, c->U, (size_t)(c->n + c->p + 1) * sizeof *h->U);
	for (i = 0; i < c->n; i++)
		to_homogeneous(h->P + 4 * i, c->P + 4 * i);
	return 0;
}

int
hs_from_surface(const struct dm_surface *s, int dir, struct hspline *h, struct dm_err *e)
{
	struct hspline t = { .rational = s->rational, .file = s->file, .line = s->line };
	int n = dir ? s->nv : s->nu, p = dir ? s->q : s->p, i, j;

	t.k = dir ? s->nu : s->nv;
	if (hs_alloc(h, n, p, &t, e) < 0)
		return -1;
	memcpy(h->U, dir ? s->V : s->U, (size_t)(n + p + 1) * sizeof *h->U);
	for (i = 0; i < s->nu; i++)
		for (j = 0; j < s->nv; j++) {
			size_t at = dir ? (size_t)j * s->nu + i : (size_t)i * s->nv + j;

			to_homogeneous(h->P + 4 * at, s->P + 4 * ((size_t)i * s->nv + j));
		}
	return 0;
}

int
hs_to_curve(const struct hspline *h, const struct dm_curve *like,
    struct dm_curve *out, struct dm_err *e)
{
	struct dm_curve t;
	int i;

	if (curve_alloc(&t, h->n, h->p, e) < 0)
		return dm_errc(e, DM_ENOMEM, h->file, h->line, "out of memory");
	memcpy(t.U, h->U, (size_t)(h->n + h->p + 1) * sizeof *t.U);
	for (i = 0; i < h->n; i++)
		if (to_cartesian(t.P + 4 * i, h->P + 4 * i, h->rational) < 0) {
			curve_free(&t);
			return dm_errc(e, DM_ENUMERIC, h->file, h->line,
			    "control point %d comes out with a weight <= 0 or not finite", i);
		}
	t.rational = like->rational;
	t.file = like->file;
	t.line = like->line;
	if (like->name != NULL && (t.name = strdup(like->name)) == NULL) {
		curve_free(&t);
		return dm_errc(e, DM_ENOMEM, h->file, h->line, "out of memory");
	}
	*out = t;
	return 0;
}

int
hs_to_surface(const struct hspline *h, int dir, const struct dm_surface *like,
    struct dm_surface *out, struct dm_err *e)
{
	struct dm_surface t;
	int nu = dir ? like->nu : h->n, nv = dir ? h->n : like->nv;
	int p = dir ? like->p : h->p, q = dir ? h->p : like->q, i, j;

	if ((long long)nu * nv > DM_MAXCP)
		return dm_errc(e, DM_ELIMIT, h->file, h->line,
		    "a surface of %d x %d control points exceeds the limit of %ld",
		    nu, nv, (long)DM_MAXCP);
	if (surface_alloc(&t, nu, nv, p, q, e) < 0)
		return dm_errc(e, DM_ENOMEM, h->file, h->line, "out of memory");
	memcpy(t.U, dir ? like->U : h->U, (size_t)(nu + p + 1) * sizeof *t.U);
	memcpy(t.V, dir ? h->U : like->V, (size_t)(nv + q + 1) * sizeof *t.V);
	for (i = 0; i < nu; i++)
		for (j = 0; j < nv; j++) {
			size_t at = dir ? (size_t)j * nu + i : (size_t)i * nv + j;

			if (to_cartesian(t.P + 4 * ((size_t)i * nv + j), h->P + 4 * at,
			    h->rational) < 0) {
				surface_free(&t);
				return dm_errc(e, DM_ENUMERIC, h->file, h->line,
				    "control point (%d, %d) comes out with a weight <= 0 or not finite", i, j);
			}
		}
	t.rational = like->rational;
	t.file = like->file;
	t.line = like->line;
	if (like->name != NULL && (t.name = strdup(like->name)) == NULL) {
		surface_free(&t);
		return dm_errc(e, DM_ENOMEM, h->file, h->line, "out of memory");
	}
	*out = t;
	return 0;
}

/* dst = a src1 + (1 - a) src2, over d numbers (dst may be src1 or src2). */
static void
blend(double *dst, double a, const double *src1, const double *src2, int d)
{
	int q;

	for (q = 0; q < d; q++)
		dst[q] = a * src1[q] + (1 - a) * src2[q];
}

int
hs_refine(const struct hspline *h, const double *X, int nx, struct hspline *out,
    struct dm_err *e)
{
	int n = h->n - 1, p = h->p, m = n + p + 1, r = nx - 1, D = HS_DIM(h);
	int a, b, i, j, k, l;
	const double *U = h->U, *Pw = h->P;
	double *Qw, *Ub;
	size_t sz = (size_t)D * sizeof *Qw;

	if (hs_alloc(out, h->n + nx, p, h, e) < 0)
		return -1;
	Qw = out->P;
	Ub = out->U;
	if (nx == 0) {
		memcpy(Qw, Pw, (size_t)h->n * sz);
		memcpy(Ub, U, (size_t)(m + 1) * sizeof *Ub);
		return 0;
	}
	/* A5.4, with n the last index as the book writes it */
	a = find_span(h->n, p, X[0], U);
	b = find_span(h->n, p, X[r], U) + 1;
	memcpy(Qw, Pw, (size_t)(a - p + 1) * sz);
	memcpy(Qw + (size_t)D * (b - 1 + r + 1), Pw + (size_t)D * (b - 1), (size_t)(n - b + 2) * sz);
	for (j = 0; j <= a; j++)
		Ub[j] = U[j];
	for (j = b + p; j <= m; j++)
		Ub[j + r + 1] = U[j];
	i = b + p - 1;
	k = b + p + r;
	for (j = r; j >= 0; j--) {
		while (X[j] <= U[i] && i > a) {
			memcpy(Qw + (size_t)D * (k - p - 1), Pw + (size_t)D * (i - p - 1), sz);
			Ub[k] = U[i];
			k--;
			i--;
		}
		memcpy(Qw + (size_t)D * (k - p - 1), Qw + (size_t)D * (k - p), sz);
		for (l = 1; l <= p; l++) {
			int ind = k - p + l;
			double alfa = Ub[k + l] - X[j];
			double *q = Qw + (size_t)D * (ind - 1);

			if (alfa == 0)
				memcpy(q, q + D, sz);
			else {
				alfa /= Ub[k + l] - U[i - p + l];
				blend(q, alfa, q, q + D, D);
			}
		}
		Ub[k] = X[j];
		k--;
	}
	return 0;
}

/*
 * Clamp the start of h into out: the domain's first knot a = U[p] raised
 * to multiplicity p by A5.1 (inserted r = p - s times in span k, the last
 * index of a), then the knots and points before the start dropped and the
 * first knot set to a.  When a already has p + 1 copies ending at k, only
 * the drop is needed.
 */
static int
clamp_start(const struct hspline *h, struct hspline *out, struct dm_err *e)
{
	const double *U = h->U, *Pw = h->P;
	double a = U[h->p], *R, *Qw, *UQ;
	int p = h->p, D = HS_DIM(h), k = p, f = p, s, r, i, j, L = 0, drop;
	size_t sz = (size_t)D * sizeof *Pw;

	while (U[k + 1] == a)
		k++;
	while (f > 0 && U[f - 1] == a)
		f--;
	s = k - f + 1;
	r = s >= p + 1 ? 0 : p - s;
	drop = s >= p + 1 ? k - p : f - 1;
	if (hs_alloc(out, h->n + r - drop, p, h, e) < 0)
		return -1;
	if (r == 0) {
		memcpy(out->P, Pw + (size_t)D * drop, (size_t)out->n * sz);
		memcpy(out->U, U + drop, (size_t)(out->n + p + 1) * sizeof *U);
		out->U[0] = a;	/* the knot before p copies of a is no knot of the domain's */
		return 0;
	}
	/* A5.1 into a whole-length work copy, then the drop */
	Qw = mem_alloc((size_t)(h->n + r) * (size_t)D, sizeof *Qw);
	UQ = mem_alloc((size_t)(h->n + r + p + 1), sizeof *UQ);
	R = mem_alloc((size_t)(p + 1) * (size_t)D, sizeof *R);
	if (Qw == NULL || UQ == NULL || R == NULL) {
		free(Qw);
		free(UQ);
		free(R);
		hs_free(out);
		return dm_errc(e, DM_ENOMEM, h->file, h->line, "out of memory");
	}
	memcpy(UQ, U, (size_t)(k + 1) * sizeof *U);
	for (i = 1; i <= r; i++)
		UQ[k + i] = a;
	memcpy(UQ + k + 1 + r, U + k + 1, (size_t)(h->n + p - k) * sizeof *U);
	memcpy(Qw, Pw, (size_t)(k - p + 1) * sz);
	memcpy(Qw + (size_t)D * (k - s + r), Pw + (size_t)D * (k - s), (size_t)(h->n - k + s) * sz);
	memcpy(R, Pw + (size_t)D * (k - p), (size_t)(p - s + 1) * sz);
	for (j = 1; j <= r; j++) {
		L = k - p + j;
		for (i = 0; i <= p - j - s; i++) {
			double alpha = (a - U[L + i]) / (U[i + k + 1] - U[L + i]);

			blend(R + (size_t)D * i, alpha, R + (size_t)D * (i + 1), R + (size_t)D * i, D);
		}
		memcpy(Qw + (size_t)D * L, R, sz);
		memcpy(Qw + (size_t)D * (k + r - j - s), R + (size_t)D * (p - j - s), sz);
	}
	for (i = L + 1; i < k - s; i++)
		memcpy(Qw + (size_t)D * i, R + (size_t)D * (i - L), sz);
	memcpy(out->P, Qw + (size_t)D * drop, (size_t)out->n * sz);
	memcpy(out->U, UQ + drop, (size_t)(out->n + p + 1) * sizeof *U);
	out->U[0] = a;
	free(Qw);
	free(UQ);
	free(R);
	return 0;
}

/* h reversed, t -> -t: the same operation then clamps the other end.  O(n k). */
static void
reverse(struct hspline *h)
{
	int m = h->n + h->p + 1, D = HS_DIM(h), i, q;

	for (i = 0; i < m / 2; i++) {
		double t = h->U[i];

		h->U[i] = -h->U[m - 1 - i];
		h->U[m - 1 - i] = -t;
	}
	if (m % 2)
		h->U[m / 2] = -h->U[m / 2];
	for (i = 0; i < h->n / 2; i++)
		for (q = 0; q < D; q++) {
			double t = h->P[(size_t)D * i + q];

			h->P[(size_t)D * i + q] = h->P[(size_t)D * (h->n - 1 - i) + q];
			h->P[(size_t)D * (h->n - 1 - i) + q] = t;
		}
}

int
hs_clamp(const struct hspline *h, struct hspline *out, struct dm_err *e)
{
	struct hspline t;

	if (clamp_start(h, &t, e) < 0)
		return -1;
	reverse(&t);
	if (clamp_start(&t, out, e) < 0) {
		hs_free(&t);
		return -1;
	}
	hs_free(&t);
	reverse(out);
	return 0;
}

double
hs_block_dist(const double *a, const double *b, int k, int rational)
{
	double d = 0;
	int j, q;

	for (j = 0; j < k; j++) {
		double s = 0;

		for (q = 0; q < (rational ? 4 : 3); q++)
			s += (a[4 * j + q] - b[4 * j + q]) * (a[4 * j + q] - b[4 * j + q]);
		d = fmax(d, sqrt(s));
	}
	return d;
}

/*
 * The knots of A (na) that B (nb) lacks, as multisets of sorted values,
 * into X (room for na): one merge, O(na + nb).  Returns their count.
 */
static int
knots_missing(const double *A, int na, const double *B, int nb, double *X)
{
	int i = 0, j = 0, nx = 0;

	while (i < na) {
		if (j < nb && B[j] < A[i])
			j++;
		else if (j < nb && B[j] == A[i])
			i++, j++;
		else
			X[nx++] = A[i++];
	}
	return nx;
}

/* X gets r knots evenly inside every non-empty span of h's; returns their count. */
static int
split_spans(const double *U, int n, int p, int r, double *X)
{
	int s, j, nx = 0;

	for (s = p; s < n; s++)
		if (U[s] < U[s + 1])
			for (j = 1; j <= r; j++)
				X[nx++] = U[s] + (U[s + 1] - U[s]) * j / (r + 1);
	return nx;
}

/* h refined with r knots inside each span, in place. */
static int
refine_spans(struct hspline *h, int r, struct dm_err *e)
{
	struct hspline t;
	double *X;
	int rc;

	if (r == 0)
		return 0;
	if ((X = mem_alloc((size_t)h->n * (size_t)r + 1, sizeof *X)) == NULL)
		return dm_errc(e, DM_ENOMEM, h->file, h->line, "out of memory");
	rc = hs_refine(h, X, split_spans(h->U, h->n, h->p, r, X), &t, e);
	free(X);
	if (rc == 0) {
		hs_free(h);
		*h = t;
	}
	return rc;
}

/* The largest block distance of E's points from 0 (3D, or 4D when rational). */
static double
largest(const struct hspline *E)
{
	static const double zero[4] = { 0, 0, 0, 0 };
	double d = 0;
	size_t i;

	for (i = 0; i < (size_t)E->n * (size_t)E->k; i++)
		d = fmax(d, hs_block_dist(E->P + 4 * i, zero, 1, E->rational));
	return d;
}

/* Block i of H as a curve of its own on cross (a surface's row), refined by r knots a span. */
static int
block_refined(const struct hspline *H, int i, const struct hs_cross *cross, int r,
    struct hspline *c, struct dm_err *e)
{
	struct hspline t = *H;

	t.k = 1;
	if (hs_alloc(c, H->k, cross->p, &t, e) < 0)
		return -1;
	memcpy(c->U, cross->U, sizeof *c->U * (size_t)(H->k + cross->p + 1));
	memcpy(c->P, H->P + (size_t)HS_DIM(H) * (size_t)i, sizeof *c->P * (size_t)HS_DIM(H));
	if (refine_spans(c, r, e) < 0) {
		hs_free(c);
		return -1;
	}
	return 0;
}

/*
 * The rational bound on one window of the nets (the (p + 1) x (q + 1)
 * points in the support of a span, or patch): with c the mean of a's
 * points there, C - C' = ((D_xyz - D_w c) - D_w (C - c)) / w', and each
 * part is bounded by the window's points (convex hull): the homogeneous
 * difference E, a's Cartesian points, b's weights.
 */
static double
window_bound(struct hspline *A, struct hspline *B, struct hspline *E, int nw, int t, int q)
{
	double c[3] = { 0, 0, 0 }, rr = 0, ed = 0, dw = 0, wmin = INFINITY;
	int i, j, k, m = 0;

	for (i = 0; i < nw; i++)
		for (j = t - q; j <= t; j++, m++)
			for (k = 0; k < 3; k++)
				c[k] += A[i].P[4 * j + k] / A[i].P[4 * j + 3];
	for (k = 0; k < 3; k++)
		c[k] /= m;
	for (i = 0; i < nw; i++)
		for (j = t - q; j <= t; j++) {
			const double *a = A[i].P + 4 * j, *d = E[i].P + 4 * j;
			double s = 0, f = 0;

			for (k = 0; k < 3; k++) {
				s += (a[k] / a[3] - c[k]) * (a[k] / a[3] - c[k]);
				f += (d[k] - d[3] * c[k]) * (d[k] - d[3] * c[k]);
			}
			rr = fmax(rr, sqrt(s));
			ed = fmax(ed, sqrt(f));
			dw = fmax(dw, fabs(d[3]));
			wmin = fmin(wmin, B[i].P[4 * j + 3]);
		}
	return wmin > 0 ? (ed + dw * rr) / wmin : INFINITY;
}

/*
 * The bound from the refined a, b and their difference E (same knots):
 * the largest point of E, its blocks refined across (non-rational); the
 * largest window_bound over every window, a ring of p + 1 blocks refined
 * across at a time (rational).  O(n k (r + 1) p q) time, O(p k (r + 1)).
 */
static int
bound_of(const struct hspline *a, const struct hspline *b, const struct hspline *E,
    const struct hs_cross *cross, int r, double *d, struct dm_err *e)
{
	struct hspline A[DM_MAXDEG + 1], B[DM_MAXDEG + 1], F[DM_MAXDEG + 1], c;
	int i, t, p = a->p, q = cross ? cross->p : 0, w = p + 1, rc = -1;

	*d = 0;
	if (!a->rational && cross == NULL) {
		*d = largest(E);
		return 0;
	}
	if (!a->rational) {
		for (i = 0; i < E->n; i++) {
			if (block_refined(E, i, cross, r, &c, e) < 0)
				return -1;
			*d = fmax(*d, largest(&c));
			hs_free(&c);
		}
		return 0;
	}
	memset(A, 0, sizeof A);
	memset(B, 0, sizeof B);
	memset(F, 0, sizeof F);
	for (i = 0; i < E->n; i++) {
		if (cross == NULL) {
			/* a curve's blocks are single points: views, nothing to refine */
			A[i % w].P = a->P + 4 * (size_t)i;
			B[i % w].P = b->P + 4 * (size_t)i;
			F[i % w].P = E->P + 4 * (size_t)i;
			A[i % w].n = 1;
		} else {
			hs_free(&A[i % w]);
			hs_free(&B[i % w]);
			hs_free(&F[i % w]);
			if (block_refined(a, i, cross, r, &A[i % w], e) < 0 ||
			    block_refined(b, i, cross, r, &B[i % w], e) < 0 ||
			    block_refined(E, i, cross, r, &F[i % w], e) < 0)
				goto done;
		}
		if (i < p)
			continue;
		for (t = q; t < A[0].n; t++)
			*d = fmax(*d, window_bound(A, B, F, w, t, q));
	}
	rc = 0;
done:
	for (i = 0; i < w && cross != NULL; i++) {
		hs_free(&A[i]);
		hs_free(&B[i]);
		hs_free(&F[i]);
	}
	return rc;
}

int
hs_deviation(const struct hspline *a, const struct hspline *b, const struct hs_cross *cross,
    int r, double *bound, struct dm_err *e)
{
	struct hspline ra, rb, E;
	double *X;
	int na = a->n + a->p + 1, nb = b->n + b->p + 1, nx, rc = -1;
	size_t i;

	memset(&ra, 0, sizeof ra);
	memset(&rb, 0, sizeof rb);
	memset(&E, 0, sizeof E);
	if ((X = mem_alloc((size_t)(na > nb ? na : nb), sizeof *X)) == NULL)
		return dm_errc(e, DM_ENOMEM, a->file, a->line, "out of memory");
	nx = knots_missing(b->U, nb, a->U, na, X);
	if (hs_refine(a, X, nx, &ra, e) < 0)
		goto done;
	nx = knots_missing(a->U, na, b->U, nb, X);
	if (hs_refine(b, X, nx, &rb, e) < 0 || hs_refine(&ra, NULL, 0, &E, e) < 0)
		goto done;
	for (i = 0; i < (size_t)E.n * (size_t)HS_DIM(&E); i++)
		E.P[i] -= rb.P[i];
	if (refine_spans(&E, r, e) < 0)
		goto done;
	if (a->rational && (refine_spans(&ra, r, e) < 0 || refine_spans(&rb, r, e) < 0))
		goto done;
	rc = bound_of(&ra, &rb, &E, cross, r, bound, e);
done:
	free(X);
	hs_free(&ra);
	hs_free(&rb);
	hs_free(&E);
	return rc;
}
