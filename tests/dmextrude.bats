#!/usr/bin/env bats
# dmextrude: S(u, v) = C(u) + v d.  The v = 0 row of dmeval's grid is the
# profile as dmeval samples it, the v = 1 row the profile moved by the
# vector (added here in awk), and every row in between lies on the
# straight segment, for a rational and a non-rational profile.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	# vase.dm: a non-planar cubic; quarter.dm: a rational quarter circle
	S=$BATS_TEST_DIRNAME/sweep
}

# check PROFILE DX DY DZ [CX CY CZ]: extrudes by D, compares with the
# profile moved by C (default D); prints "bad N of M" over a 23 x 5 grid
check() {
	"$BIN/dmextrude" -d "$2,$3,$4" "$1" | "$BIN/dmeval" -n 23,5 > "$T/s.txt"
	"$BIN/dmeval" -n 23 "$1" > "$T/c.txt"
	awk -v dx="${5:-$2}" -v dy="${6:-$3}" -v dz="${7:-$4}" '
	function abs(a) { return a < 0 ? -a : a }
	NR == FNR { cx[FNR] = $1; cy[FNR] = $2; cz[FNR] = $3; next }
	NF == 0 { if (j > 0) { row++; j = 0 }; next }
	{
		i = row + 1; v = j / 4; j++; n++
		ex = cx[i] + v * dx; ey = cy[i] + v * dy; ez = cz[i] + v * dz
		tol = 1e-13 * (1 + abs(dx) + abs(dy) + abs(dz))
		if (abs($1 - ex) + abs($2 - ey) + abs($3 - ez) > tol) bad++
	}
	END { printf "bad %d of %d\n", bad, n }' "$T/c.txt" "$T/s.txt"
}

@test "dmextrude: the v = 1 row is the profile moved by the vector, rows between on the segment" {
	for prof in "$S/vase.dm" "$S/quarter.dm"; do
		for d in "0 0 1" "0.5 -2 3" "-1e3 0 0"; do
			run check "$prof" $d
			[ "$output" = "bad 0 of 115" ] || { echo "$prof $d: $output"; false; }
		done
	done
}

@test "dmextrude: the check fails for another vector" {
	run check "$S/vase.dm" 0 0 1 0 0 1.001
	[ "$output" = "bad 92 of 115" ]
}

@test "dmextrude: degree 1 in v, two rows, rational stays rational with the profile's weights" {
	run "$BIN/dmextrude" -d 1,2,3 "$S/quarter.dm"
	[ "$status" -eq 0 ]
	[[ "$output" == *"surface quarter"* ]]
	[[ "$output" == *"degree 2 1"* ]]
	[[ "$output" == *"size 3 2"* ]]
	[ "$(echo "$output" | grep '^cp' | sed -n 3,4p | tr '\n' ';')" = \
	    "cp 2 2 0 0.7071067811865476;cp 3 4 3 0.7071067811865476;" ]
	run "$BIN/dmextrude" -d 1,2,3 "$S/vase.dm"
	[ "$(echo "$output" | grep -c '^cp [^ ]* [^ ]* [^ ]*$')" -eq 14 ]
}

@test "dmextrude: constraints dropped, several curves, deterministic, -o" {
	{ grep -v '^dm' "$S/vase.dm"; echo "point 0.5 1 1 1"; echo "force 0.2 0 1 0"; cat "$S/quarter.dm"; } > "$T/two.dm"
	"$BIN/dmextrude" -d 0,0,2 "$T/two.dm" > "$T/a"
	"$BIN/dmextrude" -d 0,0,2 -o "$T/b" - < "$T/two.dm"
	cmp "$T/a" "$T/b"
	[ "$(grep -c '^surface' "$T/a")" -eq 2 ]
	! grep -q '^point\|^force' "$T/a"
}

@test "dmextrude: a zero vector, a surface input, a bad record: exit 1, one line, nothing on stdout" {
	expect_bad_input "dmextrude: extrusion vector is zero" "" "$BIN/dmextrude" -d 0,0,0 "$S/vase.dm"
	# a component too small for a double reads as 0
	expect_bad_input "dmextrude: extrusion vector is zero" "" "$BIN/dmextrude" -d 0,1e-400,0 "$S/vase.dm"
	"$BIN/dmextrude" -d 0,0,1 "$S/vase.dm" > "$T/s.dm"
	expect_bad_input "dmextrude: $T/s.dm:2: a surface cannot be swept: only curves can" "" \
	    "$BIN/dmextrude" -d 0,0,1 "$T/s.dm"
	printf 'curve\ndegree 2\ncp 0 0 0\ncp 1 1 0\nend\n' > "$T/bad.dm"
	expect_bad_input "dmextrude: $T/bad.dm:" "control points" "$BIN/dmextrude" -d 0,0,1 "$T/bad.dm"
}

@test "dmextrude: usage errors exit 2, -h exits 0" {
	expect_usage "$BIN/dmextrude" "$S/vase.dm"
	for d in 1,2 1,2,z 1,2,3,4 1e400,0,0; do
		expect_usage "$BIN/dmextrude" -d "$d" "$S/vase.dm"
	done
	expect_usage "$BIN/dmextrude" -d 0,0,1 "$S/vase.dm" "$S/vase.dm"
	run "$BIN/dmextrude" -h
	[ "$status" -eq 0 ]
	[[ "$output" == "usage: dmextrude"* ]]
}
