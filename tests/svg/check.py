#!/usr/bin/env python3
"""check.py - checks of dmsvg's pictures for tests/dmsvg.bats.

An independent implementation of the view transform that dmsvg(1)
documents (written from the man page, not from svg.c), applied to points
that dmeval computes, and compared with what the SVG holds.

    check.py xml SVG
    check.py fit PTS AZ EL W H        -> prints the VIEW of the fitted window
    check.py path SVG VIEW ID PTS TOL [clip]
    check.py paths SVG VIEW GROUP PTS TOL
    check.py mark SVG VIEW GROUP KIND X,Y,Z TOL
    check.py count SVG GROUP TAG N
    check.py text SVG GROUP STRING

VIEW is "AZ,EL,W,H,X0,Y0,X1,Y1,M".  PTS is a file of "x y z" lines (dmeval's
output; blank lines separate polylines).  With "clip", the points outside
[-W, 2W] x [-H, 2H], where dmsvg(1) clips, are left out, of the reference
and of the picture.  Each command exits 1 with a message when the check
fails.

The view transform gives pixels of the plot, the picture's g#plot: an
element's coordinates are mapped to the plot by the transform attributes
(matrix, translate) of the element and of its ancestors inside g#plot, as
SVG says a renderer does.  A path's quadratic and cubic Bezier pieces are
evaluated (de Casteljau's formula) at 64 points each.
"""
import math
import re
import sys
import xml.dom.minidom

BEZIER_SAMPLES = 64


def fail(msg):
    print("svgcheck: " + msg, file=sys.stderr)
    sys.exit(1)


def cos_sin(deg):
    a = math.fmod(deg, 360.0)
    if a < 0:
        a += 360.0
    exact = {0.0: (1.0, 0.0), 90.0: (0.0, 1.0), 180.0: (-1.0, 0.0), 270.0: (0.0, -1.0)}
    if a in exact:
        return exact[a]
    return math.cos(math.radians(a)), math.sin(math.radians(a))


def axes(az, el):
    ca, sa = cos_sin(az)
    ce, se = cos_sin(el)
    return (ca, sa, 0.0), (-sa * se, ca * se, ce)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


class View:
    def __init__(self, spec):
        v = [float(x) for x in spec.split(",")]
        if len(v) != 9:
            fail("bad view " + spec)
        self.az, self.el, self.w, self.h, self.x0, self.y0, self.x1, self.y1, self.m = v
        self.r, self.u = axes(self.az, self.el)
        sw = (self.w - 2 * self.m) / (self.x1 - self.x0) if self.x1 > self.x0 else math.inf
        sh = (self.h - 2 * self.m) / (self.y1 - self.y0) if self.y1 > self.y0 else math.inf
        self.s = min(sw, sh)

    def pixel(self, p):
        X, Y = dot(p, self.r), dot(p, self.u)
        return (self.w / 2 + self.s * (X - (self.x0 + self.x1) / 2),
                self.h / 2 - self.s * (Y - (self.y0 + self.y1) / 2))


def read_pts(path):
    lines, cur = [], []
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t:
                if cur:
                    lines.append(cur)
                cur = []
                continue
            cur.append(tuple(float(x) for x in t[:3]))
    if cur:
        lines.append(cur)
    return lines


def load(path):
    try:
        return xml.dom.minidom.parse(path)
    except Exception as e:  # any parse error fails the check
        fail("%s: not XML: %s" % (path, e))


def by_id(doc, ident):
    for tag in ("g", "path", "rect", "circle", "line", "text"):
        for el in doc.getElementsByTagName(tag):
            if el.getAttribute("id") == ident:
                return el
    fail("no element with id " + ident)


def parse_transform(t):
    """The affine map (a, b, c, d, e, f) of a transform attribute."""
    m = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
    for name, args in re.findall(r"(\w+)\s*\(([^)]*)\)", t):
        v = [float(x) for x in re.split(r"[\s,]+", args.strip())]
        if name == "matrix" and len(v) == 6:
            n = tuple(v)
        elif name == "translate":
            n = (1.0, 0.0, 0.0, 1.0, v[0], v[1] if len(v) > 1 else 0.0)
        else:
            fail("unexpected transform " + name)
        m = compose(m, n)
    return m


def compose(m, n):
    """m after n: the map x -> m(n(x))."""
    a, b, c, d, e, f = m
    A, B, C, D, E, F = n
    return (a * A + c * B, b * A + d * B, a * C + c * D, b * C + d * D,
            a * E + c * F + e, b * E + d * F + f)


def ctm(el):
    """The map from el's coordinates to the plot's (g#plot's) pixels."""
    m = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
    while el is not None and el.nodeType == el.ELEMENT_NODE:
        if el.getAttribute("id") == "plot":
            break
        if el.getAttribute("transform"):
            m = compose(parse_transform(el.getAttribute("transform")), m)
        el = el.parentNode
    return m


def apply(m, p):
    return (m[0] * p[0] + m[2] * p[1] + m[4], m[1] * p[0] + m[3] * p[1] + m[5])


def bezier(q, t):
    """The Bezier curve of control points q at t, by de Casteljau."""
    q = list(q)
    while len(q) > 1:
        q = [((1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1]) for a, b in zip(q, q[1:])]
    return q[0]


def parse_d(d, m=(1.0, 0.0, 0.0, 1.0, 0.0, 0.0)):
    """Polylines of a path's d attribute (M, L, Q, C), mapped by m."""
    tok = d.split()
    out, i = [], 0
    args = {"M": 1, "L": 1, "Q": 2, "C": 3}
    while i < len(tok):
        c = tok[i]
        if c not in args:
            fail("unexpected path command " + c)
        q = [(float(tok[i + 1 + 2 * k]), float(tok[i + 2 + 2 * k])) for k in range(args[c])]
        if c == "M":
            out.append([q[0]])
            cur = q[0]
        else:
            if not out:
                fail("path starts with " + c)
            if c == "L":
                out[-1].append(q[0])
            else:
                ctl = [cur] + q
                out[-1] += [bezier(ctl, k / BEZIER_SAMPLES) for k in range(1, BEZIER_SAMPLES + 1)]
            cur = q[-1]
        i += 1 + 2 * args[c]
    return [[apply(m, p) for p in poly] for poly in out]


def path_polys(el):
    return parse_d(el.getAttribute("d"), ctm(el))


def seg_dist(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    dd = dx * dx + dy * dy
    s = 0.0 if dd == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / dd))
    return math.hypot(p[0] - a[0] - s * dx, p[1] - a[1] - s * dy)


def poly_dist(p, polys):
    best = math.inf
    for poly in polys:
        if len(poly) == 1:
            best = min(best, math.hypot(p[0] - poly[0][0], p[1] - poly[0][1]))
        for a, b in zip(poly, poly[1:]):
            # cheap reject before the exact distance
            if (min(a[0], b[0]) - best > p[0] or max(a[0], b[0]) + best < p[0] or
                    min(a[1], b[1]) - best > p[1] or max(a[1], b[1]) + best < p[1]):
                continue
            best = min(best, seg_dist(p, a, b))
    return best


def hausdorff(svg_polys, ref_polys, tol, what):
    """Both ways: every SVG vertex near the reference, every reference point near the SVG."""
    n = sum(len(p) for p in svg_polys)
    if n < 2:
        fail(what + ": fewer than 2 points")
    d1 = max(poly_dist(p, ref_polys) for poly in svg_polys for p in poly)
    d2 = max(poly_dist(p, svg_polys) for poly in ref_polys for p in poly)
    print("%s: %d points, svg->ref %.4f px, ref->svg %.4f px" % (what, n, d1, d2))
    if d1 > tol or d2 > tol:
        fail("%s: distance above %g px" % (what, tol))


def clipped(polys, v):
    """The parts of polys inside [-W, 2W] x [-H, 2H]."""
    out = []
    for poly in polys:
        cur = []
        for p in poly:
            if -v.w <= p[0] <= 2 * v.w and -v.h <= p[1] <= 2 * v.h:
                cur.append(p)
            elif cur:
                out.append(cur)
                cur = []
        if cur:
            out.append(cur)
    return out


def clip_segment(a, b, lo, hi):
    """Liang-Barsky: the part of a-b inside the box [lo, hi], or None."""
    s0, s1 = 0.0, 1.0
    d = (b[0] - a[0], b[1] - a[1])
    for k in range(2):
        for p, q in ((-d[k], a[k] - lo[k]), (d[k], hi[k] - a[k])):
            if p == 0:
                if q < 0:
                    return None
                continue
            r = q / p
            if p < 0:
                s0 = max(s0, r)
            else:
                s1 = min(s1, r)
            if s0 > s1:
                return None
    return ((a[0] + s0 * d[0], a[1] + s0 * d[1]), (a[0] + s1 * d[0], a[1] + s1 * d[1]))


def clipped_lines(polys, v):
    """The parts of the polylines polys inside [-W, 2W] x [-H, 2H], cut at its edges."""
    lo, hi = (-v.w, -v.h), (2 * v.w, 2 * v.h)
    out = []
    for poly in polys:
        cur = None
        for a, b in zip(poly, poly[1:]):
            c = clip_segment(a, b, lo, hi)
            if c is None:
                cur = None
                continue
            if cur is None or cur[-1] != c[0]:
                cur = [c[0]]
                out.append(cur)
            cur.append(c[1])
    return out


def main(argv):
    if len(argv) < 2:
        fail("usage")
    cmd, a = argv[1], argv[2:]
    if cmd == "xml":
        doc = load(a[0])
        if doc.documentElement.tagName != "svg":
            fail("root is not svg")
        return
    if cmd == "fit":
        pts = [p for poly in read_pts(a[0]) for p in poly]
        az, el, w, h = float(a[1]), float(a[2]), float(a[3]), float(a[4])
        r, u = axes(az, el)
        xs = [dot(p, r) for p in pts]
        ys = [dot(p, u) for p in pts]
        m = 0.05 * min(w, h)
        print("%r,%r,%r,%r,%r,%r,%r,%r,%r" % (az, el, w, h, min(xs), min(ys), max(xs), max(ys), m))
        return
    if cmd in ("path", "paths"):
        doc = load(a[0])
        v = View(a[1])
        el = by_id(doc, a[2])
        paths = [el] if cmd == "path" else el.getElementsByTagName("path")
        svg_polys = []
        for pe in paths:
            svg_polys += path_polys(pe)
        ref = [[v.pixel(p) for p in poly] for poly in read_pts(a[3])]
        if len(a) > 5 and a[5] == "clip":
            ref = clipped(ref, v)
            svg_polys = clipped_lines(svg_polys, v)
        hausdorff(svg_polys, ref, float(a[4]), a[2])
        return
    if cmd == "mark":
        doc = load(a[0])
        v = View(a[1])
        g = by_id(doc, a[2])
        kind = a[3]
        tag, cls = kind.split(".")
        want = v.pixel(tuple(float(x) for x in a[4].split(",")))
        tol = float(a[5])
        best = math.inf
        for el in g.getElementsByTagName(tag):
            if el.getAttribute("class") != cls:
                continue
            if tag == "rect":
                c = (float(el.getAttribute("x")) + float(el.getAttribute("width")) / 2,
                     float(el.getAttribute("y")) + float(el.getAttribute("height")) / 2)
            elif tag == "circle":
                c = (float(el.getAttribute("cx")), float(el.getAttribute("cy")))
            elif tag == "line":
                c = ((float(el.getAttribute("x1")) + float(el.getAttribute("x2"))) / 2,
                     (float(el.getAttribute("y1")) + float(el.getAttribute("y2"))) / 2)
            elif tag == "text":  # its anchor
                c = (float(el.getAttribute("x")), float(el.getAttribute("y")))
            else:  # path: its first point (an arrow's base)
                c = path_polys(el)[0][0]
            if tag != "path":
                c = apply(ctm(el), c)
            best = min(best, math.hypot(c[0] - want[0], c[1] - want[1]))
        print("%s %s at (%.3f, %.3f): nearest %.4f px" % (a[2], kind, want[0], want[1], best))
        if best > tol:
            fail("no %s within %g px of (%.3f, %.3f)" % (kind, tol, want[0], want[1]))
        return
    if cmd == "count":
        doc = load(a[0])
        g = by_id(doc, a[1])
        n = len(g.getElementsByTagName(a[2]))
        if n != int(a[3]):
            fail("%s has %d %s elements, expected %s" % (a[1], n, a[2], a[3]))
        return
    if cmd == "text":
        doc = load(a[0])
        g = by_id(doc, a[1])
        texts = ["".join(c.data for c in t.childNodes if c.nodeType == c.TEXT_NODE)
                 for t in ([g] if g.tagName == "text" else g.getElementsByTagName("text"))]
        if a[2] not in texts:
            fail("%r not among the texts %r" % (a[2], texts))
        return
    fail("unknown command " + cmd)


if __name__ == "__main__":
    main(sys.argv)
