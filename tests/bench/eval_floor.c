/*
 * eval_floor - the floor under "dmeval [-d K] -n N FILE": the same
 * parameters evaluated in process (nanoseconds per point, with the span
 * hint dmeval uses and with a binary search per point), then the same
 * numbers printed with dmeval's printer (src/lib/io/out.c) to standard
 * output, all in CPU time.  The printing alone is the floor: dmeval's whole process is
 * measured against it by tests/bench/floor.sh.  Prints on standard error
 * "eval_ns_hint eval_ns_search print_seconds".
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "format.h"

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);	/* CPU time: the machine may be shared */
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static double
param(double a, double b, long i, long n)
{
	if (n == 1 || i == 0)
		return a;
	if (i == n - 1)
		return b;
	return a + (b - a) * ((double)i / (double)(n - 1));
}

int
main(int argc, char **argv)
{
	struct dm_doc doc;
	struct dm_err e;
	struct dm_out o;
	const struct dm_curve *c;
	double *D, a, b, t0, t_hint, t_search, t_print, sum = 0;
	long n, i;
	int d, w, hint = -1;

	if (argc != 4) {
		fprintf(stderr, "usage: eval_floor K N FILE\n");
		return 2;
	}
	d = atoi(argv[1]);
	n = atol(argv[2]);
	if (n < 2 || dm_read_path(argv[3], &doc, &e) < 0 || doc.nobj < 1 ||
	    doc.obj[0].kind != DM_OBJ_CURVE) {
		fprintf(stderr, "eval_floor: bad input\n");
		return 1;
	}
	c = &doc.obj[0].curve;
	a = curve_tmin(c);
	b = curve_tmax(c);
	w = 3 * (d + 1);
	if ((D = malloc(sizeof *D * (size_t)w * (size_t)n)) == NULL)
		return 1;
	/* in process, into one row (as dmeval does), with the hint, then without */
	t0 = now();
	for (i = 0; i < n; i++) {
		double t = param(a, b, i, n), x[3 * 25];
		if (d == 0)
			curve_point_at(c, t, &hint, x);
		else
			curve_derivs_at(c, t, d, &hint, x);
		sum += x[0];
	}
	t_hint = now() - t0;
	t0 = now();
	for (i = 0; i < n; i++) {
		double t = param(a, b, i, n), x[3 * 25];
		if (d == 0)
			curve_point(c, t, x);
		else
			curve_derivs(c, t, d, x);
		sum += x[0];
	}
	t_search = now() - t0;
	/* the numbers to print, computed outside the clock */
	for (i = 0; i < n; i++) {
		double t = param(a, b, i, n);
		if (d == 0)
			curve_point_at(c, t, &hint, D + w * i);
		else
			curve_derivs_at(c, t, d, &hint, D + w * i);
	}
	t0 = now();
	if (out_open(&o, NULL, &e) < 0)
		return 1;
	for (i = 0; i < n; i++) {
		out_nums(&o, D + w * i, w);
		out_char(&o, '\n');
	}
	if (out_close(&o, 1, &e) < 0)
		return 1;
	t_print = now() - t0;
	fprintf(stderr, "%.2f %.2f %.6f%s\n", t_hint / n * 1e9, t_search / n * 1e9,
	    t_print, sum == 12345.678 ? " " : "");
	free(D);
	dm_doc_free(&doc);
	return 0;
}
