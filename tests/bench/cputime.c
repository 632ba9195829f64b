/*
 * cputime - run a command, its standard output to /dev/null, and print
 * the CPU seconds (user + system) it took, to the microsecond: the
 * benchmarks' clock (tests/bench/common.sh), finer than time(1)'s
 * hundredths, which are a tenth of a 0.1 s run.
 */
#define _DEFAULT_SOURCE		/* wait4 */

#include <fcntl.h>
#include <stdio.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

int
main(int argc, char *argv[])
{
	struct rusage ru;
	pid_t pid;
	int st, fd;

	if (argc < 2) {
		fprintf(stderr, "usage: cputime CMD [ARG ...]\n");
		return 2;
	}
	if ((pid = fork()) < 0)
		return 1;
	if (pid == 0) {
		if ((fd = open("/dev/null", O_WRONLY)) >= 0)
			dup2(fd, 1);
		execvp(argv[1], argv + 1);
		_exit(127);
	}
	if (wait4(pid, &st, 0, &ru) < 0)
		return 1;
	printf("%.6f\n", (double)(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
	    (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6);
	return WIFEXITED(st) && WEXITSTATUS(st) == 0 ? 0 : 1;
}
