/*
 * igestodm - the curves and surfaces of an IGES file as dm(5) curves and
 * surfaces: rational B-splines (126, 128) exactly, lines (110) and
 * circular arcs (100) as the NURBS that are they, composite curves (102)
 * as their curves joined into one.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "iges.h"

static const char usage[] = "igestodm [-o OUT] [FILE]";

/* A skipped entity: one line on standard error, as a diagnostic. */
static void
warn(void *ctx, const char *file, long line, const char *msg)
{
	struct dm_err e;

	(void)ctx;
	e.cls = DM_EINPUT;
	e.file = file;
	e.line = line;
	snprintf(e.msg, sizeof e.msg, "%s", msg);
	cli_report(&e);
}

static int
convert(const char *path, struct dm_doc *doc, struct dm_err *e)
{
	FILE *f = stdin;
	const char *name = "<stdin>";
	int rc;

	if (path != NULL && strcmp(path, "-") != 0) {
		if ((f = fopen(path, "r")) == NULL)
			return dm_errc(e, DM_ESYSTEM, path, 0, "cannot open: %s", strerror(errno));
		name = path;
	}
	rc = iges_read(f, name, doc, warn, NULL, e);
	if (f != stdin)
		fclose(f);
	return rc;
}

int
main(int argc, char *argv[])
{
	struct cli_io io = { NULL, NULL };
	struct dm_doc doc;
	struct dm_err e;

	cli_init("igestodm");
	while (cli_getopt(argc, argv, "ho:", usage, &io) != -1)
		;
	if (convert(io.in, &doc, &e) < 0 ||
	    cli_write(io.out, cli_write_doc, &doc, &e) < 0)
		cli_fail(&e);
	dm_doc_free(&doc);
	return 0;
}
