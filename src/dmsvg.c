/*
 * dmsvg - draw curves, surfaces and constraints as an SVG picture.
 */
#include <unistd.h>

#include "cli.h"
#include "format.h"
#include "svg.h"

static const char usage[] =
    "dmsvg [-v AZ,EL] [-s WIDTHxHEIGHT] [-b XMIN,YMIN,XMAX,YMAX] [-l LAYERS]\n"
    "             [-o OUT] [FILE]";

struct opts {
	double view[2];		/* -v AZ,EL */
	long size[2];		/* -s WIDTHxHEIGHT */
	double box[4];		/* -b, when boxed */
	int boxed;
	int layers;		/* -l */
	struct cli_io io;
};

/* What is drawn: the document, seen through the view. */
struct picture {
	struct dm_doc doc;
	struct svg_view view;
	int layers;
};

static void
parse(int argc, char *argv[], struct opts *op)
{
	double *b = op->box;
	int ch;

	while ((ch = cli_getopt(argc, argv, "b:hl:o:s:v:", usage, &op->io)) != -1) {
		switch (ch) {
		case 'b':
			if (cli_doubles(optarg, 4, b) < 0 || !(b[0] < b[2] && b[1] < b[3]))
				cli_badarg(usage, ch, optarg, "XMIN,YMIN,XMAX,YMAX "
				    "with XMIN < XMAX and YMIN < YMAX");
			op->boxed = 1;
			break;
		case 'l':
			if (svg_layers(optarg, &op->layers) < 0)
				cli_badarg(usage, ch, optarg, "a list of surface, "
				    "polygon, curve, knots, points, constraints, "
				    "legend, all");
			break;
		case 's':
			if (cli_ints(optarg, 'x', 2, 1, SVG_MAXSIZE, op->size) < 0)
				cli_badarg(usage, ch, optarg, "WIDTHxHEIGHT, "
				    "each from 1 to %d", SVG_MAXSIZE);
			break;
		case 'v':
			if (cli_doubles(optarg, 2, op->view) < 0)
				cli_badarg(usage, ch, optarg, "AZ,EL in degrees");
			break;
		}
	}
}

/* The view of -v and -s, windowed by -b or fitted to what is drawn. */
static void
frame(struct picture *pic, const struct opts *op)
{
	const double *b = op->box;

	svg_view_init(&pic->view, op->view[0], op->view[1], (int)op->size[0],
	    (int)op->size[1]);
	if (op->boxed)
		svg_view_window(&pic->view, b[0], b[1], b[2], b[3]);
	else
		svg_fit(&pic->view, &pic->doc, op->layers);
	pic->layers = op->layers;
}

static int
draw(struct dm_out *o, const void *what, struct dm_err *e)
{
	const struct picture *pic = what;

	(void)e;
	svg_write(o, &pic->doc, &pic->view, pic->layers);
	return 0;
}

int
main(int argc, char *argv[])
{
	struct opts op = {{0, 90}, {640, 480}, {0, 0, 0, 0}, 0, SVG_DEFAULT_LAYERS,
	    {NULL, NULL}};
	struct picture pic;
	struct dm_err e;

	cli_init("dmsvg");
	parse(argc, argv, &op);
	if (dm_read_path(op.io.in, &pic.doc, &e) < 0)
		cli_fail(&e);
	frame(&pic, &op);
	if (cli_write(op.io.out, draw, &pic, &e) < 0)
		cli_fail(&e);
	dm_doc_free(&pic.doc);
	return 0;
}
