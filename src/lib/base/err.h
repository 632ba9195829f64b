/*
 * err.h - error values returned by the library.
 *
 * Library code never prints or exits (the tools alone do): a function that
 * can fail fills a struct dm_err and returns -1; the tool reports it as
 * "PROG: FILE:LINE: message" and exits 1.  The class says what kind of
 * failure it was, for callers (and tests) that act on the kind rather than
 * on the words.
 */
#ifndef DM_ERR_H
#define DM_ERR_H

enum dm_errclass {
	DM_EINPUT,		/* the input is not what dm(5) or the option allows */
	DM_ENOMEM,		/* memory ran out */
	DM_ELIMIT,		/* beyond a documented limit (dmlimits.h, a format's) */
	DM_ENUMERIC,		/* the numbers cannot be computed accurately, or overflow */
	DM_ESYSTEM		/* a file could not be opened, read or written */
};

struct dm_err {
	enum dm_errclass cls;
	const char *file;	/* input name, "<stdin>" for standard input */
	long line;		/* 1-based line, 0 when no line applies */
	char msg[256];		/* lower case, no period */
};

/*
 * Fill e (which may be NULL) with class DM_EINPUT and return -1, so
 * "return dm_errf(...)" reads.  The message is cut at 255 bytes.
 */
int dm_errf(struct dm_err *e, const char *file, long line, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 4, 5)))
#endif
	;

/* The same with the class given. */
int dm_errc(struct dm_err *e, enum dm_errclass cls, const char *file, long line,
    const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 5, 6)))
#endif
	;

/* The name of a class, for messages and tests: "input", "memory", ... */
const char *dm_errclass_name(enum dm_errclass cls);

#endif
