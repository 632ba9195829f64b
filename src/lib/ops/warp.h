/*
 * warp.h - a mesh moved by curves (dmwarp(1)), after Huang & Yan's
 * facial animation: each vertex is bound once to the nearest point of
 * each rest curve within that curve's radius of influence, and a pose of
 * the curves moves it by the bound points' displacements.
 *
 * The rig is a document of named curves.  A name UNIT/CURVE@R gives the
 * curve's unit (the text before the first '/'; without one the curve is
 * a unit of its own, its name without @R) and its radius R (the number
 * after the last '@'; without one the caller's default).
 *
 * Binding (for vertex x and curve c of radius R): u_c = the parameter of
 * the point of c nearest x (point inversion), d_c = |x - C(u_c)|, and the
 * falloff f_c = (1 - (d_c/R)^2)^2 when d_c < R, else 0: 1 on the curve,
 * falling to 0 at R with slope 0 (C1 there, and smooth within).
 * Memberships (unless given): a_k = the largest f_c of unit k's curves,
 * m_k = a_k / sum_j a_j (0 when no curve reaches the vertex), so a vertex
 * that one unit alone reaches belongs to it wholly, and where units meet
 * it is shared in proportion to their reach.
 * Posing: the vertex moves by sum_c m_unit(c) f_c (C_pose(u_c) -
 * C_rest(u_c)), not normalised by the sum of the f_c: a curve moved by d
 * moves a vertex on it by d, one at distance d_c by f_c d.
 */
#ifndef DM_WARP_H
#define DM_WARP_H

#include "doc.h"
#include "err.h"

struct warp_curve {
	const struct dm_curve *c;	/* the rest curve, borrowed from the rig */
	double R;			/* radius of influence */
	int unit;
	double lo[3], hi[3];		/* control points' box grown by R */
};

struct warp_rig {
	int nc, nunit;
	struct warp_curve *cv;
	char **unit;			/* nunit names, in order of first use */
};

/*
 * The rig of the curves of doc (surfaces are an error), R the radius of
 * a curve whose name has none (0: there is none, and such a curve is an
 * error).  An unnamed curve, two of one name, a radius that is not a
 * number > 0 are errors at the curve's line.  O(control points).
 */
int warp_rig(const struct dm_doc *doc, double R, struct warp_rig *rig, struct dm_err *e);
void warp_rig_free(struct warp_rig *rig);

/* The falloff (1 - (d/R)^2)^2 for d < R, else 0.  O(1). */
double warp_falloff(double d, double R);

/* The bindings of the vertices, grouped by vertex. */
struct warp_bind {
	long nv, nb;
	long *first;		/* nv + 1: vertex i's bindings are first[i] .. first[i+1] - 1 */
	int *curve;		/* nb: the rig's curve */
	double *u, *w;		/* nb: the bound parameter, membership x falloff */
	double *rest;		/* 3 nb: C_rest(u) */
};

/*
 * Bind the nv vertices v (3 each) to the rig: a vertex outside a curve's
 * grown box is not inverted against it (the curve lies in its control
 * points' convex hull, the weights being > 0).  memb: nv x nunit
 * memberships, or NULL for the rule above.  -1 with e filled when memory
 * runs out.  O(nv nc) box tests plus O(spans p^2) for each inversion.
 */
int warp_bind(const struct warp_rig *rig, const double *v, long nv, const double *memb,
    struct warp_bind *b, struct dm_err *e);
void warp_bind_free(struct warp_bind *b);

/*
 * Find in pose the curve of each rig curve's name into match[0 .. nc):
 * -1 with e filled, naming the curve, when one is missing, has another
 * degree, count of control points or knot vector, or when pose has a
 * curve the rig has not.  O(nc^2 + knots).
 */
int warp_match(const struct warp_rig *rig, const struct dm_doc *pose,
    const struct dm_curve **match, struct dm_err *e);

/*
 * Into out (allocated here; curve_free it), the curve of a's knots with
 * the control points and weights a + s (b - a), a and b of one shape
 * (warp_match); weights stay > 0 for 0 <= s <= 1.  O(n).
 */
int warp_blend(const struct dm_curve *a, const struct dm_curve *b, double s,
    struct dm_curve *out, struct dm_err *e);

/*
 * The vertices v moved by the pose (pose[c] for the rig's curve c) into
 * out (3 nv; v and out may not overlap), moved[i] = 1 where the vertex
 * changed; returns the largest displacement.  O(nb p) and O(nv).
 */
double warp_apply(const struct warp_bind *b, const struct dm_curve *const *pose,
    const double *v, double *out, unsigned char *moved);

#endif
