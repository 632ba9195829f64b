/*
 * test_cli.c - the tools' shared layer (cli.h), the parts that return
 * rather than exit: the option-argument parsers, each with what it takes
 * and what it must refuse (the refusals are what keep a bad option from
 * becoming a silent default); cli_getopt's share of the command line
 * (-o OUT, the FILE operand, the tool's own options handed back); and
 * cli_write, which must leave no file behind when its writer fails.
 */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "tap.h"

static void
doubles(void)
{
	double x[4] = {0, 0, 0, 0};
	static const char *const bad[] = {
		"", "x", "1x", " 1", "1 ", "nan", "inf", "-inf", "0x1p3", "1e999",
		"1,", ",1", "1..2", "--1", "+-1"
	};
	size_t i;
	int nbad = 0;

	ok(cli_double("2.5", x) == 0 && x[0] == 2.5, "cli_double reads 2.5");
	ok(cli_double("-1e-3", x) == 0 && x[0] == -1e-3, "cli_double reads -1e-3");
	ok(cli_double("1e-400", x) == 0 && x[0] == 0, "cli_double: underflow to 0 is not an error");
	for (i = 0; i < sizeof bad / sizeof bad[0]; i++)
		if (cli_double(bad[i], x) == 0) {
			diag("cli_double took '%s'", bad[i]);
			nbad++;
		}
	ok(nbad == 0, "cli_double refuses %zu malformed numbers", sizeof bad / sizeof bad[0]);

	ok(cli_doubles("1,-2,3.5", 3, x) == 0 && x[0] == 1 && x[1] == -2 && x[2] == 3.5,
	    "cli_doubles reads 1,-2,3.5 as three");
	ok(cli_doubles("7", 1, x) == 0 && x[0] == 7, "cli_doubles reads one without a comma");
	ok(cli_doubles("1,2", 3, x) < 0, "cli_doubles refuses two numbers for three");
	ok(cli_doubles("1,2,3,4", 3, x) < 0, "cli_doubles refuses four numbers for three");
	ok(cli_doubles("1,,3", 3, x) < 0 && cli_doubles("1,2,", 3, x) < 0 &&
	    cli_doubles(",2,3", 3, x) < 0, "cli_doubles refuses an empty field");
	ok(cli_doubles("1,nan,3", 3, x) < 0 && cli_doubles("1,2 ,3", 3, x) < 0,
	    "cli_doubles refuses a bad field");
}

static void
ints(void)
{
	long v[3] = {0, 0, 0};
	char big[64];

	ok(cli_int("42", 1, 100, v) == 0 && v[0] == 42, "cli_int reads 42");
	ok(cli_int("1", 1, 100, v) == 0 && cli_int("100", 1, 100, v) == 0 && v[0] == 100,
	    "cli_int takes both ends of the range");
	ok(cli_int("0", 1, 100, v) < 0 && cli_int("101", 1, 100, v) < 0,
	    "cli_int refuses just outside the range");
	ok(cli_int("", 0, 9, v) < 0 && cli_int("x", 0, 9, v) < 0 && cli_int("3x", 0, 9, v) < 0 &&
	    cli_int("3 ", 0, 9, v) < 0 && cli_int("2.5", 0, 9, v) < 0,
	    "cli_int refuses what is not a whole number");
	snprintf(big, sizeof big, "%ld0", LONG_MAX);
	ok(cli_int(big, 0, LONG_MAX, v) < 0, "cli_int refuses a number past LONG_MAX");
	/* dm(5)'s integers are unsigned digits: what strtol would also take */
	ok(cli_int(" 5", 0, 9, v) < 0 && cli_int("\t5", 0, 9, v) < 0 &&
	    cli_int("+5", 0, 9, v) < 0 && cli_int("-0", 0, 9, v) < 0 &&
	    cli_int("\n5", 0, 9, v) < 0,
	    "cli_int refuses a sign or leading space, as dm(5) refuses degree +3");
	ok(cli_int("05", 0, 9, v) == 0 && v[0] == 5, "cli_int reads leading zeros, as dm(5) does");
	snprintf(big, sizeof big, "%ld", LONG_MAX);
	ok(cli_int(big, 0, LONG_MAX, v) == 0 && v[0] == LONG_MAX, "cli_int reads LONG_MAX");

	ok(cli_ints("3,4", ',', 2, 1, 10, v) == 0 && v[0] == 3 && v[1] == 4,
	    "cli_ints reads 3,4");
	ok(cli_ints("640x480", 'x', 2, 1, 20000, v) == 0 && v[0] == 640 && v[1] == 480,
	    "cli_ints reads 640x480 with sep x");
	ok(cli_ints("5", ',', 1, 1, 10, v) == 0 && v[0] == 5, "cli_ints reads one");
	ok(cli_ints("3,4", ',', 1, 1, 10, v) < 0, "cli_ints refuses two for one");
	ok(cli_ints("3", ',', 2, 1, 10, v) < 0 && cli_ints("3,", ',', 2, 1, 10, v) < 0 &&
	    cli_ints(",4", ',', 2, 1, 10, v) < 0, "cli_ints refuses a missing number");
	ok(cli_ints("3,4,5", ',', 2, 1, 10, v) < 0, "cli_ints refuses three for two");
	ok(cli_ints("3x4", ',', 2, 1, 10, v) < 0 && cli_ints("3,4", 'x', 2, 1, 10, v) < 0,
	    "cli_ints refuses the wrong separator");
	ok(cli_ints("0,4", ',', 2, 1, 10, v) < 0 && cli_ints("3,11", ',', 2, 1, 10, v) < 0,
	    "cli_ints refuses either number outside the range");
	ok(cli_ints("0x10", 'x', 2, 0, 100, v) == 0 && v[0] == 0 && v[1] == 10,
	    "cli_ints: 0x10 with sep x is 0 and 10, not hexadecimal");
	ok(cli_ints("3, 4", ',', 2, 1, 10, v) < 0 && cli_ints("3,+4", ',', 2, 1, 10, v) < 0 &&
	    cli_ints("+3,4", ',', 2, 1, 10, v) < 0 && cli_ints(" 3,4", ',', 2, 1, 10, v) < 0,
	    "cli_ints refuses a sign or a space in either number");
}

/* cli_getopt over argv (NULL-terminated), the tool's options in opts. */
static int
getopts(char **argv, const char *optstring, struct cli_io *io, char *opts)
{
	int argc = 0, ch, n = 0;

	while (argv[argc] != NULL)
		argc++;
	optind = 0;	/* glibc: a fresh scan, as the fuzz driver does */
	memset(io, 0, sizeof *io);
	while ((ch = cli_getopt(argc, argv, optstring, "t [-x] [-a A] [-o OUT] [FILE]", io)) != -1)
		opts[n++] = (char)ch;
	opts[n] = '\0';
	return optind;
}

static void
getopt_tail(void)
{
	struct cli_io io;
	char opts[16];
	char *a1[] = {"t", "-x", "-o", "out.dm", "-a", "3", "in.dm", NULL};
	char *a2[] = {"t", NULL};
	char *a3[] = {"t", "-", NULL};
	char *a4[] = {"t", "-ofile", "-x", "--", "-x", NULL};

	getopts(a1, "a:xho:", &io, opts);
	ok(strcmp(opts, "xa") == 0, "cli_getopt hands back the tool's options in order: %s", opts);
	ok(io.out != NULL && strcmp(io.out, "out.dm") == 0, "cli_getopt keeps -o OUT");
	ok(io.in != NULL && strcmp(io.in, "in.dm") == 0, "cli_getopt keeps the FILE operand");

	getopts(a2, "a:xho:", &io, opts);
	ok(opts[0] == '\0' && io.in == NULL && io.out == NULL,
	    "cli_getopt: no options, no FILE: standard input and output");

	getopts(a3, "a:xho:", &io, opts);
	ok(io.in != NULL && strcmp(io.in, "-") == 0, "cli_getopt takes - as the FILE");

	getopts(a4, "a:xho:", &io, opts);
	ok(strcmp(opts, "x") == 0 && io.out != NULL && strcmp(io.out, "file") == 0 &&
	    io.in != NULL && strcmp(io.in, "-x") == 0,
	    "cli_getopt: -oOUT joined, and a FILE after -- that starts with -");
}

/* A cli_writer that writes what and then fails when asked to. */
static int
writer(struct dm_out *o, const void *what, struct dm_err *e)
{
	const char *s = what;

	out_str(o, s);
	if (strcmp(s, "fail\n") == 0)
		return dm_errc(e, DM_ENOMEM, "x.dm", 3, "out of memory");
	return 0;
}

static void
write_path(void)
{
	char dir[] = "/tmp/test_cli.XXXXXX", path[64], buf[16];
	struct dm_err e;
	struct stat st;
	FILE *f;
	size_t n = 0;

	if (mkdtemp(dir) == NULL) {
		ok(0, "mkdtemp: %s", strerror(errno));
		return;
	}
	snprintf(path, sizeof path, "%s/out", dir);
	ok(cli_write(path, writer, "fail\n", &e) < 0 && e.cls == DM_ENOMEM && e.line == 3,
	    "cli_write passes on the writer's error");
	ok(stat(path, &st) < 0, "cli_write: a failed writer leaves no file");
	ok(cli_write(path, writer, "ok\n", &e) == 0, "cli_write: a writer that succeeds");
	if ((f = fopen(path, "r")) != NULL) {
		n = fread(buf, 1, sizeof buf, f);
		fclose(f);
	}
	ok(n == 3 && memcmp(buf, "ok\n", 3) == 0, "cli_write: the file holds what was written");
	ok(cli_write(path, writer, "fail\n", &e) < 0, "cli_write fails over an existing file");
	n = 0;
	if ((f = fopen(path, "r")) != NULL) {
		n = fread(buf, 1, sizeof buf, f);
		fclose(f);
	}
	ok(n == 3 && memcmp(buf, "ok\n", 3) == 0, "cli_write: a failed run keeps the old file");
	unlink(path);
	rmdir(dir);
}

int
main(void)
{
	cli_init("test_cli");
	doubles();
	ints();
	getopt_tail();
	write_path();
	return tap_done("test_cli");
}
