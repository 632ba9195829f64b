/*
 * lane.h - A2.2 (NURBS Book) four knot spans at a time, for the assembly
 * of stiffness.c: the lane arrays it computes in, the reciprocal knot
 * gaps of a group of spans and the basis functions from them.
 *
 * Internal to ops/: stiffness.c and its unit test (test_stiffness.c,
 * which checks lane_basis against basis_funs of basis.c) include it.
 * The functions are static, as they were in stiffness.c, so the
 * assembly's code is what it was; a file that includes this header and
 * uses neither gets no warning.
 */
#ifndef DM_LANE_H
#define DM_LANE_H

#include "dmlimits.h"

/*
 * Spans worked on side by side.  Every step of the computation is the
 * same for each span of a group, so its innermost loops run over the
 * group, where the compiler can keep four spans in a vector register each.
 */
#define LANES	4

/* A lane array: one double per span of the group. */
typedef double lane[LANES];

/*
 * The reciprocals of the knot gaps U[s+r+1] - U[s+1+r-j] (j = 1..d, r < j)
 * that A2.2 (NURBS Book) divides by at degree d on span s: they do not
 * depend on u, so a span's Gauss points share them.  For each span of a
 * group, from its knot window W[k + p] = U[s + k], k = -p .. p + 1; a
 * non-empty span lies inside every one of these gaps, so none is 0.
 */
/*
 * The next group: from span *s on, the next LANES non-empty spans of the
 * n functions of degree p (fewer at the end) into span[], and the knots
 * U[span - p .. span + p + 1] of each into W, a short group's spare lanes
 * repeating its first span (computed, unused).  Returns the group's size,
 * 0 when no span is left; *s moves past the group.  O(LANES p).
 */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static int
lane_group(const double *U, int n, int p, int *s, int span[LANES], lane *W)
{
	int nl = 0, l, k;

	for (; nl < LANES && *s < n; (*s)++)
		if (U[*s + 1] > U[*s])
			span[nl++] = *s;
	if (nl == 0)
		return 0;
	for (l = 0; l < LANES; l++)
		for (k = 0; k < 2 * p + 2; k++)
			W[k][l] = U[span[l < nl ? l : 0] - p + k];
	return nl;
}

#if defined(__GNUC__)
__attribute__((unused))
#endif
static void
lane_gaps(int d, int p, lane *restrict W, lane *restrict g)
{
	int j, r, l;

	for (j = 1; j <= d; j++)
		for (r = 0; r < j; r++, g++)
			for (l = 0; l < LANES; l++)
				(*g)[l] = 1 / (W[p + r + 1][l] - W[p + 1 + r - j][l]);
}

/*
 * A2.2: the d + 1 non-zero basis functions of degree d at u[l] on each span
 * of a group, multiplying by lane_gaps()' reciprocals where A2.2 divides.
 */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static void
lane_basis(int d, int p, lane *restrict W, const double *restrict u,
    lane *restrict g, lane *restrict N)
{
	lane left[DM_MAXDEG + 1], right[DM_MAXDEG + 1], saved;
	double temp;
	int j, r, l;

	for (l = 0; l < LANES; l++)
		N[0][l] = 1.0;
	for (j = 1; j <= d; j++) {
		for (l = 0; l < LANES; l++) {
			left[j][l] = u[l] - W[p + 1 - j][l];
			right[j][l] = W[p + j][l] - u[l];
			saved[l] = 0.0;
		}
		for (r = 0; r < j; r++, g++)
			for (l = 0; l < LANES; l++) {
				temp = N[r][l] * (*g)[l];
				N[r][l] = saved[l] + right[r + 1][l] * temp;
				saved[l] = left[j - r][l] * temp;
			}
		for (l = 0; l < LANES; l++)
			N[j][l] = saved[l];
	}
}

#endif
