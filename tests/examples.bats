#!/usr/bin/env bats
# The EXAMPLES of the manual pages run as written.  Each literal block of
# a page's EXAMPLES section is a session: a line "$ CMD" is a command, run
# by sh in a scratch directory that has the bundled data/ and the tools on
# PATH, and the lines after it, up to the next command or the block's end,
# are what it must print (standard output and standard error together,
# byte for byte).  A command shown with no output must print nothing.
# The commands of one page share the directory, so a later one may read
# what an earlier one wrote.

bats_require_minimum_version 1.5.0

load bats-helpers

# The pages whose examples are held to this; the others join as their
# examples are made to run from the bundled data alone.
PAGES="dmfit dmknot dmloft ibltodm dmibl dmreduce dmiges igestodm dmmesh dmstep steptodm dmwarp dmdiff dminfo"

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	BIN=$(cd "$BIN" && pwd)
	MAN=$BATS_TEST_DIRNAME/../man
	T=$BATS_TEST_TMPDIR
	cp -R "$BATS_TEST_DIRNAME/../data" "$T/data"
}

# sessions PAGE: the EXAMPLES blocks of man/PAGE.1, mdoc escapes undone,
# as lines "C<TAB>command", "O<TAB>output line" and "E" at a block's end.
sessions() {
	awk '/^\.Sh / { ex = ($2 == "EXAMPLES"); next }
	    ex && /^\.Bd -literal/ { lit = 1; next }
	    ex && lit && /^\.Ed/ { lit = 0; print "E"; next }
	    ex && lit {
		gsub(/\\e/, "\\"); gsub(/\\&/, ""); gsub(/\\\(en/, "-")
		if (substr($0, 1, 2) == "$ ") print "C\t" substr($0, 3); else print "O\t" $0
	    }' "$MAN/$1.1"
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
		if [ -n "$cmd" ]; then
			got=$(PATH="$BIN:$PATH" sh -c "$cmd" 2>&1; echo x)
			got=${got%x}
			n=$((n + 1))
			if [ "$got" != "$want" ]; then
				printf '%s: $ %s\nwant:\n%sgot:\n%s' "$1" "$cmd" "$want" "$got"
				return 1
			fi
		fi
		cmd="" want=""
		[ "$kind" = C ] && cmd=$line
	done < <(sessions "$1"; echo E)
	echo "$1: $n commands"
	[ "$n" -gt 0 ]
}

@test "examples: every command of the EXAMPLES of the pages in PAGES prints what the page shows" {
	for p in $PAGES; do
		run_page "$p"
	done
}

@test "examples: a command whose output differs from the page fails the test" {
	printf '.Sh EXAMPLES\n.Bd -literal\n$ echo 1\n2\n.Ed\n' > "$T/bad.1"
	MAN=$T
	run run_page bad
	[ "$status" -ne 0 ]
	printf '.Sh EXAMPLES\n.Bd -literal\n$ echo 1\n1\n$ true\n.Ed\n' > "$T/good.1"
	run_page good
}
