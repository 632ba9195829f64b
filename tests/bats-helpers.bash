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

# data_object NAME: data/NAME without its comment lines and its "dm 1"
# header, so that its first line is the first object's record: the line
# numbers a test expects count from there, whatever data/ says about the
# file in its comments.
data_object() {
	grep -v -e '^#' -e '^dm 1$' "$BATS_TEST_DIRNAME/../data/$1"
}

# straight_curve N [NAME]: a cubic B-spline of N control points evenly
# spaced from (0, 0, 0) to (1, 0, 0) (a straight beam; default knots),
# named NAME when given.
straight_curve() {
	awk -v n="$1" -v name="$2" 'BEGIN { print (name == "" ? "curve" : "curve " name); print "degree 3"
		for (i = 0; i < n; i++) print "cp", i / (n - 1), 0, 0; print "end" }'
}

# constraint_check OUT TOL: each point/deriv record of OUT (dmsolve's
# output, one curve) holds on OUT's curve to TOL, evaluated in 3D by dmeval
# at the record's parameter.
constraint_check() {
	local out="$1" tol="$2" k t x y z
	grep -E '^(point|deriv) ' "$out" | while read -r kw a b c d e f; do
		if [ "$kw" = point ]; then k=0 t=$a x=$b y=$c z=$d
		else k=$a t=$b x=$c y=$d z=$e; fi
		"$BIN/dmeval" -d "$k" -t "$t" "$out" |
		    awk -v k="$k" -v x="$x" -v y="$y" -v z="$z" \
		    '{ c = 3 * k; print $(c + 1) - x; print $(c + 2) - y; print $(c + 3) - z }'
	done | max_within '$1' "$tol"
}

# numbers < dm: every token of the curves and surfaces, numbers as
# %.17g, one a line, without the knot records' keywords (writers split
# them differently): what a CAD round trip must give back
numbers() {
	awk '$1 == "curve" || $1 == "surface" { on = 1 } !on { next } $1 == "end" { on = 0 }
	    { for (i = 1; i <= NF; i++)
		if ($i ~ /^[-+.0-9]/) printf "%.17g\n", $i; else if ($i !~ /knots$/) print $i }'
}

# random SEED: random curves and surfaces, rational and not, clamped and
# unclamped knots, numbers of 17 digits
random() {
	awk -v seed="$1" 'function r() { return sprintf("%.17g", rand() * 20 - 10) }
	BEGIN { srand(seed)
	for (o = 0; o < 6; o++) {
		rat = o % 2; p = 1 + int(rand() * 5); n = p + 1 + int(rand() * 8)
		if (o < 4) {
			print "curve c" o; print "degree " p
			k = ""; u = 0
			if (o < 2) { for (i = 0; i <= p; i++) k = k " 0"
				for (i = 1; i < n - p; i++) k = k " " sprintf("%.17g", i / (n - p) + rand() / (4 * (n - p)))
				for (i = 0; i <= p; i++) k = k " 1" }
			else for (i = 0; i < n + p + 1; i++) { u += rand(); k = k " " sprintf("%.17g", u) }
			print "knots" k
			for (i = 0; i < n; i++) print "cp", r(), r(), r(), (rat ? sprintf("%.17g", 0.1 + rand() * 3) : "")
		} else {
			q = 1 + int(rand() * 3); m = q + 1 + int(rand() * 5)
			print "surface s" o; print "degree " p " " q; print "size " n " " m
			k = ""; u = 0
			for (i = 0; i < n + p + 1; i++) { u += rand(); k = k " " sprintf("%.17g", u) }
			print "uknots" k
			k = ""
			for (i = 0; i < m + q + 1; i++) k = k " " (i <= q ? 0 : i >= m ? 1 : sprintf("%.17g", (i - q) / (m - q)))
			print "vknots" k
			for (i = 0; i < n * m; i++) print "cp", r(), r(), r(), (rat ? sprintf("%.17g", 0.1 + rand() * 3) : "")
		}
		print "end"
	} }' | sed 's/ $//'
}
