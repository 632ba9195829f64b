#!/usr/bin/env bats
# Every tool's usage is its man page's SYNOPSIS, word for word and line
# for line: -h prints it on standard output, a usage error on standard
# error after the one line that says what is wrong.  Both are compared
# here with the SYNOPSIS as mandoc renders it, so that the two cannot
# drift apart.  A bad option argument is said in one form for every tool:
# "PROG: -X ARG: not WHAT".

bats_require_minimum_version 1.5.0

load bats-helpers

# every tool the Makefile builds: one src/dmNAME.c or src/NAMEtodm.c each
TOOLS=$(cd "$BATS_TEST_DIRNAME/../src" && ls dm*.c *todm.c | sed 's/\.c$//')

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	MAN=$BATS_TEST_DIRNAME/../man
}

# synopsis TOOL: the SYNOPSIS of man/TOOL.1 as the tool prints it, the
# section's indent of 5 replaced by "usage: " on the first line, and the
# continuation lines moved along by as much.  Overstrikes (bold,
# underline) are taken out.
synopsis() {
	mandoc -T ascii -O width=78 "$MAN/$1.1" | sed "s/.$(printf '\b')//g" |
	    awk '/^SYNOPSIS$/ { p = 1; next }
		p && /^$/ { exit }
		p { sub(/^     /, n++ ? "       " : "usage: "); print }'
}

need_mandoc() {
	command -v mandoc >/dev/null || skip "mandoc is not installed"
}

@test "usage: -h prints the man page's SYNOPSIS on standard output" {
	need_mandoc
	for t in $TOOLS; do
		want=$(synopsis "$t")
		[[ "$want" == "usage: $t "* ]] || { echo "$t: no SYNOPSIS in man/$t.1"; false; }
		run --separate-stderr "$BIN/$t" -h
		[ "$status" -eq 0 ] && [ -z "$stderr" ] ||
		    { echo "$t -h: status $status, stderr '$stderr'"; false; }
		[ "$output" = "$want" ] ||
		    { printf '%s -h:\n%s\nman/%s.1:\n%s\n' "$t" "$output" "$t" "$want"; false; }
	done
}

@test "usage: a usage error prints the same SYNOPSIS on standard error" {
	need_mandoc
	for t in $TOOLS; do
		want=$(synopsis "$t")
		# dmwarp takes several files: "a b" would be a rig and a pose
		if [ "$t" = dmwarp ]; then
			run_failing 2 "$BIN/$t" -Z
			[ "${stderr#*$'\n'}" = "$want" ] || { printf '%s -Z:\n%s\n' "$t" "$stderr"; false; }
			run_failing 2 "$BIN/$t" a
			[ "${stderr_lines[0]}" = "dmwarp: a rest file and at least one pose" ]
			[ "${stderr#*$'\n'}" = "$want" ]
			continue
		fi
		# dmdiff compares two files, dminfo reads any number: "a b" is no usage error
		if [ "$t" = dmdiff ] || [ "$t" = dminfo ]; then
			run_failing 2 "$BIN/$t" -Z
			[ "${stderr#*$'\n'}" = "$want" ] || { printf '%s -Z:\n%s\n' "$t" "$stderr"; false; }
			continue
		fi
		for args in "-Z" "a b"; do
			# shellcheck disable=SC2086
			run_failing 2 "$BIN/$t" $args
			[ "${#stderr_lines[@]}" -gt 1 ] && [ "${stderr#*$'\n'}" = "$want" ] ||
			    { printf '%s %s:\n%s\nman/%s.1:\n%s\n' "$t" "$args" "$stderr" "$t" "$want"; false; }
		done
		run_failing 2 "$BIN/$t" a b
		[ "${stderr_lines[0]}" = "$t: one input file at most" ]
	done
}

# bad TOOL OPTION ARG WHAT: TOOL -OPTION ARG is a usage error whose first
# line is "TOOL: -OPTION ARG: not WHAT", followed by the usage.
bad() {
	run_failing 2 "$BIN/$1" "-$2" "$3" || return 1
	local want="$1: -$2 $3: not $4"
	if [ "${stderr_lines[0]}" != "$want" ] || [[ "${stderr_lines[1]}" != "usage: $1 "* ]]; then
		printf 'got:\n%s\nwant:\n%s\nusage: %s ...\n' "$stderr" "$want" "$1"
		return 1
	fi
}

@test "usage: a bad option argument is said as PROG: -X ARG: not WHAT" {
	bad dmsolve a x "a number >= 0"
	bad dmsolve b -1 "a number >= 0"
	bad dmsolve g nan "a number >= 0"
	bad dmsolve k 0 "a number > 0"
	bad dmsolve W 3 "K=W, a constraint number K >= 1 and a weight W > 0"
	bad dmsolve W 0=1 "K=W, a constraint number K >= 1 and a weight W > 0"
	bad dmsolve W 1=-1 "K=W, a constraint number K >= 1 and a weight W > 0"
	bad dmstiff a -1 "a number >= 0"
	bad dmstiff b x "a number >= 0"
	bad dmeval d 25 "an order from 0 to 24"
	bad dmeval n 0 "N or NU,NV, whole numbers from 1 to 1000000000"
	bad dmeval n 3, "N or NU,NV, whole numbers from 1 to 1000000000"
	bad dmeval n 100000,100000 "a grid of at most 1000000000 points"
	bad dmeval t 0.5x "T or U,V"
	bad dmeval p 1,2 "X,Y,Z"
	bad dmdxf n 1,2,3 "N or NU,NV, whole numbers from 1 to 1000000"
	bad dmdxf e 0 "a chord height above 0"
	bad dmsvg s 640x0 "WIDTHxHEIGHT, each from 1 to 20000"
	bad dmsvg v 30 "AZ,EL in degrees"
	bad dmsvg b 1,0,0,1 "XMIN,YMIN,XMAX,YMAX with XMIN < XMAX and YMIN < YMAX"
	bad dmsvg l nothing "a list of surface, polygon, curve, knots, points, constraints, legend, faces, edges, axes, grid, scale, all"
	bad dmrevolve a w "x, y or z"
	bad dmrevolve A 0,0,0,1 "X,Y,Z,DX,DY,DZ"
	bad dmrevolve t 1e999 "an angle in degrees"
	bad dmextrude d 0,0 "DX,DY,DZ"
	bad dmknot e 0 "a tolerance above 0"
	bad dmknot e -1 "a tolerance above 0"
	bad dmknot p 25 "a degree from 1 to 24"
	bad dmknot D w "u or v"
	bad dmknot i 0.5,x "T[,T...], knots in the domain"
	bad dmfit e 0 "a tolerance above 0"
	bad dmfit p 25 "a degree from 1 to 24"
	bad dmfit n 1 "a count from 2 to 50000000"
	bad dmfit m arc "chord, centripetal or uniform"
	bad dmfit l -1 "a number >= 0"
}

# twice TOOL ARGS...: TOOL ARGS < data/circle.dm names standard input twice:
# exit 2, the problem on the first line, then the usage.
twice() {
	local t=$1
	shift
	run_failing 2 "$BIN/$t" "$@" < "$BATS_TEST_DIRNAME/../data/circle.dm" || return 1
	[[ "${stderr_lines[0]}" == "$t: "*"standard input"* ]] &&
	    [[ "${stderr_lines[1]}" == "usage: $t "* ]] ||
	    { echo "$t $*: $stderr"; return 1; }
}

@test "usage: standard input named by two operands is a usage error" {
	twice dmeval -f -
	twice dmeval -f - -
	twice dmsolve -c -
	twice dmsolve -c - -
	twice dmsolve -c "$BATS_TEST_DIRNAME/bad/loose-only.dm" -c - -
	twice dmsolve -c - -c - "$BATS_TEST_DIRNAME/bad/point-at-end.dm"
	# once is fine: the option's file from standard input, FILE named
	local d=$BATS_TEST_DIRNAME
	run --separate-stderr "$BIN/dmeval" -f - "$d/../data/circle.dm" <<< "0.5"
	[ "$status" -eq 0 ] && [ "${#lines[@]}" -eq 1 ]
	run --separate-stderr "$BIN/dmsolve" -x -c - "$d/bad/point-at-end.dm" < "$d/bad/loose-only.dm"
	[ "$status" -eq 0 ] && [[ "$output" == "dm 1"*"curve"* ]]
}

@test "usage: -h into a full disk (/dev/full) is exit 1 and the write error" {
	[ -w /dev/full ] || skip "no /dev/full"
	for t in $TOOLS; do
		run --separate-stderr sh -c 'exec "$1" -h > /dev/full' sh "$BIN/$t"
		[ "$status" -eq 1 ] && [ "$stderr" = "$t: <stdout>: write error: No space left on device" ] ||
		    { echo "$t -h > /dev/full: status $status, stderr '$stderr'"; false; }
	done
}

@test "usage: whole-number option arguments are unsigned digits, as in dm(5)" {
	# dm(5) refuses "degree +3" and " 3": so do the options
	bad dmeval n " 5" "N or NU,NV, whole numbers from 1 to 1000000000"
	bad dmeval n +5 "N or NU,NV, whole numbers from 1 to 1000000000"
	bad dmeval n 5,+5 "N or NU,NV, whole numbers from 1 to 1000000000"
	bad dmeval d +1 "an order from 0 to 24"
	bad dmdxf n " 5" "N or NU,NV, whole numbers from 1 to 1000000"
	bad dmsvg s +640x480 "WIDTHxHEIGHT, each from 1 to 20000"
	bad dmsvg s "640x 480" "WIDTHxHEIGHT, each from 1 to 20000"
	bad dmfit p +3 "a degree from 1 to 24"
	bad dmknot p " 3" "a degree from 1 to 24"
	bad dmloft q +3 "a degree from 1 to 24"
	bad ibltodm p +3 "a degree from 1 to 24"
	# leading zeros are digits, in dm(5) as here
	run --separate-stderr "$BIN/dmeval" -n 05 "$BATS_TEST_DIRNAME/../data/circle.dm"
	[ "$status" -eq 0 ] && [ "${#lines[@]}" -eq 5 ]
}

@test "usage: --help is -h, and --version names the tool, the release and the format, for every tool" {
	v=$(sed -n 's/^#define DM_VERSION "\(.*\)"/\1/p' "$BATS_TEST_DIRNAME/../src/dmversion.h")
	[ -n "$v" ]
	for t in $TOOLS; do
		[ "$("$BIN/$t" --help)" = "$("$BIN/$t" -h)" ]
		run --separate-stderr "$BIN/$t" --version
		[ "$status" -eq 0 ] && [ -z "$stderr" ]
		[ "$output" = "$t $v (dm(5) format 1)" ] || { echo "$t: $output"; false; }
	done
	# after other options too, and not when it is an option's argument
	run "$BIN/dmeval" -n 3 --version
	[ "$status" -eq 0 ]
	run -2 "$BIN/dmeval" -t --help
}

@test "usage: an option after FILE is a usage error that says options come first" {
	for t in $TOOLS; do
		run --separate-stderr "$BIN/$t" "$BATS_TEST_DIRNAME/../data/circle.dm" -h
		[ "$status" -eq 2 ] || { echo "$t: status $status"; false; }
		[ "${stderr_lines[0]}" = "$t: -h after $BATS_TEST_DIRNAME/../data/circle.dm: options come before FILE" ] ||
		    { echo "$t: ${stderr_lines[0]}"; false; }
		[ -z "$output" ]
	done
}

@test "usage: an unknown option and a missing argument are said as PROG: ..., for every tool" {
	for t in $TOOLS; do
		run --separate-stderr "$BIN/$t" -Z
		[ "$status" -eq 2 ] && [ "${stderr_lines[0]}" = "$t: unknown option -Z" ] || { echo "$t: ${stderr_lines[0]}"; false; }
		"$BIN/$t" -h | grep -q -- '-o OUT' || continue	# dmdiff writes no file
		run --separate-stderr "$BIN/$t" -o
		[ "$status" -eq 2 ] && [ "${stderr_lines[0]}" = "$t: -o needs an argument" ] || { echo "$t: ${stderr_lines[0]}"; false; }
	done
}
