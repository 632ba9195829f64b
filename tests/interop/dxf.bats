#!/usr/bin/env bats
# dmdxf's drawings read by a real DXF library: ezdxf (Debian
# python3-ezdxf).  Every file dmdxf writes here must load, pass ezdxf's
# auditor and its recover loader with no error and no fix, and hold the
# entities, vertex coordinates and SPLINE data that dmeval and the curve
# itself say it should; ezdxf's own NURBS evaluation of each SPLINE must
# agree with dmeval.  The helper is tests/interop/dxfcheck.py.

bats_require_minimum_version 1.5.0

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../../bin}"
	if [ -x /usr/bin/python3 ]; then PY=/usr/bin/python3; else PY=python3; fi
	$PY -c 'import ezdxf' 2>/dev/null || skip "ezdxf is not installed (Debian: python3-ezdxf)"
	CHECK="$PY $BATS_TEST_DIRNAME/dxfcheck.py"
	T=$BATS_TEST_TMPDIR
	# vase: non-planar, uneven knots; ring: a rational circle, closed and
	# planar; arc: rational, uneven weights; wall: uniform knots
	S=$BATS_TEST_DIRNAME/../sweep
	for f in vase ring arc wall; do
		grep -v '^dm' "$S/$f.dm" > "$T/$f.dm"
	done
	"$BIN/dmrevolve" -a y "$T/wall.dm" > "$T/pot.dm"
	"$BIN/dmextrude" -d 0,0,2 "$T/arc.dm" > "$T/arcwall.dm"
	cat "$T/vase.dm" "$T/ring.dm" "$T/arc.dm" "$T/pot.dm" "$T/arcwall.dm" | grep -v '^dm' > "$T/all.dm"
}

# audit FILE: the auditors' verdict must be clean
audit() {
	run $CHECK audit "$1"
	echo "$output"
	[ "$status" -eq 0 ]
	[ "${lines[1]}" = "audit errors 0 fixes 0" ]
	[ "${lines[2]}" = "recover errors 0 fixes 0" ]
}

# compare two files of "x y z" lines within TOL: prints "N points, M differ"
compare() {
	awk -v tol="$3" 'function abs(a) { return a < 0 ? -a : a }
	NR == FNR { if (NF) { a[++n] = $0 }; next }
	NF { split(a[++k], q, " ")
		if (abs(q[1] - $1) + abs(q[2] - $2) + abs(q[3] - $3) > tol) bad++ }
	END { printf "%d points, %d differ\n", k, bad + 0; if (k != n) print "count", n, k }' "$1" "$2"
}

@test "dxf interop: every form dmdxf writes passes ezdxf's audit and recover with no error or fix" {
	for opts in "" "-f" "-n 3,5" "-e 0.001" "-s" "-s -f" "-s -e 0.01"; do
		"$BIN/dmdxf" $opts "$T/all.dm" > "$T/a.dxf"
		audit "$T/a.dxf"
	done
	"$BIN/dmdxf" /dev/null > "$T/e.dxf"
	audit "$T/e.dxf"
	"$BIN/dmdxf" -s /dev/null > "$T/e.dxf"
	audit "$T/e.dxf"
}

@test "dxf interop: versions, entities and layers as ezdxf sees them" {
	"$BIN/dmdxf" -n 2 "$T/all.dm" > "$T/a.dxf"
	run $CHECK audit "$T/a.dxf"
	[ "${lines[0]}" = "version AC1009" ]
	[ "${lines[3]}" = "entities POLYLINE 5" ]
	[ "${lines[4]}" = "layers 0 RING VASE WALL" ]
	"$BIN/dmdxf" -s -f -n 2 "$T/all.dm" > "$T/a.dxf"
	run $CHECK audit "$T/a.dxf"
	[ "${lines[0]}" = "version AC1015" ]
	# pot: 4 spans x 2 + 1 = 7 rows of 9 columns, 48 cells; wall: 2 x 2 spans, 4 x 2
	[ "${lines[3]}" = "entities 3DFACE 56 SPLINE 3" ]
}

@test "dxf interop: POLYLINE vertices ezdxf reads are dmeval's points" {
	for n in 1 6; do
		"$BIN/dmdxf" -n $n "$T/wall.dm" > "$T/a.dxf"
		$CHECK points "$T/a.dxf" > "$T/v.txt"
		"$BIN/dmeval" -n $((3 * n + 1)) "$T/wall.dm" > "$T/e.txt"
		run compare "$T/e.txt" "$T/v.txt" 1e-12
		[ "$output" = "$((3 * n + 1)) points, 0 differ" ]
	done
	run compare "$T/v.txt" "$T/v.txt" 0
	"$BIN/dmeval" -n 19 "$T/ring.dm" > "$T/e.txt"
	run compare "$T/e.txt" "$T/v.txt" 1e-12
	[[ "$output" != *", 0 differ" ]]
}

@test "dxf interop: polyface vertices and 3DFACE corners ezdxf reads are dmeval's grid" {
	"$BIN/dmdxf" -n 2,3 "$T/pot.dm" > "$T/a.dxf"
	$CHECK points "$T/a.dxf" > "$T/v.txt"
	# u: 3 spans x 2 + 1 = 7; v: 4 arcs x 3 + 1 = 13
	"$BIN/dmeval" -n 7,13 "$T/pot.dm" > "$T/e.txt"
	run compare "$T/e.txt" "$T/v.txt" 1e-12
	[ "$output" = "91 points, 0 differ" ]
	# 3DFACE corners: cell (i, j) is grid (i, j) (i+1, j) (i+1, j+1) (i, j+1)
	"$BIN/dmdxf" -f -n 2,3 "$T/pot.dm" > "$T/f.dxf"
	$CHECK points "$T/f.dxf" > "$T/c.txt"
	awk 'NF { g[n++] = $0 } END { for (i = 0; i < 6; i++) for (j = 0; j < 12; j++) {
		print g[i * 13 + j]; print g[(i + 1) * 13 + j]; print g[(i + 1) * 13 + j + 1]; print g[i * 13 + j + 1] } }' \
	    "$T/e.txt" > "$T/g.txt"
	run compare "$T/g.txt" "$T/c.txt" 1e-12
	[ "$output" = "288 points, 0 differ" ]
}

@test "dxf interop: SPLINE data ezdxf reads is the curve's: degree, knots, weights, control points, flags" {
	for f in vase ring arc; do
		"$BIN/dmdxf" -s "$T/$f.dm" > "$T/a.dxf"
		$CHECK spline "$T/a.dxf" > "$T/s.txt"
		run awk '
		BEGIN { nc = 0; nu = 0; k = 0 }
		NR == FNR && $1 == "degree" { p = $2 }
		NR == FNR && $1 == "knots" { for (i = 2; i <= NF; i++) U[nu++] = $i + 0 }
		NR == FNR && $1 == "cp" { X[nc] = $2 + 0; Y[nc] = $3 + 0; Z[nc] = $4 + 0; W[nc] = (NF > 4 ? $5 + 0 : 1); r = NF > 4; nc++ }
		NR == FNR { next }
		$1 == "degree" && $2 != p { bad = bad " degree" }
		$1 == "knots" { if (NF - 1 != nu) bad = bad " nknots"; for (i = 2; i <= NF; i++) if ($i + 0 != U[i - 2]) bad = bad " knot" }
		$1 == "weights" { sw = 1; if (NF - 1 != nc) bad = bad " nweights"; for (i = 2; i <= NF; i++) if ($i + 0 != W[i - 2]) bad = bad " weight" }
		$1 == "cp" { if ($2 + 0 != X[k] || $3 + 0 != Y[k] || $4 + 0 != Z[k]) bad = bad " cp"; k++ }
		$1 == "flags" { fl = $0 }
		END { if (k != nc) bad = bad " ncp"; if (sw != r) bad = bad " rational"; print (bad == "" ? "same" : bad); print fl }' "$T/$f.dm" "$T/s.txt"
		[ "${lines[0]}" = same ] || { echo "$f: $output"; false; }
		case $f in
		vase) [ "${lines[1]}" = "flags 0 closed 0 rational 0 planar 0" ] ;;
		ring) [ "${lines[1]}" = "flags 13 closed 1 rational 1 planar 1" ] ;;
		arc) [ "${lines[1]}" = "flags 4 closed 0 rational 1 planar 0" ] ;;
		esac
	done
	"$BIN/dmdxf" -s "$T/ring.dm" > "$T/a.dxf"
	[ "$($CHECK spline "$T/a.dxf" | grep normal)" = "normal 0.0 0.0 1.0" ]
}

@test "dxf interop: ezdxf's evaluation of each SPLINE agrees with dmeval" {
	"$BIN/dmdxf" -s "$T/all.dm" > "$T/a.dxf"
	$CHECK splinepts "$T/a.dxf" 57 > "$T/x.txt"
	cat "$T/vase.dm" "$T/ring.dm" "$T/arc.dm" | "$BIN/dmeval" -n 57 > "$T/e.txt"
	run compare "$T/e.txt" "$T/x.txt" 1e-12
	[ "$output" = "171 points, 0 differ" ]
}
