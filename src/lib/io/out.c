#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "num.h"
#include "out.h"

#define OUT_BUFSIZE (1 << 16)

/* The file a failed out_close names in its error (see there). */
static char errname[4096];

/* write(2) all of s, retrying short writes; the first failure sticks. */
static void
write_all(struct dm_out *o, const char *s, size_t n)
{
	size_t done = 0;
	ssize_t w;

	if (o->fd < 0)		/* a dry run */
		return;
	while (done < n && !o->failed) {
		w = write(o->fd, s + done, n - done);
		if (w < 0) {
			if (errno == EINTR)
				continue;
			o->failed = 1;
			o->err_no = errno;
		} else
			done += (size_t)w;
	}
}

static void
out_flush(struct dm_out *o)
{

	write_all(o, o->buf, o->len);
	o->len = 0;
}

int
out_open(struct dm_out *o, const char *path, struct dm_err *e)
{
	memset(o, 0, sizeof *o);
	o->cap = OUT_BUFSIZE;
	if ((o->buf = malloc(o->cap)) == NULL)
		return dm_errc(e, DM_ENOMEM, path ? path : "<stdout>", 0, "out of memory");
	if (path == NULL || strcmp(path, "-") == 0) {
		o->fd = STDOUT_FILENO;
		return 0;
	}
	if ((o->path = strdup(path)) == NULL ||
	    (o->tmp = malloc(strlen(path) + 16)) == NULL)
		goto nomem;
	sprintf(o->tmp, "%s.tmpXXXXXX", path);
	if ((o->fd = mkstemp(o->tmp)) < 0) {
		int saved = errno;
		dm_errc(e, DM_ESYSTEM, path, 0, "cannot create temporary file: %s",
		    strerror(saved));
		free(o->tmp);
		o->tmp = NULL;
		free(o->path);
		free(o->buf);
		return -1;
	}
	/* mkstemp makes 0600; a replaced file gets the usual 0666 & ~umask */
	{
		mode_t um = umask(0);
		umask(um);
		fchmod(o->fd, 0666 & ~um);
	}
	return 0;
nomem:
	free(o->path);
	free(o->buf);
	return dm_errc(e, DM_ENOMEM, path, 0, "out of memory");
}

int
out_open_dry(struct dm_out *o, struct dm_err *e)
{
	memset(o, 0, sizeof *o);
	o->fd = -1;
	o->cap = 4096;
	if ((o->buf = malloc(o->cap)) == NULL)
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory");
	return 0;
}

int
out_close(struct dm_out *o, int commit, struct dm_err *e)
{
	const char *name = o->path ? o->path : "<stdout>";
	int rc = 0;

	if (commit)
		out_flush(o);
	if (o->tmp) {
		if (close(o->fd) < 0 && !o->failed) {
			o->failed = 1;
			o->err_no = errno;
		}
		if (commit && !o->failed && rename(o->tmp, o->path) < 0) {
			o->failed = 1;
			o->err_no = errno;
		}
		if (!commit || o->failed)
			unlink(o->tmp);
	}
	/* the error outlives o->path, freed below: it names a copy */
	if (commit && o->failed) {
		snprintf(errname, sizeof errname, "%s", name);
		name = errname;
	}
	if (commit && o->failed && o->err_no == EDOM)
		rc = dm_errc(e, DM_ENUMERIC, name, 0,
		    "a computed number is not finite (an overflow?): output stopped there");
	else if (commit && o->failed)
		rc = dm_errc(e, DM_ESYSTEM, name, 0, "write error: %s", strerror(o->err_no));
	free(o->buf);
	free(o->tmp);
	free(o->path);
	memset(o, 0, sizeof *o);
	return rc;
}

void
out_bytes(struct dm_out *o, const char *s, size_t n)
{
	if (o->len + n > o->cap) {
		out_flush(o);
		if (n > o->cap) {
			write_all(o, s, n);
			return;
		}
	}
	memcpy(o->buf + o->len, s, n);
	o->len += n;
}

void
out_str(struct dm_out *o, const char *s)
{
	out_bytes(o, s, strlen(s));
}

void
out_char(struct dm_out *o, int c)
{
	if (o->len == o->cap)
		out_flush(o);
	o->buf[o->len++] = (char)c;
}

void
out_num(struct dm_out *o, double x)
{
	/*
	 * dm(5) has no nan or inf: a computation that overflowed must not
	 * pass for output.  The run fails (out_close reports it) and nothing
	 * more is written.
	 */
	if (!isfinite(x)) {
		if (!o->failed) {
			o->failed = 1;
			o->err_no = EDOM;
		}
		return;
	}
	if (o->fd < 0)
		return;
	if (o->cap - o->len < NUM_MAXLEN + 1)
		out_flush(o);
	o->len += (size_t)num_format(o->buf + o->len, x);
}

void
out_long(struct dm_out *o, long v)
{
	char tmp[24];
	int n = snprintf(tmp, sizeof tmp, "%ld", v);

	out_bytes(o, tmp, (size_t)n);
}

void
out_nums(struct dm_out *o, const double *x, int n)
{
	int i;

	for (i = 0; i < n; i++) {
		if (i)
			out_char(o, ' ');
		out_num(o, x[i]);
	}
}
