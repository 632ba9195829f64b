/*
 * dminfo - what a dm stream holds: per object its kind, name, degrees,
 * control points, domain, control box, weights, whether it is closed, its
 * energy, and the residual of each constraint record, as aligned text or
 * JSON.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "format.h"
#include "info.h"
#include "stiffness.h"

static const char usage[] =
    "dminfo [-a ALPHA] [-b BETA] [-j] [-o OUT] [FILE ...]";

struct opts {
	double alpha, beta;	/* -a, -b */
	int has_alpha, has_beta;
	int json;		/* -j */
	const char *out;	/* -o */
	struct dm_doc *doc;	/* the FILEs, read */
	int ndoc;
};

/* ---- what is said ---- */

/* The stiffnesses of ob's energy: -a and -b, else its stiffness block's, else dmstiff's. */
static void
stiffnesses(const struct opts *op, const struct dm_object *ob, double *alpha, double *beta)
{
	*alpha = op->has_alpha ? op->alpha : ob->stiff ? ob->stiff->alpha : DM_ALPHA;
	*beta = op->has_beta ? op->beta : ob->stiff ? ob->stiff->beta : DM_BETA;
}

/* A record's parameter, if it has one (a drag has none). */
static int
has_t(const struct dm_record *r)
{
	return r->kind != DM_REC_DRAG;
}

/* ---- plain text ---- */

/* "  KEY" padded to the column of the values. */
static void
key(struct dm_out *o, const char *k)
{
	size_t n = strlen(k);

	out_str(o, "  ");
	out_str(o, k);
	for (; n < 16; n++)
		out_char(o, ' ');
}

static void
yesno(struct dm_out *o, int y)
{
	out_str(o, y ? "yes" : "no");
}

/* "record J  KIND [K]  line L  [t T]  [residual R]"; c NULL for a loose record. */
static void
plain_record(struct dm_out *o, int j, const struct dm_record *r, const struct dm_curve *c)
{
	char k[32];
	size_t n;

	snprintf(k, sizeof k, "record %d", j + 1);
	key(o, k);
	if (r->kind == DM_REC_DERIV)
		snprintf(k, sizeof k, "deriv %d", r->order);
	else
		snprintf(k, sizeof k, "%s", dm_rec_keyword(r->kind));
	out_str(o, k);
	for (n = strlen(k); n < 8; n++)
		out_char(o, ' ');
	out_str(o, "  line ");
	out_long(o, r->line);
	if (has_t(r)) {
		out_str(o, "  t ");
		out_num(o, r->t);
	}
	if (c != NULL && r->kind != DM_REC_FORCE) {
		out_str(o, "  residual ");
		out_num(o, info_residual(r, c));
	}
	out_char(o, '\n');
}

static void
plain_shape(struct dm_out *o, const struct dm_object *ob)
{
	const struct dm_curve *c = &ob->curve;
	const struct dm_surface *s = &ob->surface;

	key(o, "degree");
	out_long(o, ob->kind == DM_OBJ_CURVE ? c->p : s->p);
	if (ob->kind == DM_OBJ_SURFACE) {
		out_char(o, ' ');
		out_long(o, s->q);
	}
	out_char(o, '\n');
	key(o, "control points");
	if (ob->kind == DM_OBJ_CURVE)
		out_long(o, c->n);
	else {
		out_long(o, (long)s->nu * s->nv);
		out_str(o, " (");
		out_long(o, s->nu);
		out_str(o, " x ");
		out_long(o, s->nv);
		out_char(o, ')');
	}
	out_char(o, '\n');
	key(o, "domain");
	if (ob->kind == DM_OBJ_CURVE) {
		out_num(o, curve_tmin(c));
		out_char(o, ' ');
		out_num(o, curve_tmax(c));
	} else {
		double d[4] = { surface_umin(s), surface_umax(s), surface_vmin(s), surface_vmax(s) };

		out_str(o, "u ");
		out_nums(o, d, 2);
		out_str(o, "  v ");
		out_nums(o, d + 2, 2);
	}
	out_char(o, '\n');
}

static int
plain_object(struct dm_out *o, const struct opts *op, const struct dm_object *ob,
    struct dm_err *e)
{
	struct info inf;
	double alpha, beta;
	int j;

	stiffnesses(op, ob, &alpha, &beta);
	if (info_object(ob, alpha, beta, &inf, e) < 0)
		return -1;
	out_str(o, ob->head.file);
	out_char(o, ':');
	out_long(o, ob->head.line);
	out_str(o, ": ");
	out_str(o, dm_obj_kind_name(ob->kind));
	if (ob->head.name != NULL) {
		out_char(o, ' ');
		out_str(o, ob->head.name);
	}
	out_char(o, '\n');
	plain_shape(o, ob);
	key(o, "control box");
	out_nums(o, inf.box.lo, 3);
	out_str(o, "  ");
	out_nums(o, inf.box.hi, 3);
	out_str(o, "\n");
	key(o, "size");
	out_num(o, inf.size);
	out_char(o, '\n');
	key(o, "rational");
	yesno(o, ob->kind == DM_OBJ_CURVE ? ob->curve.rational : ob->surface.rational);
	out_str(o, ", weights ");
	out_num(o, inf.wmin);
	out_str(o, " to ");
	out_num(o, inf.wmax);
	out_char(o, '\n');
	key(o, "closed");
	if (ob->kind == DM_OBJ_SURFACE) {
		out_str(o, "u ");
		yesno(o, inf.closed[0]);
		out_str(o, ", v ");
		yesno(o, inf.closed[1]);
	} else
		yesno(o, inf.closed[0]);
	out_char(o, '\n');
	if (ob->kind == DM_OBJ_CURVE) {
		key(o, "energy");
		out_num(o, inf.energy);
		out_str(o, " (alpha ");
		out_num(o, alpha);
		out_str(o, ", beta ");
		out_num(o, beta);
		out_str(o, ")\n");
	}
	if (ob->stiff != NULL) {
		key(o, "stiffness");
		out_str(o, "alpha ");
		out_num(o, ob->stiff->alpha);
		out_str(o, ", beta ");
		out_num(o, ob->stiff->beta);
		out_str(o, ", line ");
		out_long(o, ob->stiff->line);
		out_char(o, '\n');
	}
	for (j = 0; j < ob->nrec; j++)
		plain_record(o, j, &ob->rec[j], &ob->curve);
	return 0;
}

static int
write_plain(struct dm_out *o, const void *what, struct dm_err *e)
{
	const struct opts *op = what;
	int i, j, k;

	for (k = 0; k < op->ndoc; k++) {
		const struct dm_doc *d = &op->doc[k];

		if (d->nloose > 0) {
			out_str(o, d->file);
			out_str(o, ": records before any object\n");
		}
		for (j = 0; j < d->nloose; j++)
			plain_record(o, j, &d->loose[j], NULL);
		for (i = 0; i < d->nobj; i++)
			if (plain_object(o, op, &d->obj[i], e) < 0)
				return -1;
	}
	return 0;
}

/* ---- JSON ---- */

/* A JSON string: quotes, backslashes and control characters escaped. */
static void
jstr(struct dm_out *o, const char *s)
{
	static const char hex[] = "0123456789abcdef";

	out_char(o, '"');
	for (; *s; s++) {
		unsigned char ch = (unsigned char)*s;

		if (ch == '"' || ch == '\\') {
			out_char(o, '\\');
			out_char(o, ch);
		} else if (ch < 0x20) {
			out_str(o, "\\u00");
			out_char(o, hex[ch >> 4]);
			out_char(o, hex[ch & 15]);
		} else
			out_char(o, ch);
	}
	out_char(o, '"');
}

/* A number, null when it is not finite (JSON has no inf or nan). */
static void
jnum(struct dm_out *o, double x)
{
	if (isfinite(x))
		out_num(o, x);
	else
		out_str(o, "null");
}

/* ", \"KEY\": " before the value. */
static void
jkey(struct dm_out *o, const char *k, int first)
{
	if (!first)
		out_str(o, ", ");
	jstr(o, k);
	out_str(o, ": ");
}

static void
jnums(struct dm_out *o, const double *x, int n)
{
	int i;

	out_char(o, '[');
	for (i = 0; i < n; i++) {
		if (i > 0)
			out_str(o, ", ");
		jnum(o, x[i]);
	}
	out_char(o, ']');
}

static void
json_records(struct dm_out *o, const struct dm_record *r, int n, const struct dm_curve *c)
{
	int j;

	out_char(o, '[');
	for (j = 0; j < n; j++) {
		out_str(o, j > 0 ? ",\n    {" : "\n    {");
		jkey(o, "index", 1);
		out_long(o, j + 1);
		jkey(o, "line", 0);
		out_long(o, r[j].line);
		jkey(o, "kind", 0);
		jstr(o, dm_rec_keyword(r[j].kind));
		jkey(o, "order", 0);
		out_long(o, r[j].order);
		jkey(o, "t", 0);
		jnum(o, has_t(&r[j]) ? r[j].t : NAN);
		jkey(o, "residual", 0);
		jnum(o, c != NULL ? info_residual(&r[j], c) : NAN);
		out_char(o, '}');
	}
	out_str(o, n > 0 ? "\n  ]" : "]");
}

/* The object's shape: degree, control points, size, domain. */
static void
json_shape(struct dm_out *o, const struct dm_object *ob)
{
	const struct dm_curve *c = &ob->curve;
	const struct dm_surface *s = &ob->surface;

	jkey(o, "degree", 0);
	if (ob->kind == DM_OBJ_CURVE) {
		out_long(o, c->p);
		jkey(o, "control_points", 0);
		out_long(o, c->n);
		jkey(o, "domain", 0);
		jnums(o, (double[]){ curve_tmin(c), curve_tmax(c) }, 2);
		return;
	}
	jnums(o, (double[]){ s->p, s->q }, 2);
	jkey(o, "control_points", 0);
	out_long(o, (long)s->nu * s->nv);
	jkey(o, "net", 0);
	jnums(o, (double[]){ s->nu, s->nv }, 2);
	jkey(o, "domain", 0);
	out_char(o, '[');
	jnums(o, (double[]){ surface_umin(s), surface_umax(s) }, 2);
	out_str(o, ", ");
	jnums(o, (double[]){ surface_vmin(s), surface_vmax(s) }, 2);
	out_char(o, ']');
}

static int
json_object(struct dm_out *o, const struct opts *op, int i, const struct dm_object *ob,
    struct dm_err *e)
{
	struct info inf;
	double alpha, beta;
	int surf = ob->kind == DM_OBJ_SURFACE;

	stiffnesses(op, ob, &alpha, &beta);
	if (info_object(ob, alpha, beta, &inf, e) < 0)
		return -1;
	out_str(o, "\n  {");
	jkey(o, "index", 1);
	out_long(o, i + 1);
	jkey(o, "line", 0);
	out_long(o, ob->head.line);
	jkey(o, "kind", 0);
	jstr(o, dm_obj_kind_name(ob->kind));
	jkey(o, "name", 0);
	if (ob->head.name != NULL)
		jstr(o, ob->head.name);
	else
		out_str(o, "null");
	json_shape(o, ob);
	jkey(o, "control_box", 0);
	out_char(o, '{');
	jkey(o, "lo", 1);
	jnums(o, inf.box.lo, 3);
	jkey(o, "hi", 0);
	jnums(o, inf.box.hi, 3);
	out_char(o, '}');
	jkey(o, "size", 0);
	jnum(o, inf.size);
	jkey(o, "rational", 0);
	out_str(o, (surf ? ob->surface.rational : ob->curve.rational) ? "true" : "false");
	jkey(o, "weights", 0);
	jnums(o, (double[]){ inf.wmin, inf.wmax }, 2);
	jkey(o, "closed", 0);
	if (surf)
		out_str(o, inf.closed[0] ? "[true, " : "[false, ");
	out_str(o, inf.closed[surf] ? "true" : "false");
	if (surf)
		out_char(o, ']');
	jkey(o, "alpha", 0);
	jnum(o, surf ? NAN : alpha);
	jkey(o, "beta", 0);
	jnum(o, surf ? NAN : beta);
	jkey(o, "energy", 0);
	jnum(o, inf.energy);
	jkey(o, "stiffness", 0);
	out_str(o, ob->stiff != NULL ? "true" : "false");
	jkey(o, "records", 0);
	json_records(o, ob->rec, ob->nrec, &ob->curve);
	out_char(o, '}');
	return 0;
}

/* One JSON array of the FILEs: {"file", "records" before any object, "objects"}. */
static int
write_json(struct dm_out *o, const void *what, struct dm_err *e)
{
	const struct opts *op = what;
	int i, k;

	out_char(o, '[');
	for (k = 0; k < op->ndoc; k++) {
		const struct dm_doc *d = &op->doc[k];

		out_str(o, k > 0 ? ",\n{" : "\n{");
		jkey(o, "file", 1);
		jstr(o, d->file);
		jkey(o, "records", 0);
		json_records(o, d->loose, d->nloose, NULL);
		jkey(o, "objects", 0);
		out_char(o, '[');
		for (i = 0; i < d->nobj; i++) {
			if (i > 0)
				out_char(o, ',');
			if (json_object(o, op, i, &d->obj[i], e) < 0)
				return -1;
		}
		out_str(o, d->nobj > 0 ? "\n]}" : "]}");
	}
	out_str(o, op->ndoc > 0 ? "\n]\n" : "]\n");
	return 0;
}

/* ---- the run ---- */

static void
parse(int argc, char *argv[], struct opts *op, char ***files, int *nfiles)
{
	int ch, i, stdin_seen = 0;

	while ((ch = cli_getopt(argc, argv, "a:b:ho:j", usage, NULL)) != -1) {
		switch (ch) {
		case 'a':
			if (cli_double(optarg, &op->alpha) < 0 || op->alpha < 0)
				cli_badarg(usage, ch, optarg, "a number >= 0");
			op->has_alpha = 1;
			break;
		case 'b':
			if (cli_double(optarg, &op->beta) < 0 || op->beta < 0)
				cli_badarg(usage, ch, optarg, "a number >= 0");
			op->has_beta = 1;
			break;
		case 'j':
			op->json = 1;
			break;
		case 'o':
			op->out = optarg;
			break;
		}
	}
	*files = argv + optind;
	*nfiles = argc - optind;
	for (i = 0; i < *nfiles; i++) {
		if (strcmp((*files)[i], "-") != 0)
			continue;
		if (stdin_seen)
			cli_usage(usage, "- twice: standard input can be read once");
		stdin_seen = 1;
	}
}

int
main(int argc, char *argv[])
{
	struct opts op = { DM_ALPHA, DM_BETA, 0, 0, 0, NULL, NULL, 0 };
	char *none[] = { "-" }, **files;
	struct dm_err e;
	int i, n;

	cli_init("dminfo");
	parse(argc, argv, &op, &files, &n);
	if (n == 0) {
		files = none;
		n = 1;
	}
	if ((op.doc = calloc((size_t)n, sizeof *op.doc)) == NULL)
		cli_nomem();
	for (i = 0; i < n; i++, op.ndoc++)
		if (dm_read_path(files[i], &op.doc[i], &e) < 0)
			cli_fail(&e);
	if (cli_write(op.out, op.json ? write_json : write_plain, &op, &e) < 0)
		cli_fail(&e);
	for (i = 0; i < op.ndoc; i++)
		dm_doc_free(&op.doc[i]);
	free(op.doc);
	return 0;
}
