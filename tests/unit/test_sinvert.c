/*
 * test_sinvert.c - surface point inversion against brute force: a dense
 * grid over the whole domain, its best sample polished by a compass
 * search that only ever accepts a nearer point.  surface_invert must be at
 * least as near (to rounding), its point must be on the surface at the
 * parameters it returns, inside the domain.  Random surfaces of degrees 1
 * to 4, rational and not, with repeated knots; a saddle, whose nearest
 * point to a point above its centre is known in closed form; points far
 * away; and a tie, which must go to the smallest (u, v).
 */
#include <math.h>
#include <string.h>

#include "invert.h"
#include "surface.h"
#include "tap.h"

static double
dist_at(const struct dm_surface *s, double u, double v, const double x[3])
{
	double S[3];

	surface_point(s, u, v, S);
	return dist3(S, x);
}

/* Brute force: a grid of g x g, then a compass search from its best point. */
static double
brute(const struct dm_surface *s, const double x[3], int g, double *bu, double *bv)
{
	double u0 = surface_umin(s), u1 = surface_umax(s);
	double v0 = surface_vmin(s), v1 = surface_vmax(s);
	double best = INFINITY, hu, hv;
	int i, j, k;

	for (i = 0; i <= g; i++)
		for (j = 0; j <= g; j++) {
			double u = u0 + (u1 - u0) * i / g, v = v0 + (v1 - v0) * j / g;
			double d = dist_at(s, u, v, x);

			if (d < best) {
				best = d;
				*bu = u;
				*bv = v;
			}
		}
	hu = (u1 - u0) / g;
	hv = (v1 - v0) / g;
	while (hu > 1e-15 * (u1 - u0) || hv > 1e-15 * (v1 - v0)) {
		int moved = 0;
		static const int dir[8][2] = {{1,0},{-1,0},{0,1},{0,-1},{1,1},{1,-1},{-1,1},{-1,-1}};

		for (k = 0; k < 8; k++) {
			double u = fmin(fmax(*bu + dir[k][0] * hu, u0), u1);
			double v = fmin(fmax(*bv + dir[k][1] * hv, v0), v1);
			double d = dist_at(s, u, v, x);

			if (d < best) {
				best = d;
				*bu = u;
				*bv = v;
				moved = 1;
			}
		}
		if (!moved) {
			hu /= 2;
			hv /= 2;
		}
	}
	return best;
}

/* Clamped knots: p + 1 ends, interior knots random, some repeated. */
static void
random_knots(double *U, int n, int p)
{
	int i, m = n + p + 1;

	for (i = 0; i <= p; i++) {
		U[i] = 0;
		U[m - 1 - i] = 1;
	}
	for (i = p + 1; i < n; i++)
		U[i] = rnd();
	for (i = p + 1; i < n; i++) {	/* sort the interior */
		int j;
		for (j = i + 1; j < n; j++)
			if (U[j] < U[i]) {
				double t = U[i];
				U[i] = U[j];
				U[j] = t;
			}
	}
	if (p >= 2 && n - p - 1 >= 2 && rnd() < 0.3)
		U[p + 2] = U[p + 1];	/* a double knot: at most p, as dm(5) allows */
}

static void
random_surface(struct dm_surface *s, int rational)
{
	int p = rnd_int(1, 4), q = rnd_int(1, 4);
	int nu = p + 1 + rnd_int(0, 3), nv = q + 1 + rnd_int(0, 3), i;

	if (surface_alloc(s, nu, nv, p, q, NULL) < 0)
		abort();
	random_knots(s->U, nu, p);
	random_knots(s->V, nv, q);
	for (i = 0; i < nu * nv; i++) {
		s->P[4 * i] = (double)(i / nv) + rnd_in(-0.5, 0.5);
		s->P[4 * i + 1] = (double)(i % nv) + rnd_in(-0.5, 0.5);
		s->P[4 * i + 2] = rnd_in(-2, 2);
		s->P[4 * i + 3] = rational ? rnd_in(0.2, 5) : 1;
	}
	s->rational = rational;
}

static int
check(const struct dm_surface *s, const double x[3], const char *what, int g)
{
	double u, v, d, bu = 0, bv = 0, db, dd;
	int rc = surface_invert(s, x, &u, &v, &d);

	db = brute(s, x, g, &bu, &bv);
	dd = dist_at(s, u, v, x);
	if (rc == 0 && u >= surface_umin(s) && u <= surface_umax(s) &&
	    v >= surface_vmin(s) && v <= surface_vmax(s) &&
	    fabs(dd - d) <= 1e-12 * fmax(1, d) && d <= db + 1e-9 * fmax(1, db))
		return 1;
	diag("%s: x (%.17g, %.17g, %.17g): got (%.17g, %.17g) d %.17g (recomputed %.17g); brute (%.17g, %.17g) d %.17g",
	    what, x[0], x[1], x[2], u, v, d, dd, bu, bv, db);
	return 0;
}

int
main(void)
{
	struct dm_surface s;
	double x[3], u, v, d;
	int t, bad, i;

	/* Random surfaces and points near them. */
	for (bad = 0, t = 0; t < 200; t++) {
		random_surface(&s, t % 2);
		x[0] = rnd_in(-1, s.nu);
		x[1] = rnd_in(-1, s.nv);
		x[2] = rnd_in(-3, 3);
		bad += !check(&s, x, t % 2 ? "rational" : "polynomial", 200);
		surface_free(&s);
	}
	ok(bad == 0, "200 random surfaces: as near as brute force (%d misses)", bad);

	/* Points far away: the nearest point is still found, and finite. */
	for (bad = 0, t = 0; t < 40; t++) {
		random_surface(&s, t % 2);
		for (i = 0; i < 3; i++)
			x[i] = rnd_in(-1, 1) * 1e6;
		bad += !check(&s, x, "far", 100);
		surface_free(&s);
	}
	ok(bad == 0, "40 points 1e6 away: as near as brute force (%d misses)", bad);

	/*
	 * The saddle z = x^2 - y^2 on [-1, 1]^2, biquadratic: (x, y) = (2u - 1,
	 * 2v - 1), the control points' z the Bezier form of x^2 (1, -1, 1)
	 * less that of y^2.  From (0, 0, h), 0 < h < 1/2: on the surface,
	 * |S - x|^2 = x^2 + y^2 + (x^2 - y^2 - h)^2, which is h^2 at the centre;
	 * it has no other stationary point with x^2 = h - 1/2 < 0, so the centre
	 * is nearest.  From (0, 0, 1): the minimum is at y = 0, x^2 = 1/2,
	 * distance sqrt(1/2 + 1/4) = sqrt(3)/2, at u = (1 -+ sqrt(1/2)) / 2,
	 * v = 1/2; the tie goes to the smaller u.
	 */
	if (surface_alloc(&s, 3, 3, 2, 2, NULL) < 0)
		abort();
	{
		static const double U[] = {0, 0, 0, 1, 1, 1};
		static const double bx[3] = {-1, 0, 1}, bz[3] = {1, -1, 1};
		int j;

		memcpy(s.U, U, sizeof U);
		memcpy(s.V, U, sizeof U);
		for (i = 0; i < 3; i++)
			for (j = 0; j < 3; j++) {
				double *P = s.P + 4 * (3 * i + j);

				P[0] = bx[i];
				P[1] = bx[j];
				P[2] = bz[i] - bz[j];
				P[3] = 1;
			}
	}
	x[0] = x[1] = 0;
	x[2] = 0.25;
	i = surface_invert(&s, x, &u, &v, &d);
	ok(i == 0 && fabs(u - 0.5) < 1e-8 && fabs(v - 0.5) < 1e-8 && fabs(d - 0.25) < 1e-15,
	    "saddle, from above the centre: the centre (%.17g, %.17g) d %.17g", u, v, d);
	x[2] = 1;
	i = surface_invert(&s, x, &u, &v, &d);
	ok(i == 0 && fabs(d - sqrt(3) / 2) < 1e-14 &&
	    fabs(u - (1 - sqrt(0.5)) / 2) < 1e-7 && fabs(v - 0.5) < 1e-7,
	    "saddle, from (0, 0, 1): d = sqrt(3)/2 at the smaller u of the two (%.17g, %.17g) d %.17g", u, v, d);
	ok(check(&s, x, "saddle", 400), "saddle: as near as brute force");
	x[0] = 3;
	x[1] = -2;
	x[2] = 5;
	ok(check(&s, x, "saddle outside", 400), "saddle, a point beyond a corner: as near as brute force");
	/*
	 * (-2, -2, 0) lies in the corner (-1, -1, 0)'s normal cone: its offset
	 * (-1, -1, 0) has a negative product with both Su = (2, 0, -4) and
	 * Sv = (0, 2, 4) there, so the corner itself is the answer.
	 */
	x[0] = x[1] = -2;
	x[2] = 0;
	i = surface_invert(&s, x, &u, &v, &d);
	ok(i == 0 && u == 0 && v == 0 && fabs(d - sqrt(2)) < 1e-15,
	    "beyond the corner (-1, -1, 0): u = v = 0 exactly, d = sqrt 2 (%.17g, %.17g, %.17g)", u, v, d);
	ok(check(&s, x, "saddle corner", 400), "beyond the corner: as near as brute force");
	surface_free(&s);
	return tap_done("test_sinvert");
}
