/*
 * dmreduce - fewer control points for curves and surfaces, and how much
 * shape that costs.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "dmlimits.h"
#include "num.h"
#include "reduce.h"

static const char usage[] =
    "dmreduce [-n N | P% | -e TOL] [-D u | v] [-s] [-v] [-o OUT] [FILE]";

/* -n N or -n P%. */
static void
count_arg(const char *arg, struct reduce_opts *o)
{
	size_t len = strlen(arg);
	char buf[64];
	long n;

	if (len > 1 && len < sizeof buf && arg[len - 1] == '%') {
		memcpy(buf, arg, len - 1);
		buf[len - 1] = '\0';
		if (cli_double(buf, &o->share) == 0 && o->share > 0 && o->share <= 100) {
			o->n = 0;
			return;
		}
	} else if (cli_int(arg, 1, DM_MAXCP, &n) == 0) {
		o->n = n;
		o->share = 0;
		return;
	}
	cli_badarg(usage, 'n', arg, "a count of control points from 1 to %ld, or a share above 0%% and up to 100%%",
	    (long)DM_MAXCP);
}

/* -v: the net before and after, the bound, the measured deviation. */
static void
report(void *arg, const struct reduce_report *r)
{
	const struct dm_head *h = &r->in->head;
	struct reduce_dev d;

	(void)arg;
	reduce_measure(r->in, r->out, &d);
	fprintf(stderr, "%s: %s:%ld: %s%s%s: ", cli_progname(), h->file, h->line,
	    dm_obj_kind_name(r->in->kind), h->name ? " " : "", h->name ? h->name : "");
	if (r->in->kind == DM_OBJ_CURVE)
		fprintf(stderr, "%d control points, now %d", r->nu, r->ru);
	else
		fprintf(stderr, "%d x %d control points, now %d x %d", r->nu, r->nv, r->ru, r->rv);
	fprintf(stderr, "; deviation at most %s; at %ld points: max %s, rms %s",
	    num_text(r->bound).s, d.m, num_text(d.max).s, num_text(d.rms).s);
	if (d.mrec > 0)
		fprintf(stderr, "; at %ld records: max %s, rms %s", d.mrec, num_text(d.rmax).s,
		    num_text(d.rrms).s);
	fputc('\n', stderr);
}

int
main(int argc, char *argv[])
{
	struct reduce_opts op = { 0, 0, 0, 3, 0, NULL, NULL };
	struct cli_io io = { NULL, NULL };
	int ch, count = 0;
	struct dm_err e;

	cli_init("dmreduce");
	while ((ch = cli_getopt(argc, argv, "n:e:D:svho:", usage, &io)) != -1) {
		switch (ch) {
		case 'n':
			count_arg(optarg, &op);
			count |= 1;
			break;
		case 'e':
			if (cli_double(optarg, &op.tol) < 0 || !(op.tol > 0))
				cli_badarg(usage, ch, optarg, "a tolerance above 0");
			count |= 2;
			break;
		case 'D':
			if (strcmp(optarg, "u") != 0 && strcmp(optarg, "v") != 0)
				cli_badarg(usage, ch, optarg, "u or v");
			op.dirs = optarg[0] == 'u' ? 1 : 2;
			break;
		case 's':
			op.naive = 1;
			break;
		case 'v':
			op.report = report;
			break;
		}
	}
	if (count == 0)
		cli_usage(usage, "-n or -e is needed: the count to reduce to, or the tolerance");
	if (count == 3)
		cli_usage(usage, "-n and -e cannot be used together");
	if (cli_run(io.in, io.out, reduce_doc, &op, &e) < 0)
		cli_fail(&e);
	return 0;
}
