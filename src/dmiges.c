/*
 * dmiges - write curves and surfaces as an IGES 5.3 file: rational
 * B-spline curves (entity 126) and surfaces (128), exactly.
 */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "format.h"
#include "iges.h"

static const char usage[] = "dmiges [-U mm|cm|m|in] [-o OUT] [FILE]";

struct opts {
	struct iges_opts iges;
	struct cli_io io;
};

static void
parse(int argc, char *argv[], struct opts *op)
{
	int ch, u;

	while ((ch = cli_getopt(argc, argv, "U:ho:", usage, &op->io)) != -1) {
		if (ch == 'U') {
			if ((u = iges_unit_parse(optarg)) < 0)
				cli_badarg(usage, ch, optarg, "mm, cm, m or in");
			op->iges.unit = (enum iges_unit)u;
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
	const struct iges_opts *iges;
};

static int
write_iges(struct dm_out *o, const void *what, struct dm_err *e)
{
	const struct job *j = what;

	return iges_write(o, j->doc, j->iges, e);
}

int
main(int argc, char *argv[])
{
	struct opts op = { { IGES_MM, 0, NULL, NULL }, { NULL, NULL } };
	struct dm_doc doc;
	struct dm_err e;
	struct job j = { &doc, &op.iges };

	cli_init("dmiges");
	parse(argc, argv, &op);
	if (cli_epoch(&op.iges.date, &e) < 0 || dm_read_path(op.io.in, &doc, &e) < 0)
		cli_fail(&e);
	/* the Global section's names: the input's and the output's */
	op.iges.product = base(doc.file);
	op.iges.file = op.io.out && strcmp(op.io.out, "-") != 0 ? base(op.io.out) : "-";
	if (cli_write(op.io.out, write_iges, &j, &e) < 0)
		cli_fail(&e);
	dm_doc_free(&doc);
	return 0;
}
