#!/bin/sh
# dmreduce -e on curves of 10^3, 10^4 and 10^5 control points and on
# surfaces of 100 x 100, 316 x 316 and 1000 x 1000, whole process, best of
# 3, with the exponent of the cost in the size between each size and the
# next (1 is linear); -n 50% on the largest; peak memory (time(1)).  The
# curve is a slow wave with a small fast one on it, the surface the loft
# of 1000 such waves, so the tolerance keeps a fraction of the points.
set -e
cd "$(dirname "$0")/../.."
. tests/bench/common.sh
tmp=${TMPDIR:-/tmp}/dm-bench-reduce.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
curve() {
	awk -v N="$1" 'BEGIN { print "curve"; print "degree 3"
		for (i = 0; i < N; i++) printf "cp %.6f %.6f 0\n", i / 10, sin(i / 7) + 0.01 * sin(i * 1.3)
		print "end" }'
}
sections() {
	awk -v K="$1" -v N="$2" 'BEGIN { for (k = 0; k < K; k++) { print "curve"; print "degree 3"
		for (i = 0; i < N; i++) printf "cp %.6f %.6f %d\n", i / 10, sin(i / 7 + k / 50), k
		print "end" } }'
}
# rate LABEL SIZE SECONDS: a line, and the exponent against the last size
last_n="" last_t=""
rate() {
	echo "$1 $2 $3 $last_n $last_t" | awk '{ printf "dmreduce -e 0.01, %s of %d control points: %.3f s", $1, $2, $3
		if ($4 != "") printf ", exponent %.2f", log($3 / $5) / log($2 / $4); printf "\n" }'
	last_n=$2 last_t=$3
}
for n in 1000 10000 100000; do
	curve $n > "$tmp/c.dm"
	rate curve $n "$(best bin/dmreduce -e 0.01 "$tmp/c.dm")"
done
last_n="" last_t=""
for k in 100 316 1000; do
	sections $k $k | bin/dmloft > "$tmp/s.dm"
	rate surface $((k * k)) "$(best bin/dmreduce -e 0.01 "$tmp/s.dm")"
done
t=$(best bin/dmreduce -n 50% "$tmp/s.dm")
te=$(best bin/dmeval -n 1000 "$tmp/s.dm")
echo "$t $te" | awk '{ printf "dmreduce -n 50%%, 1000 x 1000: %.3f s (dmeval -n 1000 on it: %.3f s)\n", $1, $2 }'
if [ -x /usr/bin/time ]; then
	/usr/bin/time -f "%e %M" -o "$tmp/time" bin/dmreduce -e 0.01 "$tmp/s.dm" > /dev/null
	awk '{ printf "dmreduce -e 0.01, 1000 x 1000: peak %.0f MiB (%.0f bytes a control point)\n", $2 / 1024, $2 * 1024 / 1e6 }' "$tmp/time"
fi
