#!/bin/sh
# dmiges and dmstep on a net of 10^6 control points (the loft of 1000
# sections of 1000 points), whole process, best of 3, against dmeval
# writing as many numbers: 1000 x 1333 points of it, 4 * 10^6 numbers, the
# net's x y z w.  The target is a ratio under 2: the writers' cost is the
# numbers' text.
set -e
cd "$(dirname "$0")/../.."
. tests/bench/common.sh
tmp=${TMPDIR:-/tmp}/dm-bench-cad.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
awk 'BEGIN { for (k = 0; k < 1000; k++) { print "curve"; print "degree 3"
	for (i = 0; i < 1000; i++) printf "cp %.6f %.6f %d\n", i / 10, sin(i / 7 + k / 50), k
	print "end" } }' | bin/dmloft > "$tmp/net.dm"
te=$(best bin/dmeval -n 1000,1333 "$tmp/net.dm")
echo "$te" | awk '{ printf "dmeval -n 1000,1333 (4 x 10^6 numbers): %.3f s\n", $1 }'
for t in dmiges dmstep; do
	tw=$(best bin/$t "$tmp/net.dm")
	echo "$t $tw $te" | awk '{ printf "%s, 10^6 control points: %.3f s (%.2f x dmeval)\n", $1, $2, $2 / $3 }'
done
