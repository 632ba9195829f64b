/*
 * eval_only - the arithmetic of "dmeval -n N" without the printing: reads
 * the curve the same way, evaluates the same N parameters and sums them.
 * Its time beside dmeval's tells the share that printing takes.
 */
#include <stdio.h>
#include <stdlib.h>

#include "format.h"

int
main(int argc, char **argv)
{
	struct dm_doc doc;
	struct dm_err e;
	double sum = 0, pt[3], a, b;
	long n = argc > 1 ? atol(argv[1]) : 1000000, i;

	if (dm_read(stdin, "<stdin>", &doc, &e) < 0 || doc.nobj < 1) {
		fprintf(stderr, "eval_only: bad input\n");
		return 1;
	}
	a = curve_tmin(&doc.obj[0].curve);
	b = curve_tmax(&doc.obj[0].curve);
	for (i = 0; i < n; i++) {
		double t = i == n - 1 ? b : a + (b - a) * ((double)i / (double)(n - 1));
		curve_point(&doc.obj[0].curve, t, pt);
		sum += pt[0] + pt[1] + pt[2];
	}
	printf("%g\n", sum);
	dm_doc_free(&doc);
	return 0;
}
