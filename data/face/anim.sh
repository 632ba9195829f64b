#!/bin/sh
# make face-anim: the face's expressions by its curves (dmwarp(1), after
# Huang & Yan's facial animation).  The face's surface as an OBJ mesh, the
# rig (data/face/rig.dm) and its poses neutral, happy, angry and sad moving
# it, a 24-frame sequence from neutral to happy, and pictures of the four
# expressions, shaded and as wireframes, into out/ (or the directory given):
#
#	dmloft data/face/sections.dm | dmmesh > face.obj
#	dmwarp data/face/rig.dm data/face/happy.dm < face.obj > face-happy.obj
#	dmwarp -n 23 -o 'frame%02d.obj' rig.dm neutral.dm happy.dm < face.obj
#	dmsvg -v 0,110 face-happy.obj > face-happy.svg
#	dmsvg -v 0,110 -l edges face-happy.obj > face-happy-wire.svg
#
# The pictures are of a coarser mesh, 35 x 27 grid points (1,632
# triangles), so that each stays under 160 KB (make figures keeps them in
# data/figures/); seen from 20 degrees above the face (its y axis up).
#
# The happy pose's mouth is dmsolve's: its corners dragged up and out in
# rest mode, the middle pinned; it is made again here and checked against
# data/face/happy.dm.
set -eu
cd "$(dirname "$0")/../.." || exit 1
BIN=${BIN:-$(pwd)/bin}
out=${1:-out}
d=data/face

fail() {
	echo "face-anim: $*" >&2
	exit 1
}

for t in dmloft dmmesh dmsolve dmwarp dmsvg; do
	[ -x "$BIN/$t" ] || fail "$BIN/$t is not built (run make)"
done
mkdir -p "$out/face-anim"

"$BIN/dmloft" -o "$out/face-anim/face.dm" $d/sections.dm || fail "dmloft"
"$BIN/dmmesh" -o "$out/face-anim/face.obj" "$out/face-anim/face.dm" || fail "dmmesh"

# the mouth of happy.dm, made again by dmsolve from the rig's
awk '{ print } /^curve mouth\/lips/ { l = 1 }
    l && /^end/ { print "drag 11 6 9.3 10.5 7.2 9.3"; print "drag 19 6 9.3 19.5 7.2 9.3"; print "pin 0.5"; l = 0 }' \
    $d/rig.dm | "$BIN/dmsolve" -r -o "$out/face-anim/lips.dm" || fail "dmsolve"
lips() {
	awk '/^curve mouth\/lips/ { l = 1 } l && /^cp/ { print } /^end/ { l = 0 }' "$1"
}
[ "$(lips "$out/face-anim/lips.dm")" = "$(lips $d/happy.dm)" ] ||
    fail "data/face/happy.dm's mouth is not what dmsolve makes of the rig's"

for p in neutral happy angry sad; do
	"$BIN/dmwarp" -v -o "$out/face-anim/face-$p.obj" $d/rig.dm $d/$p.dm \
	    < "$out/face-anim/face.obj" || fail "dmwarp $p"
done
"$BIN/dmwarp" -n 23 -o "$out/face-anim/frame%02d.obj" $d/rig.dm $d/neutral.dm $d/happy.dm \
    < "$out/face-anim/face.obj" || fail "dmwarp: the sequence"
cmp -s "$out/face-anim/face.obj" "$out/face-anim/face-neutral.obj" ||
    fail "the neutral pose moved the face"
cmp -s "$out/face-anim/frame23.obj" "$out/face-anim/face-happy.obj" ||
    fail "the sequence does not end at the happy face"

"$BIN/dmmesh" -n 35,27 -o "$out/face-anim/face-small.obj" "$out/face-anim/face.dm" || fail "dmmesh"
for p in neutral happy angry sad; do
	"$BIN/dmwarp" -o "$out/face-anim/face-small-$p.obj" $d/rig.dm $d/$p.dm \
	    < "$out/face-anim/face-small.obj" || fail "dmwarp $p"
	"$BIN/dmsvg" -v 0,110 -s 400x320 -o "$out/face-anim/face-$p.svg" \
	    "$out/face-anim/face-small-$p.obj" || fail "dmsvg $p"
	"$BIN/dmsvg" -v 0,110 -s 400x320 -l edges -o "$out/face-anim/face-$p-wire.svg" \
	    "$out/face-anim/face-small-$p.obj" || fail "dmsvg -l edges $p"
done
echo "face-anim: $out/face-anim/: face-{neutral,happy,angry,sad}.obj, frame00.obj .. frame23.obj,"
echo "face-anim: face-{neutral,happy,angry,sad}.svg and face-{neutral,happy,angry,sad}-wire.svg"
