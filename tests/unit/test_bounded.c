/*
 * test_bounded.c - curve_bounded and surface_bounded (the proofs that let
 * dmeval stream with no dry run): sound - wherever they say 1, every
 * value computed at many parameters, the knots and the ends among them,
 * is finite, over curves scaled from ordinary to the edge of overflow
 * in coordinates, weights and span lengths - and not idle: ordinary
 * curves are proven, and the cases that overflow are not.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "basis.h"
#include "curve.h"
#include "dmlimits.h"
#include "surface.h"
#include "objects.h"
#include "tap.h"

/* Every derivative up to d at 2000 parameters and at each knot finite. */
static int
curve_finite_at(const struct dm_curve *c, int d)
{
	double D[3 * (DM_MAXDEG + 1)], a = curve_tmin(c), b = curve_tmax(c);
	int i, k;

	for (i = 0; i <= 2000 + c->n + c->p; i++) {
		double t = i <= 2000 ? a + (b - a) * i / 2000 : c->U[i - 2001];
		curve_derivs(c, t, d, D);
		if (d == 0)
			curve_point(c, t, D);
		for (k = 0; k < 3 * (d + 1); k++)
			if (!isfinite(D[k]))
				return 0;
	}
	return 1;
}

static int
surface_finite_at(const struct dm_surface *s, int d)
{
	double D[3 * (DM_MAXDEG + 1) * (DM_MAXDEG + 2) / 2];
	int i, j, k;

	for (i = 0; i <= 40; i++)
		for (j = 0; j <= 40; j++) {
			double u = surface_umin(s) + (surface_umax(s) - surface_umin(s)) * i / 40;
			double v = surface_vmin(s) + (surface_vmax(s) - surface_vmin(s)) * j / 40;
			surface_derivs(s, u, v, d, D);
			for (k = 0; k < 3 * (d + 1) * (d + 2) / 2; k++)
				if (!isfinite(D[k]))
					return 0;
		}
	return 1;
}

int
main(void)
{
	double U[12], P[4 * 8], SP[4 * 8 * 8];
	struct dm_curve c;
	struct dm_surface s;
	int i, d, e, r, unsound = 0, proven = 0, tried = 0, finite_unproven = 0;

	/* a cubic of 8 points, spans 1e-e long, points up to 10^x, weights 10^-w */
	for (e = 0; e <= 320; e += 8)
		for (r = 0; r <= 1; r++)
			for (d = 0; d <= 3; d++) {
				int x;
				for (x = 0; x <= 308; x += 11) {
					double h = pow(10, -e), sc = pow(10, x);
					for (i = 0; i < 12; i++)
						U[i] = i < 4 ? 0 : i > 7 ? 5 * h : (i - 3) * h;
					for (i = 0; i < 8; i++) {
						P[4 * i] = sc * (i % 3 - 1);
						P[4 * i + 1] = sc * sin(i);
						P[4 * i + 2] = 0;
						P[4 * i + 3] = r ? pow(10, -(i % 4) * (double)x / 4) : 1;
					}
					make_curve(&c, 8, 3, U, P, r);
					tried++;
					if (curve_bounded(&c, d)) {
						proven++;
						if (!curve_finite_at(&c, d)) {
							if (!unsound++)
								diag("span 1e-%d, points 1e%d, rational %d, d %d: proven, not finite", e, x, r, d);
						}
					} else if (curve_finite_at(&c, d))
						finite_unproven++;
					curve_free(&c);
				}
			}
	ok(unsound == 0, "curve_bounded: %d of %d curves proven, every one finite", proven, tried);
	diag("%d finite curves not proven (the bound is not tight)", finite_unproven);

	/* ordinary curves are proven; the overflowing ones are not */
	for (i = 0; i < 12; i++)
		U[i] = i < 4 ? 0 : i > 7 ? 1 : (i - 3) / 5.0;
	for (i = 0; i < 8; i++) {
		P[4 * i] = i;
		P[4 * i + 1] = sin(i);
		P[4 * i + 2] = cos(i);
		P[4 * i + 3] = 1 + 0.5 * sin(i);
	}
	make_curve(&c, 8, 3, U, P, 1);
	ok(curve_bounded(&c, 0) && curve_bounded(&c, 2) && curve_bounded(&c, DM_MAXDEG),
	    "an ordinary NURBS curve is proven finite at orders 0, 2 and %d", DM_MAXDEG);
	c.U[7] = c.U[8] = 1 - 0x1p-53 * 0;	/* the last span empty: still fine */
	c.U[4] = 1e-320;			/* a subnormal first span: 1 / span overflows */
	ok(!curve_bounded(&c, 0) && !curve_finite_at(&c, 0),
	    "a subnormal span: not proven (and a value does overflow)");
	curve_free(&c);

	/* surfaces */
	{
		static const double SU[] = { 0, 0, 0, 1, 2, 3, 4, 5, 6, 6, 6 };
		unsound = proven = tried = 0;
		for (e = 0; e <= 320; e += 16)
			for (r = 0; r <= 1; r++)
				for (d = 0; d <= 2; d++) {
					double SV[11];
					for (i = 0; i < 11; i++)
						SV[i] = SU[i] * pow(10, -e);
					for (i = 0; i < 64; i++) {
						SP[4 * i] = i % 8;
						SP[4 * i + 1] = i / 8;
						SP[4 * i + 2] = sin(i);
						SP[4 * i + 3] = r ? 1 + 0.5 * cos(i) : 1;
					}
					make_surface(&s, 8, 8, 2, 2, SU, SV, SP, r);
					tried++;
					if (surface_bounded(&s, d)) {
						proven++;
						unsound += !surface_finite_at(&s, d);
					}
					surface_free(&s);
				}
		ok(unsound == 0 && proven > tried / 2,
		    "surface_bounded: %d of %d surfaces proven, every one finite", proven, tried);
	}
	return tap_done("test_bounded");
}
