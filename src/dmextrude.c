/*
 * dmextrude - sweep curves along a vector into surfaces of extrusion,
 * degree 1 in v (The NURBS Book sec. 8.3).
 */
#include <unistd.h>

#include "cli.h"
#include "extrude.h"

static const char usage[] = "dmextrude -d DX,DY,DZ [-o OUT] [FILE]";

struct opts {
	struct extrude_opts x;	/* -d */
	struct cli_io io;
};

static void
parse(int argc, char *argv[], struct opts *op)
{
	int ch, have_d = 0;

	while ((ch = cli_getopt(argc, argv, "d:ho:", usage, &op->io)) != -1) {
		switch (ch) {
		case 'd':
			if (cli_doubles(optarg, 3, op->x.d) < 0)
				cli_badarg(usage, ch, optarg, "DX,DY,DZ");
			have_d = 1;
			break;
		}
	}
	if (!have_d)
		cli_usage(usage, "-d DX,DY,DZ is required");
}

int
main(int argc, char *argv[])
{
	struct opts op = {{{0, 0, 0}}, {NULL, NULL}};
	struct dm_err e;

	cli_init("dmextrude");
	parse(argc, argv, &op);
	if (extrude_check(op.x.d, &e) < 0 ||
	    cli_run(op.io.in, op.io.out, extrude_doc, &op.x, &e) < 0)
		cli_fail(&e);
	return 0;
}
