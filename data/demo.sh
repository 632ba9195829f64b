#!/bin/sh
# make demo: the paper's Example 4, the pot, from end to end.  A straight
# cubic NURBS line and five point constraints (data/ex4) are solved into
# the pot's cross-section, the section is revolved about the y axis into
# an exact NURBS surface, and both go to DXF for a CAD program:
#
#	dmsolve data/ex4 | dmrevolve -a y | dmdxf > out/pot.dxf
#
# Every stage's output is kept in out/.  A POSIX shell pipeline reports
# only its last stage's status, so the stages' files are checked after.
set -eu
cd "$(dirname "$0")/.." || exit 1
BIN=${BIN:-$(pwd)/bin}
out=out

fail() {
	echo "demo: $*" >&2
	exit 1
}

for t in dmsolve dmrevolve dmdxf dmeval; do
	[ -x "$BIN/$t" ] || fail "$BIN/$t is not built (run make)"
done
mkdir -p "$out"

"$BIN/dmsolve" data/ex4 | tee "$out/pot-section.dm" |
    "$BIN/dmrevolve" -a y | tee "$out/pot.dm" |
    "$BIN/dmdxf" -o "$out/pot.dxf"
grep -q '^curve' "$out/pot-section.dm" || fail "dmsolve made no section (see above)"
grep -q '^surface' "$out/pot.dm" || fail "dmrevolve made no surface (see above)"
[ -s "$out/pot.dxf" ] || fail "dmdxf made no drawing (see above)"

# the exact section as a SPLINE, with the pot's mesh, in one R2000 drawing
cat "$out/pot-section.dm" "$out/pot.dm" | "$BIN/dmdxf" -s -o "$out/pot-r2000.dxf"

# what was made: the section against its constraints (evaluated by dmeval),
# the surface's net, the drawings' entities
worst=$(awk '$1 == "point" { print $2, $3, $4, $5 }' data/ex4 |
    while read -r t x y z; do
	    "$BIN/dmeval" -t "$t" "$out/pot-section.dm" | awk -v x="$x" -v y="$y" -v z="$z" \
		'{ print sqrt(($1 - x)^2 + ($2 - y)^2 + ($3 - z)^2) }'
    done | awk 'NR == 1 || $1 > w { w = $1 } END { printf "%.1e", w }')
ncp=$(grep -c '^cp' "$out/pot-section.dm")
size=$(awk '$1 == "size" { print $2 " x " $3; exit }' "$out/pot.dm")
count() {
	awk -v what="$2" 'NR % 2 == 0 && $0 == what && prev ~ /^ *0$/ { n++ } { prev = $0 }
	    END { print n + 0 }' "$1"
}
faces=$(awk 'NR % 2 == 1 { c = $0 + 0; next } c == 70 && $0 == 128 { n++ } END { print n + 0 }' "$out/pot.dxf")
verts=$(awk 'NR % 2 == 1 { c = $0 + 0; next } c == 70 && $0 == 192 { n++ } END { print n + 0 }' "$out/pot.dxf")

echo "demo: the paper's Example 4, the pot"
echo "demo: $out/pot-section.dm: the section, a cubic NURBS of $ncp control points;" \
    "its 5 constraints met to $worst"
echo "demo: $out/pot.dm: the pot, an exact NURBS surface of revolution," \
    "$size control points"
echo "demo: $out/pot.dxf: DXF R12, a polyface mesh of $verts vertices and $faces faces" \
    "($(wc -c < "$out/pot.dxf" | tr -d ' ') bytes)"
echo "demo: $out/pot-r2000.dxf: DXF R2000, the section as an exact SPLINE" \
    "($(count "$out/pot-r2000.dxf" SPLINE)) and the pot's mesh ($(count "$out/pot-r2000.dxf" POLYLINE))"
echo "demo: open $out/pot.dxf in AutoCAD, LibreCAD or any DXF viewer"
