/*
 * cli.c - what the tools' main()s share: their diagnostics, their exits,
 * the options they all have, the parsing of option arguments, and the
 * writing and read-transform-write runs.  The tools' layer, above the
 * library: only here and in the tools may a function print or exit.
 */
#include <errno.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "dmversion.h"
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
cli_nomem(void)
{
	struct dm_err e;

	dm_errc(&e, DM_ENOMEM, NULL, 0, "out of memory");
	cli_fail(&e);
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
cli_badarg(const char *usage, int opt, const char *arg, const char *what, ...)
{
	va_list ap;

	fprintf(stderr, "%s: -%c %s: not ", prog, opt, arg);
	va_start(ap, what);
	vfprintf(stderr, what, ap);
	va_end(ap);
	fprintf(stderr, "\nusage: %s\n", usage);
	exit(EXIT_USAGE);
}

/* Exit 0 once what was printed is out, or 1 with the write error. */
static void
done_printing(void)
{
	struct dm_err e;
	int saved;

	if (fflush(stdout) == 0 && !ferror(stdout))
		exit(0);
	/* said as out_close says every other write error */
	saved = errno;
	dm_errc(&e, DM_ESYSTEM, "<stdout>", 0, "write error: %s", strerror(saved));
	cli_fail(&e);
}

void
cli_help(const char *usage)
{
	printf("usage: %s\n", usage);
	done_printing();
}

/* --version: the tool's and the format's, on standard output; exit 0. */
static void
version(void)
{
	printf("%s %s (dm(5) format %d)\n", prog, DM_VERSION, DM_FORMAT);
	done_printing();
}

/*
 * --help and --version where an option may stand: the words before the
 * first operand or "--", each option's argument passed over as optstring
 * says (getopt(3) itself would take "--help" for the option '-').
 */
static void
long_options(int argc, char *argv[], const char *optstring, const char *usage)
{
	const char *a, *o;
	int i;

	for (i = 1; i < argc && argv[i][0] == '-' && argv[i][1] != '\0'; i++) {
		a = argv[i];
		if (strcmp(a, "--help") == 0)
			cli_help(usage);
		if (strcmp(a, "--version") == 0)
			version();
		if (strcmp(a, "--") == 0)
			return;
		for (a++; *a != '\0'; a++) {
			if ((o = strchr(optstring, *a)) == NULL || o[1] != ':')
				continue;
			if (a[1] == '\0')
				i++;	/* the argument is the next word */
			break;
		}
	}
}

int
cli_getopt(int argc, char *argv[], const char *optstring, const char *usage,
    struct cli_io *io)
{
	int ch, i;

	if (optind == 1)
		long_options(argc, argv, optstring, usage);
	opterr = 0;	/* said here as PROG: ..., not as getopt says it */
	while ((ch = getopt(argc, argv, optstring)) != -1) {
		switch (ch) {
		case 'o':
			if (io == NULL)
				return ch;
			io->out = optarg;
			break;
		case 'h':
			cli_help(usage);
			break;
		case '?':
			if (optopt != 0 && strchr(optstring, optopt) != NULL)
				cli_usage(usage, "-%c needs an argument", optopt);
			cli_usage(usage, "unknown option -%c", optopt);
			break;
		default:
			return ch;
		}
	}
	if (optind > 1 && strcmp(argv[optind - 1], "--") == 0)
		i = argc;
	else
		for (i = optind + 1; i < argc; i++)
			if (argv[i][0] == '-' && argv[i][1] != '\0')
				break;
	if (i < argc)
		cli_usage(usage, "%s after %s: options come before FILE", argv[i], argv[optind]);
	if (io == NULL)
		return -1;
	if (argc - optind > 1)
		cli_usage(usage, "one input file at most");
	if (argc - optind == 1)
		io->in = argv[optind];
	return -1;
}

void
cli_stdin_once(const char *usage, const struct cli_io *io, int opt,
    const char *const *args, int n)
{
	int i, seen = 0;

	for (i = 0; i < n; i++) {
		if (strcmp(args[i], "-") != 0)
			continue;
		if (seen)
			cli_usage(usage, "-%c - twice: standard input can be read once", opt);
		seen = 1;
	}
	if (!seen)
		return;
	if (io->in == NULL)
		cli_usage(usage, "-%c -: standard input is already the input "
		    "(no FILE given)", opt);
	if (strcmp(io->in, "-") == 0)
		cli_usage(usage, "-%c -: standard input is already the input FILE", opt);
}

int
cli_double(const char *s, double *x)
{
	return num_parse(s, strlen(s), x) == NUM_OK ? 0 : -1;
}

int
cli_int(const char *s, long min, long max, long *v)
{
	return cli_ints(s, '\0', 1, min, max, v);
}

int
cli_ints(const char *s, int sep, int n, long min, long max, long *v)
{
	const char *end;
	int i;

	for (i = 0; i < n; i++) {
		end = i == n - 1 ? s + strlen(s) : strchr(s, sep);
		/* the format's integers: no sign, no space, as "degree +3" */
		if (end == NULL || num_parse_uint(s, (size_t)(end - s), &v[i]) != NUM_OK ||
		    v[i] < min || v[i] > max)
			return -1;
		s = end + 1;
	}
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

/*
 * The temporary file of an -o run, removed when a signal ends the run.
 * The handler may only make async-signal-safe calls (POSIX 2.4.3): the
 * name is kept in a static buffer, and the handler unlinks it and raises
 * the signal again with the default action (SA_RESETHAND), so that the
 * tool still dies of it.
 */
static const int endsigs[] = { SIGHUP, SIGINT, SIGTERM };
static char sigtmp[4096];
static volatile sig_atomic_t sigarmed;

static void
on_endsig(int sig)
{
	if (sigarmed)
		unlink(sigtmp);
	raise(sig);
}

/* Block the signals that end a run (how = SIG_BLOCK), or restore old. */
static void
endsigs_mask(int how, sigset_t *old)
{
	sigset_t set;
	size_t i;

	if (how == SIG_BLOCK) {
		sigemptyset(&set);
		for (i = 0; i < sizeof endsigs / sizeof endsigs[0]; i++)
			sigaddset(&set, endsigs[i]);
		sigprocmask(SIG_BLOCK, &set, old);
	} else
		sigprocmask(SIG_SETMASK, old, NULL);
}

/* Arm the handler for tmp; a signal ignored at the start (nohup) stays so. */
static void
endsigs_arm(const char *tmp)
{
	struct sigaction sa, old;
	size_t i;

	if (tmp == NULL || strlen(tmp) >= sizeof sigtmp)
		return;
	memcpy(sigtmp, tmp, strlen(tmp) + 1);
	sigarmed = 1;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_endsig;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_RESETHAND | SA_NODEFER;
	for (i = 0; i < sizeof endsigs / sizeof endsigs[0]; i++)
		if (sigaction(endsigs[i], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
			sigaction(endsigs[i], &sa, NULL);
}

int
cli_write(const char *path, cli_writer *fn, const void *what, struct dm_err *e)
{
	struct dm_out o;
	sigset_t old;
	int rc;

	/*
	 * Between mkstemp and the arming, and between the rename (or the
	 * unlink) and the disarming, the signals wait: no moment leaves a
	 * temporary file behind, none unlinks a name no longer ours.  A FIFO
	 * or a device leaves nothing (out.c): its close, which may wait for
	 * a reader, stays interruptible.
	 */
	endsigs_mask(SIG_BLOCK, &old);
	rc = out_open(&o, path, e);
	if (rc == 0)
		endsigs_arm(o.tmp);
	endsigs_mask(SIG_SETMASK, &old);
	if (rc < 0)
		return -1;
	rc = fn(&o, what, e);
	if (sigarmed)
		endsigs_mask(SIG_BLOCK, &old);
	if (rc < 0)
		out_close(&o, 0, NULL);
	else
		rc = out_close(&o, 1, e);
	if (sigarmed) {
		sigarmed = 0;
		endsigs_mask(SIG_SETMASK, &old);
	}
	return rc;
}

int
cli_write_doc(struct dm_out *o, const void *doc, struct dm_err *e)
{
	(void)e;
	dm_write_doc(o, doc);
	return 0;
}

int
cli_run(const char *in, const char *out, dm_transform *fn, const void *opts,
    struct dm_err *e)
{
	struct dm_doc doc, res;
	int rc = -1;

	if (dm_read_path(in, &doc, e) < 0)
		return -1;
	if (fn(&doc, opts, &res, e) == 0) {
		rc = cli_write(out, cli_write_doc, &res, e);
		dm_doc_free(&res);
	}
	dm_doc_free(&doc);
	return rc;
}

int
cli_epoch(long long *t, struct dm_err *e)
{
	const char *s = getenv("SOURCE_DATE_EPOCH");
	char *end;

	*t = 0;
	if (s == NULL)
		return 0;
	errno = 0;
	*t = strtoll(s, &end, 10);
	if (*s < '0' || *s > '9' || *end != '\0' || errno == ERANGE || *t > CLI_MAXEPOCH)
		return dm_errf(e, NULL, 0,
		    "SOURCE_DATE_EPOCH %.40s: not a whole number of seconds from 0 to %lld",
		    s, CLI_MAXEPOCH);
	return 0;
}

/* The last part of a path. */
static const char *
path_base(const char *path)
{
	const char *s = strrchr(path, '/');

	return s ? s + 1 : path;
}

/* What cli_write hands a CAD writer. */
struct cad_job {
	cad_writer *fn;
	const struct dm_doc *doc;
	const struct cad_opts *opt;
};

static int
write_cad(struct dm_out *o, const void *what, struct dm_err *e)
{
	const struct cad_job *j = what;

	return j->fn(o, j->doc, j->opt, e);
}

int
cli_cad_write(int argc, char *argv[], const char *usage, cad_writer *fn)
{
	struct cad_opts opt = { CAD_MM, 0, NULL, NULL };
	struct cli_io io = { NULL, NULL };
	struct cad_job j = { fn, NULL, &opt };
	struct dm_doc doc;
	struct dm_err e;
	int ch, u;

	while ((ch = cli_getopt(argc, argv, "U:ho:", usage, &io)) != -1) {
		if (ch == 'U') {
			if ((u = cad_unit_parse(optarg)) < 0)
				cli_badarg(usage, ch, optarg, "mm, cm, m or in");
			opt.unit = (enum cad_unit)u;
		}
	}
	if (cli_epoch(&opt.date, &e) < 0 || dm_read_path(io.in, &doc, &e) < 0)
		cli_fail(&e);
	opt.product = path_base(doc.file);
	opt.file = io.out && strcmp(io.out, "-") != 0 ? path_base(io.out) : "-";
	j.doc = &doc;
	if (cli_write(io.out, write_cad, &j, &e) < 0)
		cli_fail(&e);
	dm_doc_free(&doc);
	return 0;
}

/* A thing a reader skips: one line on standard error, as a diagnostic. */
static void
cad_warn(void *ctx, const char *file, long line, const char *msg)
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
read_cad(cad_reader *fn, const char *path, struct dm_doc *doc, struct dm_err *e)
{
	FILE *f = stdin;
	const char *name = "<stdin>";
	int rc;

	if (path != NULL && strcmp(path, "-") != 0) {
		if ((f = fopen(path, "r")) == NULL)
			return dm_errc(e, DM_ESYSTEM, path, 0, "cannot open: %s", strerror(errno));
		name = path;
	}
	rc = fn(f, name, doc, cad_warn, NULL, e);
	if (f != stdin)
		fclose(f);
	return rc;
}

int
cli_cad_read(int argc, char *argv[], const char *usage, cad_reader *fn)
{
	struct cli_io io = { NULL, NULL };
	struct dm_doc doc;
	struct dm_err e;

	while (cli_getopt(argc, argv, "ho:", usage, &io) != -1)
		;
	if (read_cad(fn, io.in, &doc, &e) < 0 ||
	    cli_write(io.out, cli_write_doc, &doc, &e) < 0)
		cli_fail(&e);
	dm_doc_free(&doc);
	return 0;
}
