/*
 * dmdxf - write curves and surfaces as one DXF drawing: R12 with sampled
 * polylines and polyface meshes, or R2000 with exact SPLINEs (-s).
 */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "dxf.h"
#include "format.h"
#include "out.h"

static const char usage_text[] =
    "dmdxf [-sf] [-n N | -n NU,NV] [-e TOL] [-o FILE] [FILE]";

#define MAXPER 1000000L

/* -n N or -n NU,NV: points per knot span. */
static int
parse_n(const char *arg, struct dxf_opts *opt)
{
	char s[64], *comma;
	long a, b;

	if (strlen(arg) >= sizeof s)
		return -1;
	strcpy(s, arg);
	if ((comma = strchr(s, ',')) != NULL)
		*comma = '\0';
	if (cli_int(s, 1, MAXPER, &a) < 0)
		return -1;
	b = a;
	if (comma != NULL && cli_int(comma + 1, 1, MAXPER, &b) < 0)
		return -1;
	opt->ncurve = opt->nu = (int)a;
	opt->nv = (int)b;
	return 0;
}

int
main(int argc, char *argv[])
{
	struct dxf_opts opt = {0, 0, 8, 8, 8, 0};
	struct dxf_drawing d;
	struct dm_doc doc;
	struct dm_out o;
	struct dm_err e;
	const char *outpath = NULL;
	int ch;

	cli_init("dmdxf");
	while ((ch = getopt(argc, argv, "sfn:e:o:h")) != -1) {
		switch (ch) {
		case 's':
			opt.spline = 1;
			break;
		case 'f':
			opt.faces = 1;
			break;
		case 'n':
			if (parse_n(optarg, &opt) < 0)
				cli_usage(usage_text,
				    "-n %s: not N or NU,NV, whole numbers from 1 to 1000000", optarg);
			break;
		case 'e':
			if (cli_double(optarg, &opt.tol) < 0 || !(opt.tol > 0))
				cli_usage(usage_text,
				    "-e %s: not a chord height above 0", optarg);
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
	if (argc > 1)
		cli_usage(usage_text, "one input file at most");

	if (dm_read_path(argc ? argv[0] : NULL, &doc, &e) < 0)
		cli_fail(&e);
	if (dxf_prepare(&doc, &opt, &d, &e) < 0)
		cli_fail(&e);
	if (out_open(&o, outpath, &e) < 0)
		cli_fail(&e);
	dxf_write(&o, &d);
	if (out_close(&o, 1, &e) < 0)
		cli_fail(&e);
	dxf_free(&d);
	dm_doc_free(&doc);
	return 0;
}
