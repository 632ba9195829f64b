# What the benchmark scripts share (sourced, not run): the clock and the
# best of 3 wall-clock runs.
now() { date +%s.%N; }
# best [-o FILE] CMD...: the least of 3 wall-clock runs of CMD, in
# seconds, its output to FILE (default /dev/null).
best() {
	out=/dev/null
	if [ "$1" = -o ]; then out=$2; shift 2; fi
	b=""
	for r in 1 2 3; do
		t0=$(now); "$@" > "$out"; t1=$(now)
		b=$(echo "$t0 $t1 $b" | awk '{ d = $2 - $1; if ($3 != "" && $3 < d) d = $3; printf "%.4f", d }')
	done
	echo "$b"
}
# cpu CMD...: the CPU seconds (user + system) of one run of CMD, output to
# /dev/null; on a shared machine steadier than wall time.  To the
# microsecond (tests/bench/cputime.c, built at the first call), where
# time(1)'s hundredths are a tenth of a 0.1 s run.
cpu() {
	[ -x "${tmp:-/tmp}/.cputime.$$" ] ||
	    cc -O2 -o "${tmp:-/tmp}/.cputime.$$" tests/bench/cputime.c
	"${tmp:-/tmp}/.cputime.$$" "$@"
}
# median: the median of the numbers on standard input, one a line.
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
