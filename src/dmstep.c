/*
 * dmstep - write curves and surfaces as a STEP file (ISO 10303-21,
 * AP214): B-spline curves and surfaces, rational or not, exactly.
 */
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "format.h"
#include "step.h"

static const char usage[] = "dmstep [-U mm|cm|m|in] [-o OUT] [FILE]";

struct opts {
	struct step_opts step;
	struct cli_io io;
};

static void
parse(int argc, char *argv[], struct opts *op)
{
	int ch, u;

	while ((ch = cli_getopt(argc, argv, "U:ho:", usage, &op->io)) != -1) {
		if (ch == 'U') {
			if ((u = step_unit_parse(optarg)) < 0)
				cli_badarg(usage, ch, optarg, "mm, cm, m or in");
			op->step.unit = (enum step_unit)u;
		}
	}
}

/* The last part of a path. */
static const char *
base(const char *path)
{
	const char *s = strrchr(path, '/');

	return s ? s + 1 : path;
}

/* What cli_write hands the writer. */
struct job {
	const struct dm_doc *doc;
	const struct step_opts *step;
};

static int
write_step(struct dm_out *o, const void *what, struct dm_err *e)
{
	const struct job *j = what;

	return step_write(o, j->doc, j->step, e);
}

int
main(int argc, char *argv[])
{
	struct opts op = { { STEP_MM, 0, NULL, NULL }, { NULL, NULL } };
	struct dm_doc doc;
	struct dm_err e;
	struct job j = { &doc, &op.step };

	cli_init("dmstep");
	parse(argc, argv, &op);
	if (cli_epoch(&op.step.date, &e) < 0 || dm_read_path(op.io.in, &doc, &e) < 0)
		cli_fail(&e);
	/* the product is named after the input, FILE_NAME after the output */
	op.step.product = base(doc.file);
	op.step.file = op.io.out && strcmp(op.io.out, "-") != 0 ? base(op.io.out) : "-";
	if (cli_write(op.io.out, write_step, &j, &e) < 0)
		cli_fail(&e);
	dm_doc_free(&doc);
	return 0;
}
