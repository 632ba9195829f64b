/*
 * cli.c - what the tools' main()s share: their diagnostics, their exits,
 * the parsing of option arguments and the read-transform-write run.  The
 * tools' layer, above the library: only here and in the tools may a
 * function print or exit.
 */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "format.h"
#include "num.h"
#include "out.h"

static const char *prog = "dm";

void
cli_init(const char *progname)
{
	const char *slash = strrchr(progname, '/');

	prog = slash ? slash + 1 : progname;
}

const char *
cli_progname(void)
{
	return prog;
}

void
cli_report(const struct dm_err *e)
{
	if (e->file && e->line > 0)
		fprintf(stderr, "%s: %s:%ld: %s\n", prog, e->file, e->line, e->msg);
	else if (e->file)
		fprintf(stderr, "%s: %s: %s\n", prog, e->file, e->msg);
	else
		fprintf(stderr, "%s: %s\n", prog, e->msg);
}

void
cli_fail(const struct dm_err *e)
{
	cli_report(e);
	exit(EXIT_BADINPUT);
}

void
cli_usage(const char *usage, const char *fmt, ...)
{
	va_list ap;

	if (fmt != NULL) {
		fprintf(stderr, "%s: ", prog);
		va_start(ap, fmt);
		vfprintf(stderr, fmt, ap);
		va_end(ap);
		fputc('\n', stderr);
	}
	fprintf(stderr, "usage: %s\n", usage);
	exit(EXIT_USAGE);
}

void
cli_help(const char *usage)
{
	printf("usage: %s\n", usage);
	exit(fflush(stdout) == 0 ? 0 : EXIT_BADINPUT);
}

int
cli_double(const char *s, double *x)
{
	return num_parse(s, strlen(s), x) == NUM_OK ? 0 : -1;
}

int
cli_int(const char *s, long min, long max, long *v)
{
	char *end;

	errno = 0;
	*v = strtol(s, &end, 10);
	if (end == s || *end != '\0' || errno == ERANGE || *v < min || *v > max)
		return -1;
	return 0;
}

int
cli_doubles(const char *s, int n, double *x)
{
	int i;
	const char *comma;

	for (i = 0; i < n; i++) {
		comma = strchr(s, ',');
		if ((comma == NULL) != (i == n - 1))
			return -1;
		if (comma == NULL)
			comma = s + strlen(s);
		if (num_parse(s, (size_t)(comma - s), &x[i]) != NUM_OK)
			return -1;
		s = comma + 1;
	}
	return 0;
}

int
cli_run(const char *in, const char *out, dm_transform *fn, const void *opts,
    struct dm_err *e)
{
	struct dm_doc doc, res;
	struct dm_out o;
	int rc = -1;

	if (dm_read_path(in, &doc, e) < 0)
		return -1;
	if (fn(&doc, opts, &res, e) == 0) {
		if (out_open(&o, out, e) == 0) {
			dm_write_doc(&o, &res);
			rc = out_close(&o, 1, e);
		}
		dm_doc_free(&res);
	}
	dm_doc_free(&doc);
	return rc;
}
