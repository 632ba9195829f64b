#!/usr/bin/env bats
# dmsolve on NURBS curves (4D homogeneous space, paper sec. 3).  Every
# constraint is checked in 3D on the output with dmeval; the weight
# function at t = 0.5 is computed here from the control weights with the
# basis values of the Example 1/2 knot vector there, N = (2, 22.5, 22.5, 2)/49
# on control points 1..4; equal weights are checked against the B-spline
# manipulation.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
}

# w(0.5) of a curve with the Example 2 knots, from its cp records
w_half() {
	awk '$1 == "cp" { w[n++] = $5 } END { printf "%.17g\n", (2 * w[1] + 22.5 * w[2] + 22.5 * w[3] + 2 * w[4]) / 49 }' "$1"
}

# distance from C(T) to (X, Y, 0)
dist_at() {
	"$BIN/dmeval" -t "$2" "$1" | awk -v x="$3" -v y="$4" '{ print sqrt(($1 - x)^2 + ($2 - y)^2 + $3^2) }'
}

@test "example 2, default weights: the constraints hold in 3D; the third's weight is 1.492517" {
	"$BIN/dmsolve" "$D/ex2" > "$T/pen.dm"
	constraint_check "$T/pen.dm" 1e-7
	"$BIN/dmsolve" -x "$D/ex2" > "$T/ex.dm"
	constraint_check "$T/ex.dm" 1e-12
	# the weight used for constraint 3, and the solved curve's w(0.5)
	sed -n 's/^point 0.5 4 2.5 0 //p' "$T/ex.dm" | awk '{ printf "%.7g\n", $1 }' | grep -qx 1.492517
	w_half "$T/ex.dm" | max_within '$1 - 1.492517' 1e-6
	[ "$(awk '$1 == "cp" && NF == 5' "$T/ex.dm" | wc -l)" -eq 6 ]
}

@test "example 2 raised (-W 3=3.900495) and lowered: constraints hold, w(0.5) = W, the curve follows" {
	for w in 3.900495 0.6; do
		"$BIN/dmsolve" -x -W 3=$w "$D/ex2" > "$T/w$w.dm"
		constraint_check "$T/w$w.dm" 1e-12
		w_half "$T/w$w.dm" | max_within "\$1 - $w" 1e-12
		"$BIN/dmsolve" -W 3=$w "$D/ex2" > "$T/p$w.dm"
		constraint_check "$T/p$w.dm" 1e-7
	done
	"$BIN/dmsolve" -x "$D/ex2" > "$T/default.dm"
	# a higher weight pulls the curve near t = 0.5 towards the constraint
	d0=$(dist_at "$T/default.dm" 0.4 4 2.5)
	dhi=$(dist_at "$T/w3.900495.dm" 0.4 4 2.5)
	dlo=$(dist_at "$T/w0.6.dm" 0.4 4 2.5)
	echo "distance of C(0.4) to the third point: low $dlo default $d0 high $dhi"
	awk -v a="$dlo" -v b="$d0" -v c="$dhi" 'BEGIN { exit !(a > b && b > c) }'
}

@test "a record's W is the same as -W" {
	sed 's/^point 0.5 4 2.5 0$/point 0.5 4 2.5 0 3.900495/' "$D/ex2" > "$T/rec.dm"
	"$BIN/dmsolve" -x "$T/rec.dm" > "$T/rec.out"
	# the record's weight is met: w(0.5) from the control weights and the
	# basis values there (w_half), and every constraint in 3D
	w_half "$T/rec.out" | max_within '$1 - 3.900495' 1e-12
	constraint_check "$T/rec.out" 1e-12
	grep '^cp' "$T/rec.out" > "$T/a"
	"$BIN/dmsolve" -x -W 3=3.900495 "$D/ex2" | grep '^cp' > "$T/b"
	diff "$T/a" "$T/b"
}

@test "weights driven to zero or below: exit 1 naming the control point and the weights" {
	expect_bad_input "dmsolve: $D/ex2:14: " "weight of control point 1" "$BIN/dmsolve" -W 3=8 "$D/ex2"
	run --separate-stderr "$BIN/dmsolve" -x -W 3=8 "$D/ex2"
	[ "$status" -eq 1 ]
	[ -z "$output" ]
	echo "$stderr" | grep -q '(1, .*, 8, .*, 1)'
}

@test "all weights equal: the same curve as the B-spline manipulation" {
	sed 's/^\(cp [^ ]* [^ ]* [^ ]*\)$/\1 2.5/' "$D/ex1" > "$T/ex1r.dm"
	[ "$(awk '$1 == "cp" && NF == 5' "$T/ex1r.dm" | wc -l)" -eq 6 ]
	"$BIN/dmsolve" -x "$D/ex1" > "$T/b.dm"
	# The B-spline manipulation itself, by the null-space conditions rather
	# than the solver's Schur complement: the five point constraints hold,
	# and they leave each coordinate one free direction, v = (0, 1, -r, r,
	# -1, 0) with r = 967/825 (B v = 0 with the basis values at 0.25,
	# (1/216, 4835/10584, 3275/7056, 25/336) on points 0..3, mirrored at
	# 0.75), along which the energy is least: v^T K P = 0, K from dmstiff.
	constraint_check "$T/b.dm" 1e-12
	"$BIN/dmstiff" "$D/ex1" > "$T/k.dm"
	awk 'FNR == 1 { f++ }
	    f == 1 && $1 == "row" { for (k = 3; k <= NF; k++) K[$2, $2 + k - 3] = K[$2 + k - 3, $2] = $k }
	    f == 2 && $1 == "cp" { for (c = 0; c < 3; c++) P[n, c] = $(c + 2); n++ }
	    END {
		v[2] = 1; v[3] = -967 / 825; v[4] = 967 / 825; v[5] = -1
		for (c = 0; c < 3; c++) {
			g = a = 0
			for (i = 0; i < 6; i++)
				for (j = 0; j < 6; j++) {
					t = v[i + 1] * K[i, j] * P[j, c]
					g += t
					a += t < 0 ? -t : t
				}
			print (a > 0 ? g / a : 0)
		}
	    }' "$T/k.dm" "$T/b.dm" | max_within '$1' 1e-14
	grep '^cp' "$T/b.dm" > "$T/b"
	"$BIN/dmsolve" -x "$T/ex1r.dm" | grep '^cp' > "$T/r"
	paste "$T/b" "$T/r" | awk '{ for (k = 2; k <= 4; k++) print $k - $(k + 4); print $9 - 2.5 }' |
	    max_within '$1' 1e-12
}

@test "tangent constraints on rational curves hold in 3D to 1e-9" {
	# with a point at the same parameter (linear) and alone (iterated)
	sed '/^point/d' "$D/ex2" > "$T/tan.dm"
	cat >> "$T/tan.dm" <<-'EOF'
	point 0 0 0 0
	tangent 0.3 9 6 2
	point 0.6 5 2 0
	tangent 0.6 10 -3 0
	point 1 8 0 0
	EOF
	for x in "" -x; do
		"$BIN/dmsolve" $x "$T/tan.dm" > "$T/out.dm"
		tol=1e-9
		[ -n "$x" ] || tol=1e-6
		constraint_check "$T/out.dm" $tol
	done
	# one linear solve: -v names no iteration
	run --separate-stderr "$BIN/dmsolve" -x -v "$T/tan.dm"
	[ "$status" -eq 0 ]
	echo "$stderr" | grep -q 'residual'
	! echo "$stderr" | grep -q 'iteration'
}

@test "rational rest mode: nothing to do returns the input; a drag holds; pin holds" {
	# the same doubles (the input's text is not the shortest form)
	"$BIN/dmsolve" -r "$D/circle.dm" | grep '^cp' > "$T/out"
	grep '^cp' "$D/circle.dm" | paste - "$T/out" | awk '{ for (k = 2; k <= 5; k++) print $k - $(k + 5) }' |
	    max_within '$1' 0
	sed '/^point\|^#/d' "$D/ex2" > "$T/c.dm"
	pin=$("$BIN/dmeval" -t 0.2 "$T/c.dm")
	printf 'pin 0.2\ndrag 4 3.3 0 4 4 0\npin 0.8\n' >> "$T/c.dm"
	"$BIN/dmsolve" -x -r -g 10 "$T/c.dm" > "$T/out.dm"
	constraint_check "$T/out.dm" 1e-12
	grep -q "^point 0.2 $pin " "$T/out.dm"
}

@test "-W names a point constraint of a rational curve" {
	expect_bad_input "dmsolve: $D/ex2:14: " "5 constraints" "$BIN/dmsolve" -W 6=2 "$D/ex2"
	sed 's/^point 0.5 4 2.5 0$/tangent 0.5 4 0 0/' "$D/ex2" > "$T/t.dm"
	expect_bad_input "dmsolve: $T/t.dm:26: " "tangent" "$BIN/dmsolve" -W 3=2 "$T/t.dm"
}

@test "rational tangents where the weights change fast hold in 3D, by one linear solve" {
	# weights from 0.01 to 100: an iteration on the lower derivatives
	# contracted by only 0.98 a step here
	cat > "$T/fast.dm" <<-'EOF'
	curve
	degree 3
	knots 0 0 0 0 0.3 0.7 1 1 1 1
	cp 0 0 0 1
	cp 1 2 0 0.01
	cp 3 3 0 100
	cp 5 3 0 0.01
	cp 7 2 0 1
	cp 8 0 0 1
	end
	point 0 0 0 0
	tangent 0.2 30 5 0
	tangent 0.5 -10 8 0
	point 1 8 0 0
	EOF
	run --separate-stderr "$BIN/dmsolve" -x -v "$T/fast.dm"
	[ "$status" -eq 0 ]
	! echo "$stderr" | grep -q 'iteration'
	echo "$output" > "$T/out.dm"
	# the curve is large here (energy 6e10): relative to its size
	size=$(awk '$1 == "cp" { for (k = 2; k <= 4; k++) { v = $k < 0 ? -$k : $k; if (v > m) m = v } } END { print m }' "$T/out.dm")
	constraint_check "$T/out.dm" "$(awk -v s="$size" 'BEGIN { print 1e-12 * s }')"
}

@test "weights of 1e300 solve; W X beyond a double blames the weight, not the target" {
	"$BIN/dmsolve" -W 1=1e300 -W 2=1e300 -W 3=1e300 -W 4=1e300 -W 5=1e300 "$D/ex2" > "$T/w.dm"
	constraint_check "$T/w.dm" 1e-6
	expect_bad_input "dmsolve: $D/ex2:" "this constraint's weight (1e+308) times its target overflows; scale all the weights down alike" \
	    "$BIN/dmsolve" -W 1=1e308 -W 2=1e308 -W 3=1e308 -W 4=1e308 -W 5=1e308 "$D/ex2"
	[[ "$stderr" != *"too far out"* ]]
	# and a weight far from the others that once overflowed into NaN is named as the weights' spread
	expect_bad_input "dmsolve: $D/ex2:14: " "<= 0: the constraint weights (1, 1.298362113378685, 1e+300" \
	    "$BIN/dmsolve" -W 3=1e300 "$D/ex2"
	[[ "$stderr" != *nan* ]]
}
