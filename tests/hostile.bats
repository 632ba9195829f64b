#!/usr/bin/env bats
# Hostile input: every case of tests/bad/EXPECT (see the comment
# at its top), generated extremes (a 10 MB line, lines at the length
# limit), and output safety (a full disk, a closed pipe, -o FILE kept on
# failure).  Every run has a hang guard (timeout, not a speed assertion)
# and, outside the sanitizer builds, a memory ceiling (ulimit -v): no case
# may need more than a small fixed amount of memory.

setup() {
	cd "$BATS_TEST_DIRNAME/.." || return 1
	T=$(mktemp -d "${BATS_TMPDIR:-/tmp}/hostile.XXXXXX")
	# the sanitizer and valgrind builds are slower and reserve terabytes
	# of address space: more time, no ulimit -v (DM_SANITIZED=1)
	if [ -n "$DM_SANITIZED" ]; then
		LIMIT_SECS=120
	else
		LIMIT_SECS=5
	fi
	LIMIT_KB=262144
}

teardown() {
	rm -rf "$T"
}

# bounded STDIN OUT ERR CMD...: run CMD with the hang guard and the memory
# ceiling; sets st to its exit status (124: it hung).
bounded() {
	local in=$1 out=$2 err=$3
	shift 3
	st=0
	(
		[ -n "$DM_SANITIZED" ] || ulimit -v "$LIMIT_KB"
		exec timeout "$LIMIT_SECS" "$@"
	) < "$in" > "$out" 2> "$err" || st=$?
}

# check_case FILE COMMAND STATUS MESSAGE: run one case of EXPECT; prints
# what is wrong and returns 1, or returns 0.
check_case() {
	local file=$1 cmd=$2 want=$3 msg=$4 path=tests/bad/$1 in=/dev/null
	local tool w got nlines
	local -a args=()

	[ -f "$path" ] || { echo "$file: no such file in tests/bad"; return 1; }
	set -f
	for w in $cmd; do
		case $w in
		'<@') in=$path ;;
		'@') args+=("$path") ;;
		*) args+=("$w") ;;
		esac
	done
	set +f
	tool=${args[0]}
	case " $cmd " in
	*' @ '* | *' <@ '*) ;;
	*) args+=("$path") ;;
	esac
	args[0]=$BIN/$tool
	bounded "$in" "$T/out" "$T/err" "${args[@]}"
	got=$(cat "$T/err")
	if [ "$st" -eq 124 ]; then
		echo "$file ($cmd): no end within $LIMIT_SECS s"
		return 1
	fi
	if [ "$st" -ne "$want" ]; then
		echo "$file ($cmd): exit $st, want $want; stderr: $got"
		return 1
	fi
	if [ "$want" -eq 0 ]; then
		if [ -s "$T/err" ]; then
			echo "$file ($cmd): exit 0 with a message: $got"
			return 1
		fi
		if grep -Eq '(^|[^a-z])-?(nan|inf)([^a-z]|$)' "$T/out"; then
			echo "$file ($cmd): nan or inf in the output"
			return 1
		fi
		return 0
	fi
	if [ -s "$T/out" ]; then
		echo "$file ($cmd): failed but wrote $(wc -c < "$T/out") bytes to stdout"
		return 1
	fi
	nlines=$(wc -l < "$T/err")
	if [ "$nlines" -ne 1 ]; then
		echo "$file ($cmd): $nlines lines on stderr, want 1: $got"
		return 1
	fi
	# "FILE:LINE: words": the diagnostic starts with FILE:LINE and holds
	# the words; else it holds MESSAGE somewhere
	local re='^([^ ]*:[0-9]+): (.*)$' head= rest=$msg
	if [[ $msg =~ $re ]]; then
		head=${BASH_REMATCH[1]//@/$path}": "
		rest=${BASH_REMATCH[2]}
	fi
	rest=${rest//@/$path}
	case $got in
	"$tool: $head"*"$rest"*) ;;
	*)
		echo "$file ($cmd): stderr '$got' is not '$tool: $head...$rest...'"
		return 1
		;;
	esac
	# dm(5): the diagnostic names the file and the line
	if [ "$st" -eq 1 ] && ! printf '%s\n' "$got" | grep -Eq "^$tool: [^ ]+:[0-9]+: "; then
		echo "$file ($cmd): no FILE:LINE in '$got'"
		return 1
	fi
	return 0
}

# every_case KIND: run the cases of EXPECT, KIND "fixed" (no known mark) or
# "known"; a fixed case must pass, a known one must still fail (so that a
# fix is noticed and the mark removed).
every_case() {
	local kind=$1 file cmd want msg known fails=0 n=0 why
	while IFS=$'\t' read -r file cmd want msg known; do
		case $file in '#'* | '') continue ;; esac
		if [ "$kind" = fixed ] && [ -z "$known" ]; then
			n=$((n + 1))
			check_case "$file" "$cmd" "$want" "$msg" || fails=$((fails + 1))
		elif [ "$kind" = known ] && [ -n "$known" ]; then
			n=$((n + 1))
			if why=$(check_case "$file" "$cmd" "$want" "$msg"); then
				echo "$file ($cmd) passes now: remove its known mark from tests/bad/EXPECT"
				fails=$((fails + 1))
			else
				echo "# $known" >&3
				echo "#   $why" >&3
			fi
		fi
	done < tests/bad/EXPECT
	echo "$n $kind cases, $fails failed"
	[ "$n" -gt 0 ] && [ "$fails" -eq 0 ]
}

@test "hostile: every case of tests/bad/EXPECT exits as it says, one FILE:LINE line, nothing on stdout" {
	every_case fixed
}

@test "hostile: the known failures of tests/bad/EXPECT still fail (remove a mark when fixed)" {
	grep -q "$(printf '\t')known: " tests/bad/EXPECT || skip "no case is marked known"
	every_case known
}

@test "hostile: EXPECT names every file of tests/bad, and the corpus has 60 files or more" {
	local f missing=0 n=0
	for f in tests/bad/*; do
		f=${f#tests/bad/}
		[ "$f" = EXPECT ] && continue
		n=$((n + 1))
		if ! cut -f1,2 tests/bad/EXPECT | grep -q -e "^$f	" -e "	.*tests/bad/$f"; then
			echo "tests/bad/$f is in no case"
			missing=$((missing + 1))
		fi
	done
	echo "$n files"
	[ "$missing" -eq 0 ] && [ "$n" -ge 60 ]
}

@test "hostile: the case checker fails a tool that exits 0, and one that prints two lines" {
	# the checker itself can fail: a case with the wrong status or message
	run check_case empty.dm dmeval 1 "@:1: anything"
	[ "$status" -eq 1 ]
	run check_case num-nan.dm dmeval 0 ""
	[ "$status" -eq 1 ]
	run check_case num-nan.dm dmeval 1 "@:3: not a number: inf"
	[ "$status" -eq 1 ]
	run check_case num-nan.dm dmeval 1 "@:3: not a number: nan"
	[ "$status" -eq 0 ]
}

@test "hostile: a 10 MB line is refused at its line, in bounded time and memory" {
	local t
	for t in dmeval dmsolve dmsvg; do
		{ printf 'curve\ndegree 1\n# '; head -c 10485760 /dev/zero | tr '\0' x; printf '\ncp 0 0 0\n'; } > "$T/long.dm"
		bounded "$T/long.dm" "$T/out" "$T/err" "$BIN/$t" -
		[ "$st" -eq 1 ]
		[ ! -s "$T/out" ]
		[ "$(wc -l < "$T/err")" -eq 1 ]
		grep -q "^$t: <stdin>:3: line longer than 4096 bytes" "$T/err"
	done
	# a 10 MB line of digits: one number token, same answer
	{ printf 'curve\ndegree 1\ncp '; head -c 10485760 /dev/zero | tr '\0' 7; printf ' 0 0\n'; } > "$T/num.dm"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" "$T/num.dm"
	[ "$st" -eq 1 ]
	grep -q "^dmeval: $T/num.dm:3: line longer than 4096 bytes" "$T/err"
	# ten thousand lines of the maximal length (a stream of 40 MB) read fine
	awk 'BEGIN { s = "#"; while (length(s) < 4095) s = s "y"; for (i = 0; i < 10000; i++) print s;
	    print "curve"; print "degree 1"; print "cp 0 0 0"; print "cp 1 0 0"; print "end" }' > "$T/many.dm"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" -n 2 "$T/many.dm"
	[ "$st" -eq 0 ]
	[ "$(cat "$T/out")" = "$(printf '0 0 0\n1 0 0')" ]
}

@test "hostile: the line limit is 4096 bytes with the LF, a CR counts" {
	# 4095 bytes and LF: the longest line there is; one more is refused
	awk 'BEGIN { s = "#"; while (length(s) < 4095) s = s "z"; print s; print "curve"; print "degree 1";
	    print "cp 0 0 0"; print "cp 1 0 0"; print "end" }' > "$T/at.dm"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" -n 2 "$T/at.dm"
	[ "$st" -eq 0 ]
	awk 'BEGIN { s = "#"; while (length(s) < 4096) s = s "z"; print s }' > "$T/over.dm"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" "$T/over.dm"
	[ "$st" -eq 1 ]
	grep -q "^dmeval: $T/over.dm:1: line longer than 4096 bytes" "$T/err"
	awk 'BEGIN { s = "#"; while (length(s) < 4095) s = s "z"; printf "%s\r\n", s }' > "$T/cr.dm"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" "$T/cr.dm"
	[ "$st" -eq 1 ]
	grep -q "^dmeval: $T/cr.dm:1: line longer than 4096 bytes" "$T/err"
}

@test "hostile: a million knots and cp records are read in bounded memory" {
	# 10^6 control points: 32 MB of doubles, well under the ceiling
	awk 'BEGIN { print "curve"; print "degree 3"; for (i = 0; i < 1000000; i++) print "cp", i, i % 7, 0; print "end" }' > "$T/big.dm"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" -n 3 "$T/big.dm"
	[ "$st" -eq 0 ]
	[ "$(wc -l < "$T/out")" -eq 3 ]
	# more knots than the curve needs: refused at the curve, not by memory
	awk 'BEGIN { print "curve"; print "degree 1"; for (i = 0; i < 200000; i++) print "knots", i, i + 0.5;
	    print "cp 0 0 0"; print "cp 1 0 0"; print "end" }' > "$T/knots.dm"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" "$T/knots.dm"
	[ "$st" -eq 1 ]
	grep -q "^dmeval: $T/knots.dm:1: curve has 400000 knots" "$T/err"
}

# Output safety.

@test "output: a full disk (/dev/full) is exit 1 and a message, for every tool" {
	local t
	for t in dmeval dmsvg dmrevolve dmdxf dmstiff dmsolve; do
		case $t in
		dmsolve) set -- tests/bad/point-at-end.dm ;;
		*) set -- data/circle.dm ;;
		esac
		bounded /dev/null /dev/full "$T/err" "$BIN/$t" "$@"
		echo "$t: $st $(cat "$T/err")"
		[ "$st" -eq 1 ]
		[ "$(wc -l < "$T/err")" -eq 1 ]
		grep -q "^$t: <stdout>: write error: No space left on device" "$T/err"
	done
	bounded /dev/null /dev/full "$T/err" "$BIN/dmextrude" -d 0,0,1 data/circle.dm
	[ "$st" -eq 1 ]
	grep -q "^dmextrude: <stdout>: write error" "$T/err"
}

@test "output: a closed pipe ends the tool (SIGPIPE or exit 1 with a message), never a hang or silence" {
	# 2 * 10^6 lines: far more than a pipe buffer, so the writer meets the
	# closed pipe.  Default SIGPIPE death (status 141 in the shell) is the
	# Unix behaviour; with SIGPIPE ignored the write error must be reported.
	local rc
	rc=$(timeout "$LIMIT_SECS" sh -c '"$1" -n 2000000 data/circle.dm 2>"$2"; echo $? > "$3"' sh \
	    "$BIN/dmeval" "$T/err" "$T/rc" | head -c 10 | wc -c)
	[ "$rc" -eq 10 ]
	# a shell that started with SIGPIPE ignored cannot restore it: then
	# the tool sees EPIPE, as below
	case $(cat "$T/rc") in
	141) [ ! -s "$T/err" ] ;;
	1) grep -q '^dmeval: <stdout>: write error: Broken pipe$' "$T/err" ;;
	*) false ;;
	esac
	# SIGPIPE ignored (as under some daemons and CI runners): EPIPE, exit 1
	rc=$(timeout "$LIMIT_SECS" sh -c 'trap "" PIPE; "$1" -n 2000000 data/circle.dm 2>"$2"; echo $? > "$3"' sh \
	    "$BIN/dmeval" "$T/err" "$T/rc" | head -c 10 | wc -c)
	[ "$rc" -eq 10 ]
	[ "$(cat "$T/rc")" -eq 1 ]
	grep -q '^dmeval: <stdout>: write error: Broken pipe$' "$T/err"
}

@test "output: -o FILE is left untouched when the run fails and replaced when it succeeds" {
	local t
	for t in dmeval dmsvg dmrevolve dmdxf dmstiff dmsolve; do
		printf 'precious\n' > "$T/out.keep"
		# a bad input
		bounded /dev/null "$T/out" "$T/err" "$BIN/$t" -o "$T/out.keep" tests/bad/num-nan.dm
		[ "$st" -eq 1 ]
		[ "$(cat "$T/out.keep")" = precious ]
		# a numerical failure after the input was read
		if [ "$t" = dmsolve ]; then
			bounded /dev/null "$T/out" "$T/err" "$BIN/$t" -k 1e308 -o "$T/out.keep" tests/bad/penalty-nan.dm
			[ "$st" -eq 1 ]
			[ "$(cat "$T/out.keep")" = precious ]
			set -- tests/bad/point-at-end.dm
		else
			set -- data/circle.dm
		fi
		# no temporary file is left behind
		[ "$(ls "$T" | grep -c '^out\.keep\.tmp')" -eq 0 ]
		# success: replaced, with the bytes the tool writes on stdout
		bounded /dev/null "$T/out" "$T/err" "$BIN/$t" -o "$T/out.keep" "$@"
		[ "$st" -eq 0 ]
		[ ! -s "$T/out" ]
		"$BIN/$t" "$@" > "$T/want"
		cmp "$T/want" "$T/out.keep"
	done
}

@test "output: -o into a missing directory or over a directory is exit 1 and leaves nothing" {
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" -o "$T/no/such/dir/x" data/circle.dm
	[ "$st" -eq 1 ]
	[ ! -s "$T/out" ]
	grep -q "^dmeval: $T/no/such/dir/x: " "$T/err"
	mkdir "$T/isdir"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" -o "$T/isdir" data/circle.dm
	[ "$st" -eq 1 ]
	[ -d "$T/isdir" ]
	[ "$(ls "$T" | grep -c 'tmp')" -eq 0 ]
	grep -q "^dmeval: $T/isdir: write error" "$T/err"
}

@test "output: a result that overflows to nan or inf is never printed" {
	# dm(5) has no nan or inf; the library stops the output (out.c)
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" -d 24 -n 2 tests/bad/knots-tiny-span.dm
	[ "$st" -eq 1 ]
	[ ! -s "$T/out" ]
	grep -q 'not finite' "$T/err"
	printf 'keep\n' > "$T/k"
	# targets of +-1.7e308 close together: the curve between swings past a double
	printf 'curve\ndegree 2\nknots 0 0 0 0.5 1 1 1\ncp 0 0 0\ncp 1 1 0\ncp 2 0 0\ncp 3 1 0\nend\npoint 0.4 1.7e308 0 0\npoint 0.6 -1.7e308 0 0\n' > "$T/swing.dm"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmsolve" -o "$T/k" "$T/swing.dm"
	[ "$st" -eq 1 ]
	[ "$(cat "$T/k")" = keep ]
	# dmsolve catches the overflow itself and names the constraint
	grep -q "^dmsolve: $T/swing.dm:9: the solution overflows" "$T/err"
}

# Input encodings.

@test "input: a UTF-8 byte-order mark before the first line is skipped, elsewhere it is text" {
	local bom
	bom=$(printf '\357\273\277')
	# dm(5), through every reader of lines.c: the format, .ibl, point
	# columns, the -f parameters
	{ printf '%s' "$bom"; cat data/circle.dm; } > "$T/bom.dm"
	"$BIN/dmeval" -n 7 data/circle.dm > "$T/want"
	"$BIN/dmeval" -n 7 "$T/bom.dm" > "$T/got"
	cmp "$T/want" "$T/got"
	"$BIN/dmeval" -n 7 < "$T/bom.dm" > "$T/got"
	cmp "$T/want" "$T/got"
	{ printf '%s' "$bom"; cat data/face/face.ibl; } > "$T/bom.ibl"
	"$BIN/ibltodm" data/face/face.ibl > "$T/want"
	"$BIN/ibltodm" "$T/bom.ibl" > "$T/got"
	cmp "$T/want" "$T/got"
	{ printf '%s' "$bom"; cat data/scan.xyz; } > "$T/bom.xyz"
	"$BIN/dmfit" -n 8 data/scan.xyz > "$T/want"
	"$BIN/dmfit" -n 8 "$T/bom.xyz" > "$T/got"
	cmp "$T/want" "$T/got"
	printf '%s0.25\n0.5\n' "$bom" > "$T/t.txt"
	"$BIN/dmeval" -t 0.25 -t 0.5 data/circle.dm > "$T/want"
	"$BIN/dmeval" -f "$T/t.txt" data/circle.dm > "$T/got"
	cmp "$T/want" "$T/got"
	# a mark on the first line only: on the second it is an unknown keyword
	{ echo 'dm 1'; printf '%s' "$bom"; sed 1d data/circle.dm; } > "$T/bom2.dm"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" "$T/bom2.dm"
	[ "$st" -eq 1 ]
	grep -q "^dmeval: $T/bom2.dm:2: unknown keyword" "$T/err"
	# and only one mark
	{ printf '%s%s' "$bom" "$bom"; cat data/circle.dm; } > "$T/bom3.dm"
	bounded /dev/null "$T/out" "$T/err" "$BIN/dmeval" "$T/bom3.dm"
	[ "$st" -eq 1 ]
	grep -q "^dmeval: $T/bom3.dm:1: unknown keyword" "$T/err"
}
