/*
 * test_out.c - buffered output and atomic replacement (out.h), each
 * expectation written out here:
 *  - the bytes of out_str, out_char, out_num, out_long and out_nums, in
 *    the layout of dm(5) (worked out by hand);
 *  - a megabyte in pieces of 1 byte to 200 kB, through the buffer and
 *    past it, equal to the same pieces concatenated here;
 *  - buffering: a short output is one write at out_close, nothing before;
 *  - -o FILE: until out_close(1) the name does not exist (or keeps its
 *    old bytes) and one temporary file sits beside it; commit renames it
 *    into place with mode 0666 & ~umask, or the mode of the file it
 *    replaces; abort removes it, the old file intact, nothing else left
 *    in the directory;
 *  - a number that is not finite: refused, nothing after it written, the
 *    run fails as numeric at out_close, the old file intact;
 *  - the dry run: nothing written anywhere, only non-finite numbers noted;
 *  - standard output (NULL and "-"), a full disk, a file in a missing
 *    directory, a name that is a directory.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "files.h"
#include "out.h"
#include "tap.h"

static char dir[] = "/tmp/test_out.XXXXXX";

/* The names in dir, sorted, separated by ' ', into buf. */
static const char *
listing(char *buf, size_t size)
{
	struct dirent *de;
	char names[16][256];
	int n = 0, i, j;
	size_t len = 0;
	DIR *d = opendir(dir);

	buf[0] = '\0';
	if (d == NULL)
		return buf;
	while ((de = readdir(d)) != NULL && n < 16)
		if (strcmp(de->d_name, ".") != 0 && strcmp(de->d_name, "..") != 0)
			snprintf(names[n++], sizeof names[0], "%s", de->d_name);
	closedir(d);
	for (i = 1; i < n; i++)		/* insertion sort: a handful of names */
		for (j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
			char t[256];

			memcpy(t, names[j], sizeof t);
			memcpy(names[j], names[j - 1], sizeof t);
			memcpy(names[j - 1], t, sizeof t);
		}
	for (i = 0; i < n; i++)
		len += (size_t)snprintf(buf + len, size - len, "%s%s", i ? " " : "", names[i]);
	return buf;
}

/* The one name in dir that starts with prefix, or NULL. */
static const char *
only_temp(const char *prefix, char *buf, size_t size)
{
	char all[4096], *tok, *save;
	int n = 0;

	listing(all, sizeof all);
	for (tok = strtok_r(all, " ", &save); tok != NULL; tok = strtok_r(NULL, " ", &save))
		if (strncmp(tok, prefix, strlen(prefix)) == 0) {
			snprintf(buf, size, "%s/%s", dir, tok);
			n++;
		}
	return n == 1 ? buf : NULL;
}

static void
put(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");

	if (f == NULL || fputs(text, f) < 0 || fclose(f) != 0) {
		ok(0, "cannot write %s", path);
		exit(1);
	}
}

/* The file at path holds exactly text. */
static int
holds(const char *path, const char *text)
{
	size_t n;
	char *s = slurp(path, &n);
	int same = s != NULL && n == strlen(text) && memcmp(s, text, n) == 0;

	if (!same)
		diag("%s holds \"%.80s\", want \"%.80s\"", path, s ? s : "(unreadable)", text);
	free(s);
	return same;
}

static long
size_of(const char *path)
{
	struct stat st;

	return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* The file at path holds exactly the n bytes want. */
static int
holds_n(const char *path, const char *want, size_t n)
{
	size_t len;
	char *s = slurp(path, &len);
	int same = s != NULL && len == n && memcmp(s, want, n) == 0;

	free(s);
	return same;
}

static void
test_text(void)
{
	static const double v[] = { 1, 2.5, 1e-7, -0.0001, 123456789012345680000.0 };
	/* dm(5) layout: shortest round trip, e notation below 1e-5 and from 1e17 */
	static const char want[] = "hello 0.1 -42\n1 2.5 1e-07 -0.0001 1.2345678901234568e+20\nx\0y";
	char path[256], tmp[300], ls[4096];
	struct dm_out o;
	struct dm_err e;
	struct stat st;
	mode_t old = umask(022);
	int rc;

	snprintf(path, sizeof path, "%s/a.txt", dir);
	ok(out_open(&o, path, &e) == 0, "open a new file");
	out_str(&o, "hello ");
	out_num(&o, 0.1);
	out_char(&o, ' ');
	out_long(&o, -42);
	out_char(&o, '\n');
	out_nums(&o, v, 5);
	out_bytes(&o, "\nx\0y", 4);
	ok(size_of(path) == -1, "before out_close the name does not exist");
	ok(only_temp("a.txt.", tmp, sizeof tmp) != NULL && size_of(tmp) == 0,
	    "one temporary file beside it, still empty: the bytes wait in the buffer (%s)",
	    listing(ls, sizeof ls));
	ok(out_close(&o, 1, &e) == 0, "commit");
	ok(holds_n(path, want, sizeof want - 1),
	    "the bytes are the text, the numbers in dm(5)'s layout, a NUL passed through");
	ok(strcmp(listing(ls, sizeof ls), "a.txt") == 0, "nothing else is left (%s)", ls);
	memset(&st, 0, sizeof st);
	rc = stat(path, &st);
	ok(rc == 0 && (st.st_mode & 0777) == 0644,
	    "with umask 022 the file is 0644, not mkstemp's 0600 (%o)", (unsigned)(st.st_mode & 0777));
	umask(077);
	ok(out_open(&o, path, &e) == 0, "replace it under umask 077");
	out_str(&o, "second\n");
	ok(holds_n(path, want, sizeof want - 1), "until out_close the old bytes stay");
	ok(out_close(&o, 1, &e) == 0 && holds(path, "second\n"), "commit replaces them");
	memset(&st, 0, sizeof st);
	rc = stat(path, &st);
	ok(rc == 0 && (st.st_mode & 0777) == 0644,
	    "a replaced file keeps its mode 0644 under umask 077 (%o)", (unsigned)(st.st_mode & 0777));
	unlink(path);
	ok(out_open(&o, path, &e) == 0 && out_close(&o, 1, &e) == 0, "a new file under umask 077");
	memset(&st, 0, sizeof st);
	rc = stat(path, &st);
	ok(rc == 0 && (st.st_mode & 0777) == 0600,
	    "with umask 077 the new file is 0600 (%o)", (unsigned)(st.st_mode & 0777));
	umask(old);
	unlink(path);
}

static void
test_abort(void)
{
	char path[256], ls[4096];
	struct dm_out o;
	struct dm_err e;
	int i;

	snprintf(path, sizeof path, "%s/keep.dm", dir);
	put(path, "old\n");
	ok(out_open(&o, path, &e) == 0, "abort: open over an existing file");
	for (i = 0; i < 100000; i++)		/* past the buffer: some bytes reach the file */
		out_str(&o, "new bytes\n");
	ok(out_close(&o, 0, &e) == 0, "abort returns 0");
	ok(holds(path, "old\n"), "abort: the old file is intact");
	ok(strcmp(listing(ls, sizeof ls), "keep.dm") == 0, "abort: nothing else is left (%s)", ls);
	unlink(path);

	snprintf(path, sizeof path, "%s/new.dm", dir);
	ok(out_open(&o, path, &e) == 0, "abort: open a new name");
	out_str(&o, "text\n");
	ok(out_close(&o, 0, &e) == 0 && size_of(path) == -1 &&
	    strcmp(listing(ls, sizeof ls), "") == 0, "abort: no file at all is left (%s)", ls);
}

/* A megabyte in pieces of random sizes, some far past the 64 kB buffer. */
static void
test_pieces(void)
{
	const size_t total = 1 << 20;
	char path[256], tmp[300];
	struct dm_out o;
	struct dm_err e;
	size_t len = 0, n, i;
	long mid = -1;
	char *want = malloc(total + 200001), *got;

	if (want == NULL)
		exit(1);
	for (i = 0; i < total + 200001; i++)
		want[i] = (char)('a' + (i * 131 + i / 7) % 26);
	snprintf(path, sizeof path, "%s/big", dir);
	ok(out_open(&o, path, &e) == 0, "pieces: open");
	while (len < total) {
		int kind = rnd_int(0, 9);

		n = kind == 0 ? (size_t)rnd_int(65536, 200000) : kind < 4 ? 1 : (size_t)rnd_int(2, 5000);
		if (n == 1)
			out_char(&o, want[len]);
		else
			out_bytes(&o, want + len, n);
		len += n;
		if (mid < 0 && len > 300000)
			mid = size_of(only_temp("big.", tmp, sizeof tmp) ? tmp : path);
	}
	ok(mid > 0 && mid <= 300000 + 200000, "pieces: past the buffer, bytes reach the file before out_close (%ld)",
	    mid);
	ok(out_close(&o, 1, &e) == 0, "pieces: commit");
	got = slurp(path, &n);
	ok(got != NULL && n == len && memcmp(got, want, len) == 0,
	    "pieces: %zu bytes in pieces of 1 to 200000 are the pieces, in order", len);
	free(got);
	free(want);
	unlink(path);
}

static void
test_not_finite(void)
{
	static const double bad[] = { NAN, INFINITY, -INFINITY };
	char path[256], ls[4096];
	struct dm_out o;
	struct dm_err e;
	int i, rc;

	snprintf(path, sizeof path, "%s/n.dm", dir);
	for (i = 0; i < 3; i++) {
		put(path, "old\n");
		out_open(&o, path, &e);
		out_str(&o, "cp 1 ");
		out_num(&o, bad[i]);
		out_str(&o, " after\n");
		out_num(&o, 2);
		memset(&e, 0, sizeof e);
		rc = out_close(&o, 1, &e);
		ok(rc == -1 && e.cls == DM_ENUMERIC && strstr(e.msg, "not finite") &&
		    e.file != NULL && strcmp(e.file, path) == 0,
		    "%g: out_close fails as numeric, naming the file (%s: %s)", bad[i],
		    e.file ? e.file : "?", e.msg);
		ok(holds(path, "old\n") && strcmp(listing(ls, sizeof ls), "n.dm") == 0,
		    "%g: the old file is intact, nothing else left", bad[i]);
	}
	unlink(path);
}

/*
 * Run write(o) with standard output sent to the file at path (fd 1
 * replaced, then restored); out_close's result.
 */
static int
to_stdout(const char *path, const char *name, int commit, void (*write)(struct dm_out *),
    struct dm_err *e)
{
	struct dm_out o;
	int saved, fd, rc;

	fflush(stdout);
	saved = dup(STDOUT_FILENO);
	fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
	if (saved < 0 || fd < 0 || dup2(fd, STDOUT_FILENO) < 0)
		exit(1);
	close(fd);
	rc = out_open(&o, name, e);
	if (rc == 0) {
		write(&o);
		rc = out_close(&o, commit, e);
	}
	dup2(saved, STDOUT_FILENO);
	close(saved);
	return rc;
}

static void
w_short(struct dm_out *o)
{
	out_str(o, "one ");
	out_num(o, 0.5);
	out_char(o, '\n');
}

static void
w_nan_late(struct dm_out *o)
{
	out_str(o, "before ");
	out_num(o, NAN);
	out_str(o, "after\n");
	out_num(o, 1);
}

static void
w_big(struct dm_out *o)
{
	int i;

	for (i = 0; i < 100000; i++)
		out_str(o, "0123456789\n");
}

static void
test_stdout(void)
{
	char path[256];
	struct dm_err e;
	size_t n;
	char *s;
	int rc;

	snprintf(path, sizeof path, "%s/stdout", dir);
	ok(to_stdout(path, NULL, 1, w_short, &e) == 0 && holds(path, "one 0.5\n"),
	    "stdout (NULL): the bytes reach it");
	ok(to_stdout(path, "-", 1, w_short, &e) == 0 && holds(path, "one 0.5\n"),
	    "stdout (\"-\"): the bytes reach it");
	ok(to_stdout(path, NULL, 0, w_short, &e) == 0 && holds(path, ""),
	    "stdout, abort: a short output is never written");
	memset(&e, 0, sizeof e);
	rc = to_stdout(path, NULL, 1, w_nan_late, &e);
	ok(rc == -1 && e.cls == DM_ENUMERIC &&
	    strcmp(e.file, "<stdout>") == 0, "stdout: a nan fails the run as numeric (%s)", e.msg);
	s = slurp(path, &n);
	ok(s != NULL && strstr(s, "after") == NULL && strstr(s, "nan") == NULL && strstr(s, "1") == NULL,
	    "stdout: nothing after the nan is written, nor the nan (\"%s\")", s ? s : "?");
	free(s);
	/* a full disk */
	memset(&e, 0, sizeof e);
	rc = to_stdout("/dev/full", NULL, 1, w_big, &e);
	ok(rc == -1 && e.cls == DM_ESYSTEM &&
	    strcmp(e.file, "<stdout>") == 0 && strstr(e.msg, "write error") != NULL &&
	    strstr(e.msg, strerror(ENOSPC)) != NULL,
	    "stdout on /dev/full: a system error, \"%s\"", e.msg);
	unlink(path);
}

static void
test_dry(void)
{
	char path[256];
	struct dm_out o;
	struct dm_err e;
	int saved, fd, i;

	/* standard output to a file: a dry run must not write to it */
	snprintf(path, sizeof path, "%s/dry", dir);
	fflush(stdout);
	saved = dup(STDOUT_FILENO);
	fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
	if (saved < 0 || fd < 0 || dup2(fd, STDOUT_FILENO) < 0)
		exit(1);
	close(fd);
	ok(out_open_dry(&o, &e) == 0, "dry: open");
	for (i = 0; i < 100000; i++) {
		out_str(&o, "0123456789 ");
		out_num(&o, i * 0.25);
		out_char(&o, '\n');
	}
	out_long(&o, 7);
	ok(!o.failed, "dry: finite numbers are not a failure");
	out_num(&o, INFINITY);
	ok(o.failed, "dry: an infinity is noted");
	out_num(&o, 3);
	ok(out_close(&o, 0, NULL) == 0, "dry: out_close(0, NULL)");
	dup2(saved, STDOUT_FILENO);
	close(saved);
	ok(size_of(path) == 0, "dry: two megabytes written, nothing reached standard output");
	ok(out_open_dry(&o, &e) == 0, "dry: open again");
	out_num(&o, NAN);
	ok(o.failed && out_close(&o, 0, NULL) == 0, "dry: a nan is noted");
	unlink(path);
}

static void
test_bad_names(void)
{
	char path[256], ls[4096];
	struct dm_out o;
	struct dm_err e;
	int rc;

	snprintf(path, sizeof path, "%s/no/such/dir/x", dir);
	memset(&e, 0, sizeof e);
	rc = out_open(&o, path, &e);
	ok(rc == -1 && e.cls == DM_ESYSTEM && strcmp(e.file, path) == 0 &&
	    strstr(e.msg, "temporary") != NULL,
	    "a missing directory: out_open fails, a system error naming the file (%s)", e.msg);
	snprintf(path, sizeof path, "%s/isdir", dir);
	mkdir(path, 0755);
	ok(out_open(&o, path, &e) == 0, "a name that is a directory opens (the temporary is beside it)");
	out_str(&o, "x\n");
	memset(&e, 0, sizeof e);
	rc = out_close(&o, 1, &e);
	ok(rc == -1 && e.cls == DM_ESYSTEM && strcmp(e.file, path) == 0 &&
	    strstr(e.msg, "write error") != NULL,
	    "and fails at out_close, naming it (%s)", e.msg);
	ok(strcmp(listing(ls, sizeof ls), "isdir") == 0, "the directory stays, no temporary left (%s)", ls);
	rmdir(path);
}

int
main(void)
{
	char ls[4096];

	if (mkdtemp(dir) == NULL) {
		ok(0, "mkdtemp");
		return 1;
	}
	test_text();
	test_abort();
	test_pieces();
	test_not_finite();
	test_stdout();
	test_dry();
	test_bad_names();
	ok(strcmp(listing(ls, sizeof ls), "") == 0, "the test leaves its directory empty (%s)", ls);
	rmdir(dir);
	return tap_done("test_out");
}
