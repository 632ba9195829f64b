/*
 * test_surface.c - surface evaluation (surface.h) against independent
 * truths: a bilinear patch and the polynomial patch (u, v, u^2 v) in
 * closed form (which also pins the order S, Su, Sv, Suu, Suv, Svv, ...);
 * Bezier patches of unequal degrees against the Bernstein form of their
 * hodographs; a rational cylinder (quadratic circle x line) at exact
 * radius; random surfaces against the tensor product of the Cox-de Boor
 * reference (refbasis.h); partial derivatives against central differences.
 */
#include <math.h>
#include <string.h>

#include "basis.h"
#include "dmlimits.h"
#include "objects.h"
#include "refbasis.h"
#include "surface.h"
#include "tap.h"

#define EPS 2.220446049250313e-16
#define PI 3.14159265358979323846
#define IDX(k, l) (((k) + (l)) * ((k) + (l) + 1) / 2 + (l))
#define MAXD 6
#define NDER ((MAXD + 1) * (MAXD + 2) / 2)

/*
 * Bilinear: S = (1-u)(1-v) P00 + (1-u) v P01 + u (1-v) P10 + u v P11 on
 * [0,1]^2; on [a,b] x [c,d] with s = (u-a)/(b-a), r = (v-c)/(d-c) the
 * derivatives get 1/(b-a) and 1/(d-c):
 *   Su = ((1-r)(P10-P00) + r(P11-P01)) / (b-a),
 *   Sv = ((1-s)(P01-P00) + s(P11-P10)) / (d-c),
 *   Suv = (P11 - P10 - P01 + P00) / ((b-a)(d-c)), Suu = Svv = 0.
 */
static void
test_bilinear(void)
{
	static const double P[] = {
		0, 0, 0, 1,	/* P00 */
		0, 1, 0.5, 1,	/* P01 */
		2, 0, 1, 1,	/* P10 */
		3, 2, -1, 1,	/* P11 */
	};
	const double a = 1, b = 3, c = -1, d = 0.5;
	const double U[] = { a, a, b, b }, V[] = { c, c, d, d };
	struct dm_surface s;
	double D[3 * NDER], pt[3], worst = 0;
	int i, j, k;

	make_surface(&s, 2, 2, 1, 1, U, V, P, 0);
	ok(surface_umin(&s) == a && surface_umax(&s) == b && surface_vmin(&s) == c &&
	    surface_vmax(&s) == d, "bilinear: domain [1, 3] x [-1, 0.5]");
	for (i = 0; i <= 20; i++)
		for (j = 0; j <= 20; j++) {
			double sp = i / 20.0, r = j / 20.0, u = a + (b - a) * sp, v = c + (d - c) * r;
			double want[3 * 6];

			for (k = 0; k < 3; k++) {
				double p00 = P[k], p01 = P[4 + k], p10 = P[8 + k], p11 = P[12 + k];

				want[k] = (1 - sp) * (1 - r) * p00 + (1 - sp) * r * p01 + sp * (1 - r) * p10 + sp * r * p11;
				want[3 + k] = ((1 - r) * (p10 - p00) + r * (p11 - p01)) / (b - a);
				want[6 + k] = ((1 - sp) * (p01 - p00) + sp * (p11 - p10)) / (d - c);
				want[9 + k] = 0;
				want[12 + k] = (p11 - p10 - p01 + p00) / ((b - a) * (d - c));
				want[15 + k] = 0;
			}
			surface_derivs(&s, u, v, 2, D);
			surface_point(&s, u, v, pt);
			for (k = 0; k < 6; k++)
				if (dist3(D + 3 * k, want + 3 * k) > worst)
					worst = dist3(D + 3 * k, want + 3 * k);
			if (dist3(pt, want) > worst)
				worst = dist3(pt, want);
		}
	ok(worst <= 1e-14, "bilinear patch: S, Su, Sv, Suu, Suv, Svv in closed form on a 21 x 21 grid (err %.2g)",
	    worst);
	/* outside the domain: clamped to it */
	surface_point(&s, a - 1, d + 1, pt);
	ok(pt[0] == P[4] && pt[1] == P[5] && pt[2] == P[6], "bilinear: S(u < umin, v > vmax) = S(umin, vmax) = P01");
	surface_free(&s);
}

/*
 * The patch of degrees 2 x 1 with S(u, v) = (u, v, u^2 v) on [0,1]^2:
 * in Bernstein form u = 0 B0 + 1/2 B1 + 1 B2, v = 0 B0 + 1 B1, and
 * u^2 v = B_{2,2}(u) B_{1,1}(v), so P(i,j) = (i/2, j, [i = 2 and j = 1]).
 * Its derivatives, in the documented order idx(k,l) = (k+l)(k+l+1)/2 + l:
 *   0 S = (u, v, u^2 v)   1 Su = (1, 0, 2uv)   2 Sv = (0, 1, u^2)
 *   3 Suu = (0, 0, 2v)    4 Suv = (0, 0, 2u)   5 Svv = 0
 *   6 Suuu = 0  7 Suuv = (0, 0, 2)  8 Suvv = 0  9 Svvv = 0
 */
static void
test_order(void)
{
	static const double U[] = { 0, 0, 0, 1, 1, 1 }, V[] = { 0, 0, 1, 1 };
	double P[4 * 6], D[3 * NDER], worst = 0;
	struct dm_surface s;
	int i, j, k;

	for (i = 0; i < 3; i++)
		for (j = 0; j < 2; j++) {
			double *c = P + 4 * (i * 2 + j);	/* v index fastest */

			c[0] = i / 2.0;
			c[1] = j;
			c[2] = i == 2 && j == 1;
			c[3] = 1;
		}
	make_surface(&s, 3, 2, 2, 1, U, V, P, 0);
	for (i = 0; i <= 10; i++)
		for (j = 0; j <= 10; j++) {
			double u = i / 10.0, v = j / 10.0;
			double want[30] = {
				u, v, u * u * v,  1, 0, 2 * u * v,  0, 1, u * u,
				0, 0, 2 * v,  0, 0, 2 * u,  0, 0, 0,
				0, 0, 0,  0, 0, 2,  0, 0, 0,  0, 0, 0,
			};

			surface_derivs(&s, u, v, 3, D);
			for (k = 0; k < 10; k++)
				if (dist3(D + 3 * k, want + 3 * k) > worst)
					worst = dist3(D + 3 * k, want + 3 * k);
		}
	ok(worst <= 1e-14,
	    "(u, v, u^2 v) patch: derivatives in the order S Su Sv Suu Suv Svv Suuu Suuv Suvv Svvv (err %.2g)", worst);
	surface_free(&s);
}

/* Bernstein polynomial B_{i,n}(x) directly. */
static double
bern(int n, int i, double x)
{
	double b = 1;
	int k;

	for (k = 1; k <= i; k++)
		b = b * (n - i + k) / k;
	return b * pow(x, i) * pow(1 - x, n - i);
}

/*
 * Bezier patches of degrees p x q (p != q, so a swapped index shows) on
 * [0,1]^2: d^(k+l) S / du^k dv^l = p!/(p-k)! q!/(q-l)!
 * sum_ij B_{i,p-k}(u) B_{j,q-l}(v) D^(k,l) P_ij, with D^(k,l) the k-th
 * forward difference in i and the l-th in j.
 */
static void
test_bezier(void)
{
	static const int deg[][2] = { { 3, 3 }, { 3, 2 }, { 1, 4 }, { 5, 2 }, { 2, 6 } };
	double U[16], V[16], P[4 * 64], Dk[4 * 64], D[3 * NDER];
	struct dm_surface s;
	size_t c;
	int p, q, i, j, k, l, t, x, r;

	for (c = 0; c < sizeof deg / sizeof deg[0]; c++) {
		double worst = 0;

		p = deg[c][0];
		q = deg[c][1];
		for (i = 0; i <= p; i++) {
			U[i] = 0;
			U[p + 1 + i] = 1;
		}
		for (j = 0; j <= q; j++) {
			V[j] = 0;
			V[q + 1 + j] = 1;
		}
		for (i = 0; i < (p + 1) * (q + 1); i++) {
			for (x = 0; x < 3; x++)
				P[4 * i + x] = rnd_in(-1, 1);
			P[4 * i + 3] = 1;
		}
		make_surface(&s, p + 1, q + 1, p, q, U, V, P, 0);
		for (t = 0; t < 40; t++) {
			double u = rnd(), v = rnd(), fk = 1;
			int d = p + q < MAXD ? p + q : MAXD;

			surface_derivs(&s, u, v, d, D);
			for (k = 0; k <= p && k <= d; k++) {
				double fl = 1;

				for (l = 0; l <= q && k + l <= d; l++) {
					double want[3] = { 0, 0, 0 }, scale = 0;

					/* D^(k,l) P: differences of the net, k in i, l in j */
					memcpy(Dk, P, sizeof(double) * 4 * (size_t)((p + 1) * (q + 1)));
					for (r = 0; r < k; r++)
						for (i = 0; i < p - r; i++)
							for (j = 0; j <= q; j++)
								for (x = 0; x < 3; x++)
									Dk[4 * (i * (q + 1) + j) + x] =
									    Dk[4 * ((i + 1) * (q + 1) + j) + x] -
									    Dk[4 * (i * (q + 1) + j) + x];
					for (r = 0; r < l; r++)
						for (i = 0; i <= p - k; i++)
							for (j = 0; j < q - r; j++)
								for (x = 0; x < 3; x++)
									Dk[4 * (i * (q + 1) + j) + x] =
									    Dk[4 * (i * (q + 1) + j + 1) + x] -
									    Dk[4 * (i * (q + 1) + j) + x];
					for (i = 0; i <= p - k; i++)
						for (j = 0; j <= q - l; j++) {
							double B = fk * fl * bern(p - k, i, u) * bern(q - l, j, v);

							for (x = 0; x < 3; x++) {
								want[x] += B * Dk[4 * (i * (q + 1) + j) + x];
								scale += fabs(B * Dk[4 * (i * (q + 1) + j) + x]);
							}
						}
					if (dist3(D + 3 * IDX(k, l), want) / (scale + 1e-300) > worst)
						worst = dist3(D + 3 * IDX(k, l), want) / (scale + 1e-300);
					fl *= q - l;
				}
				fk *= p - k;
			}
			/* orders above a degree vanish */
			for (k = 0; k <= d; k++)
				for (l = 0; k + l <= d; l++)
					if ((k > p || l > q) && dist3(D + 3 * IDX(k, l), (double[3]){ 0, 0, 0 }) != 0)
						worst = 1;
		}
		ok(worst <= 32 * (p + q + 2) * EPS,
		    "Bezier patch %d x %d: all partials up to order %d = Bernstein form of the differences (rel err %.2g)",
		    p, q, p + q < MAXD ? p + q : MAXD, worst);
		surface_free(&s);
	}
}

/*
 * A cylinder of radius 1 from z = -0.5 to 2: the rational quadratic full
 * circle in u (9 points, weights 1, sqrt(2)/2, ...) times a line in v.
 * |(x, y)| = 1 and z = -0.5 + 2.5 v exactly; Sv = (0, 0, 2.5), Svv = 0,
 * Suv = 0, and Su is tangent to the circle: (x, y) . Su = 0.
 */
static void
test_cylinder(void)
{
	static const double U[] = { 0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1 };
	static const double V[] = { 0, 0, 1, 1 };
	static const double xy[9][2] = {
		{ 1, 0 }, { 1, 1 }, { 0, 1 }, { -1, 1 }, { -1, 0 }, { -1, -1 }, { 0, -1 }, { 1, -1 }, { 1, 0 },
	};
	double P[4 * 18], D[3 * NDER], worst_r = 0, worst_z = 0, worst_d = 0;
	struct dm_surface s;
	int i, j, ns = tap_full() ? 1000 : 200;

	for (i = 0; i < 9; i++)
		for (j = 0; j < 2; j++) {
			double *c = P + 4 * (i * 2 + j);

			c[0] = xy[i][0];
			c[1] = xy[i][1];
			c[2] = j ? 2 : -0.5;
			c[3] = i % 2 ? sqrt(0.5) : 1;
		}
	make_surface(&s, 9, 2, 2, 1, U, V, P, 1);
	for (i = 0; i <= ns; i++)
		for (j = 0; j <= 20; j++) {
			double u = (double)i / ns, v = j / 20.0, e;

			surface_derivs(&s, u, v, 2, D);
			e = fabs(hypot(D[0], D[1]) - 1);
			if (e > worst_r)
				worst_r = e;
			e = fabs(D[2] - (-0.5 + 2.5 * v));
			if (e > worst_z)
				worst_z = e;
			e = fabs(D[0] * D[3] + D[1] * D[4]) + fabs(D[5]) + fabs(D[6]) + fabs(D[7]) +
			    fabs(D[8] - 2.5) + dist3(D + 12, (double[3]){ 0, 0, 0 }) +
			    dist3(D + 15, (double[3]){ 0, 0, 0 });
			if (e > worst_d)
				worst_d = e;
		}
	ok(worst_r <= 1e-14, "rational cylinder: radius 1 on a %d x 21 grid (worst %.2g)", ns + 1, worst_r);
	ok(worst_z <= 1e-14, "rational cylinder: z linear in v (worst %.2g)", worst_z);
	ok(worst_d <= 1e-12, "rational cylinder: Su tangent, Sv = (0, 0, 2.5), Suv = Svv = 0 (worst %.2g)", worst_d);
	surface_free(&s);
}

/*
 * Random surfaces against the tensor product of the reference basis:
 * non-rational, all partials up to order 3 as sum N^(k)_i(u) N^(l)_j(v) P_ij;
 * rational, the point A/w and the first partials (A_u - w_u S)/w,
 * (A_v - w_v S)/w by the quotient rule.
 */
static double Ru[4 * REF_MAXKNOTS], Rv[4 * REF_MAXKNOTS];

static void
test_reference(void)
{
	static double U[REF_MAXKNOTS], V[REF_MAXKNOTS], P[4 * 30 * 30];
	double D[3 * NDER];
	struct dm_surface s;
	int kind, rational, t, r, i, j, k, l, x, nu, nv, p, q;

	for (rational = 0; rational <= 1; rational++)
		for (kind = CLAMPED; kind <= MIXED; kind++) {
			double worst = 0;

			for (t = 0; t < 30; t++) {
				p = rnd_int(1, 6);
				q = rnd_int(1, 6);
				nu = p + 1 + rnd_int(0, 12);
				nv = q + 1 + rnd_int(0, 12);
				make_knots((enum kind)kind, nu, p, U);
				make_knots((enum kind)((kind + t) % 4), nv, q, V);
				for (i = 0; i < nu * nv; i++) {
					for (x = 0; x < 3; x++)
						P[4 * i + x] = rnd_in(-1, 1);
					P[4 * i + 3] = rational ? rnd_in(0.2, 5) : 1;
				}
				make_surface(&s, nu, nv, p, q, U, V, P, rational);
				for (r = 0; r < 20; r++) {
					double u = r == 0 ? U[p] : r == 1 ? U[nu] : rnd_in(U[p], U[nu]);
					double v = r == 0 ? V[nv] : r == 1 ? V[q] : rnd_in(V[q], V[nv]);
					double A[4 * 10], sc[10];

					surface_derivs(&s, u, v, 3, D);
					ref_ders(nu, p, 3, u, U, Ru);
					ref_ders(nv, q, 3, v, V, Rv);
					/* homogeneous partials up to order 3, and their scale */
					for (k = 0; k <= 3; k++)
						for (l = 0; k + l <= 3; l++) {
							double *a = A + 4 * IDX(k, l);

							a[0] = a[1] = a[2] = a[3] = 0;
							sc[IDX(k, l)] = 0;
							for (i = 0; i < nu; i++)
								for (j = 0; j < nv; j++) {
									const double *c = P + 4 * (i * nv + j);
									double nw = Ru[k * nu + i] * Rv[l * nv + j] * c[3];

									for (x = 0; x < 3; x++)
										a[x] += nw * c[x];
									a[3] += nw;
									sc[IDX(k, l)] += fabs(nw) * (fabs(c[0]) + fabs(c[1]) + fabs(c[2]) + 1);
								}
						}
					if (!rational) {
						for (k = 0; k < 10; k++) {
							double e = dist3(D + 3 * k, A + 4 * k) / sc[k];
							if (e > worst)
								worst = e;
						}
					} else {
						double S[3], Su[3], Sv[3], w = A[3], e, bound;

						for (x = 0; x < 3; x++) {
							S[x] = A[x] / w;
							Su[x] = (A[4 + x] - A[7] * S[x]) / w;
							Sv[x] = (A[8 + x] - A[11] * S[x]) / w;
						}
						e = dist3(D, S) / (sc[0] / w);
						if (e > worst)
							worst = e;
						/* the quotient rule's terms bound the rounding */
						bound = (sc[1] + fabs(A[7]) * sc[0] / w) / w;
						if ((e = dist3(D + 3, Su) / bound) > worst)
							worst = e;
						bound = (sc[2] + fabs(A[11]) * sc[0] / w) / w;
						if ((e = dist3(D + 6, Sv) / bound) > worst)
							worst = e;
					}
				}
				surface_free(&s);
			}
			ok(worst <= 64 * EPS * 14,
			    "%s surfaces, %s u knots: %s vs the Cox-de Boor tensor product (rel err %.2g)",
			    rational ? "rational" : "non-rational", kind_name[kind],
			    rational ? "S, Su, Sv" : "all partials to order 3", worst);
		}
}

/*
 * Rational surfaces: each partial of order k + l <= 3 against the central
 * difference, in u or in v, of one of order one less; the tolerance from
 * steps h and h/2 (Richardson) plus rounding, as in test_curve.
 */
static void
test_central_differences(void)
{
	static double U[REF_MAXKNOTS], V[REF_MAXKNOTS], P[4 * 20 * 20];
	double D[3 * NDER], Dp[3 * NDER], Dm[3 * NDER], worst = 0;
	struct dm_surface s;
	int t, r, i, k, l, x, nu, nv, p, q, su, sv, h2;

	for (t = 0; t < 40; t++) {
		p = rnd_int(1, 5);
		q = rnd_int(1, 5);
		nu = p + 1 + rnd_int(0, 8);
		nv = q + 1 + rnd_int(0, 8);
		make_knots((enum kind)(t % 4), nu, p, U);
		make_knots((enum kind)((t / 4) % 4), nv, q, V);
		for (i = 0; i < nu * nv; i++) {
			for (x = 0; x < 3; x++)
				P[4 * i + x] = rnd_in(-1, 1);
			P[4 * i + 3] = rnd_in(0.2, 5);
		}
		make_surface(&s, nu, nv, p, q, U, V, P, 1);
		for (r = 0; r < 5; r++) {
			double u = rnd_in(U[p], U[nu]), v = rnd_in(V[q], V[nv]), hu, hv;

			su = find_span(nu, p, u, U);
			sv = find_span(nv, q, v, V);
			u = U[su] + (U[su + 1] - U[su]) * rnd_in(0.2, 0.8);
			v = V[sv] + (V[sv + 1] - V[sv]) * rnd_in(0.2, 0.8);
			hu = (U[su + 1] - U[su]) * 1e-3;
			hv = (V[sv + 1] - V[sv]) * 1e-3;
			surface_derivs(&s, u, v, 3, D);
			for (k = 0; k <= 3; k++)
				for (l = 0; k + l <= 3; l++) {
					/* difference in u from (k-1, l), else in v from (k, l-1) */
					int inu = k > 0, from = inu ? IDX(k - 1, l) : IDX(k, l - 1);
					double cd[2][3], mag = 0, tol;

					if (k + l == 0)
						continue;
					for (h2 = 0; h2 < 2; h2++) {
						double hh = (inu ? hu : hv) / (h2 ? 2 : 1);
						double up = inu ? u + hh : u, um = inu ? u - hh : u;
						double vp = inu ? v : v + hh, vm = inu ? v : v - hh;
						double step = inu ? up - um : vp - vm;

						surface_derivs(&s, up, vp, 3, Dp);
						surface_derivs(&s, um, vm, 3, Dm);
						for (x = 0; x < 3; x++) {
							cd[h2][x] = (Dp[3 * from + x] - Dm[3 * from + x]) / step;
							if (fabs(Dp[3 * from + x]) > mag)
								mag = fabs(Dp[3 * from + x]);
						}
					}
					tol = dist3(cd[0], cd[1]) +
					    64 * (p + q + 2) * EPS * (mag + 1) / ((inu ? hu : hv) / 2);
					if (dist3(D + 3 * IDX(k, l), cd[1]) / tol > worst)
						worst = dist3(D + 3 * IDX(k, l), cd[1]) / tol;
				}
		}
		surface_free(&s);
	}
	ok(worst <= 1, "rational surfaces: partials to order 3 vs central differences (err/tol %.2g)", worst);
}

static void
test_alloc(void)
{
	struct dm_surface s;
	struct dm_err e;

	ok(surface_alloc(&s, 10, 10, DM_MAXDEG + 1, 2, &e) == -1 &&
	    surface_alloc(&s, 10, 10, 2, DM_MAXDEG + 1, &e) == -1 &&
	    surface_alloc(&s, 0, 4, 1, 1, &e) == -1 &&
	    surface_alloc(&s, 100000, 100000, 1, 1, &e) == -1,
	    "surface_alloc refuses degrees above the limit, an empty net, a net above DM_MAXCP");
	ok(surface_alloc(&s, 3, 4, 2, 3, &e) == 0 && s.nu == 3 && s.nv == 4 && s.p == 2 && s.q == 3,
	    "surface_alloc: a 3 x 4 net of degrees 2, 3");
	surface_free(&s);
	ok(s.U == NULL && s.V == NULL && s.P == NULL, "surface_free clears the struct");
}

int
main(void)
{
	test_bilinear();
	test_order();
	test_bezier();
	test_cylinder();
	test_reference();
	test_central_differences();
	test_alloc();
	return tap_done("test_surface");
}
