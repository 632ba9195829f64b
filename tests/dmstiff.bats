#!/usr/bin/env bats
# dmstiff end to end, against closed forms: the energies of C(t) = (t, 0, 0)
# and C(t) = (t, t^2, 0) as cubic Bezier curves (1/2 int alpha |C'|^2 +
# beta |C''|^2), the degree-1 matrix alpha/h tridiag(-1, 2, -1), and the
# structure every K has (K 1 = 0, symmetric, zero outside the band).

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	# C(t) = (t, t^2, 0): x control points 0 1/3 2/3 1, y 0 0 1/3 1
	cat > "$T/para.dm" <<-'EOF'
	curve para
	degree 3
	cp 0 0 0
	cp 0.3333333333333333 0 0
	cp 0.6666666666666666 0.3333333333333333 0
	cp 1 1 0
	end
	EOF
	cat > "$T/line.dm" <<-'EOF'
	curve line
	degree 3
	cp 0 0 0
	cp 0.3333333333333333 0 0
	cp 0.6666666666666666 0 0
	cp 1 0 0
	end
	EOF
	cat > "$T/deg1.dm" <<-'EOF'
	curve
	degree 1
	knots 0 0 0.25 0.5 0.75 1 1
	cp 0 0 0
	cp 1 0 0
	cp 2 1 0
	cp 3 0 0
	cp 4 0 0
	end
	EOF
	# the curve of Example 1 and one point constraint
	{ data_object ex1-curve.dm; echo 'point 0.5 4 4 0'; } > "$T/ex1.dm"
}

@test "dmstiff -e: energy of the straight line C(t) = t is alpha / 2" {
	run "$BIN/dmstiff" -e "$T/line.dm"
	[ "$status" -eq 0 ]
	echo "$output" | max_within '$1 - 0.5' 1e-14
	run "$BIN/dmstiff" -e -a 3 -b 7 "$T/line.dm"
	echo "$output" | max_within '$1 - 1.5' 1e-14
}

@test "dmstiff -e: energy of C(t) = (t, t^2) is 7/6 alpha + 2 beta" {
	run "$BIN/dmstiff" -e -a 1 -b 1 "$T/para.dm"
	echo "$output" | max_within '$1 - (7 / 6 + 2)' 1e-13
	run "$BIN/dmstiff" -e -a 0.5 -b 0 "$T/para.dm"
	echo "$output" | max_within '$1 - 7 / 12' 1e-13
	run "$BIN/dmstiff" -e -a 0 -b 2 "$T/para.dm"
	echo "$output" | max_within '$1 - 4' 1e-13
}

@test "dmstiff -d: degree 1 is alpha/h tridiag(-1, 2, -1), ends 1; beta has no effect" {
	run "$BIN/dmstiff" -d -a 2 -b 5 "$T/deg1.dm"
	[ "$status" -eq 0 ]
	# alpha / h = 2 / 0.25 = 8
	echo "$output" | awk '{ for (j = 1; j <= NF; j++) {
		i = NR; w = 0
		if (i == j) w = (i == 1 || i == 5) ? 8 : 16
		else if (i - j == 1 || j - i == 1) w = -8
		print $j - w } }' | max_within '$1' 1e-13
}

@test "dmstiff -d: K 1 = 0, K symmetric, zero outside the band |i - j| <= p" {
	run "$BIN/dmstiff" -d "$T/ex1.dm"
	[ "$status" -eq 0 ]
	[ "${#lines[@]}" -eq 6 ]
	# row sums against the row's largest entry
	echo "$output" | awk '{ s = 0; m = 0; for (j = 1; j <= NF; j++) { s += $j; if ($j > m) m = $j }; print s / m }' |
	    max_within '$1' 1e-13
	echo "$output" | awk '{ for (j = 1; j <= NF; j++) a[NR, j] = $j; n = NF }
	    END { for (i = 1; i <= n; i++) for (j = 1; j <= n; j++) {
		print a[i, j] - a[j, i]
		if (i - j > 3 || j - i > 3) print a[i, j] } }' | max_within '$1' 0
}

@test "dmstiff: the block has one row per control point with the band of -d" {
	run "$BIN/dmstiff" -a 2 -b 3 "$T/ex1.dm"
	[ "$status" -eq 0 ]
	echo "$output" | grep -qx 'alpha 2'
	echo "$output" | grep -qx 'beta 3'
	echo "$output" | grep -qx 'band 6 3'
	[ "$(echo "$output" | grep -c '^row ')" -eq 6 ]
	# the constraint record is passed on after the block
	[ "$(echo "$output" | tail -n 1)" = "point 0.5 4 4 0" ]
	# the band equals the upper triangle of the dense matrix
	"$BIN/dmstiff" -d -a 2 -b 3 "$T/ex1.dm" > "$T/dense"
	echo "$output" | awk '$1 == "row" { i = $2 + 1; for (k = 3; k <= NF; k++) print i, i + k - 3, $k }' > "$T/band"
	awk 'NR == FNR { a[FNR, 0] = $0; next } { split(a[$1, 0], r, " "); print r[$2] - $3 }' "$T/dense" "$T/band" |
	    max_within '$1' 0
	# the output reads back: dmeval evaluates it
	echo "$output" | "$BIN/dmeval" -n 3 > /dev/null
}

@test "dmstiff | dmsolve uses the block: the same curve as dmsolve alone" {
	printf 'point 0 0 0 0\npoint 1 8 0 0\n' >> "$T/ex1.dm"
	"$BIN/dmsolve" -a 2 -b 3 -x "$T/ex1.dm" | grep '^cp' > "$T/direct"
	"$BIN/dmstiff" -a 2 -b 3 "$T/ex1.dm" | "$BIN/dmsolve" -x | grep '^cp' > "$T/piped"
	paste "$T/direct" "$T/piped" | awk '{ for (k = 2; k <= 4; k++) print $k - $(k + 4) }' | max_within '$1' 1e-12
}

@test "dmstiff -o FILE writes the file atomically; usage errors exit 2" {
	run "$BIN/dmstiff" -o "$T/out.dm" "$T/ex1.dm"
	[ "$status" -eq 0 ]
	[ -z "$output" ]
	grep -q '^band 6 3$' "$T/out.dm"
	expect_usage "$BIN/dmstiff" -d -e "$T/ex1.dm"
	expect_usage "$BIN/dmstiff" -a -1 "$T/ex1.dm"
	expect_usage "$BIN/dmstiff" -b x "$T/ex1.dm"
	run "$BIN/dmstiff" -h
	[ "$status" -eq 0 ] && [[ $output == "usage: dmstiff "* ]]
}

@test "dmstiff: bad input is exit 1, one line naming file and line, nothing on stdout" {
	printf 'curve\ndegree 3\ncp 0 0 0\ncp 1 1 1\nend\n' > "$T/short.dm"
	expect_bad_input "dmstiff: $T/short.dm:" "" "$BIN/dmstiff" "$T/short.dm"
	straight_curve 5001 > "$T/big.dm"
	expect_bad_input "dmstiff: $T/big.dm:1: " "5000" "$BIN/dmstiff" -d "$T/big.dm"
}

@test "dmstiff -e: a surface is skipped with a line on stderr, the curves' energies written" {
	{ printf 'dm 1\n'; grep -v -e '^#' -e '^dm 1$' "$BATS_TEST_DIRNAME/../data/ex1-curve.dm"
	  printf 'surface s\ndegree 1 1\nsize 2 2\ncp 0 0 0\ncp 0 1 0\ncp 1 0 0\ncp 1 1 1\nend\n'; } > "$T/cs.dm"
	run --separate-stderr "$BIN/dmstiff" -e "$T/cs.dm"
	[ "$status" -eq 0 ]
	[ "$(echo "$output" | wc -l)" -eq 1 ]
	[[ "$stderr" == "dmstiff: $T/cs.dm:"*": -e: surface s skipped: the energy is computed for curves only" ]]
}

@test "dmstiff -e: an unnamed surface's note names its kind and line, no (null)" {
	printf 'dm 1\nsurface\ndegree 1 1\nsize 2 2\ncp 0 0 0\ncp 0 1 0\ncp 1 0 0\ncp 1 1 1\nend\n' > "$T/s.dm"
	run --separate-stderr "$BIN/dmstiff" -e "$T/s.dm"
	[ "$status" -eq 0 ]
	[ -z "$output" ]
	[ "$stderr" = "dmstiff: $T/s.dm:2: -e: surface skipped: the energy is computed for curves only" ]
}
