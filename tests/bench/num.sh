#!/bin/sh
# Number I/O: "dmeval -n 1000000" on a cubic curve of 1,000
# control points, whole process, output to /dev/null, beside printf_eval,
# which does the same job with printf("%.17g"), and beside dmeval linked
# with num_libc.c (printf and strtod behind num.h); dmsolve on 10^6
# control points, its read and write phases (DM_TIMING) with src/lib/base/num.c
# and with num_libc.c; nanoseconds per number of num_format / num_parse
# beside snprintf / strtod (num_micro).
set -e
cd "$(dirname "$0")/../.."
tmp=${TMPDIR:-/tmp}/dm-bench-num.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
CC="cc -std=c11 -O2 $(make -s print-toolcpp)"
for p in printf_eval num_micro; do
	$CC -o "$tmp/$p" tests/bench/$p.c build/libdm.a -lm
done
# the tools with libc number I/O: num_libc.o comes before the library, so
# the library's num.o is never linked
$CC -c -o "$tmp/num_libc.o" tests/bench/num_libc.c
for t in dmeval dmsolve; do
	$CC -o "$tmp/${t}_libc" src/$t.c "$tmp/num_libc.o" build/cli.o build/libdm.a -lm
done
awk 'BEGIN { n = 1000; print "curve bench"; print "degree 3";
	for (i = 0; i < n; i++)
		printf "cp %.17g %.17g %.17g\n", i / 10, sin(i / 7), cos(i / 13);
	print "end" }' > "$tmp/curve.dm"

# The same job: both print the same doubles (awk compares them as numbers).
bin/dmeval -n 10000 "$tmp/curve.dm" > "$tmp/a"
"$tmp/printf_eval" 10000 "$tmp/curve.dm" > "$tmp/b"
paste -d ' ' "$tmp/a" "$tmp/b" | awk 'NF != 6 || $1 + 0 != $4 + 0 || $2 + 0 != $5 + 0 || $3 + 0 != $6 + 0 {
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
t_lc=$(best "$tmp/dmeval_libc" -n $N "$tmp/curve.dm")
echo "$t_dm $t_pf $t_lc $N" | awk '{
	printf "dmeval -n %d, cubic, 1000 control points, to /dev/null: %.3f s CPU (%.3f s wall)\n", $7, $1, $2
	printf "  printf(\"%%.17g\") version (printf_eval): %.3f s CPU (%.3f s wall)\n", $3, $4
	printf "  dmeval with printf/strtod number I/O (num_libc.c): %.3f s CPU (%.3f s wall)\n", $5, $6
	printf "  dmeval %.1fx faster than printf_eval by CPU time, %.1fx by wall time (target 3x)\n", $3 / $1, $4 / $2 }'

# dmsolve: the read and write phases with either number I/O (best of 3 by
# read + write CPU time)
awk -v n=$N 'BEGIN { print "dm 1"; print "curve bench"; print "degree 3"
	for (i = 0; i < n; i++)
		printf "cp %.17g %.17g %.17g\n", i / (n - 1), 0.1 * sin(6.283185307 * i / (n - 1)), 0
	print "end"
	for (k = 0; k < 10; k++) {
		t = k / 9
		printf "point %.6f %.6f %.6f 0\n", t, t, 0.2 * cos(3 * t)
	} }' > "$tmp/big.dm"
io() {	# io TOOL: "read_cpu solve_cpu write_cpu", best of 3 by read + write
	for r in 1 2 3; do
		DM_TIMING=1 "$1" -a 1 -b 0 "$tmp/big.dm" 2>&1 > /dev/null | awk '/timing/ {
			gsub(/[(),]/, " ")
			for (i = 1; i <= NF; i++) {
				if ($i == "read") r = $(i + 4)
				if ($i == "solve") s = $(i + 4)
				if ($i == "write") w = $(i + 4)
			}
			print r, s, w }'
	done | awk '{ print $1, $2, $3, $1 + $3 }' | sort -k 4 -n | head -1
}
s_dm=$(io bin/dmsolve)
s_lc=$(io "$tmp/dmsolve_libc")
echo "$s_dm $s_lc $N" | awk '{
	printf "dmsolve -a 1 -b 0, %d control points, CPU seconds read / solve / write:\n", $9
	printf "  num.c:       %.3f / %.3f / %.3f\n", $1, $2, $3
	printf "  num_libc.c:  %.3f / %.3f / %.3f\n", $5, $6, $7
	printf "  read %.1fx, write %.1fx, read + write %.1fx faster with src/lib/base/num.c (target 3x)\n",
	    $5 / $1, $7 / $3, ($5 + $7) / ($1 + $3) }'
"$tmp/num_micro"
