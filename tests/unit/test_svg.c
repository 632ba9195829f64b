/*
 * test_svg.c - the view transform and the writer of svg.c against closed
 * forms: the screen axes of dmsvg(1) (orthonormal, right-handed, exact at
 * multiples of 90 degrees, the eye where the man page says), the window
 * mapping, the fitted window of a straight line, and the path of that line
 * in the picture, computed by hand.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "files.h"
#include "format.h"
#include "out.h"
#include "svg.h"
#include "tap.h"

#define DEG (3.14159265358979323846 / 180)

static double
dot(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void
test_layers(void)
{
	int m = 0;

	ok(svg_layers("curve", &m) == 0 && m == SVG_CURVE, "layers: curve");
	ok(svg_layers("knots,points", &m) == 0 && m == (SVG_KNOTS | SVG_POINTS),
	    "layers: knots,points");
	ok(svg_layers("all", &m) == 0 && m == SVG_ALL_LAYERS, "layers: all");
	ok(svg_layers("surface,polygon,curve,knots,points,constraints,legend,faces,edges,"
	    "axes,grid,scale", &m) == 0 && m == SVG_ALL_LAYERS, "layers: every name is all");
	ok(svg_layers("axes,grid,scale", &m) == 0 && m == (SVG_AXES | SVG_GRID | SVG_SCALE),
	    "layers: axes,grid,scale");
	ok(svg_layers("", &m) < 0, "layers: empty list refused");
	ok(svg_layers("curve,", &m) < 0, "layers: trailing comma refused");
	ok(svg_layers("curves", &m) < 0, "layers: a longer word refused");
	ok(svg_layers("curv", &m) < 0, "layers: a prefix refused");
}

static void
test_axes(void)
{
	struct svg_view v;
	double worst = 0, c[3], e;
	int az, el;

	/* the man page's views, exactly */
	svg_view_init(&v, 0, 90, 100, 100);
	ok(v.r[0] == 1 && v.r[1] == 0 && v.r[2] == 0 && v.u[0] == 0 && v.u[1] == 1 &&
	    v.u[2] == 0 && v.d[2] == 1, "view 0,90: x right, y up, eye on +z, exactly");
	svg_view_init(&v, 0, 0, 100, 100);
	ok(v.r[0] == 1 && v.u[2] == 1 && v.d[1] == -1, "view 0,0: front, eye on -y");
	svg_view_init(&v, 90, 0, 100, 100);
	ok(v.r[1] == 1 && v.u[2] == 1 && v.d[0] == 1, "view 90,0: side, eye on +x");
	svg_view_init(&v, -270, 450, 100, 100);
	ok(v.r[1] == 1 && v.u[0] == -1 && v.d[2] == 1, "view -270,450 is 90,90 exactly");
	/* every view: orthonormal and r x u = d */
	for (az = -360; az <= 360; az += 15) {
		for (el = -180; el <= 180; el += 5) {
			svg_view_init(&v, az + 0.25, el + 0.125, 100, 100);
			c[0] = v.r[1] * v.u[2] - v.r[2] * v.u[1];
			c[1] = v.r[2] * v.u[0] - v.r[0] * v.u[2];
			c[2] = v.r[0] * v.u[1] - v.r[1] * v.u[0];
			e = fabs(dot(v.r, v.r) - 1) + fabs(dot(v.u, v.u) - 1) +
			    fabs(dot(v.r, v.u)) + dist3(c, v.d);
			if (e > worst)
				worst = e;
		}
	}
	ok(worst < 1e-14, "views: orthonormal, right-handed (worst %.1e)", worst);
	/* the eye direction from the angles as a point on the sphere */
	svg_view_init(&v, 30, 40, 100, 100);
	{
		double a = 30 * DEG, b = 40 * DEG;
		double d[3] = { sin(a) * cos(b), -cos(a) * cos(b), sin(b) };

		ok(dist3(d, v.d) < 1e-15, "view 30,40: eye at azimuth 30 from -y, 40 up");
	}
}

static void
test_window(void)
{
	struct svg_view v;
	double p[3], px[2];

	/* [0,2] x [0,1] into 300 x 100: s = min(150, 100) = 100, centred */
	svg_view_init(&v, 0, 90, 300, 100);
	svg_view_window(&v, 0, 0, 2, 1);
	ok(v.scale == 100 && v.margin == 0, "window: scale 100, no margin");
	p[0] = 1, p[1] = 0.5, p[2] = 3;
	svg_pixel(&v, p, px);
	ok(px[0] == 150 && px[1] == 50, "window: centre at the picture's centre");
	p[0] = 0, p[1] = 0, p[2] = -1;
	svg_pixel(&v, p, px);
	ok(px[0] == 50 && px[1] == 100, "window: (0,0) at (50,100), y down");
	p[0] = 2, p[1] = 1;
	svg_pixel(&v, p, px);
	ok(px[0] == 250 && px[1] == 0, "window: (2,1) at (250,0)");
}

/* The picture of doc, as a string (malloc'd). */
static char *
picture(const struct dm_doc *doc, struct svg_view *v, int layers)
{
	char path[] = "/tmp/test_svg.XXXXXX";
	struct dm_out o;
	struct dm_err e;
	char *buf = NULL;
	size_t n;
	int fd = mkstemp(path);

	if (fd < 0)
		return NULL;
	close(fd);
	if (out_open(&o, path, &e) == 0) {
		if (svg_write(&o, doc, v, layers, NULL, &e) == 0 && out_close(&o, 1, &e) == 0)
			buf = slurp(path, &n);
	}
	remove(path);
	return buf;
}

static void
test_fit_and_write(void)
{
	struct dm_doc doc;
	struct svg_view v;
	char *s;

	/* a line from (0,0) to (4,2): box [0,4] x [0,2], margin 24 of 480 */
	if (!ok(doc_of_text("curve line\ndegree 1\ncp 0 0 0\ncp 4 2 0\nend\n", &doc, NULL) == 0,
	    "fit: read the line"))
		return;
	svg_view_init(&v, 0, 90, 640, 480);
	svg_fit(&v, &doc, SVG_DEFAULT_LAYERS);
	ok(v.x0 == 0 && v.y0 == 0 && v.x1 == 4 && v.y1 == 2 && v.margin == 24,
	    "fit: the window is the line's box, margin 24");
	/* s = min(592 / 4, 432 / 2) = 148: (0,0) -> (24, 388), (4,2) -> (616, 92) */
	ok(v.scale == 148, "fit: scale 148");
	s = picture(&doc, &v, SVG_CURVE);
	/* px = 148 X + 24, py = -148 Y + 388; the stroke 1.5 / 148 */
	ok(s && strstr(s, "<g transform=\"matrix(148 0 0 -148 24 388)\">\n<path id=\"curve-1\" "
	    "stroke=\"#1f77b4\" stroke-width=\"0.010135135135135136\" d=\"M 0 0 L 4 2\"/>"),
	    "write: the line's path is M 0 0 L 4 2 under its matrix");
	ok(s && strncmp(s, "<?xml version=\"1.0\"", 19) == 0 &&
	    strstr(s, "width=\"640\" height=\"480\" viewBox=\"0 0 640 480\"") &&
	    strcmp(s + strlen(s) - 7, "</svg>\n") == 0, "write: the svg element and its end");
	free(s);
	dm_doc_free(&doc);

	/* a point: a unit window around it, s = min(592, 432) */
	if (doc_of_text("curve p\ndegree 1\ncp 1 2 3\ncp 1 2 3\nend\n", &doc, NULL) == 0) {
		svg_view_init(&v, 0, 90, 640, 480);
		svg_fit(&v, &doc, SVG_DEFAULT_LAYERS);
		ok(v.x0 == 0.5 && v.x1 == 1.5 && v.y0 == 1.5 && v.y1 == 2.5 &&
		    v.scale == 432, "fit: a point gets a unit window");
		dm_doc_free(&doc);
	}

	/* a -b window is kept by svg_fit */
	if (doc_of_text("curve line\ndegree 1\ncp 0 0 0\ncp 4 2 0\nend\n", &doc, NULL) == 0) {
		svg_view_init(&v, 0, 90, 640, 480);
		svg_view_window(&v, -1, -1, 1, 1);
		svg_fit(&v, &doc, SVG_DEFAULT_LAYERS);
		ok(v.x0 == -1 && v.x1 == 1 && v.scale == 240, "fit: a given window stays");
		dm_doc_free(&doc);
	}
}

int
main(void)
{
	test_layers();
	test_axes();
	test_window();
	test_fit_and_write();
	return tap_done("test_svg");
}
