/*
 * meshfile.h - surfaces written as triangle meshes (geom/mesh.h): Wavefront
 * OBJ, ASCII and binary STL, ASCII PLY (dmmesh(1)).
 *
 * Every surface of the document is meshed on its own, one after the
 * other: its vertices are numbered within it (OBJ and PLY continue the
 * numbers across objects) and it shares none with another.  Curves are
 * OBJ polylines; STL and PLY have no place for them.  meshfile_prepare
 * meshes and checks everything first, keeping nothing but counts, so that
 * meshfile_write (which meshes again as it writes) cannot fail on the
 * input, and standard output stays empty on an error.
 */
#ifndef DM_MESHFILE_H
#define DM_MESHFILE_H

#include "doc.h"
#include "err.h"
#include "out.h"

enum meshfile_format { MESHFILE_OBJ, MESHFILE_STL, MESHFILE_STLB, MESHFILE_PLY };

struct meshfile_opts {
	enum meshfile_format format;
	long nu, nv;		/* grid points per direction; a curve's points nu */
	double tol;		/* > 0: adaptive to this chord height instead */
};

struct meshfile {
	const struct dm_doc *doc;	/* borrowed, as opt */
	const struct meshfile_opts *opt;
	long nvert, ntri;	/* of all surfaces */
};

/*
 * Mesh and check every object of doc into m: a curve for STL or PLY is
 * an error at its line, as is what mesh_grid refuses (a tolerance, a
 * grid too large), a point that overflows a double, a coordinate beyond
 * a float's range for binary STL, more vertices than a PLY int numbers
 * or triangles than binary STL's 32-bit count.  0, or -1 with e filled.
 * Cost: the meshing of every surface (mesh_grid), and where the control
 * points are large enough for a point to overflow, the evaluation of
 * every vertex and curve point.
 */
int meshfile_prepare(const struct dm_doc *doc, const struct meshfile_opts *opt,
    struct meshfile *m, struct dm_err *e);

/*
 * Write m as prepared in its format.  O(vertices (p + 1)(q + 1) + curve
 * points p^2); memory O(nu + nv) per surface at a time.  0, or -1 with e
 * filled when memory runs out for the meshing (the output is then
 * incomplete: the caller discards it).
 */
int meshfile_write(struct dm_out *o, const struct meshfile *m, struct dm_err *e);

#endif
