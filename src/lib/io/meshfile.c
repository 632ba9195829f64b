/*
 * meshfile.c - triangle meshes as Wavefront OBJ (v, vt, vn, f v/vt/vn,
 * l for curves), ASCII and binary STL, and ASCII PLY (Paul Bourke's
 * descriptions of the three formats; binary STL as 3D Systems'
 * StereoLithography Interface Specification: an 80-byte header, a 32-bit
 * count, 50 bytes a facet, little-endian).  What is written and why:
 * meshfile.h.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "mem.h"
#include "mesh.h"
#include "meshfile.h"
#include "num.h"
#include "sample.h"

static const char *const fmtname[] = { "OBJ", "STL", "STL", "PLY" };

static int
finite3(const double x[3])
{
	return isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]);
}

/* ---- curves: OBJ polylines ---- */

/* What the curve's points go to: a count and a check, or v lines. */
struct polyline {
	struct dm_out *o;	/* NULL: count and check only */
	long n;
	int check;		/* note a point that is not finite */
	int bad;		/* one was not */
	int full;		/* more than MESH_MAXPARAM points */
};

static int
poly_cb(void *ctx, double t, const double *x)
{
	struct polyline *pl = ctx;

	(void)t;
	if (pl->o == NULL && ++pl->n > MESH_MAXPARAM)
		return pl->full = 1;
	if (pl->check && !finite3(x))
		return pl->bad = 1;
	if (pl->o != NULL) {
		pl->n++;
		out_str(pl->o, "v ");
		out_nums(pl->o, x, 3);
		out_char(pl->o, '\n');
	}
	return 0;
}

/*
 * The points of c: opt->nu of them equally spaced in the parameter (as
 * dmeval -n), or with -e the chord-height sampler as dmdxf -e uses it
 * (first pieces the degree, probed at the quarters, halved at most
 * MESH_MAXREFINE times).
 */
static int
curve_walk(const struct dm_curve *c, const struct meshfile_opts *opt,
    struct polyline *pl, struct dm_err *e)
{
	struct sample_src f = { c, NULL, 0, 0 };
	struct sample_opts so = { 3, NULL, opt->tol, 0, 0, MESH_MAXREFINE, SAMPLE_QUARTERS, 0, 0, NULL };
	double x[3];
	long i;
	int hint = -1;

	if (opt->tol > 0) {
		if (opt->tol < 1e-10 * extent_size(c->P, (size_t)c->n))
			return dm_errf(e, NULL, 0,
			    "-e %s is below 1e-10 of the curve's size %s: use a larger tolerance",
			    num_text(opt->tol).s, num_text(extent_size(c->P, (size_t)c->n)).s);
		so.per = c->p;
		sample_walk(&f, &so, poly_cb, pl);
	} else {
		for (i = 0; i < opt->nu && !pl->bad; i++) {
			curve_point_at(c, mesh_lerp(curve_tmin(c), curve_tmax(c), i, opt->nu), &hint, x);
			poly_cb(pl, 0, x);
		}
	}
	if (pl->full)
		return dm_errc(e, DM_ELIMIT, NULL, 0,
		    "the curve needs more than %ld points: use a larger -e", MESH_MAXPARAM);
	if (pl->bad)
		return dm_errc(e, DM_ENUMERIC, NULL, 0, "a point overflows a double (not finite)");
	return 0;
}

/* "o NAME", the object's name or its kind and number. */
static void
obj_name(struct dm_out *o, const struct dm_object *ob, int k)
{
	out_str(o, "o ");
	if (ob->head.name != NULL)
		out_str(o, ob->head.name);
	else {
		out_str(o, dm_obj_kind_name(ob->kind));
		out_long(o, k + 1);
	}
	out_char(o, '\n');
}

/* The curve's points as v lines and one l line through them. */
static void
obj_curve(struct dm_out *o, const struct dm_curve *c,
    const struct meshfile_opts *opt, long *nv)
{
	struct polyline pl = { o, 0, 0, 0, 0 };
	long i;

	curve_walk(c, opt, &pl, NULL);
	out_char(o, 'l');
	for (i = 1; i <= pl.n; i++) {
		out_char(o, ' ');
		out_long(o, *nv + i);
	}
	out_char(o, '\n');
	*nv += pl.n;
}

/* ---- surfaces ---- */

/* The vertex lines of OBJ ("v", "vt", "vn") or PLY (one line each). */
static void
vertices(struct dm_out *o, const struct mesh_grid *g, int ply)
{
	double x[3], n[3], t[2];
	long i, j, j0, j1;

	for (i = 0; i < g->nu; i++) {
		mesh_row(g, i, &j0, &j1);
		for (j = j0; j < j1; j++) {
			mesh_eval(g, i, j, x, n, t);
			if (ply) {
				out_nums(o, x, 3);
				out_char(o, ' ');
				out_nums(o, n, 3);
				out_char(o, ' ');
				out_nums(o, t, 2);
				out_char(o, '\n');
				continue;
			}
			out_str(o, "v ");
			out_nums(o, x, 3);
			out_str(o, "\nvt ");
			out_nums(o, t, 2);
			out_str(o, "\nvn ");
			out_nums(o, n, 3);
			out_char(o, '\n');
		}
	}
}

/*
 * v >= 0 in decimal before end: its first byte.  The faces' numbers are
 * most of an OBJ or PLY file, and snprintf took half of the time of
 * writing one.
 */
static char *
decimal(char *end, long v)
{
	do
		*--end = (char)('0' + v % 10);
	while ((v /= 10) > 0);
	return end;
}

/* The text of v at p: the byte after it. */
static char *
put_decimal(char *p, long v)
{
	char num[24], *d = decimal(num + sizeof num, v);
	size_t len = (size_t)(num + sizeof num - d);

	memcpy(p, d, len);
	return p + len;
}

/*
 * The triangles as OBJ "f v/vt/vn" (v numbered after vbase, vt and vn
 * after tbase) or PLY "3 a b c" (after vbase).
 */
static void
faces(struct dm_out *o, const struct mesh_grid *g, int ply, long vbase, long tbase)
{
	long i, j, tri[2][3], at[2][3];
	char line[2 + 3 * 3 * 25], *p;
	int k, c, n;

	for (i = 0; i < g->nu - 1; i++)
		for (j = 0; j < g->nv - 1; j++) {
			n = mesh_cell(g, i, j, tri, at);
			for (k = 0; k < n; k++) {
				p = line;
				*p++ = ply ? '3' : 'f';
				for (c = 0; c < 3; c++) {
					*p++ = ' ';
					p = put_decimal(p, vbase + tri[k][c] + !ply);
					if (ply)
						continue;
					*p++ = '/';
					p = put_decimal(p, tbase + tri[k][c] + 1);
					*p++ = '/';
					p = put_decimal(p, tbase + tri[k][c] + 1);
				}
				*p++ = '\n';
				out_bytes(o, line, (size_t)(p - line));
			}
		}
}

/* ---- STL ---- */

/* The points of rows of the grid, by column: row 0 and the two rows of a band. */
struct rows {
	double *r0, *a, *b;
	long ia, ib;
};

static void
eval_row(const struct mesh_grid *g, long i, double *x)
{
	long j, j0, j1;

	mesh_row(g, i, &j0, &j1);
	for (j = j0; j < j1; j++)
		mesh_point(g, i, j, x + 3 * j);
}

/* Corner (i, j) at its vertex's point: that of its own grid point. */
static void
corner(const struct mesh_grid *g, const struct rows *r, long i, long j, double x[3])
{
	long ri, rj;

	mesh_own(g, i, j, &ri, &rj);
	if (ri == r->ia)
		memcpy(x, r->a + 3 * rj, 3 * sizeof(double));
	else if (ri == r->ib)
		memcpy(x, r->b + 3 * rj, 3 * sizeof(double));
	else if (ri == 0)
		memcpy(x, r->r0 + 3 * rj, 3 * sizeof(double));
	else
		mesh_point(g, ri, rj, x);
}

/*
 * The unit normal of triangle a b c by the right-hand rule, as STL
 * defines a facet's (0 0 0 for a triangle without area): the edges are
 * scaled by their largest component first, so nothing overflows.
 */
static void
facet_normal(const double *a, const double *b, const double *c, double n[3])
{
	double d[2][3], m, l;
	int k, h;

	for (h = 0; h < 2; h++) {
		const double *q = h ? c : b;
		m = 0;
		for (k = 0; k < 3; k++)
			m = fmax(m, fabs(q[k] / 2 - a[k] / 2));
		for (k = 0; k < 3; k++)
			d[h][k] = m > 0 ? (q[k] / 2 - a[k] / 2) / m : 0;
	}
	n[0] = d[0][1] * d[1][2] - d[0][2] * d[1][1];
	n[1] = d[0][2] * d[1][0] - d[0][0] * d[1][2];
	n[2] = d[0][0] * d[1][1] - d[0][1] * d[1][0];
	l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
	for (k = 0; k < 3; k++)
		n[k] = l > 0 ? n[k] / l : 0;
	for (k = 0; k < 3; k++)
		n[k] += 0;	/* no -0 */
}

/* x as a little-endian IEEE single, whatever the host's byte order. */
static void
put_float(struct dm_out *o, double x)
{
	float f = (float)x;
	uint32_t u;
	char b[4];
	int k;

	memcpy(&u, &f, 4);
	for (k = 0; k < 4; k++)
		b[k] = (char)(u >> (8 * k) & 0xff);
	out_bytes(o, b, 4);
}

static void
put_u32(struct dm_out *o, unsigned long v)
{
	char b[4];
	int k;

	for (k = 0; k < 4; k++)
		b[k] = (char)(v >> (8 * k) & 0xff);
	out_bytes(o, b, 4);
}

static void
stl_facet(struct dm_out *o, double p[3][3], int binary)
{
	double n[3];
	int k, c;

	facet_normal(p[0], p[1], p[2], n);
	if (binary) {
		for (k = 0; k < 3; k++)
			put_float(o, n[k]);
		for (c = 0; c < 3; c++)
			for (k = 0; k < 3; k++)
				put_float(o, p[c][k]);
		out_bytes(o, "\0\0", 2);	/* the attribute byte count */
		return;
	}
	out_str(o, "  facet normal ");
	out_nums(o, n, 3);
	out_str(o, "\n    outer loop\n");
	for (c = 0; c < 3; c++) {
		out_str(o, "      vertex ");
		out_nums(o, p[c], 3);
		out_char(o, '\n');
	}
	out_str(o, "    endloop\n  endfacet\n");
}

/* The surface's facets, a band of two rows of points at a time. */
static int
stl_surface(struct dm_out *o, const struct mesh_grid *g, int binary, struct dm_err *e)
{
	struct rows r;
	double p[3][3], *t;
	long i, j, tri[2][3], at[2][3];
	int k, c, n;

	r.r0 = mem_work((size_t)g->nv, 9, "mesh", e);
	if (r.r0 == NULL)
		return -1;
	r.a = r.r0 + 3 * g->nv;
	r.b = r.a + 3 * g->nv;
	eval_row(g, 0, r.r0);
	memcpy(r.a, r.r0, 3 * (size_t)g->nv * sizeof(double));
	r.ia = 0;
	for (i = 0; i < g->nu - 1; i++) {
		r.ib = i + 1;
		eval_row(g, i + 1, r.b);
		for (j = 0; j < g->nv - 1; j++) {
			n = mesh_cell(g, i, j, tri, at);
			for (k = 0; k < n; k++) {
				for (c = 0; c < 3; c++)
					corner(g, &r, at[k][c] / g->nv, at[k][c] % g->nv, p[c]);
				stl_facet(o, p, binary);
			}
		}
		t = r.a;
		r.a = r.b;
		r.b = t;
		r.ia = i + 1;
	}
	free(r.r0);
	return 0;
}

/* ---- the whole file ---- */

static void
stl_name(struct dm_out *o, const struct dm_doc *doc)
{
	if (doc->nobj > 0 && doc->obj[0].head.name != NULL) {
		out_char(o, ' ');
		out_str(o, doc->obj[0].head.name);
	}
	out_char(o, '\n');
}

static void
header(struct dm_out *o, const struct meshfile *m)
{
	char h[80];

	switch (m->opt->format) {
	case MESHFILE_STL:
		out_str(o, "solid");
		stl_name(o, m->doc);
		break;
	case MESHFILE_STLB:
		/* not "solid": a reader would take the file for ASCII */
		memset(h, 0, sizeof h);
		memcpy(h, "dmmesh binary STL", 17);
		out_bytes(o, h, sizeof h);
		put_u32(o, (unsigned long)m->ntri);
		break;
	case MESHFILE_PLY:
		out_str(o, "ply\nformat ascii 1.0\ncomment dmmesh\nelement vertex ");
		out_long(o, m->nvert);
		out_str(o, "\nproperty double x\nproperty double y\nproperty double z\n"
		    "property double nx\nproperty double ny\nproperty double nz\n"
		    "property double s\nproperty double t\nelement face ");
		out_long(o, m->ntri);
		out_str(o, "\nproperty list uchar int vertex_indices\nend_header\n");
		break;
	case MESHFILE_OBJ:
		break;
	}
}

/* Every vertex of g evaluated: whether all are finite. */
static int
all_finite(const struct mesh_grid *g)
{
	double x[3], n[3], t[2];
	long i, j, j0, j1;

	for (i = 0; i < g->nu; i++) {
		mesh_row(g, i, &j0, &j1);
		for (j = j0; j < j1; j++) {
			mesh_eval(g, i, j, x, n, t);
			if (!finite3(x))
				return 0;
		}
	}
	return 1;
}

static int
prepare_surface(const struct dm_surface *s, const struct meshfile_opts *opt,
    struct meshfile *m, struct dm_err *e)
{
	struct mesh_grid g;
	size_t k, n = (size_t)s->nu * (size_t)s->nv;
	int rc = 0;

	if (opt->format == MESHFILE_STLB)
		for (k = 0; k < n; k++)
			if (!(fabs(s->P[4 * k]) <= FLT_MAX && fabs(s->P[4 * k + 1]) <= FLT_MAX &&
			    fabs(s->P[4 * k + 2]) <= FLT_MAX))
				return dm_errc(e, DM_ELIMIT, NULL, 0,
				    "a control point beyond a float's range (%s): binary STL holds floats",
				    num_text(FLT_MAX).s);
	if (mesh_grid(&g, s, opt->nu, opt->nv, opt->tol, e) < 0)
		return -1;
	if (!extent_bounded(s->P, n) && !all_finite(&g))
		rc = dm_errc(e, DM_ENUMERIC, NULL, 0, "a point overflows a double (not finite)");
	m->nvert += g.nvert;
	m->ntri += g.ntri;
	mesh_free(&g);
	return rc;
}

int
meshfile_prepare(const struct dm_doc *doc, const struct meshfile_opts *opt,
    struct meshfile *m, struct dm_err *e)
{
	int i, rc;

	m->doc = doc;
	m->opt = opt;
	m->nvert = m->ntri = 0;
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];

		if (ob->kind == DM_OBJ_CURVE) {
			struct polyline pl = { NULL, 0, 0, 0, 0 };

			if (opt->format != MESHFILE_OBJ)
				return dm_errf(e, ob->head.file, ob->head.line,
				    "a curve has no triangles: %s holds surfaces only (use -F obj)",
				    fmtname[opt->format]);
			pl.check = !extent_bounded(ob->curve.P, (size_t)ob->curve.n);
			rc = curve_walk(&ob->curve, opt, &pl, e);
		} else
			rc = prepare_surface(&ob->surface, opt, m, e);
		if (rc < 0) {
			e->file = ob->head.file;
			e->line = ob->head.line;
			return -1;
		}
	}
	if (opt->format == MESHFILE_PLY && m->nvert > INT32_MAX)
		return dm_errc(e, DM_ELIMIT, doc->file, 0,
		    "%ld vertices are more than PLY's int indices number (%ld): ask for fewer (-n, a larger -e)",
		    m->nvert, (long)INT32_MAX);
	if (opt->format == MESHFILE_STLB && m->ntri > (long)UINT32_MAX)
		return dm_errc(e, DM_ELIMIT, doc->file, 0,
		    "%ld triangles are more than binary STL's count holds (%lu): ask for fewer (-n, a larger -e)",
		    m->ntri, (unsigned long)UINT32_MAX);
	return 0;
}

/* One object in OBJ, or its triangles in STL, or its vertices (pass 0) or faces (1) in PLY. */
static int
write_object(struct dm_out *o, const struct meshfile *m, int k, int pass,
    long *vbase, long *tbase, struct dm_err *e)
{
	const struct dm_object *ob = &m->doc->obj[k];
	const struct meshfile_opts *opt = m->opt;
	struct mesh_grid g;
	int rc = 0;

	if (ob->kind == DM_OBJ_CURVE) {
		obj_name(o, ob, k);
		obj_curve(o, &ob->curve, opt, vbase);
		return 0;
	}
	if (mesh_grid(&g, &ob->surface, opt->nu, opt->nv, opt->tol, e) < 0)
		return -1;
	switch (opt->format) {
	case MESHFILE_OBJ:
		obj_name(o, ob, k);
		vertices(o, &g, 0);
		faces(o, &g, 0, *vbase, *tbase);
		*vbase += g.nvert;
		*tbase += g.nvert;
		break;
	case MESHFILE_STL:
	case MESHFILE_STLB:
		rc = stl_surface(o, &g, opt->format == MESHFILE_STLB, e);
		break;
	case MESHFILE_PLY:
		if (pass == 0)
			vertices(o, &g, 1);
		else
			faces(o, &g, 1, *vbase, 0);
		*vbase += g.nvert;
		break;
	}
	mesh_free(&g);
	return rc;
}

int
meshfile_write(struct dm_out *o, const struct meshfile *m, struct dm_err *e)
{
	long vbase, tbase;
	int k, pass, npass = m->opt->format == MESHFILE_PLY ? 2 : 1;

	header(o, m);
	for (pass = 0; pass < npass; pass++) {
		vbase = tbase = 0;
		for (k = 0; k < m->doc->nobj; k++)
			if (write_object(o, m, k, pass, &vbase, &tbase, e) < 0)
				return -1;
	}
	if (m->opt->format == MESHFILE_STL) {
		out_str(o, "endsolid");
		stl_name(o, m->doc);
	}
	return 0;
}
