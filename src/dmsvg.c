/*
 * dmsvg - draw curves, surfaces and constraints as an SVG picture, or an
 * OBJ mesh, its faces shaded or its edges, hidden faces removed.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "format.h"
#include "lines.h"
#include "obj.h"
#include "svg.h"

static const char usage[] =
    "dmsvg [-w] [-v AZ,EL] [-s WIDTHxHEIGHT] [-b XMIN,YMIN,XMAX,YMAX]\n"
    "             [-l LAYERS] [-T TITLE] [-o OUT] [FILE]";

struct opts {
	double view[2];		/* -v AZ,EL */
	long size[2];		/* -s WIDTHxHEIGHT */
	double box[4];		/* -b, when boxed */
	int boxed;
	int layers;		/* -l */
	int layers_given;
	const char *title;	/* -T */
	int window;		/* -w: print the window instead */
	struct cli_io io;
};

/* What is drawn: the document or the mesh, seen through the view. */
struct picture {
	struct dm_doc doc;
	int is_mesh;
	struct obj_mesh mesh;
	struct svg_mesh faces;
	struct svg_view view;
	int layers;
	const char *title;
	int window;
};

static void
parse(int argc, char *argv[], struct opts *op)
{
	double *b = op->box;
	int ch;

	while ((ch = cli_getopt(argc, argv, "b:hl:o:s:T:v:w", usage, &op->io)) != -1) {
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
				    "legend, faces, edges, axes, grid, scale, all");
			op->layers_given = 1;
			break;
		case 's':
			if (cli_ints(optarg, 'x', 2, 1, SVG_MAXSIZE, op->size) < 0)
				cli_badarg(usage, ch, optarg, "WIDTHxHEIGHT, "
				    "each from 1 to %d", SVG_MAXSIZE);
			break;
		case 'T':
			op->title = optarg;
			break;
		case 'v':
			if (cli_doubles(optarg, 2, op->view) < 0)
				cli_badarg(usage, ch, optarg, "AZ,EL in degrees");
			break;
		case 'w':
			op->window = 1;
			break;
		}
	}
}

/*
 * The input, a dm(5) stream or an OBJ mesh, told apart by its first
 * keyword (obj_sniff), the bytes read to see it handed to the reader.
 */
static int
load(const char *path, struct picture *pic, struct dm_err *e)
{
	static char head[LINES_MAXHEAD];
	const char *name = "<stdin>";
	FILE *f = stdin;
	size_t len;
	int r;

	if (path != NULL && strcmp(path, "-") != 0) {
		name = path;
		if ((f = fopen(path, "r")) == NULL)
			return dm_errc(e, DM_ESYSTEM, path, 0, "cannot open: %s",
			    strerror(errno));
	}
	pic->is_mesh = obj_sniff(f, head, sizeof head, &len);
	if (pic->is_mesh)
		r = obj_read_head(f, name, head, len, &pic->mesh, e);
	else
		r = dm_read_head(f, name, head, len, &pic->doc, e);
	if (f != stdin)
		fclose(f);
	return r;
}

/* The view of -v and -s, windowed by -b or fitted to what is drawn. */
static int
frame(struct picture *pic, const struct opts *op, struct dm_err *e)
{
	const double *b = op->box;

	svg_view_init(&pic->view, op->view[0], op->view[1], (int)op->size[0],
	    (int)op->size[1]);
	if (op->boxed)
		svg_view_window(&pic->view, b[0], b[1], b[2], b[3]);
	pic->layers = op->layers;
	pic->title = op->title;
	pic->window = op->window;
	if (pic->is_mesh) {
		/* a mesh has only its faces and edges to draw */
		if (!op->layers_given)
			pic->layers = SVG_FACES;
		if (svg_mesh_init(&pic->faces, &pic->mesh, &pic->view, e) < 0)
			return -1;
		svg_mesh_fit(&pic->view, &pic->faces);
	} else
		svg_fit(&pic->view, &pic->doc, op->layers);
	return 0;
}

/*
 * The picture, or with -w the window that -b takes to draw it as it is:
 * "XMIN,YMIN,XMAX,YMAX", each number its shortest round trip.
 */
static int
draw(struct dm_out *o, const void *what, struct dm_err *e)
{
	const struct picture *pic = what;
	double box[4];
	int i;

	if (pic->window) {
		svg_shown(&pic->view, box);
		for (i = 0; i < 4; i++) {
			if (i > 0)
				out_char(o, ',');
			out_num(o, box[i] + 0.0);
		}
		out_char(o, '\n');
		return 0;
	}
	if (pic->is_mesh) {
		svg_mesh_write(o, &pic->faces, &pic->view, pic->layers);
		return 0;
	}
	return svg_write(o, &pic->doc, &pic->view, pic->layers, pic->title, e);
}

int
main(int argc, char *argv[])
{
	struct opts op = {{0, 90}, {640, 480}, {0, 0, 0, 0}, 0, SVG_DEFAULT_LAYERS, 0,
	    NULL, 0, {NULL, NULL}};
	struct picture pic;
	struct dm_err e;

	cli_init("dmsvg");
	memset(&pic, 0, sizeof pic);
	parse(argc, argv, &op);
	if (load(op.io.in, &pic, &e) < 0 || frame(&pic, &op, &e) < 0 ||
	    cli_write(op.io.out, draw, &pic, &e) < 0)
		cli_fail(&e);
	svg_mesh_free(&pic.faces);
	obj_free(&pic.mesh);
	dm_doc_free(&pic.doc);
	return 0;
}
