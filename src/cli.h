/*
 * cli.h - what the tools' main()s share: diagnostics in the form dm(5)
 * prescribes ("PROG: FILE:LINE: message"), exit statuses, and the parsing
 * of option arguments.  Only tool code calls these; the library proper
 * never prints or exits.
 */
#ifndef DM_CLI_H
#define DM_CLI_H

#include "doc.h"
#include "err.h"

enum { EXIT_BADINPUT = 1, EXIT_USAGE = 2 };

/* Set the program name used in diagnostics (basename of argv[0] or fixed). */
void cli_init(const char *progname);
const char *cli_progname(void);

/* "PROG: FILE:LINE: msg" (or "PROG: FILE: msg" when line is 0) on stderr. */
void cli_report(const struct dm_err *e);
/* Report e and exit 1. */
void cli_fail(const struct dm_err *e);
/* "PROG: msg" on stderr, then "usage: ..." and exit 2. */
void cli_usage(const char *usage, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 2, 3)))
#endif
	;

/* -h: "usage: ..." on standard output, exit 0. */
void cli_help(const char *usage);

/*
 * Option arguments, read with the format's number syntax.  Each returns 0,
 * or -1 when s is not of the form (the caller calls cli_usage).
 */
int cli_double(const char *s, double *x);
int cli_int(const char *s, long min, long max, long *v);
/* Exactly n numbers separated by commas: "1,2,3". */
int cli_doubles(const char *s, int n, double *x);

/*
 * What a filter tool does: read the dm(5) stream in (NULL or "-": standard
 * input), transform it with fn and its options, write the result to out
 * (NULL or "-": standard output, else replaced atomically), or nothing on
 * an error.  0, or -1 with e filled.
 */
int cli_run(const char *in, const char *out, dm_transform *fn, const void *opts,
    struct dm_err *e);

/*
 * What a filter tool does: read the dm(5) stream in (NULL or "-": standard
 * input), transform it with fn and its options, write the result to out
 * (NULL or "-": standard output, else replaced atomically), or nothing on
 * an error.  0, or -1 with e filled.
 */
int cli_run(const char *in, const char *out, dm_transform *fn, const void *opts,
    struct dm_err *e);

#endif
