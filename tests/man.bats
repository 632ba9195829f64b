#!/usr/bin/env bats
# The manual pages as a reader sees them: rendered by mandoc, no page shows
# a character mandoc could not map (a box), a literal escape or a stray
# backslash, and mandoc -Tlint finds nothing at warning level.

bats_require_minimum_version 1.5.0

setup() {
	ROOT=$(cd "$BATS_TEST_DIRNAME/.." && pwd)
	command -v mandoc >/dev/null || skip "mandoc is not installed"
}

@test "every page renders without boxes or stray escapes" {
	for m in "$ROOT"/man/*.[0-9]; do
		text=$(mandoc -T utf8 "$m" | col -b)
		if printf '%s\n' "$text" | grep -n $'\u25a1\|\ufffd\|\\\\[(*fs]'; then
			echo "$(basename "$m") shows the lines above"
			return 1
		fi
	done
}

@test "mandoc -Tlint finds nothing at warning level" {
	run mandoc -Tlint -W warning "$ROOT"/man/*.[0-9]
	[ "$status" -eq 0 ]
	[ -z "$output" ]
}

@test "no page renders a quotation nested in another (an .Ql list under one .Pq)" {
	for m in "$ROOT"/man/*.[0-9]; do
		if mandoc -T utf8 "$m" | col -b | grep -n "‘[^’]*‘"; then
			echo "$(basename "$m") shows the lines above"
			return 1
		fi
	done
}
