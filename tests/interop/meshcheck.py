#!/usr/bin/python3
"""meshcheck.py - read a mesh written by dmmesh with meshio, an independent
reader (its format chosen by the file's extension: .obj, .stl, .ply), and
print what it found in plain lines for tests/interop/mesh.bats.

  meshcheck.py info FILE        "points N", then "TYPE M" for each kind of
                                cell, then "data KEY ..." (the point data)
  meshcheck.py points FILE      the points, "x y z" a line, in file order
  meshcheck.py uv FILE          each point's texture coordinates, "s t"
                                (OBJ's vt, PLY's s and t properties)
  meshcheck.py sameset A B [f32]
                                whether the distinct points of A are those
                                of B (rounded to single precision first
                                with f32): "N points, M differ"
"""
import sys

import meshio
import numpy as np


def num(x):
    return repr(float(x))


def info(path):
    m = meshio.read(path)
    print("points", len(m.points))
    for c in m.cells:
        print(c.type, len(c.data))
    print("data", " ".join(sorted(m.point_data)))


def points(path):
    for p in meshio.read(path).points:
        print(" ".join(num(x) for x in p))


def uv(path):
    m = meshio.read(path)
    if "obj:vt" in m.point_data:
        t = m.point_data["obj:vt"]
    else:
        t = np.column_stack((m.point_data["s"], m.point_data["t"]))
    for r in t:
        print(num(r[0]), num(r[1]))


def sameset(a, b, f32):
    pa = np.unique(np.asarray(meshio.read(a).points, dtype=np.float64), axis=0)
    pb = np.asarray(meshio.read(b).points, dtype=np.float64)
    if f32:
        pb = pb.astype(np.float32).astype(np.float64)
    pb = np.unique(pb, axis=0)
    if len(pa) != len(pb):
        print(len(pa), "points,", len(pb), "in the other")
        return
    print(len(pa), "points,", int(np.sum(np.any(pa != pb, axis=1))), "differ")


def main():
    cmd = sys.argv[1]
    if cmd == "info":
        info(sys.argv[2])
    elif cmd == "points":
        points(sys.argv[2])
    elif cmd == "uv":
        uv(sys.argv[2])
    elif cmd == "sameset":
        sameset(sys.argv[2], sys.argv[3], len(sys.argv) > 4 and sys.argv[4] == "f32")
    else:
        sys.exit("meshcheck.py: unknown command " + cmd)


if __name__ == "__main__":
    main()
