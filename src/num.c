/*
 * num.c - number text conversion.
 *
 * First version: the shortest of %.15g, %.16g, %.17g that reads back, and
 * strtod behind a syntax check.  See num.h for the layout it promises.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"

/* Rewrite printf %g text into the layout of num.h. */
static int
relayout(char *buf, const char *g)
{
	char digits[32];
	int nd = 0, exp10 = 0, point = -1, neg = 0, i, len = 0;
	const char *s = g;

	if (*s == '-') {
		neg = 1;
		s++;
	}
	for (; *s && *s != 'e'; s++) {
		if (*s == '.')
			point = nd;
		else
			digits[nd++] = *s;
	}
	if (point < 0)
		point = nd;
	if (*s == 'e')
		exp10 = atoi(s + 1);
	/* strip leading zeros (0.00123) */
	i = 0;
	while (i < nd - 1 && digits[i] == '0') {
		i++;
		point--;
	}
	memmove(digits, digits + i, nd - i);
	nd -= i;
	while (nd > 1 && digits[nd - 1] == '0')
		nd--;
	if (nd == 1 && digits[0] == '0') {
		len = sprintf(buf, neg ? "-0" : "0");
		return len;
	}
	exp10 += point - 1;	/* decimal exponent of the first digit */
	if (neg)
		buf[len++] = '-';
	if (exp10 >= -5 && exp10 < 17) {
		if (exp10 < 0) {
			buf[len++] = '0';
			buf[len++] = '.';
			for (i = 0; i < -exp10 - 1; i++)
				buf[len++] = '0';
			memcpy(buf + len, digits, nd);
			len += nd;
		} else {
			for (i = 0; i <= exp10; i++)
				buf[len++] = i < nd ? digits[i] : '0';
			if (nd > exp10 + 1) {
				buf[len++] = '.';
				memcpy(buf + len, digits + exp10 + 1, nd - exp10 - 1);
				len += nd - exp10 - 1;
			}
		}
	} else {
		buf[len++] = digits[0];
		if (nd > 1) {
			buf[len++] = '.';
			memcpy(buf + len, digits + 1, nd - 1);
			len += nd - 1;
		}
		len += sprintf(buf + len, "e%c%02d", exp10 < 0 ? '-' : '+',
		    exp10 < 0 ? -exp10 : exp10);
	}
	buf[len] = '\0';
	return len;
}

int
num_format(char *buf, double x)
{
	char g[40];
	int prec;

	for (prec = 15; prec < 17; prec++) {
		snprintf(g, sizeof g, "%.*e", prec - 1, x);
		if (strtod(g, NULL) == x)
			break;
	}
	snprintf(g, sizeof g, "%.*e", prec - 1, x);
	return relayout(buf, g);
}

int
num_parse(const char *s, size_t len, double *x)
{
	char tmp[NUM_MAXLEN * 16];
	size_t i = 0, nd = 0;
	char *end;

	if (i < len && (s[i] == '+' || s[i] == '-'))
		i++;
	while (i < len && s[i] >= '0' && s[i] <= '9')
		i++, nd++;
	if (i < len && s[i] == '.') {
		i++;
		while (i < len && s[i] >= '0' && s[i] <= '9')
			i++, nd++;
	}
	if (nd == 0)
		return NUM_SYNTAX;
	if (i < len && (s[i] == 'e' || s[i] == 'E')) {
		size_t ne = 0;
		i++;
		if (i < len && (s[i] == '+' || s[i] == '-'))
			i++;
		while (i < len && s[i] >= '0' && s[i] <= '9')
			i++, ne++;
		if (ne == 0)
			return NUM_SYNTAX;
	}
	if (i != len)
		return NUM_SYNTAX;
	if (len >= sizeof tmp)
		return NUM_RANGE;
	memcpy(tmp, s, len);
	tmp[len] = '\0';
	errno = 0;
	*x = strtod(tmp, &end);
	if (errno == ERANGE && isinf(*x))
		return NUM_RANGE;
	return NUM_OK;
}
