/*
 * sisl_eval - SISL's evaluation beside dm's (tests/bench/floor.sh, built
 * only where libsisl-dev is installed): the first curve of FILE, read by
 * dm's reader, handed to SISL (newCurve, homogeneous coefficients for a
 * NURBS curve) and evaluated with s1221 and its left-knot hint at the N
 * parameters of "dmeval -n N", with derivatives up to K.  Prints the CPU
 * nanoseconds per point.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <sisl.h>

#include "format.h"

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

int
main(int argc, char **argv)
{
	struct dm_doc doc;
	struct dm_err e;
	const struct dm_curve *c;
	SISLCurve *sc;
	double *coef, a, b, t0, sum = 0, D[4 * 25];
	long n, i;
	int d, j, k, left = 0, stat, dim;

	if (argc != 4) {
		fprintf(stderr, "usage: sisl_eval K N FILE\n");
		return 2;
	}
	d = atoi(argv[1]);
	n = atol(argv[2]);
	if (n < 2 || dm_read_path(argv[3], &doc, &e) < 0 || doc.nobj < 1 ||
	    doc.obj[0].kind != DM_OBJ_CURVE)
		return 1;
	c = &doc.obj[0].curve;
	dim = c->rational ? 4 : 3;
	if ((coef = malloc(sizeof *coef * 4 * (size_t)c->n)) == NULL)
		return 1;
	for (i = 0; i < c->n; i++)
		for (k = 0; k < dim; k++)
			coef[dim * i + k] = k < 3 && c->rational ?
			    c->P[4 * i + k] * c->P[4 * i + 3] : c->P[4 * i + k];
	sc = newCurve(c->n, c->p + 1, c->U, coef, c->rational ? 2 : 1, 3, 1);
	if (sc == NULL)
		return 1;
	a = curve_tmin(c);
	b = curve_tmax(c);
	t0 = now();
	for (i = 0; i < n; i++) {
		double t = i == 0 ? a : i == n - 1 ? b : a + (b - a) * ((double)i / (double)(n - 1));
		s1221(sc, d, t, &left, D, &stat);
		for (j = 0; j < 3 * (d + 1); j++)
			sum += D[j];
	}
	printf("%.1f\n", (now() - t0) / n * 1e9 + (sum == 1234.5678 ? 1e-9 : 0));
	freeCurve(sc);
	free(coef);
	dm_doc_free(&doc);
	return 0;
}
