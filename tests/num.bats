#!/usr/bin/env bats
# Number text end to end: the generated power-of-ten table is
# what its generator writes; numbers spelt in every form the contract
# allows are read exactly and printed in the shortest form (expected text
# worked out by hand from dm(5) and num.h); malformed numbers are errors.
# The exhaustive checks against printf and strtod are tests/unit/test_num.c.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	ROOT=$BATS_TEST_DIRNAME/..
}

# a degree-1 curve from (A) at t = 0 to (B) at t = 1
line_curve() {
	printf 'curve l\ndegree 1\ncp %s\ncp %s\nend\n' "$1" "$2" > "$T/l.dm"
}

@test "numtab.h is what its generator makes" {
	cc -std=c11 -o "$T/numtab" "$ROOT/src/lib/base/gen/numtab.c"
	"$T/numtab" > "$T/numtab.h"
	cmp "$T/numtab.h" "$ROOT/src/lib/base/numtab.h"
}

@test "every spelling of a number reads exactly and prints shortest" {
	# 0.1 written out exactly; 1 + 2^-53, halfway between 1 and the next
	# double, rounds to even: 1
	line_curve "1. .5 +2e0" \
	    "0.1000000000000000055511151231257827021181583404541015625 3E-0 1.00000000000000011102230246251565404236316680908203125"
	run "$BIN/dmeval" -t 0 -t 1 "$T/l.dm"
	[ "$status" -eq 0 ]
	[ "${lines[0]}" = "1 0.5 2" ]
	[ "${lines[1]}" = "0.1 3 1" ]
}

@test "a hair above the halfway point rounds up" {
	line_curve "1.000000000000000111022302462515654042363166809082031250001 0 0" "0 0 0"
	run "$BIN/dmeval" -t 0 "$T/l.dm"
	[ "$status" -eq 0 ]
	[ "$output" = "1.0000000000000002 0 0" ]
}

@test "layout: plain from 1e-5 to below 1e17, e notation outside" {
	line_curve "0.00001 0.000001 12345678901234567" "1e17 2.5e-7 5e-324"
	run "$BIN/dmeval" -t 0 -t 1 "$T/l.dm"
	[ "$status" -eq 0 ]
	[ "${lines[0]}" = "0.00001 1e-06 12345678901234568" ]
	[ "${lines[1]}" = "1e+17 2.5e-07 5e-324" ]
}

@test "a number token of 3000 characters reads exactly" {
	long=$(awk 'BEGIN { s = "1."; for (i = 0; i < 2998; i++) s = s "0"; print s }')
	[ "${#long}" -eq 3000 ]
	line_curve "$long 0 0" "0 0 0"
	run "$BIN/dmeval" -t 0 "$T/l.dm"
	[ "$status" -eq 0 ]
	[ "$output" = "1 0 0" ]
}

# bad_number CP1 CP2 LINE WORD: the curve with these control points fails
# as bad input at LINE, and the message says WORD
bad_number() {
	line_curve "$1" "$2"
	expect_bad_input "dmeval: $T/l.dm:$3: " "$4" "$BIN/dmeval" -t 0 "$T/l.dm"
}

@test "bad input: hexadecimal float" {
	bad_number "0x1p0 0 0" "0 0 0" 3 number
}

@test "bad input: nan" {
	bad_number "nan 0 0" "0 0 0" 3 number
}

@test "bad input: inf" {
	bad_number "0 0 0" "0 -inf 0" 4 number
}

@test "bad input: trailing junk" {
	bad_number "0 0 1.5x" "0 0 0" 3 number
}

@test "bad input: exponent without digits" {
	bad_number "0 1e+ 0" "0 0 0" 3 number
}

@test "bad input: a number that overflows a double" {
	bad_number "0 0 0" "1.7976931348623159e308 0 0" 4 range
}

@test "a stream a tool wrote, read and written again, gives back the same bytes" {
	awk 'BEGIN { srand(8); print "curve r"; print "degree 3"
		for (i = 0; i < 300; i++)
			printf "cp %.17g %.17g %.17g\n", rand() * 10 ^ int(rand() * 40 - 20),
			    -rand(), rand() * 1e-300 / 1e10
		print "end" }' > "$T/r.dm"
	"$BIN/dmstiff" -a 1 -b 0.5 "$T/r.dm" > "$T/a.dm"
	awk '{ print } /^end$/ { exit }' "$T/a.dm" > "$T/a-curve.dm"
	"$BIN/dmstiff" -a 1 -b 0.5 "$T/a-curve.dm" > "$T/b.dm"
	cmp "$T/a.dm" "$T/b.dm"
	# and the numbers are the ones given: awk reads both as doubles (+ 0:
	# compare as numbers, not as text)
	grep '^cp' "$T/r.dm" > "$T/r.cp"
	grep '^cp' "$T/a-curve.dm" > "$T/a.cp"
	paste -d ' ' "$T/r.cp" "$T/a.cp" | awk '{
		n++; if ($2 + 0 != $6 + 0 || $3 + 0 != $7 + 0 || $4 + 0 != $8 + 0) bad++ }
		END { exit !(n == 300 && bad == 0) }'
}
