/*
 * dmextrude - sweep curves along a vector into surfaces of extrusion,
 * degree 1 in v (The NURBS Book sec. 8.3).
 */
#include <unistd.h>

#include "cli.h"
#include "extrude.h"

static const char usage_text[] = "dmextrude -d DX,DY,DZ [-o FILE] [FILE]";

int
main(int argc, char *argv[])
{
	struct dm_err e;
	const char *outpath = NULL;
	struct extrude_opts x;
	int ch, have_d = 0;

	cli_init("dmextrude");
	while ((ch = getopt(argc, argv, "d:o:h")) != -1) {
		switch (ch) {
		case 'd':
			if (cli_doubles(optarg, 3, x.d) < 0)
				cli_usage(usage_text, "-d %s: not DX,DY,DZ", optarg);
			have_d = 1;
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
	if (!have_d)
		cli_usage(usage_text, "-d DX,DY,DZ is required");
	if (argc > 1)
		cli_usage(usage_text, "one input file at most");
	if (extrude_check(x.d, &e) < 0)
		cli_fail(&e);

	if (cli_run(argc ? argv[0] : NULL, outpath, extrude_doc, &x, &e) < 0)
		cli_fail(&e);
	return 0;
}
