/*
 * err.h - error values returned by the library.
 *
 * Library code never prints or exits (see the design card): a function that
 * can fail fills a struct dm_err and returns -1; the tool reports it as
 * "PROG: FILE:LINE: message" and exits 1.
 */
#ifndef DM_ERR_H
#define DM_ERR_H

struct dm_err {
	const char *file;	/* input name, "<stdin>" for standard input */
	long line;		/* 1-based line, 0 when no line applies */
	char msg[256];		/* lower case, no period */
};

/* Fill e (which may be NULL) and return -1, so "return dm_errf(...)" reads. */
int dm_errf(struct dm_err *e, const char *file, long line, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 4, 5)))
#endif
	;

#endif
