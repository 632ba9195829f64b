/*
 * dmrevolve - sweep curves about an axis into exact NURBS surfaces of
 * revolution (The NURBS Book A8.1).
 */
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "revolve.h"

static const char usage[] =
    "dmrevolve [-a x | y | z | -A X,Y,Z,DX,DY,DZ] [-t DEGREES] [-o OUT] [FILE]";

struct opts {
	struct revolve_opts ax;	/* -a or -A, -t */
	struct cli_io io;
};

static void
parse(int argc, char *argv[], struct opts *op)
{
	double v[6];
	int ch, axes = 0;

	while ((ch = cli_getopt(argc, argv, "a:A:t:ho:", usage, &op->io)) != -1) {
		switch (ch) {
		case 'a':
			if (strlen(optarg) != 1 || strchr("xyz", optarg[0]) == NULL)
				cli_badarg(usage, ch, optarg, "x, y or z");
			memset(op->ax.o, 0, sizeof op->ax.o);
			memset(op->ax.d, 0, sizeof op->ax.d);
			op->ax.d[optarg[0] - 'x'] = 1;
			axes++;
			break;
		case 'A':
			if (cli_doubles(optarg, 6, v) < 0)
				cli_badarg(usage, ch, optarg, "X,Y,Z,DX,DY,DZ");
			memcpy(op->ax.o, v, sizeof op->ax.o);
			memcpy(op->ax.d, v + 3, sizeof op->ax.d);
			axes++;
			break;
		case 't':
			if (cli_double(optarg, &op->ax.degrees) < 0)
				cli_badarg(usage, ch, optarg, "an angle in degrees");
			break;
		}
	}
	if (axes > 1)
		cli_usage(usage, "one axis only: -a or -A, once");
}

int
main(int argc, char *argv[])
{
	struct opts op = {{{0, 0, 0}, {0, 1, 0}, 360}, {NULL, NULL}};
	struct dm_err e;

	cli_init("dmrevolve");
	parse(argc, argv, &op);
	if (revolve_check(op.ax.o, op.ax.d, op.ax.degrees, &e) < 0 ||
	    cli_run(op.io.in, op.io.out, revolve_doc, &op.ax, &e) < 0)
		cli_fail(&e);
	return 0;
}
