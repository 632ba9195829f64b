#!/usr/bin/env python3
"""pngcheck.py - is a PNG drawn where a curve is?  For tests/interop/svg.bats.

    pngcheck.py on PNG VIEW PTS [OX,OY]
                                     every curve point's pixel is ink, the
                                     plot's corner at (OX, OY) (default 0,0)
    pngcheck.py off PNG X,Y ...      these pixels are paper (white)
    pngcheck.py ink PNG MAXFRAC      at most MAXFRAC of the pixels are ink

VIEW and PTS as in tests/svg/check.py (the view transform of dmsvg(1)).
The decoder is the PNG specification's (ISO/IEC 15948): zlib-compressed
IDAT, per-row filters 0-4, 8-bit grey, RGB or RGBA, no interlace; that is
what rsvg-convert writes.  Ink: a pixel whose darkest channel, composited
over white, is below 215.
"""
import os
import struct
import sys
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "svg"))
import check as svgcheck  # noqa: E402  (the view transform)

INK = 215


def fail(msg):
    print("pngcheck: " + msg, file=sys.stderr)
    sys.exit(1)


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def decode(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + ": not a PNG")
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if zlib.crc32(kind + body) != struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0]:
            fail(path + ": bad CRC in " + kind.decode("latin-1"))
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
        pos += 12 + n
    if ihdr is None:
        fail(path + ": no IHDR")
    w, h, depth, ctype, _, _, interlace = ihdr
    chans = {0: 1, 2: 3, 4: 2, 6: 4}.get(ctype)
    if depth != 8 or chans is None or interlace != 0:
        fail("%s: unsupported PNG (depth %d, colour type %d, interlace %d)" % (path, depth, ctype, interlace))
    raw = zlib.decompress(idat)
    stride = w * chans
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(h):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - chans] if x >= chans else 0
            b = prev[x]
            c = prev[x - chans] if x >= chans else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                line[x] = (line[x] + paeth(a, b, c)) & 255
            elif f != 0:
                fail("bad filter %d" % f)
        rows.append(line)
        prev = line
    return w, h, chans, rows


def darkest(img, x, y):
    """Darkest channel of pixel (x, y), composited over white."""
    w, h, chans, rows = img
    if not (0 <= x < w and 0 <= y < h):
        return 255
    p = rows[y][x * chans:(x + 1) * chans]
    if chans in (2, 4):
        alpha = p[-1] / 255.0
        colour = p[:-1]
    else:
        alpha, colour = 1.0, p
    return min(c * alpha + 255 * (1 - alpha) for c in colour)


def main(argv):
    cmd = argv[1]
    img = decode(argv[2])
    w, h = img[0], img[1]
    if cmd == "on":
        view = svgcheck.View(argv[3])
        ox, oy = (float(v) for v in (argv[5] if len(argv) > 5 else "0,0").split(","))
        pts = [(x + ox, y + oy) for x, y in
               (view.pixel(p) for poly in svgcheck.read_pts(argv[4]) for p in poly)]
        misses = [(x, y) for x, y in pts if darkest(img, int(x), int(y)) >= INK]
        print("on: %d of %d curve points on blank pixels" % (len(misses), len(pts)))
        if misses:
            fail("blank where the curve is, e.g. at %r" % (misses[:5],))
    elif cmd == "off":
        for s in argv[3:]:
            x, y = (int(float(v)) for v in s.split(","))
            d = darkest(img, x, y)
            print("off: pixel (%d, %d) darkest channel %.0f" % (x, y, d))
            if d < 250:
                fail("pixel (%d, %d) is not blank" % (x, y))
    elif cmd == "ink":
        n = sum(1 for y in range(h) for x in range(w) if darkest(img, x, y) < INK)
        print("ink: %d of %d pixels" % (n, w * h))
        if n == 0 or n > float(argv[3]) * w * h:
            fail("ink on %d of %d pixels" % (n, w * h))
    else:
        fail("unknown command " + cmd)


if __name__ == "__main__":
    main(sys.argv)
