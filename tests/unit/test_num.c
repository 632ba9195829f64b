/*
 * test_num.c - num_format and num_parse against the C library, and
 * num_parse_uint against its syntax.
 *
 * The truths are independent of num.c: glibc's printf %.Ne (correctly
 * rounded to N digits) and strtod (correctly rounded reading).  For each
 * double x with printed significant digits D (L of them):
 *   - strtod(text) is x, bit for bit;
 *   - no decimal of L - 1 digits reads back to x: neither the one just below
 *     x nor the one just above (if one did, every longer one between it and
 *     x would too, so checking L - 1 covers all shorter lengths);
 *   - D is the L-digit decimal closest to x among those that read back
 *     (printf's correctly rounded one when it reads back, else its
 *     neighbour on the other side of x);
 *   - L is at most the length of the shortest of %.15g, %.16g, %.17g that
 *     reads back;
 *   - num_parse agrees with strtod on the text, on %.17g and on %.Ne of
 *     random N, and on random and near-halfway decimal strings.
 * The same source is compiled a second time with NUM_PORTABLE (no 128-bit
 * integers) and must give the same text and the same bits.
 *
 * 2x10^5 doubles per family by default; 10^7 with DM_FULL=1.
 */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "num.h"

/* The same code without unsigned __int128, under other names. */
#define num_format num_format_portable
#define num_parse num_parse_portable
#define num_text num_text_portable
#define num_format_real num_format_real_portable
#define num_parse_uint num_parse_uint_portable
#define num_format_long num_format_long_portable
#define num_format_len num_format_len_portable
#define NUM_PORTABLE 1
#include "num.c"
#undef num_format
#undef num_parse
#undef num_text
#undef num_format_real
#undef num_parse_uint
#undef num_format_long
#undef num_format_len

/* splitmix64: raw 64-bit patterns, the same on every machine. */
static uint64_t t_state = 0x243f6a8885a308d3ULL;

static uint64_t
t_next(void)
{
	uint64_t z = (t_state += 0x9e3779b97f4a7c15ULL);

	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

static uint64_t
t_bits(double x)
{
	uint64_t b;

	memcpy(&b, &x, sizeof b);
	return b;
}

static double
t_double(uint64_t b)
{
	double x;

	memcpy(&x, &b, sizeof x);
	return x;
}

/* A decimal d[0].d[1]...d[p-1] 10^X of exactly p digits, d[0] != '0'. */
struct pdec {
	char d[40];
	int p, X;
};

/* printf's correctly rounded p-digit decimal of ax > 0. */
static void
pdec_round(double ax, int p, struct pdec *r)
{
	char buf[64], *s = buf;
	int n = 0;

	snprintf(buf, sizeof buf, "%.*e", p - 1, ax);
	for (; *s != 'e'; s++)
		if (*s != '.')
			r->d[n++] = *s;
	r->p = n;
	r->X = atoi(s + 1);
}

/* The next p-digit decimal up. */
static void
pdec_succ(struct pdec *r)
{
	int i = r->p - 1;

	while (i >= 0 && r->d[i] == '9')
		r->d[i--] = '0';
	if (i < 0) {
		r->d[0] = '1';
		r->X++;
	} else
		r->d[i]++;
}

/* The next p-digit decimal down. */
static void
pdec_pred(struct pdec *r)
{
	int i;

	for (i = 1; i < r->p && r->d[i] == '0'; i++)
		;
	if (r->d[0] == '1' && i == r->p) {
		memset(r->d, '9', (size_t)r->p);
		r->X--;
		return;
	}
	for (i = r->p - 1; r->d[i] == '0'; i--)
		r->d[i] = '9';
	r->d[i]--;
}

static double
pdec_value(const struct pdec *r)
{
	char buf[80];

	snprintf(buf, sizeof buf, "%c.%.*se%d", r->d[0], r->p - 1, r->d + 1, r->X);
	return strtod(buf, NULL);
}

/* Strip trailing zeros: the significant digits. */
static void
pdec_strip(struct pdec *r)
{
	while (r->p > 1 && r->d[r->p - 1] == '0')
		r->p--;
}

/*
 * The significant digits and the exponent of the first one of any decimal
 * text (num_format's or printf's), sign ignored; -1 when it has none or
 * more than fit.
 */
static int
pdec_read(const char *s, struct pdec *r)
{
	int n = 0, before = 0, zeros = 0, point = 0;

	if (*s == '-' || *s == '+')
		s++;
	for (; *s && *s != 'e' && *s != 'E'; s++) {
		if (*s == '.') {
			point = 1;
			continue;
		}
		if (*s < '0' || *s > '9')
			return -1;
		if (n == 0 && *s == '0') {
			zeros += point;	/* zeros after the point, before any digit */
			continue;
		}
		if (n >= (int)sizeof r->d)
			return -1;
		r->d[n++] = *s;
		before += !point;
	}
	if (n == 0)
		return -1;
	r->p = n;
	r->X = (before > 0 ? before - 1 : -zeros - 1) + (*s ? atoi(s + 1) : 0);
	pdec_strip(r);
	return 0;
}

static int
pdec_same(const struct pdec *a, const struct pdec *b)
{
	return a->p == b->p && a->X == b->X && memcmp(a->d, b->d, (size_t)a->p) == 0;
}

/* What went wrong with one double, for the diagnostics. */
enum {
	F_ROUNDTRIP, F_SHORTER, F_CLOSEST, F_PRINTF, F_LAYOUT, F_PORTABLE,
	F_PARSE_OWN, F_PARSE_17, F_PARSE_E, F_NFAIL
};
static const char *const fail_name[F_NFAIL] = {
	"reads back", "no shorter", "closest", "<= %.15g/16g/17g",
	"layout", "portable text", "parse own text", "parse %.17g",
	"parse %.Ne"
};

struct family {
	const char *name;
	long n;
	long fails[F_NFAIL];
};

static void
fail(struct family *f, int kind, double x, const char *text)
{
	if (f->fails[kind]++ < 3)
		diag("%s: %s: x = %a (%.17g), printed \"%s\"", f->name,
		    fail_name[kind], x, x, text);
}

/* Layout: plain decimal iff -5 <= E < 17, else d[.ddd]e[+-]XX. */
static int
layout_ok(const char *s, const struct pdec *m, int neg)
{
	const char *e = strchr(s, 'e');
	size_t len = strlen(s);

	if (len > NUM_MAXLEN || (neg != (s[0] == '-')))
		return 0;
	if (m->X >= -5 && m->X < 17)
		return e == NULL && s[neg] != '.' &&
		    (m->X < 0 ? s[neg] == '0' && s[neg + 1] == '.' : s[neg] != '0') &&
		    s[len - 1] != '.' && (strchr(s, '.') == NULL || s[len - 1] != '0');
	if (e == NULL || (e[1] != '+' && e[1] != '-') || strlen(e + 2) < 2 ||
	    (strlen(e + 2) > 2 && e[2] == '0'))
		return 0;
	/* one digit before the point, no trailing zero after it */
	return s[neg] != '0' && (e - s == neg + 1 || (s[neg + 1] == '.' && e[-1] != '0'));
}

static int
parse_agrees(const char *text)
{
	double a, b;
	int rc = num_parse(text, strlen(text), &a);

	errno = 0;
	b = strtod(text, NULL);
	if (isinf(b))
		return rc == NUM_RANGE;
	return rc == NUM_OK && t_bits(a) == t_bits(b);
}

/* Every check on one finite double. */
static void
check_double(struct family *f, double x)
{
	char text[NUM_MAXLEN + 8], ptext[NUM_MAXLEN + 8], g[40];
	struct pdec m, r, lo, hi, gd;
	double ax = fabs(x), y;
	int len, L, prec, neg = signbit(x) != 0;

	len = num_format(text, x);
	if (num_format_portable(ptext, x) != len || strcmp(text, ptext) != 0)
		fail(f, F_PORTABLE, x, text);
	if ((size_t)len != strlen(text) || t_bits(strtod(text, NULL)) != t_bits(x)) {
		fail(f, F_ROUNDTRIP, x, text);
		return;
	}
	if (num_parse(text, (size_t)len, &y) != NUM_OK || t_bits(y) != t_bits(x))
		fail(f, F_PARSE_OWN, x, text);
	snprintf(g, sizeof g, "%.17g", x);
	if (!parse_agrees(g))
		fail(f, F_PARSE_17, x, g);
	snprintf(g, sizeof g, "%.*e", (int)(t_next() % 25), x);
	if (!parse_agrees(g))
		fail(f, F_PARSE_E, x, g);
	if (ax == 0) {
		if (strcmp(text, neg ? "-0" : "0") != 0)
			fail(f, F_LAYOUT, x, text);
		return;
	}
	if (pdec_read(text, &m) < 0) {
		fail(f, F_LAYOUT, x, text);
		return;
	}
	if (!layout_ok(text, &m, neg))
		fail(f, F_LAYOUT, x, text);
	L = m.p;

	/* nothing of L - 1 digits reads back */
	if (L > 1) {
		pdec_round(ax, L - 1, &r);
		if (pdec_value(&r) == ax)
			fail(f, F_SHORTER, x, text);
		else {
			lo = hi = r;
			if (pdec_value(&r) < ax)
				pdec_succ(&hi);
			else
				pdec_pred(&lo);
			if (pdec_value(&lo) == ax || pdec_value(&hi) == ax)
				fail(f, F_SHORTER, x, text);
		}
	}
	/* the closest of L digits that reads back */
	pdec_round(ax, L, &r);
	if ((y = pdec_value(&r)) != ax) {
		if (y < ax)
			pdec_succ(&r);
		else
			pdec_pred(&r);
	}
	pdec_strip(&r);
	if (!pdec_same(&r, &m))
		fail(f, F_CLOSEST, x, text);

	/* no longer than the shortest of %.15g, %.16g, %.17g that reads back */
	for (prec = 15; prec <= 17; prec++) {
		snprintf(g, sizeof g, "%.*g", prec, x);
		if (strtod(g, NULL) == x)
			break;
	}
	if (pdec_read(g, &gd) < 0 || L > gd.p)
		fail(f, F_PRINTF, x, text);
}

static int
report(struct family *f)
{
	long total = 0;
	int k;

	for (k = 0; k < F_NFAIL; k++)
		total += f->fails[k];
	return ok(total == 0, "%s: %ld doubles print shortest, closest, read back; "
	    "parser agrees with strtod (%ld failures)", f->name, f->n, total);
}

static void
check_both_signs(struct family *f, double x)
{
	check_double(f, x);
	check_double(f, -x);
	f->n += 2;
}

/* x and its neighbours up to k ulps either side. */
static void
check_around(struct family *f, double x, int k)
{
	double lo = x, hi = x;
	int i;

	check_both_signs(f, x);
	for (i = 0; i < k; i++) {
		lo = nextafter(lo, 0);
		hi = nextafter(hi, INFINITY);
		if (lo > 0)
			check_both_signs(f, lo);
		if (isfinite(hi))
			check_both_signs(f, hi);
	}
}

static void
families(long N)
{
	struct family f;
	char buf[64];
	long i;
	int e;

	memset(&f, 0, sizeof f);
	f.name = "random bit patterns";
	for (i = 0; i < N; i++) {
		uint64_t b = t_next();
		if (((b >> 52) & 0x7ff) == 0x7ff)
			b &= ~(UINT64_C(1) << 62);
		check_double(&f, t_double(b));
		f.n++;
	}
	report(&f);

	memset(&f, 0, sizeof f);
	f.name = "random exponents";
	for (i = 0; i < N; i++) {
		uint64_t ex = t_next() % 2047, mant = t_next() >> (t_next() % 64);
		check_double(&f, t_double(ex << 52 | (mant & ((UINT64_C(1) << 52) - 1))));
		f.n++;
	}
	report(&f);

	memset(&f, 0, sizeof f);
	f.name = "subnormals";
	for (i = 1; i <= 5000; i++)	/* the least ones, where k is extreme */
		check_both_signs(&f, t_double((uint64_t)i));
	for (i = 0; i < N / 4; i++)
		check_both_signs(&f, t_double(t_next() >> 12));
	check_around(&f, DBL_MIN, 50);
	report(&f);

	memset(&f, 0, sizeof f);
	f.name = "powers of two and ten, DBL_MAX";
	for (e = -1074; e <= 1023; e++)
		check_around(&f, ldexp(1, e), 3);
	for (e = -323; e <= 308; e++) {
		snprintf(buf, sizeof buf, "1e%d", e);
		check_around(&f, strtod(buf, NULL), 3);
	}
	check_around(&f, DBL_MAX, 50);
	check_around(&f, 9007199254740992.0, 50);
	report(&f);

	memset(&f, 0, sizeof f);
	f.name = "short decimals";
	for (i = 0; i < N; i++) {
		int p = 1 + (int)(t_next() % 17), k;
		char *s = buf;

		*s++ = (char)('1' + t_next() % 9);
		*s++ = '.';
		for (k = 1; k < p; k++)
			*s++ = (char)('0' + t_next() % 10);
		snprintf(s, 16, "e%d", (int)(t_next() % 630) - 324);
		check_double(&f, strtod(buf, NULL));
		f.n++;
	}
	report(&f);

	memset(&f, 0, sizeof f);
	f.name = "integers and halves";
	for (i = 0; i < N; i++) {
		uint64_t v = t_next() >> (t_next() % 64);
		check_double(&f, (double)v);
		check_double(&f, (double)(v >> 11) + 0.5);
		f.n += 2;
	}
	report(&f);
}

/* num_parse and strtod on one string; one failure line at most per kind. */
static long parse_fails;

static void
parse_check(const char *what, const char *s)
{
	double a, b;
	int rc;

	if (!parse_agrees(s)) {
		if (parse_fails++ < 5) {
			rc = num_parse(s, strlen(s), &a);
			b = strtod(s, NULL);
			diag("%s: \"%.80s\" (%zu chars): num_parse %d %a, strtod %a",
			    what, s, strlen(s), rc, a, b);
		}
	}
	rc = num_parse_portable(s, strlen(s), &b);
	if (num_parse(s, strlen(s), &a) != rc || (rc == NUM_OK && t_bits(a) != t_bits(b))) {
		if (parse_fails++ < 5)
			diag("%s: \"%.80s\": portable parse differs", what, s);
	}
}

/* Random decimal strings of the contract's syntax. */
static void
random_strings(long N)
{
	char s[200];
	long i;

	parse_fails = 0;
	for (i = 0; i < N; i++) {
		int nd = 1 + (int)(t_next() % (t_next() % 4 ? 20 : 60));
		int point = (int)(t_next() % (nd + 2)) - 1, lead = (int)(t_next() % 4);
		int n = 0, k;

		if (t_next() % 3 == 0)
			s[n++] = t_next() % 2 ? '-' : '+';
		if (point == 0 && lead == 0)
			lead = 1;
		for (k = 0; k < lead; k++)
			s[n++] = '0';
		for (k = 0; k < nd; k++) {
			if (k == point)
				s[n++] = '.';
			s[n++] = (char)('0' + t_next() % 10);
		}
		if (t_next() % 4)
			n += snprintf(s + n, 20, "%c%d", t_next() % 2 ? 'e' : 'E',
			    (int)(t_next() % 720) - 370);
		s[n] = '\0';
		parse_check("random string", s);
	}
	ok(parse_fails == 0, "num_parse agrees with strtod on %ld random strings "
	    "(%ld failures)", N, parse_fails);
}

/*
 * Decimal strings at and near the halfway point between two doubles: the
 * exact halfway value (x + next) / 2, computed in long double where that
 * is exact, printed in full; then truncated to 17..40 digits (just below),
 * and with a 1 appended (just above).
 */
static void
halfway_strings(long N)
{
#if LDBL_MANT_DIG >= 64 && LDBL_MIN_EXP < DBL_MIN_EXP - 2
	static char s[1200], t[1200];
	static const int cut[] = { 17, 18, 19, 20, 21, 25, 40 };
	long i;
	size_t k;

	parse_fails = 0;
	for (i = 0; i < N; i++) {
		uint64_t b = (t_next() % 2046) << 52 | (t_next() >> 12);
		double x = t_double(b), nx = nextafter(x, INFINITY);
		long double h = ((long double)x + (long double)nx) / 2;
		char *e;

		if (!isfinite(nx))
			continue;
		snprintf(s, sizeof s, "%.*Le", 800, h);
		parse_check("halfway", s);
		e = strchr(s, 'e');
		for (k = 0; k < sizeof cut / sizeof cut[0]; k++) {
			/* s is "d.ddd...e+X": keep cut[k] digits */
			snprintf(t, sizeof t, "%.*s%s", cut[k] + 1, s, e);
			parse_check("below halfway", t);
		}
		snprintf(t, sizeof t, "%.*s1%s", (int)(e - s), s, e);
		parse_check("above halfway", t);
	}
	ok(parse_fails == 0, "num_parse agrees with strtod on %ld halfway points "
	    "and their neighbours (%ld failures)", N, parse_fails);
#else
	(void)N;
	printf("# skip halfway strings: long double is not wide enough\n");
#endif
}

/* Hand-picked hard cases for the parser, each against strtod. */
static void
hard_cases(void)
{
	static const char *const hard[] = {
		"2.2250738585072011e-308", "2.2250738585072012e-308",
		"2.2250738585072014e-308", "2.225073858507201136057409796709131975934819546351645648e-308",
		"9007199254740993", "9007199254740992.5", "9007199254740993.0000000000000000001",
		"9007199254740995", "18014398509481986", "18014398509481990",
		"0.1e-400", "1e-400", "2.4703282292062327e-324", "2.4703282292062328e-324",
		"4.9406564584124654e-324", "7.4109846876186982e-324", "1e23", "8.98846567431158e307",
		"8.988465674311579e307", "1.7976931348623157e308", "1.7976931348623158e308",
		"1.79769313486231580793728971405301e308",
		"1.7976931348623159e308", "1e309", "-1e309", "123456789012345678901234567890",
		"0.000000000000000000000000000000000000000000000000000000000001",
		"1.00000000000000011102230246251565404236316680908203125",
		"1.000000000000000111022302462515654042363166809082031250000001",
		"1.00000000000000011102230246251565404236316680908203124999999",
		"5e-324", "3e-324", "2e-324", "1e-323", "2.2250738585072009e-308",
		"0.3", "0.1", "7.038531e-26", "3.0e-44", "1.5e308", "4503599627370496.5",
		"4503599627370497.5", "1e22", "1e-22", "9999999999999999999", "10000000000000000001",
		"18446744073709551615", "18446744073709551616e-20", "0e999999999999999999999",
		"1e-99999999999999999999", "-0", "-0.0e-7", "+.5", "5.", "00000000000000000000001",
	};
	size_t i;

	parse_fails = 0;
	for (i = 0; i < sizeof hard / sizeof hard[0]; i++)
		parse_check("hard case", hard[i]);
	ok(parse_fails == 0, "num_parse agrees with strtod on %zu hand-picked hard cases",
	    sizeof hard / sizeof hard[0]);
}

/* Tokens as long as a line may be: no range error, still exact. */
static void
long_tokens(void)
{
	static char s[5000];
	double x;
	int n;

	parse_fails = 0;
	/* 0.000...0001 with 4000 zeros: underflows to zero, not an error */
	s[0] = '0';
	s[1] = '.';
	memset(s + 2, '0', 4000);
	strcpy(s + 4002, "1");
	parse_check("4000 leading zeros", s);
	ok(num_parse(s, strlen(s), &x) == NUM_OK && x == 0,
	    "a 4003-character token that underflows reads as 0");
	/* 1 followed by 300 zeros and a long zero fraction */
	s[0] = '1';
	memset(s + 1, '0', 300);
	s[301] = '.';
	memset(s + 302, '0', 3000);
	s[3302] = '\0';
	parse_check("1e300 spelt out", s);
	ok(num_parse(s, strlen(s), &x) == NUM_OK && x == 1e300,
	    "1e300 spelt out in 3302 characters reads as 1e300");
	/* 1.000...0001: a halfway-ish tail 3000 digits down */
	s[0] = '1';
	s[1] = '.';
	memset(s + 2, '0', 3000);
	strcpy(s + 3002, "1e-5");
	parse_check("long tail", s);
	/* the halfway point 1 + 2^-53 followed by 2000 zeros, then a 1 */
	n = snprintf(s, sizeof s, "%s", "1.00000000000000011102230246251565404236316680908203125");
	memset(s + n, '0', 2000);
	strcpy(s + n + 2000, "1");
	parse_check("halfway with a far tail", s);
	s[n + 2000] = '\0';
	parse_check("halfway with zeros", s);
	/* 310 nines: overflows */
	memset(s, '9', 310);
	s[310] = '\0';
	parse_check("310 nines", s);
	ok(num_parse(s, strlen(s), &x) == NUM_RANGE, "310 nines overflow: NUM_RANGE");
	ok(parse_fails == 0, "long tokens agree with strtod");
}

static void
syntax(void)
{
	static const char *const bad[] = {
		"", "+", "-", ".", "+.", "-.e1", "e5", "E5", "1e", "1e+", "1e-", "1.5x",
		"0x1p3", "0x10", "nan", "NAN", "inf", "-inf", "infinity", " 1", "1 ",
		"1..2", "1.2.3", "1e5.0", "--1", "+-1", "1,5", "1e+-5", "1e5e5", "1f",
		"1d0", "\t1", "1\n", "١",
	};
	static const char *const good[] = {
		"1", "1.", ".5", "+.5e-3", "-0", "1E5", "00001", "0.0", "-.0", "1e+0",
		"1e-0", "+1", "0e0",
	};
	double x;
	size_t i;
	int bad_ok = 1, good_ok = 1;

	for (i = 0; i < sizeof bad / sizeof bad[0]; i++)
		if (num_parse(bad[i], strlen(bad[i]), &x) != NUM_SYNTAX) {
			bad_ok = 0;
			diag("accepted \"%s\"", bad[i]);
		}
	ok(bad_ok, "%zu malformed tokens give NUM_SYNTAX", sizeof bad / sizeof bad[0]);
	for (i = 0; i < sizeof good / sizeof good[0]; i++)
		if (num_parse(good[i], strlen(good[i]), &x) != NUM_OK ||
		    t_bits(x) != t_bits(strtod(good[i], NULL))) {
			good_ok = 0;
			diag("rejected or misread \"%s\"", good[i]);
		}
	ok(good_ok, "%zu well-formed edge tokens read as strtod reads them",
	    sizeof good / sizeof good[0]);
	/* the token is s[0..len): what follows is not part of it */
	ok(num_parse("2.5e3junk", 5, &x) == NUM_OK && x == 2.5e3 &&
	    num_parse("2.5e3junk", 6, &x) == NUM_SYNTAX,
	    "only s[0..len) is read");
	ok(num_parse("1e309", 5, &x) == NUM_RANGE && num_parse("-1e309", 6, &x) == NUM_RANGE &&
	    num_parse("1.7976931348623159e308", 22, &x) == NUM_RANGE,
	    "overflow to infinity gives NUM_RANGE");
	x = 42;
	ok(num_parse("1e999", 5, &x) == NUM_RANGE && x == 42 &&
	    num_parse("1x", 2, &x) == NUM_SYNTAX && x == 42 &&
	    num_parse("1e3000000000000000000000", 24, &x) == NUM_RANGE && x == 42,
	    "*x is left alone on an error");
	ok(num_parse("1e-330", 6, &x) == NUM_OK && x == 0 &&
	    num_parse("5e-324", 6, &x) == NUM_OK && x == 0x1p-1074,
	    "underflow to zero or a subnormal is not an error");
}

/* The unsigned integers of dm(5) (degrees, sizes) and of the option counts. */
static void
uints(void)
{
	static const char *const bad[] = {
		"", "+5", "-5", "-0", " 5", "5 ", "\t5", "5x", "0x10", "1e3", "1.", "٣",
	};
	char big[64];
	size_t i;
	long v;
	int bad_ok = 1;

	for (i = 0; i < sizeof bad / sizeof bad[0]; i++)
		if (num_parse_uint(bad[i], strlen(bad[i]), &v) != NUM_SYNTAX) {
			bad_ok = 0;
			diag("accepted \"%s\"", bad[i]);
		}
	ok(bad_ok, "num_parse_uint: %zu tokens that are not unsigned digits give NUM_SYNTAX",
	    sizeof bad / sizeof bad[0]);
	ok(num_parse_uint("0", 1, &v) == NUM_OK && v == 0 &&
	    num_parse_uint("007", 3, &v) == NUM_OK && v == 7 &&
	    num_parse_uint("123456", 6, &v) == NUM_OK && v == 123456,
	    "num_parse_uint reads 0, 007, 123456");
	ok(num_parse_uint("12x", 2, &v) == NUM_OK && v == 12, "num_parse_uint reads s[0..len) only");
	snprintf(big, sizeof big, "%ld", LONG_MAX);
	ok(num_parse_uint(big, strlen(big), &v) == NUM_OK && v == LONG_MAX,
	    "num_parse_uint reads LONG_MAX");
	snprintf(big, sizeof big, "%ld0", LONG_MAX);
	v = 42;
	ok(num_parse_uint(big, strlen(big), &v) == NUM_RANGE && v == 42,
	    "num_parse_uint: past LONG_MAX is NUM_RANGE, *v left alone");
}

/* Expected strings worked out by hand from the layout of num.h. */
static void
layout(void)
{
	static const struct {
		double x;
		const char *s;
	} cases[] = {
		{ 0.1, "0.1" }, { 1e-05, "0.00001" }, { 0.0001, "0.0001" },
		{ 1e-06, "1e-06" }, { 1.5e-06, "1.5e-06" }, { 0.000123, "0.000123" },
		{ 1e17, "1e+17" }, { 1e16, "10000000000000000" },
		{ 123456789012345680.0, "1.2345678901234568e+17" },
		{ 12345678901234568.0, "12345678901234568" },
		{ 0.0, "0" }, { -0.0, "-0" }, { 1.0, "1" }, { -2.5, "-2.5" },
		{ 100.0, "100" }, { 123.5, "123.5" }, { 0.3, "0.3" },
		{ 1.0 / 3, "0.3333333333333333" }, { 2.0 / 3, "0.6666666666666666" },
		{ 5e-324, "5e-324" }, { 1e-323, "1e-323" }, { 9e-323, "9e-323" },
		{ DBL_MAX, "1.7976931348623157e+308" }, { DBL_MIN, "2.2250738585072014e-308" },
		{ 1e23, "1e+23" }, { 9007199254740992.0, "9007199254740992" },
		{ 9007199254740994.0, "9007199254740994" }, { 1e100, "1e+100" },
		{ 1.25e-100, "1.25e-100" }, { 4.35, "4.35" }, { 0.1 + 0.2, "0.30000000000000004" },
		{ 2.0e-7, "2e-07" }, { 65536.0, "65536" }, { 0.5, "0.5" },
		{ 5e-5, "0.00005" }, { 99999.99999999999, "99999.99999999999" },
		{ 2.2250738585072009e-308, "2.225073858507201e-308" },
	};
	char buf[NUM_MAXLEN + 1];
	size_t i;
	int all = 1;

	for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		int n = num_format(buf, cases[i].x);
		if (strcmp(buf, cases[i].s) != 0 || n != (int)strlen(cases[i].s)) {
			all = 0;
			diag("%a: \"%s\", want \"%s\"", cases[i].x, buf, cases[i].s);
		}
	}
	ok(all, "%zu hand-computed layouts", sizeof cases / sizeof cases[0]);
	ok(num_format(buf, INFINITY) == 3 && strcmp(buf, "inf") == 0 &&
	    num_format(buf, -INFINITY) == 4 && strcmp(buf, "-inf") == 0 &&
	    num_format(buf, -NAN) == 3 && strcmp(buf, "nan") == 0,
	    "infinities and nan, outside the format, are written inf, -inf, nan");
}

/* IGES's and STEP's reals: the point always, after the digits; 'E'. */
static void
real_layout(void)
{
	static const struct {
		double x;
		const char *s;
	} cases[] = {
		{ 1.0, "1." }, { 0.25, "0.25" }, { 1.5e-07, "1.5E-07" }, { -0.0, "-0." },
		{ 1e17, "1.E+17" }, { 12345678901234568.0, "12345678901234568." },
		{ 5e-324, "5.E-324" }, { -DBL_MAX, "-1.7976931348623157E+308" }, { 0.0, "0." },
	};
	char buf[NUM_MAXLEN + 2];
	size_t i;
	int all = 1, n;

	for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		n = num_format_real(buf, cases[i].x);
		if (strcmp(buf, cases[i].s) != 0 || n != (int)strlen(cases[i].s)) {
			all = 0;
			diag("%a: \"%s\", want \"%s\"", cases[i].x, buf, cases[i].s);
		}
	}
	ok(all, "%zu reals with their point", sizeof cases / sizeof cases[0]);
}

/*
 * num_format_len against the text: its length and whether it has a point,
 * at random bits (every exponent, subnormals, inf, nan), at integers and
 * powers of ten and their neighbours (the layouts' edges), of either sign.
 */
static void
format_len(long n)
{
	char buf[NUM_MAXLEN + 2];
	long i, bad = 0;
	int k, len, point;

	for (i = 0; i < n; i++) {
		double x;
		if (i % 4 == 0)
			x = t_double(t_next());
		else if (i % 4 == 1)
			x = (double)(long long)(t_next() >> (t_next() % 64));
		else {
			x = pow(10, (double)(i / 4 % 700) - 350);
			k = (int)(t_next() % 5);
			while (k-- > 0)
				x = nextafter(x, i % 8 < 4 ? 0 : INFINITY);
		}
		if (i % 3 == 0)
			x = -x;
		if (i < 8)
			x = (double[]){ 0.0, -0.0, INFINITY, -INFINITY, NAN, -NAN, DBL_MAX, 5e-324 }[i];
		len = num_format_len(x, &point);
		if (len != num_format(buf, x) || point != (strchr(buf, '.') != NULL)) {
			if (!bad++)
				diag("%a: \"%s\", num_format_len %d, point %d", x, buf, len, point);
		}
	}
	ok(bad == 0, "num_format_len: the length and the point of num_format's text, %ld numbers", n);
}

int
main(void)
{
	long N = tap_full() ? 10000000L : 200000L;

	layout();
	real_layout();
	format_len(N);
	syntax();
	uints();
	hard_cases();
	long_tokens();
	families(N);
	random_strings(N);
	halfway_strings(N / 10);
	return tap_done("test_num");
}
