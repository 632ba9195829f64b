# Shared helpers for the tools' bats tests: load with "load bats-helpers".
#
# expect_bad_input PREFIX WORD CMD...: CMD fails as dm(5) says bad input
# must: exit status 1, nothing on standard output, and exactly one line on
# standard error that starts with PREFIX (e.g. "dmeval: /tmp/x.dm:3: ")
# and contains WORD (the problem's key word; "" for none).
expect_bad_input() {
	local prefix="$1" word="$2"
	shift 2
	run_failing 1 "$@" || return 1
	if [ "${#stderr_lines[@]}" -ne 1 ]; then
		echo "want one line on standard error, got ${#stderr_lines[@]}: $stderr" >&2
		return 1
	fi
	stderr_has "$prefix" "$word"
}

# expect_usage CMD...: exit status 2, nothing on standard output, and a
# "usage:" line on standard error.
expect_usage() {
	run_failing 2 "$@" && stderr_has "" "usage: "
}

# run_failing STATUS CMD...: run CMD, which must exit with STATUS and
# write nothing on standard output.
run_failing() {
	local want="$1"
	shift
	run --separate-stderr "$@"
	if [ "$status" -ne "$want" ]; then
		echo "exit status $status, want $want; stderr: $stderr" >&2
		return 1
	fi
	if [ -n "$output" ]; then
		echo "standard output not empty: $output" >&2
		return 1
	fi
}

# stderr_has PREFIX WORD: the last run's standard error starts with PREFIX
# and contains WORD, both taken literally.
stderr_has() {
	if [[ "$stderr" != "$1"* || "$stderr" != *"$2"* ]]; then
		echo "stderr '$stderr' does not start with '$1' and contain '$2'" >&2
		return 1
	fi
}

# max_within EXPR TOL: the largest |EXPR| (an awk expression over the
# fields) over the non-blank lines of standard input is at most TOL; prints
# that largest value, and fails when it is above TOL or no line was read.
max_within() {
	awk -v tol="$2" "NF { e = ($1); if (e < 0) e = -e; if (e > m) m = e; n++ }
	    END { printf \"max %.3g over %d lines\\n\", m, n; exit !(n > 0 && m <= tol + 0) }"
}
