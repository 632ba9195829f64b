#!/usr/bin/env bats
# dmreduce: the counts the options promise (the face's 20 sections to 10,
# 29 control points at 67% to 19); -e never lets the measured deviation
# past TOL; a curve with knots inserted comes back; records stay; a
# rational surface stays rational with its weights > 0 and near the
# original under dmeval; errors name the line, nothing on stdout; -o is
# atomic; usage errors.  The deviation itself is checked against brute
# force in tests/unit/test_reduce.c.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
	S=$BATS_TEST_DIRNAME/sweep
	cat > "$T/c.dm" <<-'EOF'
	curve c
	degree 3
	cp 0 0 0
	cp 1 2 0
	cp 2 -1 1
	cp 3 3 0
	cp 4 0 2
	cp 5 1 0
	end
	point 0.5 2.5 1 0.53125
	pin 0.25
	EOF
}

# size FILE: the net sizes of FILE's surfaces, or its curves' control point counts
size() {
	awk '/^size/ { print $2, $3 } /^curve|^surface/ { n = 0; c = /^curve/ } /^cp/ { n++ }
	    /^end/ && c { print n }' "$1"
}

@test "dmreduce: the face's counts: -D v 50% gives 10 sections, -D u 67% 19 points, both 50% 15 x 10" {
	"$BIN/dmloft" "$D/face/sections.dm" > "$T/face.dm"
	[ "$(size "$T/face.dm")" = "29 20" ]
	"$BIN/dmreduce" -D v -n 50% "$T/face.dm" > "$T/d.dm"
	[ "$(size "$T/d.dm")" = "29 10" ]
	"$BIN/dmreduce" -D u -n 67% "$T/face.dm" > "$T/a.dm"
	[ "$(size "$T/a.dm")" = "19 20" ]
	"$BIN/dmreduce" -n 50% "$T/face.dm" > "$T/ab.dm"
	[ "$(size "$T/ab.dm")" = "15 10" ]
	"$BIN/dmreduce" -s -D v -n 10 "$T/face.dm" > "$T/ds.dm"
	[ "$(size "$T/ds.dm")" = "29 10" ]
	# the sections one by one: 29 each, to 19
	"$BIN/dmreduce" -n 67% "$D/face/sections.dm" > "$T/s.dm"
	[ "$(size "$T/s.dm" | sort -u)" = 19 ]
	[ "$(grep -c '^curve' "$T/s.dm")" = 20 ]
}

@test "dmreduce -e TOL: the measured deviation and the bound stay within TOL, with fewer points" {
	for tol in 0.05 0.2; do
		"$BIN/dmreduce" -v -e $tol "$D/face/sections.dm" 2> "$T/err" > "$T/s.dm"
		[ "$(wc -l < "$T/err")" -eq 20 ]
		awk -v tol=$tol -F'; ' '{ split($2, b, " "); split($3, m, " ")
			if (b[3] + 0 > tol || m[5] + 0 > tol) { print "past " tol ": " $0; bad = 1 } }
			END { exit bad }' "$T/err"
	done
	# fewer points in all at the larger tolerance
	[ "$(grep -c '^cp' "$T/s.dm")" -lt 500 ]
}

@test "dmreduce -e TOL: every point of the result lies within TOL of the section it replaces (measured by dmeval, not -v)" {
	# 201 points of each reduced section, each against the 2000 chords
	# of the original nearest in parameter (a polyline inside the curve
	# whose chords sag by less than 1e-4 here: a distance to it is at
	# least the distance to the curve less that)
	for tol in 0.05 0.2; do
		"$BIN/dmreduce" -e $tol "$D/face/sections.dm" > "$T/s.dm"
		"$BIN/dmeval" -n 2001 "$D/face/sections.dm" > "$T/a"
		"$BIN/dmeval" -n 201 "$T/s.dm" > "$T/b"
		awk -v tol=$tol 'function seg(px, py, pz, i,   ax, ay, az, dx, dy, dz, t, l) {
			ax = X[i]; ay = Y[i]; az = Z[i]; dx = X[i + 1] - ax; dy = Y[i + 1] - ay; dz = Z[i + 1] - az
			l = dx * dx + dy * dy + dz * dz; t = l > 0 ? ((px - ax) * dx + (py - ay) * dy + (pz - az) * dz) / l : 0
			t = t < 0 ? 0 : t > 1 ? 1 : t
			return sqrt((px - ax - t * dx)^2 + (py - ay - t * dy)^2 + (pz - az - t * dz)^2) }
		    FNR == 1 { blank = 0; c = 0; k = 0 } NF == 0 { blank++; next }
		    { if (blank >= 2) { c++; k = 0 } blank = 0 }
		    FILENAME == ARGV[1] { X[c, k] = $1; Y[c, k] = $2; Z[c, k] = $3; k++; next }
		    { best = 1e300
		      for (j = 10 * k - 20; j < 10 * k + 20; j++) if (j >= 0 && j < 2000) {
			for (q = 0; q < 2; q++) { X[q] = X[c, j + q]; Y[q] = Y[c, j + q]; Z[q] = Z[c, j + q] }
			d = seg($1, $2, $3, 0); if (d < best) best = d }
		      if (best > worst) worst = best; k++ }
		    END { printf "tol %g: largest distance %.3g over %d sections\n", tol, worst, c + 1
			exit worst > tol + 1e-4 || c != 19 }' "$T/a" "$T/b" >&3
	done
}

@test "dmreduce: knots inserted into a curve go again; -n N of its count is the identity" {
	"$BIN/dmknot" -i 0.2,0.4,0.45,0.8 "$T/c.dm" > "$T/c10.dm"
	"$BIN/dmreduce" -e 1e-9 "$T/c10.dm" > "$T/back.dm"
	[ "$(size "$T/back.dm")" = 6 ]
	"$BIN/dmeval" -n 101 "$T/c.dm" > "$T/a"
	"$BIN/dmeval" -n 101 "$T/back.dm" > "$T/b"
	paste "$T/a" "$T/b" | awk '{ for (i = 1; i <= 3; i++) { d = $i - $(i + 3); if (d < 0) d = -d; if (d > 1e-12) bad = 1 } } END { exit bad }'
	"$BIN/dmreduce" -n 10 "$T/c10.dm" | cmp - "$T/c10.dm"
	"$BIN/dmreduce" -n 100% "$T/c10.dm" | cmp - "$T/c10.dm"
}

@test "dmreduce: records stay with their curve, -v measures at point and pin records" {
	"$BIN/dmknot" -i 0.2,0.4,0.45,0.8 "$T/c.dm" > "$T/c10.dm"
	"$BIN/dmreduce" -v -n 7 "$T/c10.dm" 2> "$T/err" > "$T/r.dm"
	grep -q '^point 0.5 2.5 1 0.53125$' "$T/r.dm"
	grep -q '^pin 0.25$' "$T/r.dm"
	grep -q "curve c: 10 control points, now 7; deviation at most .*; at 2 records: max " "$T/err"
}

@test "dmreduce: a rational surface stays rational, weights > 0, within its bound under dmeval" {
	"$BIN/dmrevolve" -a y "$S/vase.dm" > "$T/pot.dm"
	"$BIN/dmreduce" -v -D v -n 6 "$T/pot.dm" 2> "$T/err" > "$T/r.dm"
	grep -q 'control points, now .* x 6;' "$T/err"
	awk '/^cp/ && NF == 5 && $5 > 0 { ok++ } /^cp/ { n++ } END { exit !(n > 0 && ok == n) }' "$T/r.dm"
	bound=$(sed 's/.*deviation at most \([^;]*\);.*/\1/' "$T/err")
	"$BIN/dmeval" -n 21 "$T/pot.dm" > "$T/a"
	"$BIN/dmeval" -n 21 "$T/r.dm" > "$T/b"
	paste "$T/a" "$T/b" | awk -v b="$bound" 'NF == 6 { d = 0; for (i = 1; i <= 3; i++) d += ($i - $(i + 3)) ^ 2
		if (sqrt(d) > b) { print sqrt(d), b; bad = 1 } } END { exit bad }'
}

@test "dmreduce: the same bytes from a file, a pipe, and twice" {
	"$BIN/dmreduce" -n 50% "$D/face/sections.dm" > "$T/1"
	"$BIN/dmreduce" -n 50% "$D/face/sections.dm" > "$T/2"
	cmp "$T/1" "$T/2"
	"$BIN/dmreduce" -n 50% < "$D/face/sections.dm" | cmp - "$T/1"
}

@test "dmreduce: bad input exits 1 with FILE:LINE, nothing on stdout" {
	expect_bad_input "dmreduce: $T/c.dm:1: 7 control points asked, but there are only 6" "" \
	    "$BIN/dmreduce" -n 7 "$T/c.dm"
	expect_bad_input "dmreduce: $T/c.dm:1: 3 control points are too few for degree 3 (at least 4)" "" \
	    "$BIN/dmreduce" -n 3 "$T/c.dm"
	printf 'curve\ndegree 1\ncp 0 0 0\ncp 1 x 0\nend\n' > "$T/bad.dm"
	expect_bad_input "dmreduce: $T/bad.dm:4: " "" "$BIN/dmreduce" -n 2 "$T/bad.dm"
	printf 'pin 0.5\n' | cat - "$T/c.dm" > "$T/loose.dm"
	expect_bad_input "dmreduce: $T/loose.dm:1: record before any curve" "" "$BIN/dmreduce" -n 5 "$T/loose.dm"
}

@test "dmreduce: -o OUT is written atomically, and left alone when the run fails" {
	"$BIN/dmreduce" -n 5 -o "$T/out" "$T/c.dm"
	"$BIN/dmreduce" -n 5 "$T/c.dm" | cmp - "$T/out"
	echo keep > "$T/out"
	run "$BIN/dmreduce" -o "$T/out" -n 9 "$T/c.dm"
	[ "$status" -eq 1 ]
	[ "$(cat "$T/out")" = keep ]
}

@test "dmreduce: usage errors exit 2, -h exits 0" {
	for args in "" "-n 5 -e 0.1" "-n 0" "-n 0%" "-n 101%" "-n abc" "-n 5.5" "-n %" "-e 0" "-e -1" "-D x" "-n 5 -q"; do
		expect_usage "$BIN/dmreduce" $args "$T/c.dm"
	done
	run "$BIN/dmreduce" -h
	[ "$status" -eq 0 ]
	[[ "$output" == "usage: dmreduce"* ]]
}
