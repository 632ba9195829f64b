#!/usr/bin/env bats
# dmmesh's meshes read by real mesh programs: meshio (Debian
# python3-meshio) reads every OBJ, STL and PLY, with the points and
# triangles it should find, every point on the surface (dmeval's point at
# the point's texture coordinates, which are the parameters of these
# surfaces' [0, 1] x [0, 1] domains), and an STL's points the OBJ's;
# admesh (Debian admesh) finds the pot closed but for its lip, and the pot
# with its lid, a sphere and a torus closed, in one part, consistently
# oriented, with the facet normals their vertices give.  The meshio
# helper is tests/interop/meshcheck.py.  Each half is skipped when its
# program is missing.

bats_require_minimum_version 1.5.0

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../../bin}"
	if [ -x /usr/bin/python3 ]; then PY=/usr/bin/python3; else PY=python3; fi
	CHECK="$PY $BATS_TEST_DIRNAME/meshcheck.py"
	T=$BATS_TEST_TMPDIR
	"$BIN/dmsolve" "$BATS_TEST_DIRNAME/../../data/ex4" | "$BIN/dmrevolve" -a y > "$T/pot.dm"
	printf 'curve lid\ndegree 1\ncp 1.999999999380855 6.00000000055713 0 0.9999999999583282\ncp 0 6.00000000055713 0 0.9999999999583282\nend\n' |
	    "$BIN/dmrevolve" -a y > "$T/lid.dm"
	cat "$T/pot.dm" "$T/lid.dm" > "$T/closed.dm"
	printf 'curve sphere\ndegree 2\nknots 0 0 0 0.5 0.5 1 1 1\ncp 0 -1 0 1\ncp 1 -1 0 0.7071067811865476\ncp 1 0 0 1\ncp 1 1 0 0.7071067811865476\ncp 0 1 0 1\nend\n' |
	    "$BIN/dmrevolve" -a y > "$T/sphere.dm"
	printf 'curve torus\ndegree 2\nknots 0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1\ncp 3 0 0 1\ncp 3 1 0 0.7071067811865476\ncp 2 1 0 1\ncp 1 1 0 0.7071067811865476\ncp 1 0 0 1\ncp 1 -1 0 0.7071067811865476\ncp 2 -1 0 1\ncp 3 -1 0 0.7071067811865476\ncp 3 0 0 1\nend\n' |
	    "$BIN/dmrevolve" -a y > "$T/torus.dm"
	printf 'surface patch\ndegree 2 1\nsize 3 2\ncp 0 0 0\ncp 0 1 0.5\ncp 1 0 1\ncp 1 1 0\ncp 2 0 0\ncp 2 1 1\nend\n' > "$T/patch.dm"
}

need_meshio() {
	$PY -c 'import meshio' 2>/dev/null || skip "meshio is not installed (Debian: python3-meshio)"
}

need_admesh() {
	command -v admesh >/dev/null || skip "admesh is not installed (Debian: admesh)"
}

# onsurface FILE DM SIZE: meshio's points of FILE against dmeval's points
# of DM at meshio's texture coordinates, within 1e-9 of SIZE
onsurface() {
	$CHECK uv "$1" > "$T/uv.txt"
	$CHECK points "$1" > "$T/pts.txt"
	"$BIN/dmeval" -f "$T/uv.txt" "$2" | paste -d ' ' - "$T/pts.txt" |
	    awk -v tol="$3" 'function abs(a) { return a < 0 ? -a : a }
		{ d = abs($1 - $4) + abs($2 - $5) + abs($3 - $6); if (d > m) m = d; n++ }
		END { printf "%d points, largest distance %.2g\n", n, m; exit !(n > 0 && m <= 1e-9 * tol) }'
}

@test "mesh interop: meshio reads every OBJ, STL and PLY with the points and triangles of the closed form" {
	need_meshio
	# the pot at -n 30,40: 1 + 29 x 39 vertices, 2 x 29 x 39 - 39 triangles
	for f in obj stl stlb ply; do
		ext=$f; [ $f = stlb ] && ext=stl
		"$BIN/dmmesh" -F $f -n 30,40 "$T/pot.dm" > "$T/pot.$ext"
		run $CHECK info "$T/pot.$ext"
		echo "$f: $output"
		[ "${lines[0]}" = "points 1132" ]
		[ "${lines[1]}" = "triangle 2223" ]
		case $f in
		obj) [ "${lines[2]}" = "data obj:vn obj:vt" ] ;;
		ply) [ "${lines[2]}" = "data nx ny nz s t" ] ;;
		esac
	done
	# the sphere, the torus, the patch, with -n and -e, against the OBJ's own counts
	for s in sphere torus patch closed; do
		for g in "-n 7,9" "-e 0.01"; do
			"$BIN/dmmesh" $g "$T/$s.dm" > "$T/m.obj"
			v=$(grep -c '^v ' "$T/m.obj") t=$(grep -c '^f ' "$T/m.obj")
			for f in obj stl stlb ply; do
				ext=$f; [ $f = stlb ] && ext=stl
				"$BIN/dmmesh" -F $f $g "$T/$s.dm" > "$T/m.$ext"
				run $CHECK info "$T/m.$ext"
				echo "$s $g $f: $output"
				# STL has no shared vertices: meshio merges equal points,
				# and on one -n grid the pot's and the lid's lip are one
				# (an -e grid is each surface's own: not counted)
				if [ $s = closed ] && [ $ext = stl ] && [ "$g" = "-n 7,9" ]; then
					[ "${lines[0]}" = "points $((v - 8))" ]
				elif [ $s != closed ] || [ $ext != stl ]; then
					[ "${lines[0]}" = "points $v" ]
				fi
				[ "${lines[1]}" = "triangle $t" ]
			done
		done
	done
}

@test "mesh interop: every point meshio reads of an OBJ or PLY is dmeval's, within 1e-9 of the size" {
	need_meshio
	for s in pot:6 sphere:2 torus:6 patch:2; do
		for g in "-n 9,13" "-e 0.001"; do
			for f in obj ply; do
				"$BIN/dmmesh" -F $f $g "$T/${s%:*}.dm" > "$T/m.$f"
				run onsurface "$T/m.$f" "$T/${s%:*}.dm" "${s#*:}"
				echo "$s $g $f: $output"
				[ "$status" -eq 0 ]
			done
		done
	done
	# a point moved by 1e-8 is seen
	"$BIN/dmmesh" -n 9,13 "$T/pot.dm" | awk '$1 == "v" && !done { $2 += 1e-8; done = 1 } { print }' > "$T/bad.obj"
	run onsurface "$T/bad.obj" "$T/pot.dm" 6
	[ "$status" -ne 0 ]
}

@test "mesh interop: meshio's points of an STL are the OBJ's, exactly in ASCII, as floats in binary" {
	need_meshio
	for s in pot sphere torus patch; do
		"$BIN/dmmesh" -e 0.001 "$T/$s.dm" > "$T/m.obj"
		"$BIN/dmmesh" -F stl -e 0.001 "$T/$s.dm" > "$T/a.stl"
		"$BIN/dmmesh" -F stlb -e 0.001 "$T/$s.dm" > "$T/b.stl"
		run $CHECK sameset "$T/a.stl" "$T/m.obj"
		echo "$s ascii: $output"
		[[ "$output" = *" points, 0 differ" ]]
		run $CHECK sameset "$T/b.stl" "$T/m.obj" f32
		echo "$s binary: $output"
		[[ "$output" = *" points, 0 differ" ]]
	done
}

# admesh_report STL: admesh's exact check, with the normals' directions
# and values checked and the holes filled, as "KEY VALUE" lines
admesh_report() {
	admesh -e -f -d -v "$1" | awk -F ':' '
	/^Number of facets/ { split($2, a, " "); print "facets", a[1] }
	/^Total disconnected facets/ { split($2, a, " "); print "disconnected", a[1] }
	/^Facets with 1 disconnected edge/ { split($2, a, " "); print "open1", a[1] }
	/^Number of parts/ { split($2, a, " "); print "parts", a[1] }
	/^Degenerate facets/ { print "degenerate", $2 + 0 }
	/^Facets added/ { print "added", $2 + 0 }
	/^Facets reversed/ { print "reversed", $2 + 0 }
	/^Backwards edges/ { print "backwards", $2 + 0 }
	/^Normals fixed/ { print "normals", $2 + 0 }' | tr '\n' ' '
}

@test "mesh interop: admesh finds the pot closed but at its lip, the pot and lid, sphere and torus closed and oriented" {
	need_admesh
	for f in stl stlb; do
		"$BIN/dmmesh" -F $f -n 30,40 "$T/pot.dm" > "$T/pot.stl"
		# no hole filling here: the lip's 39 facets have one open edge each
		run sh -c "admesh -e -d -v '$T/pot.stl' | grep -E '^(Facets with|Total disconnected|Backwards|Normals fixed|Facets reversed|Degenerate)'"
		echo "$output"
		[[ "${lines[0]}" =~ ^Facets\ with\ 1\ disconnected\ edge\ *:\ *39\ *39$ ]]
		[[ "${lines[1]}" =~ ^Facets\ with\ 2\ disconnected\ edges\ :\ *0\ *0$ ]]
		[[ "${lines[2]}" =~ ^Facets\ with\ 3\ disconnected\ edges\ :\ *0\ *0$ ]]
		[[ "${lines[3]}" =~ ^Total\ disconnected\ facets\ *:\ *39\ *39$ ]]
		# none degenerate, reversed, backwards, of a wrong normal
		for k in 4 5 6 7; do
			[[ "${lines[$k]}" =~ :\ *0$ ]]
		done
		for s in closed sphere torus; do
			for g in "-n 30,40" "-n 4,5" "-e 0.001"; do
				[ $s = closed ] && [ "${g%% *}" = -e ] && continue
				"$BIN/dmmesh" -F $f $g "$T/$s.dm" > "$T/s.stl"
				t=$("$BIN/dmmesh" $g "$T/$s.dm" | grep -c '^f ')
				run admesh_report "$T/s.stl"
				echo "$s $g $f: $output"
				[ "$output" = "facets $t open1 0 disconnected 0 parts 1 degenerate 0 added 0 reversed 0 backwards 0 normals 0 " ]
			done
		done
	done
	# a facet turned the wrong way is seen
	"$BIN/dmmesh" -F stl -n 13,17 "$T/sphere.dm" |
	    awk '/vertex/ && ++k == 2 { b = $0; next } /vertex/ && k == 3 { print; print b; next } { print }' > "$T/bad.stl"
	run admesh_report "$T/bad.stl"
	echo "$output"
	[[ "$output" != *"reversed 0 backwards 0"* ]]
}
