/*
 * dxf.h - writing curves and surfaces as a DXF drawing.
 *
 * Two forms: ASCII DXF R12 (AC1009), the most widely read, with curves as
 * sampled 3D POLYLINEs and surfaces as polyface meshes (or 3DFACEs); and
 * DXF R2000 (AC1015) with curves as exact SPLINE entities, which needs
 * handles, owner handles, the nine symbol tables, the model and paper
 * space blocks and the root dictionary.  Exact surfaces would need ACIS
 * data in R2000, so surfaces are meshes in both forms.  Everything is
 * sampled and checked by dxf_prepare before a byte is written.
 */
#ifndef DM_DXF_H
#define DM_DXF_H

#include "err.h"
#include "format.h"
#include "out.h"

#define DXF_MAXLAYER	31		/* a layer name's bytes, as R12 allows */
#define DXF_MAXPOINTS	2000000L	/* most sampled points of one drawing */
#define DXF_MAXMESH	32767		/* a polyface's vertices or faces (16 bits) */
#define DXF_MAXREFINE	24		/* halvings of a chord, at most, for -e */

struct dxf_opts {
	int spline;		/* R2000 with SPLINE entities */
	int faces;		/* surfaces as 3DFACEs, not polyface meshes */
	int ncurve;		/* points per knot span of a curve */
	int nu, nv;		/* points per knot span of a surface, in u and v */
	double tol;		/* > 0: curves to this chord height instead */
};

enum dxf_kind { DXF_POLYLINE, DXF_SPLINE, DXF_MESH };

struct dxf_item {
	enum dxf_kind kind;
	char layer[DXF_MAXLAYER + 1];
	const struct dm_curve *curve;	/* DXF_SPLINE */
	double *pts;		/* 3 * npts: polyline points, or the mesh grid row by row */
	long npts;
	long rows, cols;	/* DXF_MESH: rows (u) x cols (v) */
	int flags;		/* DXF_SPLINE: 70 group */
	double normal[3];	/* DXF_SPLINE: 210 group when planar */
};

struct dxf_drawing {
	int r2000, faces;
	struct dxf_item *item;
	int nitem;
	char (*layer)[DXF_MAXLAYER + 1];	/* distinct layers, sorted, "0" first */
	int nlayer;
	double lo[3], hi[3];	/* extents */
};

/*
 * Sample and check every object of doc into d (which refers to doc's
 * curves: keep doc until d is written).  Constraint, force and stiffness
 * records are dropped.  -1 with e filled when a drawing would be too
 * large (DXF_MAXPOINTS, or DXF_MAXMESH for a polyface).
 */
int dxf_prepare(const struct dm_doc *doc, const struct dxf_opts *opt,
    struct dxf_drawing *d, struct dm_err *e);
void dxf_write(struct dm_out *o, const struct dxf_drawing *d);
void dxf_free(struct dxf_drawing *d);

/* name as a DXF layer name: A-Z 0-9 $ - _ only (others become _), upper
 * case, at most DXF_MAXLAYER bytes; "0" for NULL. */
void dxf_layer_name(const char *name, char out[DXF_MAXLAYER + 1]);

#endif
