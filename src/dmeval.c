/*
 * dmeval - evaluate curves and surfaces as plain columns.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "dmlimits.h"
#include "format.h"
#include "invert.h"
#include "num.h"
#include "params.h"
#include "sample.h"

static const char usage[] =
    "dmeval [-u] [-d K] [-n N | -n NU,NV] [-t T] [-f FILE] [-p X,Y,Z] [-o OUT]\n"
    "              [FILE]";

#define MAXPARAM 1000000000L	/* most parameters per direction of -n */
#define MAXOPT 4096		/* most -t and -p options */
#define GRID_BLOCK 256		/* parameters of -n evaluated together */

struct params {
	long n, nu, nv;		/* -n: curves, and the surface grid */
	double t[MAXOPT][2];	/* -t T or -t U,V */
	int nt;
	const char *tspec[MAXOPT];
	const char *file;	/* -f */
	double *fv[3];		/* -f values read for dimension 1 and 2 */
	long *fl[3], fn[3];
	int fdone[3];		/* the file was read for that dimension */
	double proj[MAXOPT][3];	/* -p */
	int np;
	int d;			/* -d */
	int u;			/* -u */
	struct cli_io io;
	const struct dm_doc *doc;	/* what is evaluated */
};

static double
lerp_param(double a, double b, long i, long n)
{
	if (n == 1 || i == 0)
		return a;
	if (i == n - 1)
		return b;
	return a + (b - a) * ((double)i / (double)(n - 1));
}

/* The -f values for objects of dimension dim, read once. */
static int
file_params(struct params *pa, int dim, struct dm_err *e)
{
	if (pa->fdone[dim])
		return 0;
	pa->fdone[dim] = 1;
	return dm_read_params(pa->file, dim, &pa->fv[dim], &pa->fl[dim], &pa->fn[dim], e);
}

static int
outside(double x, double lo, double hi)
{
	return !(x >= lo && x <= hi);
}

static int
domain_error(struct dm_err *e, const char *file, long line, const char *what,
    double x, double lo, double hi, const struct dm_object *o)
{
	char a[NUM_MAXLEN + 1], b[NUM_MAXLEN + 1], t[NUM_MAXLEN + 1];
	const char *of = o->head.file;
	long ol = o->head.line;

	num_format(a, lo);
	num_format(b, hi);
	num_format(t, x);
	if (file == NULL)
		return dm_errf(e, of, ol, "%s %s outside the domain [%s, %s]", what, t, a, b);
	return dm_errf(e, file, line, "%s %s outside the domain [%s, %s] of the %s at %s:%ld",
	    what, t, a, b, dm_obj_kind_name(o->kind), of, ol);
}

/* Every given parameter inside its object's domain; before any output. */
static int
check_params(struct params *pa, const struct dm_doc *doc, struct dm_err *e)
{
	int i, k, dim;
	long j;

	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *o = &doc->obj[i];
		double lo[2], hi[2];
		if (o->kind == DM_OBJ_CURVE) {
			dim = 1;
			lo[0] = curve_tmin(&o->curve);
			hi[0] = curve_tmax(&o->curve);
			if (pa->np > 0)
				continue;
		} else {
			dim = 2;
			lo[0] = surface_umin(&o->surface);
			hi[0] = surface_umax(&o->surface);
			lo[1] = surface_vmin(&o->surface);
			hi[1] = surface_vmax(&o->surface);
			if (pa->np > 0)
				continue;
		}
		for (k = 0; k < pa->nt; k++) {
			if ((dim == 1) != (strchr(pa->tspec[k], ',') == NULL))
				return dm_errf(e, NULL, 0, "-t %s: a %s needs -t %s", pa->tspec[k],
				    dim == 1 ? "curve" : "surface", dim == 1 ? "T" : "U,V");
			for (j = 0; j < dim; j++)
				if (outside(pa->t[k][j], lo[j], hi[j]))
					return domain_error(e, NULL, 0, "parameter",
					    pa->t[k][j], lo[j], hi[j], o);
		}
		if (pa->file) {
			if (file_params(pa, dim, e) < 0)
				return -1;
			for (j = 0; j < pa->fn[dim]; j++)
				for (k = 0; k < dim; k++)
					if (outside(pa->fv[dim][dim * j + k], lo[k], hi[k]))
						return domain_error(e,
						    strcmp(pa->file, "-") ? pa->file : "<stdin>",
						    pa->fl[dim][j], "parameter",
						    pa->fv[dim][dim * j + k], lo[k], hi[k], o);
		}
	}
	return 0;
}

/* One row; *hint is the span hint of the rows taken in order (basis.h). */
static void
curve_row(struct dm_out *o, const struct dm_curve *c, double t, int *hint,
    const struct params *pa)
{
	double D[3 * (DM_MAXDEG + 1)];

	if (pa->u) {
		out_num(o, t);
		out_char(o, ' ');
	}
	if (pa->d == 0)
		curve_point_at(c, t, hint, D);
	else
		curve_derivs_at(c, t, pa->d, hint, D);
	out_nums(o, D, 3 * (pa->d + 1));
	out_char(o, '\n');
}

static void
surface_row(struct dm_out *o, const struct dm_surface *s, double u, double v,
    int hint[2], const struct params *pa)
{
	double D[3 * (DM_MAXDEG + 1) * (DM_MAXDEG + 2) / 2];

	if (pa->u) {
		out_num(o, u);
		out_char(o, ' ');
		out_num(o, v);
		out_char(o, ' ');
	}
	if (pa->d == 0)
		surface_point_at(s, u, v, hint, D);
	else
		surface_derivs_at(s, u, v, pa->d, hint, D);
	out_nums(o, D, 3 * (pa->d + 1) * (pa->d + 2) / 2);
	out_char(o, '\n');
}

/* A -p line: the parameters (1 or 2), the closest point, its distance. */
static void
proj_row(struct dm_out *o, const double *t, int dim, const double pt[3], double dist)
{
	out_nums(o, t, dim);
	out_char(o, ' ');
	out_nums(o, pt, 3);
	out_char(o, ' ');
	out_num(o, dist);
	out_char(o, '\n');
}

/*
 * -n N points of a curve, evaluated a block at a time (curve_points_at:
 * the same numbers as curve_row's, with the divisions of consecutive
 * points overlapping; at -d K a point's derivatives after another's),
 * then written.
 */
static void
curve_grid(struct dm_out *o, const struct dm_curve *c, const struct params *pa)
{
	static double D[3 * (DM_MAXDEG + 1) * GRID_BLOCK];	/* 150 KiB: off the stack */
	double t[GRID_BLOCK], a = curve_tmin(c), b = curve_tmax(c);
	long i0;
	int i, m, w = 3 * (pa->d + 1), hint = -1;

	for (i0 = 0; i0 < pa->n; i0 += m) {
		m = pa->n - i0 < GRID_BLOCK ? (int)(pa->n - i0) : GRID_BLOCK;
		for (i = 0; i < m; i++)
			t[i] = lerp_param(a, b, i0 + i, pa->n);
		if (pa->d == 0)
			curve_points_at(c, t, m, &hint, D);
		else
			for (i = 0; i < m; i++)
				curve_derivs_at(c, t[i], pa->d, &hint, D + w * i);
		for (i = 0; i < m; i++) {
			if (pa->u) {
				out_num(o, t[i]);
				out_char(o, ' ');
			}
			out_nums(o, D + w * i, w);
			out_char(o, '\n');
		}
	}
}

static void
eval_curve(struct dm_out *o, const struct dm_curve *c, const struct params *pa)
{
	long i;
	int k, hint = -1;

	if (pa->np > 0) {
		for (k = 0; k < pa->np; k++) {
			double pt[3], dist, t = curve_invert(c, pa->proj[k], &dist);
			curve_point(c, t, pt);
			proj_row(o, &t, 1, pt, dist);
		}
		return;
	}
	if (pa->nt > 0 || pa->file) {
		for (k = 0; k < pa->nt; k++)
			curve_row(o, c, pa->t[k][0], &hint, pa);
		for (i = 0; pa->file && i < pa->fn[1]; i++)
			curve_row(o, c, pa->fv[1][i], &hint, pa);
		return;
	}
	curve_grid(o, c, pa);
}

static void
eval_surface(struct dm_out *o, const struct dm_surface *s, const struct params *pa)
{
	long i, j;
	int k, hint[2] = { -1, -1 };

	if (pa->np > 0) {
		for (k = 0; k < pa->np; k++) {
			double pt[3], uv[2], dist;

			surface_invert(s, pa->proj[k], &uv[0], &uv[1], &dist);
			surface_point(s, uv[0], uv[1], pt);
			proj_row(o, uv, 2, pt, dist);
		}
		return;
	}
	if (pa->nt > 0 || pa->file) {
		for (k = 0; k < pa->nt; k++)
			surface_row(o, s, pa->t[k][0], pa->t[k][1], hint, pa);
		for (i = 0; pa->file && i < pa->fn[2]; i++)
			surface_row(o, s, pa->fv[2][2 * i], pa->fv[2][2 * i + 1], hint, pa);
		return;
	}
	for (i = 0; i < pa->nu; i++) {
		double u = lerp_param(surface_umin(s), surface_umax(s), i, pa->nu);
		if (i)
			out_char(o, '\n');
		for (j = 0; j < pa->nv; j++)
			surface_row(o, s, u, lerp_param(surface_vmin(s), surface_vmax(s), j, pa->nv),
			    hint, pa);
	}
}

static void
eval_object(struct dm_out *o, const struct dm_object *ob, const struct params *pa)
{
	if (ob->kind == DM_OBJ_CURVE)
		eval_curve(o, &ob->curve, pa);
	else
		eval_surface(o, &ob->surface, pa);
}

/*
 * An object whose every evaluated number is proven finite beforehand
 * (curve_bounded, surface_bounded: bounds from the control points and
 * the knots, O(n)) is written as it is evaluated, in one pass, and its
 * first line goes out at once.  Only an object where the bounds prove
 * nothing (spans so short that 1 / span overflows, coordinates near the
 * largest double, weights near the least) or the -p points, found by
 * iteration, are evaluated once dry first: a value that overflows is then
 * reported with the object's line, and standard output stays empty.
 */
static int
check_finite(const struct dm_doc *doc, const struct params *pa, struct dm_err *e)
{
	struct dm_out dry;
	int i, failed;

	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];
		if (pa->np == 0 && (ob->kind == DM_OBJ_CURVE ?
		    curve_bounded(&ob->curve, pa->d) : surface_bounded(&ob->surface, pa->d)))
			continue;
		if (out_open_dry(&dry, e) < 0)
			return -1;
		eval_object(&dry, ob, pa);
		failed = dry.failed;
		out_close(&dry, 0, NULL);
		if (failed)
			return dm_errc(e, DM_ENUMERIC, ob->head.file, ob->head.line, "a computed value overflows a double (not finite)");
	}
	return 0;
}

/* -n N or -n NU,NV: N for curves, N x N or NU x NV for surfaces. */
static void
parse_n(struct params *pa, const char *arg)
{
	long n[2];

	if (cli_ints(arg, ',', 1, 1, MAXPARAM, n) == 0) {
		pa->n = pa->nu = pa->nv = n[0];
		return;
	}
	if (cli_ints(arg, ',', 2, 1, MAXPARAM, n) < 0)
		cli_badarg(usage, 'n', arg, "N or NU,NV, whole numbers from 1 to %ld",
		    MAXPARAM);
	if (n[0] * n[1] > MAXPARAM)
		cli_badarg(usage, 'n', arg, "a grid of at most %ld points", MAXPARAM);
	pa->n = pa->nu = n[0];
	pa->nv = n[1];
}

static void
parse(int argc, char *argv[], struct params *pa)
{
	long d;
	int ch;

	while ((ch = cli_getopt(argc, argv, "d:f:hn:o:p:t:u", usage, &pa->io)) != -1) {
		switch (ch) {
		case 'd':
			if (cli_int(optarg, 0, DM_MAXDEG, &d) < 0)
				cli_badarg(usage, ch, optarg, "an order from 0 to %d", DM_MAXDEG);
			pa->d = (int)d;
			break;
		case 'f':
			pa->file = optarg;
			break;
		case 'n':
			parse_n(pa, optarg);
			break;
		case 'p':
			if (pa->np == MAXOPT)
				cli_usage(usage, "too many -p options");
			if (cli_doubles(optarg, 3, pa->proj[pa->np]) < 0)
				cli_badarg(usage, ch, optarg, "X,Y,Z");
			pa->np++;
			break;
		case 't':
			if (pa->nt == MAXOPT)
				cli_usage(usage, "too many -t options");
			if (cli_doubles(optarg, 1, pa->t[pa->nt]) < 0 &&
			    cli_doubles(optarg, 2, pa->t[pa->nt]) < 0)
				cli_badarg(usage, ch, optarg, "T or U,V");
			pa->tspec[pa->nt++] = optarg;
			break;
		case 'u':
			pa->u = 1;
			break;
		}
	}
	if (pa->np > 0 && (pa->nt > 0 || pa->file))
		cli_usage(usage, "-p does not combine with -t or -f");
	cli_stdin_once(usage, &pa->io, 'f', &pa->file, pa->file ? 1 : 0);
}

/* The blocks of every object, two blank lines apart (gnuplot's index). */
static int
write_eval(struct dm_out *o, const void *what, struct dm_err *e)
{
	const struct params *pa = what;
	const struct dm_doc *doc = pa->doc;
	int i;

	(void)e;
	for (i = 0; i < doc->nobj; i++) {
		if (i)
			out_str(o, "\n\n");
		eval_object(o, &doc->obj[i], pa);
	}
	return 0;
}

int
main(int argc, char *argv[])
{
	static struct params pa;	/* 200 KiB of -t and -p: off the stack */
	struct dm_doc doc;
	struct dm_err e;
	int i;

	cli_init("dmeval");
	memset(&pa, 0, sizeof pa);	/* main may run again (the fuzz driver) */
	pa.n = 101;
	pa.nu = pa.nv = 101;
	parse(argc, argv, &pa);
	pa.doc = &doc;
	if (dm_read_path(pa.io.in, &doc, &e) < 0 ||
	    check_params(&pa, &doc, &e) < 0 ||
	    check_finite(&doc, &pa, &e) < 0 ||
	    cli_write(pa.io.out, write_eval, &pa, &e) < 0)
		cli_fail(&e);
	dm_doc_free(&doc);
	for (i = 1; i <= 2; i++) {
		free(pa.fv[i]);
		free(pa.fl[i]);
	}
	return 0;
}
