/*
 * test_err.c - error values: dm_errf and dm_errc fill what they say, a
 * NULL error is allowed, a long message is cut, and the library's
 * failures carry the class their kind of failure has (input, memory,
 * limit, numeric, system), so callers can act on the class, not the words.
 */
#include <stdio.h>
#include <string.h>

#include "doc.h"
#include "err.h"
#include "format.h"
#include "out.h"
#include "revolve.h"
#include "tap.h"

/* Read text as a dm(5) stream named "t.dm"; the class of the failure, or -1. */
static int
read_class(const char *text, struct dm_err *e)
{
	struct dm_doc doc;
	FILE *f = fmemopen((void *)text, strlen(text), "r");
	int rc;

	if (f == NULL)
		abort();
	memset(e, 0, sizeof *e);
	e->cls = (enum dm_errclass)-1;
	rc = dm_read(f, "t.dm", &doc, e);
	fclose(f);
	if (rc == 0) {
		dm_doc_free(&doc);
		return -1;
	}
	return (int)e->cls;
}

int
main(void)
{
	struct dm_err e;
	struct dm_doc doc, out;
	struct dm_out o;
	char text[1024], big[600];
	struct revolve_opts ro = {{0, 0, 0}, {0, 1, 0}, 360};

	ok(dm_errf(&e, "f", 3, "x %d", 7) == -1 && e.cls == DM_EINPUT &&
	    strcmp(e.file, "f") == 0 && e.line == 3 && strcmp(e.msg, "x 7") == 0,
	    "dm_errf: input class, file, line, message");
	ok(dm_errc(&e, DM_ENUMERIC, NULL, 0, "y") == -1 && e.cls == DM_ENUMERIC &&
	    e.file == NULL && strcmp(e.msg, "y") == 0, "dm_errc: the class given");
	ok(dm_errf(NULL, "f", 1, "z") == -1 && dm_errc(NULL, DM_ENOMEM, "f", 1, "z") == -1,
	    "a NULL error is allowed");
	memset(big, 'a', sizeof big - 1);
	big[sizeof big - 1] = '\0';
	dm_errf(&e, NULL, 0, "%s", big);
	ok(strlen(e.msg) == sizeof e.msg - 1, "a long message is cut to %zu bytes", sizeof e.msg - 1);
	ok(strcmp(dm_errclass_name(DM_EINPUT), "input") == 0 &&
	    strcmp(dm_errclass_name(DM_ENOMEM), "memory") == 0 &&
	    strcmp(dm_errclass_name(DM_ELIMIT), "limit") == 0 &&
	    strcmp(dm_errclass_name(DM_ENUMERIC), "numeric") == 0 &&
	    strcmp(dm_errclass_name(DM_ESYSTEM), "system") == 0 &&
	    strcmp(dm_errclass_name((enum dm_errclass)99), "unknown") == 0, "class names");

	ok(read_class("curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\n", &e) == -1,
	    "a good stream reads");
	ok(read_class("curve\nfrobnicate 1\n", &e) == DM_EINPUT && e.line == 2,
	    "unknown keyword: input, at its line (%s)", e.msg);
	ok(read_class("curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\npoint 2 0 0 0\n", &e) == DM_EINPUT,
	    "parameter outside the domain: input (%s)", e.msg);
	snprintf(text, sizeof text, "curve %0*d\n", 201, 0);
	ok(read_class(text, &e) == DM_ELIMIT, "name over the limit: limit (%s)", e.msg);
	ok(read_class("surface\nsize 100000 100000\n", &e) == DM_ELIMIT,
	    "net over the limit: limit (%s)", e.msg);
	ok(dm_read_path("/nonexistent/dir/x.dm", &doc, &e) < 0 && e.cls == DM_ESYSTEM,
	    "a file that cannot be opened: system (%s)", e.msg);
	ok(out_open(&o, "/nonexistent/dir/x.dm", &e) < 0 && e.cls == DM_ESYSTEM,
	    "an output that cannot be created: system (%s)", e.msg);

	/* a profile point near the largest double swept about an axis far off */
	{
		const char *s = "curve\ndegree 1\ncp 1e308 0 0\ncp 1.7e308 0 0\nend\n";
		FILE *f = fmemopen((void *)s, strlen(s), "r");
		int rc;

		if (f == NULL || dm_read(f, "t.dm", &doc, &e) < 0)
			abort();
		fclose(f);
		ro.o[0] = -1.7e308;
		rc = revolve_doc(&doc, &ro, &out, &e);
		ok(rc < 0 && e.cls == DM_ENUMERIC && e.line == 1,
		    "a swept net that overflows: numeric, at the curve (%s)", e.msg);
		if (rc == 0)
			dm_doc_free(&out);
		dm_doc_free(&doc);
	}
	return tap_done("test_err");
}
