/*
 * test_format.c - the dm format reader and writer (format.h) against the
 * contract (dm-format.md, dm(5)):
 *  - golden round trip: documents made of random curves, surfaces,
 *    constraint records and stiffness blocks are written, read and written
 *    again: the same bytes, and the same doubles bit for bit (random bit
 *    patterns included: subnormals, -0, huge values);
 *  - numbers: what the writer prints reads back (by libc's strtod, an
 *    independent reader) to the same double, and no shorter decimal does;
 *  - a hand-checked text for a known curve (knots ten to a line);
 *  - what the reader accepts: comments, tabs, CR LF, repeated "dm 1",
 *    a missing knots record (clamped uniform), a last line without LF;
 *  - every error of the contract: -1, the right file and line, a message
 *    with the key word, and an empty document.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "basis.h"
#include "dmlimits.h"
#include "files.h"
#include "format.h"
#include "num.h"
#include "out.h"
#include "params.h"
#include "tap.h"

static char tmpdir[] = "/tmp/test_format.XXXXXX";

/* A double from random bits, finite (the format has no nan or inf). */
static double
rnd_bits(void)
{
	uint64_t b;
	double x;

	do {
		b = (uint64_t)(rnd() * 0x1p32) << 32 | (uint64_t)(rnd() * 0x1p32);
		memcpy(&x, &b, sizeof x);
	} while (!isfinite(x));
	return x;
}

/* A double of a random kind: random bits, a short decimal, -0, subnormal, ... */
static double
rnd_double(void)
{
	switch (rnd_int(0, 7)) {
	case 0:
	case 1:
		return rnd_bits();
	case 2:
		return rnd_int(-1000, 1000) / 8.0;
	case 3:
		return rnd_int(-99, 99) / 100.0;
	case 4:
		return -0.0;
	case 5:
		return rnd_in(-1, 1) * 1e-310;	/* subnormal */
	case 6:
		return rnd_in(-1, 1) * pow(10, rnd_int(-20, 20));
	default:
		return rnd_in(-1, 1);
	}
}

static int
same_bits(const double *a, const double *b, size_t n)
{
	return memcmp(a, b, n * sizeof *a) == 0;
}

/* Write a whole document the way a tool does: header, loose records, objects. */
static int
write_doc(const char *path, const struct dm_doc *d)
{
	struct dm_out o;
	struct dm_err e;
	int i, j;

	if (out_open(&o, path, &e) < 0)
		return -1;
	dm_write_header(&o);
	for (j = 0; j < d->nloose; j++)
		dm_write_record(&o, &d->loose[j]);
	for (i = 0; i < d->nobj; i++) {
		const struct dm_object *ob = &d->obj[i];

		if (ob->kind == DM_OBJ_CURVE)
			dm_write_curve(&o, &ob->curve);
		else
			dm_write_surface(&o, &ob->surface);
		for (j = 0; j < ob->nrec; j++)
			dm_write_record(&o, &ob->rec[j]);
		if (ob->stiff)
			dm_write_stiffness(&o, ob->stiff);
	}
	return out_close(&o, 1, &e);
}

/* n sorted random knots of random kind in a random range, with repeats. */
static void
rnd_knots(double *U, int m, int p, int n)
{
	double a = rnd_double(), len = fabs(rnd_double()), x;
	int i, j, mult;

	if (!(len > 0) || !isfinite(a + len) || a + len == a || len > 1e300) {
		a = rnd_in(-5, 5);
		len = rnd_in(0.1, 10);
	}
	for (i = 0; i <= p; i++) {
		U[i] = a;
		U[m - i] = a + len;
	}
	x = a;
	for (i = p + 1; i < n; i = j) {
		x += (a + len - x) * rnd_in(0.01, 0.5);
		mult = rnd_int(1, p);
		for (j = i; j < n && j < i + mult; j++)
			U[j] = x;
	}
	/* where the steps drown in rounding at a huge offset, plain knots */
	if (knots_check(n, p, U, NULL, NULL, 0) != 0) {
		for (i = p + 1; i < n; i++)
			U[i] = (double)(i - p) / (n - p);
		for (i = 0; i <= p; i++) {
			U[i] = 0;
			U[m - i] = 1;
		}
	}
}

static void
rnd_record(struct dm_record *r, const struct dm_curve *c)
{
	memset(r, 0, sizeof *r);
	r->kind = (enum dm_rec_kind)rnd_int(DM_REC_POINT, DM_REC_FORCE);
	r->t = c ? curve_tmin(c) + (curve_tmax(c) - curve_tmin(c)) * rnd() : rnd();
	if (r->kind == DM_REC_TANGENT)
		r->order = 1;
	if (r->kind == DM_REC_DERIV)
		r->order = rnd_int(0, DM_MAXDEG);
	r->x[0] = rnd_double();
	r->x[1] = rnd_double();
	r->x[2] = rnd_double();
	if (r->kind == DM_REC_DRAG) {
		r->from[0] = rnd_double();
		r->from[1] = rnd_double();
		r->from[2] = rnd_double();
	}
	if ((r->kind == DM_REC_POINT || r->kind == DM_REC_DRAG) && c && c->rational && rnd() < 0.5) {
		r->has_w = 1;
		r->w = fabs(rnd_double()) + 1e-300;
	}
}

/* A random document: loose records, then curves and surfaces with records. */
static void
rnd_doc(struct dm_doc *d)
{
	struct dm_err e;
	int i, j, k, named, nobj = rnd_int(1, 5);
	static char name[DM_MAXNAME + 1];

	memset(d, 0, sizeof *d);
	d->nloose = rnd_int(0, 3);
	d->loose = calloc((size_t)d->nloose + 1, sizeof *d->loose);
	for (j = 0; j < d->nloose; j++)
		rnd_record(&d->loose[j], NULL);
	d->obj = calloc((size_t)nobj, sizeof *d->obj);
	d->nobj = nobj;
	for (i = 0; i < nobj; i++) {
		struct dm_object *o = &d->obj[i];
		int p = rnd_int(1, 8), q = rnd_int(1, 8), rational = rnd() < 0.5;

		o->kind = rnd() < 0.7 ? DM_OBJ_CURVE : DM_OBJ_SURFACE;
		/* names: none, short, or the longest allowed */
		named = rnd_int(0, 2);
		if (named) {
			int len = named == 1 ? rnd_int(1, 12) : DM_MAXNAME;

			for (j = 0; j < len; j++)
				name[j] = "abcxyz019_-.ABC"[rnd_int(0, 14)];
			name[len] = '\0';
		}
		if (o->kind == DM_OBJ_CURVE) {
			struct dm_curve *c = &o->curve;
			int n = p + 1 + rnd_int(0, 30);

			curve_alloc(c, n, p, &e);
			c->rational = rational;
			rnd_knots(c->U, n + p, p, n);
			for (j = 0; j < n; j++) {
				for (k = 0; k < 3; k++)
					c->P[4 * j + k] = rnd_double();
				c->P[4 * j + 3] = rational ? fabs(rnd_double()) + 1e-300 : 1.0;
			}
			c->name = named ? strdup(name) : NULL;
			o->nrec = rnd_int(0, 4);
			o->rec = calloc((size_t)o->nrec + 1, sizeof *o->rec);
			for (j = 0; j < o->nrec; j++)
				rnd_record(&o->rec[j], c);
			if (rnd() < 0.4) {
				struct dm_stiffness *s = o->stiff = calloc(1, sizeof *s);

				s->alpha = fabs(rnd_double());
				s->beta = fabs(rnd_double());
				s->n = n;
				s->p = p;
				s->K = calloc((size_t)n * (size_t)(p + 1), sizeof *s->K);
				for (j = 0; j < n; j++)
					for (k = 0; k <= p && j + k < n; k++)
						s->K[j * (p + 1) + k] = rnd_double();
			}
		} else {
			struct dm_surface *s = &o->surface;
			int nu = p + 1 + rnd_int(0, 6), nv = q + 1 + rnd_int(0, 6);

			surface_alloc(s, nu, nv, p, q, &e);
			s->rational = rational;
			rnd_knots(s->U, nu + p, p, nu);
			rnd_knots(s->V, nv + q, q, nv);
			for (j = 0; j < nu * nv; j++) {
				for (k = 0; k < 3; k++)
					s->P[4 * j + k] = rnd_double();
				s->P[4 * j + 3] = rational ? fabs(rnd_double()) + 1e-300 : 1.0;
			}
			s->name = named ? strdup(name) : NULL;
		}
	}
}

static int
same_record(const struct dm_record *a, const struct dm_record *b)
{
	if (a->kind != b->kind || a->has_w != b->has_w)
		return 0;
	if (a->kind == DM_REC_DRAG)
		return same_bits(a->from, b->from, 3) && same_bits(a->x, b->x, 3) &&
		    (!a->has_w || same_bits(&a->w, &b->w, 1));
	if (a->kind == DM_REC_DERIV && a->order != b->order)
		return 0;
	if (!same_bits(&a->t, &b->t, 1))
		return 0;
	if (a->kind != DM_REC_PIN && !same_bits(a->x, b->x, 3))
		return 0;
	return !a->has_w || same_bits(&a->w, &b->w, 1);
}

/* Every number and name of a and b the same, bit for bit. */
static int
same_doc(const struct dm_doc *a, const struct dm_doc *b)
{
	int i, j;

	if (a->nobj != b->nobj || a->nloose != b->nloose)
		return 0;
	for (j = 0; j < a->nloose; j++)
		if (!same_record(&a->loose[j], &b->loose[j]))
			return 0;
	for (i = 0; i < a->nobj; i++) {
		const struct dm_object *x = &a->obj[i], *y = &b->obj[i];
		const char *nx, *ny;

		if (x->kind != y->kind || x->nrec != y->nrec || !x->stiff != !y->stiff)
			return 0;
		if (x->kind == DM_OBJ_CURVE) {
			const struct dm_curve *c = &x->curve, *d = &y->curve;

			nx = c->name;
			ny = d->name;
			if (c->n != d->n || c->p != d->p || c->rational != d->rational ||
			    !same_bits(c->U, d->U, (size_t)(c->n + c->p + 1)) ||
			    !same_bits(c->P, d->P, 4 * (size_t)c->n))
				return 0;
		} else {
			const struct dm_surface *s = &x->surface, *t = &y->surface;

			nx = s->name;
			ny = t->name;
			if (s->nu != t->nu || s->nv != t->nv || s->p != t->p || s->q != t->q ||
			    s->rational != t->rational ||
			    !same_bits(s->U, t->U, (size_t)(s->nu + s->p + 1)) ||
			    !same_bits(s->V, t->V, (size_t)(s->nv + s->q + 1)) ||
			    !same_bits(s->P, t->P, 4 * (size_t)s->nu * (size_t)s->nv))
				return 0;
		}
		if ((nx == NULL) != (ny == NULL) || (nx && strcmp(nx, ny) != 0))
			return 0;
		for (j = 0; j < x->nrec; j++)
			if (!same_record(&x->rec[j], &y->rec[j]))
				return 0;
		if (x->stiff) {
			const struct dm_stiffness *s = x->stiff, *t = y->stiff;

			if (s->n != t->n || s->p != t->p || !same_bits(&s->alpha, &t->alpha, 1) ||
			    !same_bits(&s->beta, &t->beta, 1) ||
			    !same_bits(s->K, t->K, (size_t)s->n * (size_t)(s->p + 1)))
				return 0;
		}
	}
	return 1;
}

static void
test_round_trip(void)
{
	char p1[64], p2[64];
	int t, trials = tap_full() ? 2000 : 200, bytes_ok = 1, bits_ok = 1, read_ok = 1;
	struct dm_err e;

	snprintf(p1, sizeof p1, "%s/a.dm", tmpdir);
	snprintf(p2, sizeof p2, "%s/b.dm", tmpdir);
	for (t = 0; t < trials; t++) {
		struct dm_doc a, b;
		char *s1, *s2;
		size_t n1, n2;

		rnd_doc(&a);
		if (write_doc(p1, &a) < 0 || dm_read_path(p1, &b, &e) < 0) {
			if (read_ok)
				diag("trial %d: %s:%ld: %s", t, e.file ? e.file : "?", e.line, e.msg);
			read_ok = 0;
			dm_doc_free(&a);
			continue;
		}
		if (!same_doc(&a, &b))
			bits_ok = 0;
		write_doc(p2, &b);
		s1 = slurp(p1, &n1);
		s2 = slurp(p2, &n2);
		if (s1 == NULL || s2 == NULL || n1 != n2 || memcmp(s1, s2, n1) != 0) {
			size_t k;

			for (k = 0; s1 && s2 && k < n1 && k < n2 && s1[k] == s2[k]; k++)
				;
			if (bytes_ok && s1 && s2)
				diag("trial %d: first difference at byte %zu: \"%.60s\" vs \"%.60s\"", t, k,
				    s1 + (k > 30 ? k - 30 : 0), s2 + (k > 30 ? k - 30 : 0));
			bytes_ok = 0;
		}
		free(s1);
		free(s2);
		dm_doc_free(&a);
		dm_doc_free(&b);
	}
	ok(read_ok, "round trip: %d random documents the writer wrote read back without error", trials);
	ok(bits_ok, "round trip: every double, count and name read back is the one written, bit for bit");
	ok(bytes_ok, "round trip: written, read and written again gives the same bytes");
	unlink(p1);
	unlink(p2);
}

/*
 * Numbers: num_format's text read by strtod (libc, an independent reader)
 * gives the same bits, and the text has the fewest significant digits
 * that do: printed by %.*e with one digit fewer, strtod gives another
 * double.  And num_parse agrees with strtod on the text.
 */
static void
test_numbers(void)
{
	long i, n = tap_full() ? 10000000 : 200000;
	int rt = 1, shortest = 1, parse = 1, layout = 1;
	char buf[NUM_MAXLEN + 1], alt[64];

	for (i = 0; i < n; i++) {
		double x = i < n / 2 ? rnd_bits() : rnd_double(), y, z;
		int len = num_format(buf, x), digits = 0, k;
		char *end;

		y = strtod(buf, &end);
		if (*end != '\0' || !same_bits(&x, &y, 1) || len != (int)strlen(buf)) {
			if (rt)
				diag("%.17g written as \"%s\"", x, buf);
			rt = 0;
		}
		if (num_parse(buf, (size_t)len, &z) != NUM_OK || !same_bits(&x, &z, 1))
			parse = 0;
		/*
		 * Significant digits of the text: from the first non-zero
		 * digit to the last non-zero one ("0.00123" has 3,
		 * "-50568630840728060" 16: trailing zeros of an integer
		 * only place the point).  A fraction never ends in 0.
		 */
		{
			int first = -1, last = -1, point = 0;

			for (k = 0; buf[k] && buf[k] != 'e'; k++) {
				if (buf[k] == '.')
					point = 1;
				if (buf[k] >= '1' && buf[k] <= '9') {
					if (first < 0)
						first = k;
					last = k;
				}
			}
			if (point && buf[k - 1] == '0')
				shortest = 0;
			for (k = first; first >= 0 && k <= last; k++)
				if (buf[k] >= '0' && buf[k] <= '9')
					digits++;
		}
		if (x != 0 && digits > 1) {
			snprintf(alt, sizeof alt, "%.*e", digits - 2, x);
			if (strtod(alt, NULL) == x) {
				if (shortest)
					diag("%.17g written as \"%s\", but \"%s\" also reads back", x, buf, alt);
				shortest = 0;
			}
		}
		/* the layout of dm(5): plain for -5 <= E < 17, else d.ddde+XX */
		if (x != 0) {
			int E = (int)floor(log10(fabs(x)));
			int has_e = strchr(buf, 'e') != NULL;

			/* log10 may be off by one right at powers of ten: trust strtod's */
			snprintf(alt, sizeof alt, "%.16e", x);
			E = atoi(strchr(alt, 'e') + 1);
			if (has_e != !(E >= -5 && E < 17))
				layout = 0;
		}
	}
	ok(rt, "numbers: %ld doubles written read back to the same bits by strtod", n);
	ok(shortest, "numbers: each written with the fewest significant digits that round-trip");
	ok(parse, "numbers: num_parse reads the writer's text back to the same bits");
	ok(layout, "numbers: plain decimal for -5 <= E < 17, exponent form otherwise");
	num_format(buf, -0.0);
	ok(strcmp(buf, "-0") == 0, "numbers: -0 is written \"-0\" (got \"%s\")", buf);
	num_format(buf, 1e17);
	num_format(alt, 0.00001);
	ok(strcmp(buf, "1e+17") == 0 && strcmp(alt, "0.00001") == 0,
	    "numbers: 1e17 as \"1e+17\", 1e-5 as \"0.00001\" (got \"%s\", \"%s\")", buf, alt);
	num_format(buf, 1e-6);
	num_format(alt, 0.1);
	ok(strcmp(buf, "1e-06") == 0 && strcmp(alt, "0.1") == 0,
	    "numbers: 1e-6 as \"1e-06\", 0.1 as \"0.1\" (got \"%s\", \"%s\")", buf, alt);
}

/*
 * The writer's exact text for the circle, checked by hand against dm(5):
 * twelve knots, ten on the first line; sqrt(2)/2 = 0.70710678118654757...
 * whose shortest round-trip form is 0.7071067811865476 (16 digits: 17
 * digits give ...4757, and 0.707106781186548 reads back as another double).
 */
static void
test_writer_text(void)
{
	static const char want[] =
	    "dm 1\n"
	    "curve circle\n"
	    "degree 2\n"
	    "knots 0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1\n"
	    "knots 1 1\n"
	    "cp 1 0 0 1\n"
	    "cp 1 1 0 0.7071067811865476\n"
	    "cp 0 1 0 1\n"
	    "cp -1 1 0 0.7071067811865476\n"
	    "cp -1 0 0 1\n"
	    "cp -1 -1 0 0.7071067811865476\n"
	    "cp 0 -1 0 1\n"
	    "cp 1 -1 0 0.7071067811865476\n"
	    "cp 1 0 0 1\n"
	    "end\n"
	    "point 0.5 -1 0 0 2\n"
	    "pin 0\n"
	    "tangent 0.25 -6.25 0 0\n"
	    "deriv 2 0.75 1e-07 0 3\n"
	    "drag 1 0 0 1.5 0 0\n"
	    "force 1 0 0 -1\n"
	    "stiffness\n"
	    "alpha 1\n"
	    "beta 0.001\n"
	    "band 9 2\n"
	    "row 0 1 2 3\n"
	    "row 1 1 2 3\n"
	    "row 2 1 2 3\n"
	    "row 3 1 2 3\n"
	    "row 4 1 2 3\n"
	    "row 5 1 2 3\n"
	    "row 6 1 2 3\n"
	    "row 7 1 2\n"
	    "row 8 1\n"
	    "end\n"
	    "surface\n"
	    "degree 1 1\n"
	    "size 2 2\n"
	    "uknots 0 0 1 1\n"
	    "vknots 0 0 1 1\n"
	    "cp 0 0 0\n"
	    "cp 0 1 0\n"
	    "cp 1 0 0\n"
	    "cp 1 1 1\n"
	    "end\n";
	struct dm_doc d;
	struct dm_err e;
	char path[64], *s;
	size_t n;
	int r;

	r = doc_of_text(want, &d, &e);
	if (!ok(r == 0, "the hand-written circle, records, stiffness and patch read"))
		diag("%s:%ld: %s", e.file, e.line, e.msg);
	if (r != 0)
		return;
	ok(d.nobj == 2 && d.obj[0].nrec == 6 && d.obj[0].stiff != NULL && d.obj[1].kind == DM_OBJ_SURFACE &&
	    d.obj[0].curve.rational && !d.obj[1].surface.rational && d.obj[0].curve.P[7] == sqrt(0.5) &&
	    d.obj[0].rec[3].kind == DM_REC_DERIV && d.obj[0].rec[3].order == 2 && d.obj[0].rec[3].x[0] == 1e-7 &&
	    d.obj[0].rec[0].has_w && d.obj[0].rec[0].w == 2 && d.obj[0].stiff->K[7 * 3 + 1] == 2 &&
	    d.obj[0].stiff->beta == 0.001,
	    "what was read is what the text says (0.7071067811865476 is sqrt(1/2))");
	snprintf(path, sizeof path, "%s/w.dm", tmpdir);
	write_doc(path, &d);
	s = slurp(path, &n);
	ok(s != NULL && n == strlen(want) && memcmp(s, want, n) == 0,
	    "the writer gives back exactly the hand-checked text (ten knots a line)");
	if (s && strcmp(s, want) != 0)
		diag("wrote:\n%s", s);
	free(s);
	unlink(path);
	dm_doc_free(&d);
}

/* What the reader accepts beyond what the writer writes. */
static void
test_accepts(void)
{
	struct dm_doc d;
	struct dm_err e;
	int r, good;

	r = doc_of_text("# a comment\n\n  \t\ndm 1\r\ncurve\tc1 # trailing comment\r\n"
	    "degree\t2\n  cp 0 0 0\ncp 1 1 0\ncp 2 0 0\ncp 3 0 0\nend\ndm 1\n"
	    "curve c2\ndegree 1\nknots 0 0\nknots 1\nknots 2 2\ncp 0 0 0 1\ncp 1 0 0 2\ncp 2 0 0 1\nend", &d, &e);
	good = r == 0 && d.nobj == 2;
	if (good) {
		const struct dm_curve *c = &d.obj[0].curve, *c2 = &d.obj[1].curve;

		/* no knots record: clamped uniform on [0, 1] for 4 points of degree 2 */
		good = c->n == 4 && c->p == 2 && !c->rational && strcmp(c->name, "c1") == 0 &&
		    c->U[0] == 0 && c->U[2] == 0 && c->U[3] == 0.5 && c->U[4] == 1 && c->U[6] == 1 &&
		    c->line == 5 && strcmp(c->file, "t.dm") == 0 &&
		    c2->rational && c2->n == 3 && c2->U[2] == 1 && c2->U[4] == 2 && c2->P[7] == 2 && c2->line == 13;
	} else
		diag("%s:%ld: %s", e.file, e.line, e.msg);
	ok(good, "accepted: comments, blank lines, tabs, CR LF, dm 1 twice, missing knots (clamped uniform), split knots, no final LF");
	if (r == 0)
		dm_doc_free(&d);
	r = doc_of_text("point 0.5 1 2 3\npin 0.25\ncurve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nforce 1 0 0 1\n", &d, &e);
	ok(r == 0 && d.nloose == 2 && d.nobj == 1 && d.obj[0].nrec == 1 && d.loose[1].kind == DM_REC_PIN,
	    "accepted: loose records before any object, records after a curve");
	if (r == 0)
		dm_doc_free(&d);
	r = doc_of_text("surface s\ndegree 1 2\nuknots 0 0 1 1\nvknots 0 0 0 1 1 1\ncp 0 0 0\ncp 0 1 0\ncp 0 2 0\n"
	    "cp 1 0 0\ncp 1 1 0\ncp 1 2 1\nend\n", &d, &e);
	ok(r == 0 && d.nobj == 1 && d.obj[0].surface.nu == 2 && d.obj[0].surface.nv == 3,
	    "accepted: a surface whose size comes from its knot vectors");
	if (r == 0)
		dm_doc_free(&d);
	/* numbers as strtod reads them: signs, no digits before or after the point, E */
	r = doc_of_text("curve\ndegree 1\ncp +1 .5 5.\ncp -.5e-3 1E2 0.000\nend\n", &d, &e);
	ok(r == 0 && d.obj[0].curve.P[0] == 1 && d.obj[0].curve.P[1] == 0.5 && d.obj[0].curve.P[2] == 5 &&
	    d.obj[0].curve.P[4] == -0.0005 && d.obj[0].curve.P[5] == 100 && d.obj[0].curve.P[6] == 0,
	    "accepted: numbers +1, .5, 5., -.5e-3, 1E2, 0.000");
	if (r == 0)
		dm_doc_free(&d);
	r = doc_of_text("", &d, &e);
	ok(r == 0 && d.nobj == 0, "accepted: an empty stream is an empty document");
	{
		/* a line of exactly DM_MAXLINE bytes, LF included */
		char *s = malloc(DM_MAXLINE + 2);

		memset(s, 'x', DM_MAXLINE);
		s[0] = '#';
		s[DM_MAXLINE - 1] = '\n';
		s[DM_MAXLINE] = '\0';
		r = doc_of_text(s, &d, &e);
		ok(r == 0, "accepted: a line of %d bytes, LF included", DM_MAXLINE);
		free(s);
	}
}

struct bad {
	const char *text;
	long line;
	const char *word;	/* the key word of the message */
	const char *what;
};

static const struct bad bad[] = {
	{ "dm 1\nfrob 1 2\n", 2, "unknown keyword", "unknown keyword at the top" },
	{ "curve\ndegree 1\nwibble\ncp 0 0 0\ncp 1 0 0\nend\n", 3, "wibble", "unknown keyword in a curve" },
	{ "curve\ndegree 1\nCP 0 0 0\ncp 1 0 0\nend\n", 3, "unknown keyword", "keywords are lower case" },
	{ "dm 2\n", 1, "version", "format version 2" },
	{ "curve\ndegree 2\nknots 0 0 0 1 1\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\nend\n", 1, "knots",
	  "too few knots" },
	{ "curve\ndegree 2\nknots 0 0 0 1 1 1 1\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\nend\n", 1, "knots",
	  "too many knots (too few control points for them)" },
	{ "curve\ndegree 3\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\nend\n", 1, "at least",
	  "fewer than p + 1 control points" },
	{ "curve\ndegree 1\nknots 0 0 1 0.5 1\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\nend\n", 1, "decrease",
	  "decreasing knots" },
	{ "curve\ndegree 1\nknots 0 1 1 2\ncp 0 0 0\ncp 1 0 0\nend\n", 1, "empty", "empty domain" },
	{ "curve\ndegree 1\nknots 0 0 0.5 0.5 1 1\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\ncp 3 0 0\nend\n", 1,
	  "interior", "interior knot of multiplicity p + 1" },
	{ "curve\ndegree 1\nknots 0 0 0 0.5 1\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\nend\n", 1, "multiplicity",
	  "end knot of multiplicity p + 2" },
	{ "curve\ndegree 1\ncp 0 0 0 1\ncp 1 0 0 0\nend\n", 4, "weight", "zero weight" },
	{ "curve\ndegree 1\ncp 0 0 0 -2\ncp 1 0 0 1\nend\n", 3, "weight", "negative weight" },
	{ "curve\ndegree 1\ncp 0 0 0 1\ncp 1 0 0\nend\n", 4, "numbers", "a 3-number cp after a 4-number one" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0 1\nend\n", 4, "numbers", "a 4-number cp after a 3-number one" },
	{ "curve\ndegree 1\ncp 0 0\ncp 1 0 0\nend\n", 3, "cp", "a cp of 2 numbers" },
	{ "curve\ndegree 1\ncp 0 nan 0\ncp 1 0 0\nend\n", 3, "nan", "nan" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp inf 0 0\nend\n", 4, "inf", "inf" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp -Infinity 0 0\nend\n", 4, "not a number", "-Infinity" },
	{ "curve\ndegree 1\ncp 0x1p3 0 0\ncp 1 0 0\nend\n", 3, "not a number", "a hexadecimal float" },
	{ "curve\ndegree 1\ncp 1.5x 0 0\ncp 1 0 0\nend\n", 3, "1.5x", "trailing junk" },
	{ "curve\ndegree 1\nknots 0 0 1 1e\ncp 0 0 0\ncp 1 0 0\nend\n", 3, "not a number", "an exponent without digits" },
	{ "curve\ndegree 1\ncp 1e309 0 0\ncp 1 0 0\nend\n", 3, "range", "a number that overflows" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\n", 1, "end", "a curve without end" },
	{ "curve a\ndegree 1\ncp 0 0 0\ncp 1 0 0\ncurve b\n", 5, "end", "a curve inside a curve (missing end)" },
	{ "surface\ndegree 1 1\nsize 2 2\ncp 0 0 0\ncp 0 1 0\ncp 1 0 0\ncp 1 1 0\n", 1, "end", "a surface without end" },
	{ "curve\ndegree 25\ncp 0 0 0\nend\n", 2, "degree", "degree above the limit" },
	{ "curve\ndegree 0\ncp 0 0 0\nend\n", 2, "degree", "degree 0" },
	{ "curve\ndegree 1.5\ncp 0 0 0\nend\n", 2, "degree", "a fractional degree" },
	{ "curve\ndegree 1\ndegree 1\n", 3, "degree", "two degree records" },
	{ "curve\ncp 0 0 0\ncp 1 0 0\nend\n", 1, "degree", "no degree record" },
	{ "curve\ndegree 1\nknots\ncp 0 0 0\ncp 1 0 0\nend\n", 3, "knots", "an empty knots record" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend extra\n", 5, "end", "end with a token after it" },
	{ "surface\ndegree 1 1\nsize 100000000 100000000\n", 3, "size", "a surface size that needs gigabytes" },
	{ "surface\ndegree 1 1\nsize 50000000 2\n", 3, "limit", "a surface net above DM_MAXCP" },
	{ "surface\ndegree 1 1\nsize 99999999999999999999 2\n", 3, "size", "a size that overflows a long" },
	{ "surface\ndegree 1 1\nsize 2 2\ncp 0 0 0\ncp 0 1 0\ncp 1 0 0\nend\n", 1, "cp", "a surface with too few cp records" },
	{ "surface\ndegree 1 1\nsize 2 2\ncp 0 0 0\ncp 0 1 0\ncp 1 0 0\ncp 1 1 0\ncp 2 2 2\nend\n", 8, "cp",
	  "a surface with too many cp records" },
	{ "surface\ndegree 1 1\ncp 0 0 0\ncp 0 1 0\ncp 1 0 0\ncp 1 1 0\nend\n", 1, "size",
	  "a surface with neither size nor knots" },
	{ "surface\ndegree 1 1\nsize 2 2\nuknots 0 0 0 1 1\ncp 0 0 0\ncp 0 1 0\ncp 1 0 0\ncp 1 1 0\nend\n", 1,
	  "knots", "a surface whose uknots do not match its size" },
	{ "surface\ndegree 1\n", 2, "degree", "a surface with one degree" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\npoint 1.5 0 0 0\n", 6, "outside",
	  "a point constraint outside the domain" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\npin -0.25\n", 6, "outside", "a pin outside the domain" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nforce 2 0 0 1\n", 6, "outside", "a force outside the domain" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nderiv 1 7 0 0 1\n", 6, "outside", "a deriv outside the domain" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\ntangent 1.0000001 0 0 1\n", 6, "outside",
	  "a tangent just outside the domain" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\npoint 0.5 0 0 0 1\n", 6, "non-rational",
	  "a constraint weight for a non-rational curve" },
	{ "curve\ndegree 1\ncp 0 0 0 1\ncp 1 0 0 1\nend\npoint 0.5 0 0 0 0\n", 6, "weight",
	  "a zero constraint weight" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\npoint 0.5 0 0\n", 6, "point", "a point record too short" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nderiv 25 0.5 0 0 0\n", 6, "order", "a derivative order above 24" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\ndrag 0 0 0 1 1\n", 6, "drag", "a drag record too short" },
	{ "surface\ndegree 1 1\nsize 2 2\ncp 0 0 0\ncp 0 1 0\ncp 1 0 0\ncp 1 1 0\nend\npin 0.5\n", 9, "surface",
	  "a record after a surface" },
	{ "stiffness\nalpha 1\n", 1, "curve", "a stiffness block before any curve" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nstiffness\nalpha 1\nbeta 1\nband 3 1\n", 9, "band",
	  "a band that does not match the curve" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nstiffness\nalpha -1\n", 7, "alpha", "a negative alpha" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nstiffness\nalpha 1\nbeta 1\nband 2 1\nrow 1 1\n", 10, "row",
	  "stiffness rows out of order" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nstiffness\nalpha 1\nbeta 1\nband 2 1\nrow 0 1\n", 10, "row",
	  "a stiffness row with too few numbers" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nstiffness\nalpha 1\nbeta 1\nband 2 1\nrow 0 1 2\nend\n", 6,
	  "rows", "a stiffness block missing a row" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nstiffness\nalpha 1\nband 2 1\nrow 0 1 2\nrow 1 1\nend\n", 6,
	  "beta", "a stiffness block without beta" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nstiffness\nalpha 1\nbeta 1\nband 2 1\nrow 0 1 2\nrow 1 1\n", 6,
	  "end", "a stiffness block without end" },
	{ "curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\nend\n", 6, "end", "an end outside a block" },
	{ "degree 1\n", 1, "degree", "a degree record outside a block" },
};

static void
test_errors(void)
{
	size_t i;

	for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		struct dm_doc d;
		struct dm_err e;
		int r;

		memset(&e, 0, sizeof e);
		r = doc_of_text(bad[i].text, &d, &e);
		if (!ok(r == -1 && e.line == bad[i].line && e.file != NULL && strcmp(e.file, "t.dm") == 0 &&
		    strstr(e.msg, bad[i].word) != NULL && d.nobj == 0 && d.obj == NULL,
		    "error: %s -> t.dm:%ld: ...%s... (got %d, %s:%ld: %s)", bad[i].what, bad[i].line, bad[i].word,
		    r, e.file ? e.file : "(null)", e.line, e.msg))
			continue;
	}
}

/* Errors that need a text built in code: long lines, NUL bytes, long names. */
static void
test_errors_built(void)
{
	struct dm_doc d;
	struct dm_err e;
	char *s = malloc(2 * DM_MAXLINE + 64);
	size_t n;
	FILE *f;
	int r;

	/* DM_MAXLINE + 1 bytes with the LF, on line 3 */
	strcpy(s, "dm 1\n# x\n");
	n = strlen(s);
	memset(s + n, 'x', DM_MAXLINE);
	s[n] = '#';
	s[n + DM_MAXLINE] = '\n';
	s[n + DM_MAXLINE + 1] = '\0';
	memset(&e, 0, sizeof e);
	r = doc_of_text(s, &d, &e);
	ok(r == -1 && e.line == 3 && strstr(e.msg, "long") != NULL,
	    "error: a line of %d bytes -> line 3, \"long\" (got %d, %ld: %s)", DM_MAXLINE + 1, r, e.line, e.msg);
	/* the same without a final LF, and far longer */
	memset(s + n, '1', 2 * DM_MAXLINE);
	s[n + 2 * DM_MAXLINE] = '\0';
	memset(&e, 0, sizeof e);
	r = doc_of_text(s, &d, &e);
	ok(r == -1 && e.line == 3 && strstr(e.msg, "long") != NULL,
	    "error: an over-long last line without LF -> line 3 (got %d, %ld: %s)", r, e.line, e.msg);
	/* a NUL byte on line 2 */
	memcpy(s, "dm 1\ncurve\0x\n", 13);
	f = fmemopen(s, 13, "r");
	memset(&e, 0, sizeof e);
	r = dm_read(f, "t.dm", &d, &e);
	fclose(f);
	ok(r == -1 && e.line == 2 && strstr(e.msg, "NUL") != NULL, "error: a NUL byte -> line 2 (got %d, %ld: %s)",
	    r, e.line, e.msg);
	/* a name of DM_MAXNAME + 1 bytes */
	strcpy(s, "dm 1\ncurve ");
	n = strlen(s);
	memset(s + n, 'n', DM_MAXNAME + 1);
	strcpy(s + n + DM_MAXNAME + 1, "\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\n");
	memset(&e, 0, sizeof e);
	r = doc_of_text(s, &d, &e);
	ok(r == -1 && e.line == 2 && strstr(e.msg, "name") != NULL,
	    "error: a name of %d bytes -> line 2 (got %d, %ld: %s)", DM_MAXNAME + 1, r, e.line, e.msg);
	s[n + DM_MAXNAME] = '\n';
	memmove(s + n + DM_MAXNAME + 1, s + n + DM_MAXNAME + 2, strlen(s + n + DM_MAXNAME + 2) + 1);
	r = doc_of_text(s, &d, &e);
	ok(r == 0 && d.nobj == 1 && strlen(d.obj[0].curve.name) == DM_MAXNAME,
	    "accepted: a name of %d bytes", DM_MAXNAME);
	if (r == 0)
		dm_doc_free(&d);
	free(s);
	/* a file that is not there: file named, no line */
	memset(&e, 0, sizeof e);
	r = dm_read_path("/nonexistent/x.dm", &d, &e);
	ok(r == -1 && e.file != NULL && strcmp(e.file, "/nonexistent/x.dm") == 0 && e.line == 0,
	    "error: a missing file names the file (got %d, %s: %s)", r, e.file ? e.file : "(null)", e.msg);
}

/* dm_record_check directly: the domain is closed, drag has no parameter. */
static void
test_record_check(void)
{
	struct dm_doc d;
	struct dm_err e;
	struct dm_record r;
	const struct dm_curve *c;

	if (doc_of_text("curve\ndegree 2\nknots -1 -1 -1 3 3 3\ncp 0 0 0 1\ncp 1 1 0 2\ncp 2 0 0 1\nend\n", &d, &e) != 0) {
		ok(0, "record check: the curve reads (%s)", e.msg);
		return;
	}
	c = &d.obj[0].curve;
	memset(&r, 0, sizeof r);
	r.kind = DM_REC_POINT;
	r.file = "c.dm";
	r.line = 12;
	r.t = -1;
	ok(dm_record_check(&r, c, &e) == 0, "record check: T at the start of [-1, 3] is inside");
	r.t = 3;
	ok(dm_record_check(&r, c, &e) == 0, "record check: T at the end is inside");
	r.t = 3 + 4 * DBL_EPSILON;
	memset(&e, 0, sizeof e);
	ok(dm_record_check(&r, c, &e) == -1 && e.line == 12 && strcmp(e.file, "c.dm") == 0 &&
	    strstr(e.msg, "outside") != NULL, "record check: T two ulps past the end is outside, at the record's line (%s)",
	    e.msg);
	r.kind = DM_REC_DRAG;
	r.t = 100;
	ok(dm_record_check(&r, c, &e) == 0, "record check: a drag has no parameter to check");
	r.kind = DM_REC_POINT;
	r.t = 1;
	r.has_w = 1;
	r.w = 2;
	ok(dm_record_check(&r, c, &e) == 0, "record check: a weight on a rational curve is fine");
	dm_doc_free(&d);
}

/* dm_read_params: dmeval -f's parameter files. */
static void
test_params(void)
{
	char path[64];
	double *v = NULL;
	long *ln = NULL, n = 0;
	struct dm_err e;
	FILE *f;
	int r;

	snprintf(path, sizeof path, "%s/p.txt", tmpdir);
	f = fopen(path, "w");
	fputs("# parameters\n0.5\n\n  0.25 # a quarter\r\n1e-3\n", f);
	fclose(f);
	r = dm_read_params(path, 1, &v, &ln, &n, &e);
	ok(r == 0 && n == 3 && v[0] == 0.5 && v[1] == 0.25 && v[2] == 0.001 && ln[0] == 2 && ln[1] == 4 &&
	    ln[2] == 5, "params: one per line, comments, blank lines, CR LF, and each value's line");
	free(v);
	free(ln);
	f = fopen(path, "w");
	fputs("0.5 0.5\n0.1 0.2\n0.3\n", f);
	fclose(f);
	r = dm_read_params(path, 2, &v, &ln, &n, &e);
	ok(r == -1 && e.line == 3 && strcmp(e.file, path) == 0, "params: U V per line, a line of one number is line 3 (%ld: %s)",
	    e.line, e.msg);
	f = fopen(path, "w");
	fputs("0.5\n0.1x\n", f);
	fclose(f);
	r = dm_read_params(path, 1, &v, &ln, &n, &e);
	ok(r == -1 && e.line == 2 && strstr(e.msg, "0.1x") != NULL, "params: trailing junk on line 2 (%ld: %s)",
	    e.line, e.msg);
	f = fopen(path, "w");
	fputs("nan\n", f);
	fclose(f);
	r = dm_read_params(path, 1, &v, &ln, &n, &e);
	ok(r == -1 && e.line == 1, "params: nan is an error (%ld: %s)", e.line, e.msg);
	unlink(path);
}

/*
 * Blocks large enough for the reader's one-step reservation (from 2^14
 * control points): a curve of minimal records ("cp 1 2 3", the bound
 * the reservation assumes), a surface with a size record, one with knot
 * vectors only, a small curve between them, a rational curve in CRLF
 * lines; read from a regular file (the reservation from its size) and
 * from a stream of unknown size (doubling), both the values written.
 */
static void
test_large_blocks(void)
{
	static const int ncp[] = { 40000, 30000, 20000, 5, 25000 };
	char path[64];
	FILE *f;
	struct dm_doc a, b;
	struct dm_err e;
	char *text;
	size_t len;
	int k, i, good = 1, rd = 0;

	snprintf(path, sizeof path, "%s/big.dm", tmpdir);
	if ((f = fopen(path, "w")) == NULL) {
		ok(0, "large blocks: cannot write %s", path);
		return;
	}
	for (k = 0; k < 5; k++) {
		if (k == 1)
			fprintf(f, "surface\ndegree 3 2\nsize 200 150\n");
		else if (k == 2) {
			fprintf(f, "surface s2\ndegree 1 1\nuknots");
			for (i = 0; i <= 201; i++)
				fprintf(f, " %d", i < 1 ? 0 : i > 200 ? 200 : i);
			fprintf(f, "\nvknots");
			for (i = 0; i <= 101; i++)
				fprintf(f, " %d", i < 1 ? 0 : i > 100 ? 100 : i);
			fprintf(f, "\n");
		} else
			fprintf(f, "curve c%d\ndegree 3\n", k);
		for (i = 0; i < ncp[k]; i++) {
			if (k == 0)
				fprintf(f, "cp %d %d %d\n", i % 10, i / 10 % 10, i / 100 % 10);
			else if (k == 4)
				fprintf(f, "cp %d.5 -%d 0.25 %d\r\n", i, i, 1 + i % 3);
			else
				fprintf(f, "cp %d %d.125 %d\n", i, i % 77, k);
		}
		fprintf(f, "end\n");
	}
	if (fclose(f) != 0 || (text = slurp(path, &len)) == NULL) {
		ok(0, "large blocks: cannot write %s", path);
		return;
	}
	if (dm_read_path(path, &a, &e) == 0) {
		rd++;
		if (doc_of_text(text, &b, NULL) == 0) {
			rd++;
			good = a.nobj == 5 && same_doc(&a, &b);
			for (k = 0; good && k < 5; k++) {
				const double *P = a.obj[k].kind == DM_OBJ_CURVE ? a.obj[k].curve.P :
				    a.obj[k].surface.P;
				for (i = 0; i < ncp[k]; i++) {
					const double *q = P + 4 * i;
					if (k == 0)
						good &= q[0] == i % 10 && q[1] == i / 10 % 10 &&
						    q[2] == i / 100 % 10 && q[3] == 1;
					else if (k == 4)
						good &= q[0] == i + 0.5 && q[1] == -i && q[2] == 0.25 &&
						    q[3] == 1 + i % 3;
					else
						good &= q[0] == i && q[1] == i % 77 + 0.125 && q[2] == k &&
						    q[3] == 1;
				}
			}
			dm_doc_free(&b);
		}
		dm_doc_free(&a);
	} else
		diag("%s:%ld: %s", e.file ? e.file : "?", e.line, e.msg);
	ok(rd == 2 && good, "large blocks: every control point, from a file and from a stream");
	free(text);
	remove(path);
}

int
main(void)
{
	if (mkdtemp(tmpdir) == NULL) {
		perror("mkdtemp");
		return 1;
	}
	test_writer_text();
	test_accepts();
	test_errors();
	test_errors_built();
	test_record_check();
	test_params();
	test_numbers();
	test_round_trip();
	test_large_blocks();
	rmdir(tmpdir);
	return tap_done("test_format");
}
