/*
 * remove.c - knot removal within a tolerance, The NURBS Book A5.8, one
 * removal at a time, with the bound of the deviation that each removal
 * costs summed over the removals (the triangle inequality), so that the
 * curve or surface never moves by more than the tolerance.
 *
 * One removal of the knot u = U[r] of multiplicity s replaces the points
 * first = r - p .. last = r - s by p - s new ones, computed from both ends
 * (eq. 5.28) until the two computations meet; the check is the distance d
 * of the two values of the meeting point (p - s + 1 even), or of P[mid]
 * from the combination of its neighbours (odd).  Reinserting u into the
 * new curve gives back every old point but one, and that one is off by at
 * most d, so the homogeneous curves differ by N_i(t) times a vector of
 * length <= d: by at most d.  A rational curve differs in Cartesian
 * space by
 *     C - C' = (D_xyz - D_w C) / w',   so   |C - C'| <= d (1 + |C|) / w',
 * D the homogeneous difference, w' the new weight function.  Near the
 * knot (the only place where they differ) |C| is at most the largest old
 * control point there and w' at least the smallest new weight there (the
 * convex hull property): the rigorous form of the book's homogeneous
 * tolerance TOL w_min / (1 + |P|_max) (eq. 5.30), with both quantities
 * at hand before the removal is made.
 *
 * The removals are made left to right in a gap buffer (the part done is
 * kept compacted at the front of the arrays, the part to come at their
 * back), so that a removal moves O(p) numbers, not the whole tail.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hspline.h"
#include "mem.h"
#include "num.h"

struct gap {
	struct hspline *h;
	int pa, pb;		/* points: done [0, pa), to come [pb, n) */
	int ka, kb;		/* knots, the same */
};

#define LIVE_N(g) ((g)->pa + (g)->h->n - (g)->pb)

/* Move the gap until the front holds want points and want + p + 1 knots. */
static void
pull(struct gap *g, int want)
{
	struct hspline *h = g->h;
	int D = HS_DIM(h), m = h->n + h->p + 1;

	while (g->pa < want && g->pb < h->n) {
		if (g->pa != g->pb)
			memcpy(h->P + (size_t)D * g->pa, h->P + (size_t)D * g->pb, (size_t)D * sizeof *h->P);
		g->pa++;
		g->pb++;
	}
	while (g->ka < want + h->p + 1 && g->kb < m)
		h->U[g->ka++] = h->U[g->kb++];
}

/*
 * The new points of one removal of U[r] (multiplicity s) into T, T[x]
 * standing for point first - 1 + x, and the bound of the Cartesian
 * deviation it costs (INFINITY when a new weight is not positive).
 */
static double
try_remove(const struct hspline *h, int nlive, int r, int s, double *T)
{
	const double *U = h->U, *P = h->P;
	int p = h->p, D = HS_DIM(h), first = r - p, last = r - s, off = first - 1;
	int i = first, j = last, ii = 1, jj = last - off, x, q, lo, hi;
	double u = U[r], d, pmax = 0, wmin = INFINITY;
	size_t sz = (size_t)D * sizeof *T;

	memcpy(T, P + (size_t)D * off, sz);
	memcpy(T + (size_t)D * (last + 1 - off), P + (size_t)D * (last + 1), sz);
	for (; j - i > 0; i++, ii++, j--, jj--) {
		double ai = (u - U[i]) / (U[i + p + 1] - U[i]);
		double aj = (u - U[j]) / (U[j + p + 1] - U[j]);

		for (q = 0; q < D; q++) {
			T[(size_t)D * ii + q] = (P[(size_t)D * i + q] -
			    (1 - ai) * T[(size_t)D * (ii - 1) + q]) / ai;
			T[(size_t)D * jj + q] = (P[(size_t)D * j + q] -
			    aj * T[(size_t)D * (jj + 1) + q]) / (1 - aj);
		}
	}
	if (j - i < 0)
		d = hs_block_dist(T + (size_t)D * (ii - 1), T + (size_t)D * (jj + 1), h->k, h->rational);
	else {
		double ai = (u - U[i]) / (U[i + p + 1] - U[i]);
		double *c = T + (size_t)D * (last + 2 - off);	/* scratch past the end */

		for (q = 0; q < D; q++)
			c[q] = ai * T[(size_t)D * (ii + 1) + q] + (1 - ai) * T[(size_t)D * (ii - 1) + q];
		d = hs_block_dist(P + (size_t)D * i, c, h->k, h->rational);
	}
	if (!h->rational)
		return d;
	/* eq. 5.30 made rigorous: old points and new weights near the knot */
	lo = first - p - 1 > 0 ? first - p - 1 : 0;
	hi = last + p + 1 < nlive - 1 ? last + p + 1 : nlive - 1;
	for (x = lo; x <= hi; x++)
		for (q = 0; q < h->k; q++) {
			const double *o = P + (size_t)D * x + 4 * q;
			double w = o[3];

			pmax = fmax(pmax, sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]) / w);
			if (x < first || x > last)
				wmin = fmin(wmin, w);
		}
	/* the new points: left 1 .. ii - 1, right jj + 1 .. (odd: not ii = jj, P[mid]'s place) */
	for (x = 1; x <= last - off; x++)
		for (q = 0; q < h->k && (x < ii || x > jj); q++)
			wmin = fmin(wmin, T[(size_t)D * x + 4 * q + 3]);
	if (!(wmin > 0))
		return INFINITY;
	return d * (1 + pmax) / wmin;
}

/* Make the removal try_remove computed: O(p k). */
static void
do_remove(struct gap *g, int r, int s, const double *T)
{
	struct hspline *h = g->h;
	int p = h->p, D = HS_DIM(h), first = r - p, last = r - s, off = first - 1;
	int i = first, j = last, fout = (first + last) / 2;
	size_t sz = (size_t)D * sizeof *T;

	for (; j - i > 0; i++, j--) {
		memcpy(h->P + (size_t)D * i, T + (size_t)D * (i - off), sz);
		memcpy(h->P + (size_t)D * j, T + (size_t)D * (j - off), sz);
	}
	memmove(h->P + (size_t)D * fout, h->P + (size_t)D * (fout + 1),
	    (size_t)(g->pa - fout - 1) * sz);
	g->pa--;
	memmove(h->U + r, h->U + r + 1, (size_t)(g->ka - r - 1) * sizeof *h->U);
	g->ka--;
}

int
hs_remove(struct hspline *h, double u, int num, double tol, int *removed,
    double *spent, struct dm_err *e)
{
	struct gap g = { h, 0, 0, 0, 0 };
	int p = h->p, idx = p + 1, r, s, one = !isnan(u);
	double *T, b, tmin = h->U[p], tmax = h->U[h->n];

	*removed = 0;
	*spent = 0;
	if (one) {
		for (idx = p + 1; idx < h->n && h->U[idx] != u; idx++)
			;
		if (!(u > h->U[p] && u < h->U[h->n]) || idx == h->n)
			return dm_errf(e, h->file, h->line, "%s is not an interior knot",
			    num_text(u).s);
	}
	if ((T = mem_alloc((size_t)(p + 4) * (size_t)HS_DIM(h), sizeof *T)) == NULL)
		return dm_errc(e, DM_ENOMEM, h->file, h->line, "out of memory");
	for (;;) {
		pull(&g, idx + p + 3);
		if (idx >= LIVE_N(&g))
			break;
		for (r = idx; r + 1 < LIVE_N(&g) + p + 1 && h->U[r + 1] == h->U[idx]; r++)
			;
		s = r - idx + 1;
		if (h->U[idx] > tmin && h->U[idx] < tmax)
			for (; s > 0 && (!one || *removed < num); r--, s--) {
				pull(&g, r + p + 3);
				b = try_remove(h, LIVE_N(&g), r, s, T);
				if (!(*spent + b <= tol))
					break;
				do_remove(&g, r, s, T);
				*spent += b;
				++*removed;
			}
		if (one)
			break;
		idx = r + 1;
	}
	pull(&g, h->n);
	h->n = g.pa;
	free(T);
	return 0;
}
