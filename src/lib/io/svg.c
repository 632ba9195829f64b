/*
 * svg.c - the SVG writer of dmsvg(1): view transform, the settings of
 * its adaptive sampling (geom/sample.c), the exact Bezier paths of the
 * curves that have them, the picture's layers and its frame (axes, title,
 * scale bar and legend around the plot).  The view transform is described
 * in svg.h and in dmsvg(1).  A number of an exact path or of its matrix is
 * written in the shortest text that reads back to it (num_format), every
 * other one is a pixel coordinate written with two decimals by put_px, so
 * the output is the same byte for byte.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "curve.h"
#include "dmlimits.h"
#include "invert.h"
#include "knot.h"
#include "mem.h"
#include "num.h"
#include "sample.h"
#include "surface.h"
#include "svg.h"

/*
 * Adaptive sampling: every knot span is halved at least MINDEPTH times
 * (8 pieces, so that an S-shaped span cannot hide behind a straight chord)
 * and at most MAXDEPTH times, until the middle of a piece lies within TOL
 * pixels of the piece's chord.
 */
#define SAMPLE_MINDEPTH	3
#define SAMPLE_MAXDEPTH	10
#define SAMPLE_TOL	0.2

#define MARGIN_FRAC	0.05	/* fitted window: margin of 5% of the smaller side */
#define ARROW_LEN	40.0	/* derivative and force arrows, pixels */
#define HEAD_LEN	8.0
#define TICK_HALF	4.0	/* knot ticks, half length in pixels */
#define MARK_HALF	4.0	/* "before" squares, half side */
#define TARGET_R	4.0	/* target circles */
#define POINT_R		2.5	/* control points */
#define SURF_LINES	32	/* most iso-parameter lines at knots per direction */
#define SURF_MININT	8	/* fewest intervals between iso-parameter lines */
#define PATH_PER_LINE	8	/* points per line of a path's d attribute */
#define DEG_TO_RAD	(3.14159265358979323846 / 180.0)

/*
 * Twenty colours that tell apart on white: the eight strong ones first
 * (the first eight objects keep them), then darker, then lighter ones;
 * past twenty the colours come round again with a dash pattern.
 */
static const char *const palette[] = {
	"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
	"#9467bd", "#8c564b", "#e377c2", "#17becf",
	"#bcbd22", "#393b79", "#637939", "#843c39",
	"#7b4173", "#aec7e8", "#ff9896", "#98df8a",
	"#ffbb78", "#c5b0d5", "#9edae5", "#c49c94"
};
#define NPALETTE ((int)(sizeof palette / sizeof palette[0]))
/* The dash patterns, in pixels: solid, dashed, dotted, dash-dot. */
static const double dashes[][4] = { { 0 }, { 7, 3 }, { 2, 2 }, { 8, 3, 2, 3 } };
static const int ndash[] = { 0, 2, 2, 4 };
#define NDASHES ((int)(sizeof ndash / sizeof ndash[0]))

static const struct {
	const char *name;
	int bit;
} layer_names[] = {
	{ "surface", SVG_SURFACE },
	{ "polygon", SVG_POLYGON },
	{ "curve", SVG_CURVE },
	{ "knots", SVG_KNOTS },
	{ "points", SVG_POINTS },
	{ "constraints", SVG_CONSTRAINTS },
	{ "legend", SVG_LEGEND },
	{ "faces", SVG_FACES },
	{ "edges", SVG_EDGES },
	{ "axes", SVG_AXES },
	{ "grid", SVG_GRID },
	{ "scale", SVG_SCALE },
	{ "all", SVG_ALL_LAYERS }
};

int
svg_layers(const char *s, int *mask)
{
	size_t i, len;
	const char *comma;
	int m = 0, found;

	for (;;) {
		comma = strchr(s, ',');
		len = comma ? (size_t)(comma - s) : strlen(s);
		found = 0;
		for (i = 0; i < sizeof layer_names / sizeof layer_names[0]; i++) {
			if (strlen(layer_names[i].name) == len &&
			    strncmp(layer_names[i].name, s, len) == 0) {
				m |= layer_names[i].bit;
				found = 1;
			}
		}
		if (!found)
			return -1;
		if (comma == NULL)
			break;
		s = comma + 1;
	}
	*mask = m;
	return 0;
}

/* cos and sin of an angle in degrees, exact at multiples of 90. */
static void
cos_sin_deg(double deg, double *c, double *s)
{
	double a = fmod(deg, 360.0);

	if (a < 0)
		a += 360.0;
	if (a == 0.0) {
		*c = 1;
		*s = 0;
	} else if (a == 90.0) {
		*c = 0;
		*s = 1;
	} else if (a == 180.0) {
		*c = -1;
		*s = 0;
	} else if (a == 270.0) {
		*c = 0;
		*s = -1;
	} else {
		*c = cos(a * DEG_TO_RAD);
		*s = sin(a * DEG_TO_RAD);
	}
}

static void
set_scale(struct svg_view *v)
{
	double w = v->x1 - v->x0, h = v->y1 - v->y0;
	double sw = (v->width - 2 * v->margin) / w;
	double sh = (v->height - 2 * v->margin) / h;

	/* a zero extent (a point, a line seen along an axis) sets no scale */
	if (!(w > 0))
		sw = HUGE_VAL;
	if (!(h > 0))
		sh = HUGE_VAL;
	v->scale = sw < sh ? sw : sh;
	if (!isfinite(v->scale))
		v->scale = 1;
}

void
svg_view_init(struct svg_view *v, double az, double el, int width, int height)
{
	double ca, sa, ce, se;

	memset(v, 0, sizeof *v);
	cos_sin_deg(az, &ca, &sa);
	cos_sin_deg(el, &ce, &se);
	v->r[0] = ca;
	v->r[1] = sa;
	v->r[2] = 0;
	v->u[0] = -sa * se;
	v->u[1] = ca * se;
	v->u[2] = ce;
	v->d[0] = sa * ce;
	v->d[1] = -ca * ce;
	v->d[2] = se;
	v->width = width;
	v->height = height;
	v->x0 = v->y0 = -1;
	v->x1 = v->y1 = 1;
	v->margin = MARGIN_FRAC * (width < height ? width : height);
	set_scale(v);
}

void
svg_view_window(struct svg_view *v, double x0, double y0, double x1, double y1)
{
	v->x0 = x0;
	v->y0 = y0;
	v->x1 = x1;
	v->y1 = y1;
	v->margin = 0;
	v->windowed = 1;
	set_scale(v);
}

void
svg_project(const struct svg_view *v, const double p[3], double xy[2])
{
	xy[0] = p[0] * v->r[0] + p[1] * v->r[1] + p[2] * v->r[2];
	xy[1] = p[0] * v->u[0] + p[1] * v->u[1] + p[2] * v->u[2];
}

void
svg_pixel(const struct svg_view *v, const double p[3], double px[2])
{
	double xy[2];

	svg_project(v, p, xy);
	px[0] = 0.5 * v->width + v->scale * (xy[0] - 0.5 * (v->x0 + v->x1));
	px[1] = 0.5 * v->height - v->scale * (xy[1] - 0.5 * (v->y0 + v->y1));
}

/* A vector (not a point) in pixels: the linear part of svg_pixel. */
static void
pixel_dir(const struct svg_view *v, const double d[3], double px[2])
{
	double xy[2];

	svg_project(v, d, xy);
	px[0] = v->scale * xy[0];
	px[1] = -v->scale * xy[1];
}

/* ---- output of numbers and text ---- */

/* A pixel coordinate, rounded to 1/100, trailing zeros dropped. */
static void
put_px(struct dm_out *o, double x)
{
	long long q;
	int frac;

	if (!(x < 1e9))
		x = 1e9;
	if (!(x > -1e9))
		x = -1e9;
	q = llround(x * 100);
	if (q < 0) {
		out_char(o, '-');
		q = -q;
	}
	out_long(o, (long)(q / 100));
	frac = (int)(q % 100);
	if (frac != 0) {
		out_char(o, '.');
		out_char(o, '0' + frac / 10);
		if (frac % 10 != 0)
			out_char(o, '0' + frac % 10);
	}
}

/* A path command and its point: "L 12.5 30". */
static void
put_cmd(struct dm_out *o, int cmd, const double xy[2])
{
	out_char(o, cmd);
	out_char(o, ' ');
	put_px(o, xy[0]);
	out_char(o, ' ');
	put_px(o, xy[1]);
}

static void
put_attr(struct dm_out *o, const char *name, double x)
{
	out_char(o, ' ');
	out_str(o, name);
	out_str(o, "=\"");
	put_px(o, x);
	out_char(o, '"');
}

/* Length of the valid UTF-8 sequence of an XML character at s, or 0. */
static int
utf8_len(const unsigned char *s)
{
	unsigned char c = s[0];
	int n, i;

	if (c < 0x80)
		return (c >= 0x20 && c != 0x7f) || c == '\t' ? 1 : 0;
	if (c >= 0xc2 && c <= 0xdf)
		n = 2;
	else if (c >= 0xe0 && c <= 0xef)
		n = 3;
	else if (c >= 0xf0 && c <= 0xf4)
		n = 4;
	else
		return 0;
	for (i = 1; i < n; i++)
		if ((s[i] & 0xc0) != 0x80)
			return 0;
	if ((c == 0xe0 && s[1] < 0xa0) || (c == 0xed && s[1] > 0x9f) ||
	    (c == 0xf0 && s[1] < 0x90) || (c == 0xf4 && s[1] > 0x8f))
		return 0;	/* overlong, surrogate, above U+10FFFF */
	if (c == 0xef && s[1] == 0xbf && (s[2] == 0xbe || s[2] == 0xbf))
		return 0;	/* U+FFFE, U+FFFF are not XML characters */
	return n;
}

/*
 * Text content: markup characters escaped, and anything that is not an
 * XML character (control bytes, broken UTF-8) written as '?', so that a
 * curve name can never make the file unreadable.  Returns the number of
 * characters, for the legend's width.
 */
static int
put_text(struct dm_out *o, const char *s)
{
	const unsigned char *p = (const unsigned char *)s;
	int n, count = 0;

	while (*p) {
		n = utf8_len(p);
		count++;
		if (n == 0) {
			out_char(o, '?');
			p++;
		} else if (*p == '&') {
			out_str(o, "&amp;");
			p++;
		} else if (*p == '<') {
			out_str(o, "&lt;");
			p++;
		} else if (*p == '>') {
			out_str(o, "&gt;");
			p++;
		} else {
			out_bytes(o, (const char *)p, (size_t)n);
			p += n;
		}
	}
	return count;
}

static int
text_chars(const char *s)
{
	const unsigned char *p = (const unsigned char *)s;
	int n, count = 0;

	while (*p) {
		n = utf8_len(p);
		p += n ? n : 1;
		count++;
	}
	return count;
}

/* ---- sinks: where the geometry goes ---- */

enum sink_mode {
	SINK_FIT,	/* grow a bounding box, in view coordinates */
	SINK_DRAW	/* write a path element, in pixels */
};

/*
 * A sink takes the points of polylines (and, through sink_point, single
 * points).  Drawing, it writes a path in pixels clipped to [-W, 2W] x
 * [-H, 2H] (so that a zoomed picture keeps its coordinates within what
 * renderers hold exactly, and small), and opens the path element only
 * when something is visible.
 */
struct sink {
	enum sink_mode mode;
	const struct svg_view *v;
	double tol;		/* sampling tolerance in the sink's units */
	struct dm_out *o;	/* SINK_DRAW */
	const char *open;	/* element start, written before the first point */
	int opened;
	long long last[2];	/* last point written, in 1/100 pixel */
	int npts;		/* points on the current line of d */
	struct dm_extent clip;
	struct dm_extent *bb;	/* SINK_FIT */
	int have_prev;
	double prev[2];		/* last point given, unclipped */
	int pen;		/* the path ends at prev */
};

static void
sink_init(struct sink *k, enum sink_mode mode, const struct svg_view *v, double tol)
{
	memset(k, 0, sizeof *k);
	k->mode = mode;
	k->v = v;
	k->tol = tol;
	k->clip.lo[0] = -v->width;
	k->clip.lo[1] = -v->height;
	k->clip.hi[0] = 2.0 * v->width;
	k->clip.hi[1] = 2.0 * v->height;
}

/* A world point in the sink's units (view coordinates or pixels). */
static void
sink_map(const struct sink *k, const double p[3], double xy[2])
{
	if (k->mode == SINK_FIT)
		svg_project(k->v, p, xy);
	else
		svg_pixel(k->v, p, xy);
}

/* Liang-Barsky: clip a + s (b - a), s in [0, 1], to r; 0 when nothing is left. */
static int
clip_segment(const struct dm_extent *rc, const double a[2], const double b[2],
    double ca[2], double cb[2])
{
	double s0 = 0, s1 = 1, d[2] = { b[0] - a[0], b[1] - a[1] };
	double pq[4][2] = {
		{ -d[0], a[0] - rc->lo[0] }, { d[0], rc->hi[0] - a[0] },
		{ -d[1], a[1] - rc->lo[1] }, { d[1], rc->hi[1] - a[1] }
	};
	int i;

	for (i = 0; i < 4; i++) {
		double p = pq[i][0], q = pq[i][1], r;

		if (p == 0) {
			if (q < 0)
				return 0;
			continue;
		}
		r = q / p;
		if (p < 0) {
			if (r > s1)
				return 0;
			if (r > s0)
				s0 = r;
		} else {
			if (r < s0)
				return 0;
			if (r < s1)
				s1 = r;
		}
	}
	ca[0] = a[0] + s0 * d[0];
	ca[1] = a[1] + s0 * d[1];
	cb[0] = a[0] + s1 * d[0];
	cb[1] = a[1] + s1 * d[1];
	return 1;
}

static void
sink_put(struct sink *k, int cmd, const double xy[2])
{
	long long q[2] = { llround(xy[0] * 100), llround(xy[1] * 100) };

	if (cmd == 'L' && q[0] == k->last[0] && q[1] == k->last[1])
		return;		/* the same point to the written precision */
	if (!k->opened) {
		out_str(k->o, k->open);
		out_str(k->o, " d=\"");
		k->opened = 1;
	} else
		out_char(k->o, ++k->npts % PATH_PER_LINE == 0 ? '\n' : ' ');
	put_cmd(k->o, cmd, xy);
	k->last[0] = q[0];
	k->last[1] = q[1];
}

/* The next point of the polyline, already in the sink's units. */
static void
sink_xy(struct sink *k, const double xy[2])
{
	double ca[2], cb[2];

	if (k->mode == SINK_FIT) {
		extent_add(k->bb, 2, xy, 1, 2);
		return;
	}
	if (!k->have_prev) {
		k->have_prev = 1;
		k->pen = 0;
	} else if (clip_segment(&k->clip, k->prev, xy, ca, cb)) {
		if (!k->pen)
			sink_put(k, 'M', ca);
		sink_put(k, 'L', cb);
		k->pen = cb[0] == xy[0] && cb[1] == xy[1];
	} else
		k->pen = 0;
	k->prev[0] = xy[0];
	k->prev[1] = xy[1];
}

static void
sink_end(struct sink *k)
{
	if (k->mode == SINK_DRAW && k->opened)
		out_str(k->o, "\"/>\n");
	k->opened = 0;
	k->npts = 0;
	k->have_prev = 0;
	k->pen = 0;
}

/* A single point (a marker) of the world, when fitting. */
static void
sink_point(struct sink *k, const double p[3])
{
	double xy[2];

	sink_map(k, p, xy);
	sink_xy(k, xy);
	sink_end(k);
}

/* ---- sampling: a curve, or an iso-parameter line of a surface ---- */

static void
map_cb(void *ctx, const double p[3], double *xy)
{
	sink_map(ctx, p, xy);
}

static int
emit_cb(void *ctx, double t, const double *xy)
{
	(void)t;
	sink_xy(ctx, xy);
	return 0;
}

/*
 * One polyline of f into k, in k's units, by the sampler with the depths
 * and the tolerance above: a span whose control points are flat (or,
 * drawing, lie beyond the clipping rectangle) is its chord,
 * and a piece that stands is drawn through its middle.
 */
static void
sample_line(const struct sample_src *f, struct sink *k)
{
	struct sample_opts o = { 2, map_cb, k->tol, 1, SAMPLE_MINDEPTH,
	    SAMPLE_MAXDEPTH, SAMPLE_MID, 1, 1, NULL };

	if (k->mode != SINK_FIT)
		o.box = &k->clip;
	sample_walk(f, &o, emit_cb, k);
	sink_end(k);
}

static void
sample_curve(const struct dm_curve *c, struct sink *k)
{
	struct sample_src f = { c, NULL, 0, 0 };

	sample_line(&f, k);
}

/*
 * The iso-parameter lines of one direction (knots U, n, p; the lines are
 * at fixed values of this parameter and sampled over the other one): at
 * every stride-th distinct knot, at most SURF_LINES + 1 of them, and
 * between them so that there are at least SURF_MININT intervals.
 */
static void
sample_isolines(const struct dm_surface *s, int vary_v, struct sink *k)
{
	const double *U = vary_v ? s->U : s->V;
	int n = vary_v ? s->nu : s->nv, p = vary_v ? s->p : s->q;
	int ns = sample_nspans(U, n, p), stride, sub, i, j, seen = 0;
	double lo = U[p], hi;
	struct sample_src f = { NULL, s, vary_v, 0 };

	stride = (ns + SURF_LINES - 1) / SURF_LINES;
	sub = ns >= SURF_MININT ? 1 : (SURF_MININT + ns - 1) / ns;
	for (i = p; i < n; i++) {
		if (!(U[i] < U[i + 1]))
			continue;
		seen++;
		if (seen % stride != 0 && seen != ns)
			continue;	/* a span joined to the next interval */
		hi = U[i + 1];
		for (j = 0; j < sub; j++) {
			f.fixed = lo + (hi - lo) * j / sub;
			sample_line(&f, k);
		}
		lo = hi;
	}
	f.fixed = U[n];
	sample_line(&f, k);
}

/* ---- constraints ---- */

enum mark_kind { MARK_NONE, MARK_PAIR, MARK_DERIV, MARK_FORCE };

/*
 * What a record draws.  PAIR: the curve point before the manipulation
 * (a, a square), the target (b, a circle) and the move's start (from: a,
 * or for a drag the point picked).  DERIV and FORCE: an arrow from the
 * drawn curve's point a along the vector b.
 */
struct mark {
	enum mark_kind kind;
	double a[3], b[3], from[3];
};

/* Two names are the same, and two absent names too. */
static int
same_name(const char *a, const char *b)
{
	return (a == NULL && b == NULL) || (a && b && strcmp(a, b) == 0);
}

/*
 * The curve as it was before the manipulation: the nearest earlier curve
 * of the stream with the same name (cat before.dm after.dm), else the
 * curve itself (a stream not yet solved, or one where the original is not
 * there: its points are the solved ones).
 */
static const struct dm_curve *
before_curve(const struct dm_doc *doc, int i)
{
	int j;

	for (j = i - 1; j >= 0; j--)
		if (doc->obj[j].kind == DM_OBJ_CURVE &&
		    same_name(doc->obj[j].curve.name, doc->obj[i].curve.name))
			return &doc->obj[j].curve;
	return &doc->obj[i].curve;
}

static enum mark_kind
mark_kind(const struct dm_record *r)
{
	if (r->kind == DM_REC_FORCE)
		return MARK_FORCE;
	if (r->kind == DM_REC_PIN || r->kind == DM_REC_DRAG || r->order == 0)
		return MARK_PAIR;
	return MARK_DERIV;
}

static void
record_mark(const struct dm_curve *now, const struct dm_curve *before,
    const struct dm_record *r, struct mark *m)
{
	memset(m, 0, sizeof *m);
	m->kind = mark_kind(r);
	memcpy(m->b, r->x, sizeof m->b);
	if (r->kind == DM_REC_PIN) {
		curve_point(before, r->t, m->a);
		memcpy(m->b, m->a, sizeof m->b);
	} else if (r->kind == DM_REC_DRAG)
		curve_point(before, curve_invert(before, r->from, NULL), m->a);
	else if (r->kind == DM_REC_MOVE) {
		/* a point whose target is where it was, plus the vector */
		curve_point(before, r->t, m->a);
		for (int k = 0; k < 3; k++)
			m->b[k] = m->a[k] + r->x[k];
	} else if (m->kind == MARK_PAIR)
		curve_point(before, r->t, m->a);
	else
		curve_point(now, r->t, m->a);
	if (r->kind == DM_REC_DRAG)
		memcpy(m->from, r->from, sizeof m->from);
	else
		memcpy(m->from, m->a, sizeof m->from);
}

/* Which kinds of marks the records draw, for the legend. */
enum { SEEN_PAIR = 1, SEEN_DERIV = 2, SEEN_FORCE = 4 };

static int
marks_seen(const struct dm_doc *doc)
{
	int i, j, seen = 0;

	for (i = 0; i < doc->nobj; i++) {
		for (j = 0; j < doc->obj[i].nrec; j++) {
			switch (mark_kind(&doc->obj[i].rec[j])) {
			case MARK_PAIR:
				seen |= SEEN_PAIR;
				break;
			case MARK_DERIV:
				seen |= SEEN_DERIV;
				break;
			default:
				seen |= SEEN_FORCE;
				break;
			}
		}
	}
	return seen;
}

/* ---- everything a picture draws, into one sink ---- */

/* A polyline through n points P, P + 4 step, ... (a control polygon). */
static void
trace_polyline(struct sink *k, const double *P, long n, long step)
{
	double xy[2];
	long i;

	for (i = 0; i < n; i++) {
		sink_map(k, P + 4 * i * step, xy);
		sink_xy(k, xy);
	}
	sink_end(k);
}

static void
trace_points(struct sink *k, const double *P, long n)
{
	long i;

	for (i = 0; i < n; i++)
		sink_point(k, P + 4 * i);
}

/*
 * The geometry of the layers, for fitting (the bounding box).  Knot ticks
 * lie on the curve; arrows, of a length in pixels, do not count.
 */
static void
trace(struct sink *k, const struct dm_doc *doc, int layers)
{
	const struct dm_curve *before;
	struct mark m;
	long a;
	int i, j;

	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];
		const struct dm_surface *s = &ob->surface;

		if (ob->kind == DM_OBJ_SURFACE) {
			if (layers & SVG_SURFACE) {
				sample_isolines(s, 0, k);
				sample_isolines(s, 1, k);
			}
			if (layers & SVG_POLYGON) {
				for (a = 0; a < s->nu; a++)
					trace_polyline(k, s->P + 4 * a * s->nv, s->nv, 1);
				for (a = 0; a < s->nv; a++)
					trace_polyline(k, s->P + 4 * a, s->nu, s->nv);
			}
			if (layers & SVG_POINTS)
				trace_points(k, s->P, (long)s->nu * s->nv);
			continue;
		}
		if (layers & (SVG_CURVE | SVG_KNOTS))
			sample_curve(&ob->curve, k);
		if (layers & SVG_POLYGON)
			trace_polyline(k, ob->curve.P, ob->curve.n, 1);
		if (layers & SVG_POINTS)
			trace_points(k, ob->curve.P, ob->curve.n);
		if (!(layers & SVG_CONSTRAINTS) || ob->nrec == 0)
			continue;
		before = before_curve(doc, i);
		for (j = 0; j < ob->nrec; j++) {
			record_mark(&ob->curve, before, &ob->rec[j], &m);
			sink_point(k, m.a);
			if (m.kind == MARK_PAIR) {
				sink_point(k, m.b);
				sink_point(k, m.from);
			}
		}
	}
}

/* ---- fitting ---- */

static void
add_points(struct dm_extent *b, const struct svg_view *v, const double *P, long n)
{
	double xy[2];
	long i;

	for (i = 0; i < n; i++) {
		svg_project(v, P + 4 * i, xy);
		extent_add(b, 2, xy, 1, 2);
	}
}

/* The window of the box of view coordinates, unless it is empty. */
static void
fit_box(struct svg_view *v, const struct dm_extent *box)
{
	if (box->n == 0)
		return;		/* nothing drawn: the default window */
	v->x0 = box->lo[0];
	v->y0 = box->lo[1];
	v->x1 = box->hi[0];
	v->y1 = box->hi[1];
	if (v->x1 - v->x0 == 0 && v->y1 - v->y0 == 0) {
		/* a single point: a window of one unit around it */
		v->x0 -= 0.5;
		v->x1 += 0.5;
		v->y0 -= 0.5;
		v->y1 += 0.5;
	}
	set_scale(v);
}

void
svg_fit(struct svg_view *v, const struct dm_doc *doc, int layers)
{
	struct dm_extent hull = { { 0 }, { 0 }, 0 }, box = { { 0 }, { 0 }, 0 };
	struct sink k;
	int i;

	if (v->windowed)
		return;
	/* the control points bound every curve: a scale for the tolerance */
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];

		if (ob->kind == DM_OBJ_CURVE)
			add_points(&hull, v, ob->curve.P, ob->curve.n);
		else
			add_points(&hull, v, ob->surface.P,
			    (long)ob->surface.nu * ob->surface.nv);
	}
	sink_init(&k, SINK_FIT, v, hull.n == 0 ? 0 :
	    1e-4 * fmax(hull.hi[0] - hull.lo[0], hull.hi[1] - hull.lo[1]));
	k.bb = &box;
	trace(&k, doc, layers);
	fit_box(v, &box);
}

/* ---- drawing ---- */

static const char *
colour(int i)
{
	return palette[i % NPALETTE];
}

/*
 * The stroke-dasharray attribute of object i, its lengths divided by
 * unit (pixels per unit of the element's coordinates), into buf; "" for
 * a solid line.
 */
static const char *
dash_attr(int i, double unit, char *buf, size_t size)
{
	int d = i / NPALETTE % NDASHES, k;
	size_t len;

	buf[0] = '\0';
	for (k = 0; k < ndash[d] && (len = strlen(buf)) + 2 * NUM_MAXLEN < size; k++)
		snprintf(buf + len, size - len, "%s%s", k == 0 ? " stroke-dasharray=\"" : ",",
		    num_text(dashes[d][k] / unit).s);
	if (ndash[d] > 0)
		strcat(buf, "\"");
	return buf;
}

#define DASH_MAX	(24 + 4 * (NUM_MAXLEN + 1))

static void
put_dash(struct dm_out *o, int i)
{
	char buf[DASH_MAX];

	out_str(o, dash_attr(i, 1, buf, sizeof buf));
}

static void
begin_group(struct dm_out *o, const char *layer, const char *attrs)
{
	out_str(o, "<g id=\"layer-");
	out_str(o, layer);
	out_str(o, "\" ");
	out_str(o, attrs);
	out_str(o, ">\n");
}

/*
 * "<g id="KIND-N"" for object i, with its colour as the attribute paint
 * ("stroke", "fill") when paint is not NULL.
 */
static void
object_group(struct dm_out *o, const char *kind, int i, const char *paint)
{
	out_str(o, "<g id=\"");
	out_str(o, kind);
	out_char(o, '-');
	out_long(o, i + 1);
	out_char(o, '"');
	if (paint != NULL) {
		out_char(o, ' ');
		out_str(o, paint);
		out_str(o, "=\"");
		out_str(o, colour(i));
		out_char(o, '"');
		if (strcmp(paint, "stroke") == 0)
			put_dash(o, i);
	}
	out_str(o, ">\n");
}

/*
 * Element start "<path id="KIND-N" stroke="COLOUR"" into buf, with the
 * object's dash pattern when dashed is set.
 */
static const char *
path_open(char *buf, size_t size, const char *kind, int i, int dashed)
{
	char d[DASH_MAX];

	snprintf(buf, size, "<path id=\"%s-%d\" stroke=\"%s\"%s", kind, i + 1,
	    colour(i), dashed ? dash_attr(i, 1, d, sizeof d) : "");
	return buf;
}

/* A sink that writes path elements beginning with open. */
static void
sink_draw(struct sink *k, const struct svg_view *v, struct dm_out *o,
    const char *open)
{
	sink_init(k, SINK_DRAW, v, SAMPLE_TOL);
	k->o = o;
	k->open = open;
}

static void
draw_polyline(struct dm_out *o, const struct svg_view *v, const double *P,
    long n, long step, const char *open)
{
	struct sink k;

	sink_draw(&k, v, o, open);
	trace_polyline(&k, P, n, step);
}

static int
visible(const struct svg_view *v, const double px[2], double pad)
{
	return px[0] >= -pad && px[0] <= v->width + pad &&
	    px[1] >= -pad && px[1] <= v->height + pad;
}

static void
draw_circle(struct dm_out *o, const double c[2], double r, const char *cls,
    const char *stroke, const char *fill)
{
	out_str(o, "<circle class=\"");
	out_str(o, cls);
	out_char(o, '"');
	put_attr(o, "cx", c[0]);
	put_attr(o, "cy", c[1]);
	put_attr(o, "r", r);
	if (stroke) {
		out_str(o, " stroke=\"");
		out_str(o, stroke);
		out_char(o, '"');
	}
	if (fill) {
		out_str(o, " fill=\"");
		out_str(o, fill);
		out_char(o, '"');
	}
	out_str(o, "/>\n");
}

static void
draw_square(struct dm_out *o, const double c[2], const char *stroke)
{
	out_str(o, "<rect class=\"before\"");
	put_attr(o, "x", c[0] - MARK_HALF);
	put_attr(o, "y", c[1] - MARK_HALF);
	put_attr(o, "width", 2 * MARK_HALF);
	put_attr(o, "height", 2 * MARK_HALF);
	out_str(o, " stroke=\"");
	out_str(o, stroke);
	out_str(o, "\"/>\n");
}

static void
draw_segment(struct dm_out *o, const char *cls, const double a[2], const double b[2],
    const char *stroke)
{
	out_str(o, "<line class=\"");
	out_str(o, cls);
	out_char(o, '"');
	put_attr(o, "x1", a[0]);
	put_attr(o, "y1", a[1]);
	put_attr(o, "x2", b[0]);
	put_attr(o, "y2", b[1]);
	if (stroke) {
		out_str(o, " stroke=\"");
		out_str(o, stroke);
		out_char(o, '"');
	}
	out_str(o, "/>\n");
}

/* An arrow of length pixels from a along the pixel direction d. */
static void
draw_arrow(struct dm_out *o, const char *cls, const double a[2], const double d[2],
    double length, const char *stroke)
{
	double len = hypot(d[0], d[1]), e[2], tip[2], h1[2], h2[2];
	/* the head's strokes at 25 degrees either side of the shaft */
	const double c = 0.90630778703665, s = 0.42261826174070;

	if (!(len > 0)) {
		draw_circle(o, a, 1.5, cls, NULL, stroke);
		return;
	}
	e[0] = d[0] / len;
	e[1] = d[1] / len;
	tip[0] = a[0] + length * e[0];
	tip[1] = a[1] + length * e[1];
	/* the shaft, then the head: one stroke from h1 through the tip to h2 */
	h1[0] = tip[0] - HEAD_LEN * (c * e[0] - s * e[1]);
	h1[1] = tip[1] - HEAD_LEN * (s * e[0] + c * e[1]);
	h2[0] = tip[0] - HEAD_LEN * (c * e[0] + s * e[1]);
	h2[1] = tip[1] - HEAD_LEN * (-s * e[0] + c * e[1]);
	out_str(o, "<path class=\"");
	out_str(o, cls);
	out_str(o, "\" stroke=\"");
	out_str(o, stroke);
	out_str(o, "\" d=\"");
	put_cmd(o, 'M', a);
	out_char(o, ' ');
	put_cmd(o, 'L', tip);
	out_char(o, ' ');
	put_cmd(o, 'M', h1);
	out_char(o, ' ');
	put_cmd(o, 'L', tip);
	out_char(o, ' ');
	put_cmd(o, 'L', h2);
	out_str(o, "\"/>\n");
}

static void
draw_surfaces(struct dm_out *o, const struct dm_doc *doc, const struct svg_view *v)
{
	struct sink k;
	int i;

	begin_group(o, "surface", "fill=\"none\" stroke-width=\"0.6\"");
	for (i = 0; i < doc->nobj; i++) {
		if (doc->obj[i].kind != DM_OBJ_SURFACE)
			continue;
		object_group(o, "surface", i, "stroke");
		sink_draw(&k, v, o, "<path");
		sample_isolines(&doc->obj[i].surface, 0, &k);
		sample_isolines(&doc->obj[i].surface, 1, &k);
		out_str(o, "</g>\n");
	}
	out_str(o, "</g>\n");
}

static void
draw_polygons(struct dm_out *o, const struct dm_doc *doc, const struct svg_view *v)
{
	char open[64];
	int i, a, b;

	begin_group(o, "polygon", "fill=\"none\" stroke-width=\"0.75\" "
	    "stroke-dasharray=\"4,3\"");
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];
		const struct dm_surface *s = &ob->surface;

		if (ob->kind == DM_OBJ_CURVE) {
			draw_polyline(o, v, ob->curve.P, ob->curve.n, 1,
			    path_open(open, sizeof open, "polygon", i, 0));
			continue;
		}
		/* the control net: rows P(a, .) and columns P(., b) */
		object_group(o, "net", i, "stroke");
		for (a = 0; a < s->nu; a++)
			draw_polyline(o, v, s->P + 4L * a * s->nv, s->nv, 1, "<path");
		for (b = 0; b < s->nv; b++)
			draw_polyline(o, v, s->P + 4L * b, s->nu, s->nv, "<path");
		out_str(o, "</g>\n");
	}
	out_str(o, "</g>\n");
}

/* ---- exact curves: Bezier pieces in view coordinates ---- */

#define CURVE_WIDTH	1.5	/* the curves' stroke, pixels */
#define BEZ_MAXDEPTH	60	/* most halvings of a piece too large to write */
#define BEZ_PER_LINE	4	/* pieces per line of a path's d attribute */

/*
 * An exact path being written.  Its numbers are view coordinates, which
 * the group's matrix maps to pixels.  A piece whose control points (in
 * pixels) all lie outside the clipping rectangle [-W, 2W] x [-H, 2H] is
 * left out, its curve being inside their hull; one that reaches beyond
 * [-2W, 3W] x [-2H, 3H] is halved (de Casteljau at 1/2) until its halves
 * fit, so that a zoomed picture hands a renderer no pixel coordinate far
 * beyond the picture.
 */
struct bez_path {
	struct dm_out *o;
	const struct svg_view *v;
	const char *open;	/* element start, written before the first piece */
	int opened, pen, pieces;
	double end[2];		/* where the path ends, view coordinates */
	struct dm_extent clip, room;
};

/* A number of an exact path: the shortest round trip, "-0" as "0". */
static void
put_exact(struct dm_out *o, double x)
{
	out_num(o, x + 0.0);
}

static void
bez_point(struct bez_path *bp, const double q[2])
{
	out_char(bp->o, ' ');
	put_exact(bp->o, q[0]);
	out_char(bp->o, ' ');
	put_exact(bp->o, q[1]);
}

/* The piece of degree p with control points q (view coordinates). */
static void
bez_piece(struct bez_path *bp, double q[][2], int p, int depth)
{
	static const char cmd[] = "?LQC";
	struct dm_extent box = { { 0 }, { 0 }, 0 };
	const struct svg_view *v = bp->v;
	double px[2], l[4][2], r[4][2];
	int k, j;

	for (k = 0; k <= p; k++) {
		px[0] = 0.5 * v->width + v->scale * (q[k][0] - 0.5 * (v->x0 + v->x1));
		px[1] = 0.5 * v->height - v->scale * (q[k][1] - 0.5 * (v->y0 + v->y1));
		extent_add(&box, 2, px, 1, 2);
	}
	if (box.hi[0] < bp->clip.lo[0] || box.lo[0] > bp->clip.hi[0] ||
	    box.hi[1] < bp->clip.lo[1] || box.lo[1] > bp->clip.hi[1]) {
		bp->pen = 0;
		return;
	}
	if (depth < BEZ_MAXDEPTH && !(box.lo[0] >= bp->room.lo[0] &&
	    box.hi[0] <= bp->room.hi[0] && box.lo[1] >= bp->room.lo[1] &&
	    box.hi[1] <= bp->room.hi[1])) {
		/* de Casteljau's triangle: its left edge is l, its right edge r */
		for (k = 0; k <= p; k++) {
			for (j = 0; j < 2; j++) {
				l[k][j] = q[0][j];
				r[p - k][j] = q[p - k][j];
			}
			for (j = 0; j < p - k; j++) {
				q[j][0] = 0.5 * (q[j][0] + q[j + 1][0]);
				q[j][1] = 0.5 * (q[j][1] + q[j + 1][1]);
			}
		}
		bez_piece(bp, l, p, depth + 1);
		bez_piece(bp, r, p, depth + 1);
		return;
	}
	if (!bp->opened) {
		out_str(bp->o, bp->open);
		out_str(bp->o, " d=\"M");
		bez_point(bp, q[0]);
		bp->opened = 1;
	} else if (!bp->pen || bp->end[0] != q[0][0] || bp->end[1] != q[0][1]) {
		out_str(bp->o, ++bp->pieces % BEZ_PER_LINE == 0 ? "\nM" : " M");
		bez_point(bp, q[0]);
	}
	out_char(bp->o, ++bp->pieces % BEZ_PER_LINE == 0 ? '\n' : ' ');
	out_char(bp->o, cmd[p]);
	for (k = 1; k <= p; k++)
		bez_point(bp, q[k]);
	bp->end[0] = q[p][0];
	bp->end[1] = q[p][1];
	bp->pen = 1;
}

/*
 * Curve i written exactly: 0, or 1 when it cannot be (rational, of a
 * degree above 3, or its Bezier points beyond DM_MAXCP), -1 with e filled
 * when memory runs out.  A linear map takes a Bezier curve to the Bezier
 * curve of the mapped control points, so that the projected control
 * points of its pieces make the projected curve exactly.  The stroke's
 * width and dashes are given in the path's units, 1/s of a pixel, so that
 * the matrix makes them the pixels of the other curves' (the SVG 1.1 way:
 * librsvg, for one, ignores vector-effect).  O(n p^2).
 */
static int
exact_curve(struct dm_out *o, const struct svg_view *v, const struct dm_doc *doc,
    int i, struct dm_err *e)
{
	const struct dm_curve *c = &doc->obj[i].curve;
	struct dm_curve bz;
	struct bez_path bp;
	struct dm_err e2;
	char open[160 + 7 * NUM_MAXLEN + DASH_MAX], num[7][NUM_MAXLEN + 1], d[DASH_MAX];
	double q[4][2], m[6];
	int j, k, np;

	/* px = s X + (W/2 - s cx), py = -s Y + (H/2 + s cy) */
	m[0] = v->scale;
	m[1] = m[2] = 0;
	m[3] = -v->scale;
	m[4] = 0.5 * v->width - v->scale * (0.5 * (v->x0 + v->x1));
	m[5] = 0.5 * v->height + v->scale * (0.5 * (v->y0 + v->y1));
	/* a window too wide for doubles (s = 0) has no matrix: sampled, as before */
	if (c->rational || c->p > 3 || !(v->scale > 0) || !isfinite(CURVE_WIDTH / v->scale) ||
	    !isfinite(m[4]) || !isfinite(m[5]))
		return 1;
	if (knot_bezier(c, &bz, &e2) < 0) {
		if (e2.cls != DM_ENOMEM)
			return 1;
		*e = e2;
		return -1;
	}
	for (k = 0; k < 6; k++)
		num_format(num[k], m[k] + 0.0);
	num_format(num[6], CURVE_WIDTH / v->scale);
	snprintf(open, sizeof open, "<g transform=\"matrix(%s %s %s %s %s %s)\">\n"
	    "<path id=\"curve-%d\" stroke=\"%s\" stroke-width=\"%s\"%s",
	    num[0], num[1], num[2], num[3], num[4], num[5], i + 1, colour(i), num[6],
	    dash_attr(i, v->scale, d, sizeof d));
	memset(&bp, 0, sizeof bp);
	bp.o = o;
	bp.v = v;
	bp.open = open;
	for (k = 0; k < 2; k++) {
		double side = k == 0 ? v->width : v->height;

		bp.clip.lo[k] = -side;
		bp.clip.hi[k] = 2 * side;
		bp.room.lo[k] = -2 * side;
		bp.room.hi[k] = 3 * side;
	}
	np = (bz.n - 1) / bz.p;
	for (j = 0; j < np; j++) {
		for (k = 0; k <= bz.p; k++)
			svg_project(v, bz.P + 4 * (bz.p * j + k), q[k]);
		bez_piece(&bp, q, bz.p, 0);
	}
	if (bp.opened)
		out_str(o, "\"/>\n</g>\n");
	curve_free(&bz);
	return 0;
}

static int
draw_curves(struct dm_out *o, const struct dm_doc *doc, const struct svg_view *v,
    struct dm_err *e)
{
	struct sink k;
	char open[64 + DASH_MAX];
	int i, r;

	begin_group(o, "curve", "fill=\"none\" stroke-width=\"1.5\" "
	    "stroke-linejoin=\"round\"");
	for (i = 0; i < doc->nobj; i++) {
		if (doc->obj[i].kind != DM_OBJ_CURVE)
			continue;
		if ((r = exact_curve(o, v, doc, i, e)) < 0)
			return -1;
		if (r == 0)
			continue;
		sink_draw(&k, v, o, path_open(open, sizeof open, "curve", i, 1));
		sample_curve(&doc->obj[i].curve, &k);
	}
	out_str(o, "</g>\n");
	return 0;
}

/* Ticks across the curve at its distinct knots in the domain. */
static void
draw_knots(struct dm_out *o, const struct dm_doc *doc, const struct svg_view *v)
{
	double d[6], px[2], t[2], len, a[2], b[2];
	int i, j;

	begin_group(o, "knots", "stroke-width=\"1\"");
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_curve *c = &doc->obj[i].curve;

		if (doc->obj[i].kind != DM_OBJ_CURVE)
			continue;
		object_group(o, "knots", i, "stroke");
		for (j = c->p; j <= c->n; j++) {
			if (j > c->p && c->U[j] == c->U[j - 1])
				continue;
			curve_derivs(c, c->U[j], 1, d);
			svg_pixel(v, d, px);
			if (!visible(v, px, TICK_HALF))
				continue;
			pixel_dir(v, d + 3, t);
			len = hypot(t[0], t[1]);
			if (len > 0) {
				/* across the tangent: (t0, t1) turned by 90 degrees */
				a[0] = px[0] - TICK_HALF * t[1] / len;
				a[1] = px[1] + TICK_HALF * t[0] / len;
				b[0] = px[0] + TICK_HALF * t[1] / len;
				b[1] = px[1] - TICK_HALF * t[0] / len;
			} else {
				a[0] = b[0] = px[0];
				a[1] = px[1] - TICK_HALF;
				b[1] = px[1] + TICK_HALF;
			}
			draw_segment(o, "knot", a, b, NULL);
		}
		out_str(o, "</g>\n");
	}
	out_str(o, "</g>\n");
}

static void
draw_points(struct dm_out *o, const struct dm_doc *doc, const struct svg_view *v)
{
	double px[2];
	const double *P;
	long n, j;
	int i;

	begin_group(o, "points", "stroke=\"none\"");
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];

		if (ob->kind == DM_OBJ_CURVE) {
			P = ob->curve.P;
			n = ob->curve.n;
		} else {
			P = ob->surface.P;
			n = (long)ob->surface.nu * ob->surface.nv;
		}
		object_group(o, "points", i, "fill");
		for (j = 0; j < n; j++) {
			svg_pixel(v, P + 4 * j, px);
			if (visible(v, px, POINT_R))
				draw_circle(o, px, POINT_R, "cp", NULL, NULL);
		}
		out_str(o, "</g>\n");
	}
	out_str(o, "</g>\n");
}

static void
draw_constraints(struct dm_out *o, const struct dm_doc *doc, const struct svg_view *v)
{
	const struct dm_curve *before;
	struct mark m;
	double a[2], b[2];
	int i, j;
	const char *col;

	begin_group(o, "constraints", "fill=\"none\" stroke-width=\"1.25\"");
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];

		if (ob->kind != DM_OBJ_CURVE || ob->nrec == 0)
			continue;
		col = colour(i);
		before = before_curve(doc, i);
		object_group(o, "constraints", i, NULL);
		for (j = 0; j < ob->nrec; j++) {
			record_mark(&ob->curve, before, &ob->rec[j], &m);
			if (m.kind == MARK_PAIR) {
				/* the move first: the marks over its ends */
				svg_pixel(v, m.from, a);
				svg_pixel(v, m.b, b);
				if (hypot(b[0] - a[0], b[1] - a[1]) > MARK_HALF)
					draw_segment(o, "move", a, b, "#808080");
				svg_pixel(v, m.a, a);
				draw_square(o, a, col);
				draw_circle(o, b, TARGET_R, "target", col, NULL);
			} else {
				svg_pixel(v, m.a, a);
				pixel_dir(v, m.b, b);
				draw_arrow(o, m.kind == MARK_DERIV ? "deriv" : "force",
				    a, b, ARROW_LEN, m.kind == MARK_DERIV ? col : "#404040");
			}
		}
		out_str(o, "</g>\n");
	}
	out_str(o, "</g>\n");
}

/* ---- the frame: axes, grid, scale bar, title and legend ---- */

#define TICK_MINPX	48.0	/* least distance of two ticks, pixels */
#define TICK_LEN	5.0
#define LABEL_SIZE	11.0	/* tick labels' font size */
#define LABEL_CHAR	6.5	/* an estimate of a character's width at 11 px */
#define NAME_ROW	16.0	/* an axis name's row */
#define TITLE_ROW	28.0
#define SCALE_ROW	24.0
#define FRAME_PAD	8.0	/* to the picture's edges */
#define GRID_GREY	"#e4e4e4"
#define LEGEND_GAP	12.0	/* between the plot and the legend */
#define LEGEND_LINE	16.0
#define LEGEND_CHAR	7.0	/* an estimate of a character's width at 12 px */
#define LEGEND_MAX	24	/* objects named in the legend; then "and N more" */
#define LEGEND_WEIGHTS	3	/* weights named in a label; then "..." */
#define WEIGHT_TOL	1e-6	/* relative: a weight this near the default is it */

struct legend {
	int nshow;		/* objects named */
	int rows;
	int seen;		/* marks in the key */
	double x, y, w, h;	/* the box, in the picture */
};

/*
 * The picture around the plot.  Ticks are at the multiples k step of the
 * view coordinates the plot shows, for k in [kx0, kx1] across and [ky0,
 * ky1] up; step = m 10^e10, m in {1, 2, 5}.
 */
struct frame {
	double step;		/* 0: no ticks */
	int m, e10;
	long kx0, kx1, ky0, ky1;
	const char *xname, *yname;	/* the model axes the screen's are, or NULL */
	double ox, oy;		/* the plot's top left corner in the picture */
	double below;		/* the axes' rows under the plot */
	int width, height;	/* the picture */
	struct legend lg;
};

/* 10^k, exactly for 0 <= k <= 22. */
static double
ten(int k)
{
	double x = 1;

	if (k > 22)
		return pow(10, k);
	while (k-- > 0)
		x *= 10;
	return x;
}

/* q 10^e, correctly rounded when q and 10^|e| are exact. */
static double
decimal(double q, int e)
{
	return e >= 0 ? q * ten(e) : q / ten(-e);
}

/* The label of tick k: k step in the shortest text, "0.3" for 3 10^-1. */
static int
tick_text(const struct frame *f, long k, char buf[NUM_MAXLEN + 1])
{
	return num_format(buf, decimal((double)k * f->m, f->e10) + 0.0);
}

/* Ticks k step within [lo, hi], allowing for rounding at the ends. */
static int
tick_range(double lo, double hi, double step, long *k0, long *k1)
{
	double a = ceil(lo / step - 1e-9), b = floor(hi / step + 1e-9);

	if (!(fabs(a) < 1e15 && fabs(b) < 1e15) || a > b)
		return -1;
	*k0 = (long)a;
	*k1 = (long)b;
	return 0;
}

/*
 * The tick step: the least 1, 2 or 5 times a power of ten that puts the
 * ticks TICK_MINPX apart (one step for both axes, which share the scale)
 * and leaves the widest label across room.
 */
static void
frame_ticks(struct frame *f, const struct svg_view *v)
{
	static const int mant[3] = { 1, 2, 5 };
	char buf[NUM_MAXLEN + 1];
	double box[4], want = TICK_MINPX / v->scale;
	int e0, i, chars, l;
	long k;

	f->step = 0;
	if (!(want > 0 && want < 1e300 && want > 1e-300))
		return;
	svg_shown(v, box);
	e0 = (int)floor(log10(want));
	for (i = 0; i < 12; i++) {
		f->m = mant[i % 3];
		f->e10 = e0 + i / 3;
		f->step = decimal(f->m, f->e10);
		if (f->step * v->scale < TICK_MINPX * (1 - 1e-12))
			continue;
		if (tick_range(box[0], box[2], f->step, &f->kx0, &f->kx1) < 0)
			f->kx0 = 1, f->kx1 = 0;
		if (tick_range(box[1], box[3], f->step, &f->ky0, &f->ky1) < 0)
			f->ky0 = 1, f->ky1 = 0;
		chars = 0;
		for (k = f->kx0; k <= f->kx1; k++)
			if ((l = tick_text(f, k, buf)) > chars)
				chars = l;
		if (chars * LABEL_CHAR + 8 <= f->step * v->scale)
			return;
	}
	f->step = 0;
}

/* "x" when d is the model's x axis, "-x" when it is the opposite, ... */
static const char *
axis_name(const double d[3])
{
	static const char *const names[2][3] = { { "x", "y", "z" }, { "-x", "-y", "-z" } };
	int i;

	for (i = 0; i < 3; i++)
		if (fabs(d[i]) == 1 && d[(i + 1) % 3] == 0 && d[(i + 2) % 3] == 0)
			return names[d[i] < 0][i];
	return NULL;
}

/*
 * " (w3 = 3.9)" after the label of curve i for the weights its
 * constraints carry that differ from their defaults, the weight of the
 * before curve at T (what dmsolve(1) takes when none is given);
 * " (default weights)" when every weight carried is the default and the
 * before curve is an earlier one.  A curve that is its own before curve
 * may be a solved one, which meets its weights (its weight at T is the
 * constraint's), so that its weights would all look like defaults.
 * Constraints are counted from 1, forces not, as dmsolve -W counts them.
 */
static void
weights_label(const struct dm_doc *doc, int i, char *buf, size_t size)
{
	const struct dm_object *ob = &doc->obj[i];
	const struct dm_curve *before = before_curve(doc, i);
	size_t len = strlen(buf);
	double t, w0;
	int j, n = 0, given = 0, named = 0;

	for (j = 0; j < ob->nrec; j++) {
		const struct dm_record *r = &ob->rec[j];

		if (r->kind == DM_REC_FORCE)
			continue;
		n++;
		if (!r->has_w)
			continue;
		given++;
		t = r->kind == DM_REC_DRAG ? curve_invert(before, r->from, NULL) : r->t;
		w0 = curve_weight(before, t);
		if (fabs(r->w - w0) <= WEIGHT_TOL * fabs(w0))
			continue;
		if (len + 1 >= size)
			return;
		if (named == LEGEND_WEIGHTS) {
			snprintf(buf + len, size - len, ", ...");
			len = strlen(buf);
			break;
		}
		snprintf(buf + len, size - len, "%sw%d = %s", named ? ", " : " (", n,
		    num_text(r->w).s);
		len = strlen(buf);
		named++;
	}
	if (len + 1 < size && (named || (given && before != &ob->curve)))
		snprintf(buf + len, size - len, named ? ")" : " (default weights)");
}

/*
 * The legend's label: the name, or "curve 3" / "surface 3" for an object
 * without one; " (before)" after a curve that a later curve of the same
 * name follows, the curve that before_curve finds for it; then the
 * weights (weights_label).
 */
static const char *
object_label(const struct dm_doc *doc, int i, char *buf, size_t size)
{
	const struct dm_object *ob = &doc->obj[i];
	const char *name = ob->head.name;
	const char *kind = dm_obj_kind_name(ob->kind);
	const char *suffix = "";
	int j;

	for (j = i + 1; ob->kind == DM_OBJ_CURVE && j < doc->nobj; j++) {
		if (doc->obj[j].kind == DM_OBJ_CURVE &&
		    same_name(doc->obj[j].curve.name, name)) {
			suffix = " (before)";
			break;
		}
	}
	if (name)
		snprintf(buf, size, "%s%s", name, suffix);
	else
		snprintf(buf, size, "%s %d%s", kind, i + 1, suffix);
	if (ob->kind == DM_OBJ_CURVE)
		weights_label(doc, i, buf, size);
	return buf;
}

#define LABEL_MAX	(DM_MAXNAME + 64 + LEGEND_WEIGHTS * (NUM_MAXLEN + 16))

/* The legend's size, or 0 rows when it has nothing to say. */
static void
legend_layout(const struct dm_doc *doc, int seen, struct legend *lg)
{
	char buf[LABEL_MAX];
	int i, c, chars = 10;

	lg->seen = seen;
	lg->nshow = doc->nobj < LEGEND_MAX ? doc->nobj : LEGEND_MAX;
	lg->rows = lg->nshow + (doc->nobj > lg->nshow);
	for (i = 0; i < lg->nshow; i++)
		if ((c = text_chars(object_label(doc, i, buf, sizeof buf))) > chars)
			chars = c;
	lg->rows += (seen & SEEN_PAIR ? 2 : 0) + (seen & SEEN_DERIV ? 1 : 0) +
	    (seen & SEEN_FORCE ? 1 : 0);
	lg->w = 40 + LEGEND_CHAR * chars;
	lg->h = LEGEND_LINE * lg->rows + 8;
}

/*
 * Where everything goes: the plot at (ox, oy), the y labels to its left,
 * the title above, the x labels and the scale bar below, the legend to
 * its right, and the picture just large enough for them.
 */
static void
frame_layout(struct frame *f, const struct dm_doc *doc, const struct svg_view *v,
    int layers, const char *title)
{
	char buf[NUM_MAXLEN + 1];
	double left = 0, top = 0, right = 0, below = 0;
	int chars = 0, l;
	long k;

	memset(f, 0, sizeof *f);
	if (layers & (SVG_AXES | SVG_GRID | SVG_SCALE))
		frame_ticks(f, v);
	if (layers & SVG_AXES) {
		for (k = f->ky0; f->step > 0 && k <= f->ky1; k++)
			if ((l = tick_text(f, k, buf)) > chars)
				chars = l;
		f->xname = axis_name(v->r);
		f->yname = axis_name(v->u);
		left = FRAME_PAD + (f->yname ? NAME_ROW : 0) + chars * LABEL_CHAR +
		    TICK_LEN + 4;
		below = TICK_LEN + 4 + LABEL_SIZE + (f->xname ? NAME_ROW : 0);
		top = FRAME_PAD;
		right = 4 * LABEL_CHAR;
	}
	f->below = below;
	if ((layers & SVG_SCALE) && f->step > 0) {
		below += SCALE_ROW;
		left = fmax(left, FRAME_PAD);
	}
	if (below > 0)
		below += FRAME_PAD / 2;
	if (title != NULL)
		top = TITLE_ROW;
	f->lg.rows = 0;
	if (layers & SVG_LEGEND) {
		legend_layout(doc, layers & SVG_CONSTRAINTS ? marks_seen(doc) : 0, &f->lg);
		if (f->lg.rows > 0)
			right = LEGEND_GAP + f->lg.w + FRAME_PAD;
	}
	f->ox = ceil(left);
	f->oy = ceil(top);
	f->width = (int)ceil(f->ox + v->width + right);
	f->height = (int)ceil(f->oy + v->height + below);
	f->lg.x = f->ox + v->width + LEGEND_GAP;
	f->lg.y = f->oy;
	if (f->lg.rows > 0 && f->height < f->lg.y + f->lg.h + FRAME_PAD)
		f->height = (int)ceil(f->lg.y + f->lg.h + FRAME_PAD);
}

/* View coordinates to plot pixels, one axis: 0 across, 1 up. */
static double
plot_px(const struct svg_view *v, int axis, double x)
{
	if (axis == 0)
		return 0.5 * v->width + v->scale * (x - 0.5 * (v->x0 + v->x1));
	return 0.5 * v->height - v->scale * (x - 0.5 * (v->y0 + v->y1));
}

static void
put_line(struct dm_out *o, const char *cls, double x1, double y1, double x2, double y2)
{
	double a[2] = { x1, y1 }, b[2] = { x2, y2 };

	draw_segment(o, cls, a, b, NULL);
}

/* A text element at (x, y), anchored, with its class. */
static void
put_label(struct dm_out *o, const char *cls, double x, double y, const char *anchor,
    const char *s)
{
	out_str(o, "<text class=\"");
	out_str(o, cls);
	out_char(o, '"');
	put_attr(o, "x", x);
	put_attr(o, "y", y);
	if (anchor != NULL) {
		out_str(o, " text-anchor=\"");
		out_str(o, anchor);
		out_char(o, '"');
	}
	out_char(o, '>');
	put_text(o, s);
	out_str(o, "</text>\n");
}

static void
draw_grid(struct dm_out *o, const struct frame *f, const struct svg_view *v)
{
	double x;
	long k;

	begin_group(o, "grid", "fill=\"none\" stroke=\"" GRID_GREY "\" stroke-width=\"1\"");
	for (k = f->kx0; k <= f->kx1; k++) {
		x = plot_px(v, 0, (double)k * f->step);
		put_line(o, "grid-x", x, 0, x, v->height);
	}
	for (k = f->ky0; k <= f->ky1; k++) {
		x = plot_px(v, 1, (double)k * f->step);
		put_line(o, "grid-y", 0, x, v->width, x);
	}
	out_str(o, "</g>\n");
}

/* The plot's frame, the ticks out of it, their labels and the axes' names. */
static void
draw_axes(struct dm_out *o, const struct frame *f, const struct svg_view *v)
{
	char buf[NUM_MAXLEN + 1];
	double x, W = v->width, H = v->height;
	long k;

	begin_group(o, "axes", "fill=\"none\" stroke=\"#000000\" stroke-width=\"1\"");
	out_str(o, "<rect class=\"frame\" x=\"0\" y=\"0\"");
	put_attr(o, "width", W);
	put_attr(o, "height", H);
	out_str(o, "/>\n");
	for (k = f->kx0; f->step > 0 && k <= f->kx1; k++) {
		x = plot_px(v, 0, (double)k * f->step);
		put_line(o, "tick-x", x, H, x, H + TICK_LEN);
	}
	for (k = f->ky0; f->step > 0 && k <= f->ky1; k++) {
		x = plot_px(v, 1, (double)k * f->step);
		put_line(o, "tick-y", 0, x, -TICK_LEN, x);
	}
	out_str(o, "<g fill=\"#000000\" stroke=\"none\" font-family=\"sans-serif\" "
	    "font-size=\"11\">\n");
	for (k = f->kx0; f->step > 0 && k <= f->kx1; k++) {
		tick_text(f, k, buf);
		put_label(o, "label-x", plot_px(v, 0, (double)k * f->step),
		    H + TICK_LEN + 3 + LABEL_SIZE - 1, "middle", buf);
	}
	for (k = f->ky0; f->step > 0 && k <= f->ky1; k++) {
		tick_text(f, k, buf);
		put_label(o, "label-y", -TICK_LEN - 3, plot_px(v, 1, (double)k * f->step) + 4,
		    "end", buf);
	}
	if (f->xname)
		put_label(o, "name-x", W / 2, f->below - 3 + H, "middle", f->xname);
	if (f->yname) {
		x = -(f->ox - FRAME_PAD - NAME_ROW / 2 - 4);
		out_str(o, "<text class=\"name-y\"");
		put_attr(o, "x", x);
		put_attr(o, "y", H / 2);
		out_str(o, " text-anchor=\"middle\" transform=\"rotate(-90 ");
		put_px(o, x);
		out_char(o, ' ');
		put_px(o, H / 2);
		out_str(o, ")\">");
		put_text(o, f->yname);
		out_str(o, "</text>\n");
	}
	out_str(o, "</g>\n</g>\n");
}

/* A bar of one tick step under the plot, at its left, and its length. */
static void
draw_scale(struct dm_out *o, const struct frame *f, const struct svg_view *v)
{
	char buf[NUM_MAXLEN + 1];
	double y = v->height + f->below + SCALE_ROW / 2 + 2, len = f->step * v->scale;

	begin_group(o, "scale", "fill=\"none\" stroke=\"#000000\" stroke-width=\"1.5\"");
	put_line(o, "bar", 0, y, len, y);
	put_line(o, "bar-end", 0, y - 4, 0, y + 4);
	put_line(o, "bar-end", len, y - 4, len, y + 4);
	tick_text(f, 1, buf);
	out_str(o, "<g fill=\"#000000\" stroke=\"none\" font-family=\"sans-serif\" "
	    "font-size=\"11\">\n");
	put_label(o, "bar-length", len + 6, y + 4, NULL, buf);
	out_str(o, "</g>\n</g>\n");
}

static void
draw_title(struct dm_out *o, const struct frame *f, const struct svg_view *v,
    const char *title)
{
	out_str(o, "<text id=\"title\"");
	put_attr(o, "x", f->ox + 0.5 * v->width);
	put_attr(o, "y", 19);
	out_str(o, " text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"14\" "
	    "fill=\"#000000\">");
	put_text(o, title);
	out_str(o, "</text>\n");
}

static void
legend_text(struct dm_out *o, const struct legend *lg, double y, const char *s)
{
	out_str(o, "<text");
	put_attr(o, "x", lg->x + 32);
	put_attr(o, "y", y + 4);
	out_char(o, '>');
	put_text(o, s);
	out_str(o, "</text>\n");
}

static void
draw_legend(struct dm_out *o, const struct dm_doc *doc, const struct legend *lg)
{
	static const char *const marks[] = { "before", "target", "derivative", "force" };
	static const int bits[] = { SEEN_PAIR, SEEN_PAIR, SEEN_DERIV, SEEN_FORCE };
	static const double east[2] = { 1, 0 };
	char buf[LABEL_MAX];
	double y, a[2], b[2];
	int i;

	begin_group(o, "legend", "font-family=\"sans-serif\" font-size=\"12\" "
	    "fill=\"#000000\"");
	out_str(o, "<rect");
	put_attr(o, "x", lg->x);
	put_attr(o, "y", lg->y);
	put_attr(o, "width", lg->w);
	put_attr(o, "height", lg->h);
	out_str(o, " fill=\"#ffffff\" stroke=\"#c0c0c0\"/>\n");
	y = lg->y + 4 + LEGEND_LINE / 2;
	for (i = 0; i < lg->nshow; i++, y += LEGEND_LINE) {
		out_str(o, "<line");
		put_attr(o, "x1", lg->x + 6);
		put_attr(o, "y1", y);
		put_attr(o, "x2", lg->x + 26);
		put_attr(o, "y2", y);
		out_str(o, " stroke=\"");
		out_str(o, colour(i));
		out_char(o, '"');
		put_dash(o, i);
		out_str(o, " stroke-width=\"2\"/>\n");
		legend_text(o, lg, y, object_label(doc, i, buf, sizeof buf));
	}
	if (doc->nobj > lg->nshow) {
		snprintf(buf, sizeof buf, "and %d more", doc->nobj - lg->nshow);
		legend_text(o, lg, y, buf);
		y += LEGEND_LINE;
	}
	for (i = 0; i < 4; i++) {
		if (!(lg->seen & bits[i]))
			continue;
		a[0] = lg->x + 16;
		b[0] = lg->x + 6;
		a[1] = b[1] = y;
		out_str(o, "<g fill=\"none\" stroke-width=\"1.25\">\n");
		if (i == 0)
			draw_square(o, a, "#000000");
		else if (i == 1)
			draw_circle(o, a, TARGET_R, "target", "#000000", NULL);
		else
			draw_arrow(o, i == 2 ? "deriv" : "force", b, east, 20,
			    i == 2 ? "#000000" : "#404040");
		out_str(o, "</g>\n");
		legend_text(o, lg, y, marks[i]);
		y += LEGEND_LINE;
	}
	out_str(o, "</g>\n");
}

/* The XML declaration, the svg element and the white background. */
static void
begin_svg(struct dm_out *o, int width, int height)
{
	out_str(o, "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n");
	out_str(o, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"");
	out_long(o, width);
	out_str(o, "\" height=\"");
	out_long(o, height);
	out_str(o, "\" viewBox=\"0 0 ");
	out_long(o, width);
	out_char(o, ' ');
	out_long(o, height);
	out_str(o, "\">\n");
	out_str(o, "<rect id=\"background\" x=\"0\" y=\"0\" width=\"100%\" "
	    "height=\"100%\" fill=\"#ffffff\"/>\n");
}

void
svg_shown(const struct svg_view *v, double box[4])
{
	double hw = 0.5 * v->width / v->scale, hh = 0.5 * v->height / v->scale;
	double cx = 0.5 * (v->x0 + v->x1), cy = 0.5 * (v->y0 + v->y1);

	if (!isfinite(cx - hw) || !isfinite(cx + hw) || !isfinite(cy - hh) ||
	    !isfinite(cy + hh)) {
		/* a window too wide for doubles: itself, the nearest there is */
		box[0] = v->x0;
		box[1] = v->y0;
		box[2] = v->x1;
		box[3] = v->y1;
		return;
	}
	box[0] = cx - hw;
	box[1] = cy - hh;
	box[2] = cx + hw;
	box[3] = cy + hh;
}

int
svg_write(struct dm_out *o, const struct dm_doc *doc, const struct svg_view *v,
    int layers, const char *title, struct dm_err *e)
{
	struct frame f;
	int clip;

	frame_layout(&f, doc, v, layers, title);
	begin_svg(o, f.width, f.height);
	/*
	 * The drawing is clipped to the plot, the frame around it is not; a
	 * picture that is the plot alone has the viewport for that.
	 */
	clip = f.width != v->width || f.height != v->height;
	if (clip) {
		out_str(o, "<defs><clipPath id=\"plot-clip\"><rect x=\"0\" y=\"0\"");
		put_attr(o, "width", v->width);
		put_attr(o, "height", v->height);
		out_str(o, "/></clipPath></defs>\n");
	}
	out_str(o, "<g id=\"plot\" transform=\"translate(");
	out_long(o, (long)f.ox);
	out_char(o, ' ');
	out_long(o, (long)f.oy);
	out_str(o, ")\">\n");
	if ((layers & SVG_GRID) && f.step > 0)
		draw_grid(o, &f, v);
	if (clip)
		out_str(o, "<g clip-path=\"url(#plot-clip)\">\n");
	if (layers & SVG_SURFACE)
		draw_surfaces(o, doc, v);
	if (layers & SVG_POLYGON)
		draw_polygons(o, doc, v);
	if ((layers & SVG_CURVE) && draw_curves(o, doc, v, e) < 0)
		return -1;
	if (layers & SVG_KNOTS)
		draw_knots(o, doc, v);
	if (layers & SVG_POINTS)
		draw_points(o, doc, v);
	if (layers & SVG_CONSTRAINTS)
		draw_constraints(o, doc, v);
	if (clip)
		out_str(o, "</g>\n");
	if (layers & SVG_AXES)
		draw_axes(o, &f, v);
	if ((layers & SVG_SCALE) && f.step > 0)
		draw_scale(o, &f, v);
	out_str(o, "</g>\n");
	if (title != NULL)
		draw_title(o, &f, v, title);
	if ((layers & SVG_LEGEND) && f.lg.rows > 0)
		draw_legend(o, doc, &f.lg);
	out_str(o, "</svg>\n");
	return 0;
}

/* ---- an OBJ mesh ---- */

#define SHADE_AMBIENT	0.15	/* the shade of a face lit edge-on */
#define SHADE_DIFFUSE	0.8	/* and what a face lit head-on adds */
#define EDGE_GREY	"#202020"

/* A face drawn: its depth along d and its number, the sort's keys. */
struct depth_key {
	double depth;
	long f;
	unsigned char grey;
};

/* Far to near, and of equal depth the face first in the file first. */
static int
cmp_depth(const void *a, const void *b)
{
	const struct depth_key *x = a, *y = b;

	if (x->depth != y->depth)
		return x->depth < y->depth ? -1 : 1;
	return (x->f > y->f) - (x->f < y->f);
}

static double
dot3(const double a[3], const double b[3])
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/*
 * Face f's key: 0 when it faces the eye, -1 when not (or when its
 * normal or depth is not finite).  The vector area N by Newell's method,
 * as obj_normals computes it.
 */
static int
face_key(const struct obj_mesh *m, long f, const struct svg_view *v, const double L[3],
    struct depth_key *key)
{
	double N[3] = { 0, 0, 0 }, depth = 0, len, lam;
	const double *a, *b;
	long c, c0 = m->fcorner[f], c1 = m->fcorner[f + 1];

	for (c = c0; c < c1; c++) {
		a = m->v + 3 * m->cv[c];
		b = m->v + 3 * m->cv[c + 1 < c1 ? c + 1 : c0];
		N[0] += (a[1] - b[1]) * (a[2] + b[2]);
		N[1] += (a[2] - b[2]) * (a[0] + b[0]);
		N[2] += (a[0] - b[0]) * (a[1] + b[1]);
		depth += dot3(a, v->d);
	}
	depth /= (double)(c1 - c0);
	len = sqrt(dot3(N, N));
	if (!(dot3(N, v->d) > 0) || !isfinite(len) || !isfinite(depth))
		return -1;
	lam = fmax(0, dot3(N, L) / len);
	key->depth = depth;
	key->f = f;
	key->grey = (unsigned char)lround(255 * (SHADE_AMBIENT + SHADE_DIFFUSE * fmin(lam, 1)));
	return 0;
}

int
svg_mesh_init(struct svg_mesh *sm, const struct obj_mesh *m, const struct svg_view *v,
    struct dm_err *e)
{
	struct depth_key *key;
	double L[3], len;
	long f, n = 0;
	int k;

	memset(sm, 0, sizeof *sm);
	sm->m = m;
	for (k = 0; k < 3; k++)
		L[k] = -0.3 * v->r[k] + 0.4 * v->u[k] + v->d[k];
	len = sqrt(dot3(L, L));
	for (k = 0; k < 3; k++)
		L[k] /= len;
	if ((key = mem_alloc((size_t)m->nf + 1, sizeof *key)) == NULL ||
	    (sm->face = mem_alloc((size_t)m->nf + 1, sizeof *sm->face)) == NULL ||
	    (sm->grey = mem_alloc((size_t)m->nf + 1, 1)) == NULL) {
		free(key);
		svg_mesh_free(sm);
		return dm_errc(e, DM_ENOMEM, m->file, 0, "out of memory");
	}
	for (f = 0; f < m->nf; f++)
		if (face_key(m, f, v, L, &key[n]) == 0)
			n++;
	qsort(key, (size_t)n, sizeof *key, cmp_depth);
	for (f = 0; f < n; f++) {
		sm->face[f] = key[f].f;
		sm->grey[f] = key[f].grey;
	}
	sm->nvis = n;
	free(key);
	return 0;
}

void
svg_mesh_free(struct svg_mesh *sm)
{
	free(sm->face);
	free(sm->grey);
	memset(sm, 0, sizeof *sm);
}

void
svg_mesh_fit(struct svg_view *v, const struct svg_mesh *sm)
{
	struct dm_extent box = { { 0 }, { 0 }, 0 };
	const struct obj_mesh *m = sm->m;
	double xy[2];
	long i, c;

	if (v->windowed)
		return;
	for (i = 0; i < sm->nvis; i++)
		for (c = m->fcorner[sm->face[i]]; c < m->fcorner[sm->face[i] + 1]; c++) {
			svg_project(v, m->v + 3 * m->cv[c], xy);
			extent_add(&box, 2, xy, 1, 2);
		}
	fit_box(v, &box);
}

static void
put_grey(struct dm_out *o, const char *attr, int g)
{
	static const char hex[] = "0123456789abcdef";
	int k;

	out_char(o, ' ');
	out_str(o, attr);
	out_str(o, "=\"#");
	for (k = 0; k < 3; k++) {
		out_char(o, hex[g >> 4]);
		out_char(o, hex[g & 15]);
	}
	out_char(o, '"');
}

/* Face f as a polygon element, unless it lies wholly outside the picture. */
static void
put_face(struct dm_out *o, const struct obj_mesh *m, long f, const struct svg_view *v,
    int grey, int layers)
{
	struct dm_extent box = { { 0 }, { 0 }, 0 };
	double px[2];
	long c;

	for (c = m->fcorner[f]; c < m->fcorner[f + 1]; c++) {
		svg_pixel(v, m->v + 3 * m->cv[c], px);
		extent_add(&box, 2, px, 1, 2);
	}
	if (box.hi[0] < 0 || box.lo[0] > v->width || box.hi[1] < 0 || box.lo[1] > v->height)
		return;
	out_str(o, "<polygon points=\"");
	for (c = m->fcorner[f]; c < m->fcorner[f + 1]; c++) {
		svg_pixel(v, m->v + 3 * m->cv[c], px);
		if (c > m->fcorner[f])
			out_char(o, ' ');
		put_px(o, px[0]);
		out_char(o, ',');
		put_px(o, px[1]);
	}
	out_char(o, '"');
	if (layers & SVG_FACES) {
		put_grey(o, "fill", grey);
		/* the stroke of its own shade covers the seams a renderer leaves */
		if (!(layers & SVG_EDGES))
			put_grey(o, "stroke", grey);
	}
	out_str(o, "/>\n");
}

void
svg_mesh_write(struct dm_out *o, const struct svg_mesh *sm, const struct svg_view *v,
    int layers)
{
	long i;

	begin_svg(o, v->width, v->height);
	if (layers & SVG_MESH_LAYERS) {
		if ((layers & SVG_MESH_LAYERS) == SVG_FACES)
			begin_group(o, "faces", "stroke-width=\"0.5\" stroke-linejoin=\"round\"");
		else if (layers & SVG_FACES)
			begin_group(o, "faces", "stroke=\"" EDGE_GREY "\" stroke-width=\"0.4\" "
			    "stroke-linejoin=\"round\"");
		else
			begin_group(o, "edges", "fill=\"#ffffff\" stroke=\"" EDGE_GREY "\" "
			    "stroke-width=\"0.4\" stroke-linejoin=\"round\"");
		for (i = 0; i < sm->nvis; i++)
			put_face(o, sm->m, sm->face[i], v, sm->grey[i], layers);
		out_str(o, "</g>\n");
	}
	out_str(o, "</svg>\n");
}
