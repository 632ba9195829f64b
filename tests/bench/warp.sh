#!/bin/sh
# dmwarp on the face (data/face/sections.dm lofted, dmmesh -n N,N) bound
# to the six curves of data/face/rig.dm, best of 3 wall-clock runs: the
# whole process for one pose (read, bind, warp, normals, write; the
# target is 1 s at 10^5 vertices), and the cost of a frame, from -n F
# between two poses at two frame counts (F + 1 frames each; the frames'
# files are links to /dev/null, which dmwarp writes in place), at about
# 10^4 and 10^5 vertices: it should grow linearly with the vertices.
set -e
cd "$(dirname "$0")/../.."
. tests/bench/common.sh
tmp=${TMPDIR:-/tmp}/dm-bench-warp.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
d=data/face
bin/dmloft -o "$tmp/face.dm" $d/sections.dm
for i in $(seq 0 40); do ln -s /dev/null "$tmp/f$i.obj"; done
for n in 100 317; do
	bin/dmmesh -n $n,$n -o "$tmp/face$n.obj" "$tmp/face.dm"
	nv=$(grep -c '^v ' "$tmp/face$n.obj")
	t1=$(best sh -c "bin/dmwarp $d/rig.dm $d/happy.dm < $tmp/face$n.obj")
	tb=$(best sh -c "bin/dmwarp $d/rig.dm $d/neutral.dm < $tmp/face$n.obj")
	ta=$(best sh -c "bin/dmwarp -n 4 -o '$tmp/f%d.obj' $d/rig.dm $d/neutral.dm $d/happy.dm < $tmp/face$n.obj")
	tz=$(best sh -c "bin/dmwarp -n 40 -o '$tmp/f%d.obj' $d/rig.dm $d/neutral.dm $d/happy.dm < $tmp/face$n.obj")
	echo "$nv $t1 $tb" | awk '{ printf "dmwarp, face of %d vertices, 6 curves, one pose: %.3f s (the neutral pose, nothing moved: %.3f s)\n", $1, $2, $3 }'
	echo "$nv $ta $tz" | awk '{ f = ($3 - $2) / 36; printf "dmwarp -n 4 and -n 40, %d vertices: 5 frames %.3f s, 41 frames %.3f s: %.4f s a frame, %.0f ns a vertex\n", $1, $2, $3, f, f / $1 * 1e9 }'
done
