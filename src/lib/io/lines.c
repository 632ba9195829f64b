/*
 * lines.c - the lexical layer of dm(5) and of the column files: input read
 * in blocks, each line split in place into tokens, comments dropped, and
 * the first line that breaks a rule (too long, a NUL byte) reported.
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "lines.h"

#define LINES_BLOCK (1 << 16)

int
lines_open(struct lines *l, FILE *f, const char *name, struct dm_err *e)
{
	memset(l, 0, sizeof *l);
	l->f = f;
	l->name = name;
	/* room for one block beyond a maximal partial line */
	l->cap = LINES_BLOCK + DM_MAXLINE + 1;
	if ((l->buf = malloc(l->cap)) == NULL)
		return dm_errc(e, DM_ENOMEM, name, 0, "out of memory");
	return 0;
}

int
lines_open_head(struct lines *l, FILE *f, const char *name, const char *head,
    size_t len, struct dm_err *e)
{
	/* LINES_MAXHEAD leaves fill() room for a whole line beyond it */
	if (len > LINES_MAXHEAD)
		return dm_errc(e, DM_ELIMIT, name, 0, "a head of more than %d bytes",
		    LINES_MAXHEAD);
	if (lines_open(l, f, name, e) < 0)
		return -1;
	if (len > 0)
		memcpy(l->buf, head, len);
	l->end = len;
	return 0;
}

void
lines_close(struct lines *l)
{
	free(l->buf);
	l->buf = NULL;
}

/* Read another block behind the unread bytes; 0 at end of input. */
static int
fill(struct lines *l, struct dm_err *e)
{
	size_t n;

	if (l->eof)
		return 0;
	if (l->start > 0) {
		memmove(l->buf, l->buf + l->start, l->end - l->start);
		l->end -= l->start;
		l->start = 0;
	}
	n = fread(l->buf + l->end, 1, l->cap - l->end - 1, l->f);
	if (n == 0) {
		if (ferror(l->f))
			return dm_errc(e, DM_ESYSTEM, l->name, l->lineno + 1, "read error: %s",
			    strerror(errno));
		l->eof = 1;
		return 0;
	}
	l->end += n;
	return 1;
}

/*
 * What each byte is to the tokenizer: text, a separator, the start of a
 * comment, the end of the line; with '#' as text when l->nohash.
 */
enum { C_TEXT, C_SPACE, C_HASH, C_END };
static const unsigned char CLASS_HASH[256] = {
	['\0'] = C_END, ['\t'] = C_SPACE, [' '] = C_SPACE, ['#'] = C_HASH
};
static const unsigned char CLASS_NOHASH[256] = {
	['\0'] = C_END, ['\t'] = C_SPACE, [' '] = C_SPACE
};

/*
 * Split the line s..end (a NUL at end, no LF) into tokens; drop a
 * comment.  One look at each byte, the check for a NUL byte inside the
 * line among them: -1 when there is one (in a comment too), else 0.
 */
static int
tokenize(struct lines *l, char *s, const char *end)
{
	const unsigned char *cls = l->nohash ? CLASS_NOHASH : CLASS_HASH;
	int k;

	l->ntok = 0;
	for (;;) {
		while ((k = cls[(unsigned char)*s]) == C_SPACE)
			s++;
		if (k == C_END)
			return s == end ? 0 : -1;
		if (k == C_HASH)
			return memchr(s, '\0', (size_t)(end - s)) != NULL ? -1 : 0;
		l->tok[l->ntok] = s;
		while ((k = cls[(unsigned char)*s]) == C_TEXT)
			s++;
		l->toklen[l->ntok] = (size_t)(s - l->tok[l->ntok]);
		l->ntok++;
		if (k == C_HASH) {
			*s = '\0';
			return memchr(s + 1, '\0', (size_t)(end - s - 1)) != NULL ? -1 : 0;
		}
		if (k == C_END)
			return s == end ? 0 : -1;
		*s++ = '\0';
	}
}

int
lines_next(struct lines *l, struct dm_err *e)
{
	char *line, *nl;
	size_t len;
	int r;

	l->blank = 0;
	do {
		for (;;) {
			nl = memchr(l->buf + l->start, '\n', l->end - l->start);
			if (nl != NULL || l->end - l->start >= DM_MAXLINE)
				break;
			if ((r = fill(l, e)) < 0)
				return -1;
			if (r == 0)
				break;
		}
		line = l->buf + l->start;
		if (nl == NULL) {
			if (l->end - l->start >= DM_MAXLINE)
				return dm_errc(e, DM_ELIMIT, l->name, l->lineno + 1,
				    "line longer than %d bytes", DM_MAXLINE);
			if (l->end == l->start)
				return 0;
			/* a last line without LF */
			nl = l->buf + l->end;
		}
		len = (size_t)(nl - line);
		if (len + 1 > DM_MAXLINE)
			return dm_errc(e, DM_ELIMIT, l->name, l->lineno + 1,
			    "line longer than %d bytes", DM_MAXLINE);
		l->start += len + (nl < l->buf + l->end);
		l->lineno++;
		/* a CR before the LF and a byte-order mark are not NUL bytes */
		if (len > 0 && line[len - 1] == '\r')
			len--;
		/* a UTF-8 byte-order mark, as Windows editors write it: once, first */
		if (l->lineno == 1 && len >= 3 && memcmp(line, "\357\273\277", 3) == 0) {
			line += 3;
			len -= 3;
		}
		line[len] = '\0';
		if (tokenize(l, line, line + len) < 0)
			return dm_errf(e, l->name, l->lineno, "NUL byte in line");
		if (l->ntok == 0 && strspn(line, " \t") == len)
			l->blank++;
	} while (l->ntok == 0);
	return 1;
}

size_t
lines_left(const struct lines *l)
{
	struct stat st;
	off_t at;

	if (l->f == NULL || fstat(fileno(l->f), &st) < 0 || !S_ISREG(st.st_mode) ||
	    (at = ftello(l->f)) < 0 || st.st_size < at)
		return 0;
	return (size_t)(st.st_size - at) + (l->end - l->start);
}

const char *
lines_quote(const char *s, char *buf, size_t size)
{
	size_t i;

	for (i = 0; s[i] != '\0' && i + 4 < size && i < 40; i++)
		buf[i] = (s[i] > ' ' && s[i] < 127) ? s[i] : '?';
	if (s[i] != '\0' && i + 4 <= size) {
		memcpy(buf + i, "...", 3);
		i += 3;
	}
	buf[i] = '\0';
	return buf;
}
