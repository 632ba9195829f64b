/*
 * dmmesh - write surfaces as triangle meshes: Wavefront OBJ, ASCII or
 * binary STL, ASCII PLY.
 */
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "format.h"
#include "mesh.h"
#include "meshfile.h"

static const char usage[] =
    "dmmesh [-F obj|stl|stlb|ply] [-e TOL | -n NU,NV] [-o OUT] [FILE]";

struct opts {
	struct meshfile_opts mesh;
	struct cli_io io;
	int n, e;		/* -n and -e were given */
};

static void
parse(int argc, char *argv[], struct opts *op)
{
	static const char *const fmt[] = { "obj", "stl", "stlb", "ply" };
	long n[2];
	int ch, k;

	while ((ch = cli_getopt(argc, argv, "F:e:hn:o:", usage, &op->io)) != -1) {
		switch (ch) {
		case 'F':
			for (k = 0; k < 4 && strcmp(optarg, fmt[k]) != 0; k++)
				;
			if (k == 4)
				cli_badarg(usage, ch, optarg, "obj, stl, stlb or ply");
			op->mesh.format = (enum meshfile_format)k;
			break;
		case 'e':
			if (cli_double(optarg, &op->mesh.tol) < 0 || !(op->mesh.tol > 0))
				cli_badarg(usage, ch, optarg, "a chord height above 0");
			op->e = 1;
			break;
		case 'n':
			if (cli_ints(optarg, ',', 1, 2, MESH_MAXGRID, n) == 0)
				n[1] = n[0];
			else if (cli_ints(optarg, ',', 2, 2, MESH_MAXGRID, n) < 0)
				cli_badarg(usage, ch, optarg,
				    "N or NU,NV, whole numbers from 2 to %ld", MESH_MAXGRID);
			if (n[0] > MESH_MAXGRID / n[1])
				cli_badarg(usage, ch, optarg, "a grid of at most %ld points",
				    MESH_MAXGRID);
			op->mesh.nu = n[0];
			op->mesh.nv = n[1];
			op->n = 1;
			break;
		}
	}
	if (op->n && op->e)
		cli_usage(usage, "-e and -n do not combine");
}

static int
write_mesh(struct dm_out *o, const void *m, struct dm_err *e)
{
	return meshfile_write(o, m, e);
}

int
main(int argc, char *argv[])
{
	struct opts op;
	struct meshfile m;
	struct dm_doc doc;
	struct dm_err e;

	cli_init("dmmesh");
	memset(&op, 0, sizeof op);
	op.mesh.format = MESHFILE_OBJ;
	op.mesh.nu = op.mesh.nv = 101;
	parse(argc, argv, &op);
	if (dm_read_path(op.io.in, &doc, &e) < 0 ||
	    meshfile_prepare(&doc, &op.mesh, &m, &e) < 0 ||
	    cli_write(op.io.out, write_mesh, &m, &e) < 0)
		cli_fail(&e);
	dm_doc_free(&doc);
	return 0;
}
