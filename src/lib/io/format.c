/*
 * format.c - the dm text format, version 1 (dm(5)): a strict reader and an
 * exact writer.
 *
 * The reader checks every record as it comes and reports the first
 * problem with its file and line; nothing is skipped silently.  The writer
 * prints numbers through num_format, so what it writes reads back to the
 * same doubles and, read and written again, to the same bytes.
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "basis.h"
#include "dmlimits.h"
#include "format.h"
#include "lines.h"
#include "mem.h"
#include "num.h"

/* Knots written per "knots" line: short lines diff and read well. */
#define KNOTS_PER_LINE 10

/* The parser's state: the stream, and the block being read. */
enum block { TOP, CURVE, SURFACE, STIFFNESS };

struct parser {
	struct lines in;
	struct dm_doc *doc;
	struct dm_err *e;
	size_t objcap, reccap, loosecap;
	enum block block;
	long block_line;
	/* the curve or surface block being read */
	char *name;
	int p, q;		/* degree(s); 0 until given */
	long nu, nv;		/* size NU NV; -1 until given */
	int ncoord;		/* 3 or 4 numbers per cp; 0 before the first */
	struct mem_dvec knots, vknots, cp;
	int have_knots, have_vknots;
	/* the stiffness block */
	struct dm_stiffness *stiff;
	int have_alpha, have_beta, have_band, nrows;
	size_t lastkw;		/* the keywords[] entry of the line before */
};

#define FILE_LINE(ps) (ps)->in.name, (ps)->in.lineno

static const char *
tok(struct parser *ps, int i)
{
	return ps->in.tok[i];
}

static int
ntok(struct parser *ps)
{
	return ps->in.ntok;
}

static int
bad(struct parser *ps, const char *fmt, const char *arg)
{
	char q[64];

	return dm_errf(ps->e, FILE_LINE(ps), fmt, lines_quote(arg, q, sizeof q));
}

/* Token i as a number of the format's syntax. */
static int
number(struct parser *ps, int i, double *x)
{
	switch (num_parse(ps->in.tok[i], ps->in.toklen[i], x)) {
	case NUM_OK:
		return 0;
	case NUM_RANGE:
		return bad(ps, "number out of range: %s", tok(ps, i));
	default:
		return bad(ps, "not a number: %s", tok(ps, i));
	}
}

/* Token i as a decimal integer in [min, max]. */
static int
integer(struct parser *ps, int i, long min, long max, const char *what, long *v)
{
	const char *s = tok(ps, i);
	long x;

	if (num_parse_uint(s, ps->in.toklen[i], &x) != NUM_OK || x < min || x > max) {
		char q[64];
		return dm_errf(ps->e, FILE_LINE(ps),
		    "%s must be an integer from %ld to %ld, not %s", what, min, max,
		    lines_quote(s, q, sizeof q));
	}
	*v = x;
	return 0;
}

/* All numbers of a record from token first on. */
static int
numbers(struct parser *ps, int first, double *x, int n)
{
	int i;

	for (i = 0; i < n; i++)
		if (number(ps, first + i, &x[i]) < 0)
			return -1;
	return 0;
}

static int
want_tokens(struct parser *ps, int min, int max, const char *form)
{
	if (ntok(ps) < min || ntok(ps) > max)
		return dm_errf(ps->e, FILE_LINE(ps), "%s record needs the form: %s",
		    tok(ps, 0), form);
	return 0;
}

static int
nomem(struct parser *ps)
{
	return dm_errc(ps->e, DM_ENOMEM, FILE_LINE(ps), "out of memory");
}

static void
block_reset(struct parser *ps)
{
	free(ps->name);
	free(ps->knots.v);
	free(ps->vknots.v);
	free(ps->cp.v);
	ps->name = NULL;
	memset(&ps->knots, 0, sizeof ps->knots);
	memset(&ps->vknots, 0, sizeof ps->vknots);
	memset(&ps->cp, 0, sizeof ps->cp);
	ps->p = ps->q = 0;
	ps->nu = ps->nv = -1;
	ps->ncoord = 0;
	ps->have_knots = ps->have_vknots = 0;
	ps->block = TOP;
}

static int
begin_object(struct parser *ps, enum block kind)
{
	if (want_tokens(ps, 1, 2, kind == CURVE ? "curve [NAME]" : "surface [NAME]") < 0)
		return -1;
	block_reset(ps);
	ps->block = kind;
	ps->block_line = ps->in.lineno;
	if (ntok(ps) == 2) {
		if (ps->in.toklen[1] > DM_MAXNAME)
			return dm_errc(ps->e, DM_ELIMIT, FILE_LINE(ps), "name longer than %d bytes",
			    DM_MAXNAME);
		if ((ps->name = strdup(tok(ps, 1))) == NULL)
			return nomem(ps);
	}
	return 0;
}

static int
read_degree(struct parser *ps)
{
	long p, q = 0;

	if (ps->p != 0)
		return dm_errf(ps->e, FILE_LINE(ps), "second degree record in a block");
	if (ps->block == CURVE) {
		if (want_tokens(ps, 2, 2, "degree P") < 0 ||
		    integer(ps, 1, 1, DM_MAXDEG, "degree", &p) < 0)
			return -1;
	} else {
		if (want_tokens(ps, 3, 3, "degree P Q") < 0 ||
		    integer(ps, 1, 1, DM_MAXDEG, "degree", &p) < 0 ||
		    integer(ps, 2, 1, DM_MAXDEG, "degree", &q) < 0)
			return -1;
	}
	ps->p = (int)p;
	ps->q = (int)q;
	return 0;
}

static int
read_knots(struct parser *ps, struct mem_dvec *d, int *have)
{
	int i;
	double x;

	if (ntok(ps) < 2)
		return dm_errf(ps->e, FILE_LINE(ps), "%s record without knots", tok(ps, 0));
	*have = 1;
	for (i = 1; i < ntok(ps); i++) {
		if (number(ps, i, &x) < 0)
			return -1;
		if (mem_dvec_push(d, x, (size_t)DM_MAXCP + DM_MAXDEG + 1) < 0)
			return d->n >= (size_t)DM_MAXCP ?
			    dm_errc(ps->e, DM_ELIMIT, FILE_LINE(ps), "more knots than the limit allows") :
			    nomem(ps);
	}
	return 0;
}

static int
read_size(struct parser *ps)
{
	long nu, nv;

	if (ps->nu >= 0)
		return dm_errf(ps->e, FILE_LINE(ps), "second size record in a block");
	if (want_tokens(ps, 3, 3, "size NU NV") < 0 ||
	    integer(ps, 1, 1, DM_MAXCP, "size", &nu) < 0 ||
	    integer(ps, 2, 1, DM_MAXCP, "size", &nv) < 0)
		return -1;
	if (nu * nv > DM_MAXCP)
		return dm_errc(ps->e, DM_ELIMIT, FILE_LINE(ps),
		    "size %ld x %ld is above the limit of %ld control points", nu, nv,
		    (long)DM_MAXCP);
	ps->nu = nu;
	ps->nv = nv;
	return 0;
}

/*
 * A block's control points grow by doubling until CP_RESERVE doubles,
 * then in one step to room for every cp record the block can still hold:
 * the size record's nu nv, else what the rest of a regular file could
 * hold (a record is at least 9 bytes, "cp 0 0 0" and its LF).  A large
 * net is then not copied into fresh pages at every doubling (on a
 * virtual machine the first touch of a page costs more than the copy);
 * only the pages written are touched, and take_cp gives the rest back.
 * Where the size is unknown (a pipe) the doubling goes on; a reservation
 * refused is no error, the doubling goes on too.
 */
#define CP_RESERVE	(1 << 16)

static void
reserve_cp(struct parser *ps)
{
	struct mem_dvec *d = &ps->cp;
	size_t want, left = lines_left(&ps->in), most = 4 * (size_t)DM_MAXCP;
	double *v;

	if (ps->block == SURFACE && ps->nu >= 0)
		want = 4 * (size_t)ps->nu * (size_t)ps->nv;
	else if (left > 0)
		want = d->n + 4 * (left / 9 + 1);
	else
		return;
	if (want > most)
		want = most;
	if (want <= 2 * d->cap || (v = mem_grow(d->v, d->n, want, sizeof *v)) == NULL)
		return;
	d->v = v;
	d->cap = want;
}

static int
read_cp(struct parser *ps)
{
	double x[4];
	int n = ntok(ps) - 1;
	size_t have = ps->cp.n / 4;

	if (n != 3 && n != 4)
		return dm_errf(ps->e, FILE_LINE(ps),
		    "cp record needs 3 numbers (X Y Z) or 4 (X Y Z W), not %d", n);
	if (ps->ncoord != 0 && n != ps->ncoord)
		return dm_errf(ps->e, FILE_LINE(ps),
		    "cp record has %d numbers, earlier ones in the block have %d", n,
		    ps->ncoord);
	ps->ncoord = n;
	if (numbers(ps, 1, x, n) < 0)
		return -1;
	if (n == 4 && !(x[3] > 0))
		return dm_errf(ps->e, FILE_LINE(ps), "weight %s is not positive",
		    tok(ps, 4));
	if (n == 3)
		x[3] = 1.0;
	if (ps->block == SURFACE && ps->nu >= 0 && have >= (size_t)(ps->nu * ps->nv))
		return dm_errf(ps->e, FILE_LINE(ps),
		    "more cp records than size %ld x %ld", ps->nu, ps->nv);
	if (have >= (size_t)DM_MAXCP)
		return dm_errc(ps->e, DM_ELIMIT, FILE_LINE(ps),
		    "more than %ld control points", (long)DM_MAXCP);
	if (ps->cp.n == ps->cp.cap && ps->cp.cap >= CP_RESERVE)
		reserve_cp(ps);
	if (mem_dvec_append(&ps->cp, x, 4, 4 * (size_t)DM_MAXCP) < 0)
		return nomem(ps);
	return 0;
}

static struct dm_object *
new_object(struct parser *ps)
{
	struct dm_doc *d = ps->doc;
	struct dm_object *o;

	if (mem_reserve((void **)&d->obj, &ps->objcap, (size_t)d->nobj, sizeof *d->obj) < 0)
		return NULL;
	o = &d->obj[d->nobj++];
	memset(o, 0, sizeof *o);
	ps->reccap = 0;
	return o;
}

/*
 * The block's control points become the object's, replacing the array the
 * object was allocated with: a net of 10^6 points is not copied again.
 */
static double *
take_cp(struct parser *ps, double *allocated)
{
	double *v = ps->cp.v, *w;

	/* a reservation's unwritten tail given back: shrinking moves nothing */
	if (ps->cp.cap > ps->cp.n + CP_RESERVE && ps->cp.n > 0 &&
	    (w = realloc(v, ps->cp.n * sizeof *v)) != NULL)
		v = w;
	free(allocated);
	memset(&ps->cp, 0, sizeof ps->cp);
	return v;
}

/* A knot vector given, or the clamped uniform one; checked either way. */
static int
finish_knots(struct parser *ps, struct mem_dvec *d, int have, long n, int p,
    const char *which, double *U)
{
	if (have) {
		if (d->n != (size_t)(n + p + 1))
			return dm_errf(ps->e, ps->in.name, ps->block_line,
			    "%s has %zu knots, %ld control points of degree %d need %ld",
			    which, d->n, n, p, n + p + 1);
		memcpy(U, d->v, d->n * sizeof *U);
	} else
		knots_clamped_uniform((int)n, p, U);
	return knots_check((int)n, p, U, ps->e, ps->in.name, ps->block_line);
}

static int
end_curve(struct parser *ps)
{
	struct dm_object *o;
	struct dm_curve *c;
	long n = (long)(ps->cp.n / 4);

	if (ps->p == 0)
		return dm_errf(ps->e, ps->in.name, ps->block_line, "curve has no degree record");
	if (n < ps->p + 1)
		return dm_errf(ps->e, ps->in.name, ps->block_line,
		    "curve of degree %d needs at least %d control points, has %ld",
		    ps->p, ps->p + 1, n);
	if ((o = new_object(ps)) == NULL)
		return nomem(ps);
	o->kind = DM_OBJ_CURVE;
	c = &o->curve;
	if (curve_alloc(c, (int)n, ps->p, NULL) < 0) {
		ps->doc->nobj--;
		return nomem(ps);
	}
	c->name = ps->name;
	ps->name = NULL;
	c->rational = ps->ncoord == 4;
	c->line = ps->block_line;
	c->file = ps->in.name;
	c->P = take_cp(ps, c->P);
	if (finish_knots(ps, &ps->knots, ps->have_knots, n, ps->p, "curve", c->U) < 0)
		return -1;
	block_reset(ps);
	return 0;
}

static int
end_surface(struct parser *ps)
{
	struct dm_object *o;
	struct dm_surface *s;
	long n = (long)(ps->cp.n / 4), nu = ps->nu, nv = ps->nv;

	if (ps->p == 0)
		return dm_errf(ps->e, ps->in.name, ps->block_line, "surface has no degree record");
	if (nu < 0) {
		if (!ps->have_knots || !ps->have_vknots)
			return dm_errf(ps->e, ps->in.name, ps->block_line,
			    "surface needs a size record or both knot vectors");
		nu = (long)ps->knots.n - ps->p - 1;
		nv = (long)ps->vknots.n - ps->q - 1;
		if (nu < 1 || nv < 1)
			return dm_errf(ps->e, ps->in.name, ps->block_line,
			    "surface knot vectors too short for degrees %d %d", ps->p, ps->q);
	}
	if (nu < ps->p + 1 || nv < ps->q + 1)
		return dm_errf(ps->e, ps->in.name, ps->block_line,
		    "surface of degrees %d %d needs at least %d x %d control points, has %ld x %ld",
		    ps->p, ps->q, ps->p + 1, ps->q + 1, nu, nv);
	if (n != nu * nv)
		return dm_errf(ps->e, ps->in.name, ps->block_line,
		    "surface of %ld x %ld control points has %ld cp records", nu, nv, n);
	if ((o = new_object(ps)) == NULL)
		return nomem(ps);
	o->kind = DM_OBJ_SURFACE;
	s = &o->surface;
	if (surface_alloc(s, (int)nu, (int)nv, ps->p, ps->q, NULL) < 0) {
		ps->doc->nobj--;
		return nomem(ps);
	}
	s->name = ps->name;
	ps->name = NULL;
	s->rational = ps->ncoord == 4;
	s->line = ps->block_line;
	s->file = ps->in.name;
	s->P = take_cp(ps, s->P);
	if (finish_knots(ps, &ps->knots, ps->have_knots, nu, ps->p, "uknots", s->U) < 0 ||
	    finish_knots(ps, &ps->vknots, ps->have_vknots, nv, ps->q, "vknots", s->V) < 0)
		return -1;
	block_reset(ps);
	return 0;
}

static int
begin_curve(struct parser *ps)
{
	return begin_object(ps, CURVE);
}

static int
begin_surface(struct parser *ps)
{
	return begin_object(ps, SURFACE);
}

static int
knots_line(struct parser *ps)
{
	return read_knots(ps, &ps->knots, &ps->have_knots);
}

static int
vknots_line(struct parser *ps)
{
	return read_knots(ps, &ps->vknots, &ps->have_vknots);
}

static int
curve_end(struct parser *ps)
{
	return want_tokens(ps, 1, 1, "end") < 0 ? -1 : end_curve(ps);
}

static int
surface_end(struct parser *ps)
{
	return want_tokens(ps, 1, 1, "end") < 0 ? -1 : end_surface(ps);
}

static int
begin_stiffness(struct parser *ps)
{
	struct dm_doc *d = ps->doc;
	struct dm_object *o = d->nobj ? &d->obj[d->nobj - 1] : NULL;

	if (want_tokens(ps, 1, 1, "stiffness") < 0)
		return -1;
	if (o == NULL || o->kind != DM_OBJ_CURVE)
		return dm_errf(ps->e, FILE_LINE(ps), "stiffness block does not follow a curve");
	if (o->stiff != NULL)
		return dm_errf(ps->e, FILE_LINE(ps), "second stiffness block for one curve");
	if ((o->stiff = calloc(1, sizeof *o->stiff)) == NULL)
		return nomem(ps);
	ps->stiff = o->stiff;
	ps->stiff->file = ps->in.name;
	ps->stiff->line = ps->in.lineno;
	ps->have_alpha = ps->have_beta = ps->have_band = 0;
	ps->nrows = 0;
	ps->block = STIFFNESS;
	ps->block_line = ps->in.lineno;
	return 0;
}

/* alpha A or beta B, once each. */
static int
stiffness_scalar(struct parser *ps)
{
	struct dm_stiffness *k = ps->stiff;
	const char *kw = tok(ps, 0);
	int *have = kw[0] == 'a' ? &ps->have_alpha : &ps->have_beta;
	double *x = kw[0] == 'a' ? &k->alpha : &k->beta;

	if (*have)
		return dm_errf(ps->e, FILE_LINE(ps), "second %s record", kw);
	if (want_tokens(ps, 2, 2, kw[0] == 'a' ? "alpha A" : "beta B") < 0 ||
	    number(ps, 1, x) < 0)
		return -1;
	if (!(*x >= 0))
		return dm_errf(ps->e, FILE_LINE(ps), "%s must not be negative", kw);
	*have = 1;
	return 0;
}

static int
stiffness_band(struct parser *ps)
{
	struct dm_stiffness *k = ps->stiff;
	const struct dm_curve *c = &ps->doc->obj[ps->doc->nobj - 1].curve;
	long n, p;

	if (ps->have_band)
		return dm_errf(ps->e, FILE_LINE(ps), "second band record");
	if (want_tokens(ps, 3, 3, "band N P") < 0 ||
	    integer(ps, 1, 1, DM_MAXCP, "band size", &n) < 0 ||
	    integer(ps, 2, 0, DM_MAXDEG, "half bandwidth", &p) < 0)
		return -1;
	/* checked here, before the allocation it sizes */
	if (n != c->n || p != c->p)
		return dm_errf(ps->e, FILE_LINE(ps),
		    "band %ld %ld does not match the curve's %d control points of degree %d",
		    n, p, c->n, c->p);
	k->n = (int)n;
	k->p = (int)p;
	if ((k->K = mem_zalloc((size_t)n * (size_t)(p + 1), sizeof *k->K)) == NULL)
		return nomem(ps);
	ps->have_band = 1;
	return 0;
}

static int
stiffness_row(struct parser *ps)
{
	struct dm_stiffness *k = ps->stiff;
	long i;
	int m;

	if (!ps->have_band)
		return dm_errf(ps->e, FILE_LINE(ps), "row record before the band record");
	if (want_tokens(ps, 2, LINES_MAXTOK, "row I K(I,I) ... K(I,I+P)") < 0 ||
	    integer(ps, 1, 0, k->n - 1, "row index", &i) < 0)
		return -1;
	if (i != ps->nrows)
		return dm_errf(ps->e, FILE_LINE(ps), "row %ld out of order, expected row %d",
		    i, ps->nrows);
	m = (int)(k->n - 1 - i < k->p ? k->n - 1 - i : k->p) + 1;
	if (ntok(ps) != m + 2)
		return dm_errf(ps->e, FILE_LINE(ps), "row %ld needs %d numbers, has %d",
		    i, m, ntok(ps) - 2);
	if (numbers(ps, 2, k->K + (size_t)i * (size_t)(k->p + 1), m) < 0)
		return -1;
	ps->nrows++;
	return 0;
}

static int
stiffness_end(struct parser *ps)
{
	if (want_tokens(ps, 1, 1, "end") < 0)
		return -1;
	if (!ps->have_alpha || !ps->have_beta || !ps->have_band)
		return dm_errf(ps->e, ps->in.name, ps->block_line,
		    "stiffness block needs alpha, beta and band records");
	if (ps->nrows != ps->stiff->n)
		return dm_errf(ps->e, ps->in.name, ps->block_line,
		    "stiffness block has %d rows, needs %d", ps->nrows, ps->stiff->n);
	ps->block = TOP;
	return 0;
}

/* The record kind whose keyword is kw, or DM_REC_NKIND for none. */
static enum dm_rec_kind
record_kind(const char *kw)
{
	int k;

	for (k = 0; k < DM_REC_NKIND; k++)
		if (strcmp(kw, dm_rec_keyword((enum dm_rec_kind)k)) == 0)
			break;
	return (enum dm_rec_kind)k;
}

/* A constraint or force record; 1 when the keyword is none of them. */
static int
record_line(struct parser *ps)
{
	struct dm_doc *d = ps->doc;
	const char *kw = tok(ps, 0);
	struct dm_record r;
	struct dm_object *o;
	long order;
	int n = ntok(ps), nw = 0;

	memset(&r, 0, sizeof r);
	r.file = ps->in.name;
	r.line = ps->in.lineno;
	r.kind = record_kind(kw);
	switch (r.kind) {
	case DM_REC_POINT:
	case DM_REC_MOVE:
		nw = 1;
		/* FALLTHROUGH */
	case DM_REC_TANGENT:
	case DM_REC_DIRECTION:
	case DM_REC_FORCE:
		if (want_tokens(ps, 5, 5 + nw, dm_rec_form(r.kind)) < 0 ||
		    numbers(ps, 1, &r.t, 1) < 0 || numbers(ps, 2, r.x, 3) < 0)
			return -1;
		r.order = r.kind == DM_REC_TANGENT || r.kind == DM_REC_DIRECTION;
		if (r.kind == DM_REC_DIRECTION && r.x[0] == 0 && r.x[1] == 0 && r.x[2] == 0)
			return dm_errf(ps->e, FILE_LINE(ps), "direction 0 0 0 is no direction: give a nonzero vector");
		break;
	case DM_REC_DERIV:
		if (want_tokens(ps, 6, 6, dm_rec_form(r.kind)) < 0 ||
		    integer(ps, 1, 0, DM_MAXDEG, "derivative order", &order) < 0 ||
		    numbers(ps, 2, &r.t, 1) < 0 || numbers(ps, 3, r.x, 3) < 0)
			return -1;
		r.order = (int)order;
		break;
	case DM_REC_PIN:
		if (want_tokens(ps, 2, 2, dm_rec_form(r.kind)) < 0 || numbers(ps, 1, &r.t, 1) < 0)
			return -1;
		break;
	case DM_REC_DRAG:
		nw = 1;
		if (want_tokens(ps, 7, 8, dm_rec_form(r.kind)) < 0 ||
		    numbers(ps, 1, r.from, 3) < 0 || numbers(ps, 4, r.x, 3) < 0)
			return -1;
		break;
	default:
		return 1;
	}
	if (nw && n == (r.kind == DM_REC_DRAG ? 8 : 6)) {
		if (number(ps, n - 1, &r.w) < 0)
			return -1;
		r.has_w = 1;
	}
	if (r.has_w && !(r.w > 0))
		return dm_errf(ps->e, FILE_LINE(ps), "constraint weight %s is not positive",
		    tok(ps, n - 1));
	if (d->nobj == 0) {
		if (mem_reserve((void **)&d->loose, &ps->loosecap, (size_t)d->nloose, sizeof r) < 0)
			return nomem(ps);
		d->loose[d->nloose++] = r;
		return 0;
	}
	o = &d->obj[d->nobj - 1];
	if (o->kind != DM_OBJ_CURVE)
		return dm_errf(ps->e, FILE_LINE(ps), "%s record follows a surface, not a curve", kw);
	if (dm_record_check(&r, &o->curve, ps->e) < 0)
		return -1;
	if (mem_reserve((void **)&o->rec, &ps->reccap, (size_t)o->nrec, sizeof r) < 0)
		return nomem(ps);
	o->rec[o->nrec++] = r;
	return 0;
}

static int
version_line(struct parser *ps)
{
	if (want_tokens(ps, 2, 2, "dm 1") < 0)
		return -1;
	if (strcmp(tok(ps, 1), "1") != 0)
		return bad(ps, "unsupported format version %s (this reads version 1)",
		    tok(ps, 1));
	return 0;
}

static const char *const block_names[] = { "", "curve", "surface", "stiffness" };

/*
 * Every keyword of dm(5) but the records' (model/doc.c has their table,
 * and they stand at the top level), with the block it belongs in and what
 * reads its line.  A keyword in neither table is unknown; one in a block
 * not its own is misplaced.
 */
static const struct keyword {
	const char *name;
	enum block block;
	int (*line)(struct parser *);
} keywords[] = {
	{ "dm", TOP, version_line },
	{ "curve", TOP, begin_curve },
	{ "surface", TOP, begin_surface },
	{ "stiffness", TOP, begin_stiffness },
	{ "degree", CURVE, read_degree },
	{ "knots", CURVE, knots_line },
	{ "cp", CURVE, read_cp },
	{ "end", CURVE, curve_end },
	{ "degree", SURFACE, read_degree },
	{ "uknots", SURFACE, knots_line },
	{ "vknots", SURFACE, vknots_line },
	{ "size", SURFACE, read_size },
	{ "cp", SURFACE, read_cp },
	{ "end", SURFACE, surface_end },
	{ "alpha", STIFFNESS, stiffness_scalar },
	{ "beta", STIFFNESS, stiffness_scalar },
	{ "band", STIFFNESS, stiffness_band },
	{ "row", STIFFNESS, stiffness_row },
	{ "end", STIFFNESS, stiffness_end },
};

#define NKEYWORDS (sizeof keywords / sizeof keywords[0])

static int
known_keyword(const char *k)
{
	size_t i;

	for (i = 0; i < NKEYWORDS; i++)
		if (strcmp(keywords[i].name, k) == 0)
			return 1;
	return record_kind(k) != DM_REC_NKIND;
}

/*
 * One line in the block being read: -2 when its keyword has no place here.
 * The keyword of the line before is tried first: a block is mostly a run
 * of cp lines.  No keyword is in the table twice for one block, so that
 * is the entry the search would find.
 */
static int
parse_line(struct parser *ps)
{
	const char *kw = tok(ps, 0);
	size_t i = ps->lastkw;
	int r;

	if (keywords[i].block == ps->block && strcmp(keywords[i].name, kw) == 0)
		return keywords[i].line(ps);
	for (i = 0; i < NKEYWORDS; i++)
		if (keywords[i].block == ps->block && strcmp(keywords[i].name, kw) == 0) {
			ps->lastkw = i;
			return keywords[i].line(ps);
		}
	if (ps->block == TOP && (r = record_line(ps)) <= 0)
		return r;
	return -2;
}

int
dm_read(FILE *f, const char *name, struct dm_doc *doc, struct dm_err *e)
{
	return dm_read_head(f, name, NULL, 0, doc, e);
}

int
dm_read_head(FILE *f, const char *name, const char *head, size_t len,
    struct dm_doc *doc, struct dm_err *e)
{
	struct parser *ps;
	int r = 0;

	memset(doc, 0, sizeof *doc);
	doc->file = name;
	if ((ps = calloc(1, sizeof *ps)) == NULL)
		return dm_errc(e, DM_ENOMEM, name, 0, "out of memory");
	ps->doc = doc;
	ps->e = e;
	block_reset(ps);
	if (lines_open_head(&ps->in, f, name, head, len, e) < 0) {
		free(ps);
		return -1;
	}
	while ((r = lines_next(&ps->in, e)) > 0) {
		if ((r = parse_line(ps)) == -2) {
			char q[64];
			const char *k = lines_quote(tok(ps, 0), q, sizeof q);
			if (!known_keyword(tok(ps, 0)))
				r = dm_errf(e, FILE_LINE(ps), "unknown keyword %s", k);
			else if (ps->block == TOP)
				r = dm_errf(e, FILE_LINE(ps), "%s record outside a block", k);
			else
				r = dm_errf(e, FILE_LINE(ps),
				    "%s record inside a %s block (missing end?)", k,
				    block_names[ps->block]);
		}
		if (r < 0)
			break;
	}
	if (r == 0 && ps->block != TOP)
		r = dm_errf(e, name, ps->block_line, "%s block has no end",
		    block_names[ps->block]);
	block_reset(ps);
	lines_close(&ps->in);
	free(ps);
	if (r < 0) {
		dm_doc_free(doc);
		return -1;
	}
	return 0;
}

int
dm_read_path(const char *path, struct dm_doc *doc, struct dm_err *e)
{
	FILE *f;
	int r;

	if (path == NULL || strcmp(path, "-") == 0)
		return dm_read(stdin, "<stdin>", doc, e);
	if ((f = fopen(path, "r")) == NULL)
		return dm_errc(e, DM_ESYSTEM, path, 0, "cannot open: %s", strerror(errno));
	r = dm_read(f, path, doc, e);
	fclose(f);
	return r;
}

/* Writers */

void
dm_write_header(struct dm_out *o)
{
	out_str(o, "dm 1\n");
}

static void
write_knots(struct dm_out *o, const char *kw, const double *U, int m)
{
	int i;

	for (i = 0; i < m; i++) {
		if (i % KNOTS_PER_LINE == 0) {
			if (i)
				out_char(o, '\n');
			out_str(o, kw);
		}
		out_char(o, ' ');
		out_num(o, U[i]);
	}
	out_char(o, '\n');
}

static void
write_cps(struct dm_out *o, const double *P, size_t n, int rational)
{
	size_t i;

	for (i = 0; i < n; i++, P += 4) {
		out_str(o, "cp ");
		out_nums(o, P, rational ? 4 : 3);
		out_char(o, '\n');
	}
}

static void
write_head(struct dm_out *o, const char *kw, const char *name)
{
	out_str(o, kw);
	if (name) {
		out_char(o, ' ');
		out_str(o, name);
	}
	out_char(o, '\n');
}

void
dm_write_curve(struct dm_out *o, const struct dm_curve *c)
{
	write_head(o, "curve", c->name);
	out_str(o, "degree ");
	out_long(o, c->p);
	out_char(o, '\n');
	write_knots(o, "knots", c->U, c->n + c->p + 1);
	write_cps(o, c->P, (size_t)c->n, c->rational);
	out_str(o, "end\n");
}

void
dm_write_surface(struct dm_out *o, const struct dm_surface *s)
{
	write_head(o, "surface", s->name);
	out_str(o, "degree ");
	out_long(o, s->p);
	out_char(o, ' ');
	out_long(o, s->q);
	out_str(o, "\nsize ");
	out_long(o, s->nu);
	out_char(o, ' ');
	out_long(o, s->nv);
	out_char(o, '\n');
	write_knots(o, "uknots", s->U, s->nu + s->p + 1);
	write_knots(o, "vknots", s->V, s->nv + s->q + 1);
	write_cps(o, s->P, (size_t)s->nu * (size_t)s->nv, s->rational);
	out_str(o, "end\n");
}

void
dm_write_record(struct dm_out *o, const struct dm_record *r)
{
	out_str(o, dm_rec_keyword(r->kind));
	out_char(o, ' ');
	switch (r->kind) {
	case DM_REC_DERIV:
		out_long(o, r->order);
		out_char(o, ' ');
		break;
	case DM_REC_PIN:
		out_num(o, r->t);
		out_char(o, '\n');
		return;
	case DM_REC_DRAG:
		out_nums(o, r->from, 3);
		out_char(o, ' ');
		out_nums(o, r->x, 3);
		if (r->has_w) {
			out_char(o, ' ');
			out_num(o, r->w);
		}
		out_char(o, '\n');
		return;
	default:
		break;
	}
	out_num(o, r->t);
	out_char(o, ' ');
	out_nums(o, r->x, 3);
	if ((r->kind == DM_REC_POINT || r->kind == DM_REC_MOVE) && r->has_w) {
		out_char(o, ' ');
		out_num(o, r->w);
	}
	out_char(o, '\n');
}

void
dm_write_stiffness(struct dm_out *o, const struct dm_stiffness *k)
{
	int i, m;

	out_str(o, "stiffness\nalpha ");
	out_num(o, k->alpha);
	out_str(o, "\nbeta ");
	out_num(o, k->beta);
	out_str(o, "\nband ");
	out_long(o, k->n);
	out_char(o, ' ');
	out_long(o, k->p);
	out_char(o, '\n');
	for (i = 0; i < k->n; i++) {
		m = (k->n - 1 - i < k->p ? k->n - 1 - i : k->p) + 1;
		out_str(o, "row ");
		out_long(o, i);
		out_char(o, ' ');
		out_nums(o, k->K + (size_t)i * (size_t)(k->p + 1), m);
		out_char(o, '\n');
	}
	out_str(o, "end\n");
}

void
dm_write_doc(struct dm_out *o, const struct dm_doc *doc)
{
	int i, k;

	dm_write_header(o);
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];

		if (ob->kind == DM_OBJ_CURVE)
			dm_write_curve(o, &ob->curve);
		else
			dm_write_surface(o, &ob->surface);
		if (ob->stiff != NULL)
			dm_write_stiffness(o, ob->stiff);
		for (k = 0; k < ob->nrec; k++)
			dm_write_record(o, &ob->rec[k]);
	}
}
