/*
 * dxf.c - DXF output: R12 (AC1009) with sampled POLYLINEs and polyface
 * meshes, R2000 (AC1015) with exact SPLINEs (AutoCAD DXF Reference).
 *
 * The drawing is sampled and checked first (dxf_prepare), then written
 * twice by one walk over it: a counting pass that only hands out the
 * handles, so that $HANDSEED in the HEADER, which comes first, is known
 * to exceed every handle, and the real pass.  One walk serves both DXF
 * versions: the R2000 parts (handles, owners, subclass markers) are
 * written only when d->r2000 is set.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "curve.h"
#include "dxf.h"
#include "mem.h"
#include "num.h"
#include "sample.h"
#include "shape.h"
#include "surface.h"

/* ---- sampling ---- */

struct ptbuf {
	double *p;
	long n, cap;
	long *budget;		/* points left for the whole drawing */
	struct dm_err *e;	/* for push_cb */
};

static int
pt_push(struct ptbuf *b, const double x[3], struct dm_err *e)
{
	if (!isfinite(x[0]) || !isfinite(x[1]) || !isfinite(x[2]))
		return dm_errc(e, DM_ENUMERIC, NULL, 0, "a sampled point overflows a double (not finite)");
	if (*b->budget <= 0)
		return dm_errc(e, DM_ELIMIT, NULL, 0,
		    "drawing needs more than %ld sampled points: ask for fewer (a smaller -n, a larger -e)",
		    DXF_MAXPOINTS);
	if (b->n == b->cap) {
		long cap = b->cap ? 2 * b->cap : 256;
		double *p = mem_grow(b->p, 3 * (size_t)b->n, 3 * (size_t)cap, sizeof(double));

		if (p == NULL)
			return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory for %ld sampled points", cap);
		b->p = p;
		b->cap = cap;
	}
	memcpy(b->p + 3 * b->n, x, sizeof(double) * 3);
	b->n++;
	(*b->budget)--;
	return 0;
}

/* pt_push as the sampler's callback. */
static int
push_cb(void *ctx, double t, const double *x)
{
	struct ptbuf *b = ctx;

	(void)t;
	return pt_push(b, x, b->e);
}

/*
 * 0 when the budget holds the spans of [U_p, U_n] cut into per pieces
 * each, their per * spans + 1 parameters; else -1 with e filled.
 */
static int
span_check(const double *U, int n, int p, long per, long budget,
    const char *fix, struct dm_err *e)
{
	long spans = sample_nspans(U, n, p);

	if (per > (budget - 1) / spans)
		return dm_errc(e, DM_ELIMIT, NULL, 0,
		    "%ld knot spans of %ld points each exceed %ld sampled points: %s",
		    spans, per, DXF_MAXPOINTS, fix);
	return 0;
}

/* The parameters of sample_params, in a new array *t of *nt. */
static int
span_params(const double *U, int n, int p, long per, long budget, double **t,
    long *nt, struct dm_err *e)
{
	if (span_check(U, n, p, per, budget, "ask for fewer (-n)", e) < 0)
		return -1;
	*nt = per * sample_nspans(U, n, p) + 1;
	if ((*t = malloc(sizeof(double) * (size_t)*nt)) == NULL)
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory for %ld parameters", *nt);
	sample_params(U, n, p, per, *t);
	return 0;
}

/*
 * A curve's polyline: per pieces per span (-n), or with -e the sampler's
 * chord-height halving from one piece per degree, tested at the quarters.
 */
static int
sample_curve(const struct dm_curve *c, const struct dxf_opts *opt,
    struct ptbuf *b, struct dm_err *e)
{
	struct sample_src f = { c, NULL, 0, 0 };
	struct sample_opts so = { 3, NULL, opt->tol, 0, 0, 0, SAMPLE_QUARTERS, 0, 0, NULL };

	so.per = opt->tol > 0 ? c->p : opt->ncurve;
	so.maxdepth = opt->tol > 0 ? DXF_MAXREFINE : 0;
	/*
	 * A chord height below 1e-10 of the curve's size asks for points
	 * past what doubles resolve (a full circle would already need 2e5):
	 * refused at once rather than after sampling up to the budget.
	 */
	if (opt->tol > 0 && opt->tol < 1e-10 * extent_size(c->P, (size_t)c->n))
		return dm_errf(e, NULL, 0,
		    "-e %s is below 1e-10 of the curve's size %s: use a larger tolerance",
		    num_text(opt->tol).s, num_text(extent_size(c->P, (size_t)c->n)).s);
	if (span_check(c->U, c->n, c->p, so.per, *b->budget, opt->tol > 0 ?
	    "-e starts from degree-many points a span; use -n 1 instead of -e, or spline entities (-s)" :
	    "ask for fewer (-n)", e) < 0)
		return -1;
	b->e = e;
	return sample_walk(&f, &so, push_cb, b) != 0 ? -1 : 0;
}

static int
sample_surface(const struct dm_surface *s, const struct dxf_opts *opt,
    struct dxf_item *it, struct ptbuf *b, struct dm_err *e)
{
	double *tu = NULL, *tv = NULL, x[3];
	long nu, nv, i, j;
	int rc = -1;

	if (span_params(s->U, s->nu, s->p, opt->nu, *b->budget, &tu, &nu, e) < 0 ||
	    span_params(s->V, s->nv, s->q, opt->nv, *b->budget, &tv, &nv, e) < 0)
		goto done;
	if (nu > *b->budget / nv) {
		dm_errc(e, DM_ELIMIT, NULL, 0,
		    "a grid of %ld x %ld points exceeds %ld sampled points: ask for fewer (-n)",
		    nu, nv, DXF_MAXPOINTS);
		goto done;
	}
	if (!opt->faces && (nu * nv > DXF_MAXMESH || (nu - 1) * (nv - 1) > DXF_MAXMESH)) {
		dm_errc(e, DM_ELIMIT, NULL, 0,
		    "a polyface mesh of %ld x %ld vertices exceeds DXF's %d: ask for fewer (-n) or 3DFACEs (-f)",
		    nu, nv, DXF_MAXMESH);
		goto done;
	}
	for (i = 0; i < nu; i++)
		for (j = 0; j < nv; j++) {
			surface_point(s, tu[i], tv[j], x);
			if (pt_push(b, x, e) < 0)
				goto done;
		}
	it->rows = nu;
	it->cols = nv;
	rc = 0;
done:
	free(tu);
	free(tv);
	return rc;
}

/*
 * SPLINE flags (group 70): 4 rational; 8 planar, with the plane's normal,
 * when the control points lie in a plane (then so does the curve); 16
 * linear when they lie on a line; 1 closed when the ends meet.
 */
static void
spline_flags(const struct dm_curve *c, struct dxf_item *it)
{
	const double *P = c->P, *a = NULL, *b = NULL;
	double ext = 0, best = 0, u[3], v[3], nrm[3], len, eps, ends[2][3];
	int i, k, flags = c->rational ? 4 : 0, big;

	for (i = 1; i < c->n; i++) {
		double d = 0;

		for (k = 0; k < 3; k++)
			d += (P[4 * i + k] - P[k]) * (P[4 * i + k] - P[k]);
		if (d > ext) {
			ext = d;
			a = P + 4 * i;
		}
	}
	ext = sqrt(ext);
	big = 0;
	eps = 1e-12 * ext;
	nrm[0] = nrm[1] = 0;
	nrm[2] = 1;
	if (a != NULL) {
		for (k = 0; k < 3; k++)
			u[k] = a[k] - P[k];
		for (i = 1; i < c->n; i++) {
			double d = seg_dist3(P + 4 * i, P, a);

			if (d > best) {
				best = d;
				b = P + 4 * i;
			}
		}
		if (b == NULL || best <= eps) {
			/*
			 * linear: the normal is the coordinate axis least along
			 * the line (z on a tie), made perpendicular to it
			 */
			double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], dz;

			flags |= 16;
			for (k = 1; k < 3; k++)
				if (fabs(u[k]) <= fabs(u[big]))
					big = k;
			dz = u[big] / uu;
			for (k = 0; k < 3; k++)
				nrm[k] = (k == big) - dz * u[k];
		} else {
			for (k = 0; k < 3; k++)
				v[k] = b[k] - P[k];
			nrm[0] = u[1] * v[2] - u[2] * v[1];
			nrm[1] = u[2] * v[0] - u[0] * v[2];
			nrm[2] = u[0] * v[1] - u[1] * v[0];
		}
		len = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
		for (k = 0; k < 3; k++)
			nrm[k] /= len;
		shape_orient(nrm);
		if ((flags & 16) || shape_in_plane(P, (size_t)c->n, nrm, eps))
			flags |= 8;
	} else
		flags |= 8 | 16;	/* all control points coincide */
	curve_point(c, curve_tmin(c), ends[0]);
	curve_point(c, curve_tmax(c), ends[1]);
	if (ext > 0 && seg_dist3(ends[0], ends[1], ends[1]) <= eps)
		flags |= 1;
	it->flags = flags;
	memcpy(it->normal, nrm, sizeof nrm);
}

void
dxf_layer_name(const char *name, char out[DXF_MAXLAYER + 1])
{
	size_t i;

	if (name == NULL || *name == '\0') {
		strcpy(out, "0");
		return;
	}
	for (i = 0; name[i] != '\0' && i < DXF_MAXLAYER; i++) {
		int ch = (unsigned char)name[i];

		if (ch >= 'a' && ch <= 'z')
			ch -= 'a' - 'A';
		else if (!((ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
		    ch == '$' || ch == '-' || ch == '_'))
			ch = '_';
		out[i] = (char)ch;
	}
	out[i] = '\0';
}

static int
layer_cmp(const void *a, const void *b)
{
	return strcmp(a, b);
}

int
dxf_prepare(const struct dm_doc *doc, const struct dxf_opts *opt,
    struct dxf_drawing *d, struct dm_err *e)
{
	struct dm_extent ext = { { 0 }, { 0 }, 0 };
	long budget = DXF_MAXPOINTS, k;
	int j;

	memset(d, 0, sizeof *d);
	d->r2000 = opt->spline;
	d->faces = opt->faces;
	d->item = calloc((size_t)doc->nobj + 1, sizeof *d->item);
	d->layer = calloc((size_t)doc->nobj + 1, sizeof *d->layer);
	if (d->item == NULL || d->layer == NULL) {
		dxf_free(d);
		return dm_errc(e, DM_ENOMEM, doc->file, 0, "out of memory");
	}
	for (j = 0; j < doc->nobj; j++) {
		const struct dm_object *ob = &doc->obj[j];
		struct dxf_item *it = &d->item[j];
		struct ptbuf b = {NULL, 0, 0, &budget, NULL};
		const char *file;
		long line;
		int rc;

		if (ob->kind == DM_OBJ_CURVE) {
			file = ob->curve.file;
			line = ob->curve.line;
			dxf_layer_name(ob->curve.name, it->layer);
			if (opt->spline) {
				it->kind = DXF_SPLINE;
				it->curve = &ob->curve;
				spline_flags(&ob->curve, it);
				extent_add(&ext, 3, ob->curve.P, (size_t)ob->curve.n, 4);
				rc = 0;
			} else {
				it->kind = DXF_POLYLINE;
				rc = sample_curve(&ob->curve, opt, &b, e);
			}
		} else {
			file = ob->surface.file;
			line = ob->surface.line;
			dxf_layer_name(ob->surface.name, it->layer);
			it->kind = DXF_MESH;
			rc = sample_surface(&ob->surface, opt, it, &b, e);
		}
		it->pts = b.p;
		it->npts = b.n;
		d->nitem++;
		if (rc < 0) {
			dxf_free(d);
			if (e != NULL) {
				e->file = file;
				e->line = line;
			}
			return -1;
		}
		extent_add(&ext, 3, it->pts, (size_t)it->npts, 3);
	}
	if (ext.n > 0) {
		memcpy(d->lo, ext.lo, sizeof d->lo);
		memcpy(d->hi, ext.hi, sizeof d->hi);
	}
	/* the layer table: "0", then the other names sorted, once each */
	for (j = 0; j < d->nitem; j++)
		memcpy(d->layer[j + 1], d->item[j].layer, sizeof d->layer[0]);
	strcpy(d->layer[0], "0");
	qsort(d->layer + 1, (size_t)d->nitem, sizeof d->layer[0], layer_cmp);
	for (d->nlayer = 1, k = 1; k <= d->nitem; k++)
		if (strcmp(d->layer[k], "0") != 0 &&
		    strcmp(d->layer[k], d->layer[d->nlayer - 1]) != 0)
			memcpy(d->layer[d->nlayer++], d->layer[k], sizeof d->layer[0]);
	return 0;
}

void
dxf_free(struct dxf_drawing *d)
{
	int j;

	if (d->item != NULL)
		for (j = 0; j < d->nitem; j++)
			free(d->item[j].pts);
	free(d->item);
	free(d->layer);
	memset(d, 0, sizeof *d);
}

/* ---- writing ---- */

/* Handles of the fixed parts of an R2000 drawing; the rest count up. */
enum {
	H_ROOT = 1, H_GROUP,
	H_VPORT_T, H_LTYPE_T, H_LAYER_T, H_STYLE_T, H_VIEW_T, H_UCS_T,
	H_APPID_T, H_DIMSTYLE_T, H_BR_T,
	H_VPORT, H_BYBLOCK, H_BYLAYER, H_CONTINUOUS, H_STYLE, H_APPID,
	H_DIMSTYLE, H_BR_MODEL, H_BR_PAPER,
	H_BLOCK_MODEL, H_ENDBLK_MODEL, H_BLOCK_PAPER, H_ENDBLK_PAPER,
	H_FIRST
};

struct w {
	struct dm_out *o;	/* NULL: the counting pass */
	const struct dxf_drawing *d;
	unsigned long next;	/* next free handle */
	unsigned long seed;	/* $HANDSEED, from the counting pass */
};

/*
 * A group code as printf("%3d\n") writes it, without printf: a DXF file
 * is half group codes, and printf's parsing of its format was a third of
 * dmdxf's time.
 */
static void
g_code(struct w *w, int code)
{
	char buf[16], *q = buf + sizeof buf;
	unsigned v = code < 0 ? 0u - (unsigned)code : (unsigned)code;

	*--q = '\n';
	do
		*--q = (char)('0' + v % 10);
	while ((v /= 10) != 0);
	if (code < 0)
		*--q = '-';
	while (buf + sizeof buf - q < 4)
		*--q = ' ';
	out_bytes(w->o, q, (size_t)(buf + sizeof buf - q));
}

static void
g_str(struct w *w, int code, const char *s)
{
	if (w->o == NULL)
		return;
	g_code(w, code);
	out_str(w->o, s);
	out_char(w->o, '\n');
}

static void
g_int(struct w *w, int code, long v)
{
	if (w->o == NULL)
		return;
	g_code(w, code);
	out_long(w->o, v);
	out_char(w->o, '\n');
}

static void
g_num(struct w *w, int code, double x)
{
	if (w->o == NULL)
		return;
	g_code(w, code);
	out_num(w->o, x);
	out_char(w->o, '\n');
}

static void
g_hex(struct w *w, int code, unsigned long h)
{
	char buf[24], *q = buf + sizeof buf;

	if (w->o == NULL)
		return;
	/* printf's "%lX", without printf (g_code) */
	*--q = '\0';
	do
		*--q = "0123456789ABCDEF"[h % 16];
	while ((h /= 16) != 0);
	g_str(w, code, q);
}

/* A point: groups code, code + 10, code + 20. */
static void
g_pt(struct w *w, int code, const double x[3])
{
	g_num(w, code, x[0]);
	g_num(w, code + 10, x[1]);
	g_num(w, code + 20, x[2]);
}

static void
g_pt2(struct w *w, int code, double x, double y)
{
	g_num(w, code, x);
	g_num(w, code + 10, y);
}

static const double origin[3] = {0, 0, 0};

static void
section(struct w *w, const char *name)
{
	g_str(w, 0, "SECTION");
	g_str(w, 2, name);
}

static void
header_var(struct w *w, const char *name)
{
	g_str(w, 9, name);
}

static void
write_header(struct w *w)
{
	const struct dxf_drawing *d = w->d;

	section(w, "HEADER");
	header_var(w, "$ACADVER");
	g_str(w, 1, d->r2000 ? "AC1015" : "AC1009");
	header_var(w, "$DWGCODEPAGE");
	g_str(w, 3, "ANSI_1252");
	header_var(w, "$INSBASE");
	g_pt(w, 10, origin);
	header_var(w, "$EXTMIN");
	g_pt(w, 10, d->lo);
	header_var(w, "$EXTMAX");
	g_pt(w, 10, d->hi);
	if (d->r2000) {
		header_var(w, "$HANDSEED");
		g_hex(w, 5, w->seed);
	}
	g_str(w, 0, "ENDSEC");
}

/* A table head; R2000 adds its handle, owner 0 and subclass. */
static void
table(struct w *w, const char *name, unsigned long h, long count)
{
	g_str(w, 0, "TABLE");
	g_str(w, 2, name);
	if (w->d->r2000) {
		g_hex(w, 5, h);
		g_hex(w, 330, 0);
		g_str(w, 100, "AcDbSymbolTable");
	}
	g_int(w, 70, count);
	if (w->d->r2000 && strcmp(name, "DIMSTYLE") == 0)
		g_str(w, 100, "AcDbDimStyleTable");
}

/* A table record: R2000 adds handle (105 for DIMSTYLE), owner, subclasses. */
static void
record(struct w *w, const char *type, unsigned long h, unsigned long owner,
    const char *subclass, const char *name)
{
	g_str(w, 0, type);
	if (w->d->r2000) {
		g_hex(w, strcmp(type, "DIMSTYLE") == 0 ? 105 : 5, h);
		g_hex(w, 330, owner);
		g_str(w, 100, "AcDbSymbolTableRecord");
		g_str(w, 100, subclass);
	}
	g_str(w, 2, name);
	/* standard flags; a BLOCK_RECORD has none in R2000 */
	if (strcmp(type, "BLOCK_RECORD") != 0)
		g_int(w, 70, 0);
}

static void
write_tables(struct w *w)
{
	const struct dxf_drawing *d = w->d;
	double ctr[3], size = 0;
	int k, r2000 = d->r2000;

	/* halves first: extents near DBL_MAX must not overflow the view */
	for (k = 0; k < 3; k++) {
		ctr[k] = d->lo[k] / 2 + d->hi[k] / 2;
		size = fmax(size, d->hi[k] / 2 - d->lo[k] / 2);
	}
	size = size > 0 ? fmin(2.5 * size, DBL_MAX) : 1.25;
	section(w, "TABLES");

	/* the active viewport: a plan view of the extents, centred on them */
	table(w, "VPORT", H_VPORT_T, 1);
	record(w, "VPORT", H_VPORT, H_VPORT_T, "AcDbViewportTableRecord", "*ACTIVE");
	g_pt2(w, 10, 0, 0);
	g_pt2(w, 11, 1, 1);
	g_pt2(w, 12, 0, 0);		/* view centre in DCS: the target */
	g_pt2(w, 13, 0, 0);
	g_pt2(w, 14, 1, 1);
	g_pt2(w, 15, 1, 1);
	g_num(w, 16, 0);
	g_num(w, 26, 0);
	g_num(w, 36, 1);
	g_pt(w, 17, ctr);
	g_num(w, 40, size);
	g_num(w, 41, 1.5);
	g_num(w, 42, 50);
	g_num(w, 43, 0);
	g_num(w, 44, 0);
	g_num(w, 50, 0);
	g_num(w, 51, 0);
	g_int(w, 71, 0);
	g_int(w, 72, 1000);
	g_int(w, 73, 1);
	g_int(w, 74, 3);
	g_int(w, 75, 0);
	g_int(w, 76, 0);
	g_int(w, 77, 0);
	g_int(w, 78, 0);
	g_str(w, 0, "ENDTAB");

	table(w, "LTYPE", H_LTYPE_T, r2000 ? 3 : 1);
	for (k = r2000 ? 0 : 2; k < 3; k++) {
		static const char *names[3] = {"ByBlock", "ByLayer", "Continuous"};

		record(w, "LTYPE", H_BYBLOCK + k, H_LTYPE_T, "AcDbLinetypeTableRecord", names[k]);
		g_str(w, 3, k == 2 ? "Solid line" : "");
		g_int(w, 72, 65);
		g_int(w, 73, 0);
		g_num(w, 40, 0);
	}
	g_str(w, 0, "ENDTAB");

	table(w, "LAYER", H_LAYER_T, d->nlayer);
	for (k = 0; k < d->nlayer; k++) {
		record(w, "LAYER", w->next++, H_LAYER_T, "AcDbLayerTableRecord", d->layer[k]);
		g_int(w, 62, 7);
		g_str(w, 6, "Continuous");
	}
	g_str(w, 0, "ENDTAB");

	table(w, "STYLE", H_STYLE_T, 1);
	record(w, "STYLE", H_STYLE, H_STYLE_T, "AcDbTextStyleTableRecord", "Standard");
	g_num(w, 40, 0);
	g_num(w, 41, 1);
	g_num(w, 50, 0);
	g_int(w, 71, 0);
	g_num(w, 42, 2.5);
	g_str(w, 3, "txt");
	g_str(w, 4, "");
	g_str(w, 0, "ENDTAB");

	table(w, "VIEW", H_VIEW_T, 0);
	g_str(w, 0, "ENDTAB");
	table(w, "UCS", H_UCS_T, 0);
	g_str(w, 0, "ENDTAB");

	table(w, "APPID", H_APPID_T, 1);
	record(w, "APPID", H_APPID, H_APPID_T, "AcDbRegAppTableRecord", "ACAD");
	g_str(w, 0, "ENDTAB");

	table(w, "DIMSTYLE", H_DIMSTYLE_T, 1);
	record(w, "DIMSTYLE", H_DIMSTYLE, H_DIMSTYLE_T, "AcDbDimStyleTableRecord", "Standard");
	g_str(w, 0, "ENDTAB");

	if (r2000) {
		table(w, "BLOCK_RECORD", H_BR_T, 2);
		record(w, "BLOCK_RECORD", H_BR_MODEL, H_BR_T, "AcDbBlockTableRecord", "*Model_Space");
		record(w, "BLOCK_RECORD", H_BR_PAPER, H_BR_T, "AcDbBlockTableRecord", "*Paper_Space");
		g_str(w, 0, "ENDTAB");
	}
	g_str(w, 0, "ENDSEC");
}

/*
 * The start of an entity; R2000 adds a handle, the owner and the
 * AcDbEntity subclass (and the paper space flag 67 for that block).
 * Returns the handle (0 in R12).
 */
static unsigned long
entity(struct w *w, const char *type, const char *layer, unsigned long owner,
    int paper)
{
	unsigned long h = 0;

	g_str(w, 0, type);
	if (w->d->r2000) {
		h = w->next++;
		g_hex(w, 5, h);
		g_hex(w, 330, owner);
		g_str(w, 100, "AcDbEntity");
		if (paper)
			g_int(w, 67, 1);
	}
	g_str(w, 8, layer);
	return h;
}

static void
subclass(struct w *w, const char *name)
{
	if (w->d->r2000)
		g_str(w, 100, name);
}

static void
write_blocks(struct w *w)
{
	static const char *names[2] = {"*Model_Space", "*Paper_Space"};
	int k;

	section(w, "BLOCKS");
	if (w->d->r2000)
		for (k = 0; k < 2; k++) {
			unsigned long br = k ? H_BR_PAPER : H_BR_MODEL;
			unsigned long save = w->next;

			/* the blocks' handles are fixed, not counted */
			w->next = k ? H_BLOCK_PAPER : H_BLOCK_MODEL;
			entity(w, "BLOCK", "0", br, k);
			subclass(w, "AcDbBlockBegin");
			g_str(w, 2, names[k]);
			g_int(w, 70, 0);
			g_pt(w, 10, origin);
			g_str(w, 3, names[k]);
			g_str(w, 1, "");
			entity(w, "ENDBLK", "0", br, k);
			subclass(w, "AcDbBlockEnd");
			w->next = save;
		}
	g_str(w, 0, "ENDSEC");
}

static void
seqend(struct w *w, const char *layer, unsigned long owner)
{
	entity(w, "SEQEND", layer, owner, 0);
}

static void
write_polyline(struct w *w, const struct dxf_item *it)
{
	unsigned long h;
	long i;

	h = entity(w, "POLYLINE", it->layer, H_BR_MODEL, 0);
	subclass(w, "AcDb3dPolyline");
	g_int(w, 66, 1);
	g_pt(w, 10, origin);
	g_int(w, 70, 8);
	for (i = 0; i < it->npts; i++) {
		entity(w, "VERTEX", it->layer, h, 0);
		subclass(w, "AcDbVertex");
		subclass(w, "AcDb3dPolylineVertex");
		g_pt(w, 10, it->pts + 3 * i);
		g_int(w, 70, 32);
	}
	seqend(w, it->layer, h);
}

static void
write_mesh(struct w *w, const struct dxf_item *it)
{
	long i, j, nf = (it->rows - 1) * (it->cols - 1), cols = it->cols;
	unsigned long h = 0;

	if (!w->d->faces) {
		/* polyface mesh: the grid's vertices, then one face per cell */
		h = entity(w, "POLYLINE", it->layer, H_BR_MODEL, 0);
		subclass(w, "AcDbPolyFaceMesh");
		g_int(w, 66, 1);
		g_pt(w, 10, origin);
		g_int(w, 70, 64);
		g_int(w, 71, it->npts);
		g_int(w, 72, nf);
		for (i = 0; i < it->npts; i++) {
			entity(w, "VERTEX", it->layer, h, 0);
			subclass(w, "AcDbVertex");
			subclass(w, "AcDbPolyFaceMeshVertex");
			g_pt(w, 10, it->pts + 3 * i);
			g_int(w, 70, 192);
		}
	}
	for (i = 0; i + 1 < it->rows; i++)
		for (j = 0; j + 1 < cols; j++) {
			long c[4] = { i * cols + j, (i + 1) * cols + j,
			    (i + 1) * cols + j + 1, i * cols + j + 1 };
			int k;

			if (w->d->faces) {
				entity(w, "3DFACE", it->layer, H_BR_MODEL, 0);
				subclass(w, "AcDbFace");
				for (k = 0; k < 4; k++)
					g_pt(w, 10 + k, it->pts + 3 * c[k]);
				continue;
			}
			entity(w, "VERTEX", it->layer, h, 0);
			subclass(w, "AcDbFaceRecord");
			g_pt(w, 10, origin);
			g_int(w, 70, 128);
			for (k = 0; k < 4; k++)
				g_int(w, 71 + k, c[k] + 1);
		}
	if (!w->d->faces)
		seqend(w, it->layer, h);
}

static void
write_spline(struct w *w, const struct dxf_item *it)
{
	const struct dm_curve *c = it->curve;
	int i;

	entity(w, "SPLINE", it->layer, H_BR_MODEL, 0);
	g_str(w, 100, "AcDbSpline");
	if (it->flags & 8)
		g_pt(w, 210, it->normal);
	g_int(w, 70, it->flags);
	g_int(w, 71, c->p);
	g_int(w, 72, c->n + c->p + 1);
	g_int(w, 73, c->n);
	g_int(w, 74, 0);
	g_num(w, 42, 1e-10);
	g_num(w, 43, 1e-10);
	for (i = 0; i < c->n + c->p + 1; i++)
		g_num(w, 40, c->U[i]);
	if (c->rational)
		for (i = 0; i < c->n; i++)
			g_num(w, 41, c->P[4 * i + 3]);
	for (i = 0; i < c->n; i++)
		g_pt(w, 10, c->P + 4 * i);
}

static void
write_entities(struct w *w)
{
	int j;

	section(w, "ENTITIES");
	for (j = 0; j < w->d->nitem; j++) {
		const struct dxf_item *it = &w->d->item[j];

		if (it->kind == DXF_SPLINE)
			write_spline(w, it);
		else if (it->kind == DXF_POLYLINE)
			write_polyline(w, it);
		else
			write_mesh(w, it);
	}
	g_str(w, 0, "ENDSEC");
}

/* The root dictionary with the (empty) group dictionary, as R2000 needs. */
static void
write_objects(struct w *w)
{
	section(w, "OBJECTS");
	g_str(w, 0, "DICTIONARY");
	g_hex(w, 5, H_ROOT);
	g_hex(w, 330, 0);
	g_str(w, 100, "AcDbDictionary");
	g_int(w, 281, 1);
	g_str(w, 3, "ACAD_GROUP");
	g_hex(w, 350, H_GROUP);
	g_str(w, 0, "DICTIONARY");
	g_hex(w, 5, H_GROUP);
	g_hex(w, 330, H_ROOT);
	g_str(w, 100, "AcDbDictionary");
	g_int(w, 281, 1);
	g_str(w, 0, "ENDSEC");
}

static void
walk(struct w *w)
{
	w->next = H_FIRST;
	write_header(w);
	if (w->d->r2000) {
		section(w, "CLASSES");
		g_str(w, 0, "ENDSEC");
	}
	write_tables(w);
	write_blocks(w);
	write_entities(w);
	if (w->d->r2000)
		write_objects(w);
	g_str(w, 0, "EOF");
}

void
dxf_write(struct dm_out *o, const struct dxf_drawing *d)
{
	struct w w = {NULL, d, 0, 0};

	walk(&w);		/* count the handles */
	w.seed = w.next;
	w.o = o;
	walk(&w);
}
