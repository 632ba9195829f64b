#!/usr/bin/env bats
# dmsolve's editing records and options: move (a relative drag), -X
# (release a constraint), the rest mode warning, and the direction record
# through the other tools.  The truths: the input curve evaluated before
# the solve plus the vector; the same solve with the record deleted by
# hand; the sine of an angle computed by hand.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
	straight_curve 30 line > "$T/line.dm"
}

# at T OLD NEW DX DY DZ: NEW's point at T minus OLD's, minus (DX, DY, DZ), one number a line
moved_by() {
	paste <("$BIN/dmeval" -t "$1" "$2") <("$BIN/dmeval" -t "$1" "$3") |
	    awk -v dx="$4" -v dy="$5" -v dz="$6" \
	    '{ print $4 - $1 - dx; print $5 - $2 - dy; print $6 - $3 - dz }'
}

@test "move: the line's middle moves by (0, 1, 0), exact to 1e-12, absolute and rest mode" {
	{ cat "$T/line.dm"; printf 'pin 0\npin 1\nmove 0.5 0 1 0\n'; } > "$T/m.dm"
	"$BIN/dmsolve" -x "$T/m.dm" > "$T/out.dm"
	moved_by 0.5 "$T/line.dm" "$T/out.dm" 0 1 0 | max_within '$1' 1e-12
	"$BIN/dmsolve" -x -r -g 10 "$T/m.dm" > "$T/rest.dm"
	moved_by 0.5 "$T/line.dm" "$T/rest.dm" 0 1 0 | max_within '$1' 1e-12
	# resolved to a point record, which a second step keeps applied
	[ "$(grep -c '^move' "$T/out.dm")" -eq 0 ]
	awk '$1 == "point" && $2 == 0.5 { print $3 - 0.5; print $4 - 1; print $5 }' "$T/out.dm" | max_within '$1' 1e-15
	"$BIN/dmsolve" -x -r -g 10 "$T/rest.dm" > "$T/again.dm"
	paste <(grep '^cp' "$T/rest.dm") <(grep '^cp' "$T/again.dm") |
	    awk '{ print $6 - $2; print $7 - $3; print $8 - $4 }' | max_within '$1' 1e-12
	moved_by 0.5 "$T/line.dm" "$T/again.dm" 0 1 0 | max_within '$1' 1e-12
}

@test "move on a rational curve: the point at T of the curve as read, plus the vector" {
	{ cat "$D/line.dm"; printf 'pin 0\npin 1\nmove 0.5 0 1 0\n'; } > "$T/m.dm"
	"$BIN/dmsolve" -x "$T/m.dm" > "$T/out.dm"
	moved_by 0.5 "$D/line.dm" "$T/out.dm" 0 1 0 | max_within '$1' 1e-12
	# the weight given is the point record's
	{ cat "$D/line.dm"; printf 'pin 0\npin 1\nmove 0.5 0 1 0 3\n'; } > "$T/w.dm"
	"$BIN/dmsolve" -x "$T/w.dm" | grep -q '^point 0.5 1.5 4 0 3$'
}

@test "move: a weight on a B-spline is an error at its line" {
	{ cat "$T/line.dm"; echo 'move 0.5 0 1 0 2'; } > "$T/bad.dm"
	expect_bad_input "dmsolve: $T/bad.dm:34: " "weight" "$BIN/dmsolve" "$T/bad.dm"
}

@test "-X K: the same bytes as the solve with the K-th constraint deleted by hand" {
	{ cat "$T/line.dm"; printf 'pin 0\nforce 0.2 0 1 0\npoint 0.3 0.3 0.5 0\npin 1\nmove 0.7 0 -1 0\n'; } > "$T/all.dm"
	{ cat "$T/line.dm"; printf 'pin 0\nforce 0.2 0 1 0\npin 1\nmove 0.7 0 -1 0\n'; } > "$T/hand.dm"
	"$BIN/dmsolve" -x "$T/hand.dm" > "$T/want"
	"$BIN/dmsolve" -x -X 2 "$T/all.dm" | cmp - "$T/want"
	! "$BIN/dmsolve" -x -X 3 "$T/all.dm" | cmp -s - "$T/want"
	# twice and repeated: 2 and 4 released
	{ cat "$T/line.dm"; printf 'pin 0\nforce 0.2 0 1 0\npin 1\n'; } > "$T/hand2.dm"
	"$BIN/dmsolve" -x "$T/hand2.dm" > "$T/want2"
	"$BIN/dmsolve" -x -X 4 -X 2 -X 2 "$T/all.dm" | cmp - "$T/want2"
	# a -c file's records are numbered after the curve's own, as for -W
	printf 'move 0.7 0 -1 0\n' > "$T/c.dm"
	head -n 37 "$T/all.dm" > "$T/own.dm"
	"$BIN/dmsolve" -x -X 2 -c "$T/c.dm" "$T/own.dm" | cmp - "$T/want"
}

@test "-X K renumbers -W: -W K names the constraint as given" {
	{ cat "$D/line.dm"; printf 'pin 0\npoint 0.2 1.5 1 0\npin 1\nmove 0.5 0 1 0\n'; } > "$T/all.dm"
	{ cat "$D/line.dm"; printf 'pin 0\npin 1\nmove 0.5 0 1 0\n'; } > "$T/hand.dm"
	"$BIN/dmsolve" -x -W 3=3 "$T/hand.dm" > "$T/want"
	"$BIN/dmsolve" -x -X 2 -W 4=3 "$T/all.dm" | cmp - "$T/want"
	expect_bad_input "dmsolve: $T/all.dm:" "-W 2: constraint 2 is released by -X" \
	    "$BIN/dmsolve" -x -X 2 -W 2=3 "$T/all.dm"
}

@test "-X K past the last constraint is an error naming K; -X 0 a usage error" {
	{ cat "$T/line.dm"; printf 'pin 0\nforce 0.5 0 1 0\npin 1\n'; } > "$T/m.dm"
	expect_bad_input "dmsolve: $T/m.dm:1: " "-X 3: the curve has 2 constraints" \
	    "$BIN/dmsolve" -X 3 "$T/m.dm"
	expect_usage "$BIN/dmsolve" -X 0 "$T/m.dm"
	expect_usage "$BIN/dmsolve" -X 1x "$T/m.dm"
}

@test "-r without -g: one warning that a single drag translates the curve; the result as before" {
	{ cat "$T/line.dm"; echo 'move 0.5 0 1 0'; cat "$T/line.dm"; echo 'drag 0.5 0 0 0.5 1 0'; } > "$T/two.dm"
	run --separate-stderr "$BIN/dmsolve" -x -r "$T/two.dm"
	[ "$status" -eq 0 ]
	[ "${#stderr_lines[@]}" -eq 1 ]
	stderr_has "dmsolve: warning: " "-g G"
	# it is true: every control point moved by (0, 1, 0)
	printf '%s\n' "$output" > "$T/out.dm"
	paste <(grep '^cp' "$T/line.dm") <(grep '^cp' "$T/out.dm" | head -n 30) |
	    awk '{ print $6 - $2; print $7 - $3 - 1; print $8 - $4 }' | max_within '$1' 1e-10
	# no warning with a foundation, or with two constraints
	run --separate-stderr "$BIN/dmsolve" -x -r -g 1 "$T/two.dm"
	[ "$status" -eq 0 ] && [ -z "$stderr" ]
	{ cat "$T/line.dm"; printf 'pin 0\nmove 0.5 0 1 0\n'; } > "$T/pinned.dm"
	run --separate-stderr "$BIN/dmsolve" -x -r "$T/pinned.dm"
	[ "$status" -eq 0 ] && [ -z "$stderr" ]
}

@test "direction: read by dminfo with its residual, the sine of the angle; refused by dmsolve" {
	# the line runs along x: C' = (1, 0, 0)
	{ cat "$T/line.dm"; printf 'direction 0.5 3 0 0\ndirection 0.5 1 1 0\nmove 0.5 0 2 0\n'; } > "$T/d.dm"
	"$BIN/dminfo" "$T/d.dm" | grep 'record' > "$T/info"
	awk '/direction/ { print $NF }' "$T/info" | head -n 1 | max_within '$1' 0
	awk '/direction/ { print $NF - sqrt(0.5) }' "$T/info" | tail -n 1 | max_within '$1' 1e-15
	awk '/move/ { print $NF - 2 }' "$T/info" | max_within '$1' 0
	expect_bad_input "dmsolve: $T/d.dm:34: " "direction" "$BIN/dmsolve" "$T/d.dm"
	{ cat "$T/line.dm"; echo 'direction 0.5 0 0 0'; } > "$T/z.dm"
	expect_bad_input "dminfo: $T/z.dm:34: " "direction" "$BIN/dminfo" "$T/z.dm"
}

@test "dmdiff compares move and direction records" {
	{ cat "$T/line.dm"; echo 'move 0.5 0 1 0'; echo 'direction 0.5 1 0 0'; } > "$T/a.dm"
	{ cat "$T/line.dm"; echo 'move 0.5 0 1.5 0'; echo 'direction 0.5 1 0 0'; } > "$T/b.dm"
	{ cat "$T/line.dm"; echo 'point 0.5 0 1 0'; echo 'direction 0.5 1 0 0'; } > "$T/c.dm"
	"$BIN/dmdiff" "$T/a.dm" "$T/a.dm"
	run "$BIN/dmdiff" "$T/a.dm" "$T/b.dm"
	[ "$status" -eq 1 ] && [[ "$output" == *move* ]]
	run "$BIN/dmdiff" "$T/a.dm" "$T/c.dm"
	[ "$status" -eq 1 ] && [[ "$output" == *"kind move, point"* ]]
}
