#!/usr/bin/env bats
# dmiges end to end.  The file is taken apart here in awk from what IGES
# 5.3 says of it (80 columns, the section letter in 73, sequence numbers
# in 74-80, Hollerith strings "nH..."), independently of the writer's
# code; the numbers are compared with the input's as doubles (awk's
# %.17g of both).

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
	"$BIN/dmsolve" "$D/ex4" | "$BIN/dmrevolve" -a y > "$T/pot.dm"
	# a non-planar rational curve with uneven weights and a 3 x 4 surface
	# of degrees 2 and 1 whose points say where they are in the net
	cat > "$T/mix.dm" <<-'EOF'
	curve twist
	degree 2
	knots 0 0 0 0.4 1 1 1
	cp 0 0 0 1
	cp 1 2 3 0.5
	cp 2 -1 1 2
	cp 3 0 -2 1
	end
	surface
	degree 2 1
	size 3 4
	cp 0 0 0
	cp 0 1 0.1
	cp 0 2 0.2
	cp 0 3 0.3
	cp 1 0 1
	cp 1 1 1.1
	cp 1 2 1.2
	cp 1 3 1.3
	cp 2 0 2
	cp 2 1 2.1
	cp 2 2 2.2
	cp 2 3 2.3
	end
	EOF
}

# section X < file.igs: columns 1-72 (1-64 for P) of the X lines, joined
sections() {
	awk -v s="$1" 'substr($0, 73, 1) == s { printf "%s", substr($0, 1, s == "P" ? 64 : 72) }'
}

# params: the parameters of the text on standard input, one a line,
# Hollerith strings as their text, after the record delimiter nothing
params() {
	awk '{ t = t $0 } END {
		n = length(t); i = 1
		while (i <= n) {
			while (substr(t, i, 1) == " ") i++
			if (match(substr(t, i), /^[0-9]+H/)) {
				k = substr(t, i, RLENGTH - 1) + 0
				print substr(t, i + RLENGTH, k); i += RLENGTH + k
				while (substr(t, i, 1) == " ") i++
			} else {
				j = i
				while (j <= n && substr(t, j, 1) != "," && substr(t, j, 1) != ";") j++
				f = substr(t, i, j - i); gsub(/ /, "", f); print f; i = j
			}
			if (substr(t, i, 1) == ";") exit
			i++
		}
	}'
}

# entity K < file.igs: the parameters of the K-th entity (D line 2K-1)
entity() {
	awk -v de=$((2 * $1 - 1)) 'substr($0, 73, 1) == "P" && substr($0, 65, 8) + 0 == de { print substr($0, 1, 64) }' | params
}

@test "layout: 80 columns, the sections in order, sequence numbers from 1, Terminate's counts" {
	"$BIN/dmiges" "$T/pot.dm" > "$T/a.igs"
	"$BIN/dmiges" "$T/mix.dm" >> "$T/b.igs"
	for f in a b; do
		awk '{ if (length($0) != 80) { print "line " NR " has " length($0); bad = 1 }
		    s = substr($0, 73, 1); q = substr($0, 74) + 0
		    if (index("SGDPT", s) < index("SGDPT", last)) { print "order at " NR; bad = 1 }
		    if (q != ++n[s]) { print "seq at " NR; bad = 1 }
		    last = s
		    if (s == "T") t = $0 }
		    END { want = sprintf("S%7dG%7dD%7dP%7d", n["S"], n["G"], n["D"], n["P"])
			if (substr(t, 1, 32) != want || n["T"] != 1) { print "T " t; bad = 1 }
			exit bad }' "$T/$f.igs"
	done
}

@test "Global: all 26 parameters, -U's units, version 11, the dates" {
	for u in mm:2:MM cm:10:CM m:6:M in:1:INCH; do
		IFS=: read -r opt flag name <<< "$u"
		SOURCE_DATE_EPOCH=1765800000 "$BIN/dmiges" -U "$opt" -o "$T/x.igs" "$T/pot.dm"
		sections G < "$T/x.igs" | params > "$T/g"
		[ "$(wc -l < "$T/g")" -eq 26 ]
		[ "$(sed -n 1p "$T/g")" = , ]
		[ "$(sed -n 2p "$T/g")" = ";" ]
		[ "$(sed -n 3p "$T/g")" = pot.dm ]
		[ "$(sed -n 4p "$T/g")" = x.igs ]
		[ "$(sed -n 14p "$T/g")" = "$flag" ]
		[ "$(sed -n 15p "$T/g")" = "$name" ]
		[ "$(sed -n 18p "$T/g")" = 20251215.120000 ]
		[ "$(sed -n 25p "$T/g")" = 20251215.120000 ]
		[ "$(sed -n 23p "$T/g")" = 11 ]
		[ "$(sed -n 24p "$T/g")" = 0 ]
	done
	# the largest coordinate: the pot's rim is at y = 6
	[ "$(sed -n 20p "$T/g")" = 6.00000000055713 ]
	"$BIN/dmiges" "$T/pot.dm" | sections G | params | sed -n 18p | grep -qx 19700101.000000
}

@test "the output is byte for byte the same run to run" {
	"$BIN/dmiges" "$T/pot.dm" > "$T/1.igs"
	"$BIN/dmiges" "$T/pot.dm" > "$T/2.igs"
	cmp "$T/1.igs" "$T/2.igs"
	SOURCE_DATE_EPOCH=86400 "$BIN/dmiges" "$T/pot.dm" > "$T/3.igs"
	! cmp -s "$T/1.igs" "$T/3.igs"
	[ "$(diff "$T/1.igs" "$T/3.igs" | grep -c '^>')" -le 2 ]
}

@test "126: K M, PROP flags, knots, weights, points, V0 V1, normal, as the curve has them" {
	"$BIN/dmiges" "$D/circle.dm" | entity 1 > "$T/c"
	# 126 K=8 M=2 planar closed rational non-periodic
	[ "$(sed -n 1,7p "$T/c" | tr '\n' ' ')" = "126 8 2 1 1 0 0 " ]
	[ "$(sed -n 8,19p "$T/c" | tr '\n' ' ')" = "0. 0. 0. 0.25 0.25 0.5 0.5 0.75 0.75 1. 1. 1. " ]
	[ "$(sed -n 21p "$T/c")" = 0.7071067811865476 ]
	[ "$(sed -n 29,31p "$T/c" | tr '\n' ' ')" = "1. 0. 0. " ]
	[ "$(sed -n 56,60p "$T/c" | tr '\n' ' ')" = "0. 1. 0. 0. 1. " ]
	[ "$(wc -l < "$T/c")" -eq 63 ]	# and the name's pointer: 0 1 3
	"$BIN/dmiges" "$T/mix.dm" | entity 1 > "$T/t"
	# not planar (normal 0 0 0), not closed, rational
	[ "$(sed -n 1,7p "$T/t" | tr '\n' ' ')" = "126 3 2 0 0 0 0 " ]
	[ "$(sed -n 33,35p "$T/t" | tr '\n' ' ')" = "0. 0. 0. " ]
	# a non-rational curve: weights 1, polynomial
	printf 'curve\ndegree 1\ncp 0 0 5\ncp 1 1 5\nend\n' | "$BIN/dmiges" | entity 1 > "$T/l"
	[ "$(sed -n 1,7p "$T/l" | tr '\n' ' ')" = "126 1 1 1 0 1 0 " ]
	[ "$(sed -n 12,13p "$T/l" | tr '\n' ' ')" = "1. 1. " ]
}

@test "128: the net with u fastest, PROP flags, U0 U1 V0 V1" {
	"$BIN/dmiges" "$T/mix.dm" | entity 3 > "$T/s"
	# 128 K1=2 K2=3 M1=2 M2=1, not closed, polynomial, not periodic
	[ "$(sed -n 1,10p "$T/s" | tr '\n' ' ')" = "128 2 3 2 1 0 0 1 0 0 " ]
	# 6 u knots, 6 v knots, 12 weights, then the points: u fastest
	sed -n '35,$p' "$T/s" | head -36 | paste - - - > "$T/pts"
	awk '{ i = (NR - 1) % 3; j = int((NR - 1) / 3)
	    if ($1 != i || $2 != j || $3 != i + j / 10) { print "point " NR ": " $0; bad = 1 } }
	    END { exit bad || NR != 12 }' "$T/pts"
	[ "$(sed -n '71,74p' "$T/s" | tr '\n' ' ')" = "0. 1. 0. 1. " ]
	# the pot: open in u (the section), closed in v (the revolution), rational
	"$BIN/dmiges" "$T/pot.dm" | entity 1 | sed -n 1,10p | tr '\n' ' ' |
	    grep -qx '128 9 8 3 2 0 1 0 0 0 '
}

@test "names: the label holds 8 characters, the 406 form 15 the whole name" {
	printf 'curve a_rather_long_name\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\n' > "$T/n.dm"
	"$BIN/dmiges" "$T/n.dm" > "$T/n.igs"
	[ "$(sed -n 6p "$T/n.igs" | cut -c 57-64)" = a_rather ]
	[ "$(sed -n 7p "$T/n.igs" | cut -c 1-8)" = "     406" ]
	[ "$(sed -n 8p "$T/n.igs" | cut -c 33-40)" = "      15" ]
	entity 2 < "$T/n.igs" | tr '\n' ' ' | grep -qx '406 1 a_rather_long_name '
	entity 1 < "$T/n.igs" | tail -n 3 | tr '\n' ' ' | grep -qx '0 1 3 '
}

@test "bad input: dm(5) errors, a bad SOURCE_DATE_EPOCH, a bad -U" {
	printf 'curve\ndegree 2\ncp 0 0 0\nend\n' > "$T/bad.dm"
	expect_bad_input "dmiges: $T/bad.dm:1: " "control points" "$BIN/dmiges" "$T/bad.dm"
	SOURCE_DATE_EPOCH=yesterday expect_bad_input "dmiges: " "SOURCE_DATE_EPOCH" "$BIN/dmiges" "$T/pot.dm"
	SOURCE_DATE_EPOCH=253402300800 expect_bad_input "dmiges: " "SOURCE_DATE_EPOCH" "$BIN/dmiges" "$T/pot.dm"
	SOURCE_DATE_EPOCH=-1 expect_bad_input "dmiges: " "SOURCE_DATE_EPOCH" "$BIN/dmiges" "$T/pot.dm"
	expect_usage "$BIN/dmiges" -U ft "$T/pot.dm"
	# -o OUT left alone on failure
	echo keep > "$T/out.igs"
	run "$BIN/dmiges" -o "$T/out.igs" "$T/bad.dm"
	[ "$status" -eq 1 ]
	[ "$(cat "$T/out.igs")" = keep ]
}
