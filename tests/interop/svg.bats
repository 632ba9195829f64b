#!/usr/bin/env bats
# dmsvg's pictures read by a real SVG renderer: librsvg's rsvg-convert
# (Debian librsvg2-bin).  The PNG it makes is decoded by a small helper
# (tests/interop/pngcheck.py, Python's zlib; the curves are in tests/svg/) and sampled where dmeval and
# the view transform of dmsvg(1) say the curve is.

bats_require_minimum_version 1.5.0

setup() {
	command -v rsvg-convert >/dev/null || skip "rsvg-convert is not installed (Debian: librsvg2-bin)"
	: "${BIN:=$BATS_TEST_DIRNAME/../../bin}"
	# the checks read the SVG with Python's standard library (Debian: python3)
	if [ -x /usr/bin/python3 ]; then PY=/usr/bin/python3; else PY=python3; fi
	command -v "$PY" >/dev/null || skip "python3 is not installed (Debian: python3)"
	PNG="$PY $BATS_TEST_DIRNAME/pngcheck.py"
	T=$BATS_TEST_TMPDIR
	cp "$BATS_TEST_DIRNAME/../svg/circle.dm" "$T/"
	# the test curve, with a constraint
	{ cat "$BATS_TEST_DIRNAME/../svg/helix.dm"; echo 'point 0.5 0 1 1.2'; } > "$T/helix.dm"
}

@test "svg interop: rsvg-convert draws the circle where dmeval puts it, and nothing elsewhere" {
	"$BIN/dmsvg" -l curve -s 400x400 "$T/circle.dm" > "$T/c.svg"
	run --separate-stderr rsvg-convert -f png -o "$T/c.png" "$T/c.svg"
	[ "$status" -eq 0 ]
	[ -z "$stderr" ]
	"$BIN/dmeval" -n 2000 "$T/circle.dm" > "$T/c.pts"
	# fitted window [-1,1]^2, margin 20: radius 180 px about (200, 200)
	$PNG on "$T/c.png" 0,90,400,400,-1,-1,1,1,20 "$T/c.pts"
	$PNG off "$T/c.png" 200,200 40,40 360,40 40,360 360,360 200,150 250,200
	$PNG ink "$T/c.png" 0.03
}

@test "svg interop: a 3D curve seen at 30,40 in a window, with all layers" {
	"$BIN/dmsvg" -l all -v 30,40 -s 500x400 -b -3,-2,3,4 "$T/helix.dm" > "$T/h.svg"
	run --separate-stderr rsvg-convert -f png -o "$T/h.png" "$T/h.svg"
	[ "$status" -eq 0 ]
	[ -z "$stderr" ]
	"$BIN/dmeval" -n 2000 "$T/helix.dm" > "$T/h.pts"
	# the plot's corner in the picture, past the axes' labels
	at=$(sed -n 's/^<g id="plot" transform="translate(\([0-9]*\) \([0-9]*\))">$/\1,\2/p' "$T/h.svg")
	[ "$at" != "0,0" ]
	$PNG on "$T/h.png" 30,40,500,400,-3,-2,3,4,0 "$T/h.pts" "$at"
	$PNG ink "$T/h.png" 0.2
}

@test "svg interop: an exact cubic path renders on the curve, its stroke 1.5 px under the matrix" {
	"$BIN/dmsvg" -l curve -s 400x400 "$BATS_TEST_DIRNAME/../svg/arch-before.dm" > "$T/a.svg"
	grep -q 'matrix' "$T/a.svg"
	run --separate-stderr rsvg-convert -f png -o "$T/a.png" "$T/a.svg"
	[ "$status" -eq 0 ]
	[ -z "$stderr" ]
	"$BIN/dmeval" -n 2000 "$BATS_TEST_DIRNAME/../svg/arch-before.dm" > "$T/a.pts"
	# the box [0,8] x [0,2.918..], margin 20: s = 45, about (4, 1.459..)
	view=$($PY -c 'import sys; sys.path.insert(0, sys.argv[1]); import check as c
pts = [p for poly in c.read_pts(sys.argv[2]) for p in poly]
print("0,90,400,400,0,%r,8,%r,20" % (min(p[1] for p in pts), max(p[1] for p in pts)))' \
	    "$BATS_TEST_DIRNAME/../svg" "$T/a.pts")
	$PNG on "$T/a.png" "$view" "$T/a.pts"
	# a stroke of 1.5 px along some 400 px of curve: about 1% of the picture,
	# where a stroke scaled by the matrix's 45 would cover half of it
	$PNG ink "$T/a.png" 0.02
	$PNG off "$T/a.png" 200,300 200,100 20,20
}

@test "svg interop: a surface wireframe renders" {
	[ -x "$BIN/dmrevolve" ] || skip "no dmrevolve"
	"$BIN/dmrevolve" -a z "$T/helix.dm" | "$BIN/dmsvg" -l all -v 20,30 > "$T/s.svg"
	run --separate-stderr rsvg-convert -f png -o "$T/s.png" "$T/s.svg"
	[ "$status" -eq 0 ]
	[ -z "$stderr" ]
	$PNG ink "$T/s.png" 0.5
}

@test "svg interop: the pixel check fails on a picture without the curve" {
	"$BIN/dmsvg" -l knots -s 400x400 "$T/circle.dm" > "$T/k.svg"
	rsvg-convert -f png -o "$T/k.png" "$T/k.svg"
	"$BIN/dmeval" -n 2000 "$T/circle.dm" > "$T/c.pts"
	run $PNG on "$T/k.png" 0,90,400,400,-1,-1,1,1,20 "$T/c.pts"
	[ "$status" -eq 1 ]
}
