/*
 * diff.c - dmdiff's comparison of two documents: structure, the sampled
 * Hausdorff distance of corresponding curves and surfaces (point
 * inversion, NURBS Book sec. 6.1), and the numbers of knots, records and
 * stiffness blocks, each note a line of text for the tool to print.
 */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "basis.h"
#include "diff.h"
#include "invert.h"
#include "mem.h"
#include "num.h"
#include "sample.h"

/* ---- the distance ---- */

/*
 * A sample whose nearest point found near its parameter is farther than
 * the limit: the global search may find a nearer one.  ub is the distance
 * found, an upper bound of the nearest; px the sample's parameters on the
 * object it lies on (B when onb), py the point's on the other; k its
 * order, for ties.
 */
struct cand {
	double ub, px[2], py[2];
	int onb;
	size_t k;
};

/* The two objects, curves or surfaces, and the samples beyond the limit. */
struct pair {
	const struct dm_curve *c[2];	/* A and B, or NULL */
	const struct dm_surface *s[2];
	int per;
	double lim;
	struct cand *cand;
	size_t ncand, cap;
	int nomem;
};

/*
 * The distance of a sample's maximum is right to this fraction of
 * itself: a sample whose bound is within it of the largest distance
 * found is not inverted again (a surface moved by d has all its bounds
 * within rounding of d).
 */
#define SLACK	1e-12

/* t of [ya, yb] carried to [xa, xb] by the affine map of the one onto the other. */
static double
remap(double t, double ya, double yb, double xa, double xb)
{
	double s;

	if (ya == xa && yb == xb)
		return t;
	s = xa + (t - ya) / (yb - ya) * (xb - xa);
	return fmin(fmax(s, xa), xb);
}

static int
dcmp(const void *p, const void *q)
{
	double x = *(const double *)p, y = *(const double *)q;

	return (x > y) - (x < y);
}

/* Larger bound first; of equal bounds the earlier sample. */
static int
candcmp(const void *p, const void *q)
{
	const struct cand *x = p, *y = q;

	if (x->ub != y->ub)
		return x->ub < y->ub ? 1 : -1;
	return (x->k > y->k) - (x->k < y->k);
}

/*
 * The breakpoints of x's samples: the distinct knots of x's domain U[p ..
 * n] and those of y's, V[q .. m], carried into it; into B, which has room
 * for (n - p + 1) + (m - q + 1), ascending.  Returns their number, >= 2.
 */
static int
breaks(const double *U, int n, int p, const double *V, int m, int q, double *B)
{
	int i, k = 0, nb = 0;

	for (i = p; i <= n; i++)
		B[k++] = U[i];
	for (i = q; i <= m; i++)
		B[k++] = remap(V[i], V[q], V[m], U[p], U[n]);
	qsort(B, (size_t)k, sizeof *B, dcmp);
	for (i = 0; i < k; i++)
		if (nb == 0 || B[i] > B[nb - 1])
			B[nb++] = B[i];
	return nb;
}

/* Sample i of per on each of the nb - 1 pieces between the breakpoints B. */
static double
sample_at(const double *B, int nb, int per, long i)
{
	long k = i / per, j = i % per;

	if (k >= nb - 1)
		return B[nb - 1];
	return (B[k] * (double)(per - j) + B[k + 1] * (double)j) / (double)per;
}

/* far takes d if it is the largest yet: the first of equal ones, and a NaN for good. */
static void
keep(struct diff_far *far, double d, int onb, const double *px, const double *py)
{
	if (isnan(far->d) || d <= far->d)
		return;
	far->d = d;
	far->onb = onb;
	memcpy(onb ? far->b : far->a, px, 2 * sizeof *px);
	memcpy(onb ? far->a : far->b, py, 2 * sizeof *py);
}

/* The sample's distance d: kept when within the limit, else a candidate. */
static void
found(struct pair *pr, struct diff_far *far, double d, int onb, const double *px,
    const double *py)
{
	struct cand *c;

	if (d <= pr->lim) {
		keep(far, d, onb, px, py);
		return;
	}
	if (mem_reserve((void **)&pr->cand, &pr->cap, pr->ncand, sizeof *c) < 0) {
		pr->nomem = 1;
		return;
	}
	c = &pr->cand[pr->ncand];
	c->ub = d;
	memcpy(c->px, px, sizeof c->px);
	memcpy(c->py, py, sizeof c->py);
	c->onb = onb;
	c->k = pr->ncand++;
}

/*
 * One way, curve x onto curve y (onb: x is B): every sample of x inverted
 * on y near its mapped parameter (spans s - p - 1 .. s + p + 1 of y: the
 * nearest point unless y comes back near itself).
 */
static void
curve_way(struct pair *pr, int onb, const double *B, int nb, struct diff_far *far)
{
	const struct dm_curve *x = pr->c[onb], *y = pr->c[!onb];
	double xa = curve_tmin(x), xb = curve_tmax(x), ya = curve_tmin(y), yb = curve_tmax(y);
	double P[3], px[2] = { 0, 0 }, py[2] = { 0, 0 }, d;
	long i, ns = (long)(nb - 1) * pr->per + 1;
	int s;

	for (i = 0; i < ns && !pr->nomem; i++) {
		px[0] = sample_at(B, nb, pr->per, i);
		curve_point(x, px[0], P);
		s = find_span(y->n, y->p, remap(px[0], xa, xb, ya, yb), y->U);
		py[0] = curve_invert_spans(y, P, s - y->p - 1, s + y->p + 1, &d);
		found(pr, far, d, onb, px, py);
	}
}

/* The domains of a surface: u0 u1 v0 v1. */
static void
domain4(const struct dm_surface *s, double *D)
{
	D[0] = surface_umin(s);
	D[1] = surface_umax(s);
	D[2] = surface_vmin(s);
	D[3] = surface_vmax(s);
}

/* One way for surfaces: Newton's method from the mapped parameters, on the grid Bu x Bv. */
static void
surface_way(struct pair *pr, int onb, const double *Bu, int nbu, const double *Bv,
    int nbv, struct diff_far *far)
{
	const struct dm_surface *x = pr->s[onb], *y = pr->s[!onb];
	double X[4], Y[4], P[3], px[2], py[2], d;
	long i, j, nu = (long)(nbu - 1) * pr->per + 1, nv = (long)(nbv - 1) * pr->per + 1;

	domain4(x, X);
	domain4(y, Y);
	for (i = 0; i < nu && !pr->nomem; i++)
		for (j = 0; j < nv && !pr->nomem; j++) {
			px[0] = sample_at(Bu, nbu, pr->per, i);
			px[1] = sample_at(Bv, nbv, pr->per, j);
			surface_point(x, px[0], px[1], P);
			surface_invert_near(y, P, remap(px[0], X[0], X[1], Y[0], Y[1]),
			    remap(px[1], X[2], X[3], Y[2], Y[3]), &py[0], &py[1], &d);
			found(pr, far, d, onb, px, py);
		}
}

/*
 * The candidates, largest bound first, inverted again over the whole of
 * the other object, until no bound left can beat the largest distance
 * found (branch and bound: the nearest point is never farther than the
 * bound).
 */
static void
refine(struct pair *pr, struct diff_far *far)
{
	double P[3], py[2], d;
	size_t k;

	if (pr->ncand > 1)	/* qsort of no array (NULL) is undefined */
		qsort(pr->cand, pr->ncand, sizeof *pr->cand, candcmp);
	for (k = 0; k < pr->ncand; k++) {
		struct cand *c = &pr->cand[k];
		int onb = c->onb;

		if (!isnan(far->d) && c->ub <= far->d * (1 + SLACK))
			break;
		d = c->ub;
		memcpy(py, c->py, sizeof py);
		if (pr->c[0] != NULL) {
			curve_point(pr->c[onb], c->px[0], P);
			py[0] = curve_invert(pr->c[!onb], P, &d);
		} else {
			surface_point(pr->s[onb], c->px[0], c->px[1], P);
			if (surface_invert(pr->s[!onb], P, &py[0], &py[1], &d) < 0)
				d = NAN;
		}
		if (!(d <= c->ub)) {	/* the bound stands */
			d = c->ub;
			memcpy(py, c->py, sizeof py);
		}
		keep(far, d, onb, c->px, py);
	}
}

/* Start far at the domains' first corners, distance 0. */
static void
far_start(struct diff_far *far, const double *a, const double *b)
{
	far->d = 0;
	far->onb = 0;
	memcpy(far->a, a, sizeof far->a);
	memcpy(far->b, b, sizeof far->b);
}

/* The refinement of the candidates, once every sample was taken; 0, or -1 out of memory. */
static int
finish(struct pair *pr, struct diff_far *far, const char *file, long line, struct dm_err *e)
{
	if (!pr->nomem)
		refine(pr, far);
	free(pr->cand);
	if (pr->nomem)
		return dm_errc(e, DM_ENOMEM, file, line, "out of memory");
	return 0;
}

int
diff_curves(const struct dm_curve *a, const struct dm_curve *b, int per,
    double lim, struct diff_far *far, struct dm_err *e)
{
	struct pair pr = { { a, b }, { NULL, NULL }, per, lim, NULL, 0, 0, 0 };
	double *B, sa[2] = { curve_tmin(a), 0 }, sb[2] = { curve_tmin(b), 0 };
	int nb, k;

	far_start(far, sa, sb);
	B = mem_work((size_t)(a->n - a->p + 1) + (size_t)(b->n - b->p + 1), 1,
	    "distance", e);
	if (B == NULL)
		return -1;
	for (k = 0; k < 2; k++) {
		nb = breaks(pr.c[k]->U, pr.c[k]->n, pr.c[k]->p, pr.c[!k]->U,
		    pr.c[!k]->n, pr.c[!k]->p, B);
		curve_way(&pr, k, B, nb, far);
	}
	free(B);
	return finish(&pr, far, a->file, a->line, e);
}

int
diff_surfaces(const struct dm_surface *a, const struct dm_surface *b, int per,
    double lim, struct diff_far *far, struct dm_err *e)
{
	struct pair pr = { { NULL, NULL }, { a, b }, per, lim, NULL, 0, 0, 0 };
	const struct dm_surface *x, *y;
	double *Bu, *Bv, sa[2], sb[2];
	size_t lu, lv;
	int k;

	sa[0] = surface_umin(a);
	sa[1] = surface_vmin(a);
	sb[0] = surface_umin(b);
	sb[1] = surface_vmin(b);
	far_start(far, sa, sb);
	lu = (size_t)(a->nu - a->p + 1) + (size_t)(b->nu - b->p + 1);
	lv = (size_t)(a->nv - a->q + 1) + (size_t)(b->nv - b->q + 1);
	if ((Bu = mem_work(lu + lv, 1, "distance", e)) == NULL)
		return -1;
	Bv = Bu + lu;
	for (k = 0; k < 2; k++) {
		x = pr.s[k];
		y = pr.s[!k];
		surface_way(&pr, k, Bu, breaks(x->U, x->nu, x->p, y->U, y->nu, y->p, Bu),
		    Bv, breaks(x->V, x->nv, x->q, y->V, y->nv, y->q, Bv), far);
	}
	free(Bu);
	return finish(&pr, far, a->file, a->line, e);
}

double
diff_size(const struct dm_doc *doc)
{
	struct dm_extent x = { { 0 }, { 0 }, 0 };
	double size = 0;
	size_t n;
	int i, k;

	for (i = 0; i < doc->nobj; i++) {
		const double *P = dm_obj_points(&doc->obj[i], &n);

		extent_add(&x, 3, P, n, 4);
	}
	if (x.n == 0)
		return 0;
	for (k = 0; k < 3; k++)
		size = fmax(size, x.hi[k] / 2 - x.lo[k] / 2);
	return fmin(2 * size, DBL_MAX);
}

/* ---- the notes ---- */

#define TEXTLEN	1024

struct run {
	const struct diff_opts *o;
	diff_emit *emit;
	void *ctx;
	long ndiff;
	double size;		/* b's model size: the scale of coordinates */
	char loc[TEXTLEN / 2];	/* what the notes are about, "" for the documents */
};

#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
static void
say(struct run *r, int beyond, double d, const char *fmt, ...)
{
	char text[TEXTLEN];
	struct diff_note n;
	va_list ap;
	int len;

	if (beyond)
		r->ndiff++;
	else if (!r->o->verbose)
		return;
	len = snprintf(text, sizeof text, "%s%s", r->loc, r->loc[0] ? ": " : "");
	va_start(ap, fmt);
	vsnprintf(text + len, sizeof text - (size_t)len, fmt, ap);
	va_end(ap);
	n.beyond = beyond;
	n.d = d;
	n.text = text;
	r->emit(r->ctx, &n);
}

/*
 * What the next notes are about: "object I \"NAME\" PART (A:LA, B:LB)",
 * I from 1, without the object for the records before the first one
 * (obj < 0), without NAME or PART when NULL.
 */
static void
locate(struct run *r, int obj, const char *name, const char *part, long la, long lb)
{
	size_t len = 0, cap = sizeof r->loc;

	if (obj >= 0)
		len += (size_t)snprintf(r->loc, cap, "object %d", obj + 1);
	if (obj >= 0 && name != NULL)
		len += (size_t)snprintf(r->loc + len, cap - len, " \"%s\"", name);
	if (part != NULL)
		len += (size_t)snprintf(r->loc + len, cap - len, "%s%s",
		    len > 0 ? " " : "", part);
	snprintf(r->loc + len, cap - len, " (A:%ld, B:%ld)", la, lb);
}

/* The limit of a measure whose kind has size sc in b: tol, or tol sc with -r. */
static double
limit(const struct run *r, double sc)
{
	return r->o->rel && sc > 0 ? r->o->tol * sc : r->o->tol;
}

/* "WHAT D [at WHERE]", a difference when D is above lim (or NaN). */
static void
measure(struct run *r, double d, double lim, const char *what, const char *where)
{
	say(r, !(d <= lim), d, "%s %s%s%s", what, num_text(d).s,
	    where != NULL ? " at " : "", where != NULL ? where : "");
}

static void
differ_int(struct run *r, const char *what, long a, long b)
{
	if (a != b)
		say(r, 1, 0, "%s %ld, %ld", what, a, b);
}

static void
differ_yes(struct run *r, const char *what, int a, int b)
{
	if (!a != !b)
		say(r, 1, 0, "%s %s, %s", what, a ? "yes" : "no", b ? "yes" : "no");
}

/* The largest |a_i - b_i| of n numbers; its index into *at (the first of equals). */
static double
maxdiff(const double *a, const double *b, size_t n, size_t *at)
{
	double d = 0, x;
	size_t i;

	*at = 0;
	for (i = 0; i < n; i++)
		if ((x = fabs(a[i] - b[i])) > d) {
			d = x;
			*at = i;
		}
	return d;
}

/* Knots of the same count: "WHAT D at knot K", measured against domain length len. */
static void
knots(struct run *r, const char *what, const double *U, const double *V, int n,
    double len)
{
	char where[32];
	size_t at;
	double d = maxdiff(U, V, (size_t)n, &at);

	snprintf(where, sizeof where, "knot %zu", at + 1);
	measure(r, d, limit(r, len), what, where);
}

/* Whether two arrays hold the same numbers (a distance of exactly 0). */
static int
same(const double *a, const double *b, size_t n)
{
	size_t i;

	for (i = 0; i < n; i++)
		if (a[i] != b[i])
			return 0;
	return 1;
}

static int
curves(struct run *r, const struct dm_curve *a, const struct dm_curve *b, struct dm_err *e)
{
	double lim = limit(r, r->size);
	struct diff_far far;
	char where[2 * NUM_MAXLEN + 16];
	int alike = a->p == b->p && a->n == b->n;

	if (!r->o->geometry) {
		differ_int(r, "degree", a->p, b->p);
		differ_int(r, "control points", a->n, b->n);
		differ_yes(r, "rational", a->rational, b->rational);
		if (alike)
			knots(r, "knots", a->U, b->U, a->n + a->p + 1,
			    curve_tmax(b) - curve_tmin(b));
	}
	if (alike && same(a->U, b->U, (size_t)(a->n + a->p + 1)) &&
	    same(a->P, b->P, 4 * (size_t)a->n)) {
		measure(r, 0, lim, "distance", NULL);
		return 0;
	}
	if (diff_curves(a, b, r->o->per, lim, &far, e) < 0)
		return -1;
	snprintf(where, sizeof where, "A(%s) B(%s)", num_text(far.a[0]).s,
	    num_text(far.b[0]).s);
	measure(r, far.d, lim, "distance", far.d > 0 ? where : NULL);
	return 0;
}

static int
surfaces(struct run *r, const struct dm_surface *a, const struct dm_surface *b,
    struct dm_err *e)
{
	double lim = limit(r, r->size);
	struct diff_far far;
	char where[4 * NUM_MAXLEN + 16];
	int alike = a->p == b->p && a->q == b->q && a->nu == b->nu && a->nv == b->nv;

	if (!r->o->geometry) {
		if (a->p != b->p || a->q != b->q)
			say(r, 1, 0, "degree %d %d, %d %d", a->p, a->q, b->p, b->q);
		if (a->nu != b->nu || a->nv != b->nv)
			say(r, 1, 0, "size %d %d, %d %d", a->nu, a->nv, b->nu, b->nv);
		differ_yes(r, "rational", a->rational, b->rational);
		if (alike) {
			knots(r, "uknots", a->U, b->U, a->nu + a->p + 1,
			    surface_umax(b) - surface_umin(b));
			knots(r, "vknots", a->V, b->V, a->nv + a->q + 1,
			    surface_vmax(b) - surface_vmin(b));
		}
	}
	if (alike && same(a->U, b->U, (size_t)(a->nu + a->p + 1)) &&
	    same(a->V, b->V, (size_t)(a->nv + a->q + 1)) &&
	    same(a->P, b->P, 4 * (size_t)a->nu * (size_t)a->nv)) {
		measure(r, 0, lim, "distance", NULL);
		return 0;
	}
	if (diff_surfaces(a, b, r->o->per, lim, &far, e) < 0)
		return -1;
	snprintf(where, sizeof where, "A(%s,%s) B(%s,%s)", num_text(far.a[0]).s,
	    num_text(far.a[1]).s, num_text(far.b[0]).s, num_text(far.b[1]).s);
	measure(r, far.d, lim, "distance", far.d > 0 ? where : NULL);
	return 0;
}

/* The entries of two stiffness blocks, measured against the largest of b's. */
static void
stiffness(struct run *r, const struct dm_stiffness *ka, const struct dm_stiffness *kb)
{
	size_t len = (size_t)kb->n * (size_t)(kb->p + 1), at, i;
	double sc = fmax(fabs(kb->alpha), fabs(kb->beta)), d;
	char where[64];

	if (ka->n != kb->n || ka->p != kb->p) {
		say(r, 1, 0, "band %d %d, %d %d", ka->n, ka->p, kb->n, kb->p);
		return;
	}
	for (i = 0; i < len; i++)
		sc = fmax(sc, fabs(kb->K[i]));
	d = maxdiff(ka->K, kb->K, len, &at);
	snprintf(where, sizeof where, "K(%zu,%zu)", at / (size_t)(kb->p + 1),
	    at / (size_t)(kb->p + 1) + at % (size_t)(kb->p + 1));
	if (fabs(ka->alpha - kb->alpha) > d) {
		d = fabs(ka->alpha - kb->alpha);
		snprintf(where, sizeof where, "alpha");
	}
	if (fabs(ka->beta - kb->beta) > d) {
		d = fabs(ka->beta - kb->beta);
		snprintf(where, sizeof where, "beta");
	}
	measure(r, d, limit(r, sc), "stiffness", where);
}

/* The sizes a record's numbers are measured against with -r. */
enum { COORD, PARAM, WEIGHT };

/* A record's numbers into v, their names and kinds; returns how many (<= 8). */
static int
fields(const struct dm_record *rec, double *v, const char **name, int *kind)
{
	static const char *const from[3] = { "x0", "y0", "z0" }, *const to[3] = { "x", "y", "z" };
	int n = 0, k;

	if (rec->kind != DM_REC_DRAG) {
		v[n] = rec->t;
		name[n] = "t";
		kind[n++] = PARAM;
	}
	for (k = 0; k < 3 && rec->kind == DM_REC_DRAG; k++) {
		v[n] = rec->from[k];
		name[n] = from[k];
		kind[n++] = COORD;
	}
	for (k = 0; k < 3 && rec->kind != DM_REC_PIN; k++) {
		v[n] = rec->x[k];
		name[n] = to[k];
		kind[n++] = COORD;
	}
	if (rec->has_w) {
		v[n] = rec->w;
		name[n] = "w";
		kind[n++] = WEIGHT;
	}
	return n;
}

/*
 * Two records: their kinds, orders and weights' presence, else "KIND D at
 * FIELD" for the number farthest beyond its limit (the first of equals);
 * plen is the size of a parameter.
 */
static void
record_pair(struct run *r, const struct dm_record *a, const struct dm_record *b,
    double plen)
{
	double va[8], vb[8], d, lim, q, bd = 0, blim = 0, bq = -1;
	const char *name[8], *bname = NULL;
	int kind[8], n, f;

	if (a->kind != b->kind) {
		say(r, 1, 0, "kind %s, %s", dm_rec_keyword(a->kind), dm_rec_keyword(b->kind));
		return;
	}
	if (a->order != b->order) {
		say(r, 1, 0, "order %d, %d", a->order, b->order);
		return;
	}
	if (!r->o->geometry)
		differ_yes(r, "weight", a->has_w, b->has_w);
	if (!a->has_w != !b->has_w)
		return;
	n = fields(a, va, name, kind);
	fields(b, vb, name, kind);
	for (f = 0; f < n; f++) {
		d = fabs(va[f] - vb[f]);
		lim = limit(r, kind[f] == COORD ? r->size : kind[f] == PARAM ? plen : 1);
		q = lim > 0 ? d / lim : d > 0 ? INFINITY : 0;
		if (q > bq) {
			bq = q;
			bd = d;
			blim = lim;
			bname = name[f];
		}
	}
	measure(r, bd, blim, dm_rec_keyword(a->kind), bname);
}

/* The records after an object (obj >= 0) or before the first (obj < 0). */
static void
records(struct run *r, int obj, const char *name, const struct dm_record *ra, int na,
    const struct dm_record *rb, int nb, double plen)
{
	char part[32];
	int j;

	for (j = 0; j < na && j < nb; j++) {
		snprintf(part, sizeof part, "record %d", j + 1);
		locate(r, obj, name, part, ra[j].line, rb[j].line);
		record_pair(r, &ra[j], &rb[j], plen);
	}
}

static int
object(struct run *r, int i, const struct dm_object *oa, const struct dm_object *ob,
    struct dm_err *e)
{
	const char *name = oa->head.name != NULL ? oa->head.name : ob->head.name;
	const char *na = oa->head.name, *nb = ob->head.name;
	double plen = 1;

	locate(r, i, name, NULL, oa->head.line, ob->head.line);
	if (oa->kind != ob->kind)
		say(r, 1, 0, "kind %s, %s", dm_obj_kind_name(oa->kind),
		    dm_obj_kind_name(ob->kind));
	if ((na == NULL) != (nb == NULL) || (na != NULL && strcmp(na, nb) != 0))
		say(r, 1, 0, "name %s%s%s, %s%s%s", na ? "\"" : "", na ? na : "none",
		    na ? "\"" : "", nb ? "\"" : "", nb ? nb : "none", nb ? "\"" : "");
	if (oa->kind == DM_OBJ_CURVE && ob->kind == DM_OBJ_CURVE) {
		if (curves(r, &oa->curve, &ob->curve, e) < 0)
			return -1;
		plen = curve_tmax(&ob->curve) - curve_tmin(&ob->curve);
	} else if (oa->kind == DM_OBJ_SURFACE && ob->kind == DM_OBJ_SURFACE &&
	    surfaces(r, &oa->surface, &ob->surface, e) < 0)
		return -1;
	if (!r->o->geometry) {
		differ_yes(r, "stiffness", oa->stiff != NULL, ob->stiff != NULL);
		if (oa->stiff != NULL && ob->stiff != NULL) {
			locate(r, i, name, "stiffness", oa->stiff->line, ob->stiff->line);
			stiffness(r, oa->stiff, ob->stiff);
			locate(r, i, name, NULL, oa->head.line, ob->head.line);
		}
	}
	differ_int(r, "records", oa->nrec, ob->nrec);
	records(r, i, name, oa->rec, oa->nrec, ob->rec, ob->nrec, plen);
	return 0;
}

long
diff_docs(const struct dm_doc *a, const struct dm_doc *b,
    const struct diff_opts *o, diff_emit *emit, void *ctx, struct dm_err *e)
{
	struct run r;
	int i;

	memset(&r, 0, sizeof r);
	r.o = o;
	r.emit = emit;
	r.ctx = ctx;
	r.size = diff_size(b);
	differ_int(&r, "objects", a->nobj, b->nobj);
	differ_int(&r, "records before the first object", a->nloose, b->nloose);
	records(&r, -1, NULL, a->loose, a->nloose, b->loose, b->nloose, 1);
	for (i = 0; i < a->nobj && i < b->nobj; i++)
		if (object(&r, i, &a->obj[i], &b->obj[i], e) < 0)
			return -1;
	return r.ndiff;
}
