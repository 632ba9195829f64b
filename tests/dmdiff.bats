#!/usr/bin/env bats
# dmdiff: a stream and the same are the same (exit 0, no output); a
# pipeline's output against its golden file; a knot inserted is a
# difference of structure but not of geometry (-g); the distances of
# known geometry, closed forms: a planar curve moved by d normal to its
# plane is at d, a circle of radius 1 + delta at delta, a plane patch
# moved by d at d; objects swapped; a record's number changed by 1e-6
# reported as 1e-6; the stiffness block; -e, -r and the default
# tolerance; bad input and usage (exit 2, like cmp).

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
}

# distance: the measure of the "distance" notes on standard input, one a line.
distance() {
	awk '{ for (i = 1; i < NF; i++) if ($i == "distance") print $(i + 1) }'
}

# moved FILE DX DY DZ: FILE with every control point moved, numbers in full.
moved() {
	awk -v dx="$2" -v dy="$3" -v dz="$4" '$1 == "cp" {
		$2 = sprintf("%.17g", $2 + dx); $3 = sprintf("%.17g", $3 + dy)
		$4 = sprintf("%.17g", $4 + dz) } 1' "$1"
}

@test "dmdiff: a stream and itself: exit 0, nothing printed; -v says every measure" {
	run --separate-stderr "$BIN/dmdiff" "$D/ex1" "$D/ex1"
	[ "$status" -eq 0 ] && [ -z "$output" ] && [ -z "$stderr" ]
	run --separate-stderr "$BIN/dmdiff" -e 0 "$D/ex1" - < "$D/ex1"
	[ "$status" -eq 0 ] && [ -z "$output" ]
	run --separate-stderr "$BIN/dmdiff" -v "$D/ex1" "$D/ex1"
	[ "$status" -eq 0 ]
	[ "${lines[0]}" = 'object 1 "ex1" (A:9, B:9): knots 0 at knot 1' ]
	[ "${lines[1]}" = 'object 1 "ex1" (A:9, B:9): distance 0' ]
	[ "${lines[2]}" = 'object 1 "ex1" record 1 (A:19, B:19): point 0 at t' ]
	[ "${#lines[@]}" -eq 7 ]
}

@test "dmdiff: dmsolve's output against its golden file; a changed stiffness is a difference" {
	"$BIN/dmsolve" "$D/ex1" > "$T/golden.dm"
	run --separate-stderr sh -c '"$1/dmsolve" "$2/ex1" | "$1/dmdiff" -e 1e-9 - "$3"' sh "$BIN" "$D" "$T/golden.dm"
	[ "$status" -eq 0 ] && [ -z "$output" ]
	run --separate-stderr sh -c '"$1/dmsolve" -a 0.5 "$2/ex1" | "$1/dmdiff" - "$3"' sh "$BIN" "$D" "$T/golden.dm"
	[ "$status" -eq 1 ]
	[ "${#lines[@]}" -eq 1 ]
	[[ "${lines[0]}" == 'object 1 "ex1" (A:2, B:2): distance '* ]]
}

@test "dmdiff: knots inserted: the structure differs, the geometry within 1e-12 (-g)" {
	"$BIN/dmknot" -i 0.3,0.5 "$D/ex1-curve.dm" > "$T/k.dm"
	run --separate-stderr "$BIN/dmdiff" "$D/ex1-curve.dm" "$T/k.dm"
	[ "$status" -eq 1 ]
	[ "$output" = 'object 1 "ex1" (A:5, B:2): control points 6, 8' ]
	run --separate-stderr "$BIN/dmdiff" -g -e 1e-12 "$D/ex1-curve.dm" "$T/k.dm"
	[ "$status" -eq 0 ] && [ -z "$output" ]
	# the rational circle, and -v's distance
	"$BIN/dmknot" -i 0.1,0.6 -p 3 "$D/circle.dm" > "$T/ck.dm"
	run --separate-stderr "$BIN/dmdiff" -g -v -e 1e-12 "$D/circle.dm" "$T/ck.dm"
	[ "$status" -eq 0 ]
	d=$(printf '%s\n' "$output" | distance)
	awk -v d="$d" 'BEGIN { exit !(d != "" && d <= 1e-12) }'
	run --separate-stderr "$BIN/dmdiff" "$D/circle.dm" "$T/ck.dm"
	[ "$status" -eq 1 ]
	[ "${lines[0]}" = 'object 1 "circle" (A:6, B:2): degree 2, 3' ]
}

@test "dmdiff: a planar curve moved by d normal to its plane is at distance d" {
	moved "$D/ex1-curve.dm" 0 0 0.125 > "$T/z.dm"
	run --separate-stderr "$BIN/dmdiff" "$D/ex1-curve.dm" "$T/z.dm"
	[ "$status" -eq 1 ]
	d=$(printf '%s\n' "$output" | distance)
	awk -v d="$d" 'BEGIN { e = d - 0.125; exit !(d != "" && e * e < 1e-28) }'
	# -e in model units; -r relative to B's size, 8
	run "$BIN/dmdiff" -e 0.13 "$D/ex1-curve.dm" "$T/z.dm"
	[ "$status" -eq 0 ] && [ -z "$output" ]
	run "$BIN/dmdiff" -e 0.12 "$D/ex1-curve.dm" "$T/z.dm"
	[ "$status" -eq 1 ]
	run "$BIN/dmdiff" -r -e 0.016 "$D/ex1-curve.dm" "$T/z.dm"
	[ "$status" -eq 0 ]
	run "$BIN/dmdiff" -r -e 0.015 "$D/ex1-curve.dm" "$T/z.dm"
	[ "$status" -eq 1 ]
}

@test "dmdiff: circles of radii 1 and 1 + delta are at delta" {
	for delta in 0.001 0.25; do
		awk -v s="$delta" '$1 == "cp" { $2 = sprintf("%.17g", $2 * (1 + s)); $3 = sprintf("%.17g", $3 * (1 + s)) } 1' \
		    "$D/circle.dm" > "$T/big.dm"
		run --separate-stderr "$BIN/dmdiff" "$D/circle.dm" "$T/big.dm"
		[ "$status" -eq 1 ]
		d=$(printf '%s\n' "$output" | distance)
		awk -v d="$d" -v s="$delta" 'BEGIN { e = d - s; exit !(d != "" && e * e < 1e-26) }'
	done
}

@test "dmdiff: a plane patch moved by d normal to it is at d" {
	cat > "$T/p1.dm" <<-'EOF'
	surface patch
	degree 2 1
	size 3 2
	cp 0 0 0 1
	cp 0 1 0 1
	cp 1 0.2 0 2
	cp 1.2 1 0 0.5
	cp 2 0 0 1
	cp 2 1.5 0 1
	end
	EOF
	moved "$T/p1.dm" 0 0 0.375 > "$T/p2.dm"
	run --separate-stderr "$BIN/dmdiff" "$T/p1.dm" "$T/p2.dm"
	[ "$status" -eq 1 ]
	d=$(printf '%s\n' "$output" | distance)
	awk -v d="$d" 'BEGIN { e = d - 0.375; exit !(d != "" && e * e < 1e-28) }'
	[[ "$output" == 'object 1 "patch" (A:1, B:1): distance '*' at A('*','*') B('*','*')' ]]
}

@test "dmdiff: two objects swapped: names and distances of both" {
	cat "$D/ex1-curve.dm" "$D/circle.dm" > "$T/ab.dm"
	cat "$D/circle.dm" "$D/ex1-curve.dm" > "$T/ba.dm"
	run --separate-stderr "$BIN/dmdiff" "$T/ab.dm" "$T/ba.dm"
	[ "$status" -eq 1 ]
	[ "${lines[0]}" = 'object 1 "ex1" (A:5, B:6): name "ex1", "circle"' ]
	[ "${lines[1]}" = 'object 1 "ex1" (A:5, B:6): degree 3, 2' ]
	[ "${lines[2]}" = 'object 1 "ex1" (A:5, B:6): control points 6, 9' ]
	[ "${lines[3]}" = 'object 1 "ex1" (A:5, B:6): rational no, yes' ]
	# the arch's end (8, 0, 0) is 7 from the circle's (1, 0, 0)
	[ "${lines[4]}" = 'object 1 "ex1" (A:5, B:6): distance 7 at A(1) B(0)' ]
	[ "${lines[5]}" = 'object 2 "circle" (A:20, B:23): name "circle", "ex1"' ]
	[ "${lines[9]}" = 'object 2 "circle" (A:20, B:23): distance 7 at A(0) B(1)' ]
	[ "${#lines[@]}" -eq 10 ]
	# one object more
	run "$BIN/dmdiff" "$D/ex1-curve.dm" "$T/ab.dm"
	[ "$status" -eq 1 ]
	[ "$output" = 'objects 1, 2' ]
}

@test "dmdiff: a record's number changed by 1e-6 is reported as 1e-6" {
	sed 's/^point 0 0 0 0$/point 0 0 1e-6 0/' "$D/ex1" > "$T/r.dm"
	run --separate-stderr "$BIN/dmdiff" "$D/ex1" "$T/r.dm"
	[ "$status" -eq 1 ]
	[ "$output" = 'object 1 "ex1" record 1 (A:19, B:19): point 1e-06 at y' ]
	run "$BIN/dmdiff" -e 1e-6 "$D/ex1" "$T/r.dm"
	[ "$status" -eq 0 ]
	# a record of another kind, a record less
	sed 's/^point 0.5 4 4 0$/pin 0.5/' "$D/ex1" > "$T/pin.dm"
	run "$BIN/dmdiff" "$D/ex1" "$T/pin.dm"
	[ "$output" = 'object 1 "ex1" record 3 (A:21, B:21): kind point, pin' ]
	sed '$d' "$D/ex1" > "$T/less.dm"
	run "$BIN/dmdiff" "$D/ex1" "$T/less.dm"
	[ "$status" -eq 1 ]
	[ "$output" = 'object 1 "ex1" (A:9, B:9): records 5, 4' ]
}

@test "dmdiff: stiffness blocks: presence, and their numbers against the block's size" {
	"$BIN/dmstiff" "$D/ex1" > "$T/k1.dm"
	"$BIN/dmstiff" -a 1.5 "$D/ex1" > "$T/k2.dm"
	run "$BIN/dmdiff" "$D/ex1" "$T/k1.dm"
	[ "$status" -eq 1 ]
	[ "$output" = 'object 1 "ex1" (A:9, B:2): stiffness no, yes' ]
	run "$BIN/dmdiff" "$T/k1.dm" "$T/k2.dm"
	[ "$status" -eq 1 ]
	[[ "$output" == 'object 1 "ex1" stiffness (A:12, B:12): stiffness '*' at K('*')' ]]
	run "$BIN/dmdiff" -g "$T/k1.dm" "$T/k2.dm"
	[ "$status" -eq 0 ]
}

@test "dmdiff: the same output on every run" {
	"$BIN/dmloft" "$D/face/sections.dm" > "$T/s.dm"
	moved "$T/s.dm" 0.001 0 0 > "$T/s2.dm"
	"$BIN/dmdiff" -v "$T/s.dm" "$T/s2.dm" > "$T/one" || true
	"$BIN/dmdiff" -v "$T/s.dm" "$T/s2.dm" > "$T/two" || true
	cmp "$T/one" "$T/two"
	[ -s "$T/one" ]
}

@test "dmdiff: bad input is trouble: exit 2, one line FILE:LINE: message" {
	printf 'curve\ndegree 3\ncp 0 0 0\nend\n' > "$T/bad.dm"
	run_failing 2 "$BIN/dmdiff" "$D/ex1" "$T/bad.dm"
	[ "${#stderr_lines[@]}" -eq 1 ]
	[[ "$stderr" == "dmdiff: $T/bad.dm:"[0-9]*": "* ]]
	run_failing 2 "$BIN/dmdiff" - "$D/ex1" < "$T/bad.dm"
	[[ "$stderr" == "dmdiff: <stdin>:"[0-9]*": "* ]]
	run_failing 2 "$BIN/dmdiff" "$T/none.dm" "$D/ex1"
	[ "${#stderr_lines[@]}" -eq 1 ]
	[[ "$stderr" == "dmdiff: $T/none.dm: "* ]]
}

@test "dmdiff: usage errors: exit 2" {
	expect_usage "$BIN/dmdiff"
	expect_usage "$BIN/dmdiff" "$D/ex1"
	run_failing 2 "$BIN/dmdiff" a b c
	[ "${stderr_lines[0]}" = "dmdiff: two files to compare" ]
	run_failing 2 "$BIN/dmdiff" - -
	[ "${stderr_lines[0]}" = "dmdiff: A and B are both -: standard input can be read once" ]
	run_failing 2 "$BIN/dmdiff" -e -1 a b
	[ "${stderr_lines[0]}" = "dmdiff: -e -1: not a tolerance >= 0" ]
	run_failing 2 "$BIN/dmdiff" -e 1x a b
	expect_usage "$BIN/dmdiff" -x a b
}
