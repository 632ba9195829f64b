/*
 * dmrevolve - sweep curves about an axis into exact NURBS surfaces of
 * revolution (The NURBS Book A8.1).
 */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "revolve.h"

static const char usage_text[] =
    "dmrevolve [-a x|y|z | -A X,Y,Z,DX,DY,DZ] [-t DEGREES] [-o FILE] [FILE]";

static void
usage(const char *fmt, const char *arg)
{
	cli_usage(usage_text, fmt, arg);
}

int
main(int argc, char *argv[])
{
	struct revolve_opts ax = {{0, 0, 0}, {0, 1, 0}, 360};
	struct dm_err e;
	const char *outpath = NULL;
	double v[6];
	int ch, axes = 0;

	cli_init("dmrevolve");
	while ((ch = getopt(argc, argv, "a:A:t:o:h")) != -1) {
		switch (ch) {
		case 'a':
			if (strlen(optarg) != 1 || strchr("xyz", optarg[0]) == NULL)
				usage("-a %s: not x, y or z", optarg);
			memset(ax.o, 0, sizeof ax.o);
			memset(ax.d, 0, sizeof ax.d);
			ax.d[optarg[0] - 'x'] = 1;
			axes++;
			break;
		case 'A':
			if (cli_doubles(optarg, 6, v) < 0)
				usage("-A %s: not X,Y,Z,DX,DY,DZ", optarg);
			memcpy(ax.o, v, sizeof ax.o);
			memcpy(ax.d, v + 3, sizeof ax.d);
			axes++;
			break;
		case 't':
			if (cli_double(optarg, &ax.degrees) < 0)
				usage("-t %s: not an angle in degrees", optarg);
			break;
		case 'o':
			outpath = optarg;
			break;
		case 'h':
			cli_help(usage_text);
			break;
		default:
			cli_usage(usage_text, NULL);
		}
	}
	argc -= optind;
	argv += optind;
	if (axes > 1)
		usage("%s", "one axis only: -a or -A, once");
	if (argc > 1)
		usage("%s", "one input file at most");
	if (revolve_check(ax.o, ax.d, ax.degrees, &e) < 0)
		cli_fail(&e);

	if (cli_run(argc ? argv[0] : NULL, outpath, revolve_doc, &ax, &e) < 0)
		cli_fail(&e);
	return 0;
}
