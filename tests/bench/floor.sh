#!/bin/sh
# dmeval against its floor: "dmeval [-d K] -n 10^6" whole process, output
# to /dev/null, beside the time eval_floor takes to print the same numbers
# with the same printer (src/lib/io/out.c) once computed.  Curves of 10,
# 1,000 and 10^5 control points, B-spline and NURBS, -d 0 and -d 2; the
# in-process evaluation per point (with the span hint, and with a binary
# search per point) from eval_floor too, and SISL's s1221 beside it when
# libsisl-dev is installed.  CPU seconds (user + system); the machine may
# be shared: runs are interleaved (dmeval, floor, dmeval, ...) and the
# medians of 5 reported.
set -e
cd "$(dirname "$0")/../.."
tmp=${TMPDIR:-/tmp}/dm-bench-floor.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
CC="cc -std=c11 -O2 $(make -s print-toolcpp)"
$CC -o "$tmp/eval_floor" tests/bench/eval_floor.c build/libdm.a -lm
sisl=""
if [ -e /usr/include/sisl.h ] && $CC -o "$tmp/sisl_eval" tests/bench/sisl_eval.c \
    build/libdm.a -lsisl -lm 2>/dev/null; then
	sisl=$tmp/sisl_eval
fi
R=${DM_BENCH_REPEATS:-5}
N=${DM_BENCH_N:-1000000}
. tests/bench/common.sh
curve() {	# curve N RATIONAL: a cubic of N control points
	awk -v n=$1 -v r=$2 'BEGIN { print "curve bench"; print "degree 3";
		for (i = 0; i < n; i++)
			if (r) printf "cp %.17g %.17g %.17g %.17g\n", i / 10, sin(i / 7), cos(i / 13), 1 + 0.5 * sin(i)
			else printf "cp %.17g %.17g %.17g\n", i / 10, sin(i / 7), cos(i / 13)
		print "end" }'
}
printf '%-22s %4s %9s %9s %6s %8s %8s %8s\n' curve -d "floor s" "dmeval s" ratio \
    "ns/pt" "search" "SISL"
for ncp in 10 1000 100000; do
	for rat in 0 1; do
		curve $ncp $rat > "$tmp/c.dm"
		for d in 0 2; do
			: > "$tmp/dm"; : > "$tmp/fl"; : > "$tmp/ns"; : > "$tmp/bs"; : > "$tmp/si"
			for r in $(seq $R); do
				cpu bin/dmeval -d $d -n $N "$tmp/c.dm" >> "$tmp/dm"
				"$tmp/eval_floor" $d $N "$tmp/c.dm" 2> "$tmp/f" > /dev/null
				awk '{ print $1 > "'"$tmp/ns"'"; print $2 > "'"$tmp/bs"'"; print $3 }' "$tmp/f" >> "$tmp/fl"
				cat "$tmp/ns" >> "$tmp/ns.all"; cat "$tmp/bs" >> "$tmp/bs.all"
				if [ -n "$sisl" ]; then
					"$sisl" $d $N "$tmp/c.dm" >> "$tmp/si"
				fi
			done
			fl=$(median < "$tmp/fl"); dm=$(median < "$tmp/dm")
			ns=$(median < "$tmp/ns.all"); bs=$(median < "$tmp/bs.all")
			rm -f "$tmp/ns.all" "$tmp/bs.all"
			si=-
			[ -s "$tmp/si" ] && si=$(median < "$tmp/si")
			name="$ncp cp $( [ $rat = 1 ] && echo NURBS || echo B-spline)"
			echo "$name $d $fl $dm $ns $bs $si" | awk '{
				printf "%-22s %4s %9.3f %9.3f %6.2f %8.1f %8.1f %8s\n",
				    $1 " " $2 " " $3, $4, $5, $6, $6 / $5, $7, $8, $9 }'
		done
	done
done
echo "ratio: dmeval's whole process over the floor (target at most 1.3);"
echo "ns/pt: in-process evaluation per point with the span hint; search: with"
echo "a binary search per point; SISL: s1221 per point with its knot hint."
