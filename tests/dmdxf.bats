#!/usr/bin/env bats
# dmdxf: the DXF is read back here with awk as group-code/value pairs.
# Vertex coordinates are compared with dmeval's points at the same
# parameters (computed here from the knots); SPLINE data with the curve's
# own records (the number text of both is the shortest round trip, so
# equal text is equal doubles); the chord height of -e with the closed
# form for a circle; the handles of R2000 with their owners.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	# vase.dm: non-planar, uneven knots; ring.dm: a rational circle of
	# radius 3; line.dm: control points on a line
	S=$BATS_TEST_DIRNAME/sweep
	sed 's/^curve vase$/curve my.pot:v2/' "$S/vase.dm" > "$T/cubic.dm"
	"$BIN/dmrevolve" -a y "$T/cubic.dm" > "$T/surf.dm"
}

# the DXF as "CODE<tab>VALUE" lines
pairs() {
	awk 'NR % 2 == 1 { c = $0; gsub(/ /, "", c); next } { print c "\t" $0 }' "$1"
}

# the parameters dmdxf samples a curve at: each non-empty span of the
# knot vector in N parts, the domain's end last
span_params() {
	awk -v per="$2" '
	$1 == "degree" { p = $2 }
	$1 == "knots" { for (i = 2; i <= NF; i++) U[m++] = $i }
	END {
		n = m - p - 1
		for (s = p; s < n; s++)
			if (U[s] < U[s + 1])
				for (j = 0; j < per; j++)
					printf "%.17g\n", U[s] + (U[s + 1] - U[s]) * j / per
		printf "%.17g\n", U[n]
	}' "$1"
}

# POLYLINE / polyface vertices (70 32 or 192) as "x y z"
vertices() {
	pairs "$1" | awk -F '\t' '
	$1 == 0 { if (v && (f == 32 || f == 192)) print x, y, z; v = ($2 == "VERTEX"); f = -1; next }
	$1 == 10 { x = $2 } $1 == 20 { y = $2 } $1 == 30 { z = $2 } $1 == 70 { f = $2 }'
}

# compare two files of "x y z" lines: prints "N points, M differ"
compare() {
	awk 'function abs(a) { return a < 0 ? -a : a }
	NR == FNR { if (NF) { a[++n] = $0 }; next }
	NF { split(a[++k], q, " ")
		if (abs(q[1] - $1) + abs(q[2] - $2) + abs(q[3] - $3) > 1e-12) bad++ }
	END { printf "%d points, %d differ\n", k, bad + 0; if (k != n) print "count", n, k }' "$1" "$2"
}

@test "dmdxf: R12 is well formed: integer group codes, HEADER TABLES BLOCKS ENTITIES, EOF" {
	"$BIN/dmdxf" "$T/cubic.dm" > "$T/a.dxf"
	run awk 'NR % 2 == 1 && $0 !~ /^ *-?[0-9]+$/ { bad++ } END { print NR % 2, bad + 0 }' "$T/a.dxf"
	[ "$output" = "0 0" ]
	run sh -c "awk -F '\t' '\$1 == 2 && prev == \"0\tSECTION\" { printf \"%s \", \$2 } { prev = \$0 }' <<'EOF'
$(pairs "$T/a.dxf")
EOF"
	[ "$output" = "HEADER TABLES BLOCKS ENTITIES " ]
	[ "$(pairs "$T/a.dxf" | tail -1)" = "$(printf '0\tEOF')" ]
	pairs "$T/a.dxf" | grep -q "$(printf '^1\tAC1009$')"
	! pairs "$T/a.dxf" | grep -q "$(printf '^5\t')"
}

@test "dmdxf: curve vertices are dmeval's points at N points per knot span" {
	for n in 1 4 7; do
		"$BIN/dmdxf" -n $n "$T/cubic.dm" > "$T/a.dxf"
		vertices "$T/a.dxf" > "$T/v.txt"
		span_params "$T/cubic.dm" $n > "$T/t.txt"
		"$BIN/dmeval" -f "$T/t.txt" "$T/cubic.dm" > "$T/e.txt"
		run compare "$T/e.txt" "$T/v.txt"
		# 3 non-empty spans
		[ "$output" = "$((3 * n + 1)) points, 0 differ" ] || { echo "-n $n: $output"; false; }
	done
	# and the comparison notices a different curve
	"$BIN/dmeval" -f "$T/t.txt" "$S/ring.dm" > "$T/e.txt" 2>/dev/null || true
	run compare "$T/e.txt" "$T/v.txt"
	[[ "$output" != *", 0 differ" ]]
}

@test "dmdxf: polyface mesh: the grid of dmeval, (NU-1)(NV-1) faces indexing its cells" {
	"$BIN/dmdxf" -n 2,3 "$T/surf.dm" > "$T/a.dxf"
	vertices "$T/a.dxf" > "$T/v.txt"
	# u: 3 spans x 2 + 1 = 7 (uneven knots: by -f); v: 4 arcs x 3 + 1 = 13
	span_params "$T/cubic.dm" 2 > "$T/tu.txt"
	awk 'NR == FNR { u[++n] = $1; next } END { for (i = 1; i <= n; i++) for (j = 0; j <= 12; j++) printf "%.17g %.17g\n", u[i], j / 12 }' \
	    "$T/tu.txt" /dev/null > "$T/t.txt"
	"$BIN/dmeval" -f "$T/t.txt" "$T/surf.dm" > "$T/e.txt"
	run compare "$T/e.txt" "$T/v.txt"
	[ "$output" = "91 points, 0 differ" ]
	run sh -c "awk -F '\t' '
	    \$1 == 0 { if (face) { print a, b, c, d }; face = 0; next }
	    \$1 == 70 && \$2 == 64 { poly = 1 }
	    \$1 == 70 && \$2 == 128 { face = 1 }
	    \$1 == 71 && poly == 1 { nv = \$2; poly = 2 } \$1 == 72 && poly == 2 { nf = \$2; poly = 3; print \"head\", nv, nf }
	    \$1 == 71 && face { a = \$2 } \$1 == 72 && face { b = \$2 } \$1 == 73 && face { c = \$2 } \$1 == 74 && face { d = \$2 }' <<'EOF'
$(pairs "$T/a.dxf")
EOF"
	[ "${lines[0]}" = "head 91 72" ]
	[ "${#lines[@]}" -eq 73 ]
	# cell (i, j) = vertices i*13+j, (i+1)*13+j, (i+1)*13+j+1, i*13+j+1, from 1
	[ "${lines[1]}" = "1 14 15 2" ]
	[ "${lines[72]}" = "$((5 * 13 + 12)) $((6 * 13 + 12)) $((6 * 13 + 13)) $((5 * 13 + 13))" ]
}

@test "dmdxf: -f writes one 3DFACE per cell with the grid's corners" {
	"$BIN/dmdxf" -f -n 2,3 "$T/surf.dm" > "$T/a.dxf"
	[ "$(pairs "$T/a.dxf" | grep -c "$(printf '^0\t3DFACE$')")" -eq 72 ]
	! pairs "$T/a.dxf" | grep -q "$(printf '^0\tPOLYLINE$')"
	"$BIN/dmdxf" -n 2,3 "$T/surf.dm" > "$T/b.dxf"
	vertices "$T/b.dxf" > "$T/v.txt"
	# the first face's corners are grid vertices 1, 14, 15, 2
	pairs "$T/a.dxf" | awk -F '\t' '$2 == "3DFACE" { f++ } f == 1 && $1 ~ /^1[0-3]$/ { x[$1] = $2 }
	    f == 1 && $1 ~ /^2[0-3]$/ { y[$1 - 10] = $2 } f == 1 && $1 ~ /^3[0-3]$/ { z[$1 - 20] = $2 }
	    END { for (k = 10; k <= 13; k++) print x[k], y[k], z[k] }' > "$T/f.txt"
	sed -n '1p;14p;15p;2p' "$T/v.txt" | awk '{ a[NR] = $0 } END { print a[1]; print a[3]; print a[4]; print a[2] }' > "$T/g.txt"
	run compare "$T/g.txt" "$T/f.txt"
	[ "$output" = "4 points, 0 differ" ]
}

@test "dmdxf: -e TOL: vertices on the circle, every chord within TOL of it, not needlessly fine" {
	local counts=()
	for tol in 0.1 0.001 1e-6; do
		"$BIN/dmdxf" -e $tol "$S/ring.dm" > "$T/a.dxf"
		vertices "$T/a.dxf" > "$T/v.txt"
		run awk -v tol=$tol -v R=3 'function abs(a) { return a < 0 ? -a : a }
		{ r = sqrt($1^2 + $2^2 + $3^2); if (abs(r - R) > 1e-12) off++
		  if (NR > 1) { L = sqrt(($1 - x)^2 + ($2 - y)^2 + ($3 - z)^2)
			h = R - sqrt(R * R - L * L / 4); if (h > worst) worst = h }
		  x = $1; y = $2; z = $3 }
		END { print (off + 0), (worst <= tol), (worst > tol / 8), NR }' "$T/v.txt"
		set -- $output
		[ "$1 $2 $3" = "0 1 1" ] || { echo "tol $tol: $output"; false; }
		counts+=("$4")
	done
	# fewer chords for a coarser tolerance; a circle needs about
	# pi / sqrt(2 TOL / R) of them, 3848 for 1e-6
	[ "${counts[0]}" -lt "${counts[1]}" ]
	[ "${counts[1]}" -lt "${counts[2]}" ]
	[ "${counts[2]}" -lt 20000 ]
}

@test "dmdxf: -s writes R2000 SPLINEs with the curve's degree, knots, weights and control points" {
	"$BIN/dmdxf" -s "$S/ring.dm" > "$T/a.dxf"
	pairs "$T/a.dxf" > "$T/p.txt"
	grep -q "$(printf '^1\tAC1015$')" "$T/p.txt"
	awk -F '\t' '$2 == "SPLINE" { s = 1; next } s && $1 == 0 { s = 0 } s' "$T/p.txt" > "$T/s.txt"
	[ "$(awk -F '\t' '$1 == 71 { print $2 }' "$T/s.txt")" = 2 ]
	[ "$(awk -F '\t' '$1 == 72 { print $2 }' "$T/s.txt")" = 12 ]
	[ "$(awk -F '\t' '$1 == 73 { print $2 }' "$T/s.txt")" = 9 ]
	# rational 4 + planar 8 + closed 1, normal +z
	[ "$(awk -F '\t' '$1 == 70 { print $2 }' "$T/s.txt")" = 13 ]
	[ "$(awk -F '\t' '$1 ~ /^2[123]0$/ { printf "%s ", $2 }' "$T/s.txt")" = "0 0 1 " ]
	[ "$(awk -F '\t' '$1 == 40 { printf "%s ", $2 }' "$T/s.txt")" = \
	    "$(awk '$1 == "knots" { for (i = 2; i <= NF; i++) printf "%s ", $i }' "$S/ring.dm")" ]
	[ "$(awk -F '\t' '$1 == 41 { printf "%s ", $2 }' "$T/s.txt")" = "1 0.7071067811865476 1 0.7071067811865476 1 0.7071067811865476 1 0.7071067811865476 1 " ]
	[ "$(awk -F '\t' '$1 == 10 { x = $2 } $1 == 20 { y = $2 } $1 == 30 { printf "%s %s %s;", x, y, $2 }' "$T/s.txt")" = \
	    "$("$BIN/dmrevolve" -t 1 "$S/ring.dm" >/dev/null; awk '$1 == "cp" { printf "%s %s %s;", $2, $3, $4 }' "$S/ring.dm")" ]
}

@test "dmdxf: SPLINE flags: non-planar 0, linear 24 with a normal of the line" {
	"$BIN/dmdxf" -s "$T/cubic.dm" > "$T/a.dxf"
	[ "$(pairs "$T/a.dxf" | awk -F '\t' '$2 == "SPLINE" { s = 1 } s && $1 == 70 { print $2; exit }')" = 0 ]
	! pairs "$T/a.dxf" | grep -q "$(printf '^210\t')"
	"$BIN/dmdxf" -s "$S/line.dm" > "$T/b.dxf"
	run sh -c "awk -F '\t' '\$2 == \"SPLINE\" { s = 1 } s && \$1 == 70 { f = \$2 } s && \$1 == 210 { x = \$2 } s && \$1 == 220 { y = \$2 } s && \$1 == 230 { z = \$2 }
	    END { print f, (x + y + z) * (x + y + z) < 1e-24, (x * x + y * y + z * z - 1)^2 < 1e-24 }' <<'EOF'
$(pairs "$T/b.dxf")
EOF"
	[ "$output" = "24 1 1" ]
}

@test "dmdxf: SPLINE in an oblique plane: flag 8 and the plane's unit normal" {
	# control points on the plane x + 2y - 2z = 3
	printf 'curve\ndegree 3\ncp 3 0 0\ncp 1 1 0\ncp 1 2 1\ncp 0 0.5 -1\ncp 5 0 1\nend\n' > "$T/tilt.dm"
	"$BIN/dmdxf" -s "$T/tilt.dm" > "$T/a.dxf"
	pairs "$T/a.dxf" > "$T/p.txt"
	run awk -F '\t' '$2 == "SPLINE" { s = 1 } s && $1 == 70 { f = $2 } s && $1 == 210 { x = $2 } s && $1 == 220 { y = $2 } s && $1 == 230 { z = $2 }
	    END { e = (x - 1/3)^2 + (y - 2/3)^2 + (z + 2/3)^2; print f, e < 1e-30 }' "$T/p.txt"
	[ "$output" = "8 1" ]
	# off the plane by 1e-6: no longer planar
	sed 's/^cp 5 0 1$/cp 5 0 1.000001/' "$T/tilt.dm" > "$T/off.dm"
	"$BIN/dmdxf" -s "$T/off.dm" | pairs /dev/stdin | awk -F '\t' '$2 == "SPLINE" { s = 1 } s && $1 == 70 { print $2; exit }' > "$T/f.txt"
	[ "$(cat "$T/f.txt")" = 0 ]
}

@test "dmdxf: -s handles are unique, below \$HANDSEED, and every owner exists" {
	cat "$T/cubic.dm" "$S/ring.dm" "$T/surf.dm" | grep -v '^dm' > "$T/all.dm"
	for f in "" -f; do
		"$BIN/dmdxf" -s $f -n 2 "$T/all.dm" > "$T/a.dxf"
		pairs "$T/a.dxf" > "$T/p.txt"
		run awk -F '\t' '
		function hex(s,  i, v) { v = 0; s = toupper(s); for (i = 1; i <= length(s); i++) v = v * 16 + index("0123456789ABCDEF", substr(s, i, 1)) - 1; return v }
		prev == "9\t$HANDSEED" { seed = hex($2); prev = $0; next }
		$1 == 5 || $1 == 105 { h = hex($2); if (h in seen) dup++; seen[h] = 1; if (h > max) max = h }
		$1 == 330 { own[++no] = hex($2) }
		{ prev = $0 }
		END { for (i = 1; i <= no; i++) if (own[i] != 0 && !(own[i] in seen)) orphan++
			print (dup + 0), (max < seed), (orphan + 0), (no > 50) }' "$T/p.txt"
		[ "$output" = "0 1 0 1" ] || { echo "$f: $output"; false; }
	done
	run sh -c "awk -F '\t' '\$1 == 2 && prev == \"0\tSECTION\" { printf \"%s \", \$2 } { prev = \$0 }' <<'EOF'
$(pairs "$T/a.dxf")
EOF"
	[ "$output" = "HEADER CLASSES TABLES BLOCKS ENTITIES OBJECTS " ]
	for t in VPORT LTYPE LAYER STYLE VIEW UCS APPID DIMSTYLE BLOCK_RECORD; do
		pairs "$T/a.dxf" | grep -q "$(printf '^2\t%s$' $t)"
	done
	pairs "$T/a.dxf" | grep -q "$(printf '^3\tACAD_GROUP$')"
}

@test "dmdxf: one layer per name, sanitised to A-Z 0-9 \$ - _, unnamed on 0" {
	{ cat "$T/cubic.dm" "$S/line.dm"; sed 's/curve ring/curve my-pot.v2/' "$S/ring.dm"; cat "$S/ring.dm"; } |
	    grep -v '^dm' > "$T/all.dm"
	"$BIN/dmdxf" "$T/all.dm" > "$T/a.dxf"
	[ "$(pairs "$T/a.dxf" | awk -F '\t' '$2 == "POLYLINE" { p = 1; next } p && $1 == 8 { printf "%s ", $2; p = 0 }')" = \
	    "MY_POT_V2 0 MY-POT_V2 RING " ]
	[ "$(pairs "$T/a.dxf" | awk -F '\t' '$1 == 0 && $2 == "LAYER" { l = 1; next } l && $1 == 2 { printf "%s ", $2; l = 0 }')" = \
	    "0 MY-POT_V2 MY_POT_V2 RING " ]
	printf 'curve %s\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\n' abcdefghijklmnopqrstuvwxyz0123456789 > "$T/long.dm"
	"$BIN/dmdxf" "$T/long.dm" | pairs /dev/stdin | grep -q "$(printf '^8\tABCDEFGHIJKLMNOPQRSTUVWXYZ01234$')"
}

@test "dmdxf: deterministic bytes; -o writes the same; records and stiffness dropped" {
	{ cat "$T/cubic.dm"; echo "point 0.5 1 1 1"; echo "drag 0 0 0 1 1 1"; cat "$T/surf.dm"; } | grep -v '^dm' > "$T/rec.dm"
	{ cat "$T/cubic.dm" "$T/surf.dm"; } | grep -v '^dm' > "$T/plain.dm"
	for f in "" -s -f "-e 0.01"; do
		"$BIN/dmdxf" $f "$T/rec.dm" > "$T/a.dxf"
		"$BIN/dmdxf" $f -o "$T/b.dxf" < "$T/plain.dm"
		cmp "$T/a.dxf" "$T/b.dxf"
		# the curve and the surface, nothing for the records: a POLYLINE
		# (or SPLINE) and a polyface (or 3DFACEs), no POINT
		case $f in
		-s) want="1 1 0 0" ;;
		-f) want="1 0 1 0" ;;
		*) want="2 0 0 0" ;;
		esac
		got=$(pairs "$T/b.dxf" | awk -F '\t' '$1 == 0 { n[$2]++ }
		    END { print n["POLYLINE"] + 0, n["SPLINE"] + 0, (n["3DFACE"] > 0), n["POINT"] + 0 }')
		[ "$got" = "$want" ] || { echo "$f: $got, want $want"; false; }
	done
}

@test "dmdxf: an empty input is an empty drawing" {
	run "$BIN/dmdxf" /dev/null
	[ "$status" -eq 0 ]
	[[ "$output" == *"ENTITIES"* ]]
	run "$BIN/dmdxf" -s /dev/null
	[ "$status" -eq 0 ]
	[[ "$output" == *"OBJECTS"* ]]
}

@test "dmdxf: too large a polyface, a bad record: exit 1, FILE:LINE, nothing on stdout" {
	echo keep > "$T/out.dxf"
	expect_bad_input "dmdxf: $T/surf.dm:2: a polyface mesh of 301 x 401 vertices exceeds DXF's 32767" "-f" \
	    "$BIN/dmdxf" -n 100,100 -o "$T/out.dxf" "$T/surf.dm"
	[ "$(cat "$T/out.dxf")" = keep ]
	run "$BIN/dmdxf" -f -n 100,100 "$T/surf.dm"
	[ "$status" -eq 0 ]
	expect_bad_input "dmdxf: $T/surf.dm:2: " "sampled points" "$BIN/dmdxf" -f -n 1000000 "$T/surf.dm"
	expect_bad_input "dmdxf: $S/ring.dm:3: 4 knot spans of 1000000 points each exceed 2000000 sampled points" "-n" \
	    "$BIN/dmdxf" -n 1000000 "$S/ring.dm"
	# a chord height doubles cannot resolve is refused before any sampling
	expect_bad_input "dmdxf: $S/ring.dm:3: -e 1e-300 is below 1e-10 of the curve's size 6" "" \
	    "$BIN/dmdxf" -e 1e-300 "$S/ring.dm"
	printf 'curve\ndegree 1\ncp 0 0 0\ncp 1 0 0 2\nend\n' > "$T/bad.dm"
	expect_bad_input "dmdxf: $T/bad.dm:4: " "" "$BIN/dmdxf" "$T/bad.dm"
}

@test "dmdxf: usage errors exit 2, -h exits 0" {
	for args in "-n 0" "-n 2,0" "-n x" "-n 1,2,3" "-n 1000001" "-e 0" "-e -1" "-e x" "-q"; do
		expect_usage "$BIN/dmdxf" $args "$T/cubic.dm"
	done
	expect_usage "$BIN/dmdxf" "$T/cubic.dm" "$T/cubic.dm"
	run "$BIN/dmdxf" -h
	[ "$status" -eq 0 ]
	[[ "$output" == "usage: dmdxf"* ]]
}

@test "dmdxf -e: too many knot spans for the budget advises what applies with -e, and it works" {
	awk 'BEGIN { print "curve big"; print "degree 3"
		for (i = 0; i < 700003; i++) printf "cp %d %.6f 0\n", i, sin(i * 0.001); print "end" }' > "$T/spans.dm"
	expect_bad_input "dmdxf: $T/spans.dm:1: " "700000 knot spans of 3 points each exceed 2000000 sampled points: -e starts from degree-many points a span; use -n 1 instead of -e, or spline entities (-s)" \
	    "$BIN/dmdxf" -e 0.01 "$T/spans.dm"
	"$BIN/dmdxf" -n 1 "$T/spans.dm" > /dev/null
	"$BIN/dmdxf" -s -e 0.01 "$T/spans.dm" > /dev/null
}
