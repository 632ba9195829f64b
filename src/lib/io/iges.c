/*
 * iges.c - IGES 5.3 files: the writer (a document's curves and surfaces
 * as entities 126 and 128) and the reader.
 *
 * Writer: the Directory comes before the Parameter data it points into,
 * so the parameter data is laid out twice by the same code, a counting
 * pass that gives each entity its first line and its line count, then
 * the real pass.  Numbers are dm's shortest round-trip text with a
 * decimal point and an upper-case exponent, as IGES's real constants
 * have them ("1." "2.5E-07").
 *
 * Reader: one pass over the lines.  The Directory is kept (it is small);
 * the Parameter data streams, a line at a time through a tokenizer that
 * carries a Hollerith string across lines, and each entity is converted
 * when its last line is read, so only the entity being read is held.
 * What depends on other entities (matrices, names, the directory's
 * order) is settled after the Terminate line.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "basis.h"
#include "dmlimits.h"
#include "iges.h"
#include "knot.h"
#include "mem.h"
#include "num.h"
#include "shape.h"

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

/* The Global section's units flag and name (parameters 14, 15) of each cad_unit. */
static const struct {
	const char *name;
	int flag;
} units[CAD_NUNIT] = {
	{ "MM", 2 }, { "CM", 10 }, { "M", 6 }, { "INCH", 1 }
};

/*
 * v as printf's "%*ld" writes it, width w, into t (room for w + 21
 * bytes, NUL-terminated); returns the length.  Every line ends in two
 * such fields: printf for them was a fifth of dmiges's time.
 */
static int
padded(char *t, int w, long v)
{
	char d[NUM_MAXLONG];
	int n = num_format_long(d, v), pad = n < w ? w - n : 0;

	memset(t, ' ', (size_t)pad);
	memcpy(t + pad, d, (size_t)n + 1);
	return pad + n;
}

static void
end_line(struct sect *s)
{
	char tail[40], f[40];

	s->seq++;
	if (s->o == NULL) {
		s->col = 0;
		return;
	}
	memset(s->buf + s->col, ' ', (size_t)(72 - s->col));
	/* as snprintf(buf + 64, 9, "%8ld") and "%c%7ld\n" cut to 9 would */
	if (s->letter == 'P') {
		padded(f, 8, s->de);
		memcpy(s->buf + 64, f, 8);
		s->buf[72] = '\0';
	}
	tail[0] = (char)s->letter;
	tail[padded(tail + 1, 7, s->seq) + 1] = '\n';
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

/*
 * x as an IGES real: num_format's digits, a point, 'E' for 'e'.  The
 * counting pass needs only its length (num_format_len: the digits found,
 * not written), every number being formatted again when written.
 */
static void
put_num(struct sect *s, double x, int delim)
{
	char t[NUM_MAXLEN + 4];
	int n, point;

	if (s->o == NULL) {
		n = num_format_len(x, &point);
		put(s, NULL, (size_t)n + !point + 1);
		return;
	}
	n = num_format_real(t, x);
	t[n++] = (char)delim;
	put(s, t, (size_t)n);
}

static void
put_int(struct sect *s, long v, int delim)
{
	char t[NUM_MAXLONG + 1];
	int n = num_format_long(t, v);

	t[n++] = (char)delim;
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
	double u[3], v[3], d, best = 0, eps = 1e-12 * shape_extent(P, (size_t)n), len;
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
	for (k = 0; k < 3; k++)
		nrm[k] /= len;
	shape_orient(nrm);
	return shape_in_plane(P, (size_t)n, nrm, eps);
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

/* The flags of ob's entity (126 or 128), PROP1-PROP5 of its parameters. */
static void
set_props(struct ent *t, const struct dm_object *ob)
{
	size_t n;
	const double *P = dm_obj_points(ob, &n);
	double eps = 1e-12 * shape_extent(P, n);
	const struct dm_curve *c = &ob->curve;
	const struct dm_surface *s = &ob->surface;

	t->polynomial = polynomial(P, n);
	if (ob->kind == DM_OBJ_CURVE) {
		t->type = 126;
		t->planar = plane(P, c->n, t->normal);
		if (!t->planar)
			memset(t->normal, 0, sizeof t->normal);
		t->closed = shape_curve_closed(c, eps);
	} else {
		t->type = 128;
		t->uclosed = shape_surface_closed(s, 0, eps);
		t->vclosed = shape_surface_closed(s, 1, eps);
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
global_section(struct sect *s, const struct dm_doc *doc, const struct cad_opts *opt)
{
	char date[16];
	double big = cad_max_coord(doc);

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
iges_write(struct dm_out *o, const struct dm_doc *doc, const struct cad_opts *opt,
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

/* ---- the reader ---- */

#define MAXGLOBAL	1000	/* lines of the Global section read, at most */
#define MAXTOK		64	/* characters of a parameter (not a string) */
#define MAXCHAIN	64	/* transformation matrices applied in a chain */
#define BACKPTRS	10000	/* associativity and property pointers after the data */
#define PI		3.14159265358979323846
#define MAXMEMBERS	1000000	/* curves of a composite curve (102) */

/* A directory entry, what the reader needs of its 20 fields. */
struct de {
	int type, form;
	long pointer, count;	/* its parameter lines */
	long transform;		/* directory line of a 124, or 0 */
	int use, subord;	/* the status's entity use flag and subordinate switch */
	long line;		/* the file's line of its first directory line */
	char label[9];
	int seen;		/* its parameter data has been read */
	int skipped;		/* warned about once the file has been read */
	double *matrix;		/* a 124's 12 numbers */
	char *name;		/* a 406 form 15's name */
	long namede;		/* directory line of its name property, or 0 */
	int obj;		/* index + 1 of the object made from it, or 0 */
	long *members;		/* a 102's curves: their directory lines */
	long nmembers;
	long badmember;		/* a 102 skipped: the member not read */
	int consumed;		/* a curve joined into its 102, dependent on it */
};

/* An entity's parameters as they stream: numbers, NaN for a string. */
struct params {
	double *v;
	size_t n, cap, limit;
	long *vline;		/* the values read before each of its lines */
	long nline, linecap;
	char str[DM_MAXNAME + 1];	/* parameter 2 when a string (406 form 15), cut */
	int nstr;
	char tok[MAXTOK + 1];	/* the parameter being read */
	int ntok;
	long holl;		/* characters of a string still to come */
	int in_holl, after_holl, ended, header;
	long first;		/* the file's line of its first parameter line */
};

struct reader {
	FILE *f;
	const char *name;
	struct dm_err *e;
	long lineno;
	char line[84];
	int sect;		/* index in "SGDPT" of the section being read */
	long nsect[5];		/* lines of each section so far */
	char pdelim, rdelim;
	double resolution;	/* Global 19, the model's, or 0 */
	char *global;		/* the Global section's columns 1-72 */
	long gline;		/* the file's line of its first line */
	struct de *de;
	size_t nde, decap;
	long cur;		/* the entity whose parameter lines are being read, or -1 */
	long curfirst, curcount;
	struct params pa;
	struct dm_doc *doc;
	size_t objcap;
};

static const char sections[] = "SGDPT";

/* One line into r->line, checked to be 80 columns: 1, 0 at the end, or -1. */
static int
read_line(struct reader *r)
{
	int c, n = 0;

	while ((c = getc(r->f)) != EOF && c != '\n') {
		if (n < 82)
			r->line[n] = (char)c;
		n++;
	}
	if (ferror(r->f))
		return dm_errc(r->e, DM_ESYSTEM, r->name, r->lineno + 1, "read error");
	if (c == EOF && n == 0)
		return 0;
	r->lineno++;
	if (n > 80 && n <= 81 && r->line[80] == '\r')
		n = 80;
	if (n != 80)
		return dm_errf(r->e, r->name, r->lineno,
		    "line of %d columns: IGES lines have 80", n);
	r->line[80] = '\0';
	if (memchr(r->line, '\0', 80) != NULL)
		return dm_errf(r->e, r->name, r->lineno, "NUL byte in the line");
	return 1;
}

/*
 * An integer of columns [at, at + w) of the line: blanks around digits
 * with an optional sign, all blank for 0.  -1 with e filled otherwise.
 */
static int
int_field(struct reader *r, int at, int w, const char *what, long *v)
{
	char t[16];
	int i = at, end = at + w, neg = 0;

	*v = 0;
	while (i < end && r->line[i] == ' ')
		i++;
	if (i < end && (r->line[i] == '-' || r->line[i] == '+'))
		neg = r->line[i++] == '-';
	if (i == end && !neg)
		return 0;
	for (; i < end && r->line[i] >= '0' && r->line[i] <= '9'; i++)
		*v = 10 * *v + (r->line[i] - '0');
	while (i < end && r->line[i] == ' ')
		i++;
	if (i < end || (neg && *v == 0 && r->line[i - 1] == '-')) {
		memcpy(t, r->line + at, (size_t)w);
		t[w] = '\0';
		return dm_errf(r->e, r->name, r->lineno, "%s '%s' is not an integer", what, t);
	}
	if (neg)
		*v = -*v;
	return 0;
}

/* The section letter and the sequence number of the line just read. */
static int
line_kind(struct reader *r)
{
	const char *s = strchr(sections, r->line[72]);
	long seq;
	int k;

	if (r->line[72] == 'C' || r->line[72] == 'B')
		return dm_errf(r->e, r->name, r->lineno,
		    "compressed or binary IGES (column 73 '%c') is not read", r->line[72]);
	if (s == NULL || r->line[72] == '\0')
		return dm_errf(r->e, r->name, r->lineno,
		    "column 73 is '%c', not a section letter S, G, D, P or T", r->line[72]);
	k = (int)(s - sections);
	if (r->sect == 4)
		return dm_errf(r->e, r->name, r->lineno, "a line after the terminate line");
	if (k < r->sect)
		return dm_errf(r->e, r->name, r->lineno,
		    "a %c line after the %c section", sections[k], sections[r->sect]);
	r->sect = k;
	if (int_field(r, 73, 7, "sequence number", &seq) < 0)
		return -1;
	if (seq != r->nsect[k] + 1)
		return dm_errf(r->e, r->name, r->lineno,
		    "sequence number %ld of the %c section, not %ld", seq, sections[k],
		    r->nsect[k] + 1);
	r->nsect[k]++;
	return k;
}

/* Global 19, the minimum resolution, from its text (t, n): 0 if none. */
static void
resolution(struct reader *r, const char *t, size_t n)
{
	char s[MAXTOK + 1];
	size_t k;

	while (n > 0 && t[n - 1] == ' ')
		n--;
	while (n > 0 && *t == ' ')
		t++, n--;
	if (n == 0 || n > MAXTOK)
		return;
	for (k = 0; k < n; k++)
		s[k] = t[k] == 'D' || t[k] == 'd' ? 'E' : t[k];
	if (num_parse(s, n, &r->resolution) != NUM_OK || !(r->resolution > 0))
		r->resolution = 0;
}

/*
 * The Global section: its delimiters (parameters 1 and 2, each "1Hc" or
 * empty for ',' and ';') and every parameter's form, so that a
 * Hollerith count that lies is found here.  O(its size).
 */
static int
global(struct reader *r)
{
	const char *g = r->global;
	size_t n = g ? strlen(g) : 0, i = 0, k;
	long cnt;
	int field = 0;

	r->pdelim = ',';
	r->rdelim = ';';
	for (field = 1; i < n; field++) {
		while (i < n && g[i] == ' ')
			i++;
		if (i < n && g[i] >= '0' && g[i] <= '9') {
			for (cnt = 0, k = i; k < n && g[k] >= '0' && g[k] <= '9' && cnt < 100000; k++)
				cnt = 10 * cnt + (g[k] - '0');
			if (k < n && g[k] == 'H') {
				if ((size_t)cnt > n - k - 1)
					return dm_errf(r->e, r->name, r->gline + (long)(i / 72),
					    "global parameter %d: string of %ld characters runs past the section's end",
					    field, cnt);
				if (field <= 2 && cnt == 1)
					*(field == 1 ? &r->pdelim : &r->rdelim) = g[k + 1];
				i = k + 1 + (size_t)cnt;
				while (i < n && g[i] == ' ')
					i++;
				if (i < n && g[i] != r->pdelim && g[i] != r->rdelim)
					return dm_errf(r->e, r->name, r->gline + (long)(i / 72),
					    "global parameter %d: string of %ld characters followed by '%c', not a delimiter",
					    field, cnt, g[i]);
			}
		}
		for (k = i; i < n && g[i] != r->pdelim && g[i] != r->rdelim; i++)
			;
		if (field == 19)
			resolution(r, g + k, i - k);
		if (i < n && g[i] == r->rdelim)
			return 0;
		i++;
	}
	if (r->nsect[1] > 0)
		return dm_errf(r->e, r->name, r->gline + r->nsect[1] - 1,
		    "the global section does not end in '%c'", r->rdelim);
	return 0;
}

/* The Global section's line: its columns 1-72 kept, for global(). */
static int
global_line(struct reader *r)
{
	size_t n = r->global ? strlen(r->global) : 0;
	char *g;

	if (r->nsect[1] > MAXGLOBAL)
		return dm_errc(r->e, DM_ELIMIT, r->name, r->lineno,
		    "a global section of more than %d lines", MAXGLOBAL);
	if ((g = realloc(r->global, n + 73)) == NULL)
		return dm_errc(r->e, DM_ENOMEM, r->name, r->lineno, "out of memory");
	if (n == 0)
		r->gline = r->lineno;
	memcpy(g + n, r->line, 72);
	g[n + 72] = '\0';
	r->global = g;
	return 0;
}

/* A Directory line: the first of an entry makes it, the second ends it. */
static int
directory_line(struct reader *r)
{
	struct de *d;
	long v, type2;
	int k;

	if (r->nsect[2] % 2 == 1) {
		if (mem_reserve((void **)&r->de, &r->decap, r->nde, sizeof *r->de) < 0)
			return dm_errc(r->e, DM_ENOMEM, r->name, r->lineno, "out of memory");
		d = &r->de[r->nde];
		memset(d, 0, sizeof *d);
		d->line = r->lineno;
		if (int_field(r, 0, 8, "entity type", &v) < 0)
			return -1;
		d->type = (int)(v > 0 && v < 10000 ? v : -1);
		if (int_field(r, 8, 8, "parameter data pointer", &d->pointer) < 0 ||
		    int_field(r, 48, 8, "transformation matrix pointer", &d->transform) < 0)
			return -1;
		for (k = 0; k < 8; k++)
			if (r->line[64 + k] != ' ' && (r->line[64 + k] < '0' || r->line[64 + k] > '9'))
				return dm_errf(r->e, r->name, r->lineno,
				    "status '%.8s' is not 8 digits", r->line + 64);
		d->subord = (r->line[66] == ' ' ? 0 : r->line[66] - '0') * 10 +
		    (r->line[67] == ' ' ? 0 : r->line[67] - '0');
		d->use = (r->line[68] == ' ' ? 0 : r->line[68] - '0') * 10 +
		    (r->line[69] == ' ' ? 0 : r->line[69] - '0');
		if (d->type < 0)
			return dm_errf(r->e, r->name, r->lineno, "entity type %ld", v);
		if (d->pointer < 1)
			return dm_errf(r->e, r->name, r->lineno,
			    "parameter data pointer %ld: parameter lines count from 1", d->pointer);
		return 0;
	}
	d = &r->de[r->nde];
	if (int_field(r, 0, 8, "entity type", &type2) < 0 ||
	    int_field(r, 24, 8, "parameter line count", &d->count) < 0 ||
	    int_field(r, 32, 8, "form number", &v) < 0)
		return -1;
	d->form = (int)(v >= 0 && v < 100 ? v : -1);
	if (type2 != d->type)
		return dm_errf(r->e, r->name, r->lineno,
		    "entity type %ld, the line before says %d", type2, d->type);
	if (d->form < 0)
		return dm_errf(r->e, r->name, r->lineno, "form number %ld", v);
	if (d->count < 1)
		return dm_errf(r->e, r->name, r->lineno, "parameter line count %ld", d->count);
	for (k = 0; k < 8 && r->line[56 + k] == ' '; k++)
		;
	memcpy(d->label, r->line + 56 + k, (size_t)(8 - k));
	d->label[8 - k] = '\0';
	r->nde++;
	return 0;
}

/* ---- parameter data: streamed a line at a time into r->pa ---- */

/* The entity types read, and how many parameters to keep before the type is known. */
static int
wanted(const struct de *d)
{
	return d->type == 126 || d->type == 128 || d->type == 110 || d->type == 100 ||
	    d->type == 102 || d->type == 124 || (d->type == 406 && d->form == 15);
}

static int
push_value(struct reader *r, double x)
{
	struct params *pa = &r->pa;

	if (pa->n >= pa->limit)
		return dm_errf(r->e, r->name, r->lineno,
		    "entity %d at D%ld: more parameters than its counts give",
		    r->de[r->cur].type, 2 * r->cur + 1);
	if (mem_reserve((void **)&pa->v, &pa->cap, pa->n, sizeof *pa->v) < 0)
		return dm_errc(r->e, DM_ENOMEM, r->name, r->lineno, "out of memory");
	pa->v[pa->n++] = x;
	return 0;
}

/* A parameter's text done: a number (D or E exponent), or null (0). */
static int
end_token(struct reader *r)
{
	struct params *pa = &r->pa;
	char *t = pa->tok;
	int n = pa->ntok, k;
	double x = 0;

	while (n > 0 && t[n - 1] == ' ')
		n--;
	for (k = 0; k < n && t[k] == ' '; k++)
		;
	pa->ntok = 0;
	if (pa->after_holl) {
		pa->after_holl = 0;
		if (k < n)
			return dm_errf(r->e, r->name, r->lineno,
			    "entity at D%ld: a string is followed by '%.*s', not a delimiter",
			    2 * r->cur + 1, n - k, t + k);
		return push_value(r, NAN);
	}
	t[n] = '\0';
	for (int i = k; i < n; i++)
		if (t[i] == 'D' || t[i] == 'd')
			t[i] = 'E';
	if (k < n && num_parse(t + k, (size_t)(n - k), &x) != NUM_OK)
		return dm_errf(r->e, r->name, r->lineno,
		    "entity at D%ld: parameter '%s' is not a number", 2 * r->cur + 1, t + k);
	return push_value(r, x);
}

/* The digits of the token so far followed by H: a string of that many. */
static int
begin_string(struct reader *r)
{
	struct params *pa = &r->pa;
	long cnt = 0;
	int k = 0;

	while (k < pa->ntok && pa->tok[k] == ' ')
		k++;
	if (k == pa->ntok)
		return 0;
	for (; k < pa->ntok; k++) {
		if (pa->tok[k] < '0' || pa->tok[k] > '9' || cnt > 100000000L)
			return 0;
		cnt = 10 * cnt + (pa->tok[k] - '0');
	}
	pa->holl = cnt;
	pa->in_holl = 1;
	pa->nstr = pa->str[0] = 0;
	pa->ntok = 0;
	return 1;
}

/* Columns 1-64 of a parameter line of entity r->cur. */
static int
param_text(struct reader *r, const char *s, int n)
{
	struct params *pa = &r->pa;
	int i;

	for (i = 0; i < n && !pa->ended; i++) {
		char c = s[i];

		if (pa->in_holl) {
			if (pa->holl-- > 0) {
				if (pa->nstr < DM_MAXNAME && pa->n == 2)
					pa->str[pa->nstr++] = c, pa->str[pa->nstr] = '\0';
				if (pa->holl == 0)
					pa->in_holl = 0, pa->after_holl = 1;
				continue;
			}
			pa->in_holl = 0, pa->after_holl = 1;
		}
		if (c == r->pdelim || c == r->rdelim) {
			if (end_token(r) < 0)
				return -1;
			pa->ended = c == r->rdelim;
		} else if (c == 'H' && !pa->after_holl && begin_string(r)) {
			if (pa->holl == 0)
				pa->in_holl = 0, pa->after_holl = 1;
		} else if (pa->ntok == MAXTOK)
			return dm_errf(r->e, r->name, r->lineno,
			    "entity at D%ld: a parameter of more than %d characters",
			    2 * r->cur + 1, MAXTOK);
		else
			pa->tok[pa->ntok++] = c;
	}
	return 0;
}

/* The file's line of value k of the entity being read. */
static long
value_line(const struct reader *r, size_t k)
{
	const struct params *pa = &r->pa;
	long lo = 0, hi = pa->nline - 1, mid;

	while (lo < hi) {
		mid = (lo + hi + 1) / 2;
		if ((size_t)pa->vline[mid] <= k)
			lo = mid;
		else
			hi = mid - 1;
	}
	return pa->first + lo;
}

/* Value k as an integer from min to max, named what in the message. */
static int
int_value(struct reader *r, size_t k, long min, long max, const char *what, long *v)
{
	double x = r->pa.v[k];
	struct de *d = &r->de[r->cur];

	if (!(x >= (double)min && x <= (double)max && x == floor(x)))
		return dm_errf(r->e, r->name, value_line(r, k),
		    "entity %d at D%ld: %s %s, not a whole number from %ld to %ld",
		    d->type, 2 * r->cur + 1, what, isnan(x) ? "(a string)" : num_text(x).s,
		    min, max);
	*v = (long)x;
	return 0;
}

/*
 * Once an entity's counts are read (after value k of the header), the
 * number of parameters it may have: its data and the pointers after it.
 */
static int
header_done(struct reader *r)
{
	struct params *pa = &r->pa;
	int type = r->de[r->cur].type;
	long K, M, K2, M2;

	if (pa->header)
		return 0;
	if (type == 126 && pa->n >= 3) {
		pa->header = 1;
		if (int_value(r, 1, 1, DM_MAXCP - 1, "K (the last control point's index)", &K) < 0 ||
		    int_value(r, 2, 1, DM_MAXDEG, "degree M", &M) < 0)
			return -1;
		pa->limit = (size_t)(5 * K + M + 18 + BACKPTRS);
	} else if (type == 128 && pa->n >= 5) {
		pa->header = 1;
		if (int_value(r, 1, 1, DM_MAXCP - 1, "K1", &K) < 0 ||
		    int_value(r, 2, 1, DM_MAXCP - 1, "K2", &K2) < 0 ||
		    int_value(r, 3, 1, DM_MAXDEG, "degree M1", &M) < 0 ||
		    int_value(r, 4, 1, DM_MAXDEG, "degree M2", &M2) < 0)
			return -1;
		if ((K + 1) > DM_MAXCP / (K2 + 1))
			return dm_errc(r->e, DM_ELIMIT, r->name, value_line(r, 2),
			    "entity 128 at D%ld: a net of %ld x %ld control points, more than %ld",
			    2 * r->cur + 1, K + 1, K2 + 1, (long)DM_MAXCP);
		pa->limit = (size_t)(4 * (K + 1) * (K2 + 1) + K + M + K2 + M2 + 18 + BACKPTRS);
	} else if (type == 102 && pa->n >= 2) {
		pa->header = 1;
		if (int_value(r, 1, 1, MAXMEMBERS, "N (the number of curves)", &K) < 0)
			return -1;
		pa->limit = (size_t)(K + 4 + BACKPTRS);
	}
	return 0;
}

static int entity_end(struct reader *r, long last);

/* A parameter line of the entity whose directory line is de. */
static int
entity_line(struct reader *r, long de)
{
	struct params *pa = &r->pa;
	long idx = (de - 1) / 2;

	if (de < 1 || de % 2 == 0 || idx >= (long)r->nde)
		return dm_errf(r->e, r->name, r->lineno,
		    "directory pointer %ld names no entity (there are %zu)", de, r->nde);
	if (idx != r->cur) {
		struct de *d = &r->de[idx];

		if (r->cur >= 0 && entity_end(r, r->nsect[3] - 1) < 0)
			return -1;
		if (d->seen)
			return dm_errf(r->e, r->name, r->lineno,
			    "entity at D%ld has parameter lines before this one", de);
		if (d->pointer != r->nsect[3])
			return dm_errf(r->e, r->name, r->lineno,
			    "entity at D%ld: its parameter data begins at P%ld, its directory entry says P%ld",
			    de, r->nsect[3], d->pointer);
		d->seen = 1;
		r->cur = idx;
		r->curfirst = r->nsect[3];
		free(pa->v);
		free(pa->vline);
		memset(pa, 0, sizeof *pa);
		pa->limit = 16 + BACKPTRS;
		pa->first = r->lineno;
	}
	if (!wanted(&r->de[r->cur]))
		return 0;
	if (mem_reserve((void **)&pa->vline, (size_t *)&pa->linecap, (size_t)pa->nline,
	    sizeof *pa->vline) < 0)
		return dm_errc(r->e, DM_ENOMEM, r->name, r->lineno, "out of memory");
	pa->vline[pa->nline++] = (long)pa->n;
	if (param_text(r, r->line, 64) < 0)
		return -1;
	return header_done(r);
}

/* ---- the entities, converted ---- */

/* Room for one more object in the document, zeroed, its entity noted. */
static struct dm_object *
new_object(struct reader *r, enum dm_obj_kind kind)
{
	struct dm_doc *doc = r->doc;
	struct dm_object *ob;

	if (doc->nobj == INT_MAX ||
	    mem_reserve((void **)&doc->obj, &r->objcap, (size_t)doc->nobj, sizeof *doc->obj) < 0) {
		dm_errc(r->e, DM_ENOMEM, r->name, r->pa.first, "out of memory");
		return NULL;
	}
	ob = &doc->obj[doc->nobj];
	memset(ob, 0, sizeof *ob);
	ob->kind = kind;
	ob->head.file = r->name;
	ob->head.line = r->pa.first;
	return ob;
}

static int
nomem(struct reader *r)
{
	return dm_errc(r->e, DM_ENOMEM, r->name, r->pa.first, "out of memory");
}

/*
 * The entity's parameters after its data (from value need on): none, or
 * opt more (126's normal), or those and the associativity and property
 * pointers (NV, NV pointers, NP, NP pointers).  *props gets the index of
 * the property pointers, *nprops their number.  -1 for any other count.
 */
static int
tail(struct reader *r, size_t need, size_t opt, size_t *props, long *nprops)
{
	struct params *pa = &r->pa;
	struct de *d = &r->de[r->cur];
	size_t k;
	long nv = 0, np = 0;

	*props = 0;
	*nprops = 0;
	for (k = 1; k < need && k < pa->n; k++)
		if (isnan(pa->v[k]))
			return dm_errf(r->e, r->name, value_line(r, k),
			    "entity %d at D%ld: parameter %zu is a string, not a number",
			    d->type, 2 * r->cur + 1, k);
	if (pa->n == need || pa->n == need + opt)
		return 0;
	k = need + opt;
	if (pa->n >= k + 2 && int_value(r, k, 0, BACKPTRS, "NV", &nv) == 0 &&
	    pa->n >= k + 2 + (size_t)nv &&
	    int_value(r, k + 1 + (size_t)nv, 0, BACKPTRS, "NP", &np) == 0 &&
	    pa->n == k + 2 + (size_t)(nv + np)) {
		*props = k + 2 + (size_t)nv;
		*nprops = np;
		return 0;
	}
	return dm_errf(r->e, r->name, pa->first,
	    "entity %d at D%ld: %zu parameters where its counts give %zu%s",
	    d->type, 2 * r->cur + 1, pa->n, need, opt ? " (or 3 more, the normal)" : "");
}

/* The first name property among the entity's property pointers. */
static void
name_pointer(struct reader *r, size_t props, long nprops, long *namede)
{
	long k, p;

	*namede = 0;
	for (k = 0; k < nprops; k++) {
		double x = r->pa.v[props + (size_t)k];

		/* a pointer past the directory (or a string, NaN) names nothing */
		if (!(x >= 1 && x <= 2 * (double)r->nde))
			continue;
		p = (long)x;
		if (p >= 1 && p % 2 == 1 && (p - 1) / 2 < (long)r->nde &&
		    r->de[(p - 1) / 2].type == 406 && r->de[(p - 1) / 2].form == 15) {
			*namede = p;
			return;
		}
	}
}

/* knots_check, its message said of the entity. */
static int
knots(struct reader *r, int n, int p, const double *U, size_t at)
{
	char msg[sizeof r->e->msg];
	size_t k;

	if (knots_check(n, p, U, r->e, r->name, value_line(r, at)) == 0)
		return 0;
	k = (size_t)snprintf(msg, sizeof msg, "entity %d at D%ld: ", r->de[r->cur].type,
	    2 * r->cur + 1);
	if (k < sizeof msg) {
		memcpy(msg + k, r->e->msg, sizeof msg - k - 1);
		msg[sizeof msg - 1] = '\0';
	}
	memcpy(r->e->msg, msg, sizeof msg);
	return -1;
}

/* Weights: each > 0; the object rational unless all are 1. */
static int
weights(struct reader *r, size_t at, size_t n, double *P, int *rational)
{
	size_t i;
	double w;

	*rational = 0;
	for (i = 0; i < n; i++) {
		w = r->pa.v[at + i];
		if (!(w > 0))
			return dm_errf(r->e, r->name, value_line(r, at + i),
			    "entity %d at D%ld: weight %s <= 0", r->de[r->cur].type,
			    2 * r->cur + 1, num_text(w).s);
		P[4 * i + 3] = w;
		*rational |= w != 1;
	}
	return 0;
}

/*
 * The parameter range [a, b] of the entity against its knots' domain
 * [lo, hi]: the same (to 1e-9 of its length, what a writer's rounding
 * leaves), or a warning that the whole is read; outside it an error.
 */
static int
range(struct reader *r, size_t k, double a, double b, double lo, double hi)
{
	double tol = 1e-9 * (hi - lo);

	if (!(a < b) || a < lo - tol || b > hi + tol)
		return dm_errf(r->e, r->name, value_line(r, k),
		    "entity %d at D%ld: parameter range [%s, %s] outside the knots' domain [%s, %s]",
		    r->de[r->cur].type, 2 * r->cur + 1, num_text(a).s, num_text(b).s,
		    num_text(lo).s, num_text(hi).s);
	if (a > lo + tol || b < hi - tol)
		r->de[r->cur].skipped = 2;	/* read whole: said once the file is read */
	return 0;
}

/* Entity 126: K M PROP1-4, knots, weights, points, V0 V1 [normal]. */
static int
read_126(struct reader *r)
{
	const double *v = r->pa.v;
	long K = (long)v[1], M = (long)v[2];
	size_t n = (size_t)K + 1, kn = 7, w = kn + n + (size_t)M + 1, pt = w + n;
	size_t need = pt + 3 * n + 2, props, i;
	struct dm_object *ob;
	struct dm_curve *c;
	long np;

	if (tail(r, need, 3, &props, &np) < 0)
		return -1;
	if (K < M)
		return dm_errf(r->e, r->name, r->pa.first,
		    "entity 126 at D%ld: %ld control points, degree %ld needs %ld",
		    2 * r->cur + 1, K + 1, M, M + 1);
	if ((ob = new_object(r, DM_OBJ_CURVE)) == NULL)
		return -1;
	c = &ob->curve;
	if (curve_alloc(c, (int)n, (int)M, NULL) < 0)
		return nomem(r);
	r->doc->nobj++;
	r->de[r->cur].obj = r->doc->nobj;
	memcpy(c->U, v + kn, (n + (size_t)M + 1) * sizeof *c->U);
	if (knots(r, c->n, c->p, c->U, kn) < 0 ||
	    weights(r, w, n, c->P, &c->rational) < 0)
		return -1;
	for (i = 0; i < n; i++)
		memcpy(c->P + 4 * i, v + pt + 3 * i, 3 * sizeof *c->P);
	name_pointer(r, props, np, &r->de[r->cur].namede);
	return range(r, pt + 3 * n, v[pt + 3 * n], v[pt + 3 * n + 1], curve_tmin(c),
	    curve_tmax(c));
}

/*
 * Entity 128: K1 K2 M1 M2 PROP1-5, knots S and T, weights and points (u
 * index fastest), U0 U1 V0 V1; into dm's net, v index fastest.
 */
static int
read_128(struct reader *r)
{
	const double *v = r->pa.v;
	long K1 = (long)v[1], K2 = (long)v[2], M1 = (long)v[3], M2 = (long)v[4];
	size_t nu = (size_t)K1 + 1, nv = (size_t)K2 + 1, s = 10;
	size_t t = s + nu + (size_t)M1 + 1, w = t + nv + (size_t)M2 + 1, pt = w + nu * nv;
	size_t need = pt + 3 * nu * nv + 4, props, i, j, k;
	struct dm_object *ob;
	struct dm_surface *f;
	double *W;
	long np;
	int rational;

	if (tail(r, need, 0, &props, &np) < 0)
		return -1;
	if (K1 < M1 || K2 < M2)
		return dm_errf(r->e, r->name, r->pa.first,
		    "entity 128 at D%ld: %ld x %ld control points, degrees %ld %ld need %ld x %ld",
		    2 * r->cur + 1, K1 + 1, K2 + 1, M1, M2, M1 + 1, M2 + 1);
	if ((ob = new_object(r, DM_OBJ_SURFACE)) == NULL)
		return -1;
	f = &ob->surface;
	if (surface_alloc(f, (int)nu, (int)nv, (int)M1, (int)M2, NULL) < 0)
		return nomem(r);
	r->doc->nobj++;
	r->de[r->cur].obj = r->doc->nobj;
	memcpy(f->U, v + s, (nu + (size_t)M1 + 1) * sizeof *f->U);
	memcpy(f->V, v + t, (nv + (size_t)M2 + 1) * sizeof *f->V);
	if (knots(r, f->nu, f->p, f->U, s) < 0 ||
	    knots(r, f->nv, f->q, f->V, t) < 0)
		return -1;
	/* the weights in IGES's order first, then moved with the points */
	if ((W = malloc(4 * nu * nv * sizeof *W)) == NULL)
		return nomem(r);
	rational = weights(r, w, nu * nv, W, &f->rational);
	for (j = 0; j < nv && rational == 0; j++)
		for (i = 0; i < nu; i++) {
			k = j * nu + i;
			memcpy(f->P + 4 * (i * nv + j), v + pt + 3 * k, 3 * sizeof *f->P);
			f->P[4 * (i * nv + j) + 3] = W[4 * k + 3];
		}
	free(W);
	if (rational < 0)
		return -1;
	name_pointer(r, props, np, &r->de[r->cur].namede);
	k = pt + 3 * nu * nv;
	if (range(r, k, v[k], v[k + 1], surface_umin(f), surface_umax(f)) < 0)
		return -1;
	return range(r, k + 2, v[k + 2], v[k + 3], surface_vmin(f), surface_vmax(f));
}

/* A curve of degree p, n points, on [0, 1] knots U, for 110 and 100. */
static struct dm_curve *
new_curve(struct reader *r, int n, int p)
{
	struct dm_object *ob;

	if ((ob = new_object(r, DM_OBJ_CURVE)) == NULL)
		return NULL;
	if (curve_alloc(&ob->curve, n, p, NULL) < 0) {
		nomem(r);
		return NULL;
	}
	r->doc->nobj++;
	r->de[r->cur].obj = r->doc->nobj;
	return &ob->curve;
}

/* Entity 110 form 0, the segment from (X1, Y1, Z1) to (X2, Y2, Z2). */
static int
read_110(struct reader *r)
{
	static const double U[4] = { 0, 0, 1, 1 };
	struct dm_curve *c;
	size_t props;
	long np;
	int k;

	if (tail(r, 7, 0, &props, &np) < 0 || (c = new_curve(r, 2, 1)) == NULL)
		return -1;
	memcpy(c->U, U, sizeof U);
	for (k = 0; k < 3; k++) {
		c->P[k] = r->pa.v[1 + k];
		c->P[4 + k] = r->pa.v[4 + k];
	}
	c->P[3] = c->P[7] = 1;
	name_pointer(r, props, np, &r->de[r->cur].namede);
	return 0;
}

/*
 * Entity 100, the arc about (X1, Y1) at z = ZT from (X2, Y2)
 * counterclockwise to the direction of (X3, Y3) (the whole circle when
 * they are the same), as the rational quadratic of The NURBS Book A7.1:
 * one to four arcs of at most 90 degrees, each with its middle point at
 * the tangents' intersection, weight cos of half its angle; knots on
 * [0, 1], doubled between the arcs.
 */
static int
read_100(struct reader *r)
{
	const double *v = r->pa.v;
	double z = v[1], cx = v[2], cy = v[3], rad, a0, a1, da, ang, w, d;
	struct dm_curve *c;
	size_t props;
	long np;
	int narcs, i, k;

	if (tail(r, 8, 0, &props, &np) < 0)
		return -1;
	rad = hypot(v[4] - cx, v[5] - cy);
	if (!(rad > 0) || !isfinite(rad))
		return dm_errf(r->e, r->name, r->pa.first,
		    "entity 100 at D%ld: the arc's start is its centre", 2 * r->cur + 1);
	a0 = atan2(v[5] - cy, v[4] - cx);
	a1 = atan2(v[7] - cy, v[6] - cx);
	if (a1 <= a0 || (v[6] == v[4] && v[7] == v[5]))
		a1 += 2 * PI;
	narcs = (int)ceil((a1 - a0) / (PI / 2) - 1e-12);
	narcs = narcs < 1 ? 1 : narcs > 4 ? 4 : narcs;
	da = (a1 - a0) / narcs;
	w = cos(da / 2);
	if ((c = new_curve(r, 2 * narcs + 1, 2)) == NULL)
		return -1;
	for (k = 0; k < 3; k++)
		c->U[k] = 0, c->U[2 * narcs + 1 + k] = 1;
	for (i = 1; i < narcs; i++)
		c->U[2 * i + 1] = c->U[2 * i + 2] = (double)i / narcs;
	for (i = 0; i <= 2 * narcs; i++) {
		ang = a0 + da * i / 2;
		d = i % 2 ? rad / w : rad;
		c->P[4 * i] = cx + d * cos(ang);
		c->P[4 * i + 1] = cy + d * sin(ang);
		c->P[4 * i + 2] = z;
		c->P[4 * i + 3] = i % 2 ? w : 1;
	}
	c->P[0] = v[4];
	c->P[1] = v[5];
	c->rational = 1;
	name_pointer(r, props, np, &r->de[r->cur].namede);
	return 0;
}

/*
 * Entity 102: N, the directory lines of its N curves in order, kept:
 * they are joined once every entity is read (a curve may come after).
 */
static int
read_102(struct reader *r)
{
	struct de *d = &r->de[r->cur];
	long N = (long)r->pa.v[1], k, p;
	size_t props;
	long np;

	if (tail(r, (size_t)N + 2, 0, &props, &np) < 0)
		return -1;
	if ((d->members = malloc((size_t)N * sizeof *d->members)) == NULL)
		return nomem(r);
	d->nmembers = N;
	for (k = 0; k < N; k++) {
		if (int_value(r, (size_t)k + 2, 1, 2 * (long)r->nde - 1, "a curve's pointer", &p) < 0)
			return -1;
		if (p % 2 == 0)
			return dm_errf(r->e, r->name, value_line(r, (size_t)k + 2),
			    "entity 102 at D%ld: pointer %ld names no directory entry",
			    2 * r->cur + 1, p);
		d->members[k] = p;
	}
	name_pointer(r, props, np, &d->namede);
	return 0;
}

/* Entity 124: R11 R12 R13 T1 R21 ... T3, kept for the entities it moves. */
static int
read_124(struct reader *r)
{
	struct de *d = &r->de[r->cur];
	size_t props;
	long np;

	if (tail(r, 13, 0, &props, &np) < 0)
		return -1;
	if ((d->matrix = malloc(12 * sizeof *d->matrix)) == NULL)
		return nomem(r);
	memcpy(d->matrix, r->pa.v + 1, 12 * sizeof *d->matrix);
	return 0;
}

/* Entity 406 form 15: NP, the name (the first string, kept up to 200 bytes). */
static int
read_406(struct reader *r)
{
	struct de *d = &r->de[r->cur];
	int k;

	if (r->pa.n < 3 || !isnan(r->pa.v[2]) || r->pa.nstr == 0)
		return 0;
	if ((d->name = strdup(r->pa.str)) == NULL)
		return nomem(r);
	/* a dm(5) name is one token, no comment */
	for (k = 0; d->name[k] != '\0'; k++)
		if ((unsigned char)d->name[k] <= ' ' || d->name[k] == '#' || d->name[k] == 0x7f)
			d->name[k] = '_';
	return 0;
}

/* The entity whose parameter lines end at line last of the section. */
static int
entity_end(struct reader *r, long last)
{
	struct de *d = &r->de[r->cur];
	struct params *pa = &r->pa;
	long de = 2 * r->cur + 1;

	if (last - r->curfirst + 1 != d->count)
		return dm_errf(r->e, r->name, pa->first,
		    "entity at D%ld has %ld parameter lines, its directory entry says %ld",
		    de, last - r->curfirst + 1, d->count);
	if (!wanted(d) || ((d->type == 126 || d->type == 102) && d->use == 5) ||
	    (d->type == 110 && d->form != 0)) {
		d->skipped = 1;
		return 0;
	}
	if (pa->in_holl)
		return dm_errf(r->e, r->name, pa->first,
		    "entity at D%ld: a string runs %ld characters past its parameter data",
		    de, pa->holl);
	if (!pa->ended)
		return dm_errf(r->e, r->name, pa->first,
		    "entity at D%ld: its parameter data does not end in '%c'", de, r->rdelim);
	if (pa->n == 0 || pa->v[0] != d->type)
		return dm_errf(r->e, r->name, pa->first,
		    "entity at D%ld is type %d, its parameter data says %s", de, d->type,
		    pa->n == 0 || isnan(pa->v[0]) ? "nothing" : num_text(pa->v[0]).s);
	if (header_done(r) < 0)
		return -1;
	if ((d->type == 126 || d->type == 128 || d->type == 102) && !pa->header)
		return dm_errf(r->e, r->name, pa->first,
		    "entity %d at D%ld: %zu parameters, too few to hold its counts", d->type,
		    de, pa->n);
	switch (d->type) {
	case 126:
		return read_126(r);
	case 128:
		return read_128(r);
	case 110:
		return read_110(r);
	case 100:
		return read_100(r);
	case 124:
		return read_124(r);
	case 102:
		return read_102(r);
	default:
		return read_406(r);
	}
}

/* ---- the whole file ---- */

/* The transformation matrices (124, chained) the entity d names, applied. */
static int
transform(struct reader *r, const struct de *d, struct dm_object *ob)
{
	const struct de *m;
	double *P = ob->kind == DM_OBJ_CURVE ? ob->curve.P : ob->surface.P, x[3];
	size_t n, i;
	long t = d->transform;
	int depth, k;

	dm_obj_points(ob, &n);
	for (depth = 0; t != 0; depth++, t = m->transform) {
		if (t < 0 || t % 2 == 0 || (t - 1) / 2 >= (long)r->nde ||
		    r->de[(t - 1) / 2].type != 124)
			return dm_errf(r->e, r->name, d->line,
			    "entity %d at D%ld: transformation matrix pointer %ld names no entity 124",
			    d->type, (long)(d - r->de) * 2 + 1, t);
		m = &r->de[(t - 1) / 2];
		if (depth == MAXCHAIN || m->matrix == NULL)
			return dm_errf(r->e, r->name, d->line,
			    "entity %d at D%ld: transformation matrices chained more than %d deep",
			    d->type, (long)(d - r->de) * 2 + 1, MAXCHAIN);
		for (i = 0; i < n; i++) {
			for (k = 0; k < 3; k++)
				x[k] = m->matrix[4 * k] * P[4 * i] + m->matrix[4 * k + 1] * P[4 * i + 1] +
				    m->matrix[4 * k + 2] * P[4 * i + 2] + m->matrix[4 * k + 3];
			memcpy(P + 4 * i, x, sizeof x);
		}
	}
	return 0;
}

/* The object's name: its name property's, or its label, as a dm(5) token. */
static int
set_name(struct reader *r, const struct de *d, struct dm_object *ob)
{
	const char *s = d->label;
	char *t;
	int k;

	if (d->namede > 0 && r->de[(d->namede - 1) / 2].name != NULL)
		s = r->de[(d->namede - 1) / 2].name;
	if (*s == '\0')
		return 0;
	if ((t = strdup(s)) == NULL)
		return dm_errc(r->e, DM_ENOMEM, r->name, d->line, "out of memory");
	for (k = 0; t[k] != '\0'; k++)
		if ((unsigned char)t[k] <= ' ' || t[k] == '#' || t[k] == 0x7f)
			t[k] = '_';
	ob->head.name = t;
	return 0;
}

/* The warnings, in the directory's order. */
static void
warnings(struct reader *r, cad_warn_fn *warn, void *ctx)
{
	char msg[200];
	size_t i;

	for (i = 0; i < r->nde && warn != NULL; i++) {
		const struct de *d = &r->de[i];

		if (d->skipped == 0 || (d->skipped == 1 && d->type == 124) ||
		    (d->skipped == 1 && d->type == 406 && d->form == 15))
			continue;
		if (d->skipped == 2)
			snprintf(msg, sizeof msg,
			    "entity %d at D%zu: its parameter range is inside its knots' domain: read whole",
			    d->type, 2 * i + 1);
		else if (d->skipped == 3)
			snprintf(msg, sizeof msg,
			    "entity 102 at D%zu skipped: its curve at D%ld is not one read (126, 110, 100)",
			    2 * i + 1, d->badmember);
		else if (d->type == 126 || d->type == 102)
			snprintf(msg, sizeof msg,
			    "entity %d at D%zu skipped: a curve in a surface's parameter space",
			    d->type, 2 * i + 1);
		else
			snprintf(msg, sizeof msg, "entity %d (form %d) at D%zu skipped", d->type,
			    d->form, 2 * i + 1);
		warn(ctx, r->name, d->line, msg);
	}
}

/*
 * The curves tmp[0..n) (clamped, degree p) joined end to start into c:
 * the first one's knots, then each next one's shifted to begin where the
 * last ended, the joint's knot p times (C0); its first control point
 * dropped for the last one's end, its weights scaled to agree there (the
 * same curve: a rational curve is its weights' ratios).  O(their size).
 */
static int
join(const struct dm_curve *tmp, long n, int p, struct dm_curve *c)
{
	long k, j, np = 0, nu = 0, total = 1;
	double shift = 0, f = 1, end = 0;

	for (k = 0; k < n; k++)
		total += tmp[k].n - 1;
	if (total > DM_MAXCP || curve_alloc(c, (int)total, p, NULL) < 0)
		return -1;
	for (k = 0; k < n; k++) {
		const struct dm_curve *m = &tmp[k];

		if (k > 0) {
			shift = end - m->U[p];
			f = c->P[4 * (np - 1) + 3] / m->P[3];
		}
		for (j = k == 0 ? 0 : p + 1; j < m->n + p + (k == n - 1); j++)
			c->U[nu++] = m->U[j] + shift;
		end = m->U[m->n] + shift;
		for (j = k == 0 ? 0 : 1; j < m->n; j++, np++) {
			memcpy(c->P + 4 * np, m->P + 4 * j, 3 * sizeof *c->P);
			c->P[4 * np + 3] = m->P[4 * j + 3] * f;
		}
		c->rational |= m->rational;
	}
	return 0;
}

/*
 * Entity 102: its curves (read as 126, 110, 100, their own matrices
 * applied), each raised to the highest degree among them (A5.9, exact)
 * and joined at the ends where each meets the next within tol, as one
 * curve on their parameter ranges put end to end; the curves dependent
 * on it (subordinate switch 1) are then its parts only.  A curve not read
 * skips the entity, with a warning.  Errors: curves that do not meet.
 */
static int
composite(struct reader *r, struct de *d, double tol)
{
	struct dm_curve *tmp;
	struct dm_object *ob;
	const struct dm_curve *a, *b;
	long k, de = (long)(d - r->de) * 2 + 1;
	int p = 1, rc = -1;
	double gap;

	if (d->nmembers < 1 || d->nmembers > MAXMEMBERS)
		return 0;
	for (k = 0; k < d->nmembers; k++) {
		const struct de *m = &r->de[(d->members[k] - 1) / 2];

		if (m->obj == 0 || (m->type != 126 && m->type != 110 && m->type != 100)) {
			d->skipped = 3;
			d->badmember = d->members[k];
			return 0;
		}
		p = r->doc->obj[m->obj - 1].curve.p > p ? r->doc->obj[m->obj - 1].curve.p : p;
	}
	if ((tmp = calloc((size_t)d->nmembers, sizeof *tmp)) == NULL)
		return dm_errc(r->e, DM_ENOMEM, r->name, d->line, "out of memory");
	for (k = 0; k < d->nmembers; k++) {
		a = &r->doc->obj[r->de[(d->members[k] - 1) / 2].obj - 1].curve;
		if (knot_elevate(a, p - a->p, &tmp[k], r->e) < 0) {
			r->e->file = r->name;
			r->e->line = d->line;
			goto done;
		}
		if (k == 0)
			continue;
		a = &tmp[k - 1];
		b = &tmp[k];
		gap = hypot(hypot(a->P[4 * (a->n - 1)] - b->P[0], a->P[4 * (a->n - 1) + 1] - b->P[1]),
		    a->P[4 * (a->n - 1) + 2] - b->P[2]);
		if (!(gap <= tol)) {
			dm_errf(r->e, r->name, d->line,
			    "entity 102 at D%ld: its curve %ld (D%ld) begins %s from where curve %ld ends, more than %s",
			    de, k + 1, d->members[k], num_text(gap).s, k, num_text(tol).s);
			goto done;
		}
	}
	if (mem_reserve((void **)&r->doc->obj, &r->objcap, (size_t)r->doc->nobj,
	    sizeof *r->doc->obj) < 0) {
		dm_errc(r->e, DM_ENOMEM, r->name, d->line, "out of memory");
		goto done;
	}
	ob = &r->doc->obj[r->doc->nobj];
	memset(ob, 0, sizeof *ob);
	ob->kind = DM_OBJ_CURVE;
	if (join(tmp, d->nmembers, p, &ob->curve) < 0) {
		dm_errc(r->e, DM_ENOMEM, r->name, d->line, "out of memory");
		goto done;
	}
	r->doc->nobj++;
	d->obj = r->doc->nobj;
	ob->head.file = r->name;
	ob->head.line = d->line;
	if (knots_check(ob->curve.n, ob->curve.p, ob->curve.U, r->e, r->name, d->line) < 0 ||
	    transform(r, d, ob) < 0 || set_name(r, d, ob) < 0)
		goto done;
	for (k = 0; k < d->nmembers; k++)
		if (r->de[(d->members[k] - 1) / 2].subord == 1)
			r->de[(d->members[k] - 1) / 2].consumed = 1;
	rc = 0;
done:
	for (k = 0; k < d->nmembers; k++)
		curve_free(&tmp[k]);
	free(tmp);
	return rc;
}

/*
 * The tolerance of a composite curve's joints: the file's resolution, or
 * without one 1e-9 of the largest coordinate of the curves read.
 */
static double
joint_tol(const struct reader *r)
{
	double big = 0;
	const double *P;
	size_t i, n;
	int j, k;

	if (r->resolution > 0)
		return r->resolution;
	for (j = 0; j < r->doc->nobj; j++) {
		P = dm_obj_points(&r->doc->obj[j], &n);
		for (i = 0; i < n; i++)
			for (k = 0; k < 3; k++)
				big = fmax(big, fabs(P[4 * i + (size_t)k]));
	}
	return 1e-9 * big;
}

/*
 * After the Terminate line: every entry's parameter data was there; the
 * matrices and names applied, the composite curves joined; the objects
 * put in the directory's order, without the curves that are parts of a
 * composite only.
 */
static int
finish(struct reader *r)
{
	struct dm_object *obj;
	size_t i;
	int n = 0;

	for (i = 0; i < r->nde; i++) {
		const struct de *d = &r->de[i];

		if (!d->seen && d->pointer > r->nsect[3])
			return dm_errf(r->e, r->name, d->line,
			    "entity at D%zu: parameter pointer P%ld is past the end (%ld parameter lines)",
			    2 * i + 1, d->pointer, r->nsect[3]);
		if (!d->seen)
			return dm_errf(r->e, r->name, d->line,
			    "entity at D%zu: no parameter line points back to it", 2 * i + 1);
	}
	for (i = 0; i < r->nde; i++) {
		const struct de *d = &r->de[i];

		if (d->obj != 0 && (transform(r, d, &r->doc->obj[d->obj - 1]) < 0 ||
		    set_name(r, d, &r->doc->obj[d->obj - 1]) < 0))
			return -1;
	}
	for (i = 0; i < r->nde; i++)
		if (r->de[i].type == 102 && r->de[i].members != NULL &&
		    composite(r, &r->de[i], joint_tol(r)) < 0)
			return -1;
	if (r->doc->nobj == 0)
		return 0;
	if ((obj = malloc((size_t)r->doc->nobj * sizeof *obj)) == NULL)
		return dm_errc(r->e, DM_ENOMEM, r->name, r->lineno, "out of memory");
	for (i = 0; i < r->nde; i++) {
		if (r->de[i].obj == 0)
			continue;
		if (r->de[i].consumed)
			curve_free(&r->doc->obj[r->de[i].obj - 1].curve);
		else
			obj[n++] = r->doc->obj[r->de[i].obj - 1];
	}
	free(r->doc->obj);
	r->doc->obj = obj;
	r->doc->nobj = n;
	return 0;
}

/* The Terminate line: its counts are the sections'. */
static int
terminate(struct reader *r)
{
	long v;
	int k;

	for (k = 0; k < 4; k++) {
		if (r->line[8 * k] != sections[k] || int_field(r, 8 * k + 1, 7, "count", &v) < 0)
			return dm_errf(r->e, r->name, r->lineno,
			    "terminate line: columns %d-%d are not '%c' and a count", 8 * k + 1,
			    8 * k + 8, sections[k]);
		if (v != r->nsect[k])
			return dm_errf(r->e, r->name, r->lineno,
			    "terminate line counts %ld %c lines, the file has %ld", v, sections[k],
			    r->nsect[k]);
	}
	return 0;
}

/* One line of the file, by its section. */
static int
file_line(struct reader *r, int *gdone)
{
	long de;
	int k;

	if ((k = line_kind(r)) < 0)
		return -1;
	if (k >= 2 && !*gdone) {
		*gdone = 1;
		if (global(r) < 0)
			return -1;
	}
	if (k == 3 && r->nsect[3] == 1 && r->nsect[2] % 2 == 1)
		return dm_errf(r->e, r->name, r->lineno - 1,
		    "directory entry without its second line");
	switch (k) {
	case 1:
		return global_line(r);
	case 2:
		return directory_line(r);
	case 3:
		if (int_field(r, 64, 8, "directory pointer", &de) < 0)
			return -1;
		return entity_line(r, de);
	case 4:
		if (r->nsect[2] % 2 == 1)
			return dm_errf(r->e, r->name, r->lineno - 1,
			    "directory entry without its second line");
		if (r->cur >= 0 && entity_end(r, r->nsect[3]) < 0)
			return -1;
		r->cur = -1;
		return terminate(r) < 0 ? -1 : finish(r);
	}
	return 0;
}

static void
reader_free(struct reader *r)
{
	size_t i;

	for (i = 0; i < r->nde; i++) {
		free(r->de[i].matrix);
		free(r->de[i].name);
		free(r->de[i].members);
	}
	free(r->de);
	free(r->global);
	free(r->pa.v);
	free(r->pa.vline);
}

int
iges_read(FILE *f, const char *name, struct dm_doc *doc, cad_warn_fn *warn,
    void *ctx, struct dm_err *e)
{
	struct reader r;
	int rc, gdone = 0;

	memset(&r, 0, sizeof r);
	memset(doc, 0, sizeof *doc);
	r.f = f;
	r.name = name;
	r.e = e;
	r.doc = doc;
	r.cur = -1;
	doc->file = name;
	while ((rc = read_line(&r)) > 0 && (rc = file_line(&r, &gdone)) == 0)
		;
	if (rc == 0 && r.sect != 4)
		rc = dm_errf(e, name, r.lineno, "the file ends before its terminate line");
	if (rc == 0)
		warnings(&r, warn, ctx);
	reader_free(&r);
	if (rc < 0)
		dm_doc_free(doc);
	return rc < 0 ? -1 : 0;
}
