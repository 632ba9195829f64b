/*
 * fuzz_invert - libFuzzer harness for point inversion (curve_invert,
 * NURBS Book sec. 6.1), the path of "dmeval -p", which fuzz_dmeval cannot
 * drive (dmeval keeps -p options in a static array).
 *
 * The first 6 bytes give the point (three 16-bit integers / 64), the rest
 * is a dm stream.  For every curve read, the parameter returned must lie
 * in the domain, the distance must be finite and equal |C(t) - X|, and it
 * must be no worse than the distance to the curve at the domain's ends
 * and at every knot: the coarse search samples those, so a larger answer
 * means the iteration walked away from a better point.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "format.h"
#include "invert.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

static double
dist(const double a[3], const double b[3])
{
	return hypot(hypot(a[0] - b[0], a[1] - b[1]), a[2] - b[2]);
}

static void
check(const struct dm_curve *c, const double x[3])
{
	double t, d, pt[3], q[3], best, lo = curve_tmin(c), hi = curve_tmax(c), scale;
	int i;

	t = curve_invert(c, x, &d);
	if (!(t >= lo && t <= hi)) {
		fprintf(stderr, "fuzz_invert: t = %.17g outside [%.17g, %.17g]\n", t, lo, hi);
		abort();
	}
	curve_point(c, t, pt);
	if (!isfinite(pt[0]) || !isfinite(pt[1]) || !isfinite(pt[2]))
		return;		/* the curve itself overflows: nothing to compare */
	/*
	 * Known: beyond sqrt(DBL_MAX) curve_invert's squared distance
	 * overflows (tests/bad/EXPECT, dmeval -p 1e300,1e300,0); skipped here
	 * so that the harness looks further.
	 */
	if (dist(pt, x) > 1e150)
		return;
	if (!isfinite(d) || fabs(d - dist(pt, x)) > 1e-9 * (1 + d)) {
		fprintf(stderr, "fuzz_invert: distance %.17g, |C(t) - X| = %.17g\n", d, dist(pt, x));
		abort();
	}
	scale = 1 + fabs(x[0]) + fabs(x[1]) + fabs(x[2]);
	best = INFINITY;
	for (i = c->p; i <= c->n; i++) {
		curve_point(c, c->U[i], q);
		if (dist(q, x) < best)
			best = dist(q, x);
	}
	if (d > best + 1e-9 * scale) {
		fprintf(stderr, "fuzz_invert: distance %.17g at t = %.17g, but a knot's "
		    "curve point is at %.17g\n", d, t, best);
		abort();
	}
}

int
LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	struct dm_doc doc;
	struct dm_err e;
	double x[3];
	FILE *f;
	int i;

	if (size < 7)
		return 0;
	for (i = 0; i < 3; i++)
		x[i] = (double)(short)(data[2 * i] | data[2 * i + 1] << 8) / 64;
	if ((f = fmemopen((void *)(data + 6), size - 6, "r")) == NULL)
		abort();
	if (dm_read(f, "<fuzz>", &doc, &e) == 0) {
		for (i = 0; i < doc.nobj; i++)
			if (doc.obj[i].kind == DM_OBJ_CURVE)
				check(&doc.obj[i].curve, x);
		dm_doc_free(&doc);
	}
	fclose(f);
	return 0;
}
