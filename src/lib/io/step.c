/*
 * step.c - STEP (ISO 10303-21) files of AP214 geometry: the writer (a
 * document's curves and surfaces as B-spline instances, in the
 * representation, context and product that readers transfer) and the
 * reader.
 *
 * Writer: one pass; the geometry first, each control point then the
 * B-spline that refers to it, then the set, the context and the product
 * structure, so that every reference is to an instance already written.
 * Lines are broken between tokens before column 80.
 *
 * Reader: one pass over the text.  The instances are kept in a table by
 * id (a forward reference makes an entry that its definition fills);
 * points as their coordinates only, and the parameters of the instances
 * whose type the reader uses (the B-splines and the structure that holds
 * them) as a flat array of values.  The parameters of every other
 * instance are scanned, their references noted, and not kept.  After the
 * last instance: every reference resolved, the structure walked from the
 * shape representations, the B-splines converted.
 */
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "basis.h"
#include "dmlimits.h"
#include "mem.h"
#include "num.h"
#include "shape.h"
#include "step.h"

/* ---- the writer ---- */

#define WIDTH	80	/* the longest line written, its ";" included, unless a token is longer */

struct wr {
	struct dm_out *o;
	int col;
	long id;		/* the last instance's id */
};

/* The SI prefix of each cad_unit's length unit (the inch: millimetres converted). */
static const char *const prefix[CAD_NUNIT] = { ".MILLI.", ".CENTI.", "$", NULL };

/* A token: on the next line, indented, when it would pass WIDTH. */
static void
tok(struct wr *w, const char *t, size_t n)
{
	if (w->col > 0 && w->col + (int)n >= WIDTH) {
		out_str(w->o, "\n  ");
		w->col = 2;
	}
	out_bytes(w->o, t, n);
	w->col += (int)n;
}

/* Text of tokens: broken after each comma outside a string. */
static void
puts_(struct wr *w, const char *t)
{
	size_t k;
	int quoted = 0;

	while (*t != '\0') {
		for (k = 0; t[k] != '\0' && (quoted || t[k] != ','); k++)
			if (t[k] == '\'')
				quoted = !quoted;
		k += t[k] == ',';
		tok(w, t, k);
		t += k;
	}
}

/* The end of an instance: ";" and the line. */
static void
end_inst(struct wr *w)
{
	out_str(w->o, ";\n");
	w->col = 0;
}

/* "#N=" of a new instance; its id. */
static long
begin_inst(struct wr *w)
{
	char t[32];
	int n;

	w->id++;
	t[0] = '#';
	n = num_format_long(t + 1, w->id) + 1;
	t[n++] = '=';
	tok(w, t, (size_t)n);
	return w->id;
}

/* A reference, then the delimiter d (0 for none). */
static void
ref(struct wr *w, long id, int d)
{
	char t[32];
	int n;

	/* the integers without printf, whose format parsing cost more than they */
	t[0] = '#';
	n = num_format_long(t + 1, id) + 1;
	if (d)
		t[n++] = (char)d;
	tok(w, t, (size_t)n);
}

static void
int_(struct wr *w, long v, int d)
{
	char t[32];
	int n = num_format_long(t, v);

	if (d)
		t[n++] = (char)d;
	tok(w, t, (size_t)n);
}

/* A real, always with its point, then d (0 for none). */
static void
real(struct wr *w, double x, int d)
{
	char t[NUM_MAXLEN + 4];
	int n = num_format_real(t, x);

	if (d)
		t[n++] = (char)d;
	tok(w, t, (size_t)n);
}

/*
 * A string constant: a quote doubled, a backslash doubled (it begins
 * Part 21's escapes), a byte other than printable ASCII as '_'; then d.
 */
static void
string(struct wr *w, const char *s, int d)
{
	char t[2 * DM_MAXLINE + 8];
	size_t n = 0;

	t[n++] = '\'';
	for (; *s != '\0' && n < sizeof t - 4; s++) {
		if (*s == '\'' || *s == '\\')
			t[n++] = *s;
		t[n++] = *s >= ' ' && *s < 0x7f ? *s : '_';
	}
	t[n++] = '\'';
	if (d)
		t[n++] = (char)d;
	tok(w, t, n);
}

/*
 * The distinct knots of U (m of them) as a list: their multiplicities
 * (mult 1) or their values (mult 0).
 */
static void
knots(struct wr *w, const double *U, int m, int mult)
{
	int i, k;

	puts_(w, "(");
	for (i = 0; i < m; i = k) {
		for (k = i + 1; k < m && U[k] == U[i]; k++)
			;
		if (mult)
			int_(w, k - i, k < m ? ',' : 0);
		else
			real(w, U[i], k < m ? ',' : 0);
	}
	puts_(w, ")");
}

static const char *
logical(int b)
{
	return b ? ".T.," : ".F.,";
}

/* The n points of P (4 numbers apart) as CARTESIAN_POINTs: the first one's id. */
static long
points(struct wr *w, const double *P, size_t n)
{
	size_t i;
	long first = w->id + 1;

	for (i = 0; i < n; i++) {
		begin_inst(w);
		puts_(w, "CARTESIAN_POINT('',(");
		real(w, P[4 * i], ',');
		real(w, P[4 * i + 1], ',');
		real(w, P[4 * i + 2], 0);
		puts_(w, "))");
		end_inst(w);
	}
	return first;
}

/* Ids first .. first + n - 1 as a list's elements. */
static void
refs(struct wr *w, long first, long n)
{
	long i;

	for (i = 0; i < n; i++)
		ref(w, first + i, i + 1 < n ? ',' : 0);
}

/*
 * A curve: B_SPLINE_CURVE_WITH_KNOTS (name, degree, control points,
 * form, closed, self-intersecting, multiplicities, knots, knot type), or
 * for a rational curve the complex instance of its supertypes with
 * RATIONAL_B_SPLINE_CURVE's weights, the partial types in alphabetical
 * order as Part 21 wants them.
 */
static long
curve(struct wr *w, const struct dm_curve *c)
{
	long first = points(w, c->P, (size_t)c->n), id;
	const char *name = c->name ? c->name : "";
	int closed = shape_curve_closed(c, 1e-12 * shape_extent(c->P, (size_t)c->n)), i;

	id = begin_inst(w);
	if (c->rational) {
		puts_(w, "(BOUNDED_CURVE()");
		puts_(w, "B_SPLINE_CURVE(");
	} else {
		puts_(w, "B_SPLINE_CURVE_WITH_KNOTS(");
		string(w, name, ',');
	}
	int_(w, c->p, ',');
	puts_(w, "(");
	refs(w, first, c->n);
	puts_(w, "),.UNSPECIFIED.,");
	puts_(w, logical(closed));
	puts_(w, c->rational ? ".U.)B_SPLINE_CURVE_WITH_KNOTS(" : ".U.,");
	knots(w, c->U, c->n + c->p + 1, 1);
	puts_(w, ",");
	knots(w, c->U, c->n + c->p + 1, 0);
	puts_(w, ",.UNSPECIFIED.)");
	if (c->rational) {
		puts_(w, "CURVE()GEOMETRIC_REPRESENTATION_ITEM()RATIONAL_B_SPLINE_CURVE((");
		for (i = 0; i < c->n; i++)
			real(w, c->P[4 * i + 3], i + 1 < c->n ? ',' : 0);
		puts_(w, "))REPRESENTATION_ITEM(");
		string(w, name, 0);
		puts_(w, "))");
	}
	end_inst(w);
	return id;
}

/*
 * A surface: B_SPLINE_SURFACE_WITH_KNOTS, or the rational complex
 * instance; the net as a list of its u rows, each of its v points (dm's
 * order), the weights likewise.
 */
static long
surface(struct wr *w, const struct dm_surface *s)
{
	size_t n = (size_t)s->nu * (size_t)s->nv;
	long first = points(w, s->P, n), id;
	const char *name = s->name ? s->name : "";
	double eps = 1e-12 * shape_extent(s->P, n);
	int i, j;

	id = begin_inst(w);
	if (s->rational) {
		puts_(w, "(BOUNDED_SURFACE()");
		puts_(w, "B_SPLINE_SURFACE(");
	} else {
		puts_(w, "B_SPLINE_SURFACE_WITH_KNOTS(");
		string(w, name, ',');
	}
	int_(w, s->p, ',');
	int_(w, s->q, ',');
	puts_(w, "(");
	for (i = 0; i < s->nu; i++) {
		puts_(w, "(");
		refs(w, first + (long)i * s->nv, s->nv);
		puts_(w, i + 1 < s->nu ? ")," : ")");
	}
	puts_(w, "),.UNSPECIFIED.,");
	puts_(w, logical(shape_surface_closed(s, 0, eps)));
	puts_(w, logical(shape_surface_closed(s, 1, eps)));
	puts_(w, s->rational ? ".U.)B_SPLINE_SURFACE_WITH_KNOTS(" : ".U.,");
	/* the u then the v multiplicities, the u then the v knots */
	knots(w, s->U, s->nu + s->p + 1, 1);
	puts_(w, ",");
	knots(w, s->V, s->nv + s->q + 1, 1);
	puts_(w, ",");
	knots(w, s->U, s->nu + s->p + 1, 0);
	puts_(w, ",");
	knots(w, s->V, s->nv + s->q + 1, 0);
	puts_(w, ",.UNSPECIFIED.)");
	if (s->rational) {
		puts_(w, "GEOMETRIC_REPRESENTATION_ITEM()RATIONAL_B_SPLINE_SURFACE((");
		for (i = 0; i < s->nu; i++) {
			puts_(w, "(");
			for (j = 0; j < s->nv; j++)
				real(w, s->P[4 * ((size_t)i * (size_t)s->nv + (size_t)j) + 3],
				    j + 1 < s->nv ? ',' : 0);
			puts_(w, i + 1 < s->nu ? ")," : ")");
		}
		puts_(w, "))REPRESENTATION_ITEM(");
		string(w, name, 0);
		puts_(w, ")SURFACE())");
	}
	end_inst(w);
	return id;
}

static void
header(struct wr *w, const struct cad_opts *opt)
{
	struct tm tm;
	time_t t = (time_t)opt->date;
	char date[64];

	if (gmtime_r(&t, &tm) == NULL)
		memset(&tm, 0, sizeof tm);
	snprintf(date, sizeof date, "%04d-%02d-%02dT%02d:%02d:%02d", tm.tm_year + 1900,
	    tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec);
	out_str(w->o, "ISO-10303-21;\nHEADER;\n");
	puts_(w, "FILE_DESCRIPTION(('dm(5) curves and surfaces as B-splines'),'2;1')");
	end_inst(w);
	puts_(w, "FILE_NAME(");
	string(w, opt->file, ',');
	string(w, date, ',');
	puts_(w, "(''),(''),'dmstep','dm','')");
	end_inst(w);
	puts_(w, "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'))");
	end_inst(w);
	out_str(w->o, "ENDSEC;\nDATA;\n");
}

/*
 * The length unit of -U (an inch as the SI millimetre times 25.4), the
 * radian and the steradian; then the uncertainty, 1e-10 of the largest
 * coordinate (as dmiges's resolution), and the context of them.  The
 * context's id.
 */
static long
context(struct wr *w, const struct dm_doc *doc, enum cad_unit unit)
{
	long len, mm, ex, unc, rad;
	double big = cad_max_coord(doc);

	len = begin_inst(w);
	puts_(w, "(LENGTH_UNIT()NAMED_UNIT(*)SI_UNIT(");
	puts_(w, prefix[unit] ? prefix[unit] : ".MILLI.");
	puts_(w, ",.METRE.))");
	end_inst(w);
	if (unit == CAD_IN) {
		mm = len;
		begin_inst(w);
		puts_(w, "LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(25.4),");
		ref(w, mm, ')');
		end_inst(w);
		ex = begin_inst(w);
		puts_(w, "DIMENSIONAL_EXPONENTS(1.,0.,0.,0.,0.,0.,0.)");
		end_inst(w);
		len = begin_inst(w);
		puts_(w, "(CONVERSION_BASED_UNIT('INCH',");
		ref(w, ex - 1, ')');
		puts_(w, "LENGTH_UNIT()NAMED_UNIT(");
		ref(w, ex, ')');
		puts_(w, ")");
		end_inst(w);
	}
	rad = begin_inst(w);
	puts_(w, "(NAMED_UNIT(*)PLANE_ANGLE_UNIT()SI_UNIT($,.RADIAN.))");
	end_inst(w);
	begin_inst(w);
	puts_(w, "(NAMED_UNIT(*)SI_UNIT($,.STERADIAN.)SOLID_ANGLE_UNIT())");
	end_inst(w);
	unc = begin_inst(w);
	puts_(w, "UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(");
	real(w, big > 0 ? 1e-10 * big : 1e-10, ')');
	puts_(w, ",");
	ref(w, len, ',');
	puts_(w, "'distance_accuracy_value','1e-10 of the largest coordinate')");
	end_inst(w);
	begin_inst(w);
	puts_(w, "(GEOMETRIC_REPRESENTATION_CONTEXT(3)GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((");
	ref(w, unc, 0);
	puts_(w, "))GLOBAL_UNIT_ASSIGNED_CONTEXT((");
	ref(w, len, ',');
	ref(w, rad, ',');
	ref(w, rad + 1, 0);
	puts_(w, "))REPRESENTATION_CONTEXT('3D','dm'))");
	end_inst(w);
	return w->id;
}

/* The product whose shape the representation rep is. */
static void
product(struct wr *w, long rep, const char *name)
{
	long ac, pc, pr, pdf, pdc, pd, pds;

	ac = begin_inst(w);
	puts_(w, "APPLICATION_CONTEXT('core data for automotive mechanical design processes')");
	end_inst(w);
	begin_inst(w);
	puts_(w, "APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',2000,");
	ref(w, ac, ')');
	end_inst(w);
	pc = begin_inst(w);
	puts_(w, "PRODUCT_CONTEXT('',");
	ref(w, ac, ',');
	puts_(w, "'mechanical')");
	end_inst(w);
	pr = begin_inst(w);
	puts_(w, "PRODUCT(");
	string(w, name, ',');
	string(w, name, ',');
	puts_(w, "'',(");
	ref(w, pc, ')');
	puts_(w, ")");
	end_inst(w);
	begin_inst(w);
	puts_(w, "PRODUCT_RELATED_PRODUCT_CATEGORY('part',$,(");
	ref(w, pr, ')');
	puts_(w, ")");
	end_inst(w);
	pdf = begin_inst(w);
	puts_(w, "PRODUCT_DEFINITION_FORMATION('','',");
	ref(w, pr, ')');
	end_inst(w);
	pdc = begin_inst(w);
	puts_(w, "PRODUCT_DEFINITION_CONTEXT('part definition',");
	ref(w, ac, ',');
	puts_(w, "'design')");
	end_inst(w);
	pd = begin_inst(w);
	puts_(w, "PRODUCT_DEFINITION('design','',");
	ref(w, pdf, ',');
	ref(w, pdc, ')');
	end_inst(w);
	pds = begin_inst(w);
	puts_(w, "PRODUCT_DEFINITION_SHAPE('','',");
	ref(w, pd, ')');
	end_inst(w);
	begin_inst(w);
	puts_(w, "SHAPE_DEFINITION_REPRESENTATION(");
	ref(w, pds, ',');
	ref(w, rep, ')');
	end_inst(w);
}

int
step_write(struct dm_out *o, const struct dm_doc *doc, const struct cad_opts *opt,
    struct dm_err *e)
{
	struct wr w = { o, 0, 0 };
	long *ids, set = 0, ax, ctx, rep;
	int i, surfaces = 0;

	if ((ids = malloc(((size_t)doc->nobj + 1) * sizeof *ids)) == NULL)
		return dm_errc(e, DM_ENOMEM, doc->file, 0, "out of memory");
	header(&w, opt);
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];

		if (ob->kind == DM_OBJ_CURVE)
			ids[i] = curve(&w, &ob->curve);
		else
			ids[i] = surface(&w, &ob->surface), surfaces = 1;
	}
	/* a set's elements are SET [1:?]: no set when there is nothing */
	if (doc->nobj > 0) {
		set = begin_inst(&w);
		puts_(&w, surfaces ? "GEOMETRIC_SET('',(" : "GEOMETRIC_CURVE_SET('',(");
		for (i = 0; i < doc->nobj; i++)
			ref(&w, ids[i], i + 1 < doc->nobj ? ',' : 0);
		puts_(&w, "))");
		end_inst(&w);
	}
	free(ids);
	ax = begin_inst(&w);
	puts_(&w, "CARTESIAN_POINT('',(0.,0.,0.))");
	end_inst(&w);
	begin_inst(&w);
	puts_(&w, "DIRECTION('',(0.,0.,1.))");
	end_inst(&w);
	begin_inst(&w);
	puts_(&w, "DIRECTION('',(1.,0.,0.))");
	end_inst(&w);
	begin_inst(&w);
	puts_(&w, "AXIS2_PLACEMENT_3D('',");
	ref(&w, ax, ',');
	ref(&w, ax + 1, ',');
	ref(&w, ax + 2, ')');
	end_inst(&w);
	ax += 3;
	ctx = context(&w, doc, opt->unit);
	rep = begin_inst(&w);
	puts_(&w, surfaces ? "GEOMETRICALLY_BOUNDED_SURFACE_SHAPE_REPRESENTATION('',(" :
	    "GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION('',(");
	ref(&w, ax, set ? ',' : 0);
	if (set)
		ref(&w, set, 0);
	puts_(&w, "),");
	ref(&w, ctx, ')');
	end_inst(&w);
	product(&w, rep, opt->product);
	out_str(o, "ENDSEC;\nEND-ISO-10303-21;\n");
	return 0;
}

/* ---- the reader: tokens ---- */

#define MAXKW		128	/* characters of a keyword */
#define MAXNUMLEN	64	/* characters of a number */
#define MAXSTR		256	/* characters of a string kept (the rest is scanned) */
#define MAXDEPTH	32	/* lists in lists */
#define MAXKWS		10000	/* distinct entity types */
#define MAXID		999999999999999999LL
#define NOVAL		((size_t)-1)

enum tk {
	T_EOF, T_KW, T_ID, T_INT, T_REAL, T_STR, T_ENUM, T_BIN, T_DOLLAR, T_STAR,
	T_LP, T_RP, T_COMMA, T_EQ, T_SEMI
};

/* A parameter kept: a scalar, or a list's (a typed parameter's) header. */
enum vk { V_NUM, V_REF, V_STR, V_OTHER, V_LIST, V_TYPED, V_PART };

struct val {
	unsigned char kind;
	int kw;			/* V_TYPED, V_PART: the keyword */
	size_t n;		/* V_LIST, V_TYPED: elements; V_PART: 1; V_STR: length */
	union {
		double x;	/* V_NUM */
		long long id;	/* V_REF */
		size_t end;	/* V_LIST, V_TYPED, V_PART: the value after it */
		size_t off;	/* V_STR: in the string arena */
	} u;
};

/* An instance, or (kw < 0) an id referred to and not yet defined. */
struct inst {
	long long id;
	long line;		/* of its '#'; undefined: of the first reference */
	size_t at;		/* its parameters' value, a point's index, NOVAL; undefined: the referrer */
	int kw;			/* its type, a complex one's first partial's */
	unsigned char flags;
};

enum {
	I_COMPLEX = 1, I_POINT = 2, I_REFD = 4, I_REACHED = 8, I_ACTIVE = 16,
	I_READ = 32, I_FLAT = 64, I_BOUND = 128
};

struct pt {
	double x[3];
	int dim;
};

/* What the reader knows of a keyword. */
enum { KF_KEEP = 1, KF_SILENT = 2, KF_ROOT = 4, KF_BOUND = 8 };

enum {
	K_POINT, K_BSC, K_BSCWK, K_RBSC, K_BSS, K_BSSWK, K_RBSS, K_RITEM
};

static const struct {
	const char *name;
	int child;		/* the parameter that holds the parts it is made of */
	unsigned char flags;
} known[] = {
	/* the first K_RITEM + 1 in the order of the enum above */
	{ "CARTESIAN_POINT", 0, 0 },
	{ "B_SPLINE_CURVE", 0, KF_KEEP },
	{ "B_SPLINE_CURVE_WITH_KNOTS", 0, KF_KEEP },
	{ "RATIONAL_B_SPLINE_CURVE", 0, KF_KEEP },
	{ "B_SPLINE_SURFACE", 0, KF_KEEP },
	{ "B_SPLINE_SURFACE_WITH_KNOTS", 0, KF_KEEP },
	{ "RATIONAL_B_SPLINE_SURFACE", 0, KF_KEEP },
	{ "REPRESENTATION_ITEM", 0, KF_KEEP | KF_SILENT },
	/* what holds geometry: walked from the shape representations */
	{ "GEOMETRIC_SET", 2, KF_KEEP | KF_SILENT },
	{ "GEOMETRIC_CURVE_SET", 2, KF_KEEP | KF_SILENT },
	{ "SHELL_BASED_SURFACE_MODEL", 2, KF_KEEP | KF_SILENT },
	{ "OPEN_SHELL", 2, KF_KEEP | KF_SILENT },
	{ "CLOSED_SHELL", 2, KF_KEEP | KF_SILENT },
	{ "MANIFOLD_SOLID_BREP", 2, KF_KEEP | KF_SILENT },
	{ "ADVANCED_FACE", 3, KF_KEEP | KF_SILENT },
	{ "FACE_SURFACE", 3, KF_KEEP | KF_SILENT },
	{ "TRIMMED_CURVE", 2, KF_KEEP | KF_SILENT },
	/* structure without geometry, and a rational B-spline's other partials */
	{ "AXIS2_PLACEMENT_3D", 0, KF_SILENT },
	{ "SHAPE_DEFINITION_REPRESENTATION", 0, KF_SILENT },
	{ "APPLICATION_PROTOCOL_DEFINITION", 0, KF_SILENT },
	{ "PRODUCT_RELATED_PRODUCT_CATEGORY", 0, KF_SILENT },
	{ "BOUNDED_CURVE", 0, KF_SILENT },
	{ "BOUNDED_SURFACE", 0, KF_SILENT },
	{ "CURVE", 0, KF_SILENT },
	{ "SURFACE", 0, KF_SILENT },
	{ "GEOMETRIC_REPRESENTATION_ITEM", 0, KF_SILENT },
	/* what a face's edges are made of: the curves they refer to are theirs */
	{ "EDGE_CURVE", 0, KF_BOUND },
	{ "SURFACE_CURVE", 0, KF_BOUND },
	{ "SEAM_CURVE", 0, KF_BOUND },
	{ "INTERSECTION_CURVE", 0, KF_BOUND },
	{ "PCURVE", 0, KF_BOUND },
	{ "DEFINITIONAL_REPRESENTATION", 0, KF_BOUND },
};

struct reader {
	FILE *f;
	const char *name;
	struct dm_err *e;
	char buf[65536];
	size_t pos, len;
	int eof;
	long line;		/* of the next character */
	/* the token just read */
	enum tk t;
	long tline;
	double x;
	long long id;
	char kw[MAXKW + 1];
	char str[MAXSTR + 1];
	size_t slen;
	/* keywords */
	char **kws;
	unsigned char *kwflags;
	unsigned char *kwchild;
	size_t nkw, kwcap;
	size_t *kwhash, kwhcap;
	/* instances, by id, and in the order defined */
	struct inst *in;
	size_t nin, incap;
	size_t *hash, hcap;
	size_t *order, norder, ordcap;
	size_t cur;		/* the instance being read */
	int bound;		/* its type (partial) is of a face's edges */
	int last;		/* the last character read */
	struct pt *pts;
	size_t npts, ptcap;
	struct val *v;
	size_t nv, vcap;
	char *sa;		/* the strings kept */
	size_t nsa, sacap;
	struct dm_doc *doc;
	size_t objcap;
};

static int
rd_fill(struct reader *r)
{
	r->len = fread(r->buf, 1, sizeof r->buf, r->f);
	r->pos = 0;
	if (r->len == 0) {
		if (ferror(r->f))
			return dm_errc(r->e, DM_ESYSTEM, r->name, r->line, "read error");
		r->eof = 1;
	}
	return 0;
}

/* The next character (EOF at the end; -2 on a read error). */
static int
rd_getc(struct reader *r)
{
	int c;

	if (r->pos == r->len && (r->eof || rd_fill(r) < 0 || r->eof))
		return r->eof ? EOF : -2;
	c = (unsigned char)r->buf[r->pos++];
	if (c == '\n')
		r->line++;
	r->last = c;
	return c;
}

static int
rd_peek(struct reader *r)
{
	if (r->pos == r->len && (r->eof || rd_fill(r) < 0 || r->eof))
		return r->eof ? EOF : -2;
	return (unsigned char)r->buf[r->pos];
}

/* The end of the file, at its last line. */
static int
ends_early(struct reader *r)
{
	return dm_errf(r->e, r->name, r->line - (r->last == '\n'),
	    "the file ends before END-ISO-10303-21;");
}

/* Space and comments up to the next token's first character (not read). */
static int
space(struct reader *r)
{
	long start;
	int c, last;

	for (;;) {
		c = rd_peek(r);
		if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
			rd_getc(r);
			continue;
		}
		if (c != '/')
			return c == -2 ? -1 : 0;
		start = r->line;
		rd_getc(r);
		if (rd_getc(r) != '*')
			return dm_errf(r->e, r->name, start, "'/' that begins no comment");
		for (last = 0; (c = rd_getc(r)) >= 0 && !(last == '*' && c == '/'); last = c)
			;
		if (c == -2)
			return -1;
		if (c == EOF)
			return dm_errf(r->e, r->name, start, "a comment that does not end");
	}
}

/* A string's characters after its opening quote: '' a quote, \\ a backslash. */
static int
string_tok(struct reader *r)
{
	int c;

	r->slen = 0;
	for (;;) {
		if ((c = rd_getc(r)) == -2)
			return -1;
		if (c == EOF)
			return dm_errf(r->e, r->name, r->tline, "a string that does not end");
		if (c == '\n' || c == '\r')
			continue;	/* line breaks are not part of a string (Part 21) */
		if (c == '\'') {
			if (rd_peek(r) != '\'')
				break;
			rd_getc(r);
		} else if (c == '\\' && rd_peek(r) == '\\')
			rd_getc(r);
		if (r->slen < MAXSTR)
			r->str[r->slen++] = (char)c;
	}
	r->str[r->slen] = '\0';
	r->t = T_STR;
	return 0;
}

/* A token of the characters in set, at most max of them, into s. */
static int
word(struct reader *r, char *s, size_t max, const char *set, const char *what)
{
	size_t n = 0;
	int c;

	while ((c = rd_peek(r)) >= 0 && c != '\0' && strchr(set, c) != NULL) {
		if (n == max)
			return dm_errf(r->e, r->name, r->tline, "%s of more than %zu characters",
			    what, max);
		s[n++] = (char)rd_getc(r);
	}
	s[n] = '\0';
	return c == -2 ? -1 : (int)n;
}

static const char DIGITS[] = "0123456789";
static const char NUMCH[] = "0123456789.Ee+-";
static const char KWCH[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-";

static int
number_tok(struct reader *r)
{
	char t[MAXNUMLEN + 1];
	int n = word(r, t, MAXNUMLEN, NUMCH, "a number");

	if (n < 0)
		return -1;
	if (num_parse(t, (size_t)n, &r->x) != NUM_OK)
		return dm_errf(r->e, r->name, r->tline, "'%s' is not a number", t);
	r->t = strpbrk(t, ".Ee") == NULL ? T_INT : T_REAL;
	return 0;
}

static int
next(struct reader *r)
{
	static const char single[] = "$*(),=;";
	static const enum tk singles[] = { T_DOLLAR, T_STAR, T_LP, T_RP, T_COMMA, T_EQ, T_SEMI };
	char t[MAXKW + 1];
	const char *s;
	int c, n;

	if (space(r) < 0)
		return -1;
	r->tline = r->line;
	c = rd_peek(r);
	if (c == EOF) {
		r->t = T_EOF;
		return 0;
	}
	if (c == '!' || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z')) {
		if (c == '!')
			rd_getc(r);
		if (word(r, r->kw, MAXKW, KWCH, "a keyword") < 0)
			return -1;
		for (n = 0; r->kw[n] != '\0'; n++)
			if (r->kw[n] >= 'a' && r->kw[n] <= 'z')
				r->kw[n] = (char)(r->kw[n] - 'a' + 'A');
		r->t = T_KW;
		return 0;
	}
	if ((c >= '0' && c <= '9') || c == '+' || c == '-')
		return number_tok(r);
	rd_getc(r);
	if (c == '#') {
		if ((n = word(r, t, 18, DIGITS, "an instance id")) < 0)
			return -1;
		if (n == 0)
			return dm_errf(r->e, r->name, r->tline, "'#' without an instance number");
		r->id = strtoll(t, NULL, 10);
		r->t = T_ID;
		return 0;
	}
	if (c == '\'')
		return string_tok(r);
	if (c == '.' || c == '"') {
		n = word(r, t, MAXKW, c == '.' ? KWCH : "0123456789ABCDEFabcdef", "an enumeration");
		if (n < 0)
			return -1;
		if (rd_getc(r) != c)
			return dm_errf(r->e, r->name, r->tline, "%s that does not end in '%c'",
			    c == '.' ? "an enumeration" : "a binary", c);
		r->t = c == '.' ? T_ENUM : T_BIN;
		return 0;
	}
	if (c != '\0' && (s = strchr(single, c)) != NULL) {
		r->t = singles[s - single];
		return 0;
	}
	if (c == '&')
		return dm_errf(r->e, r->name, r->tline, "scopes (&SCOPE) are not read");
	return dm_errf(r->e, r->name, r->tline, "character '%c' (%d) where a token begins",
	    c >= ' ' && c < 0x7f ? c : '?', c);
}

/* ---- the reader: tables ---- */

static int
nomem(struct reader *r)
{
	return dm_errc(r->e, DM_ENOMEM, r->name, r->tline, "out of memory");
}

/* FNV-1a of a keyword, of an id: where to look first in a table of cap (a power of 2). */
static size_t
hash_str(const char *s, size_t cap)
{
	uint64_t h = 14695981039346656037ULL;

	for (; *s != '\0'; s++)
		h = (h ^ (unsigned char)*s) * 1099511628211ULL;
	return (size_t)(h & (cap - 1));
}

static size_t
hash_id(long long id, size_t cap)
{
	uint64_t h = (uint64_t)id * 0x9e3779b97f4a7c15ULL;

	return (size_t)((h >> 17) & (cap - 1));
}

/* The index of keyword s, interned when new; -1 with e filled. */
static int
intern(struct reader *r, const char *s)
{
	size_t h, i, *t;
	unsigned char *f;
	int k;

	if (r->kwhcap == 0 || 2 * (r->nkw + 1) > r->kwhcap) {
		size_t cap = r->kwhcap ? 2 * r->kwhcap : 256;

		if ((t = calloc(cap, sizeof *t)) == NULL)
			return nomem(r);
		for (i = 0; i < r->nkw; i++) {
			for (h = hash_str(r->kws[i], cap); t[h] != 0; h = (h + 1) & (cap - 1))
				;
			t[h] = i + 1;
		}
		free(r->kwhash);
		r->kwhash = t;
		r->kwhcap = cap;
	}
	for (h = hash_str(s, r->kwhcap); r->kwhash[h] != 0; h = (h + 1) & (r->kwhcap - 1))
		if (strcmp(r->kws[r->kwhash[h] - 1], s) == 0)
			return (int)(r->kwhash[h] - 1);
	if (r->nkw == MAXKWS)
		return dm_errc(r->e, DM_ELIMIT, r->name, r->tline,
		    "more than %d entity types", MAXKWS);
	if (mem_reserve((void **)&r->kws, &r->kwcap, r->nkw, sizeof *r->kws) < 0)
		return nomem(r);
	/* the flags as long as the names: grown with them, kept on failure */
	if ((f = realloc(r->kwflags, r->kwcap)) != NULL)
		r->kwflags = f;
	if (f == NULL || (f = realloc(r->kwchild, r->kwcap)) == NULL)
		return nomem(r);
	r->kwchild = f;
	if ((r->kws[r->nkw] = strdup(s)) == NULL)
		return nomem(r);
	k = (int)r->nkw++;
	r->kwhash[h] = (size_t)k + 1;
	r->kwflags[k] = 0;
	r->kwchild[k] = 0;
	/* every shape representation is where the geometry is found */
	if (strlen(s) >= 20 && strcmp(s + strlen(s) - 20, "SHAPE_REPRESENTATION") == 0) {
		r->kwflags[k] = KF_KEEP | KF_SILENT | KF_ROOT;
		r->kwchild[k] = 2;
	}
	return k;
}

static int
known_init(struct reader *r)
{
	size_t k;
	int i;

	for (k = 0; k < sizeof known / sizeof *known; k++) {
		if ((i = intern(r, known[k].name)) < 0)
			return -1;
		r->kwflags[i] = known[k].flags;
		r->kwchild[i] = (unsigned char)known[k].child;
	}
	return 0;
}

/* The instance of id, made (undefined) when new: its index, or NOVAL with e filled. */
static size_t
lookup(struct reader *r, long long id, int make)
{
	size_t h, i, *t;
	struct inst *x;

	if (make && (r->hcap == 0 || 2 * (r->nin + 1) > r->hcap)) {
		size_t cap = r->hcap ? 2 * r->hcap : 1024;

		if ((t = mem_zalloc(cap, sizeof *t)) == NULL) {
			nomem(r);
			return NOVAL;
		}
		for (i = 0; i < r->nin; i++) {
			for (h = hash_id(r->in[i].id, cap); t[h] != 0; h = (h + 1) & (cap - 1))
				;
			t[h] = i + 1;
		}
		free(r->hash);
		r->hash = t;
		r->hcap = cap;
	}
	if (r->hcap == 0)
		return NOVAL;
	for (h = hash_id(id, r->hcap); r->hash[h] != 0; h = (h + 1) & (r->hcap - 1))
		if (r->in[r->hash[h] - 1].id == id)
			return r->hash[h] - 1;
	if (!make)
		return NOVAL;
	if (mem_reserve((void **)&r->in, &r->incap, r->nin, sizeof *r->in) < 0) {
		nomem(r);
		return NOVAL;
	}
	x = &r->in[r->nin];
	x->id = id;
	x->line = r->tline;
	x->at = r->cur;
	x->kw = -1;
	x->flags = 0;
	r->hash[h] = r->nin + 1;
	return r->nin++;
}

/* A value kept: its index, or NOVAL with e filled. */
static size_t
push(struct reader *r, int kind)
{
	struct val *v;

	if (mem_reserve((void **)&r->v, &r->vcap, r->nv, sizeof *r->v) < 0) {
		nomem(r);
		return NOVAL;
	}
	v = &r->v[r->nv];
	memset(v, 0, sizeof *v);
	v->kind = (unsigned char)kind;
	return r->nv++;
}

/* The string just read, into the arena. */
static int
keep_string(struct reader *r, struct val *v)
{
	if (r->nsa + r->slen + 1 > r->sacap) {
		size_t cap = 2 * (r->nsa + r->slen + 1);
		char *s = realloc(r->sa, cap);

		if (s == NULL)
			return nomem(r);
		r->sa = s;
		r->sacap = cap;
	}
	v->u.off = r->nsa;
	v->n = r->slen;
	memcpy(r->sa + r->nsa, r->str, r->slen + 1);
	r->nsa += r->slen + 1;
	return 0;
}

/* A reference: the instance it names noted as referred to. */
static int
note_ref(struct reader *r)
{
	size_t i;

	if (r->id > MAXID)
		return dm_errf(r->e, r->name, r->tline, "instance id #%lld is too large", r->id);
	if ((i = lookup(r, r->id, 1)) == NOVAL)
		return -1;
	r->in[i].flags |= I_REFD | (r->bound ? I_BOUND : 0);
	return 0;
}

/* ---- the reader: the exchange structure ---- */

static const char *
tkname(enum tk t)
{
	static const char *names[] = {
		"the end of the file", "a keyword", "an instance id", "an integer", "a real",
		"a string", "an enumeration", "a binary", "'$'", "'*'", "'('", "')'", "','",
		"'='", "';'"
	};

	return names[t];
}

static int
expect(struct reader *r, enum tk t, const char *where)
{
	if (next(r) < 0)
		return -1;
	if (r->t == T_EOF)
		return ends_early(r);
	if (r->t != t)
		return dm_errf(r->e, r->name, r->tline, "%s where %s wants %s", tkname(r->t),
		    where, tkname(t));
	return 0;
}

/*
 * The parameters after a '(' to its ')', kept as values from r->nv on
 * when keep (a V_LIST, its elements, lists within it), else only
 * scanned; the references noted either way.  Iterative, MAXDEPTH deep.
 */
static int
params(struct reader *r, int keep)
{
	size_t open[MAXDEPTH], i;
	int depth = 1, after = 0, opened = 1, typed, k = 0;

	if (keep && (open[0] = push(r, V_LIST)) == NOVAL)
		return -1;
	while (depth > 0) {
		if (next(r) < 0)
			return -1;
		if (r->t == T_EOF)
			return ends_early(r);
		if (after && r->t == T_COMMA) {
			after = 0;
			continue;
		}
		if (r->t == T_RP && (after || opened)) {
			if (keep)
				r->v[open[depth - 1]].u.end = r->nv;
			depth--;
			after = 1;
			continue;
		}
		if (after)
			return dm_errf(r->e, r->name, r->tline,
			    "%s where a parameter list wants ',' or ')'", tkname(r->t));
		after = 1;
		opened = 0;
		if (keep)
			r->v[open[depth - 1]].n++;
		switch (r->t) {
		case T_LP:
		case T_KW:
			if (depth == MAXDEPTH)
				return dm_errc(r->e, DM_ELIMIT, r->name, r->tline,
				    "lists nested more than %d deep", MAXDEPTH);
			if ((typed = r->t == T_KW)) {
				if ((k = keep ? intern(r, r->kw) : 0) < 0)
					return -1;
				if (expect(r, T_LP, "a typed parameter") < 0)
					return -1;
			}
			if (keep) {
				if ((i = push(r, typed ? V_TYPED : V_LIST)) == NOVAL)
					return -1;
				r->v[i].kw = k;
				open[depth] = i;
			}
			depth++;
			after = 0;
			opened = 1;
			break;
		case T_ID:
			if (note_ref(r) < 0 || (keep && (i = push(r, V_REF)) == NOVAL))
				return -1;
			if (keep)
				r->v[i].u.id = r->id;
			break;
		case T_INT:
		case T_REAL:
			if (keep) {
				if ((i = push(r, V_NUM)) == NOVAL)
					return -1;
				r->v[i].u.x = r->x;
			}
			break;
		case T_STR:
			if (keep && ((i = push(r, V_STR)) == NOVAL || keep_string(r, &r->v[i]) < 0))
				return -1;
			break;
		case T_ENUM:
		case T_BIN:
		case T_DOLLAR:
		case T_STAR:
			if (keep && push(r, V_OTHER) == NOVAL)
				return -1;
			break;
		default:
			return dm_errf(r->e, r->name, r->tline, "%s where a parameter list wants a parameter",
			    tkname(r->t));
		}
	}
	return 0;
}

/* The value after value i (a list's, a typed parameter's, a partial's end). */
static size_t
vend(const struct reader *r, size_t i)
{
	int k = r->v[i].kind;

	return k == V_LIST || k == V_TYPED || k == V_PART ? r->v[i].u.end : i + 1;
}

/* The k-th (from 1) element of the list at value l, or NOVAL. */
static size_t
elem(const struct reader *r, size_t l, size_t k)
{
	size_t i;

	if (l == NOVAL || r->v[l].kind != V_LIST || k > r->v[l].n || k == 0)
		return NOVAL;
	for (i = l + 1; --k > 0; i = vend(r, i))
		;
	return i;
}

/* A CARTESIAN_POINT's parameters, kept from value at: a name and 1 to 3 numbers. */
static int
point(struct reader *r, size_t i, size_t at)
{
	size_t c = elem(r, at, 2), k;
	struct pt *p;

	if (r->v[at].n != 2 || r->v[c].kind != V_LIST || r->v[c].n < 1 || r->v[c].n > 3)
		return dm_errf(r->e, r->name, r->in[i].line,
		    "CARTESIAN_POINT #%lld: its parameters are not a name and 1 to 3 coordinates",
		    r->in[i].id);
	if (mem_reserve((void **)&r->pts, &r->ptcap, r->npts, sizeof *r->pts) < 0)
		return nomem(r);
	p = &r->pts[r->npts];
	memset(p, 0, sizeof *p);
	p->dim = (int)r->v[c].n;
	for (k = 0; k < r->v[c].n; k++) {
		if (r->v[c + 1 + k].kind != V_NUM)
			return dm_errf(r->e, r->name, r->in[i].line,
			    "CARTESIAN_POINT #%lld: coordinate %zu is not a number", r->in[i].id, k + 1);
		p->x[k] = r->v[c + 1 + k].u.x;
	}
	r->in[i].at = r->npts++;
	r->in[i].flags |= I_POINT;
	r->nv = at;
	return 0;
}

/* "#N=" read: the instance, simple or complex, to its ';'. */
static int
instance(struct reader *r)
{
	size_t i, at, part;
	long line = r->tline;
	int kw, first = 1;

	if (r->id > MAXID)
		return dm_errf(r->e, r->name, line, "instance id #%lld is too large", r->id);
	if ((i = lookup(r, r->id, 1)) == NOVAL)
		return -1;
	if (r->in[i].kw >= 0)
		return dm_errf(r->e, r->name, line, "#%lld is defined twice (first at line %ld)",
		    r->id, r->in[i].line);
	r->in[i].line = line;
	r->in[i].at = NOVAL;
	r->cur = i;
	if (expect(r, T_EQ, "an instance") < 0 || next(r) < 0)
		return -1;
	if (mem_reserve((void **)&r->order, &r->ordcap, r->norder, sizeof *r->order) < 0)
		return nomem(r);
	r->order[r->norder++] = i;
	if (r->t == T_KW) {
		if ((kw = intern(r, r->kw)) < 0 || expect(r, T_LP, "an instance") < 0)
			return -1;
		r->in[i].kw = kw;
		at = r->nv;
		r->bound = (r->kwflags[kw] & KF_BOUND) != 0;
		if (params(r, (r->kwflags[kw] & KF_KEEP) || kw == K_POINT) < 0)
			return -1;
		if (kw == K_POINT && point(r, i, at) < 0)
			return -1;
		if (r->kwflags[kw] & KF_KEEP)
			r->in[i].at = at;
	} else if (r->t == T_LP) {
		/* a complex instance: its partials, each V_PART, then its list if kept */
		r->in[i].flags |= I_COMPLEX;
		if ((at = push(r, V_LIST)) == NOVAL)
			return -1;
		r->in[i].at = at;
		for (;;) {
			if (next(r) < 0)
				return -1;
			if (r->t == T_RP && !first)
				break;
			if (r->t != T_KW)
				return r->t == T_EOF ? ends_early(r) : dm_errf(r->e, r->name, r->tline,
				    "%s where a complex instance wants a partial type", tkname(r->t));
			if ((kw = intern(r, r->kw)) < 0 || (part = push(r, V_PART)) == NOVAL)
				return -1;
			r->bound = (r->kwflags[kw] & KF_BOUND) != 0;
			if (expect(r, T_LP, "a partial type") < 0 ||
			    params(r, r->kwflags[kw] & KF_KEEP) < 0)
				return -1;
			if (first)
				r->in[i].kw = kw;
			first = 0;
			r->v[part].kw = kw;
			r->v[part].n = (r->kwflags[kw] & KF_KEEP) != 0;
			r->v[part].u.end = r->nv;
			r->v[at].n++;
		}
		r->v[at].u.end = r->nv;
	} else
		return r->t == T_EOF ? ends_early(r) : dm_errf(r->e, r->name, r->tline,
		    "%s where an instance wants its type", tkname(r->t));
	r->bound = 0;
	return expect(r, T_SEMI, "an instance");
}

/* The keyword just read is kw. */
static int
is(const struct reader *r, const char *kw)
{
	return r->t == T_KW && strcmp(r->kw, kw) == 0;
}

/* HEADER; its entities; ENDSEC; (they are scanned, not kept). */
static int
header_section(struct reader *r)
{
	if (next(r) < 0)
		return -1;
	if (!is(r, "ISO-10303-21"))
		return r->t == T_EOF ? ends_early(r) :
		    dm_errf(r->e, r->name, r->tline, "the file does not begin with ISO-10303-21;");
	if (expect(r, T_SEMI, "ISO-10303-21") < 0 || next(r) < 0)
		return -1;
	if (!is(r, "HEADER"))
		return r->t == T_EOF ? ends_early(r) :
		    dm_errf(r->e, r->name, r->tline, "%s where HEADER; belongs", tkname(r->t));
	if (expect(r, T_SEMI, "HEADER") < 0)
		return -1;
	for (;;) {
		if (next(r) < 0)
			return -1;
		if (is(r, "ENDSEC"))
			return expect(r, T_SEMI, "ENDSEC");
		if (r->t != T_KW)
			return r->t == T_EOF ? ends_early(r) : dm_errf(r->e, r->name, r->tline,
			    "%s where the header wants an entity", tkname(r->t));
		if (expect(r, T_LP, "a header entity") < 0 || params(r, 0) < 0 ||
		    expect(r, T_SEMI, "a header entity") < 0)
			return -1;
	}
}

/* The DATA sections to END-ISO-10303-21; */
static int
data_sections(struct reader *r)
{
	for (;;) {
		if (next(r) < 0)
			return -1;
		if (is(r, "END-ISO-10303-21"))
			return expect(r, T_SEMI, "END-ISO-10303-21");
		if (!is(r, "DATA"))
			return r->t == T_EOF ? ends_early(r) : dm_errf(r->e, r->name, r->tline,
			    "%s where DATA or END-ISO-10303-21 belongs", tkname(r->t));
		if (next(r) < 0)
			return -1;
		if (r->t == T_LP && (params(r, 0) < 0 || next(r) < 0))
			return -1;
		if (r->t != T_SEMI)
			return r->t == T_EOF ? ends_early(r) : dm_errf(r->e, r->name, r->tline,
			    "%s where DATA wants ';'", tkname(r->t));
		for (;;) {
			if (next(r) < 0)
				return -1;
			if (is(r, "ENDSEC")) {
				if (expect(r, T_SEMI, "ENDSEC") < 0)
					return -1;
				break;
			}
			if (r->t != T_ID)
				return r->t == T_EOF ? ends_early(r) : dm_errf(r->e, r->name, r->tline,
				    "%s where the data section wants an instance", tkname(r->t));
			if (instance(r) < 0)
				return -1;
		}
	}
}

/* ---- the reader: what the instances are ---- */

/* Every reference is to an instance of the file. */
static int
resolved(struct reader *r)
{
	size_t i;

	for (i = 0; i < r->nin; i++) {
		const struct inst *x = &r->in[i];

		if (x->kw >= 0)
			continue;
		if (x->at == NOVAL)
			return dm_errf(r->e, r->name, x->line,
			    "the header refers to #%lld: references belong in the data", x->id);
		return dm_errf(r->e, r->name, x->line,
		    "#%lld refers to #%lld, which is not in the file", r->in[x->at].id, x->id);
	}
	return 0;
}

/* The list of the partial type kw of complex instance i, or NOVAL. */
static size_t
partial(const struct reader *r, size_t i, int kw)
{
	size_t at = r->in[i].at, k, p;

	if (!(r->in[i].flags & I_COMPLEX))
		return NOVAL;
	for (k = 0, p = at + 1; k < r->v[at].n; k++, p = r->v[p].u.end)
		if (r->v[p].kw == kw)
			return r->v[p].n ? p + 1 : NOVAL;
	return NOVAL;
}

/* 1 for a B-spline curve the reader converts, 2 a surface, else 0. */
static int
bspline(const struct reader *r, size_t i)
{
	const struct inst *x = &r->in[i];

	if (x->flags & I_COMPLEX)
		return partial(r, i, K_BSCWK) != NOVAL ? 1 : partial(r, i, K_BSSWK) != NOVAL ? 2 : 0;
	return x->kw == K_BSCWK ? 1 : x->kw == K_BSSWK ? 2 : 0;
}

/* The references that make up instance i (a set's elements, a face's surface): [*lo, *hi). */
static void
parts(const struct reader *r, size_t i, size_t *lo, size_t *hi)
{
	const struct inst *x = &r->in[i];
	size_t c;

	*lo = *hi = 0;
	if (x->flags & (I_COMPLEX | I_POINT) || x->at == NOVAL || r->kwchild[x->kw] == 0)
		return;
	if ((c = elem(r, x->at, r->kwchild[x->kw])) == NOVAL)
		return;
	if (r->v[c].kind == V_REF)
		*lo = c, *hi = c + 1;
	else if (r->v[c].kind == V_LIST)
		*lo = c + 1, *hi = r->v[c].u.end;
}

struct frame {
	size_t inst, cur, end;
};

/*
 * Depth first from the shape representation root, marking what it holds
 * as reached; a reference back to an instance on the path is a cycle.
 * O(the instances and references walked).
 */
static int
walk(struct reader *r, size_t root)
{
	struct frame *st = NULL, *f;
	size_t n = 0, cap = 0, c;
	int rc = 0;

	if (mem_reserve((void **)&st, &cap, 0, sizeof *st) < 0)
		return nomem(r);
	st[n].inst = root;
	parts(r, root, &st[n].cur, &st[n].end);
	n++;
	r->in[root].flags |= I_REACHED | I_ACTIVE;
	while (n > 0 && rc == 0) {
		f = &st[n - 1];
		while (f->cur < f->end && r->v[f->cur].kind != V_REF)
			f->cur = vend(r, f->cur);
		if (f->cur >= f->end) {
			r->in[f->inst].flags &= (unsigned char)~I_ACTIVE;
			n--;
			continue;
		}
		c = lookup(r, r->v[f->cur].u.id, 0);
		f->cur = vend(r, f->cur);
		if (r->in[c].flags & I_ACTIVE)
			rc = dm_errf(r->e, r->name, r->in[f->inst].line,
			    "#%lld refers to #%lld, which holds it: a cycle of references",
			    r->in[f->inst].id, r->in[c].id);
		else if (!(r->in[c].flags & I_REACHED)) {
			if (mem_reserve((void **)&st, &cap, n, sizeof *st) < 0) {
				rc = nomem(r);
				break;
			}
			st[n].inst = c;
			parts(r, c, &st[n].cur, &st[n].end);
			n++;
			r->in[c].flags |= I_REACHED | I_ACTIVE;
		}
	}
	free(st);
	return rc;
}

/* "B_SPLINE_CURVE_WITH_KNOTS #N: " and the message, at the instance's line. */
static int
bad(struct reader *r, size_t i, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 3, 4)))
#endif
	;

static int
bad(struct reader *r, size_t i, const char *fmt, ...)
{
	char msg[sizeof r->e->msg];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	return dm_errf(r->e, r->name, r->in[i].line, "%s #%lld: %s",
	    bspline(r, i) == 2 ? "B_SPLINE_SURFACE_WITH_KNOTS" : "B_SPLINE_CURVE_WITH_KNOTS",
	    r->in[i].id, msg);
}

/* Where a B-spline's attributes are among its values (NOVAL: absent). */
struct bsp {
	int surface, dirs;
	size_t name, deg[2], cps, mult[2], knot[2], w;
};

/* The list of partial kw with exactly n parameters, or NOVAL with e filled. */
static size_t
part_list(struct reader *r, size_t i, int kw, size_t n, int need)
{
	size_t l = partial(r, i, kw);

	if (l == NOVAL && need)
		bad(r, i, "a complex instance without %s", r->kws[kw]);
	else if (l != NOVAL && r->v[l].n != n)
		bad(r, i, "%s has %zu parameters, not %zu", r->kws[kw], r->v[l].n, n);
	else
		return l;
	return NOVAL - 1;
}

/* The attributes of B-spline i, simple (in one list) or complex (in partials). */
static int
fields(struct reader *r, size_t i, struct bsp *b)
{
	size_t at = r->in[i].at, l, k, m, x;
	int s = bspline(r, i) == 2, d;

	memset(b, 0xff, sizeof *b);
	b->surface = s;
	b->dirs = d = 1 + s;
	if (!(r->in[i].flags & I_COMPLEX)) {
		if (r->v[at].n != (s ? 13u : 9u))
			return bad(r, i, "%zu parameters, not %d", r->v[at].n, s ? 13 : 9);
		b->name = elem(r, at, 1);
		for (k = 0; k < (size_t)d; k++) {
			b->deg[k] = elem(r, at, 2 + k);
			b->mult[k] = elem(r, at, (s ? 9 : 7) + k);
			b->knot[k] = elem(r, at, (s ? 11 : 8) + k);
		}
		b->cps = elem(r, at, s ? 4 : 3);
		return 0;
	}
	if ((l = part_list(r, i, s ? K_BSS : K_BSC, s ? 7 : 5, 1)) >= NOVAL - 1 ||
	    (m = part_list(r, i, s ? K_BSSWK : K_BSCWK, s ? 5 : 3, 1)) >= NOVAL - 1 ||
	    (x = part_list(r, i, s ? K_RBSS : K_RBSC, 1, 0)) == NOVAL - 1 ||
	    (at = part_list(r, i, K_RITEM, 1, 0)) == NOVAL - 1)
		return -1;
	for (k = 0; k < (size_t)d; k++) {
		b->deg[k] = elem(r, l, 1 + k);
		b->mult[k] = elem(r, m, 1 + k);
		b->knot[k] = elem(r, m, 1 + d + k);
	}
	b->cps = elem(r, l, 1 + d);
	b->w = elem(r, x, 1);
	b->name = elem(r, at, 1);
	return 0;
}

/* Value k, a whole number from lo to hi, into *n. */
static int
whole(struct reader *r, size_t i, size_t k, long lo, long hi, const char *what, long *n)
{
	double x = r->v[k].kind == V_NUM ? r->v[k].u.x : NAN;

	if (!(x >= (double)lo && x <= (double)hi && x == floor(x)))
		return bad(r, i, "%s %s, not a whole number from %ld to %ld", what,
		    r->v[k].kind == V_NUM ? num_text(x).s : "(not a number)", lo, hi);
	*n = (long)x;
	return 0;
}

/*
 * The knot vector of direction k: the distinct knots, increasing, each
 * repeated its multiplicity, n + p + 1 of them in all, into U.
 */
static int
knot_vector(struct reader *r, size_t i, const struct bsp *b, int k, long n, long p,
    double *U)
{
	size_t ml = b->mult[k], kl = b->knot[k], j, mi, ki;
	long sum = 0, m;
	double prev = 0;

	if (r->v[ml].kind != V_LIST || r->v[kl].kind != V_LIST || r->v[ml].n == 0)
		return bad(r, i, "the multiplicities and knots are not lists of numbers");
	if (r->v[ml].n != r->v[kl].n)
		return bad(r, i, "%zu multiplicities for %zu knots", r->v[ml].n, r->v[kl].n);
	/* each multiplicity at most n + p + 1, so the sum of 5e7 of them fits a long */
	for (j = 0, mi = ml + 1, ki = kl + 1; j < r->v[ml].n; j++, mi = vend(r, mi), ki = vend(r, ki)) {
		if (whole(r, i, mi, 1, n + p + 1, "knot multiplicity", &m) < 0)
			return -1;
		if (r->v[ki].kind != V_NUM)
			return bad(r, i, "knot %zu is not a number", j + 1);
		if (j > 0 && !(r->v[ki].u.x > prev))
			return bad(r, i, "knots do not increase: %s after %s",
			    num_text(r->v[ki].u.x).s, num_text(prev).s);
		prev = r->v[ki].u.x;
		for (; m > 0 && sum < n + p + 1; m--)
			U[sum++] = prev;
		sum += m;
	}
	if (sum != n + p + 1)
		return bad(r, i,
		    "the knot multiplicities sum to %ld, where %ld control points of degree %ld need %ld",
		    sum, n, p, n + p + 1);
	if (knots_check((int)n, (int)p, U, r->e, r->name, r->in[i].line) < 0)
		return bad(r, i, "%s", r->e->msg);
	return 0;
}

/*
 * The control point of reference value k into P (x, y, z), its
 * coordinates' count into *dim (the first point's, which every other
 * must have).
 */
static int
control_point(struct reader *r, size_t i, size_t k, double *P, int *dim)
{
	size_t c;
	const struct pt *p;

	if (r->v[k].kind != V_REF)
		return bad(r, i, "a control point that is not a reference");
	c = lookup(r, r->v[k].u.id, 0);
	if (!(r->in[c].flags & I_POINT))
		return bad(r, i, "control point #%lld is a%s %s, not a CARTESIAN_POINT",
		    r->v[k].u.id, r->in[c].flags & I_COMPLEX ? " complex" : "",
		    r->kws[r->in[c].kw]);
	p = &r->pts[r->in[c].at];
	if (*dim == 0)
		*dim = p->dim;
	if (p->dim != *dim || p->dim == 1)
		return bad(r, i, "control point #%lld has %d coordinates, the first %d",
		    r->v[k].u.id, p->dim, *dim);
	memcpy(P, p->x, 3 * sizeof *P);
	return 0;
}

/* The weight of value k, > 0, into *w. */
static int
weight(struct reader *r, size_t i, size_t k, double *w)
{
	if (r->v[k].kind != V_NUM)
		return bad(r, i, "a weight that is not a number");
	*w = r->v[k].u.x;
	if (!(*w > 0))
		return bad(r, i, "weight %s <= 0", num_text(*w).s);
	return 0;
}

/* The name string of value k as a dm(5) name (one token), or NULL; -1 no memory. */
static int
set_name(struct reader *r, size_t k, char **name)
{
	size_t n, j;
	char *s;

	*name = NULL;
	if (k == NOVAL || r->v[k].kind != V_STR || r->v[k].n == 0)
		return 0;
	n = r->v[k].n < DM_MAXNAME ? r->v[k].n : DM_MAXNAME;
	if ((s = malloc(n + 1)) == NULL)
		return nomem(r);
	memcpy(s, r->sa + r->v[k].u.off, n);
	s[n] = '\0';
	for (j = 0; j < n; j++)
		if ((unsigned char)s[j] <= ' ' || s[j] == '#' || s[j] == 0x7f)
			s[j] = '_';
	*name = s;
	return 0;
}

/* A list of n rows (or, rows 0, of n values) at value k: its first element, or NOVAL. */
static size_t
rows_of(const struct reader *r, size_t k, size_t n)
{
	return k != NOVAL && r->v[k].kind == V_LIST && r->v[k].n == n ? k + 1 : NOVAL;
}

/* B-spline curve i into c; *flat when its points have 2 coordinates. */
static int
to_curve(struct reader *r, size_t i, const struct bsp *b, struct dm_curve *c, int *flat)
{
	size_t k, w, j;
	long p, n;
	int dim = 0;

	if (whole(r, i, b->deg[0], 1, DM_MAXDEG, "degree", &p) < 0)
		return -1;
	if (r->v[b->cps].kind != V_LIST)
		return bad(r, i, "the control points are not a list");
	if ((n = (long)r->v[b->cps].n) > DM_MAXCP)
		return dm_errc(r->e, DM_ELIMIT, r->name, r->in[i].line,
		    "#%lld: %ld control points, more than %ld", r->in[i].id, n, DM_MAXCP);
	if (n < p + 1)
		return bad(r, i, "%ld control points, degree %ld needs %ld", n, p, p + 1);
	if (b->w != NOVAL && rows_of(r, b->w, (size_t)n) == NOVAL)
		return bad(r, i, "the weights are not a list of %ld", n);
	if (curve_alloc(c, (int)n, (int)p, NULL) < 0)
		return nomem(r);
	for (j = 0, k = b->cps + 1; j < (size_t)n; j++, k = vend(r, k))
		if (control_point(r, i, k, c->P + 4 * j, &dim) < 0)
			return -1;
	if ((*flat = dim == 2))
		return 0;
	if (knot_vector(r, i, b, 0, n, p, c->U) < 0)
		return -1;
	c->rational = b->w != NOVAL;
	for (j = 0, w = b->w + 1; j < (size_t)n; j++, w = vend(r, w)) {
		c->P[4 * j + 3] = 1;
		if (c->rational && weight(r, i, w, &c->P[4 * j + 3]) < 0)
			return -1;
	}
	return 0;
}

/* B-spline surface i into s: its net a list of u rows of v points, as dm's. */
static int
to_surface(struct reader *r, size_t i, const struct bsp *b, struct dm_surface *s)
{
	size_t row, k, wrow = NOVAL, w = NOVAL, ii, jj, at;
	long p, q, nu, nv;
	int dim = 0;

	if (whole(r, i, b->deg[0], 1, DM_MAXDEG, "u degree", &p) < 0 ||
	    whole(r, i, b->deg[1], 1, DM_MAXDEG, "v degree", &q) < 0)
		return -1;
	if (r->v[b->cps].kind != V_LIST || r->v[b->cps].n == 0 ||
	    r->v[b->cps + 1].kind != V_LIST)
		return bad(r, i, "the control points are not a list of rows");
	nu = (long)r->v[b->cps].n;
	nv = (long)r->v[b->cps + 1].n;
	if (nv == 0 || nu > DM_MAXCP / nv)
		return dm_errc(r->e, DM_ELIMIT, r->name, r->in[i].line,
		    "#%lld: a net of %ld x %ld control points, more than %ld", r->in[i].id, nu,
		    nv, DM_MAXCP);
	if (nu < p + 1 || nv < q + 1)
		return bad(r, i, "%ld x %ld control points, degrees %ld %ld need %ld x %ld", nu, nv,
		    p, q, p + 1, q + 1);
	if (b->w != NOVAL && (wrow = rows_of(r, b->w, (size_t)nu)) == NOVAL)
		return bad(r, i, "the weights are not a list of %ld rows", nu);
	if (surface_alloc(s, (int)nu, (int)nv, (int)p, (int)q, NULL) < 0)
		return nomem(r);
	s->rational = b->w != NOVAL;
	for (ii = 0, row = b->cps + 1; ii < (size_t)nu; ii++, row = vend(r, row)) {
		if (rows_of(r, row, (size_t)nv) == NOVAL)
			return bad(r, i, "control point row %zu is not a list of %ld", ii + 1, nv);
		if (s->rational && (w = rows_of(r, wrow, (size_t)nv)) == NOVAL)
			return bad(r, i, "weight row %zu is not a list of %ld", ii + 1, nv);
		for (jj = 0, k = row + 1; jj < (size_t)nv; jj++, k = vend(r, k)) {
			at = 4 * (ii * (size_t)nv + jj);
			if (control_point(r, i, k, s->P + at, &dim) < 0)
				return -1;
			s->P[at + 3] = 1;
			if (s->rational && weight(r, i, w + jj, &s->P[at + 3]) < 0)
				return -1;
		}
		if (s->rational)
			wrow = vend(r, wrow);
	}
	if (dim == 2)
		return bad(r, i, "control points of 2 coordinates");
	if (knot_vector(r, i, b, 0, nu, p, s->U) < 0 || knot_vector(r, i, b, 1, nv, q, s->V) < 0)
		return -1;
	return 0;
}

/* B-spline i converted and put after the document's objects; *flat as to_curve. */
static int
convert(struct reader *r, size_t i, int *flat)
{
	struct dm_object ob;
	struct bsp b;
	int rc;

	*flat = 0;
	memset(&ob, 0, sizeof ob);
	if (fields(r, i, &b) < 0)
		return -1;
	ob.kind = b.surface ? DM_OBJ_SURFACE : DM_OBJ_CURVE;
	rc = b.surface ? to_surface(r, i, &b, &ob.surface) : to_curve(r, i, &b, &ob.curve, flat);
	if (rc == 0 && !*flat && (set_name(r, b.name, &ob.head.name) < 0 ||
	    mem_reserve((void **)&r->doc->obj, &r->objcap, (size_t)r->doc->nobj,
	    sizeof *r->doc->obj) < 0 || r->doc->nobj == INT_MAX))
		rc = nomem(r);
	if (rc < 0 || *flat) {
		free(ob.head.name);
		if (b.surface)
			surface_free(&ob.surface);
		else
			curve_free(&ob.curve);
		return rc;
	}
	ob.head.file = r->name;
	ob.head.line = r->in[i].line;
	r->doc->obj[r->doc->nobj++] = ob;
	return 0;
}

/* Whether instance i is structure that is never warned of. */
static int
silent(const struct reader *r, size_t i)
{
	const struct inst *x = &r->in[i];
	size_t k, p;

	if (x->flags & I_POINT)
		return 0;
	if (!(x->flags & I_COMPLEX))
		return (r->kwflags[x->kw] & KF_SILENT) != 0;
	for (k = 0, p = x->at + 1; k < r->v[x->at].n; k++, p = r->v[p].u.end)
		if (!(r->kwflags[r->v[p].kw] & KF_SILENT))
			return 0;
	return 1;
}

/* Instance i's type: its keyword, or a complex one's "(A B ...)", cut. */
static void
type_text(const struct reader *r, size_t i, char *t, size_t size)
{
	const struct inst *x = &r->in[i];
	size_t k, p, n;

	if (!(x->flags & I_COMPLEX)) {
		snprintf(t, size, "%s", r->kws[x->kw]);
		return;
	}
	n = (size_t)snprintf(t, size, "(");
	for (k = 0, p = x->at + 1; k < r->v[x->at].n && n < size; k++, p = r->v[p].u.end)
		n += (size_t)snprintf(t + n, size - n, "%s%s", k ? " " : "", r->kws[r->v[p].kw]);
	if (n < size)
		snprintf(t + n, size - n, ")");
}

/*
 * After the last instance: the references resolved, the representations
 * walked, the B-splines read converted in the file's order, then one
 * warning for each instance held or unreferred to and not read.
 */
static int
finish(struct reader *r, cad_warn_fn *warn, void *ctx)
{
	char t[160], msg[256];
	size_t k, i;
	int flat;

	if (resolved(r) < 0)
		return -1;
	for (k = 0; k < r->norder; k++) {
		i = r->order[k];
		if ((r->kwflags[r->in[i].kw] & KF_ROOT) && !(r->in[i].flags & I_COMPLEX) &&
		    !(r->in[i].flags & I_REACHED) && walk(r, i) < 0)
			return -1;
	}
	for (k = 0; k < r->norder; k++) {
		i = r->order[k];
		/* a B-spline a face's edge is made of is the face's */
		if (!(r->in[i].flags & I_REACHED) && (r->in[i].flags & I_BOUND))
			continue;
		if (bspline(r, i) && convert(r, i, &flat) < 0)
			return -1;
		if (bspline(r, i) && !flat)
			r->in[i].flags |= I_READ;
		if (bspline(r, i) && flat)
			r->in[i].flags |= I_FLAT;
	}
	for (k = 0; k < r->norder && warn != NULL; k++) {
		i = r->order[k];
		if ((r->in[i].flags & (I_READ | I_REFD | I_REACHED)) == I_REFD ||
		    (r->in[i].flags & I_READ) || silent(r, i) ||
		    (bspline(r, i) && !(r->in[i].flags & (I_READ | I_FLAT))))
			continue;
		type_text(r, i, t, sizeof t);
		snprintf(msg, sizeof msg, "%s #%lld skipped%s", t, r->in[i].id,
		    r->in[i].flags & I_FLAT ? ": a curve in a surface's parameter space" : "");
		warn(ctx, r->name, r->in[i].line, msg);
	}
	return 0;
}

static void
reader_free(struct reader *r)
{
	size_t k;

	for (k = 0; k < r->nkw; k++)
		free(r->kws[k]);
	free(r->kws);
	free(r->kwflags);
	free(r->kwchild);
	free(r->kwhash);
	free(r->in);
	free(r->hash);
	free(r->order);
	free(r->pts);
	free(r->v);
	free(r->sa);
	free(r);
}

int
step_read(FILE *f, const char *name, struct dm_doc *doc, cad_warn_fn *warn,
    void *ctx, struct dm_err *e)
{
	struct reader *r;
	int rc;

	memset(doc, 0, sizeof *doc);
	doc->file = name;
	if ((r = calloc(1, sizeof *r)) == NULL)
		return dm_errc(e, DM_ENOMEM, name, 0, "out of memory");
	r->f = f;
	r->name = name;
	r->e = e;
	r->doc = doc;
	r->line = 1;
	r->cur = NOVAL;
	rc = known_init(r);
	if (rc == 0)
		rc = header_section(r);
	if (rc == 0)
		rc = data_sections(r);
	if (rc == 0)
		rc = finish(r, warn, ctx);
	reader_free(r);
	if (rc < 0)
		dm_doc_free(doc);
	return rc < 0 ? -1 : 0;
}
