#!/bin/sh
# dmmesh on the pot of make demo (data/ex4 revolved) at -n 1000,1000
# (998,002 vertices, 1,995,003 triangles) in each format, whole process,
# output to /dev/null, best of 3; against dmeval -d 1 on the same grid
# (the point and both first derivatives of each grid point: the
# evaluation dmmesh does), and against dmeval writing as many numbers as
# the OBJ file holds (each of the faces' a/b/c three).  The target is a
# ratio under 2 to either.
set -e
cd "$(dirname "$0")/../.."
. tests/bench/common.sh
tmp=${TMPDIR:-/tmp}/dm-bench-mesh.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
bin/dmsolve data/ex4 2>/dev/null | bin/dmrevolve -a y > "$tmp/pot.dm"
# the counts in closed form (dmmesh(1): a pole at the bottom, the seam)
V=$((1 + 999 * 999)) F=$((2 * 999 * 999 - 999))
nobj=$((8 * V + 9 * F))
k=$(( (nobj + 2999) / 3000 ))
td=$(best bin/dmeval -d 1 -n 1000,1000 "$tmp/pot.dm")
tn=$(best bin/dmeval -n 1000,$k "$tmp/pot.dm")
echo "$td" | awk '{ printf "dmeval -d 1 -n 1000,1000, pot: %.3f s, 9 million numbers\n", $1 }'
echo "$tn $k $nobj" | awk '{ printf "dmeval -n 1000,%d, pot: %.3f s, %.1f million numbers (as many as the OBJ)\n", $2, $1, $3 / 1e6 }'
for f in obj stl stlb ply; do
	t=$(best bin/dmmesh -F $f -n 1000,1000 "$tmp/pot.dm")
	b=$(bin/dmmesh -F $f -n 1000,1000 "$tmp/pot.dm" | wc -c)
	echo "$t $f $b $td $tn" | awk '{ printf "dmmesh -F %s -n 1000,1000, pot: %.3f s, %.1f MB (%.2f x dmeval -d 1, %.2f x dmeval of as many numbers)\n", $2, $1, $3 / 1e6, $1 / $4, $1 / $5 }'
done
t=$(best bin/dmmesh -e 0.0001 "$tmp/pot.dm")
v=$(bin/dmmesh -e 0.0001 "$tmp/pot.dm" | grep -c '^v ')
echo "$t $v" | awk '{ printf "dmmesh -e 0.0001, pot: %.3f s, %d vertices\n", $1, $2 }'
