/*
 * printf_eval - the job of "dmeval -n N FILE" done the usual way: the same
 * curve read the same way, the same N parameters, the same curve_point,
 * then printf("%.17g") per number.  tests/bench/num.sh times it beside
 * dmeval; the difference is the number printing (src/lib/base/num.c, src/lib/io/out.c).
 */
#include <stdio.h>
#include <stdlib.h>

#include "format.h"

int
main(int argc, char **argv)
{
	struct dm_doc doc;
	struct dm_err e;
	const struct dm_curve *c;
	double pt[3], a, b;
	long n, i;

	if (argc != 3) {
		fprintf(stderr, "usage: printf_eval N FILE\n");
		return 2;
	}
	n = atol(argv[1]);
	if (n < 2 || dm_read_path(argv[2], &doc, &e) < 0 || doc.nobj < 1 ||
	    doc.obj[0].kind != DM_OBJ_CURVE) {
		fprintf(stderr, "printf_eval: bad input\n");
		return 1;
	}
	c = &doc.obj[0].curve;
	a = curve_tmin(c);
	b = curve_tmax(c);
	for (i = 0; i < n; i++) {
		/* dmeval's parameters: the ends exactly, else a + (b - a) i/(n-1) */
		double t = i == 0 ? a : i == n - 1 ? b :
		    a + (b - a) * ((double)i / (double)(n - 1));

		curve_point(c, t, pt);
		printf("%.17g %.17g %.17g\n", pt[0], pt[1], pt[2]);
	}
	dm_doc_free(&doc);
	return ferror(stdout) || fflush(stdout) ? 1 : 0;
}
