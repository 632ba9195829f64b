/*
 * svg.h - pictures of dm streams as SVG 1.1 (dmsvg(1)).
 *
 * The view is an orthographic projection.  From azimuth AZ and elevation
 * EL (degrees) the screen axes in world coordinates are
 *
 *	r = (cos AZ, sin AZ, 0)				right
 *	u = (-sin AZ sin EL, cos AZ sin EL, cos EL)	up
 *	d = r x u = (sin AZ cos EL, -cos AZ cos EL, sin EL)	towards the eye
 *
 * so the default AZ = 0, EL = 90 looks down z with x right and y up, and
 * AZ = 0, EL = 0 is the front view (x right, z up).  A world point p has
 * view coordinates X = p.r, Y = p.u.  The window [x0, x1] x [y0, y1] of
 * view coordinates is mapped into the picture of W x H pixels, centred,
 * with one scale s for both axes:
 *
 *	px = W / 2 + s (X - (x0 + x1) / 2)
 *	py = H / 2 - s (Y - (y0 + y1) / 2)
 *	s  = min((W - 2m) / (x1 - x0), (H - 2m) / (y1 - y0))
 *
 * where the margin m is 0 for a window given with -b and 0.05 min(W, H)
 * for the fitted window, the bounding box of what is drawn.  W x H is the
 * plot, the drawing's area; the picture puts the axes' labels, the title,
 * the scale bar and the legend around it, outside (svg_write).
 */
#ifndef DM_SVG_H
#define DM_SVG_H

#include "err.h"
#include "format.h"
#include "obj.h"
#include "out.h"

/* Layers, in drawing order (later ones on top). */
enum svg_layer {
	SVG_SURFACE = 1 << 0,		/* iso-parameter wireframes */
	SVG_POLYGON = 1 << 1,		/* control polygons and nets */
	SVG_CURVE = 1 << 2,		/* the curves */
	SVG_KNOTS = 1 << 3,		/* ticks at C(u_i) */
	SVG_POINTS = 1 << 4,		/* control points */
	SVG_CONSTRAINTS = 1 << 5,	/* constraint and force records */
	SVG_LEGEND = 1 << 6,		/* names and colours */
	SVG_FACES = 1 << 7,		/* an OBJ mesh's faces, shaded */
	SVG_EDGES = 1 << 8,		/* an OBJ mesh's edges */
	SVG_AXES = 1 << 9,		/* the plot's frame, ticks and labels */
	SVG_GRID = 1 << 10,		/* lines across the plot at the ticks */
	SVG_SCALE = 1 << 11		/* a bar of one tick step, below the plot */
};
#define SVG_ALL_LAYERS		0xfff
#define SVG_MESH_LAYERS		(SVG_FACES | SVG_EDGES)
#define SVG_DEFAULT_LAYERS	(SVG_SURFACE | SVG_CURVE | SVG_CONSTRAINTS | SVG_LEGEND | \
				    SVG_AXES)

#define SVG_MAXSIZE	20000	/* largest picture side, in pixels */

struct svg_view {
	double r[3], u[3], d[3];	/* right, up, towards the eye */
	int width, height;		/* pixels */
	double x0, y0, x1, y1;		/* window, view coordinates */
	double margin;			/* m, pixels */
	double scale;			/* s, pixels per unit */
	int windowed;			/* the window was given: no fitting */
};

/*
 * Parse a comma-separated list of layer names ("curve,polygon", or
 * "all") into a mask.  -1 for an unknown name or an empty list.
 */
int svg_layers(const char *s, int *mask);

/* The view of azimuth az, elevation el (degrees), no window yet. */
void svg_view_init(struct svg_view *v, double az, double el, int width, int height);

/* Use the window [x0, x1] x [y0, y1] (x0 < x1, y0 < y1) with no margin. */
void svg_view_window(struct svg_view *v, double x0, double y0, double x1, double y1);

/* World point to view coordinates (X, Y), and to pixels. */
void svg_project(const struct svg_view *v, const double p[3], double xy[2]);
void svg_pixel(const struct svg_view *v, const double p[3], double px[2]);

/*
 * Fit the window to the bounding box of what the layers draw of doc, with
 * the margin (when no window was set with svg_view_window).
 */
void svg_fit(struct svg_view *v, const struct dm_doc *doc, int layers);

/*
 * The window that -b would need to draw the picture of v as it is: the
 * view coordinates that the plot's edges show, [cx - W/2s, cx + W/2s] x
 * [cy - H/2s, cy + H/2s] about the window's centre (cx, cy).  Two pictures
 * drawn with the same such box (or the union of two) and the same size
 * share one transform.  A window too wide for doubles is given as it is.
 * O(1).
 */
void svg_shown(const struct svg_view *v, double box[4]);

/*
 * Write the picture of doc, titled title (NULL for none): the plot of v
 * (W x H pixels) inside a picture that is larger by the margins the axes'
 * labels, the title, the scale bar and the legend need, to the left, above,
 * below and to the right of it, so that nothing covers the drawing.
 * Curves of degree <= 3 that are not rational are written exactly, as the
 * lines, quadratic or cubic Bezier pieces of their spans (knot_bezier) in
 * view coordinates under one matrix; the others are sampled.  -1 with e
 * filled when memory runs out.  O(size of doc + samples).
 */
int svg_write(struct dm_out *o, const struct dm_doc *doc, const struct svg_view *v,
    int layers, const char *title, struct dm_err *e);

/*
 * An OBJ mesh seen along the view's d (dmsvg(1)): its faces that face
 * the eye, with their shades, far to near.  A face's normal N is its
 * vector area (Newell's method), oriented by its corners' order (counter-
 * clockwise seen from the side N points to); it faces the eye when N.d
 * > 0, which is twice the area of its projection, counter-clockwise on
 * the screen.  Its shade is the grey round(255 (0.15 + 0.8 max(0, n.L)))
 * for n = N / |N| and the light L = (-0.3 r + 0.4 u + d) / |..|, from
 * the upper left near the eye.  Its depth is its corners' mean of p.d;
 * the far ones come first, and of equal depth the one first in the file.
 */
struct svg_mesh {
	const struct obj_mesh *m;	/* borrowed */
	long nvis;
	long *face;		/* nvis: the faces drawn, in drawing order */
	unsigned char *grey;	/* nvis: their shades */
};

/*
 * The faces of m that face the eye of v (only v's directions are used:
 * the window may change afterwards), sorted, into sm.  A face seen edge
 * on (N.d = 0) or whose normal or depth is not finite is not drawn.  -1
 * with e filled when memory runs out.  O(corners + F log F).
 */
int svg_mesh_init(struct svg_mesh *sm, const struct obj_mesh *m, const struct svg_view *v,
    struct dm_err *e);
void svg_mesh_free(struct svg_mesh *sm);

/* Fit the window to the corners of sm's faces (as svg_fit).  O(corners). */
void svg_mesh_fit(struct svg_view *v, const struct svg_mesh *sm);

/*
 * Write the picture of sm: with SVG_FACES each face filled with its
 * shade, with SVG_EDGES outlined; with SVG_EDGES alone filled white, so
 * that the nearer faces hide the edges behind them.  A face wholly
 * outside the picture is not written.  O(corners).
 */
void svg_mesh_write(struct dm_out *o, const struct svg_mesh *sm, const struct svg_view *v,
    int layers);

#endif
