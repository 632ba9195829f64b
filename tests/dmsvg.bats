#!/usr/bin/env bats
# dmsvg: the picture is XML, and what it draws sits where the view
# transform of dmsvg(1) puts dmeval's points.  The transform is implemented
# again, from the man page, in tests/svg/check.py; the curves are in
# tests/svg/.

bats_require_minimum_version 1.5.0
load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	# the checks read the SVG with Python's standard library (Debian: python3)
	if [ -x /usr/bin/python3 ]; then PY=/usr/bin/python3; else PY=python3; fi
	command -v "$PY" >/dev/null || skip "python3 is not installed (Debian: python3)"
	CHECK="$PY $BATS_TEST_DIRNAME/svg/check.py"
	T=$BATS_TEST_TMPDIR
	F=$BATS_TEST_DIRNAME/svg
	cp "$F/helix.dm" "$F/circle.dm" "$T/"
	cp "$F/arch-before.dm" "$T/before.dm"
	cp "$F/arch-after.dm" "$T/after.dm"
}

# dmeval at the given parameters, into FILE
eval_at() {
	f=$1 out=$2
	shift 2
	args=
	for t in "$@"; do args="$args -t $t"; done
	"$BIN/dmeval" $args "$f" > "$out"
}

# "x,y,z" of line N of a points file
point_of() {
	sed -n "$2p" "$1" | awk '{ print $1 "," $2 "," $3 }'
}

@test "dmsvg: the picture is well-formed XML with an svg root" {
	"$BIN/dmsvg" -l all -T 'a <title> & more' "$T/helix.dm" > "$T/h.svg"
	$CHECK xml "$T/h.svg"
	if command -v xmllint >/dev/null; then xmllint --noout "$T/h.svg"; fi
	grep -q 'font-family="sans-serif"' "$T/h.svg"
	$CHECK text "$T/h.svg" title 'a <title> & more'
	# without a frame the picture is the plot, -s's size
	"$BIN/dmsvg" -l curve "$T/helix.dm" > "$T/c.svg"
	$CHECK xml "$T/c.svg"
	grep -q '<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="640" height="480"' "$T/c.svg"
	grep -q '<g id="plot" transform="translate(0 0)">' "$T/c.svg"
}

@test "dmsvg: a 3D curve at -v 30,40 in a -b window lies on dmeval's curve within 0.25 px" {
	"$BIN/dmsvg" -v 30,40 -s 500x400 -b -3,-2,3,4 "$T/helix.dm" > "$T/h.svg"
	"$BIN/dmeval" -n 4001 "$T/helix.dm" > "$T/h.pts"
	$CHECK path "$T/h.svg" 30,40,500,400,-3,-2,3,4,0 curve-1 "$T/h.pts" 0.25
}

@test "dmsvg: the same at -v 200,-65, a view from below" {
	"$BIN/dmsvg" -v 200,-65 -s 300x700 -b -3,-4,3,4 "$T/helix.dm" > "$T/h.svg"
	"$BIN/dmeval" -n 4001 "$T/helix.dm" > "$T/h.pts"
	$CHECK path "$T/h.svg" 200,-65,300,700,-3,-4,3,4,0 curve-1 "$T/h.pts" 0.25
}

@test "dmsvg: a mistaken transform fails the check (the check can fail)" {
	"$BIN/dmsvg" -v 30,40 -s 500x400 -b -3,-2,3,4 "$T/helix.dm" > "$T/h.svg"
	"$BIN/dmeval" -n 4001 "$T/helix.dm" > "$T/h.pts"
	# the right transform passes on this picture, so each failure below is
	# the mistake's, not a picture the check cannot read
	$CHECK path "$T/h.svg" 30,40,500,400,-3,-2,3,4,0 curve-1 "$T/h.pts" 0.25
	run $CHECK path "$T/h.svg" 30,41,500,400,-3,-2,3,4,0 curve-1 "$T/h.pts" 0.25
	[ "$status" -eq 1 ]
	run $CHECK path "$T/h.svg" 30,40,500,400,-3,-2,3,4.01,0 curve-1 "$T/h.pts" 0.25
	[ "$status" -eq 1 ]
}

@test "dmsvg: the fitted window is the bounding box of dmeval's points with a 5% margin" {
	"$BIN/dmsvg" -v 60,20 -s 640x480 "$T/helix.dm" > "$T/h.svg"
	"$BIN/dmeval" -n 20001 "$T/helix.dm" > "$T/h.pts"
	view=$($CHECK fit "$T/h.pts" 60 20 640 480)
	$CHECK path "$T/h.svg" "$view" curve-1 "$T/h.pts" 0.3
}

@test "dmsvg: the rational unit circle fits [-1,1]^2 exactly: radius 216 px about (320,240)" {
	"$BIN/dmsvg" "$T/circle.dm" > "$T/c.svg"
	"$BIN/dmeval" -n 4001 "$T/circle.dm" > "$T/c.pts"
	$CHECK path "$T/c.svg" 0,90,640,480,-1,-1,1,1,24 curve-1 "$T/c.pts" 0.25
	# the extremes, in closed form: 320 +- 216, 240 +- 216
	tr ' ' '\n' < "$T/c.svg" | grep -q '^536$'
	run $PY -c '
import sys, xml.dom.minidom, math
d = xml.dom.minidom.parse(sys.argv[1])
p = [e for e in d.getElementsByTagName("path") if e.getAttribute("id") == "curve-1"][0]
t = p.getAttribute("d").split()
pts = [(float(t[i + 1]), float(t[i + 2])) for i in range(0, len(t), 3)]
r = [math.hypot(x - 320, y - 240) for x, y in pts]
print(len(pts), min(r), max(r))
assert 215.8 < min(r) and max(r) < 216.01, (min(r), max(r))
assert min(x for x, y in pts) == 104 and max(x for x, y in pts) == 536
assert min(y for x, y in pts) == 24 and max(y for x, y in pts) == 456
' "$T/c.svg"
	echo "$output"
	[ "$status" -eq 0 ]
}

@test "dmsvg: control points and knot ticks sit at the control points and at C(u_i)" {
	"$BIN/dmsvg" -v 30,40 -s 500x400 -b -3,-2,3,4 -l all "$T/helix.dm" > "$T/h.svg"
	view=30,40,500,400,-3,-2,3,4,0
	$CHECK count "$T/h.svg" points-1 circle 7
	grep '^cp' "$T/helix.dm" | while read -r _ x y z; do
		$CHECK mark "$T/h.svg" $view points-1 circle.cp "$x,$y,$z" 0.01
	done
	# the distinct knots of the domain: 0 0.2 0.5 0.6 1
	$CHECK count "$T/h.svg" knots-1 line 5
	eval_at "$T/helix.dm" "$T/k.pts" 0 0.2 0.5 0.6 1
	for i in 1 2 3 4 5; do
		$CHECK mark "$T/h.svg" $view knots-1 line.knot "$(point_of "$T/k.pts" $i)" 0.02
	done
	# the polygon passes through the control points
	grep '^cp' "$T/helix.dm" | awk '{ print $2, $3, $4 }' > "$T/poly.pts"
	$CHECK path "$T/h.svg" $view polygon-1 "$T/poly.pts" 0.01
}

@test "dmsvg: before and after: square at C_before(T), circle at the target, arrow at C_after(T)" {
	cat "$T/before.dm" "$T/after.dm" | "$BIN/dmsvg" -b -1,-1,9,5 -s 600x400 > "$T/ba.svg"
	view=0,90,600,400,-1,-1,9,5,0
	eval_at "$T/before.dm" "$T/b.pts" 0.5 0.9
	eval_at "$T/after.dm" "$T/a.pts" 0.2
	$CHECK count "$T/ba.svg" constraints-2 rect 2
	$CHECK count "$T/ba.svg" constraints-2 circle 2
	$CHECK mark "$T/ba.svg" $view constraints-2 rect.before "$(point_of "$T/b.pts" 1)" 0.01
	$CHECK mark "$T/ba.svg" $view constraints-2 rect.before "$(point_of "$T/b.pts" 2)" 0.01
	$CHECK mark "$T/ba.svg" $view constraints-2 circle.target 4,3.6,0 0.01
	$CHECK mark "$T/ba.svg" $view constraints-2 circle.target 7.5,0.9,0 0.01
	$CHECK mark "$T/ba.svg" $view constraints-2 path.deriv "$(point_of "$T/a.pts" 1)" 0.01
	# both curves drawn, in two colours, both named in the legend
	"$BIN/dmeval" -n 2001 "$T/before.dm" > "$T/bc.pts"
	"$BIN/dmeval" -n 2001 "$T/after.dm" > "$T/ac.pts"
	$CHECK path "$T/ba.svg" $view curve-1 "$T/bc.pts" 0.25
	$CHECK path "$T/ba.svg" $view curve-2 "$T/ac.pts" 0.25
	c1=$(grep -o 'id="curve-1" stroke="[^"]*"' "$T/ba.svg")
	c2=$(grep -o 'id="curve-2" stroke="[^"]*"' "$T/ba.svg")
	[ "${c1#*stroke}" != "${c2#*stroke}" ]
	$CHECK text "$T/ba.svg" layer-legend arch
	$CHECK text "$T/ba.svg" layer-legend before
	$CHECK text "$T/ba.svg" layer-legend target
}

@test "dmsvg: a solved curve alone: its own C(T) is the square" {
	"$BIN/dmsvg" -b -1,-1,9,5 -s 600x400 "$T/after.dm" > "$T/a.svg"
	eval_at "$T/after.dm" "$T/a.pts" 0.5
	$CHECK mark "$T/a.svg" 0,90,600,400,-1,-1,9,5,0 constraints-1 rect.before "$(point_of "$T/a.pts" 1)" 0.01
}

@test "dmsvg: pin at C(T); drag from the point nearest the picked one, in closed form" {
	cat > "$T/line.dm" <<-'EOF'
	curve line
	degree 1
	cp 0 0 0
	cp 10 0 0
	end
	pin 0.25
	drag 3 2 0 3 4 0
	force 0.5 0 -1 0
	EOF
	"$BIN/dmsvg" -b -1,-5,11,5 -s 600x500 "$T/line.dm" > "$T/l.svg"
	view=0,90,600,500,-1,-5,11,5,0
	$CHECK mark "$T/l.svg" $view constraints-1 rect.before 2.5,0,0 0.01
	$CHECK mark "$T/l.svg" $view constraints-1 circle.target 2.5,0,0 0.01
	$CHECK mark "$T/l.svg" $view constraints-1 rect.before 3,0,0 0.01
	$CHECK mark "$T/l.svg" $view constraints-1 circle.target 3,4,0 0.01
	$CHECK mark "$T/l.svg" $view constraints-1 path.force 5,0,0 0.01
	# the force points down: the arrow's tip 40 px below its base
	grep -q 'class="force" stroke="#404040" d="M 300 250 L 300 290 ' "$T/l.svg"
}

@test "dmsvg: a bilinear patch is drawn as 9 + 9 iso-parameter lines at k/8" {
	cat > "$T/patch.dm" <<-'EOF'
	surface patch
	degree 1 1
	size 2 2
	cp 0 0 0
	cp 0 1 0
	cp 2 0 0
	cp 2 1 0
	end
	EOF
	"$BIN/dmsvg" -b -0.5,-0.5,2.5,1.5 -s 600x400 "$T/patch.dm" > "$T/p.svg"
	$CHECK count "$T/p.svg" surface-1 path 18
	# the iso lines, written independently: x = 2k/8 and y = k/8
	awk 'BEGIN { for (k = 0; k <= 8; k++) {
		printf "%.17g 0 0\n%.17g 1 0\n\n", 2 * k / 8, 2 * k / 8
		printf "0 %.17g 0\n2 %.17g 0\n\n", k / 8, k / 8 } }' > "$T/iso.pts"
	$CHECK paths "$T/p.svg" 0,90,600,400,-0.5,-0.5,2.5,1.5,0 surface-1 "$T/iso.pts" 0.01
}

@test "dmsvg: a surface of 99 spans: iso lines at every 4th knot and the last" {
	awk 'BEGIN { print "surface strip"; print "degree 1 1"; print "size 100 3"
		for (i = 0; i < 100; i++) for (j = 0; j < 3; j++) printf "cp %d %d 0\n", i, j
		print "end" }' > "$T/strip.dm"
	"$BIN/dmsvg" -s 1000x100 -b -1,-1,100,3 "$T/strip.dm" > "$T/s.svg"
	# S(u, v) = (99 u, 2 v): x = 0 4 8 ... 96 and 99; 2 v spans cut in 4: y = k/4
	$CHECK count "$T/s.svg" surface-1 path 35
	awk 'BEGIN { for (x = 0; x <= 96; x += 4) printf "%d 0 0\n%d 2 0\n\n", x, x
		print "99 0 0\n99 2 0\n"
		for (k = 0; k <= 8; k++) printf "0 %.17g 0\n99 %.17g 0\n\n", k / 4, k / 4 }' > "$T/iso.pts"
	$CHECK paths "$T/s.svg" 0,90,1000,100,-1,-1,100,3,0 surface-1 "$T/iso.pts" 0.01
}

@test "dmsvg: a surface of revolution: iso lines at the knots and between, on dmeval's surface" {
	[ -x "$BIN/dmrevolve" ] || skip "no dmrevolve"
	"$BIN/dmrevolve" -a y "$T/before.dm" > "$T/rev.dm"
	"$BIN/dmsvg" -v 30,30 -s 600x600 -b -9,-9,9,9 "$T/rev.dm" > "$T/r.svg"
	# u knots 0 .3 .7 1 (3 spans, each cut in 3) and v knots at quarters
	# (4 spans, each cut in 2): u = 0 .1 .2 .3 13/30 17/30 .7 .8 .9 1 and
	# v = k/8, all of them rows and columns of a 241 x 241 grid
	"$BIN/dmeval" -n 241,241 "$T/rev.dm" > "$T/grid.pts"
	run $PY -c '
import sys
sys.path.insert(0, sys.argv[1] + "/svg")
import check as s
rows = s.read_pts(sys.argv[3])
assert len(rows) == 241 and all(len(r) == 241 for r in rows)
us = [0, 24, 48, 72, 104, 136, 168, 192, 216, 240]
vs = [30 * k for k in range(9)]
ref = [rows[i] for i in us] + [[r[j] for r in rows] for j in vs]
v = s.View("30,30,600,600,-9,-9,9,9,0")
ref = [[v.pixel(p) for p in poly] for poly in ref]
doc = s.load(sys.argv[2])
paths = s.by_id(doc, "surface-1").getElementsByTagName("path")
assert len(paths) == len(ref), (len(paths), len(ref))
svg = [poly for e in paths for poly in s.parse_d(e.getAttribute("d"))]
s.hausdorff(svg, ref, 0.3, "surface-1")
' "$BATS_TEST_DIRNAME" "$T/r.svg" "$T/grid.pts"
	echo "$output"
	[ "$status" -eq 0 ]
}

@test "dmsvg: the same input gives the same bytes; -o writes them" {
	cat "$T/before.dm" "$T/after.dm" | "$BIN/dmsvg" -l all -v 10,70 > "$T/1.svg"
	cat "$T/before.dm" "$T/after.dm" | "$BIN/dmsvg" -l all -v 10,70 > "$T/2.svg"
	cmp "$T/1.svg" "$T/2.svg"
	cat "$T/before.dm" "$T/after.dm" > "$T/ba.dm"
	run "$BIN/dmsvg" -l all -v 10,70 -o "$T/3.svg" "$T/ba.dm"
	[ "$status" -eq 0 ]
	[ -z "$output" ]
	cmp "$T/1.svg" "$T/3.svg"
	# and they are the picture of the two arches: 6 control points and
	# the 4 distinct knots 0 .3 .7 1 each, both named
	$CHECK xml "$T/3.svg"
	$CHECK count "$T/3.svg" points-1 circle 6
	$CHECK count "$T/3.svg" points-2 circle 6
	$CHECK count "$T/3.svg" knots-1 line 4
	$CHECK text "$T/3.svg" layer-legend "arch (before)"
}

@test "dmsvg: -l chooses the layers" {
	"$BIN/dmsvg" -l curve "$T/after.dm" > "$T/a.svg"
	grep -q 'id="layer-curve"' "$T/a.svg"
	! grep -q 'id="layer-legend"' "$T/a.svg"
	! grep -q 'id="layer-constraints"' "$T/a.svg"
	"$BIN/dmsvg" -l points,knots "$T/after.dm" > "$T/a.svg"
	! grep -q 'id="layer-curve"' "$T/a.svg"
	grep -q 'id="layer-points"' "$T/a.svg"
	grep -q 'id="layer-knots"' "$T/a.svg"
}

@test "dmsvg: names are escaped in the legend; an unnamed curve is 'curve N'" {
	sed 's/^curve arch/curve a<b\&c>"d/' "$T/before.dm" > "$T/n.dm"
	cat "$T/circle.dm" >> "$T/n.dm"
	"$BIN/dmsvg" "$T/n.dm" > "$T/n.svg"
	$CHECK text "$T/n.svg" layer-legend 'a<b&c>"d'
	$CHECK text "$T/n.svg" layer-legend 'curve 2'
}

# "OX OY" of the plot's corner in the picture, "W H" of the picture
plot_at() {
	sed -n 's/^<g id="plot" transform="translate(\([0-9]*\) \([0-9]*\))">$/\1 \2/p' "$1"
}
picture_size() {
	sed -n 's/^<svg .* width="\([0-9]*\)" height="\([0-9]*\)" .*/\1 \2/p' "$1"
}

@test "dmsvg: the legend and the axes' labels lie outside the plot, which keeps -s's size" {
	printf 'curve down\ndegree 1\ncp 0 1 0\ncp 1 0 0\nend\n' > "$T/down.dm"
	"$BIN/dmsvg" -s 400x300 "$T/down.dm" > "$T/d.svg"
	$CHECK xml "$T/d.svg"
	read -r ox oy <<-EOF
	$(plot_at "$T/d.svg")
	EOF
	read -r pw ph <<-EOF
	$(picture_size "$T/d.svg")
	EOF
	# the y labels to the left and the x labels below make room
	[ "$ox" -gt 20 ] && [ "$oy" -gt 0 ]
	# the plot is clipped to 400 x 300, the legend's box starts right of it
	grep -q '<clipPath id="plot-clip"><rect x="0" y="0" width="400" height="300"/>' "$T/d.svg"
	lx=$(grep -A1 'id="layer-legend"' "$T/d.svg" | sed -n 's/^<rect x="\([0-9.]*\)".*/\1/p')
	awk -v lx="$lx" -v ox="$ox" 'BEGIN { exit !(lx >= ox + 400 + 10) }'
	# and the picture holds the legend and the labels
	[ "$pw" -gt $((ox + 400 + 40)) ] && [ "$ph" -gt $((oy + 300 + 10)) ]
	# without the legend and the axes there is no margin at all
	"$BIN/dmsvg" -s 400x300 -l curve,constraints "$T/down.dm" > "$T/n.svg"
	[ "$(plot_at "$T/n.svg")" = "0 0" ]
	[ "$(picture_size "$T/n.svg")" = "400 300" ]
	# a curve before and after: "(before)" names the first
	cat "$T/before.dm" "$T/after.dm" | "$BIN/dmsvg" > "$T/ba.svg"
	$CHECK text "$T/ba.svg" layer-legend "arch (before)"
	$CHECK text "$T/ba.svg" layer-legend "arch"
}

@test "dmsvg: an empty stream is an empty picture" {
	: > "$T/empty.dm"
	"$BIN/dmsvg" "$T/empty.dm" > "$T/e.svg"
	$CHECK xml "$T/e.svg"
}

@test "dmsvg: a deep zoom: small, within the clipping rectangle, on the curve there" {
	# 20000 px per unit about C(0.5) = (4, 2.918...)
	"$BIN/dmsvg" -s 200x200 -b 3.995,2.913,4.005,2.923 "$T/before.dm" > "$T/z.svg"
	[ "$(wc -c < "$T/z.svg")" -lt 20000 ]
	awk 'BEGIN { for (i = 0; i <= 20000; i++) printf "%.17g\n", 0.49 + i * 1e-6 }' > "$T/t"
	"$BIN/dmeval" -f "$T/t" "$T/before.dm" > "$T/z.pts"
	$CHECK path "$T/z.svg" 0,90,200,200,3.995,2.913,4.005,2.923,0 curve-1 "$T/z.pts" 0.3 clip
	# the exact path's control points, in pixels, within [-2W, 3W] x [-2H, 3H]
	run $PY -c '
import sys
sys.path.insert(0, sys.argv[1] + "/svg")
import check as s
doc = s.load(sys.argv[2])
el = s.by_id(doc, "curve-1")
t = [x for x in el.getAttribute("d").split() if x not in "MLQC"]
m = s.ctm(el)
pts = [s.apply(m, (float(t[i]), float(t[i + 1]))) for i in range(0, len(t), 2)]
assert len(pts) >= 4, pts
assert all(-400 <= x <= 600 and -400 <= y <= 600 for x, y in pts), pts
' "$BATS_TEST_DIRNAME" "$T/z.svg"
	echo "$output"
	[ "$status" -eq 0 ]
}

@test "dmsvg: bad input: exit 1, one diagnostic with file:line, nothing on stdout" {
	printf 'curve a\ndegree 1\nbogus 1 2\ncp 0 0 0\ncp 1 0 0\nend\n' > "$T/bad.dm"
	expect_bad_input "dmsvg: $T/bad.dm:3: " bogus "$BIN/dmsvg" "$T/bad.dm"
	# a constraint outside the domain
	printf 'curve a\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\npoint 2 0 0 0\n' > "$T/bad2.dm"
	expect_bad_input "dmsvg: $T/bad2.dm:6: " "" "$BIN/dmsvg" "$T/bad2.dm"
	# from standard input, and -o leaves no file behind
	expect_bad_input "dmsvg: <stdin>:3: " bogus sh -c "\"$BIN/dmsvg\" -o \"$T/out.svg\" < \"$T/bad.dm\""
	[ ! -e "$T/out.svg" ]
	# a file that is not there
	expect_bad_input "dmsvg: $T/none.dm" "" "$BIN/dmsvg" "$T/none.dm"
}

@test "dmsvg: usage errors exit 2; -h prints the usage" {
	for args in "-s 0x10" "-s 640" "-s 640x20001" "-s x" "-b 1,0,0,1" "-b 0,0,1" \
	    "-b 0,0,1,1,2" "-l bogus" "-l curve,,knots" "-l" "-v 1" "-v 1,nan" "-x"; do
		echo "args: $args"
		expect_usage "$BIN/dmsvg" $args "$T/helix.dm"
	done
	expect_usage "$BIN/dmsvg" "$T/helix.dm" "$T/helix.dm"
	run "$BIN/dmsvg" -h
	[ "$status" -eq 0 ]
	[[ "$output" == usage:* ]]
}

# ---- exact paths ----

# The Bezier pieces of path ID in SVG, one a line: "CMD X0 Y0 X1 Y1 ..."
# (the start point first), read with awk from the d attribute.
pieces() {
	awk -v id="$2" '
	index($0, "id=\"" id "\"") { on = 1 }
	on {
		s = $0
		if (sub(/.* d="/, "", s) == 0 && !started) next
		started = 1
		done = sub(/".*/, "", s)
		n = split(s, t, " ")
		for (i = 1; i <= n; i++) {
			if (t[i] ~ /^[MLQC]$/) { cmd = t[i]; k = 0; continue }
			a[++k] = t[i]
			need = cmd == "C" ? 6 : cmd == "Q" ? 4 : 2
			if (k < need) continue
			if (cmd == "M") { x = a[1]; y = a[2] }
			else {
				line = cmd " " x " " y
				for (j = 1; j <= need; j++) line = line " " a[j]
				print line
				x = a[need - 1]; y = a[need]
			}
			k = 0
		}
		if (done) exit
	}' "$1"
}

# B(1/2) of each piece: "X Y"
midpoints() {
	awk '{ if ($1 == "C") { printf "%.17g %.17g\n", ($2 + 3 * $4 + 3 * $6 + $8) / 8, ($3 + 3 * $5 + 3 * $7 + $9) / 8 }
	    else if ($1 == "Q") { printf "%.17g %.17g\n", ($2 + 2 * $4 + $6) / 4, ($3 + 2 * $5 + $7) / 4 }
	    else printf "%.17g %.17g\n", ($2 + $4) / 2, ($3 + $5) / 2 }'
}

# dmeval's points at the given parameters, seen from AZ,EL: view "X Y"
view_of() {
	f=$1 az=$2 el=$3
	shift 3
	eval_at "$f" "$T/ev.pts" "$@"
	awk -v az="$az" -v el="$el" 'BEGIN { d = atan2(0, -1) / 180; ca = cos(az * d); sa = sin(az * d)
	    ce = cos(el * d); se = sin(el * d); if (el == 90) { ce = 0; se = 1 } if (az == 0) { ca = 1; sa = 0 } }
	    { printf "%.17g %.17g\n", $1 * ca + $2 * sa, -$1 * sa * se + $2 * ca * se + $3 * ce }' "$T/ev.pts"
}

# the largest distance of two files of "X Y" lines, line by line
farthest() {
	paste -d' ' "$1" "$2" | awk '{ d = sqrt(($1 - $3) ^ 2 + ($2 - $4) ^ 2); if (d > m) m = d }
	    END { if (NR == 0) m = 1e9; printf "%.3g\n", m }'
}

@test "dmsvg: a cubic is its Bezier pieces exactly: B(1/2) of each is dmeval's C at the span's middle" {
	"$BIN/dmsvg" -l curve "$T/before.dm" > "$T/b.svg"
	$CHECK xml "$T/b.svg"
	pieces "$T/b.svg" curve-1 > "$T/p.txt"
	# knots 0 0 0 0 .3 .7 1 1 1 1: three spans, three C pieces
	[ "$(awk '$1 == "C"' "$T/p.txt" | wc -l)" -eq 3 ]
	[ "$(wc -l < "$T/p.txt")" -eq 3 ]
	# the first piece starts at the first control point, the last ends at the last
	[ "$(head -n 1 "$T/p.txt" | cut -d' ' -f2,3)" = "0 0" ]
	[ "$(tail -n 1 "$T/p.txt" | cut -d' ' -f8,9)" = "8 0" ]
	midpoints < "$T/p.txt" > "$T/mid.txt"
	view_of "$T/before.dm" 0 90 0.15 0.5 0.85 > "$T/ref.txt"
	d=$(farthest "$T/mid.txt" "$T/ref.txt")
	echo "farthest: $d"
	awk -v d="$d" 'BEGIN { exit !(d < 1e-12) }'
	# and the matrix maps them where the view transform puts the curve
	"$BIN/dmeval" -n 2001 "$T/before.dm" > "$T/c.pts"
	view=$($CHECK fit "$T/c.pts" 0 90 640 480)
	$CHECK path "$T/b.svg" "$view" curve-1 "$T/c.pts" 0.01
}

@test "dmsvg: a 3D cubic seen at 30,40 is exact too: the pieces of the projected control points" {
	"$BIN/dmsvg" -v 30,40 -s 500x400 -b -3,-2,3,4 -l curve "$T/helix.dm" > "$T/h.svg"
	pieces "$T/h.svg" curve-1 > "$T/p.txt"
	# knots 0 .2 .5 .6 1: four spans
	[ "$(awk '$1 == "C"' "$T/p.txt" | wc -l)" -eq 4 ]
	midpoints < "$T/p.txt" > "$T/mid.txt"
	view_of "$T/helix.dm" 30 40 0.1 0.35 0.55 0.8 > "$T/ref.txt"
	d=$(farthest "$T/mid.txt" "$T/ref.txt")
	echo "farthest: $d"
	awk -v d="$d" 'BEGIN { exit !(d < 1e-12) }'
	# the check can fail: another parameter is far off
	view_of "$T/helix.dm" 30 40 0.1 0.35 0.55 0.81 > "$T/ref.txt"
	d=$(farthest "$T/mid.txt" "$T/ref.txt")
	awk -v d="$d" 'BEGIN { exit !(d > 1e-3) }'
}

@test "dmsvg: degree 1 is lines through the control points, degree 2 quadratic pieces; rational and degree 4 are sampled" {
	printf 'curve l\ndegree 1\ncp 0 0 0\ncp 1 2 0\ncp 3 2.5 0\nend\n' > "$T/l.dm"
	"$BIN/dmsvg" -l curve "$T/l.dm" > "$T/l.svg"
	[ "$(pieces "$T/l.svg" curve-1)" = "L 0 0 1 2
L 1 2 3 2.5" ]
	printf 'curve q\ndegree 2\nknots 0 0 0 0.5 1 1 1\ncp 0 0 0\ncp 1 2 0\ncp 3 2 0\ncp 4 0 0\nend\n' > "$T/q.dm"
	"$BIN/dmsvg" -l curve "$T/q.dm" > "$T/q.svg"
	pieces "$T/q.svg" curve-1 > "$T/p.txt"
	[ "$(awk '$1 == "Q"' "$T/p.txt" | wc -l)" -eq 2 ]
	[ "$(wc -l < "$T/p.txt")" -eq 2 ]
	midpoints < "$T/p.txt" > "$T/mid.txt"
	view_of "$T/q.dm" 0 90 0.25 0.75 > "$T/ref.txt"
	d=$(farthest "$T/mid.txt" "$T/ref.txt")
	awk -v d="$d" 'BEGIN { exit !(d < 1e-12) }'
	# the circle is rational: a polyline in pixels, no matrix
	"$BIN/dmsvg" -l curve "$T/circle.dm" > "$T/c.svg"
	! grep -q 'matrix' "$T/c.svg" || false
	grep -q '<path id="curve-1" stroke="#1f77b4" d="M ' "$T/c.svg"
	printf 'curve d4\ndegree 4\ncp 0 0 0\ncp 1 1 0\ncp 2 0 0\ncp 3 1 0\ncp 4 0 0\nend\n' > "$T/d4.dm"
	"$BIN/dmsvg" -l curve "$T/d4.dm" > "$T/d4.svg"
	! grep -q 'matrix' "$T/d4.svg" || false
	# the line's matrix, by hand: its box [0,3] x [0,2.5] with the margin 24
	# of 640x480, s = min(592 / 3, 432 / 2.5) = 172.8, px = s X + 320 - 1.5 s,
	# py = -s Y + 240 + 1.25 s; its stroke 1.5 px, 1.5 / s in its units
	sed -n 's/^<g transform="matrix(\([^)]*\))">$/\1/p' "$T/l.svg" > "$T/m.txt"
	sed -n 's/.*id="curve-1" .*stroke-width="\([^"]*\)".*/\1/p' "$T/l.svg" >> "$T/m.txt"
	cat "$T/m.txt"
	tr '\n' ' ' < "$T/m.txt" | awk '{ s = 172.8; e = 1e-9
	    exit !(NF == 7 && ($1 - s) ^ 2 < e && $2 == 0 && $3 == 0 && ($4 + s) ^ 2 < e &&
	    ($5 - 320 + 1.5 * s) ^ 2 < e && ($6 - 240 - 1.25 * s) ^ 2 < e && ($7 * $1 - 1.5) ^ 2 < e) }'
}

# ---- the frame ----

@test "dmsvg: ticks every 1, 2 or 5 times a power of ten, at the view transform's pixels, labelled" {
	# -b 0,0,8,4 into 400x200: s = 50; 48 px apart at least: step 1
	"$BIN/dmsvg" -s 400x200 -b 0,0,8,4 -l curve,axes "$T/before.dm" > "$T/a.svg"
	$CHECK xml "$T/a.svg"
	# x = 3 at 200 + 50 (3 - 4) = 150, y = 1 at 100 - 50 (1 - 2) = 150
	grep -q '<line class="tick-x" x1="150" y1="200" x2="150" y2="205"/>' "$T/a.svg"
	grep -q '<text class="label-x" x="150" y="[0-9.]*" text-anchor="middle">3</text>' "$T/a.svg"
	grep -q '<line class="tick-y" x1="0" y1="150" x2="-5" y2="150"/>' "$T/a.svg"
	[ "$(grep -c 'class="tick-x"' "$T/a.svg")" -eq 9 ]
	[ "$(grep -c 'class="tick-y"' "$T/a.svg")" -eq 5 ]
	$CHECK text "$T/a.svg" layer-axes x
	$CHECK text "$T/a.svg" layer-axes y
	# ten times smaller: step 0.1, labels in the shortest decimals
	"$BIN/dmsvg" -s 400x200 -b 0,0,0.8,0.4 -l curve,axes "$T/before.dm" > "$T/b.svg"
	$CHECK text "$T/b.svg" layer-axes 0.3
	$CHECK text "$T/b.svg" layer-axes 0.7
	! grep 'class="label-' "$T/b.svg" | grep -q '0000' || false
	# s = 20: 1 and 2 are 20 and 40 px apart, too close; 5 is the step
	"$BIN/dmsvg" -s 400x200 -b 0,0,20,10 -l curve,axes "$T/before.dm" > "$T/c.svg"
	[ "$(grep 'class="label-x"' "$T/c.svg" | sed 's/.*>\(.*\)<.*/\1/' | tr '\n' ' ')" = "0 5 10 15 20 " ]
	# the grid: a line across the plot at every tick
	"$BIN/dmsvg" -s 400x200 -b 0,0,8,4 -l curve,grid "$T/before.dm" > "$T/g.svg"
	[ "$(grep -c 'class="grid-x"' "$T/g.svg")" -eq 9 ]
	grep -q '<line class="grid-y" x1="0" y1="150" x2="400" y2="150"/>' "$T/g.svg"
	# the scale bar: one step, 50 px, labelled 1
	"$BIN/dmsvg" -s 400x200 -b 0,0,8,4 -l curve,scale "$T/before.dm" > "$T/s.svg"
	grep -q '<line class="bar" x1="0" y1="[0-9.]*" x2="50" y2="[0-9.]*"/>' "$T/s.svg"
	$CHECK text "$T/s.svg" layer-scale 1
	# an oblique view's axes are no model axes: no names
	"$BIN/dmsvg" -v 30,40 -l curve,axes "$T/helix.dm" > "$T/h.svg"
	! grep -q 'class="name-' "$T/h.svg" || false
}

@test "dmsvg: twenty colours, then the same colours dashed" {
	awk 'BEGIN { for (i = 1; i <= 21; i++) printf "curve c%d\ndegree 1\ncp 0 %d 0\ncp 1 %d 0\nend\n", i, i, i }' > "$T/many.dm"
	"$BIN/dmsvg" "$T/many.dm" > "$T/m.svg"
	$CHECK xml "$T/m.svg"
	for i in $(seq 1 21); do
		grep -o "<path id=\"curve-$i\" [^>]*" "$T/m.svg" | sed 's/ d=".*//' 
	done > "$T/strokes.txt"
	[ "$(wc -l < "$T/strokes.txt")" -eq 21 ]
	[ "$(head -n 20 "$T/strokes.txt" | sed 's/.*stroke="\(#[0-9a-f]*\)".*/\1/' | sort -u | wc -l)" -eq 20 ]
	! head -n 20 "$T/strokes.txt" | grep -q dasharray || false
	# the 21st has the first's colour and a dash pattern, and so has its legend line
	c1=$(sed -n 1p "$T/strokes.txt" | sed 's/.*stroke="\(#[0-9a-f]*\)".*/\1/')
	sed -n 21p "$T/strokes.txt" | grep -q "stroke=\"$c1\".*stroke-dasharray"
	grep -A100 'id="layer-legend"' "$T/m.svg" | grep -q "<line .*stroke=\"$c1\" stroke-dasharray="
}

@test "dmsvg: the legend says which constraint weights were raised, and when they are the defaults" {
	[ -x "$BIN/dmsolve" ] || skip "no dmsolve"
	D=$BATS_TEST_DIRNAME/../data
	awk '{ print } $1 == "end" { exit }' "$D/ex2" > "$T/ex2-start.dm"
	"$BIN/dmsolve" "$D/ex2" > "$T/d.dm"
	"$BIN/dmsolve" -W 3=3.900495 "$D/ex2" > "$T/w.dm"
	cat "$T/ex2-start.dm" "$T/d.dm" | "$BIN/dmsvg" > "$T/d.svg"
	cat "$T/ex2-start.dm" "$T/w.dm" | "$BIN/dmsvg" > "$T/w.svg"
	$CHECK text "$T/d.svg" layer-legend "ex2 (before)"
	$CHECK text "$T/d.svg" layer-legend "ex2 (default weights)"
	$CHECK text "$T/w.svg" layer-legend "ex2 (w3 = 3.900495)"
	# a solved curve alone meets its weights: nothing to tell them by
	"$BIN/dmsvg" "$T/w.dm" > "$T/wa.svg"
	$CHECK text "$T/wa.svg" layer-legend "ex2"
	# two raised, from the records
	sed 's/^point 0.1 1 1.5 0$/point 0.1 1 1.5 0 2.5/; s/^point 0.5 4 2.5 0$/point 0.5 4 2.5 0 3/' "$D/ex2" |
	    "$BIN/dmsvg" > "$T/r.svg"
	$CHECK text "$T/r.svg" layer-legend "ex2 (w2 = 2.5, w3 = 3)"
	# a B-spline's constraints have none: the name alone
	"$BIN/dmsvg" "$T/after.dm" > "$T/a.svg"
	$CHECK text "$T/a.svg" layer-legend "arch"
}

@test "dmsvg: -w prints the window shown; two pictures drawn with one -b share the transform" {
	box=$("$BIN/dmsvg" -w -s 600x400 "$T/before.dm")
	echo "box: $box"
	# the fitted window [0,8] x [0,2.918..] with the margin 20: s = 560 / 8 = 70,
	# the plot shows 600 / 70 across about x = 4, 400 / 70 up
	echo "$box" | awk -F, '{ s = 70; exit !(($3 - $1) * s > 599.999999 && ($3 - $1) * s < 600.000001 &&
	    ($4 - $2) * s > 399.999999 && ($4 - $2) * s < 400.000001 &&
	    ($1 + $3) / 2 > 3.9999999 && ($1 + $3) / 2 < 4.0000001) }'
	# drawn in that window the picture is the fitted one
	"$BIN/dmsvg" -s 600x400 "$T/before.dm" > "$T/f.svg"
	"$BIN/dmsvg" -s 600x400 -b "$box" "$T/before.dm" > "$T/b.svg"
	diff <(grep -v matrix "$T/f.svg") <(grep -v matrix "$T/b.svg")
	# before and after apart, in the union of their windows: the same matrix
	b1=$("$BIN/dmsvg" -w -s 600x400 "$T/before.dm")
	b2=$("$BIN/dmsvg" -w -s 600x400 "$T/after.dm")
	[ "$b1" != "$b2" ]
	u=$(echo "$b1,$b2" | awk -F, 'function lo(a, b) { return a < b ? a : b }
	    function hi(a, b) { return a > b ? a : b }
	    { printf "%.17g,%.17g,%.17g,%.17g\n", lo($1, $5), lo($2, $6), hi($3, $7), hi($4, $8) }')
	"$BIN/dmsvg" -s 600x400 -b "$u" "$T/before.dm" > "$T/1.svg"
	"$BIN/dmsvg" -s 600x400 -b "$u" "$T/after.dm" > "$T/2.svg"
	m1=$(grep matrix "$T/1.svg")
	[ -n "$m1" ]
	[ "$m1" = "$(grep matrix "$T/2.svg")" ]
	diff <(sed -n '/layer-axes/,/^<\/g>$/p' "$T/1.svg") <(sed -n '/layer-axes/,/^<\/g>$/p' "$T/2.svg")
	# -w of a mesh too
	printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$T/t.obj"
	[ "$("$BIN/dmsvg" -w -s 100x100 -b 0,0,1,1 "$T/t.obj")" = "0,0,1,1" ]
}

@test "dmsvg: a window too wide for doubles: no nan or inf in the picture or from -w" {
	printf 'curve\ndegree 1\ncp -1e308 -1e308 0\ncp 1e308 1e308 0\nend\n' > "$T/huge.dm"
	"$BIN/dmsvg" -l all -T huge "$T/huge.dm" > "$T/h.svg"
	$CHECK xml "$T/h.svg"
	! grep -qi 'nan\|inf' "$T/h.svg" || false
	[ "$("$BIN/dmsvg" -w "$T/huge.dm")" = "-1e+308,-1e+308,1e+308,1e+308" ]
}

@test "dmsvg: a drag's move goes from the point picked to the target; a point's from its square" {
	cat > "$T/line.dm" <<-'EOF'
	curve line
	degree 1
	cp 0 0 0
	cp 10 0 0
	end
	drag 3 2 0 3 4 0
	point 0.8 8 -3 0
	EOF
	"$BIN/dmsvg" -b -1,-5,11,5 -s 600x500 -l curve,constraints "$T/line.dm" > "$T/l.svg"
	# s = 50: (3,2) at (200,150), (3,4) at (200,50); (8,0) at (450,250), (8,-3) at (450,400)
	grep -q '<line class="move" x1="200" y1="150" x2="200" y2="50" stroke="#808080"/>' "$T/l.svg"
	grep -q '<line class="move" x1="450" y1="250" x2="450" y2="400" stroke="#808080"/>' "$T/l.svg"
	# the drag's square is still the curve point nearest the one picked
	$CHECK mark "$T/l.svg" 0,90,600,500,-1,-5,11,5,0 constraints-1 rect.before 3,0,0 0.01
}

# ---- OBJ meshes ----

# the polygons of a picture, one a line: "POINTS FILL" (FILL - for none)
polygons() {
	awk -F'"' '/^<polygon/ { print $2, ($3 == " fill=" ? $4 : "-") }' "$1"
}

@test "dmsvg: an OBJ triangle facing the eye is drawn where the transform puts it" {
	printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$T/t.obj"
	"$BIN/dmsvg" "$T/t.obj" > "$T/t.svg"
	$CHECK xml "$T/t.svg"
	grep -q 'id="layer-faces"' "$T/t.svg"
	# the window [0,1]^2 with the margin 24 of 640x480: s = 432,
	# px = 320 + 432 (X - 0.5), py = 240 - 432 (Y - 0.5)
	[ "$(grep -c '^<polygon' "$T/t.svg")" -eq 1 ]
	grep -q '^<polygon points="104,456 536,456 104,24" ' "$T/t.svg"
	# from standard input too, found by its content: the same bytes
	"$BIN/dmsvg" < "$T/t.obj" | cmp - "$T/t.svg"
}

@test "dmsvg: the same triangle reversed faces away and is culled" {
	printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 3 2\n' > "$T/r.obj"
	"$BIN/dmsvg" "$T/r.obj" > "$T/r.svg"
	$CHECK xml "$T/r.svg"
	! grep -q '<polygon' "$T/r.svg"
	# seen from below (elevation -90) it faces the eye
	"$BIN/dmsvg" -v 0,-90 "$T/r.obj" > "$T/r.svg"
	[ "$(grep -c '^<polygon' "$T/r.svg")" -eq 1 ]
}

# the unit cube, its six faces counter-clockwise seen from outside
cube() {
	printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n'
	printf 'g bottom\nf 1 4 3 2\ng top\nf 5 6 7 8\ng front\nf 1 2 6 5\n'
	printf 'g back\nf 3 4 8 7\ng left\nf 1 5 8 4\ng right\nf 2 3 7 6\n'
}

@test "dmsvg: a cube from an axis view shows the one face towards the eye, from others three" {
	cube > "$T/c.obj"
	# from above (0,90: d = +z) the top alone; the sides are seen edge on
	"$BIN/dmsvg" -s 100x100 -b 0,0,1,1 "$T/c.obj" > "$T/c.svg"
	[ "$(grep -c '^<polygon' "$T/c.svg")" -eq 1 ]
	grep -q '^<polygon points="0,100 100,100 100,0 0,0" ' "$T/c.svg"
	# from the front (0,0: d = -y, x right, z up) the front face y = 0
	"$BIN/dmsvg" -v 0,0 -s 100x100 -b 0,0,1,1 "$T/c.obj" > "$T/c.svg"
	[ "$(grep -c '^<polygon' "$T/c.svg")" -eq 1 ]
	grep -q '^<polygon points="0,100 100,100 100,0 0,0" ' "$T/c.svg"
	# from below (0,-90: d = -z, x right, y down) the bottom
	"$BIN/dmsvg" -v 0,-90 -s 100x100 -b 0,-1,1,0 "$T/c.obj" > "$T/c.svg"
	[ "$(grep -c '^<polygon' "$T/c.svg")" -eq 1 ]
	grep -q '^<polygon points="0,0 0,100 100,100 100,0" ' "$T/c.svg"
	# from 30,40 (d = (.38, -.66, .64)): right, front and top; three shades
	"$BIN/dmsvg" -v 30,40 "$T/c.obj" > "$T/c.svg"
	[ "$(grep -c '^<polygon' "$T/c.svg")" -eq 3 ]
	[ "$(polygons "$T/c.svg" | awk '{ print $NF }' | sort -u | wc -l)" -eq 3 ]
}

@test "dmsvg: shades: a face whose normal is the light is the brightest, 242; one facing the eye 221" {
	# at 0,90 the light is (-0.3, 0.4, 1)/|..|; (1,0,.3) x (0,1,-.4) is that:
	# round(255 (0.15 + 0.8)) = 242 = f2; facing d: n.L = 1/sqrt(1.25),
	# round(255 (0.15 + 0.8 / sqrt(1.25))) = round(220.71) = 221 = dd
	printf 'v 0 0 0\nv 1 0 0.3\nv 0 1 -0.4\nf 1 2 3\n' > "$T/l.obj"
	"$BIN/dmsvg" "$T/l.obj" > "$T/l.svg"
	polygons "$T/l.svg" | grep -q ' #f2f2f2$'
	printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$T/d.obj"
	"$BIN/dmsvg" "$T/d.obj" > "$T/d.svg"
	polygons "$T/d.svg" | grep -q ' #dddddd$'
	# a fan of faces tilted every way: none brighter than the light's own
	awk 'BEGIN { n = 1; print "v 0 0 0"
	    for (i = 0; i < 24; i++) for (j = 1; j <= 4; j++) {
		a = 6.283185307179586 * i / 24; b = 0.35 * j
		printf "v %.6f %.6f %.6f\n", cos(a), sin(a), -b * cos(a) + 0.1 * j * sin(a)
		printf "v %.6f %.6f %.6f\n", cos(a + 0.2), sin(a + 0.2), -b * cos(a + 0.2) + 0.1 * j * sin(a + 0.2)
		printf "f 1 %d %d\n", n + 1, n + 2; n += 2 } }' > "$T/fan.obj"
	"$BIN/dmsvg" "$T/fan.obj" > "$T/fan.svg"
	max=$(polygons "$T/fan.svg" | awk '{ print $NF }' | sort | tail -n 1)
	[ "$max" \< "#f2f2f3" ]
	{ cat "$T/fan.obj"; printf 'v 0 0 0\nv 1 0 0.3\nv 0 1 -0.4\nf -3 -2 -1\n'; } > "$T/fan2.obj"
	"$BIN/dmsvg" "$T/fan2.obj" > "$T/fan2.svg"
	[ "$(polygons "$T/fan2.svg" | awk '{ print $NF }' | sort | tail -n 1)" = "#f2f2f2" ]
}

@test "dmsvg: painter's order: the far face first; of equal depth, the first in the file" {
	# the near triangle (z = 1) first in the file, the far one (z = 0) second
	printf 'v 0 0 1\nv 1 0 1\nv 0 1 1\nv 0 0 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\nf 4 5 6\n' > "$T/o.obj"
	"$BIN/dmsvg" -s 200x200 -b 0,0,2,2 "$T/o.obj" > "$T/o.svg"
	polygons "$T/o.svg" > "$T/o.txt"
	[ "$(sed -n 1p "$T/o.txt" | cut -d' ' -f1-3)" = "0,200 200,200 0,0" ]
	[ "$(sed -n 2p "$T/o.txt" | cut -d' ' -f1-3)" = "0,200 100,200 0,100" ]
	# seen from below the order turns round
	"$BIN/dmsvg" -v 0,-90 -s 200x200 -b 0,-2,2,0 "$T/o.obj" > "$T/o.svg"
	! grep -q '<polygon' "$T/o.svg"
	sed 's/^f \(.\) \(.\) \(.\)$/f \1 \3 \2/' "$T/o.obj" > "$T/u.obj"
	"$BIN/dmsvg" -v 0,-90 -s 200x200 -b 0,-2,2,0 "$T/u.obj" > "$T/u.svg"
	[ "$(polygons "$T/u.svg" | sed -n 1p | cut -d' ' -f1-3)" = "0,0 0,100 100,0" ]
	# two at one depth: the file's order, both ways round
	printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\nf 4 5 6\n' > "$T/e.obj"
	"$BIN/dmsvg" -s 200x200 -b 0,0,2,2 "$T/e.obj" > "$T/e.svg"
	[ "$(polygons "$T/e.svg" | sed -n 1p | cut -d' ' -f1-3)" = "0,200 100,200 0,100" ]
	printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0\nv 2 0 0\nv 0 2 0\nf 4 5 6\nf 1 2 3\n' > "$T/e.obj"
	"$BIN/dmsvg" -s 200x200 -b 0,0,2,2 "$T/e.obj" > "$T/e.svg"
	[ "$(polygons "$T/e.svg" | sed -n 1p | cut -d' ' -f1-3)" = "0,200 200,200 0,0" ]
}

@test "dmsvg: OBJ layers: faces shaded, edges over them, edges alone white-filled; the same bytes" {
	cube > "$T/c.obj"
	"$BIN/dmsvg" -v 30,40 -l edges "$T/c.obj" > "$T/e.svg"
	grep -q '^<g id="layer-edges" fill="#ffffff" stroke="#202020"' "$T/e.svg"
	[ "$(polygons "$T/e.svg" | grep -c ' -$')" -eq 3 ]
	"$BIN/dmsvg" -v 30,40 -l faces,edges "$T/c.obj" > "$T/fe.svg"
	grep -q '^<g id="layer-faces" stroke="#202020"' "$T/fe.svg"
	! grep -q '<polygon[^>]*stroke=' "$T/fe.svg"
	"$BIN/dmsvg" -v 30,40 -l all "$T/c.obj" | cmp - "$T/fe.svg"
	"$BIN/dmsvg" -v 30,40 "$T/c.obj" > "$T/f.svg"
	[ "$(grep -c '<polygon[^>]*fill="\(#[0-9a-f]*\)" stroke="\1"' "$T/f.svg")" -eq 3 ]
	# dm layers draw nothing of a mesh; the mesh layers nothing of a stream
	"$BIN/dmsvg" -l curve "$T/c.obj" > "$T/n.svg"
	! grep -q '<polygon' "$T/n.svg"
	"$BIN/dmsvg" -l all "$T/helix.dm" > "$T/h.svg"
	! grep -q 'layer-faces\|layer-edges\|<polygon' "$T/h.svg"
	# comments and blank lines before the first v; the same bytes twice
	{ printf '# a cube\n\n   # indented\n'; cube; } > "$T/cc.obj"
	"$BIN/dmsvg" -v 30,40 "$T/cc.obj" | cmp - "$T/f.svg"
	# a dm stream with comments first is still a dm stream
	{ printf '# v 1 2 3\n\n'; cat "$T/helix.dm"; } | "$BIN/dmsvg" -l all | cmp - "$T/h.svg"
}

@test "dmsvg: bad OBJ input: exit 1, one diagnostic with file:line, nothing on stdout" {
	printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n' > "$T/b1.obj"
	expect_bad_input "dmsvg: $T/b1.obj:4: " "does not exist" "$BIN/dmsvg" "$T/b1.obj"
	printf '# bad\nv 0 0 0\nv 1 0\n' > "$T/b2.obj"
	expect_bad_input "dmsvg: $T/b2.obj:3: " "needs 3" "$BIN/dmsvg" "$T/b2.obj"
	printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n' > "$T/b3.obj"
	expect_bad_input "dmsvg: <stdin>:4: " "needs 3" sh -c "\"$BIN/dmsvg\" -o \"$T/out.svg\" < \"$T/b3.obj\""
	[ ! -e "$T/out.svg" ]
	printf 'v 0 0 0\nv 1 0 x\n' > "$T/b4.obj"
	expect_bad_input "dmsvg: $T/b4.obj:2: " "not a number" "$BIN/dmsvg" "$T/b4.obj"
	printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n' > "$T/b5.obj"
	expect_bad_input "dmsvg: $T/b5.obj:4: " "bad vertex index" "$BIN/dmsvg" "$T/b5.obj"
	# the lines read to tell the formats apart keep their numbers, in both
	printf '# c\n\n  # c\nv 0 0 0\nv 1 0 0\nf 1 2 3\n' > "$T/b6.obj"
	expect_bad_input "dmsvg: <stdin>:6: " "does not exist" sh -c "\"$BIN/dmsvg\" < \"$T/b6.obj\""
	printf '# c\n\n  # c\ncurve a\ndegree 1\nbogus 1\n' > "$T/b7.dm"
	expect_bad_input "dmsvg: <stdin>:6: " "bogus" sh -c "\"$BIN/dmsvg\" < \"$T/b7.dm\""
}
