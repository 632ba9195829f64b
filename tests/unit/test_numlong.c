/*
 * test_numlong.c - the integer and real texts the writers use without
 * printf: num_format_long against snprintf("%ld") (the extremes, zero,
 * every power of ten and its neighbours, random values), and
 * num_format_real against the plain rule it follows (num_format's text,
 * a point added after the digits when it has none, 'E' for 'e'), written
 * here with strchr as it first was.
 */
#include <limits.h>
#include <stdio.h>
#include <string.h>

#include "num.h"
#include "tap.h"

static int
real_ref(char *buf, double x)
{
	int n = num_format(buf, x);
	char *e = strchr(buf, 'e');

	if (strchr(buf, '.') == NULL) {
		if (e == NULL)
			e = buf + n;
		memmove(e + 1, e, (size_t)(buf + n - e) + 1);
		*e++ = '.';
		n++;
	}
	if (e != NULL && *e == 'e')
		*e = 'E';
	return n;
}

static int
long_same(long v)
{
	char a[NUM_MAXLONG], b[32];
	int n = num_format_long(a, v), m = snprintf(b, sizeof b, "%ld", v);

	static int shown;

	if (n != m || strcmp(a, b) != 0) {
		if (!shown++)
			diag("%ld: \"%s\" (%d), printf \"%s\"", v, a, n, b);
		return 0;
	}
	return 1;
}

int
main(void)
{
	long p, v;
	int i, bad = 0;

	bad += !long_same(0) + !long_same(LONG_MIN) + !long_same(LONG_MAX) +
	    !long_same(LONG_MIN + 1) + !long_same(-1);
	for (p = 1; p <= LONG_MAX / 10; p *= 10)
		for (v = p - 1; v <= p + 1; v++)
			bad += !long_same(v) + !long_same(-v);
	for (i = 0; i < 100000; i++)
		bad += !long_same((long)((rnd() - 0.5) * 2e18));
	ok(bad == 0, "num_format_long = printf's %%ld");

	bad = 0;
	for (i = 0; i < 200000; i++) {
		char a[NUM_MAXLEN + 4], b[NUM_MAXLEN + 4];
		double x = i < 1000 ? (double)(i - 500) : i % 3 == 0 ? rnd_in(-1e6, 1e6) :
		    i % 3 == 1 ? ldexp(rnd(), rnd_int(-1074, 1000)) : floor(rnd_in(-1e20, 1e20));
		int n = num_format_real(a, x), m = real_ref(b, x);
		if (n != m || strcmp(a, b) != 0) {
			if (!bad++)
				diag("%.17g: \"%s\", want \"%s\"", x, a, b);
		}
	}
	ok(bad == 0, "num_format_real = num_format's text with a point and E");
	return tap_done("test_numlong");
}
