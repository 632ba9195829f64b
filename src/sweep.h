/*
 * sweep.h - what the surfaces swept from a profile curve share
 * (revolve.c, extrude.c): the profile in u.
 */
#ifndef DM_SWEEP_H
#define DM_SWEEP_H

#include "curve.h"
#include "err.h"
#include "surface.h"

/*
 * Allocate s with nv control points of degree q in v (V and P left to the
 * caller) and the profile c in u: its degree, its knots, its name, its
 * file and line.  The surface is marked rational when rational is set.
 */
int sweep_alloc(const struct dm_curve *c, int nv, int q, int rational,
    struct dm_surface *s, struct dm_err *e);

#endif
