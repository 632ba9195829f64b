/*
 * test_block.c - the evaluations made faster by doing the same operations
 * in a cheaper frame give the same doubles, bit for bit, as the general
 * loops they stand for, copied here as they were: the cubic's A2.2
 * written out (basis_funs3, basis_funs at p = 3) and curve_point,
 * curve_point_at and curve_points_at (a block of points) on it, against
 * A2.2 and A4.1's loops with a binary search for the span; A2.3 unrolled
 * for degrees 2 and 3 and A3.2 and A4.2 for the cubic, against their
 * loops; binomial's table, against its product loop; points_limits by
 * comparisons, against fmax and fmin.  Random curves of
 * degrees 1 to 5, rational or not, with multiple knots, at parameters in
 * order, out of order, at the knots and beside them, and outside the
 * domain.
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

#define MAXN 40

/* A2.2's loop, as basis.c has it for every degree. */
static void
ref_funs(int s, double u, int p, const double *U, double *N)
{
	double left[DM_MAXDEG + 1], right[DM_MAXDEG + 1], saved, temp;
	int j, r;

	N[0] = 1.0;
	for (j = 1; j <= p; j++) {
		left[j] = u - U[s + 1 - j];
		right[j] = U[s + j] - u;
		saved = 0.0;
		for (r = 0; r < j; r++) {
			temp = N[r] / (right[r + 1] + left[j - r]);
			N[r] = saved + right[r + 1] * temp;
			saved = left[j - r] * temp;
		}
		N[j] = saved;
	}
}

/* A2.3's loops, as basis.c has them for every degree and order. */
static void
ref_ders(int s, double u, int p, int nd, const double *U, double *ders)
{
	double ndu[DM_MAXDEG + 1][DM_MAXDEG + 1], a[2][DM_MAXDEG + 1];
	double left[DM_MAXDEG + 1], right[DM_MAXDEG + 1], saved, temp, d;
	int j, r, k, s1, s2, rk, pk, j1, j2, kmax = nd < p ? nd : p;

	/* ndu: the basis functions (upper triangle) and knot differences. */
	ndu[0][0] = 1.0;
	for (j = 1; j <= p; j++) {
		left[j] = u - U[s + 1 - j];
		right[j] = U[s + j] - u;
		saved = 0.0;
		for (r = 0; r < j; r++) {
			ndu[j][r] = right[r + 1] + left[j - r];
			temp = ndu[r][j - 1] / ndu[j][r];
			ndu[r][j] = saved + right[r + 1] * temp;
			saved = left[j - r] * temp;
		}
		ndu[j][j] = saved;
	}
	for (j = 0; j <= p; j++)
		ders[j] = ndu[j][p];
	for (r = 0; r <= p; r++) {
		s1 = 0;
		s2 = 1;
		a[0][0] = 1.0;
		for (k = 1; k <= kmax; k++) {
			d = 0.0;
			rk = r - k;
			pk = p - k;
			if (r >= k) {
				a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
				d = a[s2][0] * ndu[rk][pk];
			}
			j1 = rk >= -1 ? 1 : -rk;
			j2 = r - 1 <= pk ? k - 1 : p - r;
			for (j = j1; j <= j2; j++) {
				a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
				d += a[s2][j] * ndu[rk + j][pk];
			}
			if (r <= pk) {
				a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
				d += a[s2][k] * ndu[r][pk];
			}
			ders[k * (p + 1) + r] = d;
			j = s1;
			s1 = s2;
			s2 = j;
		}
	}
	/* Multiply by p!/(p-k)! (eq. 2.10), kept in a double: 24! overflows int. */
	d = p;
	for (k = 1; k <= kmax; k++) {
		for (j = 0; j <= p; j++)
			ders[k * (p + 1) + j] *= d;
		d *= p - k;
	}
	for (k = kmax + 1; k <= nd; k++)
		for (j = 0; j <= p; j++)
			ders[k * (p + 1) + j] = 0.0;
}

/* A3.2 and A4.2's loops on ref_ders, as curve.c has them for every degree. */
static void
ref_derivs(const struct dm_curve *c, int p, int s, double t, int d, double *out)
{
	double ders[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	double A[(DM_MAXDEG + 1) * 4];	/* homogeneous derivatives (A4.2's Aders, wders) */
	const double *P;
	int j, k, i;

	ref_ders(s, t, p, d, c->U, ders);
	/* A3.2: C^(k)(t) = sum_j N^(k)_{s-p+j}(t) P_{s-p+j}, in 4D when rational */
	for (k = 0; k <= d; k++) {
		double *a = A + 4 * k;
		a[0] = a[1] = a[2] = a[3] = 0;
		P = c->P + 4 * (s - p);
		for (j = 0; j <= p; j++, P += 4) {
			double nw = ders[k * (p + 1) + j] * P[3];
			a[0] += nw * P[0];
			a[1] += nw * P[1];
			a[2] += nw * P[2];
			a[3] += nw;
		}
	}
	if (!c->rational) {
		for (k = 0; k <= d; k++)
			memcpy(out + 3 * k, A + 4 * k, 3 * sizeof(double));
		return;
	}
	/* A4.2 (eq. 4.8): C^(k) = (A^(k) - sum_{i=1..k} binom(k,i) w^(i) C^(k-i)) / w */
	for (k = 0; k <= d; k++) {
		double v[3];
		for (j = 0; j < 3; j++)
			v[j] = A[4 * k + j];
		for (i = 1; i <= k; i++) {
			double bw = binomial(k, i) * A[4 * i + 3];
			for (j = 0; j < 3; j++)
				v[j] -= bw * out[3 * (k - i) + j];
		}
		for (j = 0; j < 3; j++)
			out[3 * k + j] = v[j] / A[3];
	}
}

#define IDX(k, l) (((k) + (l)) * ((k) + (l) + 1) / 2 + (l))

/* A3.5 and A4.3's loops on ref_funs, as surface.c has them for every degree. */
static void
ref_spoint(const struct dm_surface *s, int p, int q, int su, int sv, double u,
    double v, double out[3])
{
	double Nu[DM_MAXDEG + 1], Nv[DM_MAXDEG + 1], tmp[(DM_MAXDEG + 1) * 4];
	double a[4] = { 0, 0, 0, 0 };
	int r, c, j;

	ref_funs(su, u, p, s->U, Nu);
	ref_funs(sv, v, q, s->V, Nv);
	for (c = 0; c <= q; c++) {
		double *t = tmp + 4 * c;
		t[0] = t[1] = t[2] = t[3] = 0;
		for (r = 0; r <= p; r++) {
			const double *P = s->P + 4 * ((size_t)(su - p + r) * s->nv + (sv - q + c));
			double nw = Nu[r] * P[3];
			t[0] += nw * P[0];
			t[1] += nw * P[1];
			t[2] += nw * P[2];
			t[3] += nw;
		}
	}
	for (c = 0; c <= q; c++)
		for (j = 0; j < 4; j++)
			a[j] += Nv[c] * tmp[4 * c + j];
	for (j = 0; j < 3; j++)
		out[j] = s->rational ? a[j] / a[3] : a[j];
}

/* A3.6 and A4.4's loops on ref_ders, as surface.c has them for every degree. */
static void
ref_sderivs(const struct dm_surface *s, int p, int q, int su, int sv, double u,
    double v, int d, double *out)
{
	double Nu[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)], Nv[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	double A[(DM_MAXDEG + 1) * (DM_MAXDEG + 2) / 2 * 4];	/* homogeneous SKL */
	double tmp[(DM_MAXDEG + 1) * 4];
	int k, l, r, c, j, i;

	ref_ders(su, u, p, d, s->U, Nu);
	ref_ders(sv, v, q, d, s->V, Nv);
	/* A3.6: SKL[k][l] = sum_r N^(k)_r(u) sum_c N^(l)_c(v) P_rc, in 4D */
	for (k = 0; k <= d; k++) {
		for (c = 0; c <= q; c++) {
			double *t = tmp + 4 * c;
			t[0] = t[1] = t[2] = t[3] = 0;
			for (r = 0; r <= p; r++) {
				const double *P = s->P + 4 * ((size_t)(su - p + r) * s->nv + (sv - q + c));
				double nw = Nu[k * (p + 1) + r] * P[3];
				t[0] += nw * P[0];
				t[1] += nw * P[1];
				t[2] += nw * P[2];
				t[3] += nw;
			}
		}
		for (l = 0; l <= d - k; l++) {
			double *a = A + 4 * IDX(k, l);
			a[0] = a[1] = a[2] = a[3] = 0;
			for (c = 0; c <= q; c++) {
				double nv = Nv[l * (q + 1) + c];
				for (j = 0; j < 4; j++)
					a[j] += nv * tmp[4 * c + j];
			}
		}
	}
	if (!s->rational) {
		for (k = 0; k <= d; k++)
			for (l = 0; l <= d - k; l++)
				memcpy(out + 3 * IDX(k, l), A + 4 * IDX(k, l), 3 * sizeof(double));
		return;
	}
	/* A4.4 (eq. 4.20) */
	for (k = 0; k <= d; k++) {
		for (l = 0; l <= d - k; l++) {
			double v3[3];
			for (j = 0; j < 3; j++)
				v3[j] = A[4 * IDX(k, l) + j];
			for (j = 1; j <= l; j++) {
				double bw = binomial(l, j) * A[4 * IDX(0, j) + 3];
				for (c = 0; c < 3; c++)
					v3[c] -= bw * out[3 * IDX(k, l - j) + c];
			}
			for (i = 1; i <= k; i++) {
				double bw = binomial(k, i) * A[4 * IDX(i, 0) + 3];
				double v2[3];
				for (c = 0; c < 3; c++) {
					v3[c] -= bw * out[3 * IDX(k - i, l) + c];
					v2[c] = 0;
				}
				for (j = 1; j <= l; j++) {
					double bw2 = binomial(l, j) * A[4 * IDX(i, j) + 3];
					for (c = 0; c < 3; c++)
						v2[c] += bw2 * out[3 * IDX(k - i, l - j) + c];
				}
				for (c = 0; c < 3; c++)
					v3[c] -= binomial(k, i) * v2[c];
			}
			for (c = 0; c < 3; c++)
				out[3 * IDX(k, l) + c] = v3[c] / A[3];
		}
	}
}

/* A4.1 on ref_funs, the domain clamped and the span searched as curve.c does. */
static void
ref_point(const struct dm_curve *c, double t, double out[3])
{
	double N[DM_MAXDEG + 1], h[4] = { 0, 0, 0, 0 };
	const double *P;
	int j, s, p = c->p;

	if (t < c->U[p])
		t = c->U[p];
	if (t > c->U[c->n])
		t = c->U[c->n];
	s = find_span(c->n, p, t, c->U);
	ref_funs(s, t, p, c->U, N);
	P = c->P + 4 * (s - p);
	for (j = 0; j <= p; j++, P += 4) {
		double nw = N[j] * P[3];
		h[0] += nw * P[0];
		h[1] += nw * P[1];
		h[2] += nw * P[2];
		h[3] += nw;
	}
	for (j = 0; j < 3; j++)
		out[j] = c->rational ? h[j] / h[3] : h[j];
}
#define NT 600

/* Knots for n functions of degree p: clamped or not, some repeated. */
static void
random_knots(int n, int p, double *U)
{
	int i, m = n + p, clamped = rnd() < 0.5;

	U[0] = rnd_in(-3, 3);
	for (i = 1; i <= m; i++) {
		int repeat = (clamped && (i <= p || i > n)) ||
		    (i > p && i < n && rnd() < 0.15 && U[i - 1] > U[p]);
		U[i] = repeat ? U[i - 1] : U[i - 1] + rnd_in(0.01, 2);
	}
}

/* Parameters: a walk in order, knots and their neighbours, a shuffle. */
static int
params(const struct dm_curve *c, double *t)
{
	double a = curve_tmin(c), b = curve_tmax(c);
	int i, k = 0, m = c->n + c->p;

	for (i = 0; i < 300; i++)
		t[k++] = i == 299 ? b : a + (b - a) * ((double)i / 299);
	for (i = 0; i <= m && k < NT - 60; i++) {
		t[k++] = c->U[i];
		t[k++] = nextafter(c->U[i], -INFINITY);
		t[k++] = nextafter(c->U[i], INFINITY);
	}
	t[k++] = a - 1;
	t[k++] = b + 1;
	t[k++] = -0.0;
	while (k < NT)
		t[k++] = rnd_in(a - 0.1, b + 0.1);
	return k;
}

/*
 * Random surfaces of degrees 1 to 4 each way (the unrolled 3 x 3, 3 x 2
 * and 2 x 3 among them), rational or not: points and derivatives to
 * order 3, with hints and without, against the loops.
 */
static int
surfaces(void)
{
	double U[MAXN + 8], V[MAXN + 8], P[4 * 12 * 10], x[3 * 10], y[3 * 10];
	struct dm_surface s;
	int trial, i, p, q, nu, nv, d, bad = 0, hint[2] = { -1, -1 };

	for (trial = 0; trial < 160; trial++) {
		p = 1 + trial % 4;
		q = 1 + trial / 4 % 4;
		nu = rnd_int(p + 1, 12);
		nv = rnd_int(q + 1, 10);
		random_knots(nu, p, U);
		random_knots(nv, q, V);
		random_points(P, nu * nv, trial % 2, 10);
		make_surface(&s, nu, nv, p, q, U, V, P, trial % 2);
		for (i = 0; i < 200; i++) {
			double u = i % 10 == 0 ? U[rnd_int(p, nu)] : rnd_in(U[p] - 0.1, U[nu] + 0.1);
			double v = i % 10 == 1 ? V[rnd_int(q, nv)] : rnd_in(V[q] - 0.1, V[nv] + 0.1);
			double cu = u < U[p] ? U[p] : u > U[nu] ? U[nu] : u;
			double cv = v < V[q] ? V[q] : v > V[nv] ? V[nv] : v;
			int su = find_span(nu, p, cu, U), sv = find_span(nv, q, cv, V);
			ref_spoint(&s, p, q, su, sv, cu, cv, y);
			surface_point(&s, u, v, x);
			bad += memcmp(x, y, 3 * sizeof(double)) != 0;
			surface_point_at(&s, u, v, hint, x);
			bad += memcmp(x, y, 3 * sizeof(double)) != 0;
			for (d = 0; d <= 3; d++) {
				size_t nb = 3 * sizeof(double) * (size_t)((d + 1) * (d + 2) / 2);
				ref_sderivs(&s, p, q, su, sv, cu, cv, d, y);
				surface_derivs(&s, u, v, d, x);
				bad += memcmp(x, y, nb) != 0;
				surface_derivs_at(&s, u, v, d, hint, x);
				bad += memcmp(x, y, nb) != 0;
			}
		}
		surface_free(&s);
	}
	return bad;
}

/* points_limits as it was written, with fmax and fmin. */
static int
ref_limits(const double *P, size_t n, double lim, double *maxp, double *maxw, double *minw)
{
	size_t i;
	int k;

	*maxp = *maxw = 0;
	*minw = INFINITY;
	for (i = 0; i < n; i++, P += 4) {
		for (k = 0; k < 3; k++)
			*maxp = fmax(*maxp, fabs(P[k]));
		*maxw = fmax(*maxw, P[3]);
		*minw = fmin(*minw, P[3]);
	}
	return *maxp <= lim && *maxw <= lim && *minw >= 1024 * DBL_MIN ? 0 : -1;
}

/* points_limits against it: zeros of both signs, nan, inf, huge and tiny. */
static int
limits(void)
{
	static const double odd[] = { 0.0, -0.0, NAN, INFINITY, -INFINITY, 1e308, 1e-310, 2.5 };
	double P[4 * 16], a[3], b[3];
	int trial, i, bad = 0, ra, rb;

	for (trial = 0; trial < 5000; trial++) {
		int n = rnd_int(1, 16);
		for (i = 0; i < 4 * n; i++)
			P[i] = rnd() < 0.3 ? odd[rnd_int(0, 7)] : rnd_in(-10, 10);
		ra = points_limits(P, (size_t)n, 1e300, &a[0], &a[1], &a[2]);
		rb = ref_limits(P, (size_t)n, 1e300, &b[0], &b[1], &b[2]);
		/* equal as numbers: fmin and fmax may give either zero of a tie */
		if ((ra != rb || a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) && !bad++)
			diag("n %d: %d %g %g %g vs %d %g %g %g", n, ra, a[0], a[1], a[2], rb, b[0], b[1], b[2]);
	}
	return bad;
}

int
main(void)
{
	double U[MAXN + 8], P[4 * MAXN], t[NT], x[3 * NT], y[3], z[3], w[3];
	double N[DM_MAXDEG + 1], R[DM_MAXDEG + 1];
	double Dn[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)], Dr[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	struct dm_curve c;
	int trial, i, nt, p, n, nd, hint, hint1, bad = 0, bad3 = 0, badf = 0, badd = 0, badc = 0, ntrial = 400;

	for (trial = 0; trial < ntrial; trial++) {
		p = 1 + trial % 5;
		n = rnd_int(p + 1, MAXN);
		random_knots(n, p, U);
		random_points(P, n, trial % 2, rnd() < 0.2 ? 1e6 : 10);
		make_curve(&c, n, p, U, P, trial % 2);
		nt = params(&c, t);
		hint = hint1 = trial % 3 == 0 ? -1 : rnd_int(-5, n + 5);
		/* in blocks of varied sizes, the hint carried across */
		for (i = 0; i < nt; ) {
			int m = rnd_int(1, 70);
			if (m > nt - i)
				m = nt - i;
			curve_points_at(&c, t + i, m, &hint, x + 3 * i);
			i += m;
		}
		for (i = 0; i < nt; i++) {
			ref_point(&c, t[i], y);
			curve_point(&c, t[i], z);
			curve_point_at(&c, t[i], &hint1, w);
			if (memcmp(x + 3 * i, y, sizeof y) != 0 || memcmp(z, y, sizeof y) != 0 ||
			    memcmp(w, y, sizeof y) != 0) {
				if (!bad++)
					diag("degree %d, %d cp, rational %d, t %.17g: %.17g %.17g %.17g, "
					    "the loops' %.17g %.17g %.17g", p, n, c.rational, t[i],
					    x[3 * i], x[3 * i + 1], x[3 * i + 2], y[0], y[1], y[2]);
				bad3 += p == 3;
			}
		}
		/* derivatives to order 4, with the hint and without */
		for (i = 0; i < nt; i += 7)
			for (nd = 0; nd <= 4; nd++) {
				double u = t[i] < c.U[p] ? c.U[p] : t[i] > c.U[n] ? c.U[n] : t[i];
				ref_derivs(&c, p, find_span(n, p, u, c.U), u, nd, Dr);
				curve_derivs(&c, t[i], nd, Dn);
				badc += memcmp(Dn, Dr, sizeof(double) * 3 * (size_t)(nd + 1)) != 0;
				curve_derivs_at(&c, t[i], nd, &hint1, Dn);
				badc += memcmp(Dn, Dr, sizeof(double) * 3 * (size_t)(nd + 1)) != 0;
			}
		/* the basis itself, in every non-empty span, at and between its ends */
		for (i = 0; i < 40; i++) {
			int s = rnd_int(p, n - 1);
			double u;
			if (!(U[s] < U[s + 1]))
				continue;
			u = i % 4 == 0 ? U[s] : i % 4 == 1 ? U[s + 1] : rnd_in(U[s], U[s + 1]);
			basis_funs(s, u, p, U, N);
			ref_funs(s, u, p, U, R);
			badf += memcmp(N, R, sizeof(double) * (size_t)(p + 1)) != 0;
			if (p == 3) {
				basis_funs3(s, u, U, N);
				badf += memcmp(N, R, 4 * sizeof(double)) != 0;
			}
			for (nd = 0; nd <= p + 1; nd++) {
				basis_ders(s, u, p, nd, U, Dn);
				ref_ders(s, u, p, nd, U, Dr);
				badd += memcmp(Dn, Dr, sizeof(double) * (size_t)((nd + 1) * (p + 1))) != 0;
			}
		}
		curve_free(&c);
	}
	ok(bad == 0, "curve_points_at, curve_point_at, curve_point = A2.2 and A4.1's loops, bit for bit: "
	    "%d curves of degrees 1-5, %d parameters each", ntrial, NT);
	ok(bad3 == 0, "the cubic's points written out = the loops'");
	ok(badf == 0, "basis_funs, and basis_funs3 at p = 3, = A2.2's loop, bit for bit");
	ok(badc == 0, "curve_derivs(_at), unrolled for the cubic at orders 1 and 2, = A3.2 and "
	    "A4.2's loops, bit for bit, orders 0 to 4");
	ok(badd == 0, "basis_ders, its loops unrolled for p = 2 and 3 (nd 1, 2), = A2.3's loops, "
	    "bit for bit, every degree to 5 and order to p + 1");
	ok(surfaces() == 0, "surface_point and surface_derivs (and _at), unrolled for degrees 3 x 3, "
	    "3 x 2 and 2 x 3, = A3.5, A4.3, A3.6 and A4.4's loops, bit for bit, orders 0 to 3");
	ok(limits() == 0, "points_limits without fmax and fmin calls = with them (a zero's sign aside)");
	/* binomial's table against the loop it replaced, and past its end */
	badf = 0;
	for (n = 0; n <= DM_MAXDEG + 6; n++)
		for (p = 0; p <= n; p++) {
			double b = 1;
			for (i = 1; i <= p; i++)
				b = b * (n - p + i) / i;
			badf += binomial(n, p) != b;
		}
	ok(badf == 0, "binomial(n, k) = the product loop, n to DM_MAXDEG + 6");
	return tap_done("test_block");
}
