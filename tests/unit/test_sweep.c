/*
 * test_sweep.c - surfaces of revolution (revolve.h) and extrusion
 * (extrude.h) against independent truths:
 *  - every surface point S(u, v) of a revolution lies at the distance from
 *    the axis and the height along it of the profile point C(u), both
 *    computed here from curve_point, for rational and non-rational
 *    profiles, a point on the axis, a profile crossing it, three axes and
 *    the angles 90, 180, 270, 360, 137 and 1;
 *  - S(u, 0) = C(u) and S(u, 1) = C(u) turned by the angle, the rotation
 *    written here independently (Rodrigues' formula);
 *  - the angle of S(u, v) about the axis grows with v;
 *  - a full turn closes: the seam row of control points is the first row;
 *  - extrusion: S(u, v) = C(u) + v d at every sample;
 *  - the refused inputs: zero axis, angles 0, -1, 360.5, zero vector.
 */
#include <math.h>
#include <string.h>

#include "curve.h"
#include "extrude.h"
#include "objects.h"
#include "revolve.h"
#include "surface.h"
#include "tap.h"

#define PI 3.141592653589793238462643383279502884
#define TOL 1e-12

static double
dot3(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Height along the unit axis t through o and the radial vector of x. */
static void
cylindrical(const double *x, const double *o, const double *t, double *h, double *rad)
{
	double r[3];
	int k;

	for (k = 0; k < 3; k++)
		r[k] = x[k] - o[k];
	*h = dot3(r, t);
	for (k = 0; k < 3; k++)
		rad[k] = r[k] - *h * t[k];
}

/* Rodrigues: x turned by angle a (radians) about the unit axis t through o. */
static void
rotate(const double *x, const double *o, const double *t, double a, double *out)
{
	double r[3], c[3], d;
	int k;

	for (k = 0; k < 3; k++)
		r[k] = x[k] - o[k];
	c[0] = t[1] * r[2] - t[2] * r[1];
	c[1] = t[2] * r[0] - t[0] * r[2];
	c[2] = t[0] * r[1] - t[1] * r[0];
	d = dot3(t, r);
	for (k = 0; k < 3; k++)
		out[k] = o[k] + r[k] * cos(a) + c[k] * sin(a) + t[k] * d * (1 - cos(a));
}

static void
check_revolve(const char *what, const struct dm_curve *c, const double *o,
    const double *d, double deg)
{
	struct dm_surface s;
	struct dm_err e;
	double t[3], len, worst_r = 0, worst_h = 0, worst_end = 0, scale;
	int i, j, k, monotone = 1, nu = 23, nv = 41;

	len = sqrt(dot3(d, d));
	for (k = 0; k < 3; k++)
		t[k] = d[k] / len;
	if (!ok(revolve_curve(c, o, d, deg, &s, &e) == 0, "%s %g deg: revolves", what, deg))
		return;
	ok(s.q == 2 && s.p == c->p && s.nu == c->n &&
	    s.nv == 2 * (deg <= 90 ? 1 : deg <= 180 ? 2 : deg <= 270 ? 3 : 4) + 1,
	    "%s %g deg: degree 2 in v, arcs of at most 90 degrees", what, deg);
	scale = 1;
	for (i = 0; i < c->n; i++)
		for (k = 0; k < 3; k++)
			scale = fmax(scale, fabs(c->P[4 * i + k]) + fabs(o[k]));
	for (i = 0; i < nu; i++) {
		double u = curve_tmin(c) + (curve_tmax(c) - curve_tmin(c)) * i / (nu - 1);
		double cp[3], ch, crad[3], cr, prev = -1, rot[3];

		curve_point(c, u, cp);
		cylindrical(cp, o, t, &ch, crad);
		cr = sqrt(dot3(crad, crad));
		for (j = 0; j < nv; j++) {
			double v = (double)j / (nv - 1), sp[3], sh, srad[3], sr;

			surface_point(&s, u, v, sp);
			cylindrical(sp, o, t, &sh, srad);
			sr = sqrt(dot3(srad, srad));
			worst_r = fmax(worst_r, fabs(sr - cr));
			worst_h = fmax(worst_h, fabs(sh - ch));
			if (cr > 1e-6 * scale) {
				/* angle from the profile's radial direction, about t */
				double cx[3], ang;

				cx[0] = t[1] * crad[2] - t[2] * crad[1];
				cx[1] = t[2] * crad[0] - t[0] * crad[2];
				cx[2] = t[0] * crad[1] - t[1] * crad[0];
				ang = atan2(dot3(srad, cx) / cr, dot3(srad, crad) / cr);
				if (ang < -1e-9)
					ang += 2 * PI;
				if (j == nv - 1 && deg == 360)
					ang = 2 * PI;
				if (ang < prev - 1e-9)
					monotone = 0;
				prev = ang;
			}
			if (j == 0)
				worst_end = fmax(worst_end, dist3(sp, cp));
			if (j == nv - 1) {
				rotate(cp, o, t, deg * PI / 180, rot);
				worst_end = fmax(worst_end, dist3(sp, rot));
			}
		}
	}
	if (!ok(worst_r <= TOL * scale, "%s %g deg: radius kept", what, deg))
		diag("worst radius error %g", worst_r);
	if (!ok(worst_h <= TOL * scale, "%s %g deg: height kept", what, deg))
		diag("worst height error %g", worst_h);
	if (!ok(worst_end <= TOL * scale, "%s %g deg: v = 0 is the profile, v = 1 the profile turned", what, deg))
		diag("worst end error %g", worst_end);
	ok(monotone, "%s %g deg: the angle grows with v", what, deg);
	if (deg == 360) {
		int same = 1;

		for (i = 0; i < s.nu; i++)
			for (k = 0; k < 4; k++)
				if (s.P[4 * (i * s.nv) + k] != s.P[4 * (i * s.nv + s.nv - 1) + k])
					same = 0;
		ok(same, "%s 360 deg: the seam closes exactly", what);
	}
	surface_free(&s);
}

int
main(void)
{
	/* a cubic in 3D (not planar), its second point on the z axis */
	static const double U3[] = {0, 0, 0, 0, 0.3, 0.5, 1, 1, 1, 1};
	static const double P3[] = {
		1, 0, 0,  0, 0, 0.5,  2, 1, 1,  1.5, -1, 2,  0.5, 0.2, 3,  3, 0.1, 4,
	};
	/* the rational quarter circle x^2 + z^2 = 4 (weights 1, 1/sqrt2, 1) */
	static const double U2[] = {0, 0, 0, 1, 1, 1};
	static const double P2[] = {
		2, 0, 0, 1,  2, 0, 2, 0.70710678118654757,  0, 0, 2, 1,
	};
	/* a line crossing the z axis */
	static const double U1[] = {0, 0, 1, 1};
	static const double P1[] = { -1, 0, -1,  2, 0.5, 1 };
	static const double angles[] = { 90, 180, 270, 360, 137, 1 };
	static const double axes[][6] = {
		{ 0, 0, 0, 0, 0, 1 },		/* z */
		{ 0, 0, 0, 0, 1, 0 },		/* y */
		{ 1, 2, -1, 1, 1, 2 },		/* skew, through (1, 2, -1) */
		{ 0, 0, 0, 0, 0, -1e-3 },	/* z reversed, short */
	};
	struct dm_curve cubic, quarter, line;
	struct dm_surface s;
	struct dm_err e;
	double zero[3] = {0, 0, 0}, z[3] = {0, 0, 1};
	size_t a, x;
	int i, j, k;

	make_curve_xyz(&cubic, 6, 3, U3, P3);
	make_curve(&quarter, 3, 2, U2, P2, 1);
	make_curve_xyz(&line, 2, 1, U1, P1);

	for (x = 0; x < sizeof axes / sizeof axes[0]; x++)
		for (a = 0; a < sizeof angles / sizeof angles[0]; a++) {
			check_revolve("cubic", &cubic, axes[x], axes[x] + 3, angles[a]);
			check_revolve("rational", &quarter, axes[x], axes[x] + 3, angles[a]);
		}
	check_revolve("crossing", &line, zero, z, 360);
	check_revolve("crossing", &line, zero, z, 137);

	/* the quarter circle about z: a sphere of radius 2 */
	if (revolve_curve(&quarter, zero, z, 360, &s, &e) == 0) {
		double worst = 0, p[3];

		for (i = 0; i <= 20; i++)
			for (j = 0; j <= 20; j++) {
				surface_point(&s, i / 20.0, j / 20.0, p);
				worst = fmax(worst, fabs(sqrt(dot3(p, p)) - 2));
			}
		ok(worst < 1e-14, "quarter circle about z is the sphere of radius 2 (%g)", worst);
		ok(s.rational && s.V[0] == 0 && s.V[3] == 0.25 && s.V[4] == 0.25 &&
		    s.V[11] == 1, "full turn: knots 0 0 0 1/4 1/4 1/2 1/2 3/4 3/4 1 1 1");
		surface_free(&s);
	} else
		ok(0, "quarter circle about z revolves");

	ok(revolve_curve(&cubic, zero, zero, 90, &s, &e) < 0 &&
	    strstr(e.msg, "zero length") != NULL, "zero axis refused: %s", e.msg);
	ok(revolve_curve(&cubic, zero, z, 0, &s, &e) < 0, "angle 0 refused: %s", e.msg);
	ok(revolve_curve(&cubic, zero, z, -1, &s, &e) < 0, "angle -1 refused");
	ok(revolve_curve(&cubic, zero, z, 360.5, &s, &e) < 0, "angle 360.5 refused");

	/* extrusion */
	{
		double dv[3] = {0.5, -2, 3}, worst = 0;
		struct dm_curve *cs[2] = {&cubic, &quarter};

		for (x = 0; x < 2; x++) {
			if (!ok(extrude_curve(cs[x], dv, &s, &e) == 0, "extrude %zu", x))
				continue;
			ok(s.q == 1 && s.nv == 2 && s.rational == cs[x]->rational,
			    "extrude %zu: degree 1 in v, rational stays rational", x);
			for (i = 0; i <= 30; i++)
				for (j = 0; j <= 10; j++) {
					double u = curve_tmin(cs[x]) + (curve_tmax(cs[x]) - curve_tmin(cs[x])) * i / 30;
					double v = j / 10.0, cp[3], sp[3];

					curve_point(cs[x], u, cp);
					surface_point(&s, u, v, sp);
					for (k = 0; k < 3; k++)
						cp[k] += v * dv[k];
					worst = fmax(worst, dist3(cp, sp));
				}
			if (!ok(worst < 1e-13, "extrude %zu: S(u, v) = C(u) + v d", x))
				diag("worst %g", worst);
			surface_free(&s);
		}
		ok(extrude_curve(&cubic, zero, &s, &e) < 0 && strstr(e.msg, "zero") != NULL,
		    "zero extrusion vector refused: %s", e.msg);
	}
	curve_free(&cubic);
	curve_free(&quarter);
	curve_free(&line);
	return tap_done("test_sweep");
}
