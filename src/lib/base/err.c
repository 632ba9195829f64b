/*
 * err.c - filling a struct dm_err: the library's only way to fail.
 */
#include <stdarg.h>
#include <stdio.h>

#include "err.h"

static int
fill(struct dm_err *e, enum dm_errclass cls, const char *file, long line,
    const char *fmt, va_list ap)
{
	if (e == NULL)
		return -1;
	e->cls = cls;
	e->file = file;
	e->line = line;
	vsnprintf(e->msg, sizeof e->msg, fmt, ap);
	return -1;
}

int
dm_errf(struct dm_err *e, const char *file, long line, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	fill(e, DM_EINPUT, file, line, fmt, ap);
	va_end(ap);
	return -1;
}

int
dm_errc(struct dm_err *e, enum dm_errclass cls, const char *file, long line,
    const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	fill(e, cls, file, line, fmt, ap);
	va_end(ap);
	return -1;
}

const char *
dm_errclass_name(enum dm_errclass cls)
{
	static const char *const name[] = {
		"input", "memory", "limit", "numeric", "system"
	};

	return (unsigned)cls < sizeof name / sizeof name[0] ? name[cls] : "unknown";
}
