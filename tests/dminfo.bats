#!/usr/bin/env bats
# dminfo: the residuals of an exactly solved curve are 0 to 1e-12 of its
# size, those of an unsolved straight line the distances worked out by
# hand; the energy of a uniformly parametrised straight line of length L
# on [a, b] is 1/2 L^2 / (b - a) with alpha 1 (bending adds nothing); the
# circle's control box, weights and closedness; a surface; the JSON is
# valid (python3 reads it) and says the same; the stiffness block's
# alpha and beta, -a and -b over them; bad input and usage.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
	# C(t) = (1.5 t, 0, 0) on [0, 2]: C' = (1.5, 0, 0), C'' = 0
	cat > "$T/line.dm" <<-'EOF'
	curve line
	degree 3
	knots 0 0 0 0 2 2 2 2
	cp 0 0 0
	cp 1 0 0
	cp 2 0 0
	cp 3 0 0
	end
	point 1 1.5 0.25 0
	tangent 0.5 1.5 0 -0.5
	deriv 2 1.5 0 2 0
	drag 3 1 0 3.5 0 0
	pin 0.25
	force 1 0 1 0
	EOF
}

need_python() {
	command -v python3 >/dev/null || skip "python3 is not installed"
}

# field KEY: the values after "  KEY" on standard input.
field() {
	awk -v k="$1" 'index($0, "  " k " ") == 1 { sub("^  " k " +", ""); print }'
}

@test "dminfo: the residuals of the unsolved line are the distances by hand" {
	run --separate-stderr "$BIN/dminfo" "$T/line.dm"
	[ "$status" -eq 0 ] && [ -z "$stderr" ]
	[ "${lines[0]}" = "$T/line.dm:1: curve line" ]
	[ "$(printf '%s\n' "$output" | field 'record 1')" = "point     line 9  t 1  residual 0.25" ]
	[ "$(printf '%s\n' "$output" | field 'record 2')" = "tangent   line 10  t 0.5  residual 0.5" ]
	[ "$(printf '%s\n' "$output" | field 'record 3')" = "deriv 2   line 11  t 1.5  residual 2" ]
	[ "$(printf '%s\n' "$output" | field 'record 4')" = "drag      line 12  residual 0.5" ]
	[ "$(printf '%s\n' "$output" | field 'record 5')" = "pin       line 13  t 0.25  residual 0" ]
	[ "$(printf '%s\n' "$output" | field 'record 6')" = "force     line 14  t 1" ]
}

@test "dminfo: the residuals of a dmsolve -x result are 0 to 1e-12 of its size" {
	need_python
	for f in "$D/ex1" "$D/ex2" "$T/line.dm"; do
		"$BIN/dmsolve" -x "$f" | "$BIN/dminfo" -j > "$T/x.json"
		python3 - "$T/x.json" <<-'EOF'
		import json, sys
		for doc in json.load(open(sys.argv[1])):
		    for ob in doc["objects"]:
		        r = [x["residual"] for x in ob["records"] if x["residual"] is not None]
		        assert r, ob
		        assert max(r) <= 1e-12 * ob["size"], (max(r), ob["size"])
		EOF
	done
	# and not 0 before: ex1's middle point is off the arch
	"$BIN/dminfo" -j "$D/ex1" | python3 -c 'import json, sys; ob = json.load(sys.stdin)[0]["objects"][0]; assert max(x["residual"] for x in ob["records"]) > 0.5'
}

@test "dminfo: the energy of a straight line is 1/2 L^2 / (b - a) with alpha 1" {
	run "$BIN/dminfo" -b 0 "$T/line.dm"
	e=$(printf '%s\n' "$output" | field energy)
	[[ "$e" == *"(alpha 1, beta 0)" ]]
	awk -v e="${e%% *}" 'BEGIN { d = e - 9 / 4; exit !(d * d < 1e-28) }'
	# bending adds nothing to a straight line; alpha scales it; length 5 on [1, 3]
	run "$BIN/dminfo" -a 2 -b 7 "$T/line.dm"
	e=$(printf '%s\n' "$output" | field energy)
	awk -v e="${e%% *}" 'BEGIN { d = e - 9 / 2; exit !(d * d < 1e-28) }'
	printf 'curve\ndegree 3\nknots 1 1 1 1 3 3 3 3\ncp 0 0 0\ncp 0 0 5 1\ncp 0 0 10 1\ncp 0 0 15 1\nend\n' |
	    sed 's/^cp 0 0 0$/cp 0 0 0 1/' > "$T/five.dm"
	run "$BIN/dminfo" -b 0 "$T/five.dm"
	[ "$status" -eq 0 ]
	e=$(printf '%s\n' "$output" | field energy)
	awk -v e="${e%% *}" 'BEGIN { d = e - 225 / 4; exit !(d * d < 1e-24) }'
}

@test "dminfo: a stiffness block's alpha and beta, -a and -b over them" {
	"$BIN/dmstiff" -a 2 -b 0 "$T/line.dm" > "$T/k.dm"
	run "$BIN/dminfo" "$T/k.dm"
	[[ "$(printf '%s\n' "$output" | field energy)" == *" (alpha 2, beta 0)" ]]
	[ "$(printf '%s\n' "$output" | field stiffness)" = "alpha 2, beta 0, line 10" ]
	run "$BIN/dminfo" -a 1 "$T/k.dm"
	[[ "$(printf '%s\n' "$output" | field energy)" == *" (alpha 1, beta 0)" ]]
}

@test "dminfo: the circle: its control polygon's box, weights, closed" {
	run --separate-stderr "$BIN/dminfo" "$D/circle.dm"
	[ "$status" -eq 0 ]
	[ "$(printf '%s\n' "$output" | field 'control box')" = "-1 -1 0  1 1 0" ]
	[ "$(printf '%s\n' "$output" | field size)" = "2" ]
	[ "$(printf '%s\n' "$output" | field rational)" = "yes, weights 0.7071067811865476 to 1" ]
	[ "$(printf '%s\n' "$output" | field closed)" = "yes" ]
	[ "$(printf '%s\n' "$output" | field domain)" = "0 1" ]
	[ "$(printf '%s\n' "$output" | field 'control points')" = "9" ]
	# the arch is open
	[ "$("$BIN/dminfo" "$D/ex1-curve.dm" | field closed)" = "no" ]
}

@test "dminfo: a surface: degrees, net, domains, closed in u and v, no energy" {
	"$BIN/dmrevolve" -a y "$D/ex1-curve.dm" > "$T/rev.dm"
	run --separate-stderr "$BIN/dminfo" "$T/rev.dm"
	[ "$status" -eq 0 ]
	[[ "${lines[0]}" == "$T/rev.dm:"*": surface"* ]]
	[ "$(printf '%s\n' "$output" | field degree)" = "3 2" ]
	[ "$(printf '%s\n' "$output" | field 'control points')" = "54 (6 x 9)" ]
	[ "$(printf '%s\n' "$output" | field closed)" = "u no, v yes" ]
	[ -z "$(printf '%s\n' "$output" | field energy)" ]
}

@test "dminfo: -j is valid JSON that says the same; several files, loose records" {
	need_python
	"$BIN/dmrevolve" -a y "$D/ex1-curve.dm" > "$T/rev.dm"
	run --separate-stderr "$BIN/dminfo" -j "$D/circle.dm" "$T/line.dm" "$T/rev.dm" \
	    "$BATS_TEST_DIRNAME/bad/loose-only.dm"
	[ "$status" -eq 0 ]
	printf '%s\n' "$output" | python3 -m json.tool > /dev/null
	printf '%s\n' "$output" | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert len(d) == 4
c = d[0]["objects"][0]
assert c["name"] == "circle" and c["closed"] is True and c["rational"] is True
assert c["control_box"] == {"lo": [-1, -1, 0], "hi": [1, 1, 0]}
l = d[1]["objects"][0]
assert [r["residual"] for r in l["records"]] == [0.25, 0.5, 2, 0.5, 0, None]
assert l["records"][3]["t"] is None and l["domain"] == [0, 2]
s = d[2]["objects"][0]
assert s["kind"] == "surface" and s["energy"] is None and s["net"] == [6, 9]
assert s["closed"] == [False, True] and s["degree"] == [3, 2]
assert [r["kind"] for r in d[3]["records"]] == ["point", "pin"] and d[3]["objects"] == []
'
	# a name that JSON must escape
	printf 'curve a"b\\\\c\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\n' > "$T/q.dm"
	"$BIN/dminfo" -j "$T/q.dm" | python3 -c 'import json, sys; assert json.load(sys.stdin)[0]["objects"][0]["name"] == "a\"b\\\\c"'
}

@test "dminfo: bad input: exit 1, one line, nothing written though an earlier file was good" {
	printf 'curve\ndegree 3\ncp 0 0 0\nend\n' > "$T/bad.dm"
	expect_bad_input "dminfo: $T/bad.dm:" "" "$BIN/dminfo" "$D/circle.dm" "$T/bad.dm"
	expect_bad_input "dminfo: $T/none.dm: " "" "$BIN/dminfo" "$T/none.dm"
	run_failing 1 "$BIN/dminfo" -o "$T/out.txt" "$D/circle.dm" "$T/bad.dm"
	[ ! -e "$T/out.txt" ]
	"$BIN/dminfo" -o "$T/out.txt" "$D/circle.dm"
	[ "$(head -1 "$T/out.txt")" = "$D/circle.dm:6: curve circle" ]
}

@test "dminfo: usage errors: exit 2; standard input once" {
	expect_usage "$BIN/dminfo" -x
	run_failing 2 "$BIN/dminfo" -a -1
	[ "${stderr_lines[0]}" = "dminfo: -a -1: not a number >= 0" ]
	run_failing 2 "$BIN/dminfo" - -
	[ "${stderr_lines[0]}" = "dminfo: - twice: standard input can be read once" ]
	run --separate-stderr "$BIN/dminfo" < "$D/circle.dm"
	[ "$status" -eq 0 ] && [ "${lines[0]}" = "<stdin>:6: curve circle" ]
}
