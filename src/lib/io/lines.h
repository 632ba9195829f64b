/*
 * lines.h - splitting an input stream into lines and tokens.
 *
 * Input is read in large blocks and each line is split in place (no copy,
 * no allocation per line).  The lexical rules are those of dm(5): '#'
 * starts a comment, tokens are separated by spaces or tabs, a CR before
 * the LF is dropped, a UTF-8 byte-order mark at the start of the first
 * line is skipped, lines are at most DM_MAXLINE bytes and hold no NUL.
 */
#ifndef DM_LINES_H
#define DM_LINES_H

#include <stdio.h>

#include "dmlimits.h"
#include "err.h"

#define LINES_MAXTOK (DM_MAXLINE / 2 + 1)

struct lines {
	FILE *f;
	const char *name;
	char *buf;
	size_t cap, start, end;	/* unread bytes are buf[start..end) */
	int eof;
	long lineno;		/* number of the line last returned */
	long blank;		/* lines of only spaces and tabs skipped before it */
	char *tok[LINES_MAXTOK];	/* tokens of that line, NUL-terminated */
	size_t toklen[LINES_MAXTOK];
	int ntok;
	int nohash;		/* set after lines_open: '#' is text, not a comment */
};

int lines_open(struct lines *l, FILE *f, const char *name, struct dm_err *e);
/*
 * The same for a stream whose first len bytes (at most LINES_MAXHEAD) were
 * already read from f, into head, by a reader that looked at them first
 * (dmsvg telling an OBJ mesh from a dm(5) stream): they are read as if
 * still in f.  O(len).
 */
#define LINES_MAXHEAD (1 << 16)
int lines_open_head(struct lines *l, FILE *f, const char *name, const char *head,
    size_t len, struct dm_err *e);
void lines_close(struct lines *l);

/*
 * Advance to the next line that has a token.  Returns 1 with l->tok and
 * l->ntok set, 0 at the end of the input, -1 on an error (over-long line,
 * NUL byte, read error).  l->blank counts the blank lines passed on the
 * way (a comment line is not blank), which separate point sets in the
 * column files.
 */
int lines_next(struct lines *l, struct dm_err *e);

/*
 * The bytes of a regular file not yet returned as lines (the rest of the
 * file and what is buffered), an upper bound however the file is read
 * on; 0 when that is not known (a pipe, a terminal).  O(1) system calls.
 */
size_t lines_left(const struct lines *l);

/* Copy s for a diagnostic: at most 40 bytes, non-printable bytes as '?'. */
const char *lines_quote(const char *s, char *buf, size_t size);

#endif
