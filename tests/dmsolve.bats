#!/usr/bin/env bats
# dmsolve end to end (B-spline curves).  Each constraint is checked on the
# output with dmeval at its parameter against the target asked for; the
# other truths are closed forms (the straight segment of a degree-1
# curve, a beam's symmetric sag) and the input itself (rest mode with
# nothing to do).  Each bad or under-determined input: exit 1, one stderr
# line naming file and line, nothing on stdout.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
	data_object ex1-curve.dm > "$T/curve.dm"
	# a straight cubic beam along x, 9 control points
	straight_curve 9 beam > "$T/beam.dm"
}

@test "example 1: the five point constraints hold (penalty to 1e-7, exact to 1e-12)" {
	"$BIN/dmsolve" "$D/ex1" > "$T/pen.dm"
	[ "$(grep -c '^point ' "$T/pen.dm")" -eq 5 ]
	constraint_check "$T/pen.dm" 1e-7
	"$BIN/dmsolve" -x "$D/ex1" > "$T/ex.dm"
	constraint_check "$T/ex.dm" 1e-13
	# the penalty curve is near the exact one
	paste "$T/pen.dm" "$T/ex.dm" | awk '$1 == "cp" { for (k = 2; k <= 4; k++) print $k - $(k + 4) }' |
	    max_within '$1' 1e-6
}

@test "penalty -k: the larger the penalty, the nearer the exact solution" {
	"$BIN/dmsolve" -x "$D/ex1" | grep '^cp' > "$T/exact"
	prev=1e9
	for k in 1e3 1e5 1e7 1e9; do
		"$BIN/dmsolve" -k "$k" "$D/ex1" | grep '^cp' > "$T/pen"
		d=$(paste "$T/pen" "$T/exact" | awk '{ for (k = 2; k <= 4; k++) { e = $k - $(k + 4); if (e < 0) e = -e; if (e > m) m = e } } END { printf "%.3g", m }')
		echo "k=$k: $d"
		awk -v d="$d" -v p="$prev" 'BEGIN { exit !(d < p / 10) }'
		prev=$d
	done
}

@test "tangent, deriv 2, pin and drag constraints hold in 3D" {
	# the input's point at 0.6, where pin must hold it
	pin=$("$BIN/dmeval" -t 0.6 "$T/curve.dm")
	# the parameter of the input's point nearest (5, 3.5, 0)
	tdrag=$("$BIN/dmeval" -p 5,3.5,0 "$T/curve.dm" | awk '{ print $1 }')
	cat >> "$T/curve.dm" <<-'EOF'
	point 0 0 0 0
	tangent 0 3 9 0
	deriv 2 0.3 10 -40 0
	pin 0.6
	drag 5 3.5 0 5 5 1
	point 1 8 0 0
	EOF
	"$BIN/dmsolve" -x "$T/curve.dm" > "$T/out.dm"
	constraint_check "$T/out.dm" 1e-11
	# resolved records: tangent as deriv 1, pin at the input's point,
	# the drag at the inverted parameter
	grep -qx 'deriv 1 0 3 9 0' "$T/out.dm"
	grep -qx 'deriv 2 0.3 10 -40 0' "$T/out.dm"
	grep -qx "point 0.6 $pin" "$T/out.dm"
	grep -qx "point $tdrag 5 5 1" "$T/out.dm"
}

@test "degree 1, stretching only, two end constraints: the straight segment" {
	cat > "$T/deg1.dm" <<-'EOF'
	curve
	degree 1
	knots 0 0 0.1 0.5 0.6 1 1
	cp 0 0 0
	cp 3 1 0
	cp -2 5 1
	cp 4 4 4
	cp 1 1 1
	end
	point 0 1 2 3
	point 1 5 -2 7
	EOF
	"$BIN/dmsolve" -x -a 2 -b 0 "$T/deg1.dm" > "$T/out.dm"
	# P_i = (1, 2, 3) + t_i (4, -4, 4) at t_i = U_(i+1) = 0 0.1 0.5 0.6 1
	grep '^cp' "$T/out.dm" | awk 'BEGIN { split("0 0.1 0.5 0.6 1", t, " ") }
	    { s = t[NR]; print $2 - (1 + 4 * s); print $3 - (2 - 4 * s); print $4 - (3 + 4 * s) }' |
	    max_within '$1' 1e-14
}

@test "rest mode with no constraints returns the input exactly" {
	"$BIN/dmsolve" -r "$D/ex1-curve.dm" | grep '^cp' > "$T/out"
	grep '^cp' "$D/ex1-curve.dm" | diff - "$T/out"
	"$BIN/dmsolve" -r -g 5 "$D/ex1-curve.dm" | grep '^cp' | diff - "$T/out"
}

@test "rest mode: a drag moves its point; the elastic foundation keeps the rest in place" {
	{ straight_curve 30 line; echo 'drag 0.5 0 0 0.5 0.1 0'; } > "$T/line.dm"
	"$BIN/dmsolve" -x -r -g 1e6 "$T/line.dm" > "$T/g.dm"
	constraint_check "$T/g.dm" 1e-12
	# far from the drag (t < 0.2) the curve has not moved: 1e-4 of the drag
	"$BIN/dmeval" -n 11 "$T/g.dm" | head -n 2 | max_within '$2' 1e-5
	# without the foundation the drag moves the whole curve (rest mode, alpha > 0:
	# one point constraint fixes only the displacement's constant)
	"$BIN/dmsolve" -x -r "$T/line.dm" | "$BIN/dmeval" -n 11 | head -n 1 | awk '{ exit !($2 > 0.09) }'
}

@test "a force bends a beam held at its ends: down, symmetric, deepest in the middle" {
	printf 'point 0 0 0 0\npoint 1 1 0 0\nforce 0.5 0 -1 0\n' >> "$T/beam.dm"
	"$BIN/dmsolve" -x -a 0 -b 1 "$T/beam.dm" > "$T/out.dm"
	grep -qx 'force 0.5 0 -1 0' "$T/out.dm"
	"$BIN/dmeval" -n 21 "$T/out.dm" > "$T/pts"
	awk '{ y[NR] = $2; x[NR] = $1 } END {
		ok = y[11] < 0
		for (i = 1; i <= 10; i++) {
			if (y[i] - y[22 - i] > 1e-12 || y[22 - i] - y[i] > 1e-12) ok = 0
			if (x[i] + x[22 - i] - 1 > 1e-12 || 1 - x[i] - x[22 - i] > 1e-12) ok = 0
			# the held ends are at 0 to rounding, either side of it
			if (y[i] < y[11] || y[i] > 1e-12) ok = 0
		}
		exit !ok }' "$T/pts"
}

@test "-c FILE applies to every curve; a curve's own records only to it" {
	cat "$T/curve.dm" > "$T/two.dm"
	echo 'point 0.5 4 5 0' >> "$T/two.dm"
	sed 's/^curve ex1/curve other/' "$T/curve.dm" >> "$T/two.dm"
	printf 'point 0 0 0 0\npoint 1 8 0 0\n' > "$T/ends.dm"
	"$BIN/dmsolve" -x -c "$T/ends.dm" "$T/two.dm" > "$T/out.dm"
	[ "$(grep -c '^curve' "$T/out.dm")" -eq 2 ]
	# one file per curve, each with the records that follow it
	awk -v p="$T/part" '/^curve/ { n++ } n { print > (p n) }' "$T/out.dm"
	[ "$(grep -c '^point' "$T/part1")" -eq 3 ]
	[ "$(grep -c '^point' "$T/part2")" -eq 2 ]
	constraint_check "$T/part1" 1e-12
	constraint_check "$T/part2" 1e-12
}

@test "-v reports each constraint's residual and the energies on stderr" {
	run --separate-stderr "$BIN/dmsolve" -v -x "$D/ex1"
	[ "$status" -eq 0 ]
	[ "$(echo "$stderr" | grep -c 'residual')" -eq 5 ]
	echo "$stderr" | grep -q 'energy before .* after'
	echo "$output" | "$BIN/dmeval" -n 2 > /dev/null
}

@test "a stiffness block that does not match is an error" {
	# the middle point makes stretching and bending pull against each other
	printf 'point 0 0 0 0\npoint 0.5 4 4 0\npoint 1 8 0 0\n' >> "$T/curve.dm"
	"$BIN/dmstiff" -a 2 "$T/curve.dm" > "$T/k.dm"
	line=$(grep -n '^stiffness' "$T/k.dm" | cut -d: -f1)
	expect_bad_input "dmsolve: $T/k.dm:$line: " "alpha" "$BIN/dmsolve" -a 1 "$T/k.dm"
	# the block's own alpha is used when -a is not given: the curve of
	# -a 2, not that of the default alpha 1
	"$BIN/dmsolve" "$T/k.dm" | grep '^cp' > "$T/block.cp"
	"$BIN/dmsolve" -a 2 "$T/curve.dm" | grep '^cp' > "$T/a2.cp"
	"$BIN/dmsolve" "$T/curve.dm" | grep '^cp' > "$T/a1.cp"
	paste "$T/a2.cp" "$T/block.cp" | awk '{ for (k = 2; k <= 4; k++) print $k - $(k + 4) }' |
	    max_within '$1' 1e-12
	paste "$T/a1.cp" "$T/block.cp" | awk '{ for (k = 2; k <= 4; k++) print $k - $(k + 4) }' |
	    awk '{ e = $1 < 0 ? -$1 : $1; if (e > m) m = e } END { exit !(m > 1e-3) }'
	# a block for another curve (the reader checks its size)
	straight_curve 7 > "$T/seven.dm"
	sed -n '/^stiffness/,/^end/p' "$T/k.dm" > "$T/block"
	{ cat "$T/seven.dm" "$T/block"; echo 'point 0 0 0 0'; echo 'point 1 1 0 0'; } > "$T/wrong.dm"
	line=$(grep -n '^band' "$T/wrong.dm" | cut -d: -f1)
	expect_bad_input "dmsolve: $T/wrong.dm:$line: " "7 control points" "$BIN/dmsolve" "$T/wrong.dm"
}

@test "under-determined systems are refused with what is missing" {
	expect_bad_input "dmsolve: $T/curve.dm:1: " "no constraint" "$BIN/dmsolve" "$T/curve.dm"
	cp "$T/curve.dm" "$T/one.dm"
	echo 'point 0.5 4 4 0' >> "$T/one.dm"
	expect_bad_input "dmsolve: $T/one.dm:1: " "two point constraints" "$BIN/dmsolve" -a 0 -b 1 "$T/one.dm"
	cp "$T/curve.dm" "$T/tan.dm"
	echo 'tangent 0.5 1 0 0' >> "$T/tan.dm"
	expect_bad_input "dmsolve: $T/tan.dm:11: " "point, pin or drag" "$BIN/dmsolve" "$T/tan.dm"
	# rest mode: forces alone move the curve without bound
	cp "$T/curve.dm" "$T/force.dm"
	echo 'force 0.5 0 1 0' >> "$T/force.dm"
	expect_bad_input "dmsolve: $T/force.dm:11: " "-g" "$BIN/dmsolve" -r "$T/force.dm"
	"$BIN/dmsolve" -r -g 1 "$T/force.dm" > /dev/null
}

@test "exact constraints that conflict are refused, naming both lines" {
	printf 'point 0 0 0 0\npoint 0.5 4 4 0\npoint 0.5 4 5 0\n' >> "$T/curve.dm"
	expect_bad_input "dmsolve: $T/curve.dm:13: " "line 12" "$BIN/dmsolve" -x "$T/curve.dm"
	# the penalty method takes them: a least-squares compromise
	"$BIN/dmsolve" "$T/curve.dm" > /dev/null
}

@test "a system beyond double precision is refused, not answered with noise" {
	{ straight_curve 100000 big; printf 'point 0 0 0 0\npoint 1 1 0 0\npoint 0.5 0.5 1 0\n'; } > "$T/big.dm"
	expect_bad_input "dmsolve: $T/big.dm:1: " "cannot be solved accurately: condition estimate ~1e" \
	    "$BIN/dmsolve" -b 1 "$T/big.dm"
	# stretching alone is well within double precision at this size
	"$BIN/dmsolve" -a 1 -b 0 "$T/big.dm" > "$T/ok.dm"
	constraint_check "$T/ok.dm" 1e-6
}

@test "bad constraints and options" {
	cp "$T/curve.dm" "$T/d4.dm"
	echo 'deriv 4 0.5 0 0 0' >> "$T/d4.dm"
	expect_bad_input "dmsolve: $T/d4.dm:11: " "degree 3" "$BIN/dmsolve" "$T/d4.dm"
	cp "$T/curve.dm" "$T/dom.dm"
	echo 'point 1.5 0 0 0' >> "$T/dom.dm"
	expect_bad_input "dmsolve: $T/dom.dm:11: " "domain" "$BIN/dmsolve" "$T/dom.dm"
	printf 'point 0.5 1 1 0\n' > "$T/c.dm"
	expect_bad_input "dmsolve: $T/curve.dm:1: " "not rational" "$BIN/dmsolve" -W 1=2 -c "$T/c.dm" "$T/curve.dm"
	expect_bad_input "dmsolve: $T/curve.dm:1: " "1 constraint" "$BIN/dmsolve" -W 2=2 -c "$T/c.dm" "$T/curve.dm"
	expect_bad_input "dmsolve: $T/curve.dm:1: " "-c file" "$BIN/dmsolve" -c "$T/curve.dm" "$T/curve.dm"
	expect_usage "$BIN/dmsolve" -g 1 "$D/ex1"
	expect_usage "$BIN/dmsolve" -k 0 "$D/ex1"
	expect_usage "$BIN/dmsolve" -a 0 -b 0 "$D/ex1"
	expect_usage "$BIN/dmsolve" -W 3 "$D/ex1"
	expect_usage "$BIN/dmsolve" -W 0=1 "$D/ex1"
	expect_usage "$BIN/dmsolve" -W 1=-1 "$D/ex1"
	run "$BIN/dmsolve" -h
	[ "$status" -eq 0 ] && [[ $output == "usage: dmsolve "* ]]
}

@test "a failure in the second curve writes nothing; -o keeps the old file" {
	{ cat "$D/ex1"; cat "$T/curve.dm"; } > "$T/two.dm"
	echo old > "$T/out.dm"
	line=$(grep -n '^curve' "$T/two.dm" | sed -n 2p | cut -d: -f1)
	expect_bad_input "dmsolve: $T/two.dm:$line: " "no constraint" "$BIN/dmsolve" -o "$T/out.dm" "$T/two.dm"
	[ "$(cat "$T/out.dm")" = old ]
	run "$BIN/dmsolve" -o "$T/out.dm" "$D/ex1"
	[ "$status" -eq 0 ]
	[ -z "$output" ]
	constraint_check "$T/out.dm" 1e-7
}

@test "example 3: the drag pipeline runs and every drag holds on the final curve" {
	run env BIN="$BIN" sh "$D/ex3.sh" "$T/ex3"
	[ "$status" -eq 0 ]
	[ "$output" = "$T/ex3/ex3.dat" ]
	n=$(grep -c '^drag' "$D/ex3-drags")
	last=$(printf '%s/step-%02d.dm' "$T/ex3" "$n")
	# two pins and every drag, resolved to points at their parameters
	[ "$(grep -c '^point' "$last")" -eq $((n + 2)) ]
	constraint_check "$last" 1e-7
	[ "$(wc -l < "$T/ex3/ex3.dat")" -eq 400 ]
}

@test "examples 2 and 3: the scripts run from any directory with the tools on PATH, and a failure leaves DIR as it was" {
	mkdir "$T/elsewhere" && cd "$T/elsewhere"
	PATH="$BIN:$PATH" sh "$D/ex3.sh" > out
	[ "$(cat out)" = ex3/ex3.dat ]
	[ "$(ls -A ex3 | wc -l)" -eq $(($(grep -c '^drag' "$D/ex3-drags") + 2)) ]
	PATH="$BIN:$PATH" sh "$D/ex2-sweep.sh" sweep > out
	[ "$(wc -l < out)" -eq 11 ]
	[ "$(ls -A sweep | wc -l)" -eq 11 ]
	# a tool that fails: nothing new in the directory, no temporary left
	mkdir fake && printf '#!/bin/sh\necho "dmsolve: broken" >&2; exit 1\n' > fake/dmsolve && chmod +x fake/dmsolve
	run env BIN="$T/elsewhere/fake" sh "$D/ex3.sh" failed
	[ "$status" -ne 0 ]
	[ -z "$(ls -A failed)" ]
	run env BIN="$T/elsewhere/fake" sh "$D/ex2-sweep.sh" sweep
	[ "$status" -ne 0 ]
	[ "$(ls -A sweep | wc -l)" -eq 11 ]
}

@test "knots spanning 3e307: the condition estimate overflows a double, said as such (no int overflow)" {
	sed 's/^knots .*/knots 0 0 0 0 1e307 2e307 3e307 3e307 3e307 3e307/;
	    s/^point 0.25 /point 1e307 /; s/^point 0.5 /point 1.5e307 /;
	    s/^point 0.75 /point 2e307 /; s/^point 1 /point 3e307 /' "$T/curve.dm" > "$T/far.dm"
	cat >> "$T/far.dm" <<-'EOF2'
	point 0 0 0 0
	point 1e307 1.5 2.5 0
	point 3e307 8 0 0
	EOF2
	expect_bad_input "dmsolve: $T/far.dm:1: " "the condition estimate overflows a double; the knots span 3e+307" \
	    "$BIN/dmsolve" -x "$T/far.dm"
	[[ "$stderr" != *-2147483648* ]]
}

@test "a condition beyond double precision from bending names what works, and each does" {
	{ straight_curve 100000 big; printf 'point 0 0 0 0\npoint 1 1 0 0\npoint 0.5 0.5 1 0\n'; } > "$T/big.dm"
	expect_bad_input "dmsolve: $T/big.dm:1: " "bending grows it as n^4 (n = 100000), whatever -k or -x: use fewer control points, -b far below -a (or -b 0), or rest mode on a stiff foundation (-r -g 1e+08)" \
	    "$BIN/dmsolve" -b 1 "$T/big.dm"
	# what it said is no help fails as well; what it advises solves
	run_failing 1 "$BIN/dmsolve" -x -b 1 "$T/big.dm"
	"$BIN/dmsolve" -b 0 "$T/big.dm" > /dev/null
	"$BIN/dmsolve" -a 1 -b 1e-8 "$T/big.dm" > /dev/null
	"$BIN/dmsolve" -b 1 -r -g 1e+08 "$T/big.dm" > /dev/null
	{ straight_curve 5000 small; printf 'point 0 0 0 0\npoint 1 1 0 0\npoint 0.5 0.5 1 0\n'; } > "$T/small.dm"
	"$BIN/dmsolve" -b 1 "$T/small.dm" > /dev/null
}

@test "coordinates near 1e300 solve in penalty mode: the problem at 1 times 1e300, and -x" {
	awk '$1 == "point" { printf "point %s %.17g %.17g %s\n", $2, $3 * 1e300, $4 * 1e300, $5; next }
	    $1 == "cp" { printf "cp %.17g %.17g %s\n", $2 * 1e300, $3 * 1e300, $4; next } { print }' \
	    "$D/ex1" > "$T/huge.dm"
	"$BIN/dmsolve" "$T/huge.dm" | grep '^cp' > "$T/pen"
	"$BIN/dmsolve" -x "$T/huge.dm" | grep '^cp' > "$T/ex"
	"$BIN/dmsolve" "$D/ex1" | grep '^cp' > "$T/one"
	# relative to the curve's size, 8e300: the penalty's own accuracy
	paste "$T/pen" "$T/one" | awk '{ for (k = 2; k <= 3; k++) print ($k - $(k + 4) * 1e300) / 8e300 }' |
	    max_within '$1' 1e-6
	paste "$T/pen" "$T/ex" | awk '{ for (k = 2; k <= 3; k++) print ($k - $(k + 4)) / 8e300 }' |
	    max_within '$1' 1e-6
	# rest mode too
	"$BIN/dmsolve" -r "$T/huge.dm" | grep '^cp' > "$T/rpen"
	"$BIN/dmsolve" -r "$D/ex1" | grep '^cp' > "$T/rone"
	paste "$T/rpen" "$T/rone" | awk '{ for (k = 2; k <= 3; k++) print ($k - $(k + 4) * 1e300) / 8e300 }' |
	    max_within '$1' 1e-6
}

@test "knots spanning 1e-100: the default penalty overflows, said as such; -x solves" {
	awk '$1 == "knots" { printf "knots"; for (i = 2; i <= NF; i++) printf " %.17g", $i * 1e-100; print ""; next }
	    $1 == "point" { printf "point %.17g %s %s %s\n", $2 * 1e-100, $3, $4, $5; next } { print }' \
	    "$D/ex1" > "$T/tiny.dm"
	expect_bad_input "dmsolve: $T/tiny.dm:" "the default penalty, 1e+08 times the stiffness (mean diagonal 4.62" \
	    "$BIN/dmsolve" "$T/tiny.dm"
	stderr_has "" "overflows a double; use exact mode (-x), or rescale the knots"
	[[ "$stderr" != *"penalty inf"* ]]
	"$BIN/dmsolve" -x "$T/tiny.dm" > "$T/out.dm"
}
