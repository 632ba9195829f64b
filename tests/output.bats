#!/usr/bin/env bats
# What -o OUT does to what is there (dm(5), "Errors and output"): a
# regular file is replaced atomically, keeping its mode (and owner and
# group when the tool may set them); a symbolic link is followed and the
# file it names replaced, the link kept; a FIFO or a device is written in
# place, and only once the run has succeeded.  An interrupted run leaves
# no temporary file.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	cd "$BATS_TEST_DIRNAME/.." || return 1
	: "${BIN:=$PWD/bin}"
	T=$(mktemp -d "${BATS_TMPDIR:-/tmp}/output.XXXXXX")
}

teardown() {
	rm -rf "$T"
}

# no_tmp: nothing named *.tmp* is left in $T.
no_tmp() {
	local left
	left=$(ls -a "$T" | grep '\.tmp' || true)
	[ -z "$left" ] || { echo "left behind: $left"; return 1; }
}

@test "output: -o into a FIFO writes the output through it, the FIFO stays" {
	command -v mkfifo >/dev/null || skip "no mkfifo"
	mkfifo "$T/p"
	timeout 10 cat "$T/p" > "$T/got" &
	local reader=$!
	run --separate-stderr timeout 10 "$BIN/dmeval" -n 5 -o "$T/p" data/circle.dm
	wait "$reader"
	[ "$status" -eq 0 ]
	[ -p "$T/p" ]
	"$BIN/dmeval" -n 5 data/circle.dm > "$T/want"
	cmp "$T/want" "$T/got"
	no_tmp
}

@test "output: -o into a FIFO writes nothing when the run fails" {
	command -v mkfifo >/dev/null || skip "no mkfifo"
	mkfifo "$T/p"
	# the run fails once its output is open (an energy that overflows as
	# it is written): no reader is started, and the tool must not open
	# the FIFO, which would wait for one
	printf 'curve\ndegree 1\nknots 0 0 1 1\ncp 0 0 0\ncp 1e300 0 0\nend\n' > "$T/big.dm"
	run --separate-stderr timeout 10 "$BIN/dmstiff" -e -o "$T/p" "$T/big.dm"
	[ "$status" -eq 1 ]
	[[ "$stderr" == *"not finite"* ]]
	run --separate-stderr timeout 10 "$BIN/dmeval" -o "$T/p" tests/bad/num-nan.dm
	[ "$status" -eq 1 ]
	[ -p "$T/p" ]
	no_tmp
}

@test "output: -o into a character device writes in place, the device stays" {
	mknod "$T/null" c 1 3 2>/dev/null || skip "mknod needs privileges here"
	run --separate-stderr "$BIN/dmeval" -n 5 -o "$T/null" data/circle.dm
	[ "$status" -eq 0 ]
	[ -c "$T/null" ]
	no_tmp
	# and a write error on a device is reported like one on standard output
	mknod "$T/full" c 1 7 2>/dev/null || skip "no /dev/full device numbers"
	run --separate-stderr "$BIN/dmeval" -n 5 -o "$T/full" data/circle.dm
	[ "$status" -eq 1 ]
	[ -c "$T/full" ]
	[ "$stderr" = "dmeval: $T/full: write error: No space left on device" ]
}

@test "output: -o /dev/stdout into a pipe writes through the pipe, /dev/stdout stays" {
	[ -e /dev/stdout ] || skip "no /dev/stdout"
	local before after
	before=$(ls -l /dev/stdout)
	"$BIN/dmeval" -n 5 -o /dev/stdout data/circle.dm | cat > "$T/got"
	after=$(ls -l /dev/stdout)
	[ "$before" = "$after" ]
	"$BIN/dmeval" -n 5 data/circle.dm > "$T/want"
	cmp "$T/want" "$T/got"
	! ls /dev | grep -q '^stdout\.tmp'
}

@test "output: -o through a symbolic link replaces the file it names, the link stays" {
	mkdir "$T/d"
	printf 'old\n' > "$T/d/real.dm"
	ln -s d/real.dm "$T/link"
	ln -s link "$T/link2"
	run --separate-stderr "$BIN/dmeval" -n 5 -o "$T/link2" data/circle.dm
	[ "$status" -eq 0 ]
	[ -L "$T/link" ] && [ -L "$T/link2" ]
	[ "$(readlink "$T/link")" = d/real.dm ]
	"$BIN/dmeval" -n 5 data/circle.dm > "$T/want"
	cmp "$T/want" "$T/d/real.dm"
	# a dangling link: the file it names is made
	ln -s new.dm "$T/d/dangling"
	run --separate-stderr "$BIN/dmeval" -n 5 -o "$T/d/dangling" data/circle.dm
	[ "$status" -eq 0 ]
	[ -L "$T/d/dangling" ]
	cmp "$T/want" "$T/d/new.dm"
	# a loop is an error that leaves the links alone
	ln -s loop2 "$T/loop1"
	ln -s loop1 "$T/loop2"
	run --separate-stderr "$BIN/dmeval" -n 5 -o "$T/loop1" data/circle.dm
	[ "$status" -eq 1 ]
	[ -L "$T/loop1" ] && [ -L "$T/loop2" ]
	[[ "$stderr" == "dmeval: $T/loop1: "* ]]
	no_tmp
	rm -r "$T/d"
}

@test "output: -o keeps the mode of the file it replaces" {
	"$BIN/dmeval" -n 5 data/circle.dm > "$T/s.dm"
	chmod 600 "$T/s.dm"
	run --separate-stderr "$BIN/dmsolve" -r -o "$T/s.dm" tests/bad/point-at-end.dm
	[ "$status" -eq 0 ]
	[ "$(stat -c %a "$T/s.dm")" = 600 ]
	chmod 640 "$T/s.dm"
	run --separate-stderr "$BIN/dmeval" -n 5 -o "$T/s.dm" data/circle.dm
	[ "$status" -eq 0 ]
	[ "$(stat -c %a "$T/s.dm")" = 640 ]
	# through a link: the mode of the file it names
	ln -s s.dm "$T/l"
	run --separate-stderr "$BIN/dmeval" -n 5 -o "$T/l" data/circle.dm
	[ "$status" -eq 0 ]
	[ "$(stat -c %a "$T/s.dm")" = 640 ]
	# a new file: 0666 less the umask, as before
	(umask 022 && "$BIN/dmeval" -n 5 -o "$T/new.dm" data/circle.dm)
	[ "$(stat -c %a "$T/new.dm")" = 644 ]
	no_tmp
}

@test "output: -o run as root keeps the owner and group of the file it replaces" {
	[ "$(id -u)" -eq 0 ] || skip "not root: chown is not ours to give"
	"$BIN/dmeval" -n 5 data/circle.dm > "$T/s.dm"
	chown 12345:23456 "$T/s.dm" || skip "chown refused"
	run --separate-stderr "$BIN/dmeval" -n 5 -o "$T/s.dm" data/circle.dm
	[ "$status" -eq 0 ]
	[ "$(stat -c %u:%g "$T/s.dm")" = 12345:23456 ]
}

# killed SIG: a long -o run into $T/f.dm, killed with SIG once its
# temporary file is there, dies of SIG and leaves no temporary file (nor
# f.dm).
killed() {
	local pid i st=0
	# a background job of a shell without job control starts with SIGINT
	# ignored, which the tool keeps (below): give it the default back
	env --default-signal=INT true 2>/dev/null || skip "env has no --default-signal"
	env --default-signal=INT "$BIN/dmeval" -n 300000000 -o "$T/f.dm" data/circle.dm 2>"$T/err" &
	pid=$!
	for i in $(seq 100); do
		ls "$T" | grep -q '^f\.dm\.tmp' && break
		sleep 0.05
	done
	ls "$T" | grep -q '^f\.dm\.tmp' || { echo "no temporary file seen"; kill -KILL "$pid"; return 1; }
	sleep 0.2
	kill -"$1" "$pid"
	wait "$pid" || st=$?
	[ "$st" -eq $((128 + $(kill -l "$1"))) ] || { echo "$1: status $st: $(cat "$T/err")"; return 1; }
	[ ! -e "$T/f.dm" ]
	no_tmp
}

@test "output: an -o run killed by SIGINT, SIGTERM or SIGHUP leaves no temporary file" {
	killed INT
	killed TERM
	killed HUP
}

@test "output: a signal ignored when the tool starts stays ignored" {
	# nohup's SIGHUP: the tool must not take the signal back
	local pid st=0
	(trap '' HUP; exec "$BIN/dmeval" -n 3000000 -o "$T/f.dm" data/circle.dm) &
	pid=$!
	sleep 0.2
	kill -HUP "$pid" 2>/dev/null || true
	wait "$pid" || st=$?
	[ "$st" -eq 0 ]
	[ -s "$T/f.dm" ]
	no_tmp
}
