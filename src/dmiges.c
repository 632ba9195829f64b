/*
 * dmiges - write curves and surfaces as an IGES 5.3 file: rational
 * B-spline curves (entity 126) and surfaces (128), exactly.
 */
#include "cli.h"
#include "iges.h"

static const char usage[] = "dmiges [-U mm|cm|m|in] [-o OUT] [FILE]";

int
main(int argc, char *argv[])
{
	cli_init("dmiges");
	return cli_cad_write(argc, argv, usage, iges_write);
}
