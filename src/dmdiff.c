/*
 * dmdiff - two dm streams compared object by object, like cmp(1) for
 * geometry: their structure, the distance between their curves and
 * surfaces, and the numbers of their records, within a tolerance.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "diff.h"
#include "format.h"

static const char usage[] = "dmdiff [-e TOL] [-g] [-r] [-v] A B";

/* Without -e: 1e-9 of B's size, as -r -e 1e-9. */
#define DEFTOL	1e-9

/* cmp(1)'s statuses: the same, different, trouble. */
enum { SAME = 0, DIFFERENT = 1, TROUBLE = 2 };

struct opts {
	struct diff_opts diff;
	const char *a, *b;
};

static void
parse(int argc, char *argv[], struct opts *op)
{
	int ch, eflag = 0, rflag = 0;

	while ((ch = cli_getopt(argc, argv, "e:ghrv", usage, NULL)) != -1) {
		switch (ch) {
		case 'e':
			if (cli_double(optarg, &op->diff.tol) < 0 || op->diff.tol < 0)
				cli_badarg(usage, ch, optarg, "a tolerance >= 0");
			eflag = 1;
			break;
		case 'g':
			op->diff.geometry = 1;
			break;
		case 'r':
			rflag = 1;
			break;
		case 'v':
			op->diff.verbose = 1;
			break;
		}
	}
	op->diff.rel = rflag || !eflag;
	if (argc - optind != 2)
		cli_usage(usage, "two files to compare");
	op->a = argv[optind];
	op->b = argv[optind + 1];
	if (strcmp(op->a, "-") == 0 && strcmp(op->b, "-") == 0)
		cli_usage(usage, "A and B are both -: standard input can be read once");
}

/* Trouble: the input's problem, said as every tool says it, and status 2. */
static void
trouble(const struct dm_err *e)
{
	cli_report(e);
	exit(TROUBLE);
}

static void
print(void *ctx, const struct diff_note *n)
{
	(void)ctx;
	puts(n->text);
}

int
main(int argc, char *argv[])
{
	struct opts op = { { DEFTOL, 1, 0, 0, DIFF_PER }, NULL, NULL };
	struct dm_doc a, b;
	struct dm_err e;
	long nd;

	cli_init("dmdiff");
	parse(argc, argv, &op);
	if (dm_read_path(op.a, &a, &e) < 0)
		trouble(&e);
	if (dm_read_path(op.b, &b, &e) < 0)
		trouble(&e);
	if ((nd = diff_docs(&a, &b, &op.diff, print, NULL, &e)) < 0)
		trouble(&e);
	if (fflush(stdout) != 0 || ferror(stdout)) {
		dm_errc(&e, DM_ESYSTEM, "<stdout>", 0, "write error");
		trouble(&e);
	}
	dm_doc_free(&a);
	dm_doc_free(&b);
	return nd > 0 ? DIFFERENT : SAME;
}
