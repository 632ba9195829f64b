/*
 * files.h - what the unit tests of the readers and writers share: a
 * file's bytes and a document read from a string.  Header-only (static
 * functions, as tap.h).
 */
#ifndef DM_TEST_FILES_H
#define DM_TEST_FILES_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "format.h"
#include "tap.h"

/*
 * The bytes of the file at path, NUL-terminated (malloc'd), their number
 * in *len; NULL when it cannot be read.
 */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static char *
slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	char *s;
	long n;

	if (f == NULL)
		return NULL;
	if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0) {
		fclose(f);
		return NULL;
	}
	rewind(f);
	s = malloc((size_t)n + 1);
	if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
		free(s);
		s = NULL;
	}
	if (s)
		s[n] = '\0';
	fclose(f);
	*len = (size_t)n;
	return s;
}

/*
 * Read a document from text, named "t.dm" in its diagnostics: dm_read's
 * result (-2 when the string cannot be opened as a stream).  A failure is
 * printed as a TAP comment unless e is given (the caller looks at it).
 */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static int
doc_of_text(const char *text, struct dm_doc *doc, struct dm_err *e)
{
	struct dm_err mine;
	FILE *f = fmemopen((void *)text, strlen(text), "r");
	int rc;

	if (f == NULL)
		return -2;
	rc = dm_read(f, "t.dm", doc, e ? e : &mine);
	fclose(f);
	if (rc < 0 && e == NULL)
		diag("%s:%ld: %s", mine.file, mine.line, mine.msg);
	return rc;
}

#endif
