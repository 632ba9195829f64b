#!/bin/sh
# The writers' bytes per second of output against dmeval's (-n 10^6 on a
# cubic of 1,000 control points): dmdxf (3DFACEs of the revolved pot of
# make demo at -n 200,200, and a curve to a chord height of 1e-6), dmiges
# and dmstep (a net of 250,000 control points), dmmesh OBJ and ASCII STL
# (the pot at -n 500,500).  CPU seconds (user + system), the median of 5
# runs taken in turn, tool after tool (the machine may be shared); the
# target is a ratio of at least 0.8.
set -e
cd "$(dirname "$0")/../.."
. tests/bench/common.sh
tmp=${TMPDIR:-/tmp}/dm-bench-bytes.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
R=${DM_BENCH_REPEATS:-5}
awk 'BEGIN { n = 1000; print "curve bench"; print "degree 3";
	for (i = 0; i < n; i++) printf "cp %.17g %.17g %.17g\n", i / 10, sin(i / 7), cos(i / 13);
	print "end" }' > "$tmp/curve.dm"
awk 'BEGIN { for (k = 0; k < 500; k++) { print "curve"; print "degree 3"
	for (i = 0; i < 500; i++) printf "cp %.6f %.6f %d\n", i / 10, sin(i / 7 + k / 50), k
	print "end" } }' | bin/dmloft > "$tmp/net.dm"
bin/dmsolve data/ex4 2>/dev/null | bin/dmrevolve -a y > "$tmp/pot.dm"
set -- "dmeval -n 1000000 $tmp/curve.dm" \
	"dmdxf -f -n 200,200 $tmp/pot.dm" \
	"dmdxf -e 1e-6 $tmp/curve.dm" \
	"dmiges $tmp/net.dm" \
	"dmstep $tmp/net.dm" \
	"dmmesh -F obj -n 500,500 $tmp/pot.dm" \
	"dmmesh -F stl -n 500,500 $tmp/pot.dm"
i=0
for c in "$@"; do
	i=$((i + 1))
	bin/$c | wc -c > "$tmp/bytes.$i"
	: > "$tmp/cpu.$i"
done
for r in $(seq $R); do
	i=0
	for c in "$@"; do
		i=$((i + 1))
		cpu bin/$c >> "$tmp/cpu.$i"
	done
done
i=0
for c in "$@"; do
	i=$((i + 1))
	b=$(cat "$tmp/bytes.$i")
	t=$(median < "$tmp/cpu.$i")
	[ $i = 1 ] && base=$(echo "$b $t" | awk '{ print $1 / $2 }')
	echo "$b $t $base $c" | awk '{ r = $1 / $2
		c = $4; for (k = 5; k <= NF; k++) c = c " " $k; sub(/ [^ ]*\/dm-bench-bytes[^ ]*\//, " ", c)
		printf "%-32s %7.1f MB %7.3f s CPU %6.0f MB/s %5.2f x dmeval\n", c, $1 / 1e6, $2, r / 1e6, r / $3 }'
done
