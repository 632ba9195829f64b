/*
 * dmsolve - manipulate B-spline and NURBS curves by energy minimisation
 * under point, derivative, pin and drag constraints and forces.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <sys/resource.h>

#include "cli.h"
#include "format.h"
#include "solve.h"
#include "stiffness.h"

static const char usage_text[] =
    "dmsolve [-a ALPHA] [-b BETA] [-c FILE]... [-k A] [-x] [-r [-g G]] [-v]\n"
    "               [-W K=W]... [-o FILE] [FILE]";

static void
usage(const char *fmt, const char *arg)
{
	cli_usage(usage_text, fmt, arg);
}

/* Wall-clock and processor seconds, for DM_TIMING. */
static void
now(double t[2])
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	t[0] = ts.tv_sec + ts.tv_nsec * 1e-9;
	t[1] = (double)clock() / CLOCKS_PER_SEC;
}

/* A constraint as the record that states it at its parameter (dm(5)). */
static void
write_applied(struct dm_out *out, const struct solve_con *q, int rational)
{
	struct dm_record r;

	memset(&r, 0, sizeof r);
	r.kind = q->order == 0 ? DM_REC_POINT : DM_REC_DERIV;
	r.order = q->order;
	r.t = q->t;
	memcpy(r.x, q->x, sizeof r.x);
	if (rational && q->order == 0) {
		r.has_w = 1;
		r.w = q->w;
	}
	dm_write_record(out, &r);
}

static void
verbose(const struct dm_curve *c, const struct solve_report *r, int exact)
{
	const char *prog = cli_progname();
	int k;

	for (k = 0; k < r->ncon; k++) {
		const struct solve_con *q = &r->con[k];

		fprintf(stderr, "%s: %s:%ld: constraint %d (order %d at t = %.17g", prog,
		    q->rec->file, q->rec->line, k + 1, q->order, q->t);
		if (c->rational && q->order == 0)
			fprintf(stderr, ", weight %.17g", q->w);
		fprintf(stderr, "): residual %.3e\n", q->resid);
	}
	fprintf(stderr, "%s: %s:%ld: energy before %.17g after %.17g", prog, c->file, c->line,
	    r->energy_before, r->energy_after);
	if (r->unchanged)
		fprintf(stderr, " (rest mode, nothing to do)\n");
	else {
		fprintf(stderr, "; condition estimate %.3g", r->cond);
		if (!exact && r->ncon > 0)
			fprintf(stderr, "; penalty up to %.3g", r->penalty_max);
		if (r->iterations > 1)
			fprintf(stderr, "; %d rational iterations", r->iterations);
		fputc('\n', stderr);
	}
}

int
main(int argc, char *argv[])
{
	struct solve_opts so;
	struct dm_doc doc, *cdoc = NULL;
	struct dm_err e;
	struct dm_out out;
	struct solve_report *rep;
	const struct dm_record **list;
	const char *outpath = NULL, *in;
	const char **cfile;
	long *wk;
	double *wv, t0[2], t1[2], t2[2], t3[2];
	int ch, nc = 0, i, k, j, v = 0, gflag = 0, timing;
	size_t nl;

	cli_init("dmsolve");
	memset(&so, 0, sizeof so);
	so.alpha = DM_ALPHA;
	so.beta = DM_BETA;
	cfile = calloc((size_t)argc, sizeof *cfile);
	wk = calloc((size_t)argc, sizeof *wk);
	wv = calloc((size_t)argc, sizeof *wv);
	if (!cfile || !wk || !wv) {
		fprintf(stderr, "dmsolve: out of memory\n");
		return 1;
	}
	while ((ch = getopt(argc, argv, "a:b:c:g:hk:o:rvxW:")) != -1) {
		switch (ch) {
		case 'a':
			if (cli_double(optarg, &so.alpha) < 0 || so.alpha < 0)
				usage("bad -a: %s (a number >= 0)", optarg);
			so.alpha_set = 1;
			break;
		case 'b':
			if (cli_double(optarg, &so.beta) < 0 || so.beta < 0)
				usage("bad -b: %s (a number >= 0)", optarg);
			so.beta_set = 1;
			break;
		case 'c':
			cfile[nc++] = optarg;
			break;
		case 'g':
			if (cli_double(optarg, &so.gamma) < 0 || so.gamma < 0)
				usage("bad -g: %s (a number >= 0)", optarg);
			gflag = 1;
			break;
		case 'k':
			if (cli_double(optarg, &so.penalty) < 0 || !(so.penalty > 0))
				usage("bad -k: %s (a number > 0)", optarg);
			break;
		case 'o':
			outpath = optarg;
			break;
		case 'r':
			so.rest = 1;
			break;
		case 'v':
			v = so.energies = 1;
			break;
		case 'x':
			so.exact = 1;
			break;
		case 'W': {
			char *eq = strchr(optarg, '=');

			if (eq == NULL)
				usage("bad -W: %s (K=W)", optarg);
			*eq = '\0';
			if (cli_int(optarg, 1, 1000000000L, &wk[so.nw]) < 0 ||
			    cli_double(eq + 1, &wv[so.nw]) < 0 || !(wv[so.nw] > 0)) {
				*eq = '=';
				usage("bad -W: %s (K=W, K >= 1, W > 0)", optarg);
			}
			so.nw++;
			break;
		}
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
	if (gflag && !so.rest)
		usage("-g needs rest mode (-r)", NULL);
	if (so.alpha == 0 && so.beta == 0)
		usage("-a and -b are both 0: there is no energy to minimise", NULL);
	so.wk = wk;
	so.wv = wv;
	in = argc == 1 ? argv[0] : "-";
	timing = getenv("DM_TIMING") != NULL && strcmp(getenv("DM_TIMING"), "1") == 0;

	now(t0);
	cdoc = calloc((size_t)nc + 1, sizeof *cdoc);
	if (cdoc == NULL) {
		fprintf(stderr, "dmsolve: out of memory\n");
		return 1;
	}
	nl = 0;
	for (i = 0; i < nc; i++) {
		if (dm_read_path(cfile[i], &cdoc[i], &e) < 0)
			cli_fail(&e);
		if (cdoc[i].nobj > 0) {
			const struct dm_object *o = &cdoc[i].obj[0];

			dm_errf(&e, cdoc[i].file, o->head.line,
			    "a -c file holds constraint and force records only, not curves or surfaces");
			cli_fail(&e);
		}
		nl += (size_t)cdoc[i].nloose;
	}
	if (dm_read_path(in, &doc, &e) < 0)
		cli_fail(&e);
	now(t1);

	if (dm_doc_placed(&doc, &e) < 0)
		cli_fail(&e);
	/* Each curve gets its own records, then those of the -c files. */
	rep = calloc((size_t)doc.nobj + 1, sizeof *rep);
	if (rep == NULL) {
		fprintf(stderr, "dmsolve: out of memory\n");
		return 1;
	}
	for (i = 0; i < doc.nobj; i++) {
		struct dm_object *o = &doc.obj[i];
		size_t nr = 0;

		if (o->kind != DM_OBJ_CURVE)
			continue;	/* a surface passes through as it is */
		list = malloc((nl + (size_t)o->nrec + 1) * sizeof *list);
		if (list == NULL) {
			fprintf(stderr, "dmsolve: out of memory\n");
			return 1;
		}
		for (k = 0; k < o->nrec; k++)
			list[nr++] = &o->rec[k];
		for (j = 0; j < nc; j++)
			for (k = 0; k < cdoc[j].nloose; k++) {
				if (dm_record_check(&cdoc[j].loose[k], &o->curve, &e) < 0)
					cli_fail(&e);
				list[nr++] = &cdoc[j].loose[k];
			}
		if (solve_curve(&o->curve, o->stiff, list, (int)nr, &so, &rep[i], &e) < 0)
			cli_fail(&e);
		if (v)
			verbose(&o->curve, &rep[i], so.exact);
		free(list);
	}
	now(t2);

	if (out_open(&out, outpath, &e) < 0)
		cli_fail(&e);
	dm_write_header(&out);
	for (i = 0; i < doc.nobj; i++) {
		struct dm_object *o = &doc.obj[i];

		if (o->kind != DM_OBJ_CURVE) {
			dm_write_surface(&out, &o->surface);
			continue;
		}
		dm_write_curve(&out, &o->curve);
		if (o->stiff != NULL)
			dm_write_stiffness(&out, o->stiff);
		for (k = 0; k < rep[i].ncon; k++)
			write_applied(&out, &rep[i].con[k], o->curve.rational);
		for (k = 0; k < rep[i].nforce; k++)
			dm_write_record(&out, rep[i].force[k]);
	}
	if (out_close(&out, 1, &e) < 0)
		cli_fail(&e);
	now(t3);
	if (timing) {
		struct rusage ru;

		getrusage(RUSAGE_SELF, &ru);
		fprintf(stderr, "dmsolve: timing: read %.3f s (cpu %.3f), solve %.3f s (cpu %.3f), write %.3f s (cpu %.3f), peak memory %ld KiB\n",
		    t1[0] - t0[0], t1[1] - t0[1], t2[0] - t1[0], t2[1] - t1[1],
		    t3[0] - t2[0], t3[1] - t2[1], (long)ru.ru_maxrss);
	}
	for (i = 0; i < doc.nobj; i++)
		solve_report_free(&rep[i]);
	free(rep);
	for (i = 0; i < nc; i++)
		dm_doc_free(&cdoc[i]);
	free(cdoc);
	dm_doc_free(&doc);
	free(cfile);
	free(wk);
	free(wv);
	return 0;
}
