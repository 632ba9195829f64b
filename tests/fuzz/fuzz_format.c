/*
 * fuzz_format - libFuzzer harness for the dm format reader (dm(5)).
 *
 * Each input is read with dm_read from a memory stream.  When it reads,
 * the document is written with the writers, and the written text must
 * read back and write again to the same bytes (dm(5): writers print every
 * number so that it reads back to the same double).  A document the reader
 * accepts but whose own output it rejects, or that changes on a second
 * round, is reported as a crash, as are the sanitizers' findings.
 */
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "format.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

static char dir[64], path1[96], path2[96];

/* Remove the scratch files when libFuzzer exits. */
static void
cleanup(void)
{
	unlink(path1);
	unlink(path2);
	rmdir(dir);
}

int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	snprintf(dir, sizeof dir, "%s/dmfuzz.%ld",
	    access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp", (long)getpid());
	if (mkdir(dir, 0700) < 0 && access(dir, W_OK) < 0) {
		perror(dir);
		abort();
	}
	atexit(cleanup);
	snprintf(path1, sizeof path1, "%s/a.dm", dir);
	snprintf(path2, sizeof path2, "%s/b.dm", dir);
	return 0;
}

static int
write_doc(const struct dm_doc *doc, const char *path)
{
	struct dm_out o;
	struct dm_err e;
	int i, k;

	if (out_open(&o, path, &e) < 0)
		return -1;
	dm_write_header(&o);
	for (k = 0; k < doc->nloose; k++)
		dm_write_record(&o, &doc->loose[k]);
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];
		if (ob->kind == DM_OBJ_CURVE)
			dm_write_curve(&o, &ob->curve);
		else
			dm_write_surface(&o, &ob->surface);
		for (k = 0; k < ob->nrec; k++)
			dm_write_record(&o, &ob->rec[k]);
		if (ob->stiff)
			dm_write_stiffness(&o, ob->stiff);
	}
	return out_close(&o, 1, &e);
}

/* The whole of path, malloc'd; NULL on failure. */
static char *
slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "r");
	char *s = NULL;
	long n;

	if (f == NULL)
		return NULL;
	if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 &&
	    fseek(f, 0, SEEK_SET) == 0 && (s = malloc((size_t)n + 1)) != NULL &&
	    fread(s, 1, (size_t)n, f) != (size_t)n) {
		free(s);
		s = NULL;
	} else
		*len = (size_t)n;
	fclose(f);
	return s;
}

int
LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	struct dm_doc doc, again;
	struct dm_err e;
	char *a, *b;
	size_t alen = 0, blen = 0;
	FILE *f;

	/* glibc's fmemopen refuses a zero size; an empty input is a file too */
	f = size ? fmemopen((void *)data, size, "r") : fopen("/dev/null", "r");
	if (f == NULL)
		abort();
	if (dm_read(f, "<fuzz>", &doc, &e) < 0) {
		fclose(f);
		/* a diagnostic always names the input and says something */
		if (e.file == NULL || e.msg[0] == '\0' || strchr(e.msg, '\n'))
			abort();
		return 0;
	}
	fclose(f);
	if (write_doc(&doc, path1) < 0)
		abort();
	dm_doc_free(&doc);
	if (dm_read_path(path1, &again, &e) < 0) {
		fprintf(stderr, "fuzz_format: own output rejected: %s:%ld: %s\n",
		    e.file, e.line, e.msg);
		abort();
	}
	if (write_doc(&again, path2) < 0)
		abort();
	dm_doc_free(&again);
	a = slurp(path1, &alen);
	b = slurp(path2, &blen);
	if (a == NULL || b == NULL || alen != blen || memcmp(a, b, alen) != 0) {
		fprintf(stderr, "fuzz_format: second round trip differs\n");
		abort();
	}
	free(a);
	free(b);
	return 0;
}
