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
 * which has room for NUM_MAXLEN + 1 bytes; return its length (the text is
 * NUL-terminated).  Digits: the fewest significant digits of any decimal
 * that rounds to x (round-half-even reading, as strtod does); of those of
 * that length the one closest to x, the even one on a tie.  Layout:
 * "-" for a negative number (and "-0"); with E the decimal exponent of the
 * first significant digit, plain decimal when -5 <= E < 17, without
 * trailing zeros after a point or a point with nothing after it ("0.00001",
 * "0.001", "123.5", "12345678901234568"), else d[.ddd]e[+-]XX with at least
 * two exponent digits, as C's %g writes them ("1e-06", "1e+17",
 * "2.5e-300").  The same text on every platform: integer arithmetic only.
 * Not in the format but written rather than left undefined: "inf", "-inf",
 * "nan".
 */
int num_format(char *buf, double x);

/*
 * x as num_format writes it, for messages: "knot %s", num_text(x).s.  The
 * text lives in the returned value, which C11 keeps until the end of the
 * full expression (6.2.4): enough for one printf-like call.  O(1).
 */
struct num_buf {
	char s[NUM_MAXLEN + 1];
};
struct num_buf num_text(double x);

/*
 * x as num_format writes it (x finite), with a decimal point after the
 * digits when it has none and 'E' for 'e': the real constants of IGES
 * and STEP, which need the point ("1.", "0.25", "1.5E-07", "-0.").  buf
 * has room for NUM_MAXLEN + 2 bytes; returns the length.  O(1).
 */
int num_format_real(char *buf, double x);

/*
 * The length of num_format's text of x, without writing it, and in
 * *point whether that text has a decimal point (num_format_real's is one
 * longer when it has none): for a writer that lays its lines out before
 * it writes them.  O(1), the cost of finding the digits.
 */
int num_format_len(double x, int *point);

/*
 * v in decimal as printf's "%ld" writes it, NUL-terminated, without
 * printf (whose format parsing costs more than the digits): buf has room
 * for NUM_MAXLONG bytes; returns the length.  O(digits).
 */
#define NUM_MAXLONG 24
int num_format_long(char *buf, long v);

enum { NUM_OK = 0, NUM_SYNTAX = -1, NUM_RANGE = -2 };

/*
 * Read a number of the format's syntax,
 *     [+-] (digits [. [digits]] | . digits) [(e|E) [+-] digits]
 * from s[0..len) (the whole of it: a token, of any length), correctly
 * rounded to nearest, ties to even, bit for bit what strtod gives.
 * NUM_SYNTAX for anything else (hexadecimal floats, nan, inf, spaces,
 * trailing junk), NUM_RANGE when the value overflows a double.  Underflow
 * to a subnormal or to zero is not an error.  *x is set only on NUM_OK.
 */
int num_parse(const char *s, size_t len, double *x);

/*
 * Read an unsigned integer of the format's syntax, decimal digits only
 * (no sign, no space: "degree +3" is an error), from s[0..len).  NUM_OK
 * with *v set, NUM_SYNTAX for anything else, NUM_RANGE above LONG_MAX.
 * O(len).  The one integer reader of the format and of the options.
 */
int num_parse_uint(const char *s, size_t len, long *v);

#endif
