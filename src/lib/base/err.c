#include <stdarg.h>
#include <stdio.h>

#include "err.h"

int
dm_errf(struct dm_err *e, const char *file, long line, const char *fmt, ...)
{
	va_list ap;

	if (e == NULL)
		return -1;
	e->file = file;
	e->line = line;
	va_start(ap, fmt);
	vsnprintf(e->msg, sizeof e->msg, fmt, ap);
	va_end(ap);
	return -1;
}
