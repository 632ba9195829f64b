/*
 * num.h - conversion between doubles and the format's number text.
 *
 * The format (dm(5)) writes every number so that it reads back to the same
 * double, in the shortest such form, and reads decimal literals only: no
 * hexadecimal floats, nan, inf or trailing junk.
 */
#ifndef DM_NUM_H
#define DM_NUM_H

#include <stddef.h>

#define NUM_MAXLEN 32		/* longest text num_format writes, NUL excluded */

/*
 * Write the shortest decimal text that reads back to x (x finite) into buf,
 * which has room for NUM_MAXLEN + 1 bytes; return its length.  Layout:
 * "-" for a negative number (and -0), plain decimal when the decimal
 * exponent E of the first digit satisfies -5 <= E < 17 ("0.001", "123.5",
 * "1e+17" is not plain), else d[.ddd]e[+-]XX with at least two exponent
 * digits, as C's %g writes it.
 */
int num_format(char *buf, double x);

enum { NUM_OK = 0, NUM_SYNTAX = -1, NUM_RANGE = -2 };

/*
 * Read a number of the format's syntax,
 *     [+-] (digits [. [digits]] | . digits) [(e|E) [+-] digits]
 * from s[0..len) (the whole of it: a token), correctly rounded to nearest.
 * NUM_SYNTAX for anything else, NUM_RANGE when the value overflows a
 * double.  Underflow to a subnormal or to zero is not an error.
 */
int num_parse(const char *s, size_t len, double *x);

#endif
