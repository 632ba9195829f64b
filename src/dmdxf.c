/*
 * dmdxf - write curves and surfaces as one DXF drawing: R12 with sampled
 * polylines and polyface meshes, or R2000 with exact SPLINEs (-s).
 */
#include <unistd.h>

#include "cli.h"
#include "dxf.h"
#include "format.h"

static const char usage[] =
    "dmdxf [-fs] [-n N | -n NU,NV] [-e TOL] [-o OUT] [FILE]";

#define MAXPER 1000000L		/* most points per knot span of -n */

struct opts {
	struct dxf_opts dxf;
	struct cli_io io;
};

static void
parse(int argc, char *argv[], struct opts *op)
{
	long n[2];
	int ch;

	while ((ch = cli_getopt(argc, argv, "sfn:e:ho:", usage, &op->io)) != -1) {
		switch (ch) {
		case 's':
			op->dxf.spline = 1;
			break;
		case 'f':
			op->dxf.faces = 1;
			break;
		case 'n':
			/* points per knot span; N alone is N,N */
			if (cli_ints(optarg, ',', 1, 1, MAXPER, n) == 0)
				n[1] = n[0];
			else if (cli_ints(optarg, ',', 2, 1, MAXPER, n) < 0)
				cli_badarg(usage, ch, optarg,
				    "N or NU,NV, whole numbers from 1 to %ld", MAXPER);
			op->dxf.ncurve = op->dxf.nu = (int)n[0];
			op->dxf.nv = (int)n[1];
			break;
		case 'e':
			if (cli_double(optarg, &op->dxf.tol) < 0 || !(op->dxf.tol > 0))
				cli_badarg(usage, ch, optarg, "a chord height above 0");
			break;
		}
	}
}

static int
write_dxf(struct dm_out *o, const void *d, struct dm_err *e)
{
	(void)e;
	dxf_write(o, d);
	return 0;
}

int
main(int argc, char *argv[])
{
	struct opts op = {{0, 0, 8, 8, 8, 0}, {NULL, NULL}};
	struct dxf_drawing d;
	struct dm_doc doc;
	struct dm_err e;

	cli_init("dmdxf");
	parse(argc, argv, &op);
	if (dm_read_path(op.io.in, &doc, &e) < 0 ||
	    dxf_prepare(&doc, &op.dxf, &d, &e) < 0 ||
	    cli_write(op.io.out, write_dxf, &d, &e) < 0)
		cli_fail(&e);
	dxf_free(&d);
	dm_doc_free(&doc);
	return 0;
}
