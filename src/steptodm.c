/*
 * steptodm - the B-spline curves and surfaces of a STEP file (ISO
 * 10303-21) as dm(5) curves and surfaces, exactly.
 */
#include "cli.h"
#include "step.h"

static const char usage[] = "steptodm [-o OUT] [FILE]";

int
main(int argc, char *argv[])
{
	cli_init("steptodm");
	return cli_cad_read(argc, argv, usage, step_read);
}
