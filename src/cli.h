/*
 * cli.h - what the tools' main()s share: diagnostics in the form dm(5)
 * prescribes ("PROG: FILE:LINE: message"), exit statuses, the options
 * every tool has ([-o OUT] [FILE], -h), the parsing of option arguments,
 * and the read-transform-write run.  Only tool code calls these; the
 * library proper never prints or exits.
 */
#ifndef DM_CLI_H
#define DM_CLI_H

#include "cad.h"
#include "doc.h"
#include "err.h"
#include "out.h"

enum { EXIT_BADINPUT = 1, EXIT_USAGE = 2 };

/* Set the program name used in diagnostics (basename of argv[0] or fixed). */
void cli_init(const char *progname);
const char *cli_progname(void);

/* "PROG: FILE:LINE: msg" (or "PROG: FILE: msg" when line is 0) on stderr. */
void cli_report(const struct dm_err *e);
/* Report e and exit 1. */
void cli_fail(const struct dm_err *e);
/* "PROG: out of memory" and exit 1: cli_fail with a DM_ENOMEM error. */
void cli_nomem(void);

/*
 * A tool's usage text is its man page's SYNOPSIS as mandoc renders it,
 * without the section's indent: "dmx [-a A] ...", and any continuation
 * line indented to stand under the first option after "usage: "
 * (tests/usage.bats holds the two to each other).
 */

/* "PROG: msg" on stderr, then "usage: ..." and exit 2. */
void cli_usage(const char *usage, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 2, 3)))
#endif
	;

/*
 * The one form of a bad option argument: "PROG: -X ARG: not WHAT", WHAT
 * saying what the argument must be ("a number >= 0"), then the usage, and
 * exit 2.
 */
void cli_badarg(const char *usage, int opt, const char *arg, const char *what, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 4, 5)))
#endif
	;

/* -h: "usage: ..." on standard output, exit 0. */
void cli_help(const char *usage);

/* What every tool reads and writes besides its own options. */
struct cli_io {
	const char *in;		/* FILE; NULL for standard input */
	const char *out;	/* -o OUT; NULL for standard output */
};

/*
 * getopt(3) for a tool whose SYNOPSIS ends "[-o OUT] [FILE]" and which
 * has -h; optstring names every option, "ho:" too.  Returns the tool's
 * own next option, or -1 after the last, when at most one operand is
 * left (then in io->in).  -o OUT goes to io->out, -h and --help print
 * the usage and exit 0, --version prints "PROG VERSION (dm(5) format
 * 1)" and exits 0; an unknown option, a missing argument, a second FILE
 * and an option after FILE (unless after "--") are usage errors (exit
 * 2).  The caller zeroes io before the first call.  A tool with
 * operands of its own passes io NULL: then -o is returned as its own and
 * the operands are left in argv from optind, unchecked but for options
 * after them.
 */
int cli_getopt(int argc, char *argv[], const char *optstring, const char *usage,
    struct cli_io *io);

/*
 * Standard input can be read once.  args[0..n) are the file arguments of
 * the tool's option -opt, "-" naming standard input; io->in is FILE (NULL
 * or "-": standard input).  When two of them name standard input: a usage
 * error (exit 2) that says which.  O(n).
 */
void cli_stdin_once(const char *usage, const struct cli_io *io, int opt,
    const char *const *args, int n);

/*
 * Option arguments, read with the format's number syntax.  Each returns 0,
 * or -1 when s is not of the form (the caller calls cli_badarg); on -1 the
 * outputs may have been written.
 */
int cli_double(const char *s, double *x);
/* Exactly n numbers separated by commas: "1,2,3". */
int cli_doubles(const char *s, int n, double *x);
/*
 * A whole number from min to max in the syntax of dm(5)'s integers
 * (num_parse_uint: decimal digits, no sign, no space).
 */
int cli_int(const char *s, long min, long max, long *v);
/* Exactly n of them separated by sep: "3,4" (sep ','), "640x480" ('x'). */
int cli_ints(const char *s, int sep, int n, long min, long max, long *v);

/*
 * Write through fn what it is given to path (NULL or "-": standard output,
 * else as out_open says: a regular file replaced atomically, a FIFO or a
 * device written in place once fn is done): 0, or -1 with e filled when
 * fn fails (it returns -1 with e filled) or the output cannot be written;
 * then nothing reaches path.  SIGHUP, SIGINT or SIGTERM during the run
 * remove the temporary file before the signal ends the process.
 */
typedef int cli_writer(struct dm_out *o, const void *what, struct dm_err *e);
int cli_write(const char *path, cli_writer *fn, const void *what, struct dm_err *e);
/* A cli_writer: the struct dm_doc what as a dm(5) stream. */
cli_writer cli_write_doc;

/*
 * What a filter tool does: read the dm(5) stream in (NULL or "-": standard
 * input), transform it with fn and its options, write the result to out
 * (as cli_write), or nothing on an error.  0, or -1 with e filled.
 */
int cli_run(const char *in, const char *out, dm_transform *fn, const void *opts,
    struct dm_err *e);

/*
 * SOURCE_DATE_EPOCH (reproducible-builds.org), the date a tool writes
 * into a file: seconds since 1970 UTC into *t; without it 0, so that a
 * file is the same bytes on every run.  -1 with e filled when it is not
 * a whole number from 0 to CLI_MAXEPOCH.
 */
#define CLI_MAXEPOCH 253402300799LL	/* the last second of the year 9999 */
int cli_epoch(long long *t, struct dm_err *e);

/*
 * The whole main of a CAD exchange writer (dmiges, dmstep) after
 * cli_init: "PROG [-U mm|cm|m|in] [-o OUT] [FILE]", the dm(5) stream FILE
 * written by fn with the date of cli_epoch, the product named after the
 * input's last path part and the file after the output's ("-" for
 * standard output).  Returns 0; on any failure it exits as cli_fail or
 * cli_usage do.
 */
int cli_cad_write(int argc, char *argv[], const char *usage, cad_writer *fn);

/*
 * The whole main of a CAD exchange reader (igestodm, steptodm) after
 * cli_init: "PROG [-o OUT] [FILE]", FILE read by fn, each thing it skips
 * reported on standard error as a diagnostic (exit status unchanged), the
 * result written as a dm(5) stream.  Returns 0, or exits as cli_fail does.
 */
int cli_cad_read(int argc, char *argv[], const char *usage, cad_reader *fn);

#endif
