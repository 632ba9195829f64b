/*
 * dmstiff - the stiffness matrix K_ij = int alpha N_i'N_j' + beta N_i''N_j''
 * of each curve, as a stiffness block, a dense matrix, or an energy.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "band.h"
#include "cli.h"
#include "format.h"
#include "mem.h"
#include "solve.h"
#include "stiffness.h"

static const char usage_text[] =
    "dmstiff [-a ALPHA] [-b BETA] [-d | -e] [-o FILE] [FILE]";

/* -d writes n^2 numbers: bounded so that no input can ask for terabytes. */
#define MAXDENSE	5000

static void
usage(const char *fmt, const char *arg)
{
	cli_usage(usage_text, fmt, arg);
}

int
main(int argc, char *argv[])
{
	struct dm_doc doc;
	struct dm_err e;
	struct dm_out out;
	struct dm_stiffness *ks;
	const char *outpath = NULL;
	double alpha = DM_ALPHA, beta = DM_BETA;
	int ch, dense = 0, energy = 0, i, j, k;

	cli_init("dmstiff");
	while ((ch = getopt(argc, argv, "a:b:deho:")) != -1) {
		switch (ch) {
		case 'a':
			if (cli_double(optarg, &alpha) < 0 || alpha < 0)
				usage("bad -a: %s (a number >= 0)", optarg);
			break;
		case 'b':
			if (cli_double(optarg, &beta) < 0 || beta < 0)
				usage("bad -b: %s (a number >= 0)", optarg);
			break;
		case 'd':
			dense = 1;
			break;
		case 'e':
			energy = 1;
			break;
		case 'o':
			outpath = optarg;
			break;
		case 'h':
			cli_help(usage_text);
			break;
		default:
			usage(NULL, NULL);
		}
	}
	argc -= optind;
	argv += optind;
	if (argc > 1)
		usage("too many files", NULL);
	if (dense && energy)
		usage("-d and -e exclude each other", NULL);
	if (dm_read_path(argc == 1 ? argv[0] : "-", &doc, &e) < 0)
		cli_fail(&e);

	if (dm_doc_placed(&doc, &e) < 0)
		cli_fail(&e);
	/* Compute every block first: nothing is written when a curve fails. */
	ks = calloc((size_t)doc.nobj + 1, sizeof *ks);
	if (ks == NULL) {
		fprintf(stderr, "dmstiff: out of memory\n");
		return 1;
	}
	for (i = 0; i < doc.nobj; i++) {
		const struct dm_curve *c = &doc.obj[i].curve;
		size_t len;

		if (doc.obj[i].kind != DM_OBJ_CURVE)
			continue;
		if (dense && c->n > MAXDENSE) {
			dm_errc(&e, DM_ELIMIT, c->file, c->line,
			    "-d writes n^2 numbers: %d control points is more than %d", c->n, MAXDENSE);
			cli_fail(&e);
		}
		len = (size_t)c->n * (size_t)(c->p + 1);
		ks[i].alpha = alpha;
		ks[i].beta = beta;
		ks[i].n = c->n;
		ks[i].p = c->p;
		ks[i].K = mem_zalloc(len, sizeof *ks[i].K);
		if (ks[i].K == NULL) {
			dm_errc(&e, DM_ENOMEM, c->file, c->line, "out of memory");
			cli_fail(&e);
		}
		stiffness_add(c->n, c->p, c->U, alpha, beta, 0, ks[i].K);
		if (stiffness_finite(ks[i].K, len, c->file, c->line, &e) < 0)
			cli_fail(&e);
	}

	if (out_open(&out, outpath, &e) < 0)
		cli_fail(&e);
	if (!dense && !energy)
		dm_write_header(&out);
	for (i = 0; i < doc.nobj; i++) {
		const struct dm_object *o = &doc.obj[i];
		const struct dm_curve *c = &o->curve;

		if (o->kind != DM_OBJ_CURVE) {
			if (!dense && !energy)
				dm_write_surface(&out, &o->surface);
			continue;
		}
		if (energy) {
			/*
			 * 1/2 sum over x, y, z of P^T K P (homogeneous, and w too,
			 * when rational), by quadrature of the curve's derivatives:
			 * the same number without x^T K x's cancellation.
			 */
			double *x = mem_alloc(4 * (size_t)c->n, sizeof *x);
			int cc;

			if (x == NULL) {
				out_close(&out, 0, NULL);
				dm_errc(&e, DM_ENOMEM, c->file, c->line, "out of memory");
				cli_fail(&e);
			}
			for (j = 0; j < c->n; j++)
				for (cc = 0; cc < 4; cc++)
					x[(size_t)cc * c->n + j] = cc == 3 ? c->P[4 * j + 3] :
					    c->P[4 * j + cc] * c->P[4 * j + 3];
			out_num(&out, stiffness_energy_quad(c->n, c->p, c->U, alpha, beta,
			    x, 1, 3 + c->rational, (size_t)c->n));
			free(x);
			out_char(&out, '\n');
		} else if (dense) {
			if (i > 0)
				out_char(&out, '\n');
			for (j = 0; j < c->n; j++) {
				for (k = 0; k < c->n; k++) {
					if (k > 0)
						out_char(&out, ' ');
					out_num(&out, band_get(c->n, c->p, ks[i].K, j, k));
				}
				out_char(&out, '\n');
			}
		} else {
			/* The curve, its new block, then its records as they came. */
			dm_write_curve(&out, c);
			dm_write_stiffness(&out, &ks[i]);
			for (k = 0; k < o->nrec; k++)
				dm_write_record(&out, &o->rec[k]);
		}
	}
	if (out_close(&out, 1, &e) < 0)
		cli_fail(&e);
	for (i = 0; i < doc.nobj; i++)
		free(ks[i].K);
	free(ks);
	dm_doc_free(&doc);
	return 0;
}
