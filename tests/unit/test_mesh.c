/*
 * test_mesh.c - the shared vertices of geom/mesh.h:
 *  - for every combination of the six merges (each direction closed, each
 *    side a pole) on nets of 2 to 5 points a side: the net is made from
 *    the classes of grid points that the merges join (found here by a
 *    union-find of the test's own over the whole grid), one point per
 *    class, and the mesh must have one vertex per class, number the own
 *    points in row-major order in runs, give every grid point its class's
 *    vertex, and drop exactly the triangles with two corners in a class;
 *  - the tolerance: rows that agree to 1e-12 of the size merge, to 1e-8
 *    not; unclamped knots merge nothing; weights that differ keep a seam
 *    open but not a pole.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h"
#include "surface.h"

#include "objects.h"
#include "tap.h"

#define MAXN	5

enum { CU = 1, CV = 2, PU0 = 4, PU1 = 8, PV0 = 16, PV1 = 32 };

static int parent[MAXN * MAXN];

static int
find(int x)
{
	while (parent[x] != x)
		x = parent[x];
	return x;
}

static void
join(int a, int b)
{
	a = find(a);
	b = find(b);
	parent[a > b ? a : b] = a < b ? a : b;
}

/* The classes of the grid points under the merges of flags, cls[i * nv + j]. */
static void
classes(int nu, int nv, int flags, int *cls)
{
	int i, j;

	for (i = 0; i < nu * nv; i++)
		parent[i] = i;
	for (i = 0; i < nu; i++)
		for (j = 0; j < nv; j++) {
			if ((flags & CU) && i == nu - 1)
				join(i * nv + j, j);
			if ((flags & CV) && j == nv - 1)
				join(i * nv + j, i * nv);
			if ((flags & PU0) && i == 0)
				join(j, 0);
			if ((flags & PU1) && i == nu - 1)
				join(i * nv + j, i * nv);
			if ((flags & PV0) && j == 0)
				join(i * nv, 0);
			if ((flags & PV1) && j == nv - 1)
				join(i * nv + j, nv - 1);
		}
	for (i = 0; i < nu * nv; i++)
		cls[i] = find(i);
}

/* Clamped uniform knots of degree 1 on [0, 1]. */
static void
knots1(int n, double *U)
{
	int i;

	U[0] = 0;
	for (i = 0; i < n; i++)
		U[i + 1] = (double)i / (n - 1);
	U[n + 1] = 1;
}

/* A bilinear net of nu x nv points, point k at net[4 k]. */
static void
make_net(struct dm_surface *s, int nu, int nv, const double *P)
{
	double U[MAXN + 2], V[MAXN + 2];

	knots1(nu, U);
	knots1(nv, V);
	make_surface(s, nu, nv, 1, 1, U, V, P, 0);
}

/* One configuration: 1 when every check holds. */
static int
check_merges(int nu, int nv, int flags)
{
	struct dm_surface s;
	struct mesh_grid g;
	struct dm_err e;
	double P[4 * MAXN * MAXN];
	int cls[MAXN * MAXN], vcls[MAXN * MAXN], ncls = 0, k, good = 1, c;
	long i, j, v, prev = -1, ntri = 0, tri[2][3], at[2][3], j0, j1, n;

	classes(nu, nv, flags, cls);
	for (k = 0; k < nu * nv; k++) {
		/* one point per class, none on another's */
		P[4 * k] = cls[k];
		P[4 * k + 1] = (cls[k] * 7) % 11;
		P[4 * k + 2] = 0.25 * cls[k] * cls[k];
		P[4 * k + 3] = 1;
		ncls += cls[k] == k;
		vcls[k] = -1;
	}
	make_net(&s, nu, nv, P);
	if (mesh_grid(&g, &s, nu, nv, 0, &e) < 0) {
		diag("mesh_grid: %s", e.msg);
		surface_free(&s);
		return 0;
	}
	good &= g.nvert == ncls;
	for (i = 0; i < nu; i++) {
		mesh_row(&g, i, &j0, &j1);
		for (j = 0; j < nv; j++) {
			k = (int)(i * nv + j);
			v = mesh_vertex(&g, i, j);
			good &= v >= 0 && v < g.nvert;
			if (!(v >= 0 && v < g.nvert))
				continue;
			/* one vertex a class, one class a vertex */
			if (vcls[v] < 0)
				vcls[v] = cls[k];
			good &= vcls[v] == cls[k];
			/* a run of own points, numbered in order */
			if (j >= j0 && j < j1) {
				good &= cls[k] == k && v == prev + 1;
				prev = v;
			} else
				good &= cls[k] != k;
		}
	}
	for (i = 0; i + 1 < nu; i++)
		for (j = 0; j + 1 < nv; j++) {
			int a = (int)(i * nv + j), b = a + nv, d = a + 1, cc = b + 1;
			int want = (cls[a] != cls[b] && cls[b] != cls[cc] && cls[a] != cls[cc]) +
			    (cls[a] != cls[cc] && cls[cc] != cls[d] && cls[a] != cls[d]);
			n = mesh_cell(&g, i, j, tri, at);
			good &= n == want;
			for (k = 0; k < n; k++)
				for (c = 0; c < 3; c++)
					good &= tri[k][c] == mesh_vertex(&g, at[k][c] / nv, at[k][c] % nv) &&
					    tri[k][c] != tri[k][(c + 1) % 3];
			ntri += want;
		}
	good &= g.ntri == ntri;
	if (!good)
		diag("%d x %d, merges %d: %ld vertices (want %d), %ld triangles (want %ld)",
		    nu, nv, flags, g.nvert, ncls, g.ntri, ntri);
	mesh_free(&g);
	surface_free(&s);
	return good;
}

static void
test_merges(void)
{
	int nu, nv, flags, bad = 0, n = 0;

	for (nu = 2; nu <= MAXN; nu++)
		for (nv = 2; nv <= MAXN; nv++)
			for (flags = 0; flags < 64; flags++, n++)
				bad += !check_merges(nu, nv, flags);
	ok(bad == 0, "every merge of seams and poles, %d nets: one vertex a class (%d wrong)", n, bad);
}

/*
 * A biquadratic 3 x 4 net whose columns 0 and 3 differ by d in x, and row
 * 0 by d in z; point (2, 0) of weight w.  Unclamped: uniform knots, whose
 * boundary curves are not the net's boundary rows (degree 1 would have
 * them, whatever the knots).
 */
static void
near_net(struct dm_surface *s, double d, double w, int clamped)
{
	static const double Uc[6] = { 0, 0, 0, 1, 1, 1 }, Vc[7] = { 0, 0, 0, 0.5, 1, 1, 1 };
	static const double Uu[6] = { 0, 1, 2, 3, 4, 5 }, Vu[7] = { 0, 1, 2, 3, 4, 5, 6 };
	double P[4 * 12];
	int i, j;

	for (i = 0; i < 3; i++)
		for (j = 0; j < 4; j++) {
			double *p = P + 4 * (i * 4 + j);
			p[0] = i == 0 ? 0 : (j == 3 ? 0 : j) + i;
			p[1] = i == 0 ? 0 : i * i + (j == 1 || j == 2);
			p[2] = i == 0 ? d * j : j == 2;
			p[3] = 1;
			if (j == 3 && i > 0)
				p[0] += d;
			if (j == 0 && i == 2)
				p[3] = w;
		}
	make_surface(s, 3, 4, 2, 2, clamped ? Uc : Uu, clamped ? Vc : Vu, P, w != 1);
}

static void
test_tolerance(void)
{
	struct dm_surface s;
	struct mesh_grid g;
	struct dm_err e;
	static const struct {
		double d, w;
		int clamped, closed_v, pole;
		const char *what;
	} c[] = {
		{ 0, 1, 1, 1, 1, "exactly equal: a seam and a pole" },
		{ 1e-12, 1, 1, 1, 1, "1e-12 of the size apart: a seam and a pole" },
		{ 1e-8, 1, 1, 0, 0, "1e-8 of the size apart: neither" },
		{ 0, 1, 0, 0, 0, "unclamped knots: neither" },
		{ 0, 2, 1, 0, 1, "a weight differs: no seam, still a pole" },
	};
	size_t k;

	for (k = 0; k < sizeof c / sizeof c[0]; k++) {
		near_net(&s, c[k].d, c[k].w, c[k].clamped);
		if (!ok(mesh_grid(&g, &s, 3, 4, 0, &e) == 0, "%s: mesh_grid", c[k].what)) {
			diag("%s", e.msg);
			surface_free(&s);
			continue;
		}
		ok(g.closed_v == c[k].closed_v && g.pole[MESH_UMIN] == c[k].pole &&
		    !g.closed_u && !g.pole[MESH_UMAX] && !g.pole[MESH_VMIN] && !g.pole[MESH_VMAX],
		    "%s (closed_v %d, pole %d)", c[k].what, g.closed_v, g.pole[MESH_UMIN]);
		mesh_free(&g);
		surface_free(&s);
	}
}

/*
 * The grid's spans, searched once: mesh_point and mesh_eval's points and
 * derivatives equal surface_point and surface_derivs at the grid's
 * parameters, bit for bit, uniform and adaptive grids on random nets
 * with multiple and unclamped knots.
 */
static void
test_spans(void)
{
	static const double U[] = { 0, 0, 0, 0, 0.5, 0.5, 1, 2, 2, 3, 3, 3, 3 };
	static const double V[] = { -1, -0.5, 0, 0.25, 1, 1.5, 2, 4, 5 };
	double P[4 * 9 * 6], x[3], y[3], n[3], t[2], D[9], D2[9];
	struct dm_surface s;
	struct mesh_grid g;
	struct dm_err e;
	long i, j, bad = 0, pts = 0;
	int trial;

	for (trial = 0; trial < 4; trial++) {
		random_points(P, 9 * 6, trial % 2, 5);
		make_surface(&s, 9, 6, 3, 2, U, V, P, trial % 2);
		if (mesh_grid(&g, &s, 37, 23, trial < 2 ? 0 : 0.01, &e) < 0) {
			ok(0, "mesh_grid: %s", e.msg);
			surface_free(&s);
			continue;
		}
		for (i = 0; i < g.nu; i++)
			for (j = 0; j < g.nv; j++, pts++) {
				mesh_point(&g, i, j, x);
				surface_point(&s, g.tu[i], g.tv[j], y);
				bad += memcmp(x, y, sizeof x) != 0;
				mesh_eval(&g, i, j, x, n, t);
				surface_derivs(&s, g.tu[i], g.tv[j], 1, D);
				bad += memcmp(x, D, sizeof x) != 0;
				surface_derivs_in_spans(&s, g.su[i], g.sv[j], g.tu[i], g.tv[j], 1, D2);
				bad += memcmp(D2, D, sizeof D) != 0;
			}
		mesh_free(&g);
		surface_free(&s);
	}
	ok(bad == 0, "mesh_point and mesh_eval in the grid's spans = surface_point and "
	    "surface_derivs, bit for bit (%ld grid points, uniform and adaptive)", pts);
}

int
main(void)
{
	test_merges();
	test_tolerance();
	test_spans();
	return tap_done("test_mesh");
}
