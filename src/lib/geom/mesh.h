/*
 * mesh.h - a surface's triangle mesh over a tensor grid of parameters.
 *
 * The grid is nu x nv parameter pairs (tu[i], tv[j]): uniform, or
 * chosen per direction by the chord-height sampler (sample.h), so that
 * it stays a tensor grid and the mesh stays conforming (no T-junction:
 * a cell's edge is a whole edge of its neighbour).  Cell (i, j), the
 * corners A = (i, j), B = (i + 1, j), C = (i + 1, j + 1), D = (i, j + 1),
 * is the triangles A B C and A C D: counter-clockwise in the parameter
 * plane, so counter-clockwise seen from the side S_u x S_v points to.
 *
 * Grid points that are one point of the surface share one vertex: where
 * the control net says the surface closes on itself (see mesh_grid), the
 * last row (column) of grid points is the first, and a boundary row
 * (column) whose control points are one point is one vertex, a pole.  A
 * vertex belongs to the first of its grid points in row-major order, its
 * own point; a triangle with two corners at one vertex is dropped.
 *
 * Nothing of the mesh is stored but the parameters, a few numbers per
 * row and the merges of the boundary, O(nu + nv): a writer walks the
 * rows, evaluates each vertex as it writes it (mesh_eval) and numbers the
 * corners of the cells by mesh_vertex.
 */
#ifndef DM_MESH_H
#define DM_MESH_H

#include "err.h"
#include "surface.h"

#define MESH_MAXGRID	1000000000L	/* most grid points of one surface */
#define MESH_MAXPARAM	1000000L	/* most sampled parameters per direction (-e) */
#define MESH_MAXREFINE	24		/* most halvings of a first piece (-e) */
/* Control points this close, relative to the net's size, are one point. */
#define MESH_MERGE	1e-10

/* The sides of the domain: u = umin, u = umax, v = vmin, v = vmax. */
enum mesh_side { MESH_UMIN, MESH_UMAX, MESH_VMIN, MESH_VMAX };

struct mesh_grid {
	const struct dm_surface *s;	/* borrowed */
	long nu, nv;		/* grid points per direction, >= 2 */
	double *tu, *tv;	/* their parameters, increasing */
	int *su, *sv;		/* their spans (find_span), searched once */
	int closed_u;		/* row nu - 1 is row 0 */
	int closed_v;		/* column nv - 1 is column 0 */
	int pole[4];		/* by enum mesh_side: the side is one point */
	long *first;		/* nu + 1: the number of row i's first own vertex */
	long *from;		/* nu: the column of row i's first own vertex */
	long *root;		/* the boundary points' own points (mesh.c) */
	double size;		/* mesh_size(s) */
	long nvert;		/* vertices */
	long ntri;		/* triangles, the dropped ones not counted */
};

/*
 * The size of s: the largest extent of its control net in x, y or z
 * (finite: halves are subtracted).  O(nu nv).
 */
double mesh_size(const struct dm_surface *s);

/*
 * Make g for s (borrowed until mesh_free).  With tol = 0 the grid is nu
 * x nv uniform in the domain, tu[i] = umin + (umax - umin) i / (nu - 1)
 * with the ends exact, as dmeval -n puts them (nu, nv >= 2).  With tol >
 * 0 it is adaptive: the u parameters are the union of those the sampler
 * gives the u iso-curves at the ends and middles of the non-empty v knot
 * spans (each span first cut into p pieces, p the degree in u, probed at
 * the quarters, halved at most MESH_MAXREFINE times while the curve is
 * farther than tol from the chord), sorted; the v parameters likewise.
 *
 * The merges come from the net, to within MESH_MERGE of its size
 * (mesh_size) in x, y and z, and of the larger weight in w: closed_u
 * when U is clamped at both ends (the end knots of multiplicity p at
 * least, U_1 = U_p and U_nu = U_nu+p-1, so the boundary curves u = umin
 * and u = umax are the curves of the net's rows 0 and nu - 1) and those
 * rows agree in x, y, z and w; a pole at a side whose knots are clamped
 * when its row (column) of control points is one point (x, y, z: the
 * weights do not move a point that all its control points share).
 *
 * Returns 0, or -1 with e filled: tol below 1e-10 of the size (input),
 * more than MESH_MAXPARAM parameters in a direction or MESH_MAXGRID grid
 * points (limit), no memory.  Cost: O(nu + nv) space and O(net) time;
 * with tol, the sampler's O((q + 1) spans_v) walks of O(p^2) evaluations
 * per sampled point, and as many the other way.
 */
int mesh_grid(struct mesh_grid *g, const struct dm_surface *s, long nu,
    long nv, double tol, struct dm_err *e);
void mesh_free(struct mesh_grid *g);

/*
 * Parameter i of n >= 2 from t0 to t1 in equal steps, the ends exact:
 * t0 + (t1 - t0) i / (n - 1), as dmeval -n computes it.  O(1).
 */
double mesh_lerp(double t0, double t1, long i, long n);

/* The vertex of grid point (i, j), 0 <= vertex < g->nvert.  O(1). */
long mesh_vertex(const struct mesh_grid *g, long i, long j);

/* The own point (*ri, *rj) of the vertex of grid point (i, j).  O(1). */
void mesh_own(const struct mesh_grid *g, long i, long j, long *ri, long *rj);

/* The columns of row i's own vertices: [*j0, *j1), possibly empty.  O(1). */
void mesh_row(const struct mesh_grid *g, long i, long *j0, long *j1);

/*
 * The triangles of cell (i, j), 0 <= i < nu - 1, 0 <= j < nv - 1, as
 * vertex numbers and as grid points (tri[k][c] = vertex, at[k][c] =
 * the grid point i * nv + j it is a corner at, for texture coordinates
 * that differ across a seam): 2, 1 or 0 of them, A B C before A C D.
 * O(1).
 */
int mesh_cell(const struct mesh_grid *g, long i, long j, long tri[2][3],
    long at[2][3]);

/*
 * The surface at grid point (i, j): the point x, the unit normal n and
 * the texture coordinates t (the parameters, 0 to 1 over the domain).
 * The normal is S_u x S_v normalised.  Where that vanishes it is the
 * limit from the inside of the domain: at a point where S_v = 0 (a
 * collapsed row, a pole) the direction of S_u x S_uv (S_v grows as S_uv
 * along u), at one where S_u = 0 that of S_uv x S_v, signed for the side
 * of the domain that is inside; where that vanishes too, S_u x S_v at a
 * parameter 1e-6 of the domain further inside; and where even that is
 * zero or not finite, 0 0 0.  O(p q (p + q)) per call; no failure.
 */
void mesh_eval(const struct mesh_grid *g, long i, long j, double x[3],
    double n[3], double t[2]);

/* The point alone, the same x as mesh_eval's.  O(p q). */
void mesh_point(const struct mesh_grid *g, long i, long j, double x[3]);

#endif
