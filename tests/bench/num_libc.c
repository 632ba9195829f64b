/*
 * num_libc - num.h done the usual way, for comparison only: printf("%.17g")
 * to print and strtod to read (behind the same syntax check).  num.sh links
 * a tool with it in place of src/lib/base/num.c to time the tool's number I/O both
 * ways.  Not shortest (%.17g), but every number reads back.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"

int
num_format(char *buf, double x)
{
	return snprintf(buf, NUM_MAXLEN + 1, "%.17g", x);
}

int
num_parse(const char *s, size_t len, double *x)
{
	char tmp[4200], *end;
	size_t i = 0, nd = 0;
	double v;

	if (i < len && (s[i] == '+' || s[i] == '-'))
		i++;
	for (; i < len && s[i] >= '0' && s[i] <= '9'; i++)
		nd++;
	if (i < len && s[i] == '.')
		for (i++; i < len && s[i] >= '0' && s[i] <= '9'; i++)
			nd++;
	if (nd == 0)
		return NUM_SYNTAX;
	if (i < len && (s[i] == 'e' || s[i] == 'E')) {
		size_t ne = 0;

		if (++i < len && (s[i] == '+' || s[i] == '-'))
			i++;
		for (; i < len && s[i] >= '0' && s[i] <= '9'; i++)
			ne++;
		if (ne == 0)
			return NUM_SYNTAX;
	}
	if (i != len || len >= sizeof tmp)
		return NUM_SYNTAX;
	memcpy(tmp, s, len);
	tmp[len] = '\0';
	errno = 0;
	v = strtod(tmp, &end);
	if (errno == ERANGE && isinf(v))
		return NUM_RANGE;
	*x = v;
	return NUM_OK;
}
