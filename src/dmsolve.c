/*
 * dmsolve - manipulate B-spline and NURBS curves by energy minimisation
 * under point, derivative, pin, drag and move constraints and forces.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <sys/resource.h>

#include "cli.h"
#include "format.h"
#include "num.h"
#include "solve.h"
#include "stiffness.h"

static const char usage[] =
    "dmsolve [-a ALPHA] [-b BETA] [-c FILE] [-k A] [-x] [-r [-g G]] [-v]\n"
    "               [-W K=W] [-X K] [-o OUT] [FILE]";

#define MAXCON 1000000000L	/* the largest constraint number of -W */

struct opts {
	struct solve_opts so;	/* -a -b -g -k -r -x -W, and -v's energies */
	const char **cfile;	/* -c FILE, in order */
	int nc;
	long *wk;		/* -W K=W: so.wk and so.wv */
	double *wv;
	long *xk;		/* -X K: the constraints released */
	int nx;
	int verbose;		/* -v */
	int warned;		/* the rest mode warning given */
	struct cli_io io;
};

/* The -c files as read: their records apply to every curve. */
struct cfiles {
	struct dm_doc *doc;
	int n;
	size_t nrec;		/* the records of them all */
};

/* -W K=W: the constraint number K from 1, its weight W > 0. */
static int
parse_weight(const char *s, long *k, double *w)
{
	char *end;

	*k = strtol(s, &end, 10);
	if (end == s || *end != '=' || *k < 1 || *k > MAXCON)
		return -1;
	return cli_double(end + 1, w) < 0 || !(*w > 0) ? -1 : 0;
}

/* -X K: a constraint number K from 1. */
static int
parse_number(const char *s, long *k)
{
	char *end;

	*k = strtol(s, &end, 10);
	return end == s || *end != '\0' || *k < 1 || *k > MAXCON ? -1 : 0;
}

static void
parse(int argc, char *argv[], struct opts *op)
{
	struct solve_opts *so = &op->so;
	int ch, gflag = 0;

	memset(op, 0, sizeof *op);
	so->alpha = DM_ALPHA;
	so->beta = DM_BETA;
	/* at most one -c or -W per argument */
	op->cfile = calloc((size_t)argc, sizeof *op->cfile);
	op->wk = calloc((size_t)argc, sizeof *op->wk);
	op->wv = calloc((size_t)argc, sizeof *op->wv);
	op->xk = calloc((size_t)argc, sizeof *op->xk);
	if (!op->cfile || !op->wk || !op->wv || !op->xk)
		cli_nomem();
	while ((ch = cli_getopt(argc, argv, "a:b:c:g:hk:o:rvxW:X:", usage, &op->io)) != -1) {
		switch (ch) {
		case 'a':
			if (cli_double(optarg, &so->alpha) < 0 || so->alpha < 0)
				cli_badarg(usage, ch, optarg, "a number >= 0");
			so->alpha_set = 1;
			break;
		case 'b':
			if (cli_double(optarg, &so->beta) < 0 || so->beta < 0)
				cli_badarg(usage, ch, optarg, "a number >= 0");
			so->beta_set = 1;
			break;
		case 'c':
			op->cfile[op->nc++] = optarg;
			break;
		case 'g':
			if (cli_double(optarg, &so->gamma) < 0 || so->gamma < 0)
				cli_badarg(usage, ch, optarg, "a number >= 0");
			gflag = 1;
			break;
		case 'k':
			if (cli_double(optarg, &so->penalty) < 0 || !(so->penalty > 0))
				cli_badarg(usage, ch, optarg, "a number > 0");
			break;
		case 'r':
			so->rest = 1;
			break;
		case 'v':
			op->verbose = so->energies = 1;
			break;
		case 'x':
			so->exact = 1;
			break;
		case 'W':
			if (parse_weight(optarg, &op->wk[so->nw], &op->wv[so->nw]) < 0)
				cli_badarg(usage, ch, optarg,
				    "K=W, a constraint number K >= 1 and a weight W > 0");
			so->nw++;
			break;
		case 'X':
			if (parse_number(optarg, &op->xk[op->nx]) < 0)
				cli_badarg(usage, ch, optarg, "a constraint number K >= 1");
			op->nx++;
			break;
		}
	}
	cli_stdin_once(usage, &op->io, 'c', op->cfile, op->nc);
	if (gflag && !so->rest)
		cli_usage(usage, "-g needs rest mode (-r)");
	if (so->alpha == 0 && so->beta == 0)
		cli_usage(usage, "-a and -b are both 0: there is no energy to minimise");
	so->wk = op->wk;
	so->wv = op->wv;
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

/* DM_TIMING=1: the seconds of reading, solving and writing, and the peak memory. */
static void
timing(double t[4][2])
{
	const char *env = getenv("DM_TIMING");
	struct rusage ru;

	if (env == NULL || strcmp(env, "1") != 0)
		return;
	getrusage(RUSAGE_SELF, &ru);
	fprintf(stderr, "dmsolve: timing: read %.3f s (cpu %.3f), solve %.3f s (cpu %.3f), write %.3f s (cpu %.3f), peak memory %ld KiB\n",
	    t[1][0] - t[0][0], t[1][1] - t[0][1], t[2][0] - t[1][0], t[2][1] - t[1][1],
	    t[3][0] - t[2][0], t[3][1] - t[2][1], (long)ru.ru_maxrss);
}

static void
verbose(const struct dm_curve *c, const struct solve_report *r, int exact)
{
	const char *prog = cli_progname();
	int k;

	for (k = 0; k < r->ncon; k++) {
		const struct solve_con *q = &r->con[k];

		fprintf(stderr, "%s: %s:%ld: constraint %d (order %d at t = %s", prog,
		    q->rec->file, q->rec->line, k + 1, q->order, num_text(q->t).s);
		if (c->rational && q->order == 0)
			fprintf(stderr, ", weight %s", num_text(q->w).s);
		fprintf(stderr, "): residual %.3e\n", q->resid);
	}
	fprintf(stderr, "%s: %s:%ld: energy before %s after %s", prog, c->file, c->line,
	    num_text(r->energy_before).s, num_text(r->energy_after).s);
	if (r->unchanged)
		fprintf(stderr, " (rest mode, nothing to do)\n");
	else {
		fprintf(stderr, "; condition estimate %.3g", r->cond);
		if (!exact && r->ncon > 0)
			fprintf(stderr, "; penalty up to %.3g", r->penalty_max);
		fputc('\n', stderr);
	}
}

/* The -c files, each of records only, read before the input. */
static int
read_cfiles(const struct opts *op, struct cfiles *cf, struct dm_err *e)
{
	int i;

	cf->n = 0;
	cf->nrec = 0;
	if ((cf->doc = calloc((size_t)op->nc + 1, sizeof *cf->doc)) == NULL)
		cli_nomem();
	for (i = 0; i < op->nc; i++) {
		struct dm_doc *d = &cf->doc[i];

		if (dm_read_path(op->cfile[i], d, e) < 0)
			return -1;
		cf->n++;
		if (d->nobj > 0)
			return dm_errf(e, d->file, d->obj[0].head.line,
			    "a -c file holds constraint and force records only, not curves or surfaces");
		cf->nrec += (size_t)d->nloose;
	}
	return 0;
}

/* A constraint as the record that states it at its parameter (dm(5)). */
static struct dm_record
applied(const struct solve_con *q, int rational)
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
	return r;
}

/* Whether constraint number k (from 1) is released by -X. */
static int
released(const struct opts *op, long k)
{
	int i;

	for (i = 0; i < op->nx; i++)
		if (op->xk[i] == k)
			return 1;
	return 0;
}

/*
 * -X: the constraints released from list (numbered from 1 as -W numbers
 * them, forces not counted) are left out, and so->wk (wk, as many as
 * op->so.nw) renumbered to the constraints that remain, so that -W K and
 * -X K name the same constraint.  0, or -1 with e filled for a -X K or
 * -W K past the last constraint, or a -W K released by -X.
 */
static int
release(const struct dm_curve *c, const struct dm_record **list, size_t *nr,
    const struct opts *op, struct solve_opts *so, long *wk, struct dm_err *e)
{
	size_t i, kept = 0;
	long ncon = 0, k, below;
	int j;

	for (i = 0; i < *nr; i++)
		ncon += list[i]->kind != DM_REC_FORCE;
	for (j = 0; j < op->nx; j++)
		if (op->xk[j] > ncon)
			return dm_errf(e, c->file, c->line, "-X %ld: the curve has %ld constraint%s",
			    op->xk[j], ncon, ncon == 1 ? "" : "s");
	for (j = 0; j < so->nw; j++) {
		if (so->wk[j] > ncon)
			return dm_errf(e, c->file, c->line, "-W %ld: the curve has %ld constraint%s",
			    so->wk[j], ncon, ncon == 1 ? "" : "s");
		if (released(op, so->wk[j]))
			return dm_errf(e, c->file, c->line,
			    "-W %ld: constraint %ld is released by -X", so->wk[j], so->wk[j]);
		for (k = 1, below = 0; k < so->wk[j]; k++)
			below += released(op, k);
		wk[j] = so->wk[j] - below;
	}
	so->wk = wk;
	for (i = 0, k = 0; i < *nr; i++)
		if (list[i]->kind == DM_REC_FORCE || !released(op, ++k))
			list[kept++] = list[i];
	*nr = kept;
	return 0;
}

/*
 * One warning a run: rest mode without a foundation and a single point
 * constraint.  The displacement's energy is then least, zero, for a
 * constant D (K 1 = 0 and B 1 = 1): every control point, homogeneous on a
 * rational curve, moves by the same vector, and on a B-spline the whole
 * curve translates.
 */
static void
rigid_warning(struct opts *op, const struct solve_report *r)
{
	if (op->warned || !op->so.rest || op->so.gamma > 0 || r->unchanged ||
	    r->ncon != 1 || r->con[0].order != 0)
		return;
	op->warned = 1;
	fprintf(stderr, "%s: warning: in rest mode with no foundation a single point constraint moves every control point by the same vector (the curve translates); add -g G, an elastic foundation, to keep the edit local\n",
	    cli_progname());
}

/*
 * Solve curve o under its own records and then those of the -c files;
 * its records become the constraints as applied and the forces, as the
 * output states them.
 */
static int
solve_object(struct dm_object *o, const struct cfiles *cf, struct opts *op,
    struct dm_err *e)
{
	const struct dm_record **list;
	struct dm_record *rec;
	struct solve_report r;
	struct solve_opts so = op->so;
	long *wk;
	size_t nr = 0;
	int i, k, rc = 0;

	list = malloc((cf->nrec + (size_t)o->nrec + 1) * sizeof *list);
	wk = malloc(((size_t)so.nw + 1) * sizeof *wk);
	if (list == NULL || wk == NULL)
		cli_nomem();
	for (k = 0; k < o->nrec; k++)
		list[nr++] = &o->rec[k];
	for (i = 0; i < cf->n && rc == 0; i++)
		for (k = 0; k < cf->doc[i].nloose && rc == 0; k++) {
			if ((rc = dm_record_check(&cf->doc[i].loose[k], &o->curve, e)) == 0)
				list[nr++] = &cf->doc[i].loose[k];
		}
	if (rc == 0 && op->nx > 0)
		rc = release(&o->curve, list, &nr, op, &so, wk, e);
	if (rc == 0)
		rc = solve_curve(&o->curve, o->stiff, list, (int)nr, &so, &r, e);
	free(list);
	free(wk);
	if (rc < 0)
		return -1;
	rigid_warning(op, &r);
	if (op->verbose)
		verbose(&o->curve, &r, op->so.exact);
	if ((rec = calloc((size_t)r.ncon + (size_t)r.nforce + 1, sizeof *rec)) == NULL)
		cli_nomem();
	for (k = 0; k < r.ncon; k++)
		rec[k] = applied(&r.con[k], o->curve.rational);
	for (k = 0; k < r.nforce; k++)
		rec[r.ncon + k] = *r.force[k];
	free(o->rec);
	o->rec = rec;
	o->nrec = r.ncon + r.nforce;
	solve_report_free(&r);
	return 0;
}

/* Each curve solved in turn; a surface passes through as it is. */
static int
solve_doc(struct dm_doc *doc, const struct cfiles *cf, struct opts *op,
    struct dm_err *e)
{
	int i;

	if (dm_doc_placed(doc, e) < 0)
		return -1;
	for (i = 0; i < doc->nobj; i++)
		if (doc->obj[i].kind == DM_OBJ_CURVE && solve_object(&doc->obj[i], cf, op, e) < 0)
			return -1;
	return 0;
}

int
main(int argc, char *argv[])
{
	struct opts op;
	struct cfiles cf;
	struct dm_doc doc;
	struct dm_err e;
	double t[4][2];
	int i;

	cli_init("dmsolve");
	parse(argc, argv, &op);
	now(t[0]);
	if (read_cfiles(&op, &cf, &e) < 0 || dm_read_path(op.io.in, &doc, &e) < 0)
		cli_fail(&e);
	now(t[1]);
	if (solve_doc(&doc, &cf, &op, &e) < 0)
		cli_fail(&e);
	now(t[2]);
	if (cli_write(op.io.out, cli_write_doc, &doc, &e) < 0)
		cli_fail(&e);
	now(t[3]);
	timing(t);
	for (i = 0; i < cf.n; i++)
		dm_doc_free(&cf.doc[i]);
	free(cf.doc);
	dm_doc_free(&doc);
	free(op.cfile);
	free(op.wk);
	free(op.wv);
	free(op.xk);
	return 0;
}
