#!/bin/sh
# Number I/O (issue 8): "dmeval -n 1000000" on a cubic curve of 1,000
# control points, whole process, output to /dev/null, beside printf_eval,
# which does the same job with printf("%.17g"); then nanoseconds per
# number of num_format / num_parse beside snprintf / strtod (num_micro).
set -e
cd "$(dirname "$0")/../.."
tmp=${TMPDIR:-/tmp}/dm-bench-num.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
for p in printf_eval num_micro; do
	cc -std=c11 -O2 -D_POSIX_C_SOURCE=200809L -iquote src -o "$tmp/$p" \
	    tests/bench/$p.c build/libdm.a -lm
done
awk 'BEGIN { n = 1000; print "curve bench"; print "degree 3";
	for (i = 0; i < n; i++)
		printf "cp %.17g %.17g %.17g\n", i / 10, sin(i / 7), cos(i / 13);
	print "end" }' > "$tmp/curve.dm"

# The same job: both print the same doubles (awk compares them as numbers).
bin/dmeval -n 10000 "$tmp/curve.dm" > "$tmp/a"
"$tmp/printf_eval" 10000 "$tmp/curve.dm" > "$tmp/b"
paste -d ' ' "$tmp/a" "$tmp/b" | awk 'NF != 6 || $1 != $4 || $2 != $5 || $3 != $6 {
	print "num.sh: dmeval and printf_eval differ at line " NR; exit 1 }'

# Best of 5 runs of "$@" by CPU time (user + system: what the process
# itself spends, less disturbed by other load than wall time); prints
# "cpu wall" in seconds.
best() {
	b=""
	for r in 1 2 3 4 5; do
		/usr/bin/time -f "%U %S %e" -o "$tmp/time" "$@" > /dev/null
		b=$(awk -v b="$b" '{ c = $1 + $2; if (b != "") { split(b, o, " ");
		    if (o[1] <= c) { print b; exit } } printf "%.3f %.3f\n", c, $3 }' "$tmp/time")
	done
	echo "$b"
}
N=1000000
t_dm=$(best bin/dmeval -n $N "$tmp/curve.dm")
t_pf=$(best "$tmp/printf_eval" $N "$tmp/curve.dm")
echo "$t_dm $t_pf $N" | awk '{
	printf "dmeval -n %d, cubic, 1000 control points, to /dev/null: %.3f s CPU (%.3f s wall)\n", $5, $1, $2
	printf "  printf(\"%%.17g\") version (printf_eval): %.3f s CPU (%.3f s wall)\n", $3, $4
	printf "  dmeval %.1fx faster by CPU time, %.1fx by wall time (target 3x)\n", $3 / $1, $4 / $2 }'
"$tmp/num_micro"
