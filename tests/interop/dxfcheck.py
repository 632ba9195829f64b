#!/usr/bin/python3
"""dxfcheck.py - read a DXF written by dmdxf with ezdxf, an independent
reader, and print what it found in plain lines for tests/interop/dxf.bats.

  dxfcheck.py audit FILE       version, audit errors and fixes (both the
                               normal loader's auditor and ezdxf.recover's),
                               entity counts, layers; exit 1 on any error
                               or fix
  dxfcheck.py points FILE      the coordinates ezdxf reads: POLYLINE and
                               polyface vertices, 3DFACE corners, "x y z",
                               a blank line between entities
  dxfcheck.py spline FILE      each SPLINE's data as ezdxf reads it
  dxfcheck.py splinepts FILE N each SPLINE evaluated by ezdxf's own NURBS
                               code at N parameters evenly spaced over
                               its domain
"""
import sys
from collections import Counter

import ezdxf
from ezdxf import recover


def num(x):
    return repr(float(x))


def audit(path):
    doc = ezdxf.readfile(path)
    auditor = doc.audit()
    print("version", doc.dxfversion)
    print("audit errors", len(auditor.errors), "fixes", len(auditor.fixes))
    for e in auditor.errors + auditor.fixes:
        print("  ", e.code, e.message)
    rdoc, rauditor = recover.readfile(path)
    print("recover errors", len(rauditor.errors), "fixes", len(rauditor.fixes))
    for e in rauditor.errors + rauditor.fixes:
        print("  ", e.code, e.message)
    counts = Counter(e.dxftype() for e in doc.modelspace())
    print("entities", " ".join(f"{k} {counts[k]}" for k in sorted(counts)))
    layers = sorted({e.dxf.layer for e in doc.modelspace()})
    print("layers", " ".join(layers))
    bad = auditor.has_errors or auditor.has_fixes or rauditor.has_errors or rauditor.has_fixes
    return 1 if bad else 0


def points(path):
    doc = ezdxf.readfile(path)
    first = True
    for e in doc.modelspace():
        kind = e.dxftype()
        if kind == "POLYLINE":
            pts = [v.dxf.location for v in e.vertices
                   if not (v.dxf.flags & 128 and not v.dxf.flags & 64)]
        elif kind == "3DFACE":
            pts = [e.dxf.vtx0, e.dxf.vtx1, e.dxf.vtx2, e.dxf.vtx3]
        else:
            continue
        if not first:
            print()
        first = False
        for p in pts:
            print(num(p[0]), num(p[1]), num(p[2]))
    return 0


def spline(path):
    doc = ezdxf.readfile(path)
    for e in doc.modelspace().query("SPLINE"):
        print("spline", e.dxf.layer)
        print("degree", e.dxf.degree)
        print("flags", e.dxf.flags, "closed", int(e.closed), "rational",
              int(bool(e.dxf.flags & 4)), "planar", int(bool(e.dxf.flags & 8)))
        if e.dxf.hasattr("extrusion"):
            print("normal", " ".join(num(c) for c in e.dxf.extrusion))
        print("knots", " ".join(num(k) for k in e.knots))
        if len(e.weights):
            print("weights", " ".join(num(w) for w in e.weights))
        for p in e.control_points:
            print("cp", num(p[0]), num(p[1]), num(p[2]))
    return 0


def splinepts(path, n):
    doc = ezdxf.readfile(path)
    first = True
    for e in doc.modelspace().query("SPLINE"):
        bs = e.construction_tool()
        p = e.dxf.degree
        knots = list(e.knots)
        lo, hi = knots[p], knots[len(knots) - p - 1]
        if not first:
            print()
        first = False
        for i in range(n):
            t = lo + (hi - lo) * i / (n - 1) if i < n - 1 else hi
            x = bs.point(t)
            print(num(x[0]), num(x[1]), num(x[2]))
    return 0


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    cmd, path = argv[1], argv[2]
    if cmd == "audit":
        return audit(path)
    if cmd == "points":
        return points(path)
    if cmd == "spline":
        return spline(path)
    if cmd == "splinepts":
        return splinepts(path, int(argv[3]))
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
