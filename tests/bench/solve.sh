#!/bin/sh
# dmsolve: whole-process time with 10 point constraints for cubic curves
# of 10^3 .. 10^6 control points (the time should grow linearly), the
# share spent reading and writing text (dmsolve's own DM_TIMING split, in
# processor seconds, which a busy machine disturbs less than wall time),
# and peak memory.  Stretching only (beta 0): with bending the system is
# beyond double precision from about 10^5 control points (condition ~ n^4),
# which the last case shows dmsolve refusing.
set -e
cd "$(dirname "$0")/../.."
tmp=${TMPDIR:-/tmp}/dm-bench-solve.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
gen() {	# gen N: a cubic wave of N control points and 10 point constraints
	awk -v n="$1" 'BEGIN {
		print "dm 1"; print "curve bench"; print "degree 3"
		for (i = 0; i < n; i++)
			printf "cp %.9f %.9f %.9f\n", i / (n - 1), 0.1 * sin(6.283185307 * i / (n - 1)), 0
		print "end"
		for (k = 0; k < 10; k++) {
			t = k / 9
			printf "point %.6f %.6f %.6f 0\n", t, t, 0.2 * cos(3 * t)
		}
	}' > "$tmp/c$1.dm"
}
now() { date +%s.%N; }
# Each case runs R times and every figure is the median of its runs: this
# machine's speed and its first touches of fresh memory vary from run to
# run by up to a third.
R=${R:-7}
printf '%-8s %-5s %9s %9s %9s %9s %7s %9s\n' n mode wall_s read_cpu solve_cpu write_cpu io_share peak_MiB
for n in 1000 10000 100000 1000000; do
	gen $n
	for mode in pen exact; do
		opt=""
		[ "$mode" = exact ] && opt=-x
		: > "$tmp/runs"
		r=0
		while [ $r -lt $R ]; do
			t0=$(now)
			DM_TIMING=1 bin/dmsolve $opt -a 1 -b 0 "$tmp/c$n.dm" 2> "$tmp/err" > /dev/null
			t1=$(now)
			awk -v t0="$t0" -v t1="$t1" '/timing/ {
				gsub(/[(),]/, " ")
				# read X s cpu R solve Y s cpu S write Z s cpu W peak memory M KiB
				for (i = 1; i <= NF; i++) {
					if ($i == "read") r = $(i + 4)
					if ($i == "solve") s = $(i + 4)
					if ($i == "write") w = $(i + 4)
					if ($i == "memory") m = $(i + 1)
				}
				print t1 - t0, r, s, w, m
			}' "$tmp/err" >> "$tmp/runs"
			r=$((r + 1))
		done
		for col in 1 2 3 4 5; do
			cut -d' ' -f$col "$tmp/runs" | sort -g | awk '{ v[NR] = $1 }
			    END { print v[int((NR + 1) / 2)] }'
		done | paste -s -d' ' - > "$tmp/med"
		read -r wall rd sv wr mem < "$tmp/med"
		awk -v n=$n -v mode=$mode -v wall="$wall" -v r="$rd" -v s="$sv" -v w="$wr" -v m="$mem" 'BEGIN {
			printf "%-8d %-5s %9.3f %9.3f %9.3f %9.3f %6.0f%% %9.1f\n", n, mode, wall, r, s, w,
			    100 * (r + w) / (r + s + w), m / 1024 }'
		[ $mode = pen ] && penwall=$wall
		if [ $n = 1000000 ] && [ $mode = exact ]; then
			awk -v e="$wall" -v p="$penwall" 'BEGIN {
				printf "exact over penalty at 10^6 (whole process, medians): %.2fx (goal 1.25x)\n", e / p }'
		fi
		if [ $n = 1000000 ] && [ $mode = pen ]; then
			awk '{ k += $3 < $2 + $4 } END {
				printf "target at 10^6 (penalty): solve below read + write in %d of %d runs; ", k, NR }' "$tmp/runs"
			awk -v r="$rd" -v s="$sv" -v w="$wr" 'BEGIN {
				printf "median solve %.3f s against %.3f s, %.0f%% of it\n", s, r + w, 100 * s / (r + w) }'
		fi
	done
done
# bending at 10^5: refused with the condition estimate, nothing written
if bin/dmsolve -a 1 -b 1 "$tmp/c100000.dm" > "$tmp/out" 2> "$tmp/err"; then
	echo "beta 1 at 10^5: solved (unexpected)"
else
	echo "beta 1 at 10^5: $(cat "$tmp/err") ($(wc -c < "$tmp/out") bytes written)"
fi
