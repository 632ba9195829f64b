/*
 * revolve.c - the surface of revolution, The NURBS Book A8.1.
 *
 * A8.1 builds the circle of each profile control point from rational
 * quadratic arcs of at most 90 degrees; with the same knots and arc
 * weights for every point, S(u, v) = R(v) C(u) for the rotation R(v)
 * that the arcs trace (R is affine, so it commutes with the rational
 * combination of the profile's points).  Here the arc points are placed
 * directly, P_ij = O_i + a_j X_i + b_j Y_i, with (a_j, b_j) the control
 * points of the unit arc: no tangent-line intersection (A8.1's
 * Intersect3DLines), so a profile point on the axis (X_i = 0) needs no
 * special case, and a profile crossing the axis simply turns the other
 * way round it.
 */
#include <math.h>

#include "num.h"
#include "revolve.h"
#include "sweep.h"

#define PI 3.141592653589793238462643383279502884

/*
 * cos and sin of an angle in degrees, exact at the multiples of 90 so
 * that a full turn ends exactly where it began (the seam closes) and the
 * quarter points have no 6e-17 residue.
 */
static void
cos_sin_deg(double deg, double *c, double *s)
{
	static const double quarter[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
	double q = deg / 90;

	if (q == floor(q) && fabs(q) < 1e9) {
		int k = (int)fmod(q, 4);

		if (k < 0)
			k += 4;
		*c = quarter[k][0];
		*s = quarter[k][1];
		return;
	}
	*c = cos(deg * (PI / 180));
	*s = sin(deg * (PI / 180));
}

int
revolve_check(const double o[3], const double d[3], double degrees,
    struct dm_err *e)
{
	double len;
	int k;

	for (k = 0; k < 3; k++)
		if (!isfinite(o[k]) || !isfinite(d[k]))
			return dm_errf(e, NULL, 0, "axis is not finite");
	len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
	if (!(len > 0) || !isfinite(len))
		return dm_errf(e, NULL, 0,
		    "axis direction has zero length (or one too small or large to normalise)");
	if (!(degrees > 0 && degrees <= 360))
		return dm_errf(e, NULL, 0,
		    "angle %s is outside (0, 360] degrees", num_text(degrees).s);
	return 0;
}

int
revolve_curve(const struct dm_curve *c, const double o[3], const double d[3],
    double degrees, struct dm_surface *s, struct dm_err *e)
{
	double t[3], len, arc, half, ca, sa, den, a[9], b[9], wa[9];
	int narcs, nv, i, j, k;

	if (revolve_check(o, d, degrees, e) < 0)
		return -1;
	len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
	for (k = 0; k < 3; k++)
		t[k] = d[k] / len;

	/* A8.1: the number of arcs, each at most 90 degrees */
	narcs = degrees <= 90 ? 1 : degrees <= 180 ? 2 : degrees <= 270 ? 3 : 4;
	nv = 2 * narcs + 1;
	arc = degrees / narcs;

	/*
	 * The unit arc: end points e_j at j * arc with weight 1; the middle
	 * point of each arc where the end tangents meet, on the bisector at
	 * distance 1 / cos(arc / 2), that is (e_j + e_j+1) / (1 + cos arc),
	 * with weight cos(arc / 2) (NURBS Book eq. 7.33).  Written so, a
	 * quarter arc's corner is (1, 1) exactly.
	 */
	cos_sin_deg(arc / 2, &half, &sa);
	cos_sin_deg(arc, &ca, &sa);
	den = 1 + ca;
	for (j = 0; j <= narcs; j++) {
		cos_sin_deg(j * arc, &a[2 * j], &b[2 * j]);
		wa[2 * j] = 1;
	}
	for (j = 0; j < narcs; j++) {
		a[2 * j + 1] = (a[2 * j] + a[2 * j + 2]) / den;
		b[2 * j + 1] = (b[2 * j] + b[2 * j + 2]) / den;
		wa[2 * j + 1] = half;
	}

	if (sweep_alloc(c, nv, 2, 1, s, e) < 0)
		return -1;
	/* V: a double knot between arcs, as A8.1 */
	for (k = 0; k < 3; k++) {
		s->V[k] = 0;
		s->V[nv + k] = 1;
	}
	for (j = 1; j < narcs; j++)
		s->V[1 + 2 * j] = s->V[2 + 2 * j] = (double)j / narcs;

	for (i = 0; i < c->n; i++) {
		const double *p = c->P + 4 * i;
		double x[3], y[3], h, centre[3];

		/* centre on the axis, X to the point, Y = T x X */
		h = (p[0] - o[0]) * t[0] + (p[1] - o[1]) * t[1] + (p[2] - o[2]) * t[2];
		for (k = 0; k < 3; k++) {
			centre[k] = o[k] + h * t[k];
			x[k] = p[k] - centre[k];
		}
		y[0] = t[1] * x[2] - t[2] * x[1];
		y[1] = t[2] * x[0] - t[0] * x[2];
		y[2] = t[0] * x[1] - t[1] * x[0];
		for (j = 0; j < nv; j++) {
			double *q = s->P + 4 * ((long)i * nv + j);

			for (k = 0; k < 3; k++)
				q[k] = centre[k] + a[j] * x[k] + b[j] * y[k];
			q[3] = p[3] * wa[j];
		}
		/* a full turn: the seam row is the first row, bit for bit */
		if (degrees == 360)
			for (k = 0; k < 3; k++)
				s->P[4 * ((long)i * nv + nv - 1) + k] = s->P[4 * (long)i * nv + k];
	}
	return 0;
}

static int
revolve_one(const struct dm_curve *c, const void *arg, struct dm_surface *s,
    struct dm_err *e)
{
	const struct revolve_opts *a = arg;

	return revolve_curve(c, a->o, a->d, a->degrees, s, e);
}

int
revolve_doc(const struct dm_doc *in, const void *opts, struct dm_doc *out,
    struct dm_err *e)
{
	return sweep_doc(in, revolve_one, opts, out, e);
}
