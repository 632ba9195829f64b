/*
 * test_lines.c - the line and token reader (lines.h) against the lexical
 * rules of dm(5), each expectation written out by hand:
 *  - tokens split at spaces and tabs, blank and comment-only lines
 *    skipped, '#' ending a token it touches, the line numbers of the
 *    lines returned;
 *  - CR LF read as LF, only the one CR before the LF dropped, a lone CR
 *    part of its token, a last line without LF;
 *  - a NUL byte refused at its line;
 *  - the 4096-byte limit, LF included: 4095 bytes and LF read, one more
 *    refused at its line (a CR counts), also for a last line without LF;
 *  - 20000 numbered lines of varying length, which cross the reader's
 *    block boundaries at every offset, each read back with its number;
 *  - a line of 2048 one-byte tokens, the most a line can hold;
 *  - a read error;
 *  - lines_quote: printable bytes kept, others '?', at most 40, an
 *    ellipsis for the rest, never past the buffer given.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dmlimits.h"
#include "lines.h"
#include "tap.h"

/*
 * Read all of the n bytes s as lines: each line returned as "LINENO:"
 * then its tokens each followed by '|', lines separated by ' '; into out
 * (size bytes).  Returns lines_next's last result: 0 at the end, -1 on an
 * error (then e is filled).  A token whose toklen disagrees with its
 * string, or an end that is not repeated, shows as "!" in out.
 */
static int
read_all(const char *s, size_t n, char *out, size_t size, struct dm_err *e)
{
	struct lines l;
	size_t len = 0;
	int r, i;
	FILE *f = fmemopen((void *)s, n, "r");

	out[0] = '\0';
	if (f == NULL || lines_open(&l, f, "t.dm", e) < 0) {
		if (f)
			fclose(f);
		return -2;
	}
	while ((r = lines_next(&l, e)) == 1) {
		len += (size_t)snprintf(out + len, size - len, "%s%ld:", len ? " " : "", l.lineno);
		for (i = 0; i < l.ntok && len < size; i++) {
			len += (size_t)snprintf(out + len, size - len, "%s|", l.tok[i]);
			if (l.toklen[i] != strlen(l.tok[i]))
				len += (size_t)snprintf(out + len, size - len, "!");
		}
		if (len >= size)
			break;
	}
	/* the end stays the end */
	if (r == 0 && lines_next(&l, e) != 0 && len + 1 < size)
		strcat(out, "!");
	lines_close(&l);
	fclose(f);
	return r;
}

/* One case: the text s (a C string) reads as want, to the end. */
static void
reads_as(const char *what, const char *s, const char *want)
{
	char got[512];
	struct dm_err e;
	int r = read_all(s, strlen(s), got, sizeof got, &e);

	if (!ok(r == 0 && strcmp(got, want) == 0, "%s", what)) {
		diag("want \"%s\"", want);
		diag("got  \"%s\" (%d)", got, r);
		if (r < 0)
			diag("error at line %ld: %s", e.line, e.msg);
	}
}

/* One case: the n bytes s fail at line, class cls, the message holding word. */
static void
fails_at(const char *what, const char *s, size_t n, long line, enum dm_errclass cls,
    const char *word)
{
	char got[512];
	struct dm_err e;
	int r;

	memset(&e, 0, sizeof e);
	r = read_all(s, n, got, sizeof got, &e);
	if (!ok(r == -1 && e.line == line && e.cls == cls && e.file != NULL &&
	    strcmp(e.file, "t.dm") == 0 && strstr(e.msg, word) != NULL, "%s", what))
		diag("got %d, %s:%ld: %s (class %s), after \"%.60s\"", r, e.file ? e.file : "?",
		    e.line, e.msg, dm_errclass_name(e.cls), got);
}

static void
test_tokens(void)
{
	reads_as("an empty stream has no line", "", "");
	reads_as("blank lines only", "\n\n \t \n", "");
	reads_as("tokens at spaces and tabs, blank lines skipped, numbers kept",
	    "curve a\n  degree\t3 \n\n\t\tcp 1  2\t \t3\n",
	    "1:curve|a| 2:degree|3| 4:cp|1|2|3|");
	reads_as("comments: whole lines, after tokens, touching a token",
	    "# only a comment\nkey 1 # trailing\nkey#glued words\n   # indented\nx\n#\n",
	    "2:key|1| 3:key| 5:x|");
	reads_as("a '#' inside a token ends it and the line",
	    "a b#c d\ne\n", "1:a|b| 2:e|");
	reads_as("the last line needs no LF", "a\nb c", "1:a| 2:b|c|");
	reads_as("a single token, no LF", "z", "1:z|");
}

static void
test_cr(void)
{
	reads_as("CR LF reads as LF", "a b\r\nc\r\n\r\nd\n", "1:a|b| 2:c| 4:d|");
	reads_as("only the CR before the LF is dropped", "a\r\r\n", "1:a\r|");
	reads_as("a lone CR is no separator", "a\rb c\n", "1:a\rb|c|");
	reads_as("a CR after a comment", "k # x\r\nl\r\n", "1:k| 2:l|");
	reads_as("a line of a CR alone is blank", "\r\nq\n", "2:q|");
}

static void
test_nul(void)
{
	static const char s1[] = "a\nb\0c\nd\n";
	static const char s2[] = "\0\n";
	static const char s3[] = "x\n# a comment \0 too\n";

	fails_at("a NUL byte is refused at its line", s1, sizeof s1 - 1, 2, DM_EINPUT, "NUL");
	fails_at("a NUL byte on the first line", s2, sizeof s2 - 1, 1, DM_EINPUT, "NUL");
	fails_at("a NUL byte in a comment is refused too", s3, sizeof s3 - 1, 2, DM_EINPUT, "NUL");
	/* the tokenizer finds them as it goes: wherever in the line they are */
	{
		static const char s4[] = "a b\n  \0 c\n";
		static const char s5[] = "a b\nc d#e \0\n";
		static const char s6[] = "a\nb c \0\r\n";
		static const char s7[] = "\357\273\277\0a\n";
		static const char s8[] = "a\nb\n\t\0\n";
		static const char s9[] = "a\nb c\0\n";
		fails_at("a NUL byte among the spaces before a token", s4, sizeof s4 - 1, 2, DM_EINPUT, "NUL");
		fails_at("a NUL byte after a comment glued to a token", s5, sizeof s5 - 1, 2, DM_EINPUT, "NUL");
		fails_at("a NUL byte before the CR", s6, sizeof s6 - 1, 2, DM_EINPUT, "NUL");
		fails_at("a NUL byte after the byte-order mark", s7, sizeof s7 - 1, 1, DM_EINPUT, "NUL");
		fails_at("a NUL byte in a line of spaces", s8, sizeof s8 - 1, 3, DM_EINPUT, "NUL");
		fails_at("a NUL byte last in a line", s9, sizeof s9 - 1, 2, DM_EINPUT, "NUL");
	}
}

/*
 * pre, then a line of fill bytes of length len (LF excluded) ended by
 * end, then post; malloc'd, its length in *n.
 */
static char *
long_line(const char *pre, size_t len, const char *end, const char *post, size_t *n)
{
	size_t a = strlen(pre), c = strlen(end), d = strlen(post);
	char *s = malloc(a + len + c + d + 1);

	if (s == NULL)
		exit(1);
	memcpy(s, pre, a);
	memset(s + a, 'y', len);
	s[a] = '#';		/* a comment: the reader skips it */
	memcpy(s + a + len, end, c);
	memcpy(s + a + len + c, post, d);
	*n = a + len + c + d;
	s[*n] = '\0';
	return s;
}

static void
test_long(void)
{
	char got[512];
	struct dm_err e;
	size_t n;
	char *s;
	int r;

	/* DM_MAXLINE is 4096 bytes, LF included (dm(5)) */
	s = long_line("a\n", 4095, "\n", "b\n", &n);
	r = read_all(s, n, got, sizeof got, &e);
	ok(r == 0 && strcmp(got, "1:a| 3:b|") == 0, "a line of 4095 bytes and its LF is read");
	free(s);
	s = long_line("a\n", 4096, "\n", "b\n", &n);
	fails_at("a line of 4096 bytes and its LF is refused at its line", s, n, 2, DM_ELIMIT,
	    "line longer than 4096 bytes");
	free(s);
	s = long_line("a\n", 4095, "\r\n", "b\n", &n);
	fails_at("the CR of a CR LF counts: 4095 bytes, CR, LF is refused", s, n, 2, DM_ELIMIT,
	    "line longer than 4096 bytes");
	free(s);
	s = long_line("a\n", 4094, "\r\n", "b\n", &n);
	r = read_all(s, n, got, sizeof got, &e);
	ok(r == 0 && strcmp(got, "1:a| 3:b|") == 0, "4094 bytes, CR, LF is read");
	free(s);
	s = long_line("a\n", 4095, "", "", &n);
	r = read_all(s, n, got, sizeof got, &e);
	ok(r == 0 && strcmp(got, "1:a|") == 0, "a last line of 4095 bytes without LF is read");
	free(s);
	s = long_line("a\n", 4096, "", "", &n);
	fails_at("a last line of 4096 bytes without LF is refused", s, n, 2, DM_ELIMIT,
	    "line longer than 4096 bytes");
	free(s);
	/* ten megabytes on one line: refused at it, the line before read */
	s = long_line("a\nb\n", 10 << 20, "\n", "c\n", &n);
	fails_at("a line of 10 MB is refused at its line", s, n, 3, DM_ELIMIT, "longer");
	free(s);
}

/*
 * 20000 lines "k I" padded by a comment to lengths scattered over 4 to
 * 4010 bytes, 40 MB in all, so that line ends fall at every offset of
 * the reader's blocks: each is read back as its own number, at its line.
 */
static void
test_many(void)
{
	const long nlines = 20000;
	struct lines l;
	struct dm_err e;
	size_t cap = 0, len = 0, w;
	long i, bad = 0, got = 0;
	char *s = NULL, head[32];
	FILE *f;
	int r;

	for (i = 1; i <= nlines; i++) {
		size_t pad = (size_t)((i * 7919) % 4000);

		w = (size_t)snprintf(head, sizeof head, "k %ld", i);
		if (len + w + pad + 3 > cap) {
			cap = 2 * cap + w + pad + 3 + 4096;
			if ((s = realloc(s, cap)) == NULL)
				exit(1);
		}
		memcpy(s + len, head, w);
		len += w;
		if (pad > 0) {
			s[len++] = ' ';
			s[len++] = '#';
			memset(s + len, 'p', pad);
			len += pad;
		}
		s[len++] = '\n';
	}
	f = fmemopen(s, len, "r");
	if (f == NULL || lines_open(&l, f, "t.dm", &e) < 0)
		exit(1);
	while ((r = lines_next(&l, &e)) == 1) {
		got++;
		if (l.ntok != 2 || strcmp(l.tok[0], "k") != 0 || atol(l.tok[1]) != got ||
		    l.lineno != got) {
			if (bad++ == 0)
				diag("line %ld: %d tokens, \"%s\"", l.lineno, l.ntok, l.tok[0]);
		}
	}
	ok(r == 0 && got == nlines && bad == 0,
	    "20000 lines of 4 to 4010 bytes: each read back with its number (%ld read, %ld wrong)",
	    got, bad);
	lines_close(&l);
	fclose(f);
	free(s);
}

static void
test_most_tokens(void)
{
	struct lines l;
	struct dm_err e;
	char s[4097];
	FILE *f;
	int i, same = 1;

	/* "a a a ... a" of 4095 bytes: 2048 tokens */
	for (i = 0; i < 4095; i++)
		s[i] = i % 2 ? ' ' : 'a';
	s[4095] = '\n';
	f = fmemopen(s, 4096, "r");
	if (f == NULL || lines_open(&l, f, "t.dm", &e) < 0)
		exit(1);
	ok(lines_next(&l, &e) == 1 && l.ntok == 2048, "a line of 2048 one-byte tokens has them all");
	for (i = 0; i < l.ntok; i++)
		if (strcmp(l.tok[i], "a") != 0 || l.toklen[i] != 1)
			same = 0;
	ok(same, "each of the 2048 tokens is \"a\"");
	ok(lines_next(&l, &e) == 0, "and then the end");
	lines_close(&l);
	fclose(f);
}

static void
test_read_error(void)
{
	struct lines l;
	struct dm_err e;
	FILE *f = fopen("/dev/null", "w");	/* reading it fails */

	if (f == NULL || lines_open(&l, f, "w.dm", &e) < 0) {
		ok(0, "read error: cannot set up");
		return;
	}
	memset(&e, 0, sizeof e);
	ok(lines_next(&l, &e) == -1 && e.cls == DM_ESYSTEM && e.line == 1 &&
	    strcmp(e.file, "w.dm") == 0 && strstr(e.msg, "read error") != NULL,
	    "a stream that cannot be read: a system error at line 1 (%s)", e.msg);
	lines_close(&l);
	fclose(f);
}

static void
test_quote(void)
{
	char buf[64], small[10];
	const char *forty = "0123456789012345678901234567890123456789";
	char want[64];

	ok(lines_quote("abc", buf, sizeof buf) == buf && strcmp(buf, "abc") == 0,
	    "quote: a word is itself");
	ok(strcmp(lines_quote("", buf, sizeof buf), "") == 0, "quote: the empty string");
	lines_quote("a b\tc\x01\x7f\xc3\xa9~!", buf, sizeof buf);
	ok(strcmp(buf, "a?b?c????~!") == 0,
	    "quote: space, tab, control, DEL and the bytes of UTF-8 are '?' (got \"%s\")", buf);
	lines_quote(forty, buf, sizeof buf);
	ok(strcmp(buf, forty) == 0, "quote: 40 bytes are kept whole");
	snprintf(want, sizeof want, "%s...", forty);
	lines_quote("0123456789012345678901234567890123456789X", buf, sizeof buf);
	ok(strcmp(buf, want) == 0, "quote: 41 bytes are the first 40 and \"...\" (got \"%s\")", buf);
	memset(small, 'Z', sizeof small);
	lines_quote(forty, small, sizeof small);
	ok(memchr(small, '\0', sizeof small) != NULL && strlen(small) <= sizeof small - 1 &&
	    strlen(small) >= 3 && strcmp(small + strlen(small) - 3, "...") == 0 &&
	    strncmp(small, forty, strlen(small) - 3) == 0,
	    "quote: a 10-byte buffer gets a prefix and \"...\", NUL within it (got \"%.10s\")", small);
}

/* lines_left: what is not yet returned of a regular file, 0 for a stream. */
static void
test_left(void)
{
	static const char text[] = "a b\nc\n\nd e f\n";
	struct lines l;
	struct dm_err e;
	FILE *f = tmpfile();
	size_t left[4];
	int k = 0, r;

	if (f == NULL || fputs(text, f) < 0 || fflush(f) != 0 || fseek(f, 0, SEEK_SET) != 0 ||
	    lines_open(&l, f, "t.dm", &e) < 0) {
		ok(0, "lines_left: no temporary file");
		return;
	}
	left[k++] = lines_left(&l);
	while ((r = lines_next(&l, &e)) > 0 && k < 4)
		left[k++] = lines_left(&l);
	ok(k == 4 && left[0] == 13 && left[1] == 9 && left[2] == 7 && left[3] == 0,
	    "lines_left: 13, 9, 7, 0 bytes of a file left before and after each line (%zu %zu %zu %zu)",
	    left[0], left[1], left[2], left[3]);
	lines_close(&l);
	fclose(f);
	f = fmemopen((void *)text, sizeof text - 1, "r");
	if (f == NULL || lines_open(&l, f, "t.dm", &e) < 0) {
		ok(0, "lines_left: no stream");
		return;
	}
	ok(lines_left(&l) == 0, "lines_left: a stream of unknown size gives 0");
	lines_close(&l);
	fclose(f);
}

int
main(void)
{
	test_tokens();
	test_cr();
	test_nul();
	test_long();
	test_many();
	test_most_tokens();
	test_read_error();
	test_quote();
	test_left();
	return tap_done("test_lines");
}
