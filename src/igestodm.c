/*
 * igestodm - the curves and surfaces of an IGES file as dm(5) curves and
 * surfaces: rational B-splines (126, 128) exactly, lines (110) and
 * circular arcs (100) as the NURBS that are they, composite curves (102)
 * as their curves joined into one.
 */
#include "cli.h"
#include "iges.h"

static const char usage[] = "igestodm [-o OUT] [FILE]";

int
main(int argc, char *argv[])
{
	cli_init("igestodm");
	return cli_cad_read(argc, argv, usage, iges_read);
}
