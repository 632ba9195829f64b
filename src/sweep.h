/*
 * sweep.h - what the surfaces swept from a profile curve share
 * (revolve.c, extrude.c): the profile in u.
 */
#ifndef DM_SWEEP_H
#define DM_SWEEP_H

#include "curve.h"
#include "err.h"
#include "format.h"
#include "surface.h"

/*
 * Allocate s with nv control points of degree q in v (V and P left to the
 * caller) and the profile c in u: its degree, its knots, its name, its
 * file and line.  The surface is marked rational when rational is set.
 */
int sweep_alloc(const struct dm_curve *c, int nv, int q, int rational,
    struct dm_surface *s, struct dm_err *e);

/* One sweep: revolve_curve or extrude_curve with its parameters in arg. */
typedef int (*sweep_fn)(const struct dm_curve *c, const void *arg,
    struct dm_surface *s, struct dm_err *e);

/*
 * Sweep every curve of doc, in order, into (*out)[0 .. *nout).  The
 * constraint, force and stiffness records are dropped (dm(5): they mean
 * nothing for a surface); a surface in the input is an error, named by
 * its file and line.
 */
int sweep_doc(const struct dm_doc *doc, sweep_fn fn, const void *arg,
    struct dm_surface **out, int *nout, struct dm_err *e);
void sweep_free(struct dm_surface *s, int n);

/*
 * What dmrevolve and dmextrude do: read in (NULL or "-": standard input),
 * sweep its curves with fn, write "dm 1" and the surfaces to out (NULL or
 * "-": standard output, else replaced atomically), or nothing on an error.
 */
int sweep_run(const char *in, const char *out, sweep_fn fn, const void *arg,
    struct dm_err *e);

#endif
