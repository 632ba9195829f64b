#!/usr/bin/env bats
# dmeval end to end.  The numbers are checked in awk against closed forms:
# the unit circle (radius 1, C . C' = 0, cos and sin at known parameters,
# the closest point to (2, 0, 0)), the quadratic Bezier curve
# C(t) = (2t, 4t(1-t), 0) and the bilinear patch S(u, v) = (u, v, uv).
# Every bad input dm(5) names is one case: exit 1, one stderr line naming
# the real file and line, nothing on stdout.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	# the rational quadratic unit circle
	cp "$BATS_TEST_DIRNAME/../data/circle.dm" "$T/circle.dm"
	# C(t) = (1-t)^2 P0 + 2t(1-t) P1 + t^2 P2 = (2t, 4t(1-t), 0):
	# C' = (2, 4 - 8t, 0), C'' = (0, -8, 0), C''' = 0
	cat > "$T/bezier.dm" <<-'EOF'
	curve
	degree 2
	cp 0 0 0
	cp 1 2 0
	cp 2 0 0
	end
	EOF
	# S(u, v) = (u, v, uv): Su = (1, 0, v), Sv = (0, 1, u), Suv = (0, 0, 1)
	cat > "$T/patch.dm" <<-'EOF'
	surface patch
	degree 1 1
	size 2 2
	cp 0 0 0
	cp 0 1 0
	cp 1 0 0
	cp 1 1 1
	end
	EOF
}

# A curve file whose line 3 (or other) is the one given; the rest valid.
bad_curve() {
	printf '%s\n' "$@" > "$T/bad.dm"
}

@test "dmeval -h prints the usage and exits 0" {
	run --separate-stderr "$BIN/dmeval" -h
	[ "$status" -eq 0 ]
	[[ "$output$stderr" == *"usage: dmeval"* ]]
}

@test "dmeval: default 101 points, ends included, evenly spaced" {
	run --separate-stderr "$BIN/dmeval" -u "$T/circle.dm"
	[ "$status" -eq 0 ]
	[ "${#lines[@]}" -eq 101 ]
	[ "${lines[0]}" = "0 1 0 0" ]
	[ "${lines[100]}" = "1 1 0 0" ]
	# the parameter column is i/100 (to rounding of the lerp)
	"$BIN/dmeval" -u "$T/circle.dm" | awk '{ print $1 - (NR - 1) / 100 }' | max_within '$1' 1e-15
}

@test "dmeval -n 1 is the start of the domain; -n 2 its two ends" {
	run --separate-stderr "$BIN/dmeval" -n 1 -u "$T/bezier.dm"
	[ "$output" = "0 0 0 0" ]
	run --separate-stderr "$BIN/dmeval" -n 2 -u "$T/bezier.dm"
	[ "$output" = "$(printf '0 0 0 0\n1 2 0 0')" ]
	run --separate-stderr "$BIN/dmeval" -n 1,3 "$T/patch.dm"
	[ "$output" = "$(printf '0 0 0\n0 0.5 0\n0 1 0')" ]
}

@test "dmeval -n 5 -u: the circle at quarter turns" {
	run --separate-stderr "$BIN/dmeval" -n 5 -u "$T/circle.dm"
	[ "$status" -eq 0 ]
	[ "${#lines[@]}" -eq 5 ]
	# t, cos(2 pi t), sin(2 pi t), 0
	printf '%s\n' "${lines[@]}" |
	    max_within 'sqrt(($2 - cos(2 * 3.141592653589793 * $1))^2 + ($3 - sin(2 * 3.141592653589793 * $1))^2 + $4^2)' 1e-15
	[ "$(printf '%s\n' "${lines[@]}" | awk '{ print $1 }' | tr '\n' ' ')" = "0 0.25 0.5 0.75 1 " ]
}

@test "dmeval: the circle's radius is 1 to 1e-14 at 20001 points (awk)" {
	"$BIN/dmeval" -n 20001 "$T/circle.dm" | max_within 'sqrt($1^2 + $2^2 + $3^2) - 1' 1e-14
	[ "$("$BIN/dmeval" -n 20001 "$T/circle.dm" | wc -l)" -eq 20001 ]
}

@test "dmeval -u -n 9: the eighths of the circle's domain are at angles 2 pi t" {
	# the speed is not uniform, but each quarter arc's ends and middle
	# (t = k/8) are at 45 degree steps
	run --separate-stderr "$BIN/dmeval" -u -n 9 "$T/circle.dm"
	[ "${#lines[@]}" -eq 9 ]
	printf '%s\n' "${lines[@]}" |
	    max_within 'sqrt(($2 - cos(6.283185307179586 * $1))^2 + ($3 - sin(6.283185307179586 * $1))^2)' 1e-15
}

@test "dmeval -d 1: the circle's tangent is perpendicular to the radius" {
	run --separate-stderr "$BIN/dmeval" -d 1 -n 999 "$T/circle.dm"
	[ "$status" -eq 0 ]
	[ "$(printf '%s\n' "${lines[@]}" | awk '{ print NF }' | sort -u)" = 6 ]
	printf '%s\n' "${lines[@]}" | max_within '($1 * $4 + $2 * $5 + $3 * $6) / sqrt($4^2 + $5^2)' 1e-13
}

@test "dmeval -t T repeated: the circle at 1/8 and 3/8, in the given order" {
	run --separate-stderr "$BIN/dmeval" -t 0.375 -t 0.125 -u "$T/circle.dm"
	[ "$status" -eq 0 ]
	[ "${#lines[@]}" -eq 2 ]
	[[ "${lines[0]}" == "0.375 "* ]]
	[[ "${lines[1]}" == "0.125 "* ]]
	# (cos 3pi/4, sin 3pi/4) and (cos pi/4, sin pi/4)
	printf '%s\n' "${lines[@]}" | max_within 'sqrt(($2^2 - 0.5)^2 + ($3 - 0.7071067811865476)^2 + $4^2)' 1e-15
}

@test "dmeval -t -d 2 on the Bezier curve: C, C', C'' in closed form" {
	# at t = 1/4: C = (0.5, 0.75, 0), C' = (2, 2, 0), C'' = (0, -8, 0), exact in binary
	run --separate-stderr "$BIN/dmeval" -t 0.25 -d 2 "$T/bezier.dm"
	[ "$status" -eq 0 ]
	[ "$output" = "0.5 0.75 0 2 2 0 0 -8 0" ]
	run --separate-stderr "$BIN/dmeval" -t 0.75 -d 3 "$T/bezier.dm"
	[ "$output" = "1.5 0.75 0 2 -2 0 0 -8 0 0 0 0" ]
	"$BIN/dmeval" -n 77 -u -d 2 "$T/bezier.dm" |
	    max_within 'sqrt(($2 - 2 * $1)^2 + ($3 - 4 * $1 * (1 - $1))^2) + sqrt(($5 - 2)^2 + ($6 - 4 + 8 * $1)^2) + sqrt($8^2 + ($9 + 8)^2) + sqrt($4^2 + $7^2 + $10^2)' 1e-14
}

@test "dmeval -f FILE: parameters one per line, comments and blank lines, after -t" {
	printf '# params\n0.25\n\n0.5 # half\n0.75\n' > "$T/params"
	run --separate-stderr "$BIN/dmeval" -f "$T/params" "$T/bezier.dm"
	[ "$status" -eq 0 ]
	[ "${#lines[@]}" -eq 3 ]
	[ "${lines[0]}" = "0.5 0.75 0" ]
	[ "${lines[1]}" = "1 1 0" ]
	[ "${lines[2]}" = "1.5 0.75 0" ]
	run --separate-stderr "$BIN/dmeval" -t 0 -f "$T/params" -u "$T/bezier.dm"
	[ "${#lines[@]}" -eq 4 ]
	[ "${lines[0]}" = "0 0 0 0" ]
	[ "${lines[3]}" = "0.75 1.5 0.75 0" ]
}

@test "dmeval -n evaluates in blocks: the same bytes as the same parameters one at a time (-f)" {
	awk 'BEGIN { print "curve"; print "degree 3"
		printf "knots 0 0 0 0 0.5 1 1 1.25 2"; for (i = 1; i <= 12; i++) printf " %d", 2 + i
		print " 15 15 15"
		for (i = 0; i < 20; i++) printf "cp %.17g %.17g %.17g %.17g\n", i, sin(i), cos(3 * i), 1 + 0.5 * sin(i * i)
		print "end" }' > "$T/nurbs.dm"
	for f in "$T/nurbs.dm" "$T/circle.dm"; do
		for d in 0 1 2; do
			"$BIN/dmeval" -u -d $d -n 1000 "$f" > "$T/block"
			awk '{ print $1 }' "$T/block" > "$T/params"
			"$BIN/dmeval" -u -d $d -f "$T/params" "$f" > "$T/one"
			[ "$(wc -l < "$T/block")" -eq 1000 ]
			cmp "$T/block" "$T/one"
		done
	done
}

@test "dmeval -p 2,0,0: the closest point of the unit circle is (1, 0, 0), distance 1" {
	run --separate-stderr "$BIN/dmeval" -p 2,0,0 "$T/circle.dm"
	[ "$status" -eq 0 ]
	[ "${#lines[@]}" -eq 1 ]
	echo "$output" | awk '{ print NF }' | grep -qx 5
	echo "$output" | max_within 'sqrt(($2 - 1)^2 + $3^2 + $4^2) + sqrt(($5 - 1)^2)' 1e-15
	echo "$output" | max_within '$1 * (1 - $1)' 1e-12
}

@test "dmeval -p repeated: radial projections, in order, distance |r - 1|" {
	run --separate-stderr "$BIN/dmeval" -p 0,3,0 -p -0.5,0,0 -p 0.6,-0.8,2 "$T/circle.dm"
	[ "$status" -eq 0 ]
	[ "${#lines[@]}" -eq 3 ]
	# (0, 1, 0) at t = 1/4, distance 2; (-1, 0, 0) at t = 1/2, distance 0.5;
	# (0.6, -0.8, 0), distance 2 (the point is on the circle's axis line above it)
	echo "${lines[0]}" | max_within 'sqrt(($1 - 0.25)^2 + $2^2 + ($3 - 1)^2 + $4^2) + sqrt(($5 - 2)^2)' 1e-14
	echo "${lines[1]}" | max_within 'sqrt(($1 - 0.5)^2 + ($2 + 1)^2 + $3^2 + $4^2) + sqrt(($5 - 0.5)^2)' 1e-14
	echo "${lines[2]}" | max_within 'sqrt(($2 - 0.6)^2 + ($3 + 0.8)^2 + $4^2) + sqrt(($5 - 2)^2)' 1e-14
}

@test "dmeval -p: a polyline whose short last span crowds the coarse search" {
	# (0,0,0)-(10,0,0)-(10,0.1,0): (9, 1, 0) is closest to (9, 0, 0) at t = 0.9, distance 1
	printf 'curve\ndegree 1\nknots 0 0 1 1.01 1.01\ncp 0 0 0\ncp 10 0 0\ncp 10 0.1 0\nend\n' > "$T/poly.dm"
	run --separate-stderr "$BIN/dmeval" -p 9,1,0 "$T/poly.dm"
	[ "$status" -eq 0 ]
	echo "$output" | max_within 'sqrt(($1 - 0.9)^2 + ($2 - 9)^2 + $3^2 + $4^2) + sqrt(($5 - 1)^2)' 1e-12
}

@test "dmeval -p on a surface: the cylinder's closest points, u v x y z distance" {
	# the unit circle extruded by 2 in z: the closest point of (x, y, z)
	# is at the circle's radius in the direction of (x, y), z clamped to
	# [0, 2]; v = z / 2
	"$BIN/dmextrude" -d 0,0,2 "$T/circle.dm" > "$T/cyl.dm"
	run --separate-stderr "$BIN/dmeval" -p 2,0,1 -p 0,-0.5,1.5 -p 3,4,5 -p -0.6,0.8,-1 "$T/cyl.dm"
	[ "$status" -eq 0 ]
	[ "${#lines[@]}" -eq 4 ]
	echo "$output" | awk '{ print NF }' | sort -u | grep -qx 6
	[ "${lines[0]}" = "0 0.5 1 0 1 1" ]
	echo "${lines[1]}" | max_within 'sqrt(($2 - 0.75)^2 + $3^2 + ($4 + 1)^2 + ($5 - 1.5)^2 + ($6 - 0.5)^2)' 1e-12
	echo "${lines[2]}" | max_within 'sqrt(($2 - 1)^2 + ($3 - 0.6)^2 + ($4 - 0.8)^2 + ($5 - 2)^2 + ($6 - sqrt(16 + 9))^2)' 1e-12
	echo "${lines[3]}" | max_within 'sqrt($2^2 + ($3 + 0.6)^2 + ($4 - 0.8)^2 + $5^2 + ($6 - 1)^2)' 1e-12
	# the parameters give the point printed
	u=$(echo "${lines[2]}" | cut -d' ' -f1)
	[ "$("$BIN/dmeval" -t "$u,1" "$T/cyl.dm")" = "$(echo "${lines[2]}" | cut -d' ' -f3-5)" ]
}

@test "dmeval -n NU,NV: a surface grid, one row per u, v along the row, blank lines between rows" {
	run --separate-stderr "$BIN/dmeval" -n 3,4 -u "$T/patch.dm"
	[ "$status" -eq 0 ]
	[ "${#lines[@]}" -eq 12 ]	# bats drops blank lines from lines[]
	[ "$(printf '%s\n' "$output" | wc -l)" -eq 14 ]
	[ "$(printf '%s\n' "$output" | awk '!NF { print NR }' | tr '\n' ' ')" = "5 10 " ]
	# row r (0-based) has u = r/2; column j has v = j/3; S = (u, v, uv)
	printf '%s\n' "$output" | awk 'BEGIN { r = 0; j = 0 } !NF { r++; j = 0; next }
	    { print $1 - r / 2, $2 - j / 3, $3 - $1, $4 - $2, $5 - $1 * $2; j++ }' |
	    max_within '($1 < 0 ? -$1 : $1) + ($2 < 0 ? -$2 : $2) + ($3 < 0 ? -$3 : $3) + ($4 < 0 ? -$4 : $4) + ($5 < 0 ? -$5 : $5)' 1e-15
}

@test "dmeval on a surface: -n N gives N x N, -t U,V and -d 1 give S Su Sv" {
	run --separate-stderr "$BIN/dmeval" -n 4 "$T/patch.dm"
	[ "${#lines[@]}" -eq 16 ]
	run --separate-stderr "$BIN/dmeval" "$T/patch.dm"
	[ "${#lines[@]}" -eq 10201 ]
	run --separate-stderr "$BIN/dmeval" -t 0.5,0.25 -d 1 "$T/patch.dm"
	[ "$status" -eq 0 ]
	# S = (0.5, 0.25, 0.125), Su = (1, 0, v), Sv = (0, 1, u)
	[ "$output" = "0.5 0.25 0.125 1 0 0.25 0 1 0.5" ]
	# -d 2 adds Suu Suv Svv = 0, (0, 0, 1), 0
	run --separate-stderr "$BIN/dmeval" -t 0.5,0.25 -d 2 -u "$T/patch.dm"
	[ "$output" = "0.5 0.25 0.5 0.25 0.125 1 0 0.25 0 1 0.5 0 0 0 0 0 1 0 0 0" ]
	printf '0.5 0.25\n1 1\n' > "$T/uv"
	run --separate-stderr "$BIN/dmeval" -f "$T/uv" "$T/patch.dm"
	[ "${lines[0]}" = "0.5 0.25 0.125" ]
	[ "${lines[1]}" = "1 1 1" ]
}

@test "dmeval: two objects are separated by two blank lines" {
	cat "$T/circle.dm" "$T/bezier.dm" > "$T/two.dm"
	run --separate-stderr "$BIN/dmeval" -n 3 "$T/two.dm"
	[ "$status" -eq 0 ]
	[ "$(printf '%s\n' "$output" | wc -l)" -eq 8 ]
	[ "$(printf '%s\n' "$output" | awk '!NF { print NR }' | tr '\n' ' ')" = "4 5 " ]
	[ "$(printf '%s\n' "$output" | sed -n 6p)" = "0 0 0" ]
	[ "$(printf '%s\n' "$output" | sed -n 8p)" = "2 0 0" ]
	# a curve then a surface: its rows by one blank line, the objects by two
	cat "$T/bezier.dm" "$T/patch.dm" > "$T/mixed.dm"
	run --separate-stderr "$BIN/dmeval" -n 2 "$T/mixed.dm"
	[ "$(printf '%s\n' "$output" | awk '!NF { print NR }' | tr '\n' ' ')" = "3 4 7 " ]
}

@test "dmeval reads standard input, and - names it" {
	# C(t) = (2t, 4t(1-t), 0) at t = 0, 1/2, 1, from a file, from
	# standard input and from -
	want=$(printf '0 0 0\n1 1 0\n2 0 0')
	[ "$("$BIN/dmeval" -n 3 "$T/bezier.dm")" = "$want" ]
	[ "$("$BIN/dmeval" -n 3 < "$T/bezier.dm")" = "$want" ]
	[ "$("$BIN/dmeval" -n 3 - < "$T/bezier.dm")" = "$want" ]
}

@test "dmeval -o FILE writes the file only, and leaves it alone on failure" {
	run --separate-stderr "$BIN/dmeval" -n 3 -o "$T/out.txt" "$T/bezier.dm"
	[ "$status" -eq 0 ]
	[ -z "$output" ]
	[ "$(cat "$T/out.txt")" = "$(printf '0 0 0\n1 1 0\n2 0 0')" ]
	run --separate-stderr "$BIN/dmeval" -t 5 -o "$T/out.txt" "$T/bezier.dm"
	[ "$status" -eq 1 ]
	[ "$(cat "$T/out.txt")" = "$(printf '0 0 0\n1 1 0\n2 0 0')" ]
	[ "$(ls "$T" | grep -c out.txt)" -eq 1 ]
}

@test "dmeval: constraint and stiffness records are read and ignored" {
	cat "$T/bezier.dm" > "$T/rec.dm"
	printf 'point 0.5 1 1 0\npin 0\n' >> "$T/rec.dm"
	run --separate-stderr "$BIN/dmeval" -n 3 "$T/rec.dm"
	[ "$status" -eq 0 ]
	[ "$output" = "$(printf '0 0 0\n1 1 0\n2 0 0')" ]
}

# ---- bad input: exit 1, one line "dmeval: FILE:LINE: ...", empty stdout

@test "bad input: wrong number of knots" {
	bad_curve 'dm 1' 'curve' 'degree 2' 'knots 0 0 0 1 1' 'cp 0 0 0' 'cp 1 0 0' 'cp 2 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:2: " "knots" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: wrong number of control points for the knots" {
	bad_curve 'dm 1' 'curve' 'degree 2' 'knots 0 0 0 0.5 1 1 1' 'cp 0 0 0' 'cp 1 0 0' 'cp 2 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:2: " "control points" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: fewer control points than degree + 1" {
	bad_curve 'curve' 'degree 3' 'cp 0 0 0' 'cp 1 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:1: " "control points" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: decreasing knots" {
	bad_curve 'curve' 'degree 1' 'knots 0 0 0.7 0.3 1 1' 'cp 0 0 0' 'cp 1 0 0' 'cp 2 0 0' 'cp 3 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:1: " "decrease" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: a zero weight" {
	bad_curve 'curve' 'degree 1' 'cp 0 0 0 1' 'cp 1 0 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:4: " "weight" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: a negative weight" {
	bad_curve 'curve' 'degree 1' 'cp 0 0 0 -0.5' 'cp 1 0 0 1' 'end'
	expect_bad_input "dmeval: $T/bad.dm:3: " "weight" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: mixed 3- and 4-number cp records" {
	bad_curve 'curve' 'degree 1' 'cp 0 0 0' 'cp 1 0 0 1' 'end'
	expect_bad_input "dmeval: $T/bad.dm:4: " "cp" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: nan" {
	bad_curve 'curve' 'degree 1' 'cp 0 0 0' 'cp 1 nan 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:4: " "nan" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: inf" {
	bad_curve 'curve' 'degree 1' 'knots 0 0 1 inf' 'cp 0 0 0' 'cp 1 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:3: " "inf" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: a number with trailing junk" {
	bad_curve 'curve' 'degree 1' 'cp 0 0 0' 'cp 1.5x 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:4: " "1.5x" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: a missing end" {
	bad_curve 'dm 1' 'curve c' 'degree 1' 'cp 0 0 0' 'cp 1 0 0'
	expect_bad_input "dmeval: $T/bad.dm:2: " "end" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: an unknown keyword" {
	bad_curve 'curve' 'degree 1' 'cp 0 0 0' 'colour red' 'cp 1 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:4: " "colour" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: -t outside the domain names the curve" {
	expect_bad_input "dmeval: $T/bezier.dm:1: " "outside" "$BIN/dmeval" -t 1.5 "$T/bezier.dm"
	expect_bad_input "dmeval: $T/bezier.dm:1: " "outside" "$BIN/dmeval" -t -0.001 "$T/bezier.dm"
}

@test "bad input: -t U,V outside a surface's domain" {
	expect_bad_input "dmeval: $T/patch.dm:1: " "outside" "$BIN/dmeval" -t 0.5,2 "$T/patch.dm"
}

@test "bad input: a parameter of -f outside the domain names the -f file and line" {
	printf '0.5\n# x\n2\n' > "$T/params"
	expect_bad_input "dmeval: $T/params:3: " "outside" "$BIN/dmeval" -f "$T/params" "$T/bezier.dm"
}

@test "bad input: a constraint record outside the domain" {
	bad_curve 'curve' 'degree 1' 'cp 0 0 0' 'cp 1 0 0' 'end' 'point 0.5 0 1 0' 'point 1.25 0 1 0'
	expect_bad_input "dmeval: $T/bad.dm:7: " "outside" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: an over-long line" {
	{ echo 'curve'; echo 'degree 1'; printf 'cp 0 0 0 #%05000d\n' 0; echo 'cp 1 0 0'; echo 'end'; } > "$T/bad.dm"
	expect_bad_input "dmeval: $T/bad.dm:3: " "long" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: a degree above the limit" {
	bad_curve 'curve' 'degree 25' 'cp 0 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:2: " "degree" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: a count that would need gigabytes" {
	bad_curve 'surface' 'degree 1 1' 'size 100000000 100000000' 'cp 0 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:3: " "size" "$BIN/dmeval" "$T/bad.dm"
	bad_curve 'surface' 'degree 1 1' 'size 40000 40000' 'cp 0 0 0' 'end'
	expect_bad_input "dmeval: $T/bad.dm:3: " "limit" "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input on standard input is named <stdin>" {
	bad_curve 'curve' 'degree 1' 'cp 0 0 0' 'cp 1 0 0y' 'end'
	expect_bad_input "dmeval: <stdin>:4: " "0y" bash -c '"$0" < "$1"' "$BIN/dmeval" "$T/bad.dm"
}

@test "bad input: a file that does not exist is named" {
	expect_bad_input "dmeval: $T/none.dm: " "" "$BIN/dmeval" "$T/none.dm"
}

@test "bad input: -t U,V on a curve, -t T on a surface" {
	expect_bad_input "dmeval: " "-t" "$BIN/dmeval" -t 0.5,0.5 "$T/bezier.dm"
	expect_bad_input "dmeval: " "-t" "$BIN/dmeval" -t 0.5 "$T/patch.dm"
}

@test "usage errors exit 2 with nothing on stdout" {
	expect_usage "$BIN/dmeval" -n 0 "$T/circle.dm"
	expect_usage "$BIN/dmeval" -n abc "$T/circle.dm"
	expect_usage "$BIN/dmeval" -n 3, "$T/patch.dm"
	expect_usage "$BIN/dmeval" -d 25 "$T/circle.dm"
	expect_usage "$BIN/dmeval" -d -1 "$T/circle.dm"
	expect_usage "$BIN/dmeval" -t 0.5x "$T/circle.dm"
	expect_usage "$BIN/dmeval" -t nan "$T/circle.dm"
	expect_usage "$BIN/dmeval" -p 1,2 "$T/circle.dm"
	expect_usage "$BIN/dmeval" -p 1,2,3,4 "$T/circle.dm"
	expect_usage "$BIN/dmeval" -z "$T/circle.dm"
	expect_usage "$BIN/dmeval" "$T/circle.dm" "$T/bezier.dm"
	expect_usage "$BIN/dmeval" -p 2,0,0 -t 0.5 "$T/circle.dm"
	expect_usage "$BIN/dmeval" -n
}

@test "diagnostics print numbers as dm(5) writes them: shortest round-trip" {
	printf 'curve\ndegree 1\nknots 0 0 0.3 0.2 1 1\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\ncp 3 0 0\nend\n' > "$T/k.dm"
	expect_bad_input "dmeval: $T/k.dm:1: " "knot 2 is 0.3, knot 3 is 0.2" "$BIN/dmeval" "$T/k.dm"
	printf 'curve\ndegree 2\nknots 0 0 0 0.1 0.1 0.1 1 1 1\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\ncp 3 0 0\ncp 4 0 0\ncp 5 0 0\nend\n' > "$T/k2.dm"
	expect_bad_input "dmeval: $T/k2.dm:1: " "interior knot 0.1 has" "$BIN/dmeval" "$T/k2.dm"
	expect_bad_input "dmrevolve: " "angle 360.0001 is outside" "$BIN/dmrevolve" -t 360.0001 "$T/circle.dm"
}

@test "a value that overflows late (subnormal last spans) writes nothing on stdout, names FILE:LINE" {
	# the spans near 1e-306 are about 1e-314 long: 1 / span overflows in
	# A2.2 only for the last parameters of -n 100000; no line may go out
	printf 'curve sub\ndegree 3\nknots 0 0 0 0 1e-306 1.00000001e-306 1.00000002e-306 1.00000002e-306 1.00000002e-306 1.00000002e-306\ncp 0 0 0\ncp 1 1 0\ncp 2 0 0\ncp 3 1 0\ncp 4 0 0\ncp 5 1 0\nend\n' > "$T/sub.dm"
	expect_bad_input "dmeval: $T/sub.dm:1: " "not finite" "$BIN/dmeval" -n 100000 "$T/sub.dm"
	expect_bad_input "dmeval: $T/sub.dm:1: " "not finite" "$BIN/dmeval" -d 2 -n 100000 "$T/sub.dm"
	# a second object that overflows: the first, fine, is not written either
	{ cat "$T/circle.dm"; cat "$T/sub.dm"; } > "$T/two.dm"
	expect_bad_input "dmeval: $T/two.dm:" "not finite" "$BIN/dmeval" -n 100000 "$T/two.dm"
}

@test "dmeval -n 1000000000 -d 1 | head -1 prints its first line at once (no dry run first)" {
	# timeout is a hang guard only: a dry run of 10^9 points would take minutes
	run --separate-stderr timeout 20 sh -c "'$BIN/dmeval' -n 1000000000 -d 1 '$T/circle.dm' | head -1"
	[ "$status" -eq 0 ]
	[ "$output" = "1 0 0 0 5.656854249492381 0" ]
	run --separate-stderr timeout 20 sh -c "'$BIN/dmeval' -n 40000,25000 -d 1 '$T/patch.dm' | head -1"
	[ "$status" -eq 0 ]
	[ "$output" = "0 0 0 1 0 0 0 1 0" ]
}
