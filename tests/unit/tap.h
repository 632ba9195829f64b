/*
 * tap.h - the little the unit tests share: one "ok - ..." or "not ok - ..."
 * line per check, a closing count, a reproducible random generator and
 * tolerant comparison.  Header-only (static functions) so that each test
 * program stays one file plus this.
 */
#ifndef DM_TAP_H
#define DM_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static int tap_count, tap_failed;

/* Report one check; returns cond so a caller can print more on failure. */
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3), unused))
#endif
static int
ok(int cond, const char *fmt, ...)
{
	va_list ap;

	tap_count++;
	if (!cond)
		tap_failed++;
	fputs(cond ? "ok - " : "not ok - ", stdout);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	fputc('\n', stdout);
	return cond;
}

/* Extra detail for a failed check, as a TAP comment. */
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2), unused))
#endif
static void
diag(const char *fmt, ...)
{
	va_list ap;

	fputs("# ", stdout);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	fputc('\n', stdout);
}

/* The exit status of the program: 0 only when every check passed. */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static int
tap_done(const char *prog)
{
	printf("# %s: %d checks, %d failed\n", prog, tap_count, tap_failed);
	return tap_failed ? 1 : 0;
}

/* DM_FULL=1 (make check-full) asks for the long runs. */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static int
tap_full(void)
{
	const char *s = getenv("DM_FULL");

	return s != NULL && *s != '\0' && *s != '0';
}

/* xorshift64*: the same sequence on every machine, so a failure repeats. */
static uint64_t tap_seed = 0x9e3779b97f4a7c15ULL;

#if defined(__GNUC__)
__attribute__((unused))
#endif
static double
rnd(void)
{
	tap_seed ^= tap_seed >> 12;
	tap_seed ^= tap_seed << 25;
	tap_seed ^= tap_seed >> 27;
	return (double)((tap_seed * 2685821657736338717ULL) >> 11) * 0x1p-53;
}

/* Uniform on [a, b). */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static double
rnd_in(double a, double b)
{
	return a + (b - a) * rnd();
}

/* Uniform integer in [a, b]. */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static int
rnd_int(int a, int b)
{
	return a + (int)(rnd() * (b - a + 1));
}

/* Euclidean distance of two 3-vectors. */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static double
dist3(const double *a, const double *b)
{
	return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
	    (a[2] - b[2]) * (a[2] - b[2]));
}

#endif
