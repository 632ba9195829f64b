#!/usr/bin/env bats
# igestodm end to end: dm -> IGES -> dm gives the same doubles (compared
# as awk's %.17g of every number, so the text's form does not matter);
# files written here by hand in IGES's layout read as the standard says;
# every kind of broken file is an error at its line with nothing on
# standard output.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
	printf 'curve line\ndegree 1\ncp 0 0 0\ncp 4 0 0\nend\n' > "$T/line.dm"
	"$BIN/dmiges" "$T/line.dm" > "$T/line.igs"
}

@test "round trip: dm -> IGES -> dm gives the same numbers, bit for bit" {
	"$BIN/dmsolve" "$D/ex4" | "$BIN/dmrevolve" -a y > "$T/pot.dm"
	"$BIN/dmiges" "$T/pot.dm" | "$BIN/igestodm" > "$T/back.dm"
	cmp "$T/pot.dm" "$T/back.dm"
	for f in ex1 ex2 ex3 ex4; do
		"$BIN/dmsolve" "$D/$f" > "$T/$f.dm"
		"$BIN/dmiges" "$T/$f.dm" | "$BIN/igestodm" | numbers > "$T/b"
		numbers < "$T/$f.dm" | diff - "$T/b"
	done
	"$BIN/dmloft" "$D/face/sections.dm" > "$T/face.dm"
	"$BIN/dmiges" "$T/face.dm" | "$BIN/igestodm" | numbers > "$T/b"
	numbers < "$T/face.dm" | diff - "$T/b"
	grep -v '^#' "$D/circle.dm" > "$T/circle.dm"
	"$BIN/dmiges" "$T/circle.dm" | "$BIN/igestodm" | numbers > "$T/b"
	numbers < "$T/circle.dm" | diff - "$T/b"
	for seed in 1 2 3 4 5; do
		random $seed > "$T/r.dm"
		"$BIN/dmiges" "$T/r.dm" | "$BIN/igestodm" | numbers > "$T/b"
		numbers < "$T/r.dm" | diff - "$T/b"
	done
	[ "$(grep -c '^cp' "$T/r.dm")" -gt 20 ]
}

@test "round trip: a rational object with all weights 1 comes back non-rational, the same numbers" {
	printf 'curve\ndegree 1\ncp 0 0 0 1\ncp 1 0 0 1\nend\n' | "$BIN/dmiges" | "$BIN/igestodm" > "$T/o"
	grep -qx 'cp 0 0 0' "$T/o"
	grep -qx 'cp 1 0 0' "$T/o"
}

# igesfile: an IGES file of the entities on standard input, one a line
# "TYPE FORM STATUS TRANSFORM LABEL PARAMETERS", laid out as IGES 5.3
# says, here and not by dmiges
igesfile() {
	awk -v g="${G:-1H,,1H;;}" 'BEGIN { printf "%-72sS%7d\n", "by hand", 1; printf "%-72sG%7d\n", g, 1 }
	{ ty[NR] = $1; fo[NR] = $2; st[NR] = $3; tr[NR] = $4; la[NR] = ($5 == "-" ? "" : $5); pa[NR] = $6 }
	END { p = 1
		for (i = 1; i <= NR; i++) {
			n = int((length(pa[i]) + 63) / 64); first[i] = p; cnt[i] = n; p += n
			printf "%8d%8d%8d%8d%8d%8d%8d%8d%8sD%7d\n", ty[i], first[i], 0, 0, 0, 0, tr[i], 0, st[i], 2 * i - 1
			printf "%8d%8d%8d%8d%8d%8s%8s%8s%8dD%7d\n", ty[i], 0, 0, cnt[i], fo[i], "", "", la[i], 0, 2 * i
		}
		q = 0
		for (i = 1; i <= NR; i++)
			for (k = 0; k < cnt[i]; k++)
				printf "%-64s%8dP%7d\n", substr(pa[i], 64 * k + 1, 64), 2 * i - 1, ++q
		printf "S%7dG%7dD%7dP%7d%40sT%7d\n", 1, 1, 2 * NR, q, "", 1 }'
}

@test "110, 100, 124: a segment, arcs, a matrix; the others skipped, each with a warning" {
	igesfile > "$T/h.igs" <<-'EOF'
	110 0 00000000 0 seg 110,1.,2.,3.,4.,5.,6.;
	100 0 00000000 0 half 100,0.5,1.,1.,3.,1.,-1.,1.;
	100 0 00000000 7 circ 100,0.,0.,0.,2.,0.,2.,0.;
	124 0 00000000 0 - 124,0.,-1.,0.,10.,1.,0.,0.,20.,0.,0.,1.,30.;
	144 0 00000000 0 - 144,1,0,0,0;
	110 1 00000000 0 ray 110,0.,0.,0.,1.,0.,0.;
	EOF
	run --separate-stderr "$BIN/igestodm" "$T/h.igs"
	[ "$status" -eq 0 ]
	[ "${#stderr_lines[@]}" -eq 2 ]
	[ "${stderr_lines[0]}" = "igestodm: $T/h.igs:11: entity 144 (form 0) at D9 skipped" ]
	[ "${stderr_lines[1]}" = "igestodm: $T/h.igs:13: entity 110 (form 1) at D11 skipped" ]
	echo "$output" > "$T/h.dm"
	[ "$(grep -c '^curve' "$T/h.dm")" -eq 3 ]
	"$BIN/dmeval" -t 0 -t 1 "$T/h.dm" | awk NF > "$T/e"
	# the segment's ends; the half circle about (1, 1) at z = 0.5 from
	# (3, 1) to (-1, 1) through (1, 3); the circle of radius 2 turned by
	# the matrix (x, y) -> (10 - y, 20 + x), z + 30
	[ "$(sed -n 1,2p "$T/e" | tr '\n' ' ')" = "1 2 3 4 5 6 " ]
	[ "$(sed -n 3p "$T/e")" = "3 1 0.5" ]
	"$BIN/dmeval" -n 101 "$T/h.dm" | awk 'NF' > "$T/arcs0"
	sed -n 102,303p "$T/arcs0" > "$T/arcs"
	sed -n 1,101p "$T/arcs" | max_within 'sqrt(($1 - 1)^2 + ($2 - 1)^2) - 2 + ($3 - 0.5)^2' 1e-14
	sed -n 1,101p "$T/arcs" | awk '$2 < 1 - 1e-14 { exit 1 }'
	sed -n 102,202p "$T/arcs" | max_within 'sqrt(($1 - 10)^2 + ($2 - 20)^2) - 2 + ($3 - 30)^2' 1e-13
	"$BIN/dmeval" -t 0.5 "$T/h.dm" | awk NF | sed -n 2p | max_within 'sqrt(($1 - 1)^2 + ($2 - 3)^2 + ($3 - 0.5)^2)' 1e-15
	grep -qx 'curve seg' "$T/h.dm"
	grep -qx 'curve half' "$T/h.dm"
	grep -qx 'curve circ' "$T/h.dm"
}

@test "names: the 406 form 15 before the label; a parameter-space curve skipped" {
	printf 'curve a_rather_long_name\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\n' | "$BIN/dmiges" > "$T/n.igs"
	"$BIN/igestodm" "$T/n.igs" | grep -qx 'curve a_rather_long_name'
	igesfile > "$T/p.igs" <<-'EOF'
	126 0 00010500 0 uv 126,1,1,1,0,1,0,0.,0.,1.,1.,1.,1.,0.,0.,0.,1.,1.,0.,0.,1.,0.,0.,1.;
	126 0 00000000 0 my#name 126,1,1,1,0,1,0,0.,0.,1.,1.,1.,1.,0.,0.,0.,1.,1.,0.,0.,1.;
	EOF
	run --separate-stderr "$BIN/igestodm" "$T/p.igs"
	[ "$status" -eq 0 ]
	[ "$stderr" = "igestodm: $T/p.igs:3: entity 126 at D1 skipped: a curve in a surface's parameter space" ]
	[ "$(echo "$output" | grep -c '^curve')" -eq 1 ]
	echo "$output" | grep -qx 'curve my_name'
}

@test "102: the curves joined, degrees raised, ranges end to end, the joints C0; the dependent ones its parts only" {
	igesfile > "$T/c.igs" <<-'EOF'
	102 0 00000000 0 comp 102,3,3,5,7;
	110 0 00010000 0 - 110,0.,0.,0.,1.,0.,0.;
	100 0 00010000 0 - 100,0.,1.,1.,1.,0.,2.,1.;
	126 0 00010000 0 - 126,2,2,0,0,0,0,0.,0.,0.,1.,1.,1.,2.,2.,4.,2.,1.,0.,3.,2.,0.,3.,3.,0.,0.,1.;
	EOF
	run --separate-stderr "$BIN/igestodm" "$T/c.igs"
	[ "$status" -eq 0 ]
	[ -z "$stderr" ]
	# the segment raised to degree 2, the quarter arc about (1, 1) from (1, 0)
	# to (2, 1), the rational quadratic from (2, 1): knots 0 1 2 3, each
	# joint twice; the last curve's weights scaled to meet the arc's end weight 1
	[ "$output" = "$(printf 'dm 1\ncurve comp\ndegree 2\nknots 0 0 0 1 1 2 2 3 3 3\ncp 0 0 0 1\ncp 0.5 0 0 1\ncp 1 0 0 1\ncp 2 2.220446049250313e-16 0 0.7071067811865476\ncp 2 1 0 1\ncp 3 2 0 1\ncp 3 3 0 2\nend')" ]
	# the same points as the curves on their own, at the shifted parameters
	echo "$output" > "$T/c.dm"
	"$BIN/dmeval" -t 0.25 -t 1.5 -t 2.75 "$T/c.dm" | awk NF > "$T/got"
	igesfile > "$T/m.igs" <<-'EOF'
	110 0 00000000 0 - 110,0.,0.,0.,1.,0.,0.;
	100 0 00000000 0 - 100,0.,1.,1.,1.,0.,2.,1.;
	126 0 00000000 0 - 126,2,2,0,0,0,0,0.,0.,0.,1.,1.,1.,2.,2.,4.,2.,1.,0.,3.,2.,0.,3.,3.,0.,0.,1.;
	EOF
	"$BIN/igestodm" "$T/m.igs" > "$T/m.dm"
	"$BIN/dmeval" -t 0.25 -t 0.5 -t 0.75 "$T/m.dm" | awk NF | awk 'NR == 1 || NR == 5 || NR == 9' > "$T/want"
	paste "$T/want" "$T/got" | max_within '($1 - $4)^2 + ($2 - $5)^2 + ($3 - $6)^2' 1e-30
	# curves independent of it (subordinate switch 0) are also curves of their own
	sed '5s/00010000/00000000/' "$T/c.igs" | "$BIN/igestodm" | grep -c '^curve' | grep -qx 2
}

@test "102: curves that do not meet within the resolution, a curve not read, a parameter-space composite" {
	# 1e-10 apart: within 1e-9 of the largest coordinate (no resolution in the Global section)
	igesfile > "$T/near.igs" <<-'EOF'
	102 0 00000000 0 - 102,2,3,5;
	110 0 00010000 0 - 110,0.,0.,0.,1.,0.,0.;
	110 0 00010000 0 - 110,1.0000000001,0.,0.,2.,0.,0.;
	EOF
	"$BIN/igestodm" "$T/near.igs" | grep -qx 'cp 1 0 0'
	sed 's/1\.0000000001/1.0000100000/' "$T/near.igs" > "$T/gap.igs"
	expect_bad_input "igestodm: $T/gap.igs:3: " "entity 102 at D1: its curve 2 (D5) begins 0.000010000000000065512 from where curve 1 ends, more than 2e-09" "$BIN/igestodm" "$T/gap.igs"
	# the Global section's resolution (parameter 19) is the tolerance when it is given
	G='1H,,1H;,,,,,32,38,6,308,15,,1.,2,2HMM,1,0.01,,1.E-4;' igesfile > "$T/res.igs" <<-'EOF'
	102 0 00000000 0 - 102,2,3,5;
	110 0 00010000 0 - 110,0.,0.,0.,1.,0.,0.;
	110 0 00010000 0 - 110,1.00001,0.,0.,2.,0.,0.;
	EOF
	"$BIN/igestodm" "$T/res.igs" | grep -qx 'knots 0 0 1 2 2'
	igesfile > "$T/conic.igs" <<-'EOF'
	102 0 00000000 0 - 102,2,3,5;
	110 0 00010000 0 - 110,0.,0.,0.,1.,0.,0.;
	104 0 00010000 0 - 104,1.,0.,1.,0.,0.,-1.,0.,1.,0.,1.,0.;
	EOF
	run --separate-stderr "$BIN/igestodm" "$T/conic.igs"
	[ "$status" -eq 0 ]
	[ "${stderr_lines[0]}" = "igestodm: $T/conic.igs:3: entity 102 at D1 skipped: its curve at D5 is not one read (126, 110, 100)" ]
	[ "${stderr_lines[1]}" = "igestodm: $T/conic.igs:7: entity 104 (form 0) at D5 skipped" ]
	[ "$(echo "$output" | grep -c '^curve')" -eq 1 ]
	sed '3s/00000000D/00000500D/' "$T/near.igs" | "$BIN/igestodm" 2>&1 >/dev/null |
	    grep -qx "igestodm: <stdin>:3: entity 102 at D1 skipped: a curve in a surface's parameter space"
	printf '102 0 00000000 0 - 102,1,2;\n110 0 00010000 0 - 110,0.,0.,0.,1.,0.,0.;\n' | igesfile |
	    bad even 7 "entity 102 at D1: pointer 2 names no directory entry"
	echo '102 0 00000000 0 - 102,1,9;' | igesfile | bad past 5 "a curve's pointer 9, not a whole number from 1 to 1"
	echo '102 0 00000000 0 - 102,0;' | igesfile | bad n0 5 "N (the number of curves) 0"
}

# bad NAME LINE WORD < file: igestodm fails at LINE, the message has WORD
bad() {
	cat > "$T/$1.igs"
	expect_bad_input "igestodm: $T/$1.igs:$2: " "$3" "$BIN/igestodm" "$T/$1.igs"
}

@test "bad input: the file's structure" {
	L=$T/line.igs
	head -n 6 "$L" | bad trunc 6 "ends before its terminate line"
	: > "$T/empty.igs"
	expect_bad_input "igestodm: $T/empty.igs: " "ends before" "$BIN/igestodm" "$T/empty.igs"
	sed '3s/ G      1/G      1/' "$L" | bad short 3 "79 columns"
	sed '3s/$/ /' "$L" | bad long 3 "81 columns"
	sed '5s/D      1$/X      1/' "$L" | bad letter 5 "not a section letter"
	sed '5s/D      1$/C      1/' "$L" | bad compressed 5 "compressed or binary"
	sed '6s/D      2$/D      3/' "$L" | bad seq 6 "sequence number 3"
	sed '2{h;d};4G' "$L" | bad order 4 "a S line after the G section"
	cat "$L" "$L" | bad after 13 "after the terminate line"
	sed '$s/P      3/P      4/' "$L" | bad term 12 "counts 4 P lines"
	sed '5s/^     126/     12x/' "$L" | bad field 5 "entity type '     12x' is not an integer"
	sed '6s/^     126/     110/' "$L" | bad type2 6 "entity type 110, the line before says 126"
	sed '10s/1,3;/1,3,/' "$L" | bad noend 9 "entity at D1: its parameter data does not end in ';'"
	# the 406's parameter pointer past the end of the section
	sed '11d; $s/P      3/P      2/' "$L" | bad past 7 "parameter pointer P3 is past the end (2 parameter lines)"
	sed '5s/       1       0/      99       0/' "$L" | bad ptr 9 "its directory entry says P99"
	sed '6s/       2       0  /       3       0  /' "$L" | bad count 9 "has 2 parameter lines, its directory entry says 3"
	sed '11s/       3P/       5P/' "$L" | bad nosuch 11 "directory pointer 5 names no entity"
}

@test "bad input: parameters, Hollerith strings, knots, weights" {
	L=$T/line.igs
	sed 's/7Hline.dm,1H-/9Hline.dm,1H-/' "$L" | bad gholl 3 "string of 9 characters followed by 'H'"
	sed '4s/15H19700101.000000,;  /15H19700101.000000,   /' "$L" | bad gend 4 "does not end in ';'"
	sed 's/4Hline;/6Hline;/' "$L" | bad hlong 11 "does not end in ';'"
	sed 's/4Hline;/3Hline;/' "$L" | bad hshort 11 "a string is followed by 'e', not a delimiter"
	sed 's/4Hline; /60Hline;/' "$L" | bad hpast 11 "a string runs"
	sed '9s/126,1,1,1,0,1,0,0\.,/126,1,1,1,0,1,0,0x,/' "$L" | bad nan 9 "parameter '0x' is not a number"
	sed 's/1\.,1\.,1\.,1\.,0\./1.,1.,1.,0.,0./' "$L" | bad w0 9 "entity 126 at D1: weight 0 <= 0"
	sed 's/1\.,1\.,1\.,1\.,0\./1.,1.,1.,-2,0./' "$L" | bad wneg 9 "weight -2 <= 0"
	# a knot too many: the count of parameters gives it away
	echo '126 0 00000000 0 - 126,1,1,1,0,1,0,0.,0.,1.,1.,1.,1.,1.,0.,0.,0.,4.,0.,0.,0.,1.,0.,0.,1.;' |
	    igesfile | bad knots 5 "25 parameters where its counts give 21 (or 3 more, the normal)"
	sed '9s/126,1,1,1,0,1,0,0\.,0\.,1\.,1\.,/126,1,1,1,0,1,0,0.,1.,0.,1.,/' "$L" | bad kdec 9 "entity 126 at D1: knots decrease"
	sed '9s/126,1,1,/126,1,0,/' "$L" | bad deg0 9 "degree M 0, not a whole number from 1 to 24"
	one='126 0 00000000 0 - 126,1,1,1,0,1,0,0.,0.,1.,1.,1.,1.,0.,0.,0.,4.,0.,0.,0.,1.;'
	echo "${one/126,1,1,/126,1,25,}" | igesfile | bad deg25 5 "degree M 25"
	echo "${one/126,1,1,/126,1.5,1,}" | igesfile | bad kfrac 5 "K (the last control point's index) 1.5"
	echo "${one/126,1,1,/126,50000000,1,}" | igesfile | bad kbig 5 "not a whole number from 1 to 49999999"
	echo "${one/126,1,1,/126,1,1,4H1234,}" | igesfile | bad str 5 "parameter 3 is a string"
	echo '126 0 00000000 0 - 126,1;' | igesfile | bad few 5 "entity 126 at D1: 2 parameters, too few to hold its counts"
	echo '128 0 00000000 0 - 128,1,1,1;' | igesfile | bad few128 5 "entity 128 at D1: 4 parameters, too few"
	sed '9s/^126,/110,/' "$L" | bad ptype 9 "entity at D1 is type 126, its parameter data says 110"
	echo "${one%0.,1.;}0.,2.;" | igesfile | bad range 5 "parameter range [0, 2] outside the knots' domain [0, 1]"
	sed -E '5s/^(.{48}).{8}/\1       3/' "$L" |
	    bad matrix 5 "transformation matrix pointer 3 names no entity 124"
}

@test "bounded memory and time: 100 MB of parameter data, and counts that claim 50 million points" {
	[ -n "$DM_SANITIZED" ] || LIMIT="ulimit -v 131072;"
	# one skipped entity of 1.3 million parameter lines
	awk 'BEGIN { n = 1300000; printf "%-72sS%7d\n", "big", 1; printf "%-72sG%7d\n", ",;", 1
		printf "%8d%8d%8d%8d%8d%8d%8d%8d%8sD%7d\n", 314, 1, 0, 0, 0, 0, 0, 0, "00000000", 1
		printf "%8d%8d%8d%8d%8d%8s%8s%8s%8dD%7d\n", 314, 0, 0, n, 0, "", "", "", 0, 2
		for (i = 1; i <= n; i++) printf "%-64s%8dP%7d\n", (i == 1 ? "314," : "") "1.,1.,1.,", 1, i
		printf "S%7dG%7dD%7dP%7d%40sT%7d\n", 1, 1, 2, n, "", 1 }' > "$T/big.igs"
	[ "$(wc -c < "$T/big.igs")" -gt 100000000 ]
	run --separate-stderr sh -c "$LIMIT exec timeout 60 '$BIN/igestodm' '$T/big.igs'"
	[ "$status" -eq 0 ]
	[ "$stderr" = "igestodm: $T/big.igs:3: entity 314 (form 0) at D1 skipped" ]
	rm "$T/big.igs"
	# K claims 49999999 points, the data stops after a line
	igesfile > "$T/claim.igs" <<-'EOF'
	126 0 00000000 0 - 126,49999999,3,0,0,1,0,0.,0.,0.,0.,1.,1.,1.,1.;
	EOF
	run --separate-stderr sh -c "$LIMIT exec '$BIN/igestodm' '$T/claim.igs'"
	[ "$status" -eq 1 ]
	[ -z "$output" ]
	[[ "$stderr" == *"claim.igs:5: entity 126 at D1: 15 parameters where its counts give 250000013"* ]]
}

@test "a property pointer out of any range (1e300) names nothing: no float-to-int overflow" {
	igesfile > "$T/pp.igs" <<-'EOF2'
	126 0 00000000 0 far 126,1,1,1,0,1,0,0.,0.,1.,1.,1.,1.,0.,0.,0.,1.,1.,0.,0.,1.,0.,0.,1.,0,1,1.E300;
	EOF2
	run --separate-stderr "$BIN/igestodm" "$T/pp.igs"
	[ "$status" -eq 0 ]
	[ -z "$stderr" ]
	echo "$output" | grep -qx 'curve far'
}
