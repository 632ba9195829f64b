/*
 * dmstiff - the stiffness matrix K_ij = int alpha N_i'N_j' + beta N_i''N_j''
 * of each curve, as a stiffness block, a dense matrix, or an energy.
 */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "band.h"
#include "cli.h"
#include "format.h"
#include "mem.h"
#include "solve.h"
#include "stiffness.h"

static const char usage[] =
    "dmstiff [-a ALPHA] [-b BETA] [-d | -e] [-o OUT] [FILE]";

/* -d writes n^2 numbers: bounded so that no input can ask for terabytes. */
#define MAXDENSE	5000

struct opts {
	double alpha, beta;	/* -a, -b */
	int dense, energy;	/* -d, -e */
	cli_writer *write;	/* the curves' blocks, or what -d or -e writes */
	struct cli_io io;
};

/*
 * Each curve's stiffness block, in place of any it came with; every block
 * is computed before anything is written, so a curve that fails leaves
 * the output empty.
 */
static int
stiffen(struct dm_doc *doc, const struct opts *op, struct dm_err *e)
{
	struct dm_stiffness *ks;
	int i;

	for (i = 0; i < doc->nobj; i++) {
		struct dm_object *o = &doc->obj[i];
		const struct dm_curve *c = &o->curve;
		size_t len;

		if (o->kind != DM_OBJ_CURVE)
			continue;
		if (op->dense && c->n > MAXDENSE)
			return dm_errc(e, DM_ELIMIT, c->file, c->line,
			    "-d writes n^2 numbers: %d control points is more than %d", c->n, MAXDENSE);
		len = (size_t)c->n * (size_t)(c->p + 1);
		if ((ks = calloc(1, sizeof *ks)) == NULL ||
		    (ks->K = mem_zalloc(len, sizeof *ks->K)) == NULL) {
			free(ks);
			return dm_errc(e, DM_ENOMEM, c->file, c->line, "out of memory");
		}
		ks->alpha = op->alpha;
		ks->beta = op->beta;
		ks->n = c->n;
		ks->p = c->p;
		if (o->stiff != NULL)
			free(o->stiff->K);
		free(o->stiff);
		o->stiff = ks;
		stiffness_add(c->n, c->p, c->U, op->alpha, op->beta, 0, ks->K);
		if (stiffness_finite(ks->K, len, c->file, c->line, e) < 0)
			return -1;
	}
	return 0;
}

/* -d: each curve's K in full, n rows of n numbers. */
static int
write_dense(struct dm_out *out, const void *what, struct dm_err *e)
{
	const struct dm_doc *doc = what;
	int i, j, k;

	(void)e;
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *o = &doc->obj[i];
		const struct dm_stiffness *ks = o->stiff;

		if (o->kind != DM_OBJ_CURVE)
			continue;
		if (i > 0)
			out_char(out, '\n');
		for (j = 0; j < ks->n; j++) {
			for (k = 0; k < ks->n; k++) {
				if (k > 0)
					out_char(out, ' ');
				out_num(out, band_get(ks->n, ks->p, ks->K, j, k));
			}
			out_char(out, '\n');
		}
	}
	return 0;
}

/*
 * -e: each curve's 1/2 sum over x, y, z of P^T K P (homogeneous, and w
 * too, when rational), by quadrature of the curve's derivatives: the same
 * number without x^T K x's cancellation.  The stiffness is of curves
 * only: a surface gets a note on stderr that it was skipped, not a
 * silent gap in the numbers.
 */
static int
write_energy(struct dm_out *out, const void *what, struct dm_err *e)
{
	const struct dm_doc *doc = what;
	int i, j, cc;

	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *o = &doc->obj[i];
		const struct dm_curve *c = &o->curve;
		double *x;

		if (o->kind != DM_OBJ_CURVE) {
			fprintf(stderr, "%s: %s:%ld: -e: %s%s%s skipped: the energy is computed for curves only\n",
			    cli_progname(), o->head.file, o->head.line, dm_obj_kind_name(o->kind),
			    o->head.name ? " " : "", o->head.name ? o->head.name : "");
			continue;
		}
		if ((x = mem_alloc(4 * (size_t)c->n, sizeof *x)) == NULL)
			return dm_errc(e, DM_ENOMEM, c->file, c->line, "out of memory");
		for (j = 0; j < c->n; j++)
			for (cc = 0; cc < 4; cc++)
				x[(size_t)cc * c->n + j] = cc == 3 ? c->P[4 * j + 3] :
				    c->P[4 * j + cc] * c->P[4 * j + 3];
		out_num(out, stiffness_energy_quad(c->n, c->p, c->U, o->stiff->alpha,
		    o->stiff->beta, x, 1, 3 + c->rational, (size_t)c->n));
		free(x);
		out_char(out, '\n');
	}
	return 0;
}

static void
parse(int argc, char *argv[], struct opts *op)
{
	int ch;

	while ((ch = cli_getopt(argc, argv, "a:b:deho:", usage, &op->io)) != -1) {
		switch (ch) {
		case 'a':
			if (cli_double(optarg, &op->alpha) < 0 || op->alpha < 0)
				cli_badarg(usage, ch, optarg, "a number >= 0");
			break;
		case 'b':
			if (cli_double(optarg, &op->beta) < 0 || op->beta < 0)
				cli_badarg(usage, ch, optarg, "a number >= 0");
			break;
		case 'd':
			op->dense = 1;
			op->write = write_dense;
			break;
		case 'e':
			op->energy = 1;
			op->write = write_energy;
			break;
		}
	}
	if (op->dense && op->energy)
		cli_usage(usage, "-d and -e exclude each other");
}

int
main(int argc, char *argv[])
{
	struct opts op = {DM_ALPHA, DM_BETA, 0, 0, cli_write_doc, {NULL, NULL}};
	struct dm_doc doc;
	struct dm_err e;

	cli_init("dmstiff");
	parse(argc, argv, &op);
	if (dm_read_path(op.io.in, &doc, &e) < 0 ||
	    dm_doc_placed(&doc, &e) < 0 ||
	    stiffen(&doc, &op, &e) < 0 ||
	    cli_write(op.io.out, op.write, &doc, &e) < 0)
		cli_fail(&e);
	dm_doc_free(&doc);
	return 0;
}
