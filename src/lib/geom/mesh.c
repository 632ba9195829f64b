/*
 * mesh.c - the triangle mesh of a surface over a tensor grid (mesh.h):
 * the grid's parameters, uniform or from the chord-height sampler; the
 * seams and poles read off the control net, and the vertices they share,
 * found by a union-find over the grid's boundary points; the cells'
 * triangles; the points, normals and texture coordinates.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "basis.h"
#include "mem.h"
#include "mesh.h"
#include "num.h"
#include "sample.h"

double
mesh_size(const struct dm_surface *s)
{
	struct dm_extent x = { { 0 }, { 0 }, 0 };
	double size = 0;
	int k;

	extent_add(&x, 3, s->P, (size_t)s->nu * (size_t)s->nv, 4);
	for (k = 0; k < 3; k++)
		size = fmax(size, x.hi[k] / 2 - x.lo[k] / 2);
	return fmin(2 * size, DBL_MAX);
}

/* ---- the parameters ---- */

double
mesh_lerp(double t0, double t1, long i, long n)
{
	if (n == 1 || i == 0)
		return t0;
	if (i == n - 1)
		return t1;
	return t0 + (t1 - t0) * ((double)i / (double)(n - 1));
}

static void
uniform(double *t, long n, double t0, double t1)
{
	long i;

	for (i = 0; i < n; i++)
		t[i] = mesh_lerp(t0, t1, i, n);
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/* Sort v and drop repeats.  O(n log n). */
static void
compact(struct mem_dvec *v)
{
	size_t i, k = 0;

	qsort(v->v, v->n, sizeof(double), cmp_double);
	for (i = 0; i < v->n; i++)
		if (k == 0 || v->v[i] != v->v[k - 1])
			v->v[k++] = v->v[i];
	v->n = k;
}

/*
 * The sampled parameters of one direction, gathered from several walks:
 * room for twice MESH_MAXPARAM before they are compacted, so that the
 * walks' repeats (every walk has the spans' ends) do not count.
 */
struct gather {
	struct mem_dvec v;
	int full;		/* more than MESH_MAXPARAM distinct */
	int nomem;
};

static int
gather_cb(void *ctx, double t, const double *x)
{
	struct gather *g = ctx;

	(void)x;
	if (mem_dvec_push(&g->v, t, 2 * (size_t)MESH_MAXPARAM) == 0)
		return 0;
	if (g->v.n < 2 * (size_t)MESH_MAXPARAM) {
		g->nomem = 1;
		return 1;
	}
	compact(&g->v);
	if (g->v.n > (size_t)MESH_MAXPARAM) {
		g->full = 1;
		return 1;
	}
	return mem_dvec_push(&g->v, t, 2 * (size_t)MESH_MAXPARAM) == 0 ? 0 : (g->nomem = 1);
}

/*
 * The parameters of direction u (vary_v 0) or v of s to chord height
 * tol: the union of the sampler's parameters along the iso-curves at the
 * other direction's span ends and span middles, into a new array *t of
 * *n.  0, or -1 with e filled.
 */
static int
sampled(const struct dm_surface *s, int vary_v, double tol, double **t,
    long *n, struct dm_err *e)
{
	struct gather g = { { NULL, 0, 0 }, 0, 0 };
	struct sample_src f = { NULL, s, vary_v, 0 };
	struct sample_opts so = { 3, NULL, tol, 0, 0, MESH_MAXREFINE, SAMPLE_QUARTERS, 0, 0, NULL };
	const double *W = vary_v ? s->U : s->V;	/* the knots of the fixed direction */
	int m = vary_v ? s->nu : s->nv, d = vary_v ? s->p : s->q, k, h;

	so.per = vary_v ? s->q : s->p;
	for (k = d; k < m && !g.full && !g.nomem; k++) {
		if (!(W[k] < W[k + 1]))
			continue;
		for (h = 0; h < 2 && !g.full && !g.nomem; h++) {
			f.fixed = h == 0 ? W[k] : W[k] / 2 + W[k + 1] / 2;
			sample_walk(&f, &so, gather_cb, &g);
		}
	}
	f.fixed = W[m];
	if (!g.full && !g.nomem)
		sample_walk(&f, &so, gather_cb, &g);
	if (!g.nomem)
		compact(&g.v);
	if (g.full || g.v.n > (size_t)MESH_MAXPARAM) {
		free(g.v.v);
		return dm_errc(e, DM_ELIMIT, NULL, 0,
		    "the surface needs more than %ld parameters in %c: use a larger -e",
		    MESH_MAXPARAM, vary_v ? 'v' : 'u');
	}
	if (g.nomem) {
		free(g.v.v);
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory for the parameters of a mesh");
	}
	*t = g.v.v;
	*n = (long)g.v.n;
	return 0;
}

/* ---- the merges ---- */

/* The knots make row 0 (the start) or the last row (end) the boundary curve. */
static int
clamped(const double *U, int n, int p, int end)
{
	return end ? U[n] == U[n + p - 1] : U[1] == U[p];
}

/* Control point (i, j) of s, as x y z w. */
static const double *
cp(const struct dm_surface *s, int i, int j)
{
	return s->P + 4 * ((size_t)i * (size_t)s->nv + (size_t)j);
}

static int
near(const double *a, const double *b, double tol, int weights)
{
	int k;

	for (k = 0; k < 3; k++)
		if (!(fabs(a[k] - b[k]) <= tol))
			return 0;
	return !weights || fabs(a[3] - b[3]) <= MESH_MERGE * fmax(a[3], b[3]);
}

/*
 * Whether the rows (along = 0) or columns (along = 1) a and b of the net
 * are one curve, points and weights within tol; with b < 0, whether row
 * (column) a is one point, the weights aside (they do not move a point
 * all control points share).
 */
static int
same(const struct dm_surface *s, int along, int a, int b, double tol)
{
	int k, n = along ? s->nu : s->nv;

	for (k = 0; k < n; k++) {
		const double *x = along ? cp(s, k, a) : cp(s, a, k);
		const double *y = b < 0 ? (along ? cp(s, 0, a) : cp(s, a, 0)) :
		    along ? cp(s, k, b) : cp(s, b, k);
		if (!near(x, y, tol, b >= 0))
			return 0;
	}
	return 1;
}

static void
find_merges(struct mesh_grid *g)
{
	const struct dm_surface *s = g->s;
	double tol = MESH_MERGE * g->size;
	int cu0 = clamped(s->U, s->nu, s->p, 0), cu1 = clamped(s->U, s->nu, s->p, 1);
	int cv0 = clamped(s->V, s->nv, s->q, 0), cv1 = clamped(s->V, s->nv, s->q, 1);

	g->closed_u = cu0 && cu1 && same(s, 0, 0, s->nu - 1, tol);
	g->closed_v = cv0 && cv1 && same(s, 1, 0, s->nv - 1, tol);
	g->pole[MESH_UMIN] = cu0 && same(s, 0, 0, -1, tol);
	g->pole[MESH_UMAX] = cu1 && same(s, 0, s->nu - 1, -1, tol);
	g->pole[MESH_VMIN] = cv0 && same(s, 1, 0, -1, tol);
	g->pole[MESH_VMAX] = cv1 && same(s, 1, s->nv - 1, -1, tol);
}

/*
 * The boundary points of the grid numbered in row-major order: row 0,
 * then the two ends of each inner row, then the last row; 2 nv + 2 (nu -
 * 2) of them.  bid of a point not on the boundary is -1.
 */
static long
bid(const struct mesh_grid *g, long i, long j)
{
	if (i == 0)
		return j;
	if (i == g->nu - 1)
		return g->nv + 2 * (g->nu - 2) + j;
	if (j == 0 || j == g->nv - 1)
		return g->nv + 2 * (i - 1) + (j != 0);
	return -1;
}

static void
unbid(const struct mesh_grid *g, long b, long *i, long *j)
{
	long nv = g->nv, inner = 2 * (g->nu - 2);

	if (b < nv) {
		*i = 0;
		*j = b;
	} else if (b < nv + inner) {
		*i = 1 + (b - nv) / 2;
		*j = (b - nv) % 2 ? nv - 1 : 0;
	} else {
		*i = g->nu - 1;
		*j = b - nv - inner;
	}
}

/* Union-find whose root is the least member: parent[x] <= x throughout. */
static long
uf_find(long *parent, long x)
{
	while (parent[x] != x)
		x = parent[x] = parent[parent[x]];
	return x;
}

static void
uf_union(long *parent, long a, long b)
{
	a = uf_find(parent, a);
	b = uf_find(parent, b);
	if (a < b)
		parent[b] = a;
	else
		parent[a] = b;
}

/* The merges as the boundary points' own points, g->root. */
static void
merge_boundary(struct mesh_grid *g, long nb)
{
	long *r = g->root, i, j, nu = g->nu, nv = g->nv;

	for (i = 0; i < nb; i++)
		r[i] = i;
	for (j = 0; j < nv; j++) {
		if (g->closed_u)
			uf_union(r, bid(g, 0, j), bid(g, nu - 1, j));
		if (g->pole[MESH_UMIN])
			uf_union(r, bid(g, 0, 0), bid(g, 0, j));
		if (g->pole[MESH_UMAX])
			uf_union(r, bid(g, nu - 1, 0), bid(g, nu - 1, j));
	}
	for (i = 0; i < nu; i++) {
		if (g->closed_v)
			uf_union(r, bid(g, i, 0), bid(g, i, nv - 1));
		if (g->pole[MESH_VMIN])
			uf_union(r, bid(g, 0, 0), bid(g, i, 0));
		if (g->pole[MESH_VMAX])
			uf_union(r, bid(g, 0, nv - 1), bid(g, i, nv - 1));
	}
	/* parent[x] <= x: one pass in order leaves every point at its root */
	for (i = 0; i < nb; i++)
		r[i] = r[r[i]];
}

static int
own(const struct mesh_grid *g, long i, long j)
{
	long b = bid(g, i, j);

	return b < 0 || g->root[b] == b;
}

/*
 * Number the own vertices row by row.  A row's own points are one run of
 * columns: in an inner row only the two end points can belong to an
 * earlier point (a seam, a pole column); in the first and the last row
 * either all points are their own but the ends, or the whole row belongs
 * to one point (a pole row, the last row of a closed direction).  The
 * end rows are checked all the same: -1 when their own points are not a
 * run.
 */
static int
number_rows(struct mesh_grid *g)
{
	long i, j, j0, j1, cnt, n = 0, nu = g->nu, nv = g->nv;

	for (i = 0; i < nu; i++) {
		if (i > 0 && i < nu - 1) {
			j0 = own(g, i, 0) ? 0 : 1;
			j1 = own(g, i, nv - 1) ? nv - 1 : nv - 2;
			cnt = j1 - j0 + 1;
		} else {
			j0 = -1;
			j1 = -2;
			cnt = 0;
			for (j = 0; j < nv; j++)
				if (own(g, i, j)) {
					if (j0 < 0)
						j0 = j;
					j1 = j;
					cnt++;
				}
			if (cnt != j1 - j0 + 1)
				return -1;
		}
		g->from[i] = j0 < 0 ? 0 : j0;
		g->first[i] = n;
		n += cnt;
	}
	g->first[nu] = n;
	g->nvert = n;
	return 0;
}

/* Triangles lost to merged corners: only cells on the boundary have any. */
static long
dropped(const struct mesh_grid *g)
{
	long i, j, tri[2][3], at[2][3], lost = 0;

	for (i = 0; i < g->nu - 1; i++)
		for (j = 0; j < g->nv - 1; j++) {
			if (i > 0 && i < g->nu - 2 && j > 0 && j < g->nv - 2)
				j = g->nv - 2;
			lost += 2 - mesh_cell(g, i, j, tri, at);
		}
	return lost;
}

/* Each grid parameter's span, with the hint: the parameters increase. */
static int
grid_spans(struct mesh_grid *g, const struct dm_surface *s, struct dm_err *e)
{
	long i;
	int hint = -1;

	g->su = mem_alloc((size_t)g->nu, sizeof(int));
	g->sv = mem_alloc((size_t)g->nv, sizeof(int));
	if (g->su == NULL || g->sv == NULL)
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory for the parameters of a mesh");
	/* clamped as surface.c clamps before its search */
	for (i = 0; i < g->nu; i++) {
		double u = g->tu[i] < s->U[s->p] ? s->U[s->p] : g->tu[i] > s->U[s->nu] ?
		    s->U[s->nu] : g->tu[i];
		g->su[i] = find_span_hint(s->nu, s->p, u, s->U, &hint);
	}
	hint = -1;
	for (i = 0; i < g->nv; i++) {
		double v = g->tv[i] < s->V[s->q] ? s->V[s->q] : g->tv[i] > s->V[s->nv] ?
		    s->V[s->nv] : g->tv[i];
		g->sv[i] = find_span_hint(s->nv, s->q, v, s->V, &hint);
	}
	return 0;
}

static int
set_params(struct mesh_grid *g, const struct dm_surface *s, long nu, long nv,
    double tol, struct dm_err *e)
{
	if (tol > 0) {
		if (tol < 1e-10 * g->size)
			return dm_errf(e, NULL, 0,
			    "-e %s is below 1e-10 of the surface's size %s: use a larger tolerance",
			    num_text(tol).s, num_text(g->size).s);
		if (sampled(s, 0, tol, &g->tu, &g->nu, e) < 0 ||
		    sampled(s, 1, tol, &g->tv, &g->nv, e) < 0)
			return -1;
	} else {
		g->nu = nu;
		g->nv = nv;
		g->tu = mem_alloc((size_t)nu, sizeof(double));
		g->tv = mem_alloc((size_t)nv, sizeof(double));
		if (g->tu == NULL || g->tv == NULL)
			return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory for the parameters of a mesh");
		uniform(g->tu, nu, surface_umin(s), surface_umax(s));
		uniform(g->tv, nv, surface_vmin(s), surface_vmax(s));
	}
	if (g->nu > MESH_MAXGRID / g->nv)
		return dm_errc(e, DM_ELIMIT, NULL, 0,
		    "a grid of %ld x %ld points exceeds %ld: ask for fewer (-n, a larger -e)",
		    g->nu, g->nv, MESH_MAXGRID);
	return grid_spans(g, s, e);
}

int
mesh_grid(struct mesh_grid *g, const struct dm_surface *s, long nu, long nv,
    double tol, struct dm_err *e)
{
	long nb;

	memset(g, 0, sizeof *g);
	g->s = s;
	g->size = mesh_size(s);
	if (set_params(g, s, nu, nv, tol, e) < 0)
		goto fail;
	nb = 2 * g->nv + 2 * (g->nu - 2);
	g->first = mem_alloc((size_t)g->nu + 1, sizeof(long));
	g->from = mem_alloc((size_t)g->nu, sizeof(long));
	g->root = mem_alloc((size_t)nb, sizeof(long));
	if (g->first == NULL || g->from == NULL || g->root == NULL) {
		dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory for a mesh of %ld x %ld points",
		    g->nu, g->nv);
		goto fail;
	}
	find_merges(g);
	merge_boundary(g, nb);
	if (number_rows(g) < 0) {
		dm_errc(e, DM_ENUMERIC, NULL, 0, "the shared vertices of a mesh are not in runs");
		goto fail;
	}
	g->ntri = 2 * (g->nu - 1) * (g->nv - 1) - dropped(g);
	return 0;
fail:
	mesh_free(g);
	return -1;
}

void
mesh_free(struct mesh_grid *g)
{
	free(g->tu);
	free(g->tv);
	free(g->su);
	free(g->sv);
	free(g->first);
	free(g->from);
	free(g->root);
	memset(g, 0, sizeof *g);
}

void
mesh_own(const struct mesh_grid *g, long i, long j, long *ri, long *rj)
{
	long b = bid(g, i, j);

	*ri = i;
	*rj = j;
	if (b >= 0)
		unbid(g, g->root[b], ri, rj);
}

long
mesh_vertex(const struct mesh_grid *g, long i, long j)
{
	mesh_own(g, i, j, &i, &j);
	return g->first[i] + j - g->from[i];
}

void
mesh_row(const struct mesh_grid *g, long i, long *j0, long *j1)
{
	*j0 = g->from[i];
	*j1 = g->from[i] + g->first[i + 1] - g->first[i];
}

int
mesh_cell(const struct mesh_grid *g, long i, long j, long tri[2][3],
    long at[2][3])
{
	long nv = g->nv;
	long v[4] = { mesh_vertex(g, i, j), mesh_vertex(g, i + 1, j),
	    mesh_vertex(g, i + 1, j + 1), mesh_vertex(g, i, j + 1) };
	long a[4] = { i * nv + j, (i + 1) * nv + j, (i + 1) * nv + j + 1, i * nv + j + 1 };
	static const int corner[2][3] = { { 0, 1, 2 }, { 0, 2, 3 } };
	int k, c, n = 0;

	for (k = 0; k < 2; k++) {
		const int *q = corner[k];
		if (v[q[0]] == v[q[1]] || v[q[1]] == v[q[2]] || v[q[0]] == v[q[2]])
			continue;
		for (c = 0; c < 3; c++) {
			tri[n][c] = v[q[c]];
			at[n][c] = a[q[c]];
		}
		n++;
	}
	return n;
}

/* ---- points and normals ---- */

/*
 * x scaled to unit length into y: 1, or 0 when x is zero or not finite.
 * The largest component is divided out first, so no square overflows.
 */
static int
unit(const double x[3], double y[3])
{
	double m = fmax(fabs(x[0]), fmax(fabs(x[1]), fabs(x[2]))), l;
	int k;

	if (!(m > 0) || !isfinite(m))
		return 0;
	for (k = 0; k < 3; k++)
		y[k] = x[k] / m;
	l = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
	for (k = 0; k < 3; k++)
		y[k] /= l;
	return 1;
}

/*
 * The unit normal of a x b times sign into n: 1, or 0 when a or b
 * vanishes or they are parallel (the sine of their angle below 1e-12).
 */
static int
cross_unit(const double a[3], const double b[3], double sign, double n[3])
{
	double ua[3], ub[3], c[3];
	int k;

	if (!unit(a, ua) || !unit(b, ub))
		return 0;
	c[0] = ua[1] * ub[2] - ua[2] * ub[1];
	c[1] = ua[2] * ub[0] - ua[0] * ub[2];
	c[2] = ua[0] * ub[1] - ua[1] * ub[0];
	if (!(sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) > 1e-12))
		return 0;
	unit(c, n);
	for (k = 0; k < 3; k++)
		n[k] *= sign;
	return 1;
}

/* |d| times half the width of the domain in its direction, against the merge tolerance. */
static int
vanishes(const struct mesh_grid *g, const double d[3], double lo, double hi)
{
	double l = fmax(fabs(d[0]), fmax(fabs(d[1]), fabs(d[2])));

	return l * (hi / 2 - lo / 2) <= 0.5 * MESH_MERGE * g->size;
}

static void
normal(const struct mesh_grid *g, long i, long j, const double *D, double n[3])
{
	const struct dm_surface *s = g->s;
	double u = g->tu[i], v = g->tv[j], D2[18], E[9], su, sv;
	double u0 = surface_umin(s), u1 = surface_umax(s);
	double v0 = surface_vmin(s), v1 = surface_vmax(s);
	int zu, zv;

	/* a pole row has S_v = 0 and a pole column S_u = 0, however computed */
	zv = (g->pole[MESH_UMIN] && i == 0) || (g->pole[MESH_UMAX] && i == g->nu - 1) ||
	    vanishes(g, D + 6, v0, v1);
	zu = (g->pole[MESH_VMIN] && j == 0) || (g->pole[MESH_VMAX] && j == g->nv - 1) ||
	    vanishes(g, D + 3, u0, u1);
	if (!zu && !zv && cross_unit(D + 3, D + 6, 1, n))
		return;
	/* the limit from inside: S_v ~ (u - u_pole) S_uv, S_u ~ (v - v_pole) S_uv */
	su = i == g->nu - 1 ? -1 : 1;
	sv = j == g->nv - 1 ? -1 : 1;
	surface_derivs(s, u, v, 2, D2);
	if (zv && !zu && cross_unit(D2 + 3, D2 + 12, su, n))
		return;
	if (zu && !zv && cross_unit(D2 + 12, D2 + 6, sv, n))
		return;
	surface_derivs(s, u + su * 1e-6 * (u1 - u0), v + sv * 1e-6 * (v1 - v0), 1, E);
	if (cross_unit(E + 3, E + 6, 1, n))
		return;
	n[0] = n[1] = n[2] = 0;
}

void
mesh_point(const struct mesh_grid *g, long i, long j, double x[3])
{
	surface_point_in_spans(g->s, g->su[i], g->sv[j], g->tu[i], g->tv[j], x);
}

void
mesh_eval(const struct mesh_grid *g, long i, long j, double x[3], double n[3],
    double t[2])
{
	const struct dm_surface *s = g->s;
	double D[9], u0 = surface_umin(s), u1 = surface_umax(s);
	double v0 = surface_vmin(s), v1 = surface_vmax(s);

	surface_derivs_in_spans(s, g->su[i], g->sv[j], g->tu[i], g->tv[j], 1, D);
	memcpy(x, D, 3 * sizeof(double));
	normal(g, i, j, D, n);
	/* in halves: the domain's width may overflow */
	t[0] = i == g->nu - 1 ? 1 : (g->tu[i] / 2 - u0 / 2) / (u1 / 2 - u0 / 2);
	t[1] = j == g->nv - 1 ? 1 : (g->tv[j] / 2 - v0 / 2) / (v1 / 2 - v0 / 2);
}
