/*
 * dmstep - write curves and surfaces as a STEP file (ISO 10303-21,
 * AP214): B-spline curves and surfaces, rational or not, exactly.
 */
#include "cli.h"
#include "step.h"

static const char usage[] = "dmstep [-U mm|cm|m|in] [-o OUT] [FILE]";

int
main(int argc, char *argv[])
{
	cli_init("dmstep");
	return cli_cad_write(argc, argv, usage, step_write);
}
