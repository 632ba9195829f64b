#!/usr/bin/env bats
# The face data set (data/face/): the source's published heights are in
# face.ibl exactly as its Table 1 gives them (data/face/table1.txt), and
# the file is the source's layout: 20 sections of 29 points 1 cm apart.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	F=$BATS_TEST_DIRNAME/../data/face
}

# points: "curve point x y z" for every point line of face.ibl.
points() {
	awk '/^begin section/ { c++ } NF == 4 && $1 ~ /^[0-9]+$/ { print c, $1, $2, $3, $4 }' "$F/face.ibl"
}

@test "face.ibl: 20 sections of 29 points, x = point, y = curve, in cm" {
	[ "$(grep -c '^begin section' "$F/face.ibl")" -eq 20 ]
	[ "$(points | wc -l)" -eq 580 ]
	points | awk '$3 != $2 || $4 != $1 { print "bad:", $0; bad = 1 } END { exit bad }'
}

@test "face.ibl: Table 1 of the source, all 32 values, as given" {
	n=0
	while read -r c p x y z; do
		line=$(points | awk -v c="$c" -v p="$p" '$1 == c && $2 == p { print $3, $4, $5 }')
		[ "$line" = "$(printf '%.2f %.2f %s' "$x" "$y" "$z")" ] || { echo "curve $c point $p: '$line', table '$x $y $z'"; false; }
		n=$((n + 1))
	done < <(grep -v '^#' "$F/table1.txt")
	[ "$n" -eq 32 ]
}

@test "face.awk makes face.ibl" {
	cmp <(awk -f "$F/face.awk") "$F/face.ibl"
}

@test "sections.dm is ibltodm -S of face.ibl, and every curve passes through its 29 points" {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	cmp <(grep -v '^#' "$F/sections.dm") <("$BIN/ibltodm" -S "$F/face.ibl")
	# one knot vector for all: compatible as they are
	[ "$(awk '/^curve/ { k = "" } /^knots/ { k = k $0 } /^cp/ && k != "" { print k; k = "" }' "$F/sections.dm" | sort -u | wc -l)" -eq 1 ]
	# each point of curve c by point inversion onto that curve
	points | while read -r c p x y z; do
		awk -v c="s${c}c${c}" '$1 == "curve" { on = ($2 == c) } on' "$F/sections.dm" > "$BATS_TEST_TMPDIR/c.dm"
		"$BIN/dmeval" -p "$x,$y,$z" "$BATS_TEST_TMPDIR/c.dm"
	done | max_within '$5' 1e-12
}

@test "make face: the loft is 29 x 20, every section on the surface to 1e-11, DXF and SVG made" {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	BIN=$BIN run --separate-stderr sh "$F/face.sh" "$BATS_TEST_TMPDIR/out"
	[ "$status" -eq 0 ]
	[[ "$output" == *"surface of 29 x 20 control points, degrees 3 x 3"* ]]
	grep 'max distance' "$BATS_TEST_TMPDIR/out/face-loft.txt" | sed 's/.*max distance //' | max_within '$1' 1e-11
	[ "$(grep -c 'max distance' "$BATS_TEST_TMPDIR/out/face-loft.txt")" -eq 20 ]
	grep -q '^surface' "$BATS_TEST_TMPDIR/out/face.dm"
	grep -q 'EOF' "$BATS_TEST_TMPDIR/out/face.dxf"
	grep -q '<svg' "$BATS_TEST_TMPDIR/out/face.svg"
}

@test "make face-reduce: tests a-d and their naive forms, the nets, the table, DXF and SVG" {
	[ -z "${DM_SANITIZED:-}" ] || skip "the same code as dmreduce.bats, 8 measured runs: too slow under the sanitizers"
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	O=$BATS_TEST_TMPDIR/out
	BIN=$BIN run --separate-stderr sh "$F/reduce.sh" "$O"
	[ "$status" -eq 0 ]
	# the table: a header, a rule and 8 rows with the nets the tests name
	[ "$(grep -c '^| [abcd]s\{0,1\} |' "$O/face-reduce.txt")" -eq 8 ]
	for want in "a 19 x 20" "b 15 x 20" "c 29 x 13" "d 29 x 10" "as 19 x 20" "bs 15 x 20" "cs 29 x 13" "ds 29 x 10"; do
		set -- $want
		grep -q "^| $1 | .* | $2 x $4 |" "$O/face-reduce.txt"
		grep -q "^size $2 $4\$" "$O/face-$1.dm"
		grep -q 'EOF' "$O/face-$1.dxf"
		grep -q '</svg>' "$O/face-$1.svg"
	done
	# every row's measured max within its bound, and both in cm below the face's size
	awk -F' [|] ' '/^[|] [abcd]/ { if ($4 + 0 > $6 + 0 || $6 + 0 > 5) { print; bad = 1 } } END { exit bad }' "$O/face-reduce.txt"
	# the naive way is never better than the projection here, in the largest distance
	awk -F' [|] ' '/^[|] [abcd] / { m[$1] = $4 } /^[|] [abcd]s / { s[substr($1, 1, 3)] = $4 }
	    END { for (k in m) if (s[k] + 0 < m[k] + 0) { print k; bad = 1 }; exit bad }' "$O/face-reduce.txt"
	grep -c '<svg' "$O/face-reduce.svg" | grep -qx 6
}
