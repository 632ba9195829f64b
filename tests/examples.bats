#!/usr/bin/env bats
# The EXAMPLES of the manual pages run as written.  Each literal block of
# a page's EXAMPLES section is a session: a line "$ CMD" is a command, run
# by sh in a scratch directory that has the bundled data/ and the tools on
# PATH, and the lines after it, up to the next command or the block's end,
# are what it must print (standard output and standard error together,
# byte for byte).  A command shown with no output must print nothing.
# A command goes on over the lines after it that start "> ", as a shell
# shows a command continued (its PS2).
# The commands of one page share the directory, so a later one may read
# what an earlier one wrote.

bats_require_minimum_version 1.5.0

load bats-helpers

# Every page of section 1 is held to this.
PAGES=$(cd "$BATS_TEST_DIRNAME/../man" && ls *.1 | sed 's/\.1$//')

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	BIN=$(cd "$BIN" && pwd)
	MAN=$BATS_TEST_DIRNAME/../man
	T=$BATS_TEST_TMPDIR
	cp -R "$BATS_TEST_DIRNAME/../data" "$T/data"
}

# sessions PAGE: the EXAMPLES blocks of man/PAGE.1, mdoc escapes undone,
# as lines "C<TAB>command", "K<TAB>its continuation line", "O<TAB>output
# line" and "E" at a block's end.
sessions() {
	awk '/^\.Sh / { ex = ($2 == "EXAMPLES"); next }
	    ex && /^\.Bd -literal/ { lit = 1; next }
	    ex && lit && /^\.Ed/ { lit = 0; print "E"; next }
	    ex && lit {
		gsub(/\\e/, "\\"); gsub(/\\&/, ""); gsub(/\\\(en/, "-")
		if (substr($0, 1, 2) == "$ ") { print "C\t" substr($0, 3); cont = 1 }
		else if (cont && substr($0, 1, 2) == "> ") print "K\t" substr($0, 3)
		else { print "O\t" $0; cont = 0 }
	    }' "$MAN/$1.1"
}

# readme FILE: the sessions of a Markdown file in the same lines: its
# code blocks (lines indented by 4 spaces, or blank, between others),
# the indent taken off, trailing blank lines dropped; a block without a
# "$ " command is text, not a session
readme() {
	awk 'function flush(   i, last, cmds) {
		for (last = n; last > 0 && L[last] == ""; last--)
			;
		for (i = 1; i <= last; i++) if (substr(L[i], 1, 2) == "$ ") cmds++
		if (cmds) {
			cont = 0
			for (i = 1; i <= last; i++)
				if (substr(L[i], 1, 2) == "$ ") { print "C\t" substr(L[i], 3); cont = 1 }
				else if (cont && substr(L[i], 1, 2) == "> ") print "K\t" substr(L[i], 3)
				else { print "O\t" L[i]; cont = 0 }
			print "E"
		}
		n = 0
	    }
	    /^```/ { fence = !fence; if (n) flush(); next }
	    !fence && (/^    / || (n && /^$/)) { L[++n] = substr($0, 5); next }
	    { if (n) flush() }
	    END { if (n) flush() }' "$1"
}

# run_page PAGE: run every session of the page; fail at the first command
# whose output is not what the page shows.
run_page() {
	local kind line cmd="" want="" got n=0
	cd "$T"
	while IFS= read -r line; do
		kind=${line%%	*}
		line=${line#*	}
		if [ "$kind" = O ]; then
			want+="$line"$'\n'
			continue
		fi
		if [ "$kind" = K ]; then
			cmd+=$'\n'"$line"
			continue
		fi
		if [ -n "$cmd" ]; then
			# as a user's shell runs it: not under the make running the tests
			got=$(PATH="$BIN:$PATH" env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL sh -c "$cmd" 2>&1; echo x)
			got=${got%x}
			n=$((n + 1))
			if [ "$got" != "$want" ]; then
				printf '%s: $ %s\nwant:\n%sgot:\n%s' "$1" "$cmd" "$want" "$got"
				return 1
			fi
		fi
		cmd="" want=""
		if [ "$kind" = C ]; then cmd=$line; fi
	done < <(if [ "$1" = README ]; then readme "$MAN/../README.md"; else sessions "$1"; fi; echo E)
	echo "$1: $n commands"
	[ "$n" -gt 0 ]
}

@test "examples: every command of the EXAMPLES of the pages in PAGES prints what the page shows" {
	for p in $PAGES; do
		run_page "$p"
	done
}

@test "examples: every command of the README prints what the README shows" {
	run_page README
}

@test "examples: a command whose output differs from the page fails the test" {
	printf '.Sh EXAMPLES\n.Bd -literal\n$ echo 1\n2\n.Ed\n' > "$T/bad.1"
	MAN=$T
	run run_page bad
	[ "$status" -ne 0 ]
	printf '.Sh EXAMPLES\n.Bd -literal\n$ echo 1\n1\n$ true\n.Ed\n' > "$T/good.1"
	run_page good
	# a continued command runs as one, and its output is held to the page
	printf '.Sh EXAMPLES\n.Bd -literal\n$ echo a |\n> tr a b\nb\n.Ed\n' > "$T/cont.1"
	run_page cont
	printf '.Sh EXAMPLES\n.Bd -literal\n$ echo a |\n> tr a b\na\n.Ed\n' > "$T/contbad.1"
	run run_page contbad
	[ "$status" -ne 0 ]
}
