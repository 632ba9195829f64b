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

#define WIDTH	80	/* the longest line written, unless a token is longer */

struct wr {
	struct dm_out *o;
	int col;
	long id;		/* the last instance's id */
};

static const struct {
	const char *arg, *prefix;
} units[STEP_NUNIT] = {
	{ "mm", ".MILLI." }, { "cm", ".CENTI." }, { "m", "$" }, { "in", NULL }
};

int
step_unit_parse(const char *s)
{
	int k;

	for (k = 0; k < STEP_NUNIT; k++)
		if (strcmp(s, units[k].arg) == 0)
			return k;
	return -1;
}

/* A token: on the next line, indented, when it would pass WIDTH. */
static void
tok(struct wr *w, const char *t, size_t n)
{
	if (w->col > 0 && w->col + (int)n > WIDTH) {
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

	w->id++;
	tok(w, t, (size_t)snprintf(t, sizeof t, "#%ld=", w->id));
	return w->id;
}

/* A reference, then the delimiter d (0 for none). */
static void
ref(struct wr *w, long id, int d)
{
	char t[32];
	int n = snprintf(t, sizeof t, "#%ld", id);

	if (d)
		t[n++] = (char)d;
	tok(w, t, (size_t)n);
}

static void
int_(struct wr *w, long v, int d)
{
	char t[32];
	int n = snprintf(t, sizeof t, "%ld", v);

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
header(struct wr *w, const struct step_opts *opt)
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
 * The length unit of -U (an inch as the SI millimetre times 25.4), the
 * radian and the steradian; then the uncertainty, 1e-10 of the largest
 * coordinate (as dmiges's resolution), and the context of them.  The
 * context's id.
 */
static long
context(struct wr *w, const struct dm_doc *doc, enum step_unit unit)
{
	long len, mm, ex, unc, rad;
	double big = max_coord(doc);

	len = begin_inst(w);
	puts_(w, "(LENGTH_UNIT()NAMED_UNIT(*)SI_UNIT(");
	puts_(w, units[unit].prefix ? units[unit].prefix : ".MILLI.");
	puts_(w, ",.METRE.))");
	end_inst(w);
	if (unit == STEP_IN) {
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
step_write(struct dm_out *o, const struct dm_doc *doc, const struct step_opts *opt,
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
