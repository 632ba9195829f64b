/*
 * num_micro - nanoseconds per number: num_format beside snprintf "%.17g",
 * num_parse beside strtod, on two sets of doubles: coordinates (uniform in
 * [-10, 10], what the tools print most) and random bit patterns (every
 * exponent).  Best of 5 passes over 10^6 numbers, by process CPU time.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "num.h"

#define N	1000000
#define PASSES	5

static double x[N];
static char text[N][NUM_MAXLEN + 1], text17[N][NUM_MAXLEN + 1];
static size_t len[N];
static volatile double sink;

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static uint64_t state = 0x853c49e6748fea9bULL;

static uint64_t
next(void)
{
	uint64_t z = (state += 0x9e3779b97f4a7c15ULL);

	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

/* Best time of PASSES runs of job(), in ns per number. */
static double
best(void (*job)(void))
{
	double b = 1e30, t0, t;
	int p;

	for (p = 0; p < PASSES; p++) {
		t0 = now();
		job();
		t = now() - t0;
		if (t < b)
			b = t;
	}
	return b / N * 1e9;
}

static void
fmt_num(void)
{
	char buf[NUM_MAXLEN + 1];
	size_t s = 0;
	int i;

	for (i = 0; i < N; i++)
		s += (size_t)num_format(buf, x[i]) + (unsigned char)buf[0];
	sink = (double)s;
}

static void
fmt_printf(void)
{
	char buf[40];
	size_t s = 0;
	int i;

	for (i = 0; i < N; i++)
		s += (size_t)snprintf(buf, sizeof buf, "%.17g", x[i]) + (unsigned char)buf[0];
	sink = (double)s;
}

static void
parse_num(void)
{
	double s = 0, v;
	int i;

	for (i = 0; i < N; i++) {
		num_parse(text[i], len[i], &v);
		s += v;
	}
	sink = s;
}

/* strtod on strtod_text: the %.17g text or the shortest text */
static char (*strtod_text)[NUM_MAXLEN + 1];

static void
parse_strtod(void)
{
	double s = 0;
	int i;

	for (i = 0; i < N; i++)
		s += strtod(strtod_text[i], NULL);
	sink = s;
}

static void
run(const char *name)
{
	double f, fp, p, ps, pss;
	int i;

	for (i = 0; i < N; i++) {
		len[i] = (size_t)num_format(text[i], x[i]);
		snprintf(text17[i], sizeof text17[i], "%.17g", x[i]);
	}
	f = best(fmt_num);
	fp = best(fmt_printf);
	p = best(parse_num);
	strtod_text = text17;
	ps = best(parse_strtod);
	strtod_text = text;
	pss = best(parse_strtod);
	printf("%s:\n", name);
	printf("  print: num_format %.1f ns, snprintf %%.17g %.1f ns: %.1fx\n", f, fp, fp / f);
	printf("  read:  num_parse %.1f ns, strtod %.1f ns on %%.17g text (%.1fx), "
	    "%.1f ns on the same shortest text (%.1fx)\n", p, ps, ps / p, pss, pss / p);
}

int
main(void)
{
	int i;

	for (i = 0; i < N; i++)
		x[i] = -10 + 20 * ((double)(next() >> 11) * 0x1p-53);
	run("coordinates in [-10, 10]");
	for (i = 0; i < N; i++) {
		uint64_t b = next();
		if (((b >> 52) & 0x7ff) == 0x7ff)
			b &= ~(UINT64_C(1) << 62);
		memcpy(&x[i], &b, sizeof b);
	}
	run("random bit patterns");
	return 0;
}
