/*
 * test_dxf.c - the DXF writer (dxf.h) on small documents made in memory,
 * read back here as group code/value pairs and checked against the DXF
 * reference and against values worked out by hand:
 *  - well formed: every code right-justified in three columns, every
 *    value of the type its code's range has (string, double, integer,
 *    hexadecimal handle), the sections in order, each TABLE closed, EOF
 *    last; R2000's handles unique, below $HANDSEED, every owner present;
 *  - layer names by the rule of dxf_layer_name (A-Z 0-9 $ - _, upper
 *    case, 31 bytes, "0" for none), one LAYER record per distinct name;
 *  - POLYLINE vertices of a degree-1 curve: its control points at its
 *    knots and their midpoints at half spans, exact in binary; with -e
 *    a straight curve keeps its corners only, a circle's chords stay
 *    within the tolerance (chord height R - sqrt(R^2 - L^2/4));
 *  - the polyface mesh and the 3DFACEs of the patch S(u, v) = (u, 2v, uv)
 *    at u, v in {0, 1/2, 1}, the face records indexing the grid's cells;
 *  - SPLINE: degree, counts, knots, weights and control points equal (as
 *    doubles) to the curve's; flags 4 rational, 8 planar with its normal;
 *  - extents: curves whose coordinates grow monotonically (so the box is
 *    that of the ends) and the patch's box;
 *  - the limits: a polyface past 32767 vertices and a drawing past
 *    DXF_MAXPOINTS refused, at the object's file and line.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "doc.h"
#include "dxf.h"
#include "files.h"
#include "objects.h"
#include "out.h"
#include "tap.h"

/* ---- documents in memory ---- */

static struct dm_object *
add_object(struct dm_doc *d, enum dm_obj_kind kind)
{
	struct dm_object *ob;

	d->obj = realloc(d->obj, sizeof *d->obj * (size_t)(d->nobj + 1));
	if (d->obj == NULL)
		exit(1);
	ob = &d->obj[d->nobj++];
	memset(ob, 0, sizeof *ob);
	ob->kind = kind;
	return ob;
}

/* The object's head, once its curve or surface is made (which clears it). */
static void
name_object(struct dm_object *ob, const char *name, long line)
{
	ob->head.name = name ? strdup(name) : NULL;
	ob->head.file = "mem.dm";
	ob->head.line = line;
}

static void
add_curve(struct dm_doc *d, const char *name, long line, int n, int p, const double *U,
    const double *P, int rational)
{
	struct dm_object *ob = add_object(d, DM_OBJ_CURVE);

	make_curve(&ob->curve, n, p, U, P, rational);
	name_object(ob, name, line);
}

static void
add_surface(struct dm_doc *d, const char *name, long line, int nu, int nv, int p, int q,
    const double *U, const double *V, const double *P)
{
	struct dm_object *ob = add_object(d, DM_OBJ_SURFACE);

	make_surface(&ob->surface, nu, nv, p, q, U, V, P, 0);
	name_object(ob, name, line);
}

/* ---- the drawing as pairs ---- */

struct pair {
	int code;
	char *val;
};

struct dxf {
	char *text;
	struct pair *g;
	int n;
};

/* How the DXF reference types a group code's value. */
enum vtype { V_STRING, V_DOUBLE, V_INT, V_HEX, V_BAD };

static enum vtype
code_type(int code)
{
	if (code == 5 || code == 105 || (code >= 320 && code <= 369))
		return V_HEX;
	if ((code >= 0 && code <= 9) || code == 100 || code == 102 || code == 999)
		return V_STRING;
	if ((code >= 10 && code <= 59) || (code >= 110 && code <= 149) ||
	    (code >= 210 && code <= 239))
		return V_DOUBLE;
	if ((code >= 60 && code <= 79) || (code >= 90 && code <= 99) ||
	    (code >= 170 && code <= 179) || (code >= 270 && code <= 289))
		return V_INT;
	return V_BAD;
}

/* The value s is well formed for its type; why says what is not. */
static int
value_ok(int code, const char *s, char *why, size_t size)
{
	char *end;

	switch (code_type(code)) {
	case V_STRING:
		if (code == 0 && (*s == '\0' || strspn(s, "ABCDEFGHIJKLMNOPQRSTUVWXYZ_0123456789") != strlen(s)))
			break;
		return 1;
	case V_DOUBLE: {
		double x = strtod(s, &end);

		if (*s != '\0' && *end == '\0' && isfinite(x) && strchr(s, ' ') == NULL)
			return 1;
		break;
	}
	case V_INT: {
		long v = strtol(s, &end, 10);

		if (*s != '\0' && *end == '\0' && strchr(s, ' ') == NULL &&
		    (code < 60 || code > 79 || (v >= -32768 && v <= 32767)))
			return 1;
		break;
	}
	case V_HEX:
		if (*s != '\0' && strspn(s, "0123456789ABCDEF") == strlen(s))
			return 1;
		break;
	case V_BAD:
		break;
	}
	snprintf(why, size, "group %d: value \"%.40s\"", code, s);
	return 0;
}

/*
 * Split the text into pairs; 0 and why filled when it is not a sequence
 * of well-formed pairs ending in "0 EOF".
 */
static int
parse(char *text, size_t len, struct dxf *x, char *why, size_t size)
{
	char *line = text, *nl;
	int cap = 0;

	x->text = text;
	x->g = NULL;
	x->n = 0;
	if (len == 0 || text[len - 1] != '\n' || memchr(text, '\r', len) != NULL ||
	    strlen(text) != len) {
		snprintf(why, size, "not LF-ended lines of text");
		return 0;
	}
	while (*line != '\0') {
		char *val, *end, buf[16];
		long code;

		nl = strchr(line, '\n');
		*nl = '\0';
		val = nl + 1;
		if (*val == '\0') {
			snprintf(why, size, "a group code without a value: \"%s\"", line);
			return 0;
		}
		nl = strchr(val, '\n');
		*nl = '\0';
		code = strtol(line, &end, 10);
		snprintf(buf, sizeof buf, "%3ld", code);
		if (*end != '\0' || strcmp(buf, line) != 0 || code < 0 || code > 1071) {
			snprintf(why, size, "pair %d: group code \"%s\" is not an integer in 3 columns", x->n, line);
			return 0;
		}
		if (!value_ok((int)code, val, why, size))
			return 0;
		if (x->n == cap) {
			cap = cap ? 2 * cap : 1024;
			if ((x->g = realloc(x->g, sizeof *x->g * (size_t)cap)) == NULL)
				exit(1);
		}
		x->g[x->n].code = (int)code;
		x->g[x->n].val = val;
		x->n++;
		line = nl + 1;
	}
	if (x->n == 0 || x->g[x->n - 1].code != 0 || strcmp(x->g[x->n - 1].val, "EOF") != 0) {
		snprintf(why, size, "the last pair is not 0 EOF");
		return 0;
	}
	return 1;
}

/* The drawing of doc with opt, parsed; 0 when it cannot be made or is malformed. */
static int
drawing(const struct dm_doc *doc, const struct dxf_opts *opt, struct dxf *x, const char *what)
{
	char path[] = "/tmp/test_dxf.XXXXXX", why[200];
	struct dxf_drawing d;
	struct dm_out o;
	struct dm_err e;
	char *s;
	size_t n;
	int fd = mkstemp(path), good;

	memset(x, 0, sizeof *x);
	if (fd < 0)
		return 0;
	close(fd);
	if (dxf_prepare(doc, opt, &d, &e) < 0) {
		ok(0, "%s: dxf_prepare: %s", what, e.msg);
		remove(path);
		return 0;
	}
	if (out_open(&o, path, &e) < 0) {
		dxf_free(&d);
		remove(path);
		return 0;
	}
	dxf_write(&o, &d);
	dxf_free(&d);
	s = out_close(&o, 1, &e) == 0 ? slurp(path, &n) : NULL;
	remove(path);
	if (s == NULL) {
		ok(0, "%s: the drawing could not be written", what);
		return 0;
	}
	good = parse(s, n, x, why, sizeof why);
	if (!ok(good, "%s: well-formed group code/value pairs, 0 EOF last", what))
		diag("%s", why);
	return good;
}

static void
drop(struct dxf *x)
{
	free(x->text);
	free(x->g);
	memset(x, 0, sizeof *x);
}

/* The names of the sections, in order, separated by ' '; "?" when unbalanced. */
static void
sections(const struct dxf *x, char *buf, size_t size)
{
	size_t len = 0;
	int i, open = 0, bad = 0, tables = 0;

	buf[0] = '\0';
	for (i = 0; i < x->n; i++) {
		if (x->g[i].code != 0)
			continue;
		if (strcmp(x->g[i].val, "SECTION") == 0) {
			if (open || i + 1 >= x->n || x->g[i + 1].code != 2)
				bad = 1;
			else
				len += (size_t)snprintf(buf + len, size - len, "%s%s", len ? " " : "",
				    x->g[i + 1].val);
			open = 1;
		} else if (strcmp(x->g[i].val, "ENDSEC") == 0) {
			if (!open || tables)
				bad = 1;
			open = 0;
		} else if (strcmp(x->g[i].val, "TABLE") == 0) {
			if (!open || tables)
				bad = 1;
			tables = 1;
		} else if (strcmp(x->g[i].val, "ENDTAB") == 0) {
			if (!tables)
				bad = 1;
			tables = 0;
		} else if (strcmp(x->g[i].val, "EOF") == 0) {
			if (open || i != x->n - 1)
				bad = 1;
		} else if (!open)
			bad = 1;
	}
	if (bad || open)
		snprintf(buf, size, "?");
}

/* The index of the pair "0 type" number k (from 0) at or after from, or -1. */
static int
entity_at(const struct dxf *x, const char *type, int k, int from)
{
	int i;

	for (i = from; i < x->n; i++)
		if (x->g[i].code == 0 && strcmp(x->g[i].val, type) == 0 && k-- == 0)
			return i;
	return -1;
}

/* The end of the entity that starts at pair i: the next code 0. */
static int
entity_end(const struct dxf *x, int i)
{
	for (i++; i < x->n && x->g[i].code != 0; i++)
		;
	return i;
}

/* The value of the first group code in the entity at i, or NULL. */
static const char *
group(const struct dxf *x, int i, int code)
{
	int end = entity_end(x, i);

	for (i++; i < end; i++)
		if (x->g[i].code == code)
			return x->g[i].val;
	return NULL;
}

static long
group_int(const struct dxf *x, int i, int code)
{
	const char *s = group(x, i, code);

	return s ? strtol(s, NULL, 10) : -999999;
}

/* Every value of code in the entity at i, as doubles into v (at most max); their number. */
static int
groups(const struct dxf *x, int i, int code, double *v, int max)
{
	int end = entity_end(x, i), n = 0;

	for (i++; i < end; i++)
		if (x->g[i].code == code && n < max)
			v[n++] = strtod(x->g[i].val, NULL);
	return n;
}

/* The point of groups code, code + 10, code + 20 in the entity at i. */
static int
point(const struct dxf *x, int i, int code, double p[3])
{
	double v[3][1];
	int k;

	for (k = 0; k < 3; k++)
		if (groups(x, i, code + 10 * k, v[k], 1) != 1)
			return 0;
	for (k = 0; k < 3; k++)
		p[k] = v[k][0];
	return 1;
}

/* The point after header variable name ($EXTMIN), groups 10 20 30. */
static int
header_point(const struct dxf *x, const char *name, double p[3])
{
	int i;

	for (i = 0; i + 3 < x->n; i++)
		if (x->g[i].code == 9 && strcmp(x->g[i].val, name) == 0 &&
		    x->g[i + 1].code == 10 && x->g[i + 2].code == 20 && x->g[i + 3].code == 30) {
			p[0] = strtod(x->g[i + 1].val, NULL);
			p[1] = strtod(x->g[i + 2].val, NULL);
			p[2] = strtod(x->g[i + 3].val, NULL);
			return 1;
		}
	return 0;
}

static int
same3(const double *a, const double *b)
{
	return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/* The values of group 2 of every LAYER record, separated by ' '. */
static void
layer_table(const struct dxf *x, char *buf, size_t size)
{
	size_t len = 0;
	int i = -1, k = 0;

	buf[0] = '\0';
	while ((i = entity_at(x, "LAYER", 0, i + 1)) >= 0) {
		const char *name = group(x, i, 2);

		if (name != NULL)
			len += (size_t)snprintf(buf + len, size - len, "%s%s", k++ ? " " : "", name);
	}
}

/* The layer (group 8) of each entity of type, separated by ' '. */
static void
layers_of(const struct dxf *x, const char *type, char *buf, size_t size)
{
	size_t len = 0;
	int i = -1, k = 0;

	buf[0] = '\0';
	while ((i = entity_at(x, type, 0, i + 1)) >= 0) {
		const char *l = group(x, i, 8);

		len += (size_t)snprintf(buf + len, size - len, "%s%s", k++ ? " " : "", l ? l : "(none)");
	}
}

/* ---- the tests ---- */

static void
test_layer_name(void)
{
	static const struct { const char *in, *want; } t[] = {
		{ NULL, "0" },
		{ "", "0" },
		{ "abc", "ABC" },
		{ "A-Z_09$", "A-Z_09$" },
		{ "my.pot:v2", "MY_POT_V2" },
		{ "a b\tc", "A_B_C" },
		{ "caf\xc3\xa9", "CAF__" },
		{ "abcdefghijklmnopqrstuvwxyz0123456789", "ABCDEFGHIJKLMNOPQRSTUVWXYZ01234" },
	};
	char out[DXF_MAXLAYER + 1];
	size_t i;

	for (i = 0; i < sizeof t / sizeof t[0]; i++) {
		memset(out, 'Q', sizeof out);
		dxf_layer_name(t[i].in, out);
		ok(memchr(out, '\0', sizeof out) != NULL && strcmp(out, t[i].want) == 0,
		    "layer name of \"%s\" is \"%s\" (got \"%.*s\")", t[i].in ? t[i].in : "(null)",
		    t[i].want, (int)sizeof out, out);
	}
}

/*
 * A degree-1 curve with knots 0 0 0.5 1 1 interpolates its control points
 * at 0, 0.5, 1 and runs straight between them.
 */
static const double LU[] = { 0, 0, 0.5, 1, 1 };
static const double LP[] = { 0, 0, 0, 1,  2, 1, -1, 1,  4, -3, 0.5, 1 };

static void
test_polyline(void)
{
	/* at t = 0 .25 .5 .75 1: the corners and the midpoints between */
	static const double want[5][3] = {
		{ 0, 0, 0 }, { 1, 0.5, -0.5 }, { 2, 1, -1 }, { 3, -1, -0.25 }, { 4, -3, 0.5 },
	};
	static const double lo[3] = { 0, -3, -1 }, hi[3] = { 4, 1, 0.5 };
	struct dxf_opts opt = { 0, 0, 1, 1, 1, 0 };
	struct dm_doc doc = { "mem.dm", NULL, 0, NULL, 0 };
	char buf[512];
	struct dxf x;
	int per, i, k, bad, pl;
	double p[3], e0[3], e1[3];

	add_curve(&doc, "my.pot:v2", 3, 3, 1, LU, LP, 0);
	add_curve(&doc, NULL, 9, 3, 1, LU, LP, 0);
	add_curve(&doc, "My-Pot:v2", 20, 3, 1, LU, LP, 0);
	add_curve(&doc, "MY.POT v2", 30, 3, 1, LU, LP, 0);
	/* '$' sorts before '0': "0" must still come first, once */
	add_curve(&doc, "$pot", 40, 3, 1, LU, LP, 0);
	for (per = 1; per <= 2; per++) {
		opt.ncurve = per;
		snprintf(buf, sizeof buf, "R12, %d point(s) a span", per);
		if (!drawing(&doc, &opt, &x, buf))
			continue;
		sections(&x, buf, sizeof buf);
		ok(strcmp(buf, "HEADER TABLES BLOCKS ENTITIES") == 0,
		    "R12: sections HEADER TABLES BLOCKS ENTITIES, each TABLE closed (%s)", buf);
		i = entity_at(&x, "SECTION", 0, 0);
		ok(x.g[i + 2].code == 9 && strcmp(x.g[i + 2].val, "$ACADVER") == 0 &&
		    strcmp(x.g[i + 3].val, "AC1009") == 0, "R12: $ACADVER AC1009 first");
		for (bad = 0, i = 0; i < x.n; i++)
			if (x.g[i].code == 5 || x.g[i].code == 330 || x.g[i].code == 100)
				bad++;
		ok(bad == 0, "R12: no handles, owners or subclass markers (%d)", bad);
		layers_of(&x, "POLYLINE", buf, sizeof buf);
		ok(strcmp(buf, "MY_POT_V2 0 MY-POT_V2 MY_POT_V2 $POT") == 0,
		    "each curve's POLYLINE on its layer (%s)", buf);
		layer_table(&x, buf, sizeof buf);
		ok(strcmp(buf, "0 $POT MY-POT_V2 MY_POT_V2") == 0,
		    "the LAYER table: \"0\", then each name once, sorted (%s)", buf);
		i = entity_at(&x, "TABLE", 0, 0);
		while (i >= 0 && (group(&x, i, 2) == NULL || strcmp(group(&x, i, 2), "LAYER") != 0))
			i = entity_at(&x, "TABLE", 0, i + 1);
		ok(i >= 0 && group_int(&x, i, 70) == 4, "the LAYER table counts its 4 records");
		/* the vertices of each POLYLINE, to its SEQEND */
		for (bad = 0, pl = 0; pl < 5; pl++) {
			int v = 0, j;

			i = entity_at(&x, "POLYLINE", pl, 0);
			if (i < 0 || group_int(&x, i, 70) != 8 || group_int(&x, i, 66) != 1) {
				bad++;
				continue;
			}
			for (j = entity_end(&x, i); j < x.n && strcmp(x.g[j].val, "VERTEX") == 0;
			    j = entity_end(&x, j), v++)
				if (v > 4 || !point(&x, j, 10, p) || !same3(p, want[v * (3 - per)]) ||
				    group_int(&x, j, 70) != 32)
					bad++;
			if (v != 2 * per + 1 || j >= x.n || strcmp(x.g[j].val, "SEQEND") != 0)
				bad++;
		}
		ok(bad == 0, "%d point(s) a span: each POLYLINE (70 = 8) has the %d vertices (70 = 32) "
		    "worked out by hand, exactly, then SEQEND", per, 2 * per + 1);
		ok(header_point(&x, "$EXTMIN", e0) && header_point(&x, "$EXTMAX", e1) &&
		    same3(e0, lo) && same3(e1, hi),
		    "extents: (0, -3, -1) to (4, 1, 0.5), the vertices' box");
		drop(&x);
	}
	/* -e: a straight curve needs no point between its corners */
	opt.ncurve = 0;
	opt.tol = 0.1;
	if (drawing(&doc, &opt, &x, "R12 -e 0.1")) {
		for (bad = 0, k = 0; k < 3; k++) {
			i = entity_at(&x, "VERTEX", k, 0);
			if (i < 0 || !point(&x, i, 10, p) || !same3(p, want[2 * k]))
				bad++;
		}
		i = entity_at(&x, "VERTEX", 2, 0);
		ok(bad == 0 && i >= 0 && strcmp(x.g[entity_end(&x, i)].val, "SEQEND") == 0,
		    "-e: a straight curve is its three corners");
		drop(&x);
	}
	dm_doc_free(&doc);
}

/* The full circle of radius 3 (NURBS Book sec. 7.5), corner weights sqrt(2)/2. */
static void
add_circle(struct dm_doc *doc, const char *name, long line, double r)
{
	static const double U[] = { 0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1 };
	static const double xy[9][2] = {
		{ 1, 0 }, { 1, 1 }, { 0, 1 }, { -1, 1 }, { -1, 0 }, { -1, -1 }, { 0, -1 }, { 1, -1 }, { 1, 0 },
	};
	double P[36];
	int i;

	for (i = 0; i < 9; i++) {
		P[4 * i + 0] = r * xy[i][0];
		P[4 * i + 1] = r * xy[i][1];
		P[4 * i + 2] = 0;
		P[4 * i + 3] = i % 2 ? sqrt(0.5) : 1.0;
	}
	add_curve(doc, name, line, 9, 2, U, P, 1);
}

static void
test_chords(void)
{
	static const double tols[] = { 0.1, 1e-3, 1e-6 };
	struct dxf_opts opt = { 0, 0, 0, 1, 1, 0 };
	struct dm_doc doc = { "mem.dm", NULL, 0, NULL, 0 };
	struct dxf x;
	char what[64];
	size_t t;
	int i, n, off;
	double p[3], q[3], worst;

	add_circle(&doc, "ring", 1, 3);
	for (t = 0; t < sizeof tols / sizeof tols[0]; t++) {
		opt.tol = tols[t];
		snprintf(what, sizeof what, "-e %g on a circle of radius 3", tols[t]);
		if (!drawing(&doc, &opt, &x, what))
			continue;
		worst = 0;
		for (n = off = 0; (i = entity_at(&x, "VERTEX", n, 0)) >= 0; n++) {
			if (!point(&x, i, 10, p) || fabs(hypot(p[0], p[1]) - 3) > 1e-12 || p[2] != 0)
				off++;
			if (n > 0) {
				double l = hypot(p[0] - q[0], p[1] - q[1]);

				worst = fmax(worst, 3 - sqrt(9 - l * l / 4));
			}
			memcpy(q, p, sizeof q);
		}
		ok(off == 0 && n > 8 && worst <= tols[t] && worst > tols[t] / 16,
		    "%s: %d vertices on it, every chord within the tolerance, none needlessly short "
		    "(worst %.3g)", what, n, worst);
		drop(&x);
	}
	dm_doc_free(&doc);
}

/* S(u, v) = (u, 2v, uv): the bilinear patch of these corners. */
static const double SU[] = { 0, 0, 1, 1 }, SV[] = { 0, 0, 1, 1 };
static const double SP[] = { 0, 0, 0, 1,  0, 2, 0, 1,  1, 0, 0, 1,  1, 2, 1, 1 };

static void
test_mesh(void)
{
	static const double lo[3] = { 0, 0, 0 }, hi[3] = { 1, 2, 1 };
	struct dxf_opts opt = { 0, 0, 1, 2, 2, 0 };
	struct dm_doc doc = { "mem.dm", NULL, 0, NULL, 0 };
	double p[3], e0[3], e1[3];
	struct dxf x;
	int i, j, k, bad, cell;

	add_surface(&doc, "patch", 4, 2, 2, 1, 1, SU, SV, SP);
	if (drawing(&doc, &opt, &x, "polyface mesh")) {
		i = entity_at(&x, "POLYLINE", 0, 0);
		ok(i >= 0 && group_int(&x, i, 70) == 64 && group_int(&x, i, 71) == 9 &&
		    group_int(&x, i, 72) == 4 && strcmp(group(&x, i, 8), "PATCH") == 0,
		    "mesh: a polyface (70 = 64) of 9 vertices and 4 faces on layer PATCH");
		/* vertex i * 3 + j is S(i/2, j/2) = (i/2, j, ij/4) */
		for (bad = 0, k = 0; k < 9; k++) {
			double want[3] = { (k / 3) / 2.0, k % 3, (k / 3) * (k % 3) / 4.0 };

			j = entity_at(&x, "VERTEX", k, 0);
			if (j < 0 || group_int(&x, j, 70) != 192 || !point(&x, j, 10, p) || !same3(p, want))
				bad++;
		}
		ok(bad == 0, "mesh: the 9 vertices (70 = 192) are S(u, v) at u, v in {0, 1/2, 1}, v fastest");
		/* cell (i, j): vertices i*3+j, (i+1)*3+j, (i+1)*3+j+1, i*3+j+1, from 1 */
		for (bad = 0, cell = 0; cell < 4; cell++) {
			int a = cell / 2, b = cell % 2;
			long want[4] = { a * 3 + b + 1, (a + 1) * 3 + b + 1, (a + 1) * 3 + b + 2, a * 3 + b + 2 };

			j = entity_at(&x, "VERTEX", 9 + cell, 0);
			if (j < 0 || group_int(&x, j, 70) != 128)
				bad++;
			else
				for (k = 0; k < 4; k++)
					if (group_int(&x, j, 71 + k) != want[k])
						bad++;
		}
		ok(bad == 0, "mesh: 4 face records (70 = 128) each indexing its cell's corners, from 1");
		ok(entity_at(&x, "VERTEX", 13, 0) < 0 &&
		    strcmp(x.g[entity_end(&x, entity_at(&x, "VERTEX", 12, 0))].val, "SEQEND") == 0,
		    "mesh: then SEQEND");
		ok(header_point(&x, "$EXTMIN", e0) && header_point(&x, "$EXTMAX", e1) &&
		    same3(e0, lo) && same3(e1, hi), "mesh: extents (0, 0, 0) to (1, 2, 1)");
		drop(&x);
	}
	opt.faces = 1;
	if (drawing(&doc, &opt, &x, "3DFACEs")) {
		ok(entity_at(&x, "POLYLINE", 0, 0) < 0 && entity_at(&x, "VERTEX", 0, 0) < 0 &&
		    entity_at(&x, "3DFACE", 3, 0) >= 0 && entity_at(&x, "3DFACE", 4, 0) < 0,
		    "faces: 4 3DFACEs, no polyface");
		for (bad = 0, cell = 0; cell < 4; cell++) {
			int a = cell / 2, b = cell % 2;
			int corner[4][2] = { { a, b }, { a + 1, b }, { a + 1, b + 1 }, { a, b + 1 } };

			j = entity_at(&x, "3DFACE", cell, 0);
			for (k = 0; k < 4; k++) {
				double u = corner[k][0] / 2.0, v = corner[k][1] / 2.0;
				double want[3] = { u, 2 * v, u * v };

				if (j < 0 || !point(&x, j, 10 + k, p) || !same3(p, want))
					bad++;
			}
		}
		ok(bad == 0, "faces: each 3DFACE's corners 10..13 are its cell's, in the order of the mesh");
		drop(&x);
	}
	dm_doc_free(&doc);
}

/* A cubic whose coordinates all grow along it, not in one plane, uneven knots. */
static const double CU[] = { 0, 0, 0, 0, 0.3, 0.5, 1, 1, 1, 1 };
static const double CP[] = {
	0, 0, 0, 1,  1, 0.5, 2, 1,  1.5, 2, 2.5, 1,  3, 2.5, 3, 1,  3.5, 4, 5, 1,  5, 5, 6, 1,
};
/* The rational quarter circle of radius 2 in z = 0. */
static const double QU[] = { 0, 0, 0, 1, 1, 1 };
static const double QP[] = { 2, 0, 0, 1,  2, 2, 0, 0.70710678118654757,  0, 2, 0, 1 };

/* The SPLINE at pair i holds curve c exactly; why says what differs. */
static int
spline_is(const struct dxf *x, int i, const struct dm_curve *c, char *why, size_t size)
{
	double v[64], p[64][3];
	int n, k, m = c->n + c->p + 1;

	if (group_int(x, i, 71) != c->p || group_int(x, i, 72) != m || group_int(x, i, 73) != c->n) {
		snprintf(why, size, "degree or counts");
		return 0;
	}
	n = groups(x, i, 40, v, 64);
	for (k = 0; k < m && n == m; k++)
		if (v[k] != c->U[k])
			n = -1;
	if (n != m) {
		snprintf(why, size, "knots");
		return 0;
	}
	n = groups(x, i, 41, v, 64);
	for (k = 0; k < c->n && n == c->n; k++)
		if (v[k] != c->P[4 * k + 3])
			n = -1;
	if (n != (c->rational ? c->n : 0)) {
		snprintf(why, size, "weights");
		return 0;
	}
	for (k = 0; k < 3; k++) {
		double col[64];

		if (groups(x, i, 10 + 10 * k, col, 64) != c->n) {
			snprintf(why, size, "number of control points");
			return 0;
		}
		for (n = 0; n < c->n; n++)
			p[n][k] = col[n];
	}
	for (n = 0; n < c->n; n++)
		if (!same3(p[n], c->P + 4 * n)) {
			snprintf(why, size, "control point %d", n);
			return 0;
		}
	return 1;
}

static void
test_spline(void)
{
	static const double lo[3] = { 0, 0, 0 }, hi[3] = { 5, 5, 6 };
	struct dxf_opts opt = { 1, 0, 1, 1, 1, 0 };
	struct dm_doc doc = { "mem.dm", NULL, 0, NULL, 0 };
	double e0[3], e1[3], nrm[3];
	char buf[512], why[64];
	struct dxf x;
	int i, j;

	add_curve(&doc, "cubic", 1, 6, 3, CU, CP, 0);
	add_curve(&doc, "quarter", 9, 3, 2, QU, QP, 1);
	add_surface(&doc, "patch", 20, 2, 2, 1, 1, SU, SV, SP);
	if (!drawing(&doc, &opt, &x, "R2000"))
		goto done;
	sections(&x, buf, sizeof buf);
	ok(strcmp(buf, "HEADER CLASSES TABLES BLOCKS ENTITIES OBJECTS") == 0,
	    "R2000: sections HEADER CLASSES TABLES BLOCKS ENTITIES OBJECTS (%s)", buf);
	i = entity_at(&x, "SECTION", 0, 0);
	ok(strcmp(x.g[i + 3].val, "AC1015") == 0, "R2000: $ACADVER AC1015");
	for (j = 0; j < 2; j++) {
		const struct dm_curve *c = &doc.obj[j].curve;

		i = entity_at(&x, "SPLINE", j, 0);
		if (!ok(i >= 0 && spline_is(&x, i, c, why, sizeof why),
		    "SPLINE %d: degree, counts, knots, %sand control points are the curve's, as doubles",
		    j + 1, c->rational ? "weights " : "no weights "))
			diag("%s differ", i >= 0 ? why : "no SPLINE:");
	}
	i = entity_at(&x, "SPLINE", 0, 0);
	ok(group_int(&x, i, 70) == 0 && group(&x, i, 210) == NULL,
	    "the cubic in no plane: flags 0, no normal");
	i = entity_at(&x, "SPLINE", 1, 0);
	ok(group_int(&x, i, 70) == 12 && point(&x, i, 210, nrm) && nrm[0] == 0 && nrm[1] == 0 &&
	    nrm[2] == 1, "the quarter circle: flags 4 + 8 (rational, planar), normal (0, 0, 1)");
	layers_of(&x, "SPLINE", buf, sizeof buf);
	ok(strcmp(buf, "CUBIC QUARTER") == 0, "the SPLINEs on their layers (%s)", buf);
	ok(entity_at(&x, "SPLINE", 2, 0) < 0 && entity_at(&x, "POLYLINE", 0, 0) >= 0,
	    "the surface is still a mesh");
	ok(header_point(&x, "$EXTMIN", e0) && header_point(&x, "$EXTMAX", e1) &&
	    same3(e0, lo) && same3(e1, hi),
	    "extents (0, 0, 0) to (5, 5, 6): the ends of the growing cubic hold every other point");
	/* handles: unique, below $HANDSEED, every owner one of them (or 0) */
	{
		unsigned long h[4096], seed = 0;
		int nh = 0, dup = 0, orphan = 0, k, owners = 0;

		for (i = 0; i < x.n; i++) {
			/* $HANDSEED's value is a group 5 too, and no handle */
			if (x.g[i].code == 9 && strcmp(x.g[i].val, "$HANDSEED") == 0 && i + 1 < x.n) {
				seed = strtoul(x.g[++i].val, NULL, 16);
				continue;
			}
			if ((x.g[i].code == 5 || x.g[i].code == 105) && nh < 4096) {
				unsigned long v = strtoul(x.g[i].val, NULL, 16);

				for (k = 0; k < nh; k++)
					if (h[k] == v)
						dup++;
				h[nh++] = v;
			}
		}
		for (i = 0; i < x.n; i++)
			if (x.g[i].code == 330 || x.g[i].code == 350) {
				unsigned long v = strtoul(x.g[i].val, NULL, 16);

				owners++;
				for (k = 0; k < nh && h[k] != v; k++)
					;
				if (v != 0 && k == nh)
					orphan++;
			}
		for (k = 0, j = 0; k < nh; k++)
			if (h[k] == 0 || h[k] >= seed)
				j++;
		ok(nh > 30 && dup == 0 && j == 0 && orphan == 0 && owners > 30,
		    "R2000: %d handles, unique (%d twice), nonzero and below $HANDSEED %lX (%d not), "
		    "%d owners all present (%d not)", nh, dup, seed, j, owners, orphan);
	}
	drop(&x);
done:
	dm_doc_free(&doc);
}

static void
test_limits(void)
{
	struct dxf_opts opt = { 0, 0, 1, 200, 200, 0 };
	struct dm_doc doc = { "mem.dm", NULL, 0, NULL, 0 };
	struct dxf_drawing d;
	struct dm_err e;
	int rc;

	add_curve(&doc, "line", 3, 3, 1, LU, LP, 0);
	add_surface(&doc, "patch", 12, 2, 2, 1, 1, SU, SV, SP);
	memset(&e, 0, sizeof e);
	rc = dxf_prepare(&doc, &opt, &d, &e);
	ok(rc == -1 && e.cls == DM_ELIMIT && e.line == 12 && e.file != NULL &&
	    strcmp(e.file, "mem.dm") == 0 && strstr(e.msg, "polyface") != NULL &&
	    strstr(e.msg, "201 x 201") != NULL,
	    "a polyface of 201 x 201 vertices is refused at the surface's line (%s:%ld: %s)",
	    e.file ? e.file : "?", e.line, e.msg);
	opt.faces = 1;
	rc = dxf_prepare(&doc, &opt, &d, &e);
	ok(rc == 0 && d.nitem == 2 && d.item[1].rows == 201 && d.item[1].cols == 201 &&
	    d.item[1].npts == 201 * 201, "as 3DFACEs the same grid is drawn");
	if (rc == 0)
		dxf_free(&d);
	opt.faces = 0;
	opt.nu = opt.nv = 1;
	opt.ncurve = DXF_MAXPOINTS;
	memset(&e, 0, sizeof e);
	rc = dxf_prepare(&doc, &opt, &d, &e);
	ok(rc == -1 && e.line == 3 && strstr(e.msg, "2000000") != NULL,
	    "2 spans of 2000000 points are refused at the curve's line (%ld: %s)", e.line, e.msg);
	opt.ncurve = DXF_MAXPOINTS / 2 - 1;
	rc = dxf_prepare(&doc, &opt, &d, &e);
	ok(rc == -1 && e.line == 12 && strstr(e.msg, "2000000") != NULL,
	    "a curve that leaves too few points for the surface: refused at the surface (%ld: %s)",
	    e.line, e.msg);
	dm_doc_free(&doc);
}

int
main(void)
{
	test_layer_name();
	test_polyline();
	test_chords();
	test_mesh();
	test_spline();
	test_limits();
	return tap_done("test_dxf");
}
