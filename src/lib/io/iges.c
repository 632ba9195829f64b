/*
 * iges.c - the IGES writer: a document's curves and surfaces as entities
 * 126 and 128 of an IGES 5.3 file and the reader.
 *
 * The Directory comes before the Parameter data it points into, so the
 * parameter data is laid out twice by the same code: a counting pass
 * that gives each entity its first line and its line count, then the
 * real pass.  Numbers are dm's shortest round-trip text with a decimal
 * point and an upper-case exponent, as IGES's real constants have them
 * ("1." "2.5E-07").
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "basis.h"
#include "dmlimits.h"
#include "iges.h"
#include "num.h"

/* A section being written: 80-column lines, data in the first width. */
struct sect {
	struct dm_out *o;	/* NULL: the lines are counted only */
	int letter;		/* 'S', 'G', 'P' */
	int width;		/* 72, or 64 for 'P' */
	long seq;		/* lines ended so far */
	long de;		/* 'P': the entity's directory line */
	char buf[81];
	int col;
};

/* What dm says of an object that the Directory and the PROP flags need. */
struct ent {
	int type, form;		/* 126, 128 or 406 (form 15) */
	const struct dm_object *ob;
	long first, count;	/* its parameter lines */
	long name_de;		/* 0, or the directory line of its 406 */
	int planar, closed, uclosed, vclosed, polynomial;
	double normal[3];
	char label[9];
};

static const struct {
	const char *arg, *name;
	int flag;
} units[IGES_NUNIT] = {
	{ "mm", "MM", 2 }, { "cm", "CM", 10 }, { "m", "M", 6 }, { "in", "INCH", 1 }
};

int
iges_unit_parse(const char *s)
{
	int k;

	for (k = 0; k < IGES_NUNIT; k++)
		if (strcmp(s, units[k].arg) == 0)
			return k;
	return -1;
}

static void
end_line(struct sect *s)
{
	char tail[17];

	s->seq++;
	if (s->o == NULL) {
		s->col = 0;
		return;
	}
	memset(s->buf + s->col, ' ', (size_t)(72 - s->col));
	if (s->letter == 'P')
		snprintf(s->buf + 64, 9, "%8ld", s->de);
	snprintf(tail, sizeof tail, "%c%7ld\n", s->letter, s->seq);
	memcpy(s->buf + 72, tail, 9);
	out_bytes(s->o, s->buf, 81);
	s->col = 0;
}

/* A token (with its delimiter), never split: on the next line if need be. */
static void
put(struct sect *s, const char *t, size_t n)
{
	if (s->col + (int)n > s->width)
		end_line(s);
	if (s->o != NULL)
		memcpy(s->buf + s->col, t, n);
	s->col += (int)n;
}

/* A string as a Hollerith constant "nH...", then delim; split if long. */
static void
put_string(struct sect *s, const char *str, int delim)
{
	char head[24];
	size_t n = strlen(str), k;
	int room;

	snprintf(head, sizeof head, "%zuH", n);
	/* split only what a line of its own cannot hold */
	if (s->col + (int)(strlen(head) + n + 1) > s->width &&
	    strlen(head) + n + 1 <= (size_t)s->width)
		end_line(s);
	put(s, head, strlen(head));
	while (n > 0) {
		if (s->col == s->width)
			end_line(s);
		room = s->width - s->col;
		k = n < (size_t)room ? n : (size_t)room;
		if (s->o != NULL)
			memcpy(s->buf + s->col, str, k);
		s->col += (int)k;
		str += k;
		n -= k;
	}
	head[0] = (char)delim;
	put(s, head, 1);
}

/* x as an IGES real: num_format's digits, a point, 'E' for 'e'. */
static void
put_num(struct sect *s, double x, int delim)
{
	char t[NUM_MAXLEN + 4], *e;
	int n = num_format(t, x);

	if (strchr(t, '.') == NULL) {
		e = strchr(t, 'e');
		if (e == NULL)
			e = t + n;
		memmove(e + 1, e, (size_t)(t + n - e) + 1);
		*e = '.';
		n++;
	}
	if ((e = strchr(t, 'e')) != NULL)
		*e = 'E';
	t[n++] = (char)delim;
	put(s, t, (size_t)n);
}

static void
put_int(struct sect *s, long v, int delim)
{
	char t[24];
	int n = snprintf(t, sizeof t, "%ld%c", v, delim);

	put(s, t, (size_t)n);
}

static void
put_nums(struct sect *s, const double *x, size_t n, size_t stride)
{
	size_t i;

	for (i = 0; i < n; i++)
		put_num(s, x[i * stride], ',');
}

/* ---- the PROP flags ---- */

/* The largest extent of n points (4 numbers apart) in any axis. */
static double
extent(const double *P, size_t n)
{
	double lo, hi, size = 0;
	size_t i;
	int k;

	for (k = 0; k < 3; k++) {
		lo = hi = P[k];
		for (i = 1; i < n; i++) {
			lo = fmin(lo, P[4 * i + k]);
			hi = fmax(hi, P[4 * i + k]);
		}
		size = fmax(size, hi - lo);
	}
	return size;
}

static double
dist(const double *a, const double *b)
{
	return hypot(hypot(a[0] - b[0], a[1] - b[1]), a[2] - b[2]);
}

/*
 * Whether the control points lie in a plane to 1e-12 of their extent
 * (then so does the curve, in their convex hull), and its unit normal,
 * largest component positive: across the point farthest from the first
 * and the one farthest from that line.  Points on a line lie in the
 * plane normal to the coordinate axis least along it, made
 * perpendicular; points all alike in the plane z = const.
 */
static int
plane(const double *P, int n, double nrm[3])
{
	double u[3], v[3], d, best = 0, eps = 1e-12 * extent(P, (size_t)n), len;
	int i, k, far = 0, big;

	for (i = 1; i < n; i++)
		if ((d = dist(P + 4 * i, P)) > best) {
			best = d;
			far = i;
		}
	nrm[0] = nrm[1] = 0;
	nrm[2] = 1;
	if (far == 0)
		return 1;
	for (k = 0; k < 3; k++)
		u[k] = (P[4 * far + k] - P[k]) / best;
	best = 0;
	for (i = 1; i < n; i++) {
		for (k = 0; k < 3; k++)
			v[k] = P[4 * i + k] - P[k];
		d = v[0] * u[0] + v[1] * u[1] + v[2] * u[2];
		for (k = 0; k < 3; k++)
			v[k] -= d * u[k];
		if ((d = hypot(hypot(v[0], v[1]), v[2])) > best) {
			best = d;
			nrm[0] = u[1] * v[2] - u[2] * v[1];
			nrm[1] = u[2] * v[0] - u[0] * v[2];
			nrm[2] = u[0] * v[1] - u[1] * v[0];
		}
	}
	if (best <= eps) {
		for (big = 0, k = 1; k < 3; k++)
			if (fabs(u[k]) <= fabs(u[big]))
				big = k;
		for (k = 0; k < 3; k++)
			nrm[k] = (k == big) - u[big] * u[k];
	}
	len = hypot(hypot(nrm[0], nrm[1]), nrm[2]);
	for (big = 0, k = 0; k < 3; k++) {
		nrm[k] /= len;
		if (fabs(nrm[k]) > fabs(nrm[big]))
			big = k;
	}
	if (nrm[big] < 0)
		for (k = 0; k < 3; k++)
			nrm[k] = -nrm[k];
	for (k = 0; k < 3; k++)
		if (nrm[k] == 0)
			nrm[k] = 0;	/* no -0 */
	for (i = 0; i < n; i++) {
		for (d = 0, k = 0; k < 3; k++)
			d += (P[4 * i + k] - P[k]) * nrm[k];
		if (fabs(d) > eps)
			return 0;
	}
	return 1;
}

/* All n weights (4 numbers apart) equal: IGES's "polynomial". */
static int
polynomial(const double *P, size_t n)
{
	size_t i;

	for (i = 1; i < n; i++)
		if (P[4 * i + 3] != P[3])
			return 0;
	return 1;
}

/*
 * The point of net column j (nodes P + j sj + i si, i < n, a curve of
 * degree p on knots U) at the domain's start (end 0) or end (end 1), in
 * homogeneous form x w, y w, z w, w.  O(p).
 */
static void
column_end(const double *P, int n, size_t si, size_t sj, int j, int p,
    const double *U, int end, double h[4])
{
	double N[DM_MAXDEG + 1], u = end ? U[n] : U[p];
	int s = find_span(n, p, u, U), i, k;
	const double *q;

	basis_funs(s, u, p, U, N);
	memset(h, 0, 4 * sizeof *h);
	for (i = 0; i <= p; i++) {
		q = P + (size_t)(s - p + i) * si + (size_t)j * sj;
		for (k = 0; k < 3; k++)
			h[k] += N[i] * q[3] * q[k];
		h[3] += N[i] * q[3];
	}
}

/*
 * Whether the surface is closed in the direction of the net's index i (n
 * of them, si apart; m columns sj apart): the boundary curves at its two
 * ends have the same Cartesian control points to eps and proportional
 * weights (to 1e-12), and so are the same curve.  O(m p).
 */
static int
closed_dir(const double *P, int n, int m, size_t si, size_t sj, int p,
    const double *U, double eps)
{
	double a[4], b[4], ratio = 0;
	int j, k;

	for (j = 0; j < m; j++) {
		column_end(P, n, si, sj, j, p, U, 0, a);
		column_end(P, n, si, sj, j, p, U, 1, b);
		for (k = 0; k < 3; k++)
			if (!(fabs(a[k] / a[3] - b[k] / b[3]) <= eps))
				return 0;
		if (j == 0)
			ratio = a[3] / b[3];
		else if (!(fabs(a[3] / b[3] - ratio) <= 1e-12 * ratio))
			return 0;
	}
	return 1;
}

/* The flags of ob's entity (126 or 128), PROP1-PROP5 of its parameters. */
static void
set_props(struct ent *t, const struct dm_object *ob)
{
	size_t n;
	const double *P = dm_obj_points(ob, &n);
	double eps = 1e-12 * extent(P, n), a[3], b[3];
	const struct dm_curve *c = &ob->curve;
	const struct dm_surface *s = &ob->surface;

	t->polynomial = polynomial(P, n);
	if (ob->kind == DM_OBJ_CURVE) {
		t->type = 126;
		t->planar = plane(P, c->n, t->normal);
		curve_point(c, curve_tmin(c), a);
		curve_point(c, curve_tmax(c), b);
		t->closed = dist(a, b) <= eps;
	} else {
		t->type = 128;
		t->uclosed = closed_dir(P, s->nu, s->nv, 4 * (size_t)s->nv, 4, s->p, s->U, eps);
		t->vclosed = closed_dir(P, s->nv, s->nu, 4, 4 * (size_t)s->nv, s->q, s->V, eps);
	}
}

/* A name as IGES text: bytes other than printable ASCII become '_'. */
static void
ascii_name(const char *name, char *out, size_t size)
{
	size_t i;

	for (i = 0; name[i] != '\0' && i + 1 < size; i++)
		out[i] = name[i] > ' ' && name[i] < 0x7f ? name[i] : '_';
	out[i] = '\0';
}

/* n points (x y z of 4 numbers each), net index i fastest: j outer. */
static void
put_points(struct sect *s, const double *P, size_t ni, size_t nj, size_t si, size_t sj)
{
	size_t i, j;
	int k;

	for (j = 0; j < nj; j++)
		for (i = 0; i < ni; i++)
			for (k = 0; k < 3; k++)
				put_num(s, P[4 * (i * si + j * sj) + (size_t)k], ',');
}

static void
put_weights(struct sect *s, const double *P, size_t ni, size_t nj, size_t si, size_t sj)
{
	size_t i, j;

	for (j = 0; j < nj; j++)
		for (i = 0; i < ni; i++)
			put_num(s, P[4 * (i * si + j * sj) + 3], ',');
}

/*
 * The last parameter, x, and the end of the entity's parameters: the
 * pointer to its name property (no associativity, one property) if any.
 */
static void
put_last(struct sect *s, const struct ent *t, double x)
{
	if (t->name_de == 0) {
		put_num(s, x, ';');
		return;
	}
	put_num(s, x, ',');
	put_int(s, 0, ',');
	put_int(s, 1, ',');
	put_int(s, t->name_de, ';');
}

/* Entity 126: K M PROP1-4, knots, weights, points, V0 V1, normal. */
static void
put_126(struct sect *s, const struct ent *t)
{
	const struct dm_curve *c = &t->ob->curve;
	size_t n = (size_t)c->n;

	put_int(s, 126, ',');
	put_int(s, c->n - 1, ',');
	put_int(s, c->p, ',');
	put_int(s, t->planar, ',');
	put_int(s, t->closed, ',');
	put_int(s, t->polynomial, ',');
	put_int(s, 0, ',');
	put_nums(s, c->U, n + (size_t)c->p + 1, 1);
	put_weights(s, c->P, n, 1, 1, 0);
	put_points(s, c->P, n, 1, 1, 0);
	put_num(s, curve_tmin(c), ',');
	put_num(s, curve_tmax(c), ',');
	put_nums(s, t->normal, 2, 1);
	put_last(s, t, t->normal[2]);
}

/*
 * Entity 128: K1 K2 M1 M2 PROP1-5, the u then v knots, weights, points
 * (IGES's first index, u, fastest: dm's net is v fastest), U0 U1 V0 V1.
 */
static void
put_128(struct sect *s, const struct ent *t)
{
	const struct dm_surface *f = &t->ob->surface;
	size_t nu = (size_t)f->nu, nv = (size_t)f->nv;

	put_int(s, 128, ',');
	put_int(s, f->nu - 1, ',');
	put_int(s, f->nv - 1, ',');
	put_int(s, f->p, ',');
	put_int(s, f->q, ',');
	put_int(s, t->uclosed, ',');
	put_int(s, t->vclosed, ',');
	put_int(s, t->polynomial, ',');
	put_int(s, 0, ',');
	put_int(s, 0, ',');
	put_nums(s, f->U, nu + (size_t)f->p + 1, 1);
	put_nums(s, f->V, nv + (size_t)f->q + 1, 1);
	put_weights(s, f->P, nu, nv, nv, 1);
	put_points(s, f->P, nu, nv, nv, 1);
	put_num(s, surface_umin(f), ',');
	put_num(s, surface_umax(f), ',');
	put_num(s, surface_vmin(f), ',');
	put_last(s, t, surface_vmax(f));
}

/* Entity 406 form 15, the name property: NP = 1, the name. */
static void
put_406(struct sect *s, const struct ent *t)
{
	char name[DM_MAXNAME + 1];

	ascii_name(t->ob->head.name, name, sizeof name);
	put_int(s, 406, ',');
	put_int(s, 1, ',');
	put_string(s, name, ';');
}

static void
put_entity(struct sect *s, const struct ent *t)
{
	if (t->type == 126)
		put_126(s, t);
	else if (t->type == 128)
		put_128(s, t);
	else
		put_406(s, t);
	if (s->col > 0)
		end_line(s);
}

/* ---- the sections ---- */

/* The entities of doc: each object's, then its name's.  -1: no memory. */
static int
entities(const struct dm_doc *doc, struct ent **tp, int *np, struct dm_err *e)
{
	struct ent *t;
	int i, n = 0;

	*tp = t = calloc(2 * (size_t)doc->nobj + 1, sizeof *t);
	if (t == NULL)
		return dm_errc(e, DM_ENOMEM, doc->file, 0, "out of memory");
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];

		t[n].ob = ob;
		set_props(&t[n], ob);
		if (ob->head.name != NULL) {
			ascii_name(ob->head.name, t[n].label, sizeof t[n].label);
			t[n].name_de = 2 * (long)n + 3;
			t[n + 1].type = 406;
			t[n + 1].form = 15;
			t[n + 1].ob = ob;
			n++;
		}
		n++;
	}
	*np = n;
	return 0;
}

/* The counting pass: each entity's parameter lines. */
static int
layout(struct ent *t, int n, const char *file, struct dm_err *e)
{
	struct sect s = { NULL, 'P', 64, 0, 0, "", 0 };
	int i;

	if (2 * (long)n > IGES_MAXSEQ)
		return dm_errc(e, DM_ELIMIT, file, 0,
		    "%d entities need more than %ld directory lines", n, IGES_MAXSEQ);
	for (i = 0; i < n; i++) {
		t[i].first = s.seq + 1;
		put_entity(&s, &t[i]);
		t[i].count = s.seq - t[i].first + 1;
		if (s.seq > IGES_MAXSEQ)
			return dm_errc(e, DM_ELIMIT, file, t[i].ob->head.line,
			    "the parameter data needs more than %ld lines", IGES_MAXSEQ);
	}
	return 0;
}

static void
start_section(struct sect *s)
{
	static const char *text[] = {
		"dm(5) curves and surfaces as IGES 5.3 rational B-splines:",
		"curves entity 126, surfaces entity 128, names entity 406 form 15.",
	};
	size_t k;

	for (k = 0; k < sizeof text / sizeof *text; k++) {
		put(s, text[k], strlen(text[k]));
		end_line(s);
	}
}

/* "YYYYMMDD.HHNNSS" of t seconds since 1970 UTC (the caller keeps t
 * within years 1970 to 9999). */
static void
date_text(long long t, char out[16])
{
	struct tm tm;
	time_t tt = (time_t)t;
	char s[64];

	if (gmtime_r(&tt, &tm) == NULL)
		memset(&tm, 0, sizeof tm);
	snprintf(s, sizeof s, "%04d%02d%02d.%02d%02d%02d", tm.tm_year + 1900,
	    tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec);
	memcpy(out, s, 15);
	out[15] = '\0';
}

/* The largest |coordinate| of a control point of doc. */
static double
max_coord(const struct dm_doc *doc)
{
	double m = 0;
	const double *P;
	size_t i, n;
	int j, k;

	for (j = 0; j < doc->nobj; j++) {
		P = dm_obj_points(&doc->obj[j], &n);
		for (i = 0; i < n; i++)
			for (k = 0; k < 3; k++)
				m = fmax(m, fabs(P[4 * i + (size_t)k]));
	}
	return m;
}

/*
 * The 26 parameters: delimiters; sender's product, file name, system,
 * preprocessor; the integer and floating-point ranges of the sending
 * system (32-bit integers, IEEE single and double); the receiver's
 * product; scale, units flag and name; line weights; date; resolution;
 * maximum coordinate; author and organisation (dm knows neither: left
 * empty); version 11 (5.3); no drafting standard; model date; no
 * application protocol (empty).
 */
static void
global_section(struct sect *s, const struct dm_doc *doc, const struct iges_opts *opt)
{
	char date[16];
	double big = max_coord(doc);

	date_text(opt->date, date);
	put_string(s, ",", ',');
	put_string(s, ";", ',');
	put_string(s, opt->product, ',');
	put_string(s, opt->file, ',');
	put_string(s, "dm", ',');
	put_string(s, "dmiges", ',');
	put_int(s, 32, ',');
	put_int(s, 38, ',');
	put_int(s, 6, ',');
	put_int(s, 308, ',');
	put_int(s, 15, ',');
	put_string(s, opt->product, ',');
	put_num(s, 1, ',');
	put_int(s, units[opt->unit].flag, ',');
	put_string(s, units[opt->unit].name, ',');
	put_int(s, 1, ',');
	put_num(s, 0.01, ',');
	put_string(s, date, ',');
	put_num(s, big > 0 ? 1e-10 * big : 1e-10, ',');
	put_num(s, big, ',');
	put(s, ",", 1);
	put(s, ",", 1);
	put_int(s, 11, ',');
	put_int(s, 0, ',');
	put_string(s, date, ',');
	put(s, ";", 1);
	end_line(s);
}

/* An 8-column field, the number right-justified. */
static void
field(char *at, long v)
{
	char t[24];

	snprintf(t, sizeof t, "%8ld", v);
	memcpy(at, t, 8);
}

/* The two lines of each entity, all 20 fields (the reserved ones blank). */
static void
directory(struct dm_out *o, const struct ent *t, int n)
{
	char l[120];
	size_t len;
	long seq;
	int i, k;

	for (i = 0; i < n; i++) {
		seq = 2 * (long)i + 1;
		memset(l, ' ', sizeof l);
		field(l, t[i].type);
		field(l + 8, t[i].first);
		for (k = 2; k < 8; k++)
			field(l + 8 * k, 0);
		memcpy(l + 64, t[i].type == 406 ? "00000200" : "00000000", 8);
		snprintf(l + 72, 40, "D%7ld\n", seq);
		out_bytes(o, l, 81);
		memset(l, ' ', sizeof l);
		field(l, t[i].type);
		field(l + 8, 0);
		field(l + 16, 0);
		field(l + 24, t[i].count);
		field(l + 32, t[i].form);
		len = strlen(t[i].label);
		memcpy(l + 64 - len, t[i].label, len);
		field(l + 64, 0);
		snprintf(l + 72, 40, "D%7ld\n", seq + 1);
		out_bytes(o, l, 81);
	}
}

int
iges_write(struct dm_out *o, const struct dm_doc *doc, const struct iges_opts *opt,
    struct dm_err *e)
{
	struct sect s = { o, 'S', 72, 0, 0, "", 0 }, g = { o, 'G', 72, 0, 0, "", 0 };
	struct sect p = { o, 'P', 64, 0, 0, "", 0 };
	struct ent *t;
	char tl[160];
	int i, n = 0;

	if (entities(doc, &t, &n, e) < 0)
		return -1;
	if (layout(t, n, doc->file, e) < 0) {
		free(t);
		return -1;
	}
	start_section(&s);
	global_section(&g, doc, opt);
	directory(o, t, n);
	for (i = 0; i < n; i++) {
		p.de = 2 * (long)i + 1;
		put_entity(&p, &t[i]);
	}
	snprintf(tl, sizeof tl, "S%7ldG%7ldD%7ldP%7ld%40sT%7ld\n", s.seq, g.seq,
	    2 * (long)n, p.seq, "", 1L);
	out_bytes(o, tl, 81);
	free(t);
	return 0;
}
