/*
 * dmsvg - draw curves, surfaces and constraints as an SVG picture.
 */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "format.h"
#include "svg.h"

static const char usage_text[] =
    "dmsvg [-v AZ,EL] [-s WIDTHxHEIGHT] [-b XMIN,YMIN,XMAX,YMAX] [-l LAYERS]\n"
    "             [-o FILE] [FILE]";

/* "WIDTHxHEIGHT", each from 1 to SVG_MAXSIZE. */
static int
parse_size(const char *s, int *w, int *h)
{
	char buf[64];
	char *x;
	long a, b;

	if (strlen(s) >= sizeof buf)
		return -1;
	strcpy(buf, s);
	if ((x = strchr(buf, 'x')) == NULL)
		return -1;
	*x = '\0';
	if (cli_int(buf, 1, SVG_MAXSIZE, &a) < 0 ||
	    cli_int(x + 1, 1, SVG_MAXSIZE, &b) < 0)
		return -1;
	*w = (int)a;
	*h = (int)b;
	return 0;
}

int
main(int argc, char **argv)
{
	struct dm_doc doc;
	struct dm_err e;
	struct dm_out o;
	struct svg_view v;
	double view[2] = { 0, 90 }, box[4];
	const char *outpath = NULL;
	int ch, width = 640, height = 480, layers = SVG_DEFAULT_LAYERS, boxed = 0;

	cli_init("dmsvg");
	while ((ch = getopt(argc, argv, "b:hl:o:s:v:")) != -1) {
		switch (ch) {
		case 'b':
			if (cli_doubles(optarg, 4, box) < 0 ||
			    !(box[0] < box[2] && box[1] < box[3]))
				cli_usage(usage_text, "-b %s: not XMIN,YMIN,XMAX,YMAX "
				    "with XMIN < XMAX and YMIN < YMAX", optarg);
			boxed = 1;
			break;
		case 'h':
			cli_help(usage_text);
			break;
		case 'l':
			if (svg_layers(optarg, &layers) < 0)
				cli_usage(usage_text, "-l %s: not a list of surface, "
				    "polygon, curve, knots, points, constraints, "
				    "legend, all", optarg);
			break;
		case 'o':
			outpath = optarg;
			break;
		case 's':
			if (parse_size(optarg, &width, &height) < 0)
				cli_usage(usage_text, "-s %s: not WIDTHxHEIGHT, "
				    "each from 1 to %d", optarg, SVG_MAXSIZE);
			break;
		case 'v':
			if (cli_doubles(optarg, 2, view) < 0)
				cli_usage(usage_text, "-v %s: not AZ,EL in degrees",
				    optarg);
			break;
		default:
			cli_usage(usage_text, NULL);
		}
	}
	argc -= optind;
	argv += optind;
	if (argc > 1)
		cli_usage(usage_text, "more than one input file");

	if (dm_read_path(argc ? argv[0] : "-", &doc, &e) < 0)
		cli_fail(&e);
	svg_view_init(&v, view[0], view[1], width, height);
	if (boxed)
		svg_view_window(&v, box[0], box[1], box[2], box[3]);
	else
		svg_fit(&v, &doc, layers);
	if (out_open(&o, outpath, &e) < 0)
		cli_fail(&e);
	svg_write(&o, &doc, &v, layers);
	if (out_close(&o, 1, &e) < 0)
		cli_fail(&e);
	dm_doc_free(&doc);
	return 0;
}
