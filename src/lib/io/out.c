/*
 * out.c - buffered output to standard output or to -o FILE: a regular
 * file replaced by rename once the run has succeeded, a FIFO or a device
 * written in place from a spooled copy then.
 */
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

/*
 * The file that writing to path writes: path with the symbolic links of
 * its last component followed, as open(2) would, but also through a
 * dangling link (the file it names is made).  0 with *dest allocated, or
 * -1 with errno set (ENOMEM, ELOOP).
 */
static int
follow(const char *path, char **dest)
{
	char link[4096], *p, *q;
	const char *slash;
	struct stat st;
	ssize_t n;
	int hops;

	if ((p = strdup(path)) == NULL)
		return -1;
	for (hops = 0; hops <= 40; hops++) {
		if (lstat(p, &st) < 0 || !S_ISLNK(st.st_mode) ||
		    (n = readlink(p, link, sizeof link - 1)) < 0) {
			*dest = p;	/* what is not a link is for open and rename to judge */
			return 0;
		}
		link[n] = '\0';
		/* a relative link is relative to the directory holding it */
		slash = strrchr(p, '/');
		if (link[0] == '/' || slash == NULL)
			q = strdup(link);
		else if ((q = malloc((size_t)(slash - p) + (size_t)n + 2)) != NULL)
			sprintf(q, "%.*s/%s", (int)(slash - p), p, link);
		free(p);
		if ((p = q) == NULL)
			return -1;
	}
	free(p);
	errno = ELOOP;
	return -1;
}

/*
 * Where a FIFO's or a device's output waits for the end of the run: a
 * file in $TMPDIR (or /tmp), unlinked at once, so that nothing is left
 * whatever ends the run.  The descriptor, or -1 with errno set.
 */
static int
spool_open(void)
{
	const char *dir = getenv("TMPDIR");
	char name[4096];
	int fd;

	if (dir == NULL || *dir == '\0')
		dir = "/tmp";
	if (snprintf(name, sizeof name, "%s/dm.XXXXXX", dir) >= (int)sizeof name) {
		errno = ENAMETOOLONG;
		return -1;
	}
	if ((fd = mkstemp(name)) >= 0)
		unlink(name);
	return fd;
}

/* Copy the finished spool into o->dest, written in place; the first failure sticks. */
static void
spool_copy(struct dm_out *o)
{
	int spool = o->fd;
	ssize_t n;

	if (lseek(spool, 0, SEEK_SET) < 0 || (o->fd = open(o->dest, O_WRONLY)) < 0) {
		o->failed = 1;
		o->err_no = errno;
		o->fd = spool;
		return;
	}
	while (!o->failed && (n = read(spool, o->buf, o->cap)) != 0) {
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0) {
			o->failed = 1;
			o->err_no = errno;
		} else
			write_all(o, o->buf, (size_t)n);
	}
	if (close(o->fd) < 0 && !o->failed) {
		o->failed = 1;
		o->err_no = errno;
	}
	o->fd = spool;
}

int
out_open(struct dm_out *o, const char *path, struct dm_err *e)
{
	struct stat st;
	int saved, exists;

	memset(o, 0, sizeof *o);
	o->cap = OUT_BUFSIZE;
	if ((o->buf = malloc(o->cap)) == NULL)
		return dm_errc(e, DM_ENOMEM, path ? path : "<stdout>", 0, "out of memory");
	if (path == NULL || strcmp(path, "-") == 0) {
		o->fd = STDOUT_FILENO;
		return 0;
	}
	if ((o->path = strdup(path)) == NULL)
		goto nomem;
	/*
	 * Renaming over a FIFO or a device would put a file in its place:
	 * those are written in place, through path itself, which open
	 * follows as the kernel does (/dev/stdout and /proc's links name no
	 * file that readlink could give).  A directory stays with rename,
	 * which refuses it.
	 */
	if ((exists = stat(path, &st) == 0) && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
		o->spool = 1;
		if ((o->dest = strdup(path)) == NULL)
			goto nomem;
		if ((o->fd = spool_open()) < 0) {
			saved = errno;
			dm_errc(e, DM_ESYSTEM, path, 0, "cannot create temporary file: %s",
			    strerror(saved));
			goto fail;
		}
		return 0;
	}
	if (follow(path, &o->dest) < 0) {
		if (errno == ENOMEM)
			goto nomem;
		saved = errno;
		dm_errc(e, DM_ESYSTEM, path, 0, "%s", strerror(saved));
		goto fail;
	}
	if ((o->tmp = malloc(strlen(o->dest) + 16)) == NULL)
		goto nomem;
	sprintf(o->tmp, "%s.tmpXXXXXX", o->dest);
	if ((o->fd = mkstemp(o->tmp)) < 0) {
		saved = errno;
		dm_errc(e, DM_ESYSTEM, path, 0, "cannot create temporary file: %s",
		    strerror(saved));
		goto fail;
	}
	if (exists && S_ISREG(st.st_mode)) {
		/*
		 * The replacement keeps what the replaced file had: its owner
		 * and group where we may give them (root; else the file
		 * becomes ours), then its mode, after fchown, which may
		 * clear set-id bits.
		 */
		if (fchown(o->fd, st.st_uid, st.st_gid) < 0 &&
		    fchown(o->fd, (uid_t)-1, st.st_gid) < 0) {
			/* not ours to give: the usual owner and group */
		}
		fchmod(o->fd, st.st_mode & 07777);
	} else {
		/* mkstemp makes 0600; a new file gets the usual 0666 & ~umask */
		mode_t um = umask(0);
		umask(um);
		fchmod(o->fd, 0666 & ~um);
	}
	return 0;
nomem:
	dm_errc(e, DM_ENOMEM, path, 0, "out of memory");
fail:
	free(o->tmp);
	free(o->dest);
	free(o->path);
	free(o->buf);
	memset(o, 0, sizeof *o);
	return -1;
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
	if (o->spool) {
		if (commit && !o->failed)
			spool_copy(o);
		close(o->fd);
	} else if (o->tmp) {
		if (close(o->fd) < 0 && !o->failed) {
			o->failed = 1;
			o->err_no = errno;
		}
		if (commit && !o->failed && rename(o->tmp, o->dest) < 0) {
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
	free(o->dest);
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
	char tmp[NUM_MAXLONG];

	out_bytes(o, tmp, (size_t)num_format_long(tmp, v));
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
