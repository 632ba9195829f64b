/*
 * sweep.h - what the surfaces swept from a profile curve share
 * (revolve.c, extrude.c): the profile in u, one surface per curve.
 */
#ifndef DM_SWEEP_H
#define DM_SWEEP_H

#include "curve.h"
#include "doc.h"
#include "err.h"
#include "surface.h"

/*
 * Allocate s with nv control points of degree q in v (V and P left to the
 * caller) and the profile c in u: its degree, its knots, its name, its
 * file and line.  The surface is marked rational when rational is set.
 * -1 with e filled past DM_MAXCP control points or out of memory.
 */
int sweep_alloc(const struct dm_curve *c, int nv, int q, int rational,
    struct dm_surface *s, struct dm_err *e);

/* One sweep: revolve_curve or extrude_curve with its parameters in arg. */
typedef int sweep_fn(const struct dm_curve *c, const void *arg,
    struct dm_surface *s, struct dm_err *e);

/*
 * The dm_transform of a sweep (doc.h): every curve of in, in order,
 * swept by fn into a surface of out.  The constraint, force and stiffness
 * records are dropped (dm(5): they mean nothing for a surface); a surface
 * in the input, or a swept net that overflows a double, is an error named
 * by the object's file and line.  O(total control points out).
 */
int sweep_doc(const struct dm_doc *in, sweep_fn *fn, const void *arg,
    struct dm_doc *out, struct dm_err *e);

#endif
