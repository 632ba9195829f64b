/*
 * extrude.h - the translational sweep of a curve along a vector (The NURBS
 * Book, sec. 8.3, the general cylinder).
 */
#ifndef DM_EXTRUDE_H
#define DM_EXTRUDE_H

#include "curve.h"
#include "doc.h"
#include "err.h"
#include "surface.h"

/*
 * S(u, v) = C(u) + v d on [U_p, U_n] x [0, 1]: the profile in u, degree 1
 * in v, two rows of control points P_i and P_i + d with the weights w_i of
 * the profile, so that a rational profile stays rational and exact.  The
 * name is copied.  -1 with e filled for a zero or non-finite d, or no
 * memory.
 */
int extrude_curve(const struct dm_curve *c, const double d[3],
    struct dm_surface *s, struct dm_err *e);

/* 0, or -1 with e filled when extrude_curve would refuse d. */
int extrude_check(const double d[3], struct dm_err *e);

/* The vector of an extrusion, as extrude_curve takes it. */
struct extrude_opts {
	double d[3];
};

/*
 * The dm_transform (doc.h) of dmextrude: every curve of in extruded by
 * extrude_curve with the struct extrude_opts opts; see sweep_doc.
 */
dm_transform extrude_doc;

#endif
