#!/usr/bin/env bats
# dmmesh: the meshes are read back here with awk, independently of the C
# code.  Vertices are compared with dmeval's points at the parameters
# their texture coordinates give (every surface here has the domain
# [0, 1] x [0, 1], so the texture coordinates are the parameters; the
# number text of both is the shortest round trip, so equal text is equal
# doubles); normals with tangents that dmeval's points give by finite
# differences; the counts of a grid with their closed form; closedness
# by the edges of the triangles, each of which must be shared by exactly
# two triangles running it in opposite directions.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	"$BIN/dmsolve" "$BATS_TEST_DIRNAME/../data/ex4" | "$BIN/dmrevolve" -a y > "$T/pot.dm"
	# the lid: a line across the pot's lip, its end the section's last
	# control point and weight, so that its rim is the pot's, bit for bit
	printf 'curve lid\ndegree 1\ncp 1.999999999380855 6.00000000055713 0 0.9999999999583282\ncp 0 6.00000000055713 0 0.9999999999583282\nend\n' |
	    "$BIN/dmrevolve" -a y > "$T/lid.dm"
	# a sphere (two exact poles and a seam) and a torus (closed both ways)
	printf 'curve sphere\ndegree 2\nknots 0 0 0 0.5 0.5 1 1 1\ncp 0 -1 0 1\ncp 1 -1 0 0.7071067811865476\ncp 1 0 0 1\ncp 1 1 0 0.7071067811865476\ncp 0 1 0 1\nend\n' |
	    "$BIN/dmrevolve" -a y > "$T/sphere.dm"
	printf 'curve torus\ndegree 2\nknots 0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1\ncp 3 0 0 1\ncp 3 1 0 0.7071067811865476\ncp 2 1 0 1\ncp 1 1 0 0.7071067811865476\ncp 1 0 0 1\ncp 1 -1 0 0.7071067811865476\ncp 2 -1 0 1\ncp 3 -1 0 0.7071067811865476\ncp 3 0 0 1\nend\n' |
	    "$BIN/dmrevolve" -a y > "$T/torus.dm"
	# an open, twisted patch (no merges)
	printf 'surface patch\ndegree 2 1\nsize 3 2\ncp 0 0 0\ncp 0 1 0.5\ncp 1 0 1\ncp 1 1 0\ncp 2 0 0\ncp 2 1 1\nend\n' > "$T/patch.dm"
}

# counts FILE: "v VT VN F" of an OBJ: its v, vt, vn and f lines
counts() {
	awk '{ c[$1]++ } END { printf "%d %d %d %d\n", c["v"], c["vt"], c["vn"], c["f"] }' "$1"
}

# vertex_params OBJ: the vertices' texture coordinates, "s t" a line
vertex_params() {
	awk '$1 == "vt" { print $2, $3 }' "$1"
}

# edges STL: "E edges, B open, K bad": every triangle edge a -> b (the
# vertex text as key) must have one b -> a and no second a -> b; an
# edge without its reverse is open (its ends are printed to open.txt),
# one with a repeat is bad
edges() {
	awk -v open="$T/open.txt" '$1 == "vertex" { v[k++] = $2 " " $3 " " $4
		if (k == 3) { for (i = 0; i < 3; i++) d[v[i] "|" v[(i + 1) % 3]]++; k = 0 } }
	END { for (e in d) { split(e, ab, "|"); n++
		if (d[e] > 1) bad++
		if (!((ab[2] "|" ab[1]) in d)) { o++; print ab[1] > open; print ab[2] > open }
		else if (d[ab[2] "|" ab[1]] != d[e]) bad++ }
	printf "%d directed edges, %d open, %d bad\n", n, o, bad }' "$1"
}

@test "dmmesh: bad input is exit 1, one line FILE:LINE: message, nothing on standard output" {
	printf 'surface s\ndegree 1 1\nsize 2 2\ncp 0 0 0\nend\n' > "$T/short.dm"
	expect_bad_input "dmmesh: $T/short.dm:" "" "$BIN/dmmesh" "$T/short.dm"
	# a curve has no place in STL or PLY: its line
	{ cat "$T/patch.dm"; straight_curve 4 beam; } > "$T/mixed.dm"
	for f in stl stlb ply; do
		expect_bad_input "dmmesh: $T/mixed.dm:11: " "a curve has no triangles" \
		    "$BIN/dmmesh" -F $f "$T/mixed.dm"
	done
	"$BIN/dmmesh" "$T/mixed.dm" > /dev/null
	# a tolerance below what doubles resolve, for a surface and a curve
	expect_bad_input "dmmesh: $T/pot.dm:2: " "below 1e-10 of the surface's size" \
	    "$BIN/dmmesh" -e 1e-11 "$T/pot.dm"
	straight_curve 4 > "$T/beam.dm"
	expect_bad_input "dmmesh: $T/beam.dm:1: " "below 1e-10 of the curve's size" \
	    "$BIN/dmmesh" -e 1e-12 "$T/beam.dm"
	# binary STL holds floats
	sed 's/^cp 2 1 1$/cp 2 1 1e39/' "$T/patch.dm" > "$T/big.dm"
	expect_bad_input "dmmesh: $T/big.dm:1: " "binary STL holds floats" \
	    "$BIN/dmmesh" -F stlb "$T/big.dm"
	"$BIN/dmmesh" -F stl -n 2 "$T/big.dm" > /dev/null
	# w x overflows in the homogeneous sums: the point is not finite
	printf 'surface s\ndegree 1 1\nsize 2 2\ncp 0 0 0 1\ncp 0 1 0 1\ncp 1e300 0 0 1e10\ncp 1 1 0 1\nend\n' > "$T/huge.dm"
	expect_bad_input "dmmesh: $T/huge.dm:1: " "overflows" "$BIN/dmmesh" "$T/huge.dm"
	# a zigzag of 2000 spans to the finest tolerance: too many parameters
	awk 'BEGIN { print "surface zig"; print "degree 3 1"; print "size 2000 2"
		for (i = 0; i < 2000; i++) { y = i % 2; print "cp", i, y, 0; print "cp", i, y, 1 }
		print "end" }' > "$T/zig.dm"
	expect_bad_input "dmmesh: $T/zig.dm:1: " "more than 1000000 parameters in u" \
	    "$BIN/dmmesh" -e 3e-7 "$T/zig.dm"
}

@test "dmmesh: usage errors are exit 2" {
	for a in "-n 1" "-n 2,1" "-n 100000,100000" "-n 3,4,5" "-e 0" "-e -1" "-e x" "-F off" "-e 1 -n 3"; do
		expect_usage "$BIN/dmmesh" $a "$T/patch.dm"
	done
	run "$BIN/dmmesh" -F obj -n 3,4 "$T/patch.dm"
	[ "$status" -eq 0 ]
}

@test "dmmesh: -o OUT is replaced atomically and only on success" {
	echo old > "$T/out.obj"
	run "$BIN/dmmesh" -e 1e-12 -o "$T/out.obj" "$T/pot.dm"
	[ "$status" -eq 1 ]
	[ "$(cat "$T/out.obj")" = old ]
	[ "$(ls "$T" | grep -c tmp)" -eq 0 ]
	for f in obj stl stlb ply; do
		"$BIN/dmmesh" -F $f -n 7,9 -o "$T/out.$f" "$T/pot.dm"
		"$BIN/dmmesh" -F $f -n 7,9 "$T/pot.dm" | cmp - "$T/out.$f"
	done
}

@test "dmmesh: the output is the same bytes from one run to the next, from a file or a pipe" {
	for f in obj stl stlb ply; do
		for g in "-n 13,17" "-e 0.01"; do
			"$BIN/dmmesh" -F $f $g "$T/pot.dm" > "$T/a"
			"$BIN/dmmesh" -F $f $g < "$T/pot.dm" > "$T/b"
			cmp "$T/a" "$T/b"
			[ -s "$T/a" ]
		done
	done
}

@test "dmmesh: v, vt, vn and f of an -n grid have their closed form" {
	for n in 2,2 2,3 3,2 3,5 11,7 40,30; do
		nu=${n%,*} nv=${n#*,}
		c=$(( (nu - 1) * (nv - 1) ))
		# open: every grid point a vertex, two triangles a cell
		"$BIN/dmmesh" -n $n "$T/patch.dm" > "$T/m.obj"
		[ "$(counts "$T/m.obj")" = "$((nu * nv)) $((nu * nv)) $((nu * nv)) $((2 * c))" ]
		# a closed direction of 2 points is one row: nothing is left
		[ $nu -gt 2 ] && [ $nv -gt 2 ] || continue
		# the pot: a pole at the bottom, the seam: the pole's nv - 1 cells lose one each
		"$BIN/dmmesh" -n $n "$T/pot.dm" > "$T/m.obj"
		v=$((1 + c))
		[ "$(counts "$T/m.obj")" = "$v $v $v $((2 * c - (nv - 1)))" ]
		# the sphere: two poles and the seam
		"$BIN/dmmesh" -n $n "$T/sphere.dm" > "$T/m.obj"
		v=$((2 + (nu - 2) * (nv - 1)))
		[ "$(counts "$T/m.obj")" = "$v $v $v $((2 * c - 2 * (nv - 1)))" ]
		# the torus: closed both ways
		"$BIN/dmmesh" -n $n "$T/torus.dm" > "$T/m.obj"
		[ "$(counts "$T/m.obj")" = "$c $c $c $((2 * c))" ]
	done
	# PLY and STL say as much
	"$BIN/dmmesh" -F ply -n 11,7 "$T/pot.dm" > "$T/m.ply"
	grep -q '^element vertex 61$' "$T/m.ply"
	grep -q '^element face 114$' "$T/m.ply"
	[ "$("$BIN/dmmesh" -F stl -n 11,7 "$T/pot.dm" | grep -c '^  facet normal')" -eq 114 ]
	[ "$("$BIN/dmmesh" -F stlb -n 11,7 "$T/pot.dm" | wc -c)" -eq $((84 + 50 * 114)) ]
}

@test "dmmesh: every vertex is dmeval's point at its parameters, bit for bit" {
	for s in pot sphere torus patch; do
		for g in "-n 9,13" "-e 0.01"; do
			"$BIN/dmmesh" $g "$T/$s.dm" > "$T/m.obj"
			vertex_params "$T/m.obj" > "$T/p.txt"
			awk '$1 == "v" { print $2, $3, $4 }' "$T/m.obj" > "$T/v.txt"
			"$BIN/dmeval" -f "$T/p.txt" "$T/$s.dm" > "$T/e.txt"
			[ -s "$T/v.txt" ]
			cmp "$T/v.txt" "$T/e.txt"
		done
	done
	# the -n grid is dmeval's -n grid: the pot's own vertices are its points
	"$BIN/dmmesh" -n 9,13 "$T/pot.dm" | awk '$1 == "v" { print $2, $3, $4 }' > "$T/v.txt"
	"$BIN/dmeval" -n 9,13 "$T/pot.dm" | awk 'NF { i = int(n / 13); j = n % 13; n++
		if (!(i == 0 && j > 0) && j < 12) print }' | cmp - "$T/v.txt"
	# and a merged grid point is within 1e-9 of the size (6) of its vertex
	"$BIN/dmeval" -n 9,13 "$T/pot.dm" | awk 'NF { i = int(n / 13); j = n % 13; n++
		if (i == 0) print $0 " " q[0]; else if (j == 0) r = $0; else if (j == 12) print $0 " " r
		if (i == 0 && j == 0) q[0] = $0 }' |
	    max_within '($1 - $4 < 0 ? $4 - $1 : $1 - $4) + ($2 - $5 < 0 ? $5 - $2 : $2 - $5) + ($3 - $6 < 0 ? $6 - $3 : $3 - $6)' 6e-9
}

# normal_check OBJ DM: each vertex normal is a unit vector perpendicular
# to the tangents that dmeval's points 1e-6 apart in u and in v give, on
# the side of their cross product; prints the worst of each
normal_check() {
	awk -v h=1e-6 '$1 == "vt" { u = $2; v = $3
		a = u - h < 0 ? 0 : u - h; b = u + h > 1 ? 1 : u + h
		c = v - h < 0 ? 0 : v - h; d = v + h > 1 ? 1 : v + h
		print a, v; print b, v; print u, c; print u, d }' "$1" > "$T/fd.txt"
	"$BIN/dmeval" -f "$T/fd.txt" "$2" > "$T/fe.txt"
	awk 'NR == FNR { P[NR - 1] = $0; next }
	function dot(a, b) { return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] }
	function sub3(x, y, r,  p, q) { split(P[x], p, " "); split(P[y], q, " ")
		r[1] = q[1] - p[1]; r[2] = q[2] - p[2]; r[3] = q[3] - p[3] }
	$1 == "vn" { n[1] = $2; n[2] = $3; n[3] = $4; k = 4 * m++
		sub3(k, k + 1, tu); sub3(k + 2, k + 3, tv)
		len = sqrt(dot(n, n)); if ((len - 1) ^ 2 > unit) unit = (len - 1) ^ 2
		lu = sqrt(dot(tu, tu)); lv = sqrt(dot(tv, tv))
		if (lu > 1e-9) { e = dot(n, tu) / lu; if (e * e > worst) worst = e * e }
		if (lv > 1e-9) { e = dot(n, tv) / lv; if (e * e > worst) worst = e * e }
		if (lu > 1e-9 && lv > 1e-9) {
			c[1] = tu[2] * tv[3] - tu[3] * tv[2]; c[2] = tu[3] * tv[1] - tu[1] * tv[3]
			c[3] = tu[1] * tv[2] - tu[2] * tv[1]
			if (dot(c, c) > 1e-6 * lu * lu * lv * lv && dot(n, c) <= 0) wrong++ } }
	END { printf "%d normals, |n| - 1 %.1g, cosine to a tangent %.1g, wrong side %d\n",
		m, sqrt(unit), sqrt(worst), wrong }' "$T/fe.txt" "$1"
}

@test "dmmesh: normals are unit, perpendicular to the surface's tangents, on the S_u x S_v side" {
	for s in pot sphere torus patch; do
		"$BIN/dmmesh" -n 9,13 "$T/$s.dm" > "$T/m.obj"
		run normal_check "$T/m.obj" "$T/$s.dm"
		echo "$s: $output"
		[[ "$output" =~ ^[0-9]+\ normals,\ \|n\|\ -\ 1\ ([0-9.e-]+),\ cosine\ to\ a\ tangent\ ([0-9.e-]+),\ wrong\ side\ 0$ ]]
		awk -v a="${BASH_REMATCH[1]}" -v b="${BASH_REMATCH[2]}" 'BEGIN { exit !(a < 1e-15 && b < 1e-5) }'
	done
	# the sphere's poles: the axis, outwards from the inside of the domain
	"$BIN/dmmesh" -n 9,13 "$T/sphere.dm" | awk '$1 == "vn"' | sed -n '1p;$p' > "$T/poles.txt"
	[ "$(head -1 "$T/poles.txt")" = "vn 0 1 0" ] || [ "$(head -1 "$T/poles.txt")" = "vn -0 1 0" ] ||
	    awk '{ exit !($2 * $2 + $4 * $4 < 1e-30 && $3 > 0) }' "$T/poles.txt"
	tail -1 "$T/poles.txt" | awk '{ exit !($2 * $2 + $4 * $4 < 1e-30 && $3 < 0) }'
}

@test "dmmesh: each triangle runs counter-clockwise seen from its vertices' normals" {
	for s in pot sphere torus patch; do
		"$BIN/dmmesh" -n 9,13 "$T/$s.dm" > "$T/m.obj"
		run awk '$1 == "v" { X[++nv] = $2; Y[nv] = $3; Z[nv] = $4 }
		$1 == "vn" { NX[++nn] = $2; NY[nn] = $3; NZ[nn] = $4 }
		$1 == "f" { for (k = 2; k <= 4; k++) { split($k, q, "/"); c[k - 1] = q[1] }
			ax = X[c[2]] - X[c[1]]; ay = Y[c[2]] - Y[c[1]]; az = Z[c[2]] - Z[c[1]]
			bx = X[c[3]] - X[c[1]]; by = Y[c[3]] - Y[c[1]]; bz = Z[c[3]] - Z[c[1]]
			gx = ay * bz - az * by; gy = az * bx - ax * bz; gz = ax * by - ay * bx
			sx = sy = sz = 0
			for (k = 1; k <= 3; k++) { sx += NX[c[k]]; sy += NY[c[k]]; sz += NZ[c[k]] }
			if (gx * sx + gy * sy + gz * sz <= 0) bad++; f++ }
		END { print f " triangles, " bad + 0 " the wrong way" }' "$T/m.obj"
		echo "$s: $output"
		[[ "$output" = *" triangles, 0 the wrong way" ]]
	done
}

@test "dmmesh: the pot is closed but for its lip, and with its lid closed, oriented, in ASCII STL" {
	"$BIN/dmmesh" -F stl -n 30,40 "$T/pot.dm" > "$T/pot.stl"
	run edges "$T/pot.stl"
	echo "$output"
	# 2 x 29 x 39 - 39 triangles, 3 x 2223 edges as they run: the 39
	# edges of the lip are open, and nothing else
	[ "$output" = "6669 directed edges, 39 open, 0 bad" ]
	# the open edges' ends are the lip's: y = 6.00000000055713, radius
	# 1.999999999380855 (the section's end), to rounding
	sort -u "$T/open.txt" > "$T/lip.txt"
	[ "$(wc -l < "$T/lip.txt")" -eq 39 ]
	awk '{ r = sqrt($1 * $1 + $3 * $3); if (($2 - 6.00000000055713) ^ 2 > 1e-26 || (r - 1.999999999380855) ^ 2 > 1e-26) bad++ }
	    END { exit bad }' "$T/lip.txt"
	# (the same -n grid on both: an -e grid is the surface's own, and the
	# lid's v parameters are not the pot's)
	for g in "-n 30,40" "-n 3,4"; do
		cat "$T/pot.dm" "$T/lid.dm" | "$BIN/dmmesh" -F stl $g > "$T/closed.stl"
		run edges "$T/closed.stl"
		echo "$g: $output"
		[[ "$output" = *" directed edges, 0 open, 0 bad" ]]
	done
	for s in sphere torus; do
		# (3 points of a closed direction are 2 rows, and the cells of
		# one run back over those of the other: 4 at least)
		for g in "-n 13,17" "-n 4,4" "-e 0.001"; do
			"$BIN/dmmesh" -F stl $g "$T/$s.dm" > "$T/s.stl"
			run edges "$T/s.stl"
			echo "$s $g: $output"
			[[ "$output" = *" directed edges, 0 open, 0 bad" ]]
		done
	done
	# the same by vertex numbers in OBJ: no open edge on the sphere
	"$BIN/dmmesh" -n 13,17 "$T/sphere.dm" | awk '$1 == "f" { for (k = 2; k <= 4; k++) { split($k, q, "/"); c[k - 2] = q[1] }
		for (k = 0; k < 3; k++) d[c[k] " " c[(k + 1) % 3]]++ }
	    END { for (e in d) { split(e, ab, " "); if (d[ab[2] " " ab[1]] != 1 || d[e] != 1) bad++ }; exit bad }'
}

@test "dmmesh: binary STL is the ASCII STL's numbers as little-endian floats" {
	"$BIN/dmmesh" -F stlb -n 5,6 "$T/pot.dm" > "$T/b.stl"
	"$BIN/dmmesh" -F stl -n 5,6 "$T/pot.dm" > "$T/a.stl"
	[ "$(head -c 17 "$T/b.stl")" = "dmmesh binary STL" ]
	n=$(grep -c 'facet normal' "$T/a.stl")
	[ "$(od -A n -t u4 --endian=little -j 80 -N 4 "$T/b.stl" | tr -d ' ')" -eq "$n" ]
	[ "$(wc -c < "$T/b.stl")" -eq $((84 + 50 * n)) ]
	# the facets' 12 floats each, and their 2 attribute bytes 0
	for ((k = 0; k < n; k++)); do
		od -A n -t f4 --endian=little -j $((84 + 50 * k)) -N 48 -w48 -v "$T/b.stl"
	done > "$T/b.txt"
	for ((k = 0; k < n; k++)); do
		od -A n -t u2 -j $((84 + 50 * k + 48)) -N 2 "$T/b.stl"
	done | sort -u | tr -d ' ' | grep -qx 0
	awk '$1 == "facet" { l = $3 " " $4 " " $5 } $1 == "vertex" { l = l " " $2 " " $3 " " $4; if (++k % 3 == 0) print l }' \
	    "$T/a.stl" > "$T/a.txt"
	# as floats: within 2^-24 of each number, and od's 7 digits
	run awk '{ for (i = 1; i <= 12; i++) { d = $i - $(i + 12); d = d < 0 ? -d : d
		r = d / (($i < 0 ? -$i : $i) + 1e-30); if (d > 1e-30 && r > m) m = r }; n++ }
	    END { printf "%d facets, relative difference %.2g\n", n, m; exit !(n > 0 && m <= 2 ^ -24 + 1e-7) }' \
	    <(paste -d ' ' "$T/a.txt" "$T/b.txt")
	echo "$output"
	[ "$status" -eq 0 ]
}

@test "dmmesh: PLY holds the OBJ's vertices, normals and texture coordinates, its faces from 0" {
	"$BIN/dmmesh" -F ply -e 0.05 "$T/pot.dm" > "$T/m.ply"
	"$BIN/dmmesh" -e 0.05 "$T/pot.dm" > "$T/m.obj"
	nv=$(awk '$1 == "element" && $2 == "vertex" { print $3 }' "$T/m.ply")
	nf=$(awk '$1 == "element" && $2 == "face" { print $3 }' "$T/m.ply")
	[ "$(counts "$T/m.obj")" = "$nv $nv $nv $nf" ]
	awk '$1 == "v" { p = $2 " " $3 " " $4 } $1 == "vn" { n = $2 " " $3 " " $4 } $1 == "vt" { t = $2 " " $3 }
	    $1 == "vn" { print p, n, t }' "$T/m.obj" > "$T/o.txt"
	sed -n "/^end_header$/,\$p" "$T/m.ply" | sed -n "2,$((nv + 1))p" | cmp - "$T/o.txt"
	sed -n "/^end_header$/,\$p" "$T/m.ply" | tail -n "$nf" | awk '{ printf "f %d/%d/%d %d/%d/%d %d/%d/%d\n",
	    $2 + 1, $2 + 1, $2 + 1, $3 + 1, $3 + 1, $3 + 1, $4 + 1, $4 + 1, $4 + 1 }' > "$T/f.txt"
	grep '^f ' "$T/m.obj" | cmp - "$T/f.txt"
	# two surfaces: the second's faces are numbered after the first's vertices
	cat "$T/patch.dm" "$T/patch.dm" | "$BIN/dmmesh" -F ply -n 2 | tail -1 | grep -qx '3 4 7 5'
}

@test "dmmesh: OBJ objects are named, curves are polylines through dmeval's points" {
	{ straight_curve 5 beam; cat "$T/patch.dm"; sed 's/^surface patch$/surface/' "$T/patch.dm"; } > "$T/mixed.dm"
	"$BIN/dmmesh" -n 7,3 "$T/mixed.dm" > "$T/m.obj"
	[ "$(grep '^o ' "$T/m.obj" | tr '\n' ' ')" = "o beam o patch o surface3 " ]
	# the beam: 7 points, then the l line; the surfaces' numbers follow on
	grep -qx 'l 1 2 3 4 5 6 7' "$T/m.obj"
	sed -n '2,8p' "$T/m.obj" | cut -c3- | cmp - <(straight_curve 5 | "$BIN/dmeval" -n 7)
	grep -q '^f 8/1/1 11/4/4 12/5/5$' "$T/m.obj"
	tail -1 "$T/m.obj" | grep -qx 'f 45/38/38 49/42/42 46/39/39'
	# -e: the chord-height sampler: a straight beam is its first
	# pieces, the degree a span: 3 x 2 + 1
	straight_curve 5 | "$BIN/dmmesh" -e 0.001 | grep -qx 'l 1 2 3 4 5 6 7'
	printf 'curve ring\ndegree 2\nknots 0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1\ncp 1 0 0 1\ncp 1 1 0 0.7071067811865476\ncp 0 1 0 1\ncp -1 1 0 0.7071067811865476\ncp -1 0 0 1\ncp -1 -1 0 0.7071067811865476\ncp 0 -1 0 1\ncp 1 -1 0 0.7071067811865476\ncp 1 0 0 1\nend\n' > "$T/ring.dm"
	n1=$("$BIN/dmmesh" -e 0.01 "$T/ring.dm" | grep -c '^v ')
	n2=$("$BIN/dmmesh" -e 0.0001 "$T/ring.dm" | grep -c '^v ')
	[ "$n2" -ge $((7 * n1)) ]
	# every chord of the ring within the tolerance: the midpoint of a chord at radius >= 1 - tol
	"$BIN/dmmesh" -e 0.0001 "$T/ring.dm" | awk '$1 == "v" { if (n++) { mx = (x + $2) / 2; my = (y + $3) / 2
		if (1 - sqrt(mx * mx + my * my) > 1.0001e-4) bad++ } x = $2; y = $3 } END { exit bad }'
}

@test "dmmesh: -e puts every knot among the grid lines and holds the grid edges near the tolerance" {
	for tol in 0.1 0.01 0.001; do
		"$BIN/dmmesh" -e $tol "$T/pot.dm" > "$T/m.obj"
		vertex_params "$T/m.obj" > "$T/p.txt"
		for k in 0.14285714285714285 0.2857142857142857 0.42857142857142855 0.5714285714285714 0.7142857142857143 0.8571428571428571; do
			grep -q "^$k " "$T/p.txt"
		done
		for k in 0.25 0.5 0.75; do
			grep -q " $k$" "$T/p.txt"
		done
		# the grid edges (one parameter the same): the surface at the
		# middle parameter against the edge, as the sampler measures it
		# (the distance from the segment); a seam vertex is at
		# t = 0, the edge from t near 1 to it ends at 1
		awk -v mid="$T/mid.txt" '
		$1 == "v" { X[++n] = $2; Y[n] = $3; Z[n] = $4 }
		$1 == "vt" { S[++m] = $2; V[m] = $3 }
		$1 == "f" {
			for (k = 2; k <= 4; k++) { split($k, q, "/"); c[k - 2] = q[1] }
			for (k = 0; k < 3; k++) {
				a = c[k]; b = c[(k + 1) % 3]
				if (S[a] != S[b] && V[a] != V[b])
					continue
				if ((a " " b) in seen || (b " " a) in seen)
					continue
				seen[a " " b] = 1
				ta = V[a]; tb = V[b]
				if (ta > 0.5 && tb == 0) tb = 1
				if (tb > 0.5 && ta == 0) ta = 1
				print (S[a] + S[b]) / 2, (ta + tb) / 2 > mid
				print X[a], Y[a], Z[a], X[b], Y[b], Z[b]
			}
		}' "$T/m.obj" > "$T/chord.txt"
		"$BIN/dmeval" -f "$T/mid.txt" "$T/pot.dm" | paste -d ' ' - "$T/chord.txt" |
		    awk -v tol=$tol '{ l2 = 0; s = 0
			for (k = 1; k <= 3; k++) { ab[k] = $(k + 6) - $(k + 3); ax[k] = $k - $(k + 3); l2 += ab[k] ^ 2; s += ab[k] * ax[k] }
			s = s / l2; s = s < 0 ? 0 : s > 1 ? 1 : s; d = 0
			for (k = 1; k <= 3; k++) d += (ax[k] - s * ab[k]) ^ 2
			print sqrt(d) / tol }' | max_within '$1' 1
	done
}
