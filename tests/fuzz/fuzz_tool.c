/*
 * fuzz_tool - libFuzzer driver for a whole tool: read, compute, write.
 *
 * The tool's source is compiled with -Dmain=tool_main and linked with this
 * driver (tests/fuzz/build).  The first byte of an input picks one of the
 * tool's option sets (tests/fuzz/TOOL.args, one set a line; @OUT@ is a
 * scratch output path, @IN@ the input file; without @IN@ the input comes
 * on standard input); the remaining bytes are the input file.  A tool that
 * reads several files (dmwarp: the OBJ on standard input, a rest and a
 * pose file, memberships) names them @IN2@ and @IN3@ besides @IN@ or
 * standard input: in such a set the bytes are cut at each line "%%" into
 * the first file (@IN@ or standard input), the second and the third (a
 * file the cuts leave out is empty).
 *
 * Tools end with exit(): the link wraps exit (-Wl,--wrap=exit) so that a
 * call during tool_main jumps back here.  An exiting process leaves its
 * memory to the system, so the link also wraps malloc, calloc, realloc,
 * strdup and free to keep a table of the tool's live blocks: after an
 * exit() they are freed (not a leak), after a normal return from main
 * every block must have been freed already (else: a leak, reported and
 * aborted on, so libFuzzer keeps the input).
 *
 * During tool_main its standard output and standard error go to scratch
 * files (sanitizer reports to the real standard error), and the driver
 * checks what dm(5) promises of a failing tool: exit status 1 comes with
 * exactly one diagnostic line "TOOL: ..." and nothing on standard output,
 * and an -o FILE is not created.  A breach aborts, so libFuzzer keeps the
 * input.
 */
#include <fcntl.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef TOOL
#error "compile with -DTOOL=\"dmNAME\""
#endif
#ifndef ARGS
#error "compile with -DARGS=\"path/to/TOOL.args\""
#endif

int tool_main(int argc, char **argv);
int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

extern int optind;

/* The tool's option sets. */
#define MAXSETS 64
#define MAXARGS 32
static char *sets[MAXSETS][MAXARGS + 1];
#define MAXPARTS 3
static int nargs[MAXSETS], usestdin[MAXSETS], nparts[MAXSETS], nsets;
static char dir[64], inpath[MAXPARTS][96], outpath[96], stdoutpath[96], stderrpath[96];

/* exit() inside the tool */
static jmp_buf back;
static _Thread_local int in_tool;
static int exit_status;
static int outfd, errfd;		/* the tool's stdout and stderr */
void __sanitizer_set_report_fd(void *fd);
void __real_exit(int);
void __wrap_exit(int);

/* The tool's live blocks: open addressing, pointers hashed. */
#define TABSIZE (1u << 16)
static void *live[TABSIZE];
static size_t nlive;
static int dirty;		/* some slot was used since the last clear */
static void *const TOMB = (void *)&nlive;

void *__real_malloc(size_t);
void *__real_calloc(size_t, size_t);
void *__real_realloc(void *, size_t);
char *__real_strdup(const char *);
void __real_free(void *);

static size_t
slot(const void *p)
{
	uintptr_t h = (uintptr_t)p;

	h ^= h >> 17;
	h *= 0x9e3779b97f4a7c15u;
	return (size_t)(h >> 11) & (TABSIZE - 1);
}

static void
track(void *p)
{
	size_t i;

	if (p == NULL || !in_tool)
		return;
	if (nlive >= TABSIZE / 2) {
		fprintf(stderr, "fuzz_tool: more than %u live blocks\n", TABSIZE / 2);
		abort();
	}
	for (i = slot(p); live[i] != NULL && live[i] != TOMB; i = (i + 1) & (TABSIZE - 1))
		;
	live[i] = p;
	nlive++;
	dirty = 1;
}

static void
untrack(void *p)
{
	size_t i;

	if (p == NULL || nlive == 0 || !in_tool)
		return;
	for (i = slot(p); live[i] != NULL; i = (i + 1) & (TABSIZE - 1))
		if (live[i] == p) {
			live[i] = TOMB;
			nlive--;
			return;
		}
}

void *
__wrap_malloc(size_t n)
{
	void *p = __real_malloc(n);

	track(p);
	return p;
}

void *
__wrap_calloc(size_t n, size_t m)
{
	void *p = __real_calloc(n, m);

	track(p);
	return p;
}

void *
__wrap_realloc(void *q, size_t n)
{
	void *p = __real_realloc(q, n);

	if (p != NULL || n == 0)
		untrack(q);
	track(p);
	return p;
}

char *
__wrap_strdup(const char *s)
{
	char *p = __real_strdup(s);

	track(p);
	return p;
}

void
__wrap_free(void *p)
{
	untrack(p);
	__real_free(p);
}

void
__wrap_exit(int status)
{
	if (in_tool) {
		in_tool = 0;
		exit_status = status;
		longjmp(back, 1);
	}
	__real_exit(status);
}

static void
free_live(void)
{
	size_t i;

	if (!dirty)
		return;
	dirty = 0;
	for (i = 0; i < TABSIZE; i++) {
		if (live[i] != NULL && live[i] != TOMB)
			__real_free(live[i]);
		live[i] = NULL;
	}
	nlive = 0;
}

static void
restore(int saved_out, int saved_err)
{
	fflush(stdout);
	fflush(stderr);
	clearerr(stdout);
	clearerr(stderr);
	if (dup2(saved_out, STDOUT_FILENO) < 0 || dup2(saved_err, STDERR_FILENO) < 0)
		abort();
	close(saved_out);
	close(saved_err);
}

/* dm(5): one diagnostic line, nothing on standard output, no -o FILE. */
static void
check_failure(int set)
{
	char msg[1024];
	const char *why = NULL;
	ssize_t n;
	struct stat st;
	size_t plen = strlen(TOOL);

	n = pread(errfd, msg, sizeof msg - 1, 0);
	msg[n > 0 ? n : 0] = '\0';
	if (fstat(outfd, &st) < 0)
		abort();
	if (st.st_size != 0)
		why = "failed and wrote to standard output";
	else if (n <= 0)
		why = "failed without a diagnostic";
	else if (strncmp(msg, TOOL ": ", plen + 2) != 0)
		why = "diagnostic does not start with the tool's name";
	else if (msg[n - 1] != '\n' || strchr(msg, '\n') != msg + n - 1)
		why = "diagnostic is not one line";
	else if (access(outpath, F_OK) == 0)
		why = "failed and left its -o file";
	if (why) {
		fprintf(stderr, "fuzz_tool: %s (option set %d) %s; stderr: %s\n", TOOL,
		    set, why, msg);
		abort();
	}
}

static char *
subst(const char *w)
{
	if (strcmp(w, "@OUT@") == 0)
		return strdup(outpath);
	if (strcmp(w, "@IN@") == 0)
		return strdup(inpath[0]);
	if (strcmp(w, "@IN2@") == 0)
		return strdup(inpath[1]);
	if (strcmp(w, "@IN3@") == 0)
		return strdup(inpath[2]);
	return strdup(w);
}

/* Remove the scratch files when libFuzzer exits. */
static void
cleanup(void)
{
	int i;

	for (i = 0; i < MAXPARTS; i++)
		unlink(inpath[i]);
	unlink(outpath);
	unlink(stdoutpath);
	unlink(stderrpath);
	rmdir(dir);
}

/*
 * The input files of a set of n parts: the bytes up to a line "%%" into
 * the first, up to the next into the second...; the last takes the rest.
 */
static int
write_parts(const unsigned char *p, size_t size, int n)
{
	const unsigned char *end = p + size, *q;
	FILE *f;
	int i;
	size_t len;

	for (i = 0; i < n; i++) {
		q = end;
		if (i < n - 1)
			for (q = p; q < end; q++)
				if ((q == p || q[-1] == '\n') && end - q >= 3 &&
				    memcmp(q, "%%\n", 3) == 0)
					break;
		len = (size_t)(q - p);
		if ((f = fopen(inpath[i], "w")) == NULL || fwrite(p, 1, len, f) != len ||
		    fclose(f) != 0)
			return -1;
		p = q < end ? q + 3 : end;
	}
	return 0;
}

int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
	char line[1024], *w;
	FILE *f;
	int fd;

	(void)argc;
	(void)argv;
	snprintf(dir, sizeof dir, "%s/dmfuzz.%ld",
	    access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp", (long)getpid());
	if (mkdir(dir, 0700) < 0 && access(dir, W_OK) < 0) {
		perror(dir);
		abort();
	}
	atexit(cleanup);
	snprintf(inpath[0], sizeof inpath[0], "%s/in.dm", dir);
	snprintf(inpath[1], sizeof inpath[1], "%s/in2", dir);
	snprintf(inpath[2], sizeof inpath[2], "%s/in3", dir);
	snprintf(outpath, sizeof outpath, "%s/out", dir);
	if ((f = fopen(ARGS, "r")) == NULL) {
		perror(ARGS);
		abort();
	}
	while (nsets < MAXSETS && fgets(line, sizeof line, f) != NULL) {
		if (line[0] == '#')
			continue;
		line[strcspn(line, "\n")] = '\0';
		sets[nsets][0] = strdup(TOOL);
		nargs[nsets] = 1;
		usestdin[nsets] = 1;
		nparts[nsets] = 1;
		for (w = strtok(line, " \t"); w && nargs[nsets] < MAXARGS; w = strtok(NULL, " \t")) {
			if (strcmp(w, "@IN@") == 0)
				usestdin[nsets] = 0;
			if (strcmp(w, "@IN2@") == 0 && nparts[nsets] < 2)
				nparts[nsets] = 2;
			if (strcmp(w, "@IN3@") == 0)
				nparts[nsets] = 3;
			sets[nsets][nargs[nsets]++] = subst(w);
		}
		nsets++;
	}
	fclose(f);
	if (nsets == 0) {
		fprintf(stderr, "%s: no option sets\n", ARGS);
		abort();
	}
	snprintf(stdoutpath, sizeof stdoutpath, "%s/stdout", dir);
	snprintf(stderrpath, sizeof stderrpath, "%s/stderr", dir);
	if ((outfd = open(stdoutpath, O_RDWR | O_CREAT | O_TRUNC, 0600)) < 0 ||
	    (errfd = open(stderrpath, O_RDWR | O_CREAT | O_TRUNC, 0600)) < 0 ||
	    (fd = dup(STDERR_FILENO)) < 0)
		abort();
	/* sanitizer reports keep going to the real standard error */
	__sanitizer_set_report_fd((void *)(intptr_t)fd);
	return 0;
}

int
LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	char *argv[MAXARGS + 1];
	volatile int set;
	FILE *f;
	int i, saved_out, saved_err;

	if (size == 0)
		return 0;
	set = data[0] % nsets;
	if (write_parts(data + 1, size - 1, nparts[set]) < 0 ||
	    (usestdin[set] && freopen(inpath[0], "r", stdin) == NULL)) {
		/* the driver's failure, not the tool's: say so */
		perror("fuzz_tool: writing the input files");
		abort();
	}
	/* getopt permutes argv and tools may write into arguments: fresh copies */
	memset(argv, 0, sizeof argv);
	for (i = 0; i < nargs[set]; i++)
		if ((argv[i] = strdup(sets[set][i])) == NULL)
			abort();
	optind = 0;	/* glibc: reinitialise getopt */
	if (ftruncate(outfd, 0) < 0 || ftruncate(errfd, 0) < 0 ||
	    lseek(outfd, 0, SEEK_SET) < 0 || lseek(errfd, 0, SEEK_SET) < 0)
		abort();
	fflush(stdout);
	fflush(stderr);
	if ((saved_out = dup(STDOUT_FILENO)) < 0 || (saved_err = dup(STDERR_FILENO)) < 0 ||
	    dup2(outfd, STDOUT_FILENO) < 0 || dup2(errfd, STDERR_FILENO) < 0)
		abort();
	exit_status = 0;
	if (setjmp(back) == 0) {
		in_tool = 1;
		exit_status = tool_main(nargs[set], argv);
		in_tool = 0;
		if (nlive != 0) {
			restore(saved_out, saved_err);
			fprintf(stderr, "fuzz_tool: %s returned from main with %zu "
			    "blocks still allocated\n", TOOL, nlive);
			abort();
		}
	}
	restore(saved_out, saved_err);
	if (exit_status == 1)
		check_failure(set);
	in_tool = 0;
	free_live();
	for (i = 0; i < nargs[set]; i++)
		free(argv[i]);
	unlink(outpath);
	return 0;
}
