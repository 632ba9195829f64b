#!/usr/bin/env bats
# dmwarp: the displacements are checked against what the test computes
# itself, with awk and with dmeval's points of the curves: the falloff
# (1 - (d/R)^2)^2 times a translation, a membership's share of it, the
# curve's own displacement under a weight change, a keyframe against a
# pose blended by hand.  Untouched lines are compared byte for byte.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data/face
	# a cubic along the x axis, x = 3t (its control points evenly spaced)
	printf 'dm 1\ncurve line@2\ndegree 3\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\ncp 3 0 0\nend\n' > "$T/rig.dm"
	# the same translated by d = (0.5, -0.25, 1)
	awk '/^cp/ { $2 += 0.5; $3 -= 0.25; $4 += 1 } { print }' "$T/rig.dm" > "$T/moved.dm"
	# near: 0.8 from C(0.5); far: 3 from it, beyond the radius 2
	printf '# a mesh\nv 1.5 0.8 0\nv 1.5 3 0\nv 1.5 0 0.5\nf 1 2 3\n' > "$T/two.obj"
}

# coords OBJ K: the K-th v line's three numbers
coords() {
	awk -v k="$2" '$1 == "v" && ++n == k { print $2, $3, $4 }' "$1"
}

# near A B TOL: the numbers of the lines A and B differ by at most TOL
near() {
	awk -v a="$1" -v b="$2" -v tol="$3" 'BEGIN { n = split(a, x, " "); split(b, y, " ")
	    for (i = 1; i <= n; i++) { e = x[i] - y[i]; if (e < 0) e = -e; if (e > m) m = e }
	    if (n == 0 || m > tol) { print "|" a "| vs |" b "|: " m; exit 1 } }'
}

@test "dmwarp: a pose equal to the rest gives back the face's OBJ byte for byte" {
	"$BIN/dmloft" "$D/sections.dm" | "$BIN/dmmesh" -n 30,20 > "$T/face.obj"
	"$BIN/dmwarp" "$D/rig.dm" "$D/rig.dm" < "$T/face.obj" > "$T/out.obj"
	cmp "$T/face.obj" "$T/out.obj"
	"$BIN/dmwarp" "$D/rig.dm" "$D/neutral.dm" < "$T/face.obj" | cmp - "$T/face.obj"
	# and a moved pose changes v and vn lines only, the rest byte for byte
	"$BIN/dmwarp" "$D/rig.dm" "$D/happy.dm" < "$T/face.obj" > "$T/happy.obj"
	! cmp -s "$T/face.obj" "$T/happy.obj"
	diff <(grep -v '^vn\? ' "$T/face.obj") <(grep -v '^vn\? ' "$T/happy.obj")
	[ "$(grep -c '^v ' "$T/happy.obj")" -eq "$(grep -c '^v ' "$T/face.obj")" ]
}

@test "dmwarp: every other line passes through: comments, groups, vt, CRLF, a vertex's colour" {
	printf '# c\r\no thing\nv 1.5 0.80 0 0.5 0.25 1\r\nvt 0 0\ng  a  b\nv 1.5 3 0\nv 1.5 0 0.5\nusemtl m\nf 1/1 2/1 3/1\n\n' > "$T/x.obj"
	"$BIN/dmwarp" "$T/rig.dm" "$T/rig.dm" < "$T/x.obj" | cmp - "$T/x.obj"
	"$BIN/dmwarp" "$T/rig.dm" "$T/moved.dm" < "$T/x.obj" > "$T/y.obj"
	# the first vertex moved, its colour and CRLF kept after the new Z
	line=$(sed -n 3p "$T/y.obj")
	[[ "$line" == "v "*" 0.5 0.25 1"$'\r' ]]
	diff <(grep -v '^v ' "$T/x.obj") <(grep -v '^v ' "$T/y.obj")
	[ "$(sed -n 6p "$T/y.obj")" = "v 1.5 3 0" ]
}

@test "dmwarp: a curve translated by d moves a vertex by falloff x d; one beyond the radius stays" {
	"$BIN/dmwarp" "$T/rig.dm" "$T/moved.dm" < "$T/two.obj" > "$T/out.obj"
	f=$(awk 'BEGIN { s = 0.8 / 2; printf "%.17g", (1 - s * s) ^ 2 }')
	want=$(awk -v f="$f" 'BEGIN { printf "%.17g %.17g %.17g", 1.5 + 0.5 * f, 0.8 - 0.25 * f, f }')
	near "$(coords "$T/out.obj" 1)" "$want" 1e-12
	# beyond the radius: the line itself
	[ "$(sed -n 3p "$T/out.obj")" = "v 1.5 3 0" ]
	# 0.5 from C(0.5): f = (1 - 1/16)^2 = 0.87890625
	near "$(coords "$T/out.obj" 3)" "1.939453125 -0.2197265625 1.37890625" 1e-12
	# -R gives the radius of a curve whose name has none; its own wins
	sed 's/line@2/line/' "$T/rig.dm" > "$T/r.dm"
	sed 's/line@2/line/' "$T/moved.dm" > "$T/m.dm"
	"$BIN/dmwarp" -R 2 "$T/r.dm" "$T/m.dm" < "$T/two.obj" | diff - "$T/out.obj"
	"$BIN/dmwarp" -R 9 "$T/rig.dm" "$T/moved.dm" < "$T/two.obj" | diff - "$T/out.obj"
}

@test "dmwarp: memberships of 0.5 halve the displacement; the default rule shares it between units" {
	printf '0.5\n0.5\n0.5\n' > "$T/half"
	"$BIN/dmwarp" -M "$T/half" "$T/rig.dm" "$T/moved.dm" < "$T/two.obj" > "$T/out.obj"
	f=$(awk 'BEGIN { s = 0.8 / 2; printf "%.17g", (1 - s * s) ^ 2 / 2 }')
	want=$(awk -v f="$f" 'BEGIN { printf "%.17g %.17g %.17g", 1.5 + 0.5 * f, 0.8 - 0.25 * f, f }')
	near "$(coords "$T/out.obj" 1)" "$want" 1e-12
	near "$(coords "$T/out.obj" 3)" "1.7197265625 -0.10986328125 0.939453125" 1e-12
	# two units, their curves the same line: each vertex half in each; only
	# one of them moved, so half of d
	awk '{ print } /^end/ { print "curve b/other@2\ndegree 3\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\ncp 3 0 0\nend" }' "$T/rig.dm" > "$T/rig2.dm"
	awk '{ print } /^end/ { print "curve b/other@2\ndegree 3\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\ncp 3 0 0\nend" }' "$T/moved.dm" > "$T/moved2.dm"
	"$BIN/dmwarp" "$T/rig2.dm" "$T/moved2.dm" < "$T/two.obj" | diff - "$T/out.obj"
}

@test "dmwarp: a changed weight moves only the vertices bound to the spans it influences, as the curve moves" {
	# 7 control points, 4 spans of [0, 1]; w_6 touches the last span only
	# (rational at rest too, so that both are evaluated alike, bit for bit)
	printf 'curve c@1\ndegree 3\ncp 0 0 0 1\ncp 1 1 0 1\ncp 2 0 0 1\ncp 3 1 0 1\ncp 4 0 0 1\ncp 5 1 0 1\ncp 6 0 0 1\nend\n' > "$T/c.dm"
	sed 's/^cp 5 1 0 1$/cp 5 1 0 4/' "$T/c.dm" > "$T/w.dm"
	grep -q '^cp 5 1 0 4$' "$T/w.dm"
	# vertices on the rest curve at t = k/20 (so bound there with f = 1)
	seq 0 20 | awk '{ print $1 / 20 }' > "$T/t"
	"$BIN/dmeval" -f "$T/t" "$T/c.dm" | awk '{ print "v", $0 }' > "$T/m.obj"
	"$BIN/dmwarp" "$T/c.dm" "$T/w.dm" < "$T/m.obj" > "$T/out.obj"
	# the curve's own displacement: dmeval of the pose at the same t
	"$BIN/dmeval" -f "$T/t" "$T/w.dm" > "$T/pose"
	paste -d ' ' "$T/t" <(awk '$1 == "v" { print $2, $3, $4 }' "$T/out.obj") "$T/pose" "$T/m.obj" |
	    awk '{ e = 0; for (i = 2; i <= 4; i++) { d = $i - $(i + 3); if (d < 0) d = -d; if (d > e) e = d }
		moved = ($2 != $9 || $3 != $10 || $4 != $11)
		if ($1 < 0.5 && moved) { print "t = " $1 " moved"; bad = 1 }
		if ($1 > 0.5 && $1 < 1 && !moved) { print "t = " $1 " did not move"; bad = 1 }
		if (e > 1e-9) { print "t = " $1 ": " e " from the pose curve"; bad = 1 } }
		END { exit bad }'
	# the vertices of the untouched spans keep their lines
	diff <(sed -n 1,10p "$T/m.obj") <(sed -n 1,10p "$T/out.obj")
}

@test "dmwarp: keyframe k of K is the warp by the pose blended by hand" {
	awk '/^cp/ { $2 = $2 * 2; $3 = 1 } { print }' "$T/rig.dm" > "$T/b.dm"
	# frame 1 of -n 4: a + (b - a) / 4, exact in binary
	paste -d ' ' "$T/moved.dm" "$T/b.dm" | awk '$1 == "cp" { printf "cp %.17g %.17g %.17g\n", $2 + ($6 - $2) / 4, $3 + ($7 - $3) / 4, $4 + ($8 - $4) / 4; next } { NF = NF / 2; print }' > "$T/hand.dm"
	"$BIN/dmwarp" -n 4 -v -o "$T/f%d.obj" "$T/rig.dm" "$T/moved.dm" "$T/b.dm" < "$T/two.obj" 2> "$T/err"
	[ "$(ls "$T"/f*.obj | wc -l)" -eq 5 ]
	"$BIN/dmwarp" "$T/rig.dm" "$T/hand.dm" < "$T/two.obj" | cmp - "$T/f1.obj"
	"$BIN/dmwarp" "$T/rig.dm" "$T/b.dm" < "$T/two.obj" | cmp - "$T/f4.obj"
	"$BIN/dmwarp" "$T/rig.dm" "$T/moved.dm" < "$T/two.obj" | cmp - "$T/f0.obj"
	[ "$(wc -l < "$T/err")" -eq 5 ]
	[ "$(sed -n 1p "$T/err" | cut -d' ' -f1-4)" = "dmwarp: frame 0: largest" ]
	# -v's figure: the first frame moves the third vertex most, by f |d|
	run awk '{ print $NF }' "$T/err"
	awk -v x="${lines[0]}" 'BEGIN { d = 0.87890625 * sqrt(0.25 + 0.0625 + 1) - x; exit !(d < 1e-12 && d > -1e-12) }'
	# a zero-filled width
	"$BIN/dmwarp" -n 2 -o "$T/g%03d.obj" "$T/rig.dm" "$T/moved.dm" "$T/b.dm" < "$T/two.obj"
	[ -f "$T/g000.obj" ] && [ -f "$T/g002.obj" ] && [ ! -f "$T/g003.obj" ]
}

@test "dmwarp: -n with one pose: -n 1 is the pose's frame, more a usage error; from the rest by giving it first" {
	"$BIN/dmwarp" "$T/rig.dm" "$T/moved.dm" < "$T/two.obj" > "$T/pose.obj"
	"$BIN/dmwarp" -n 1 "$T/rig.dm" "$T/moved.dm" < "$T/two.obj" | cmp - "$T/pose.obj"
	cd "$T"
	run_failing 2 "$BIN/dmwarp" -n 3 -o 'k%d.obj' rig.dm moved.dm < two.obj
	[ "${stderr_lines[0]}" = "dmwarp: -n 3 with one pose: the frames go from each pose to the next (to start at the rest, give REST.dm as the first pose)" ]
	[[ "${stderr_lines[1]}" == usage:* ]]
	[ -z "$(ls k*.obj 2>/dev/null)" ]
	# the rest as the first pose: frame 0 the mesh as read, frame 3 the pose
	"$BIN/dmwarp" -n 3 -o 'k%d.obj' rig.dm rig.dm moved.dm < two.obj
	[ "$(ls k*.obj | wc -l)" -eq 4 ]
	cmp k0.obj two.obj
	cmp k3.obj pose.obj
}

@test "dmwarp: the last frame of a sequence is its last pose's frame byte for byte" {
	# control points where a + 1 (b - a) is not b in doubles, 3 -> 0.1
	# (dmwarp takes the last frame as the last pose at s = 0; warp_blend's
	# own s = 1 is test_warp's)
	printf 'dm 1\ncurve line@5\ndegree 3\ncp 3 3 3\ncp 4 3 3\ncp 5 3 3\ncp 6 3 3\nend\n' > "$T/r3.dm"
	printf 'dm 1\ncurve line@5\ndegree 3\ncp 0.1 0.1 0.1\ncp 4 0.1 0.1\ncp 5 0.1 0.1\ncp 6 0.1 0.1\nend\n' > "$T/p3.dm"
	printf 'v 3 3 3\nv 4.5 3 3\nv 6 3 3.5\nf 1 2 3\n' > "$T/m3.obj"
	"$BIN/dmwarp" "$T/r3.dm" "$T/p3.dm" < "$T/m3.obj" > "$T/last.obj"
	"$BIN/dmwarp" -n 7 -o "$T/s%d.obj" "$T/r3.dm" "$T/r3.dm" "$T/p3.dm" < "$T/m3.obj"
	cmp "$T/s7.obj" "$T/last.obj"
	"$BIN/dmwarp" -n 7 -o "$T/t%d.obj" "$T/r3.dm" "$T/p3.dm" "$T/r3.dm" "$T/p3.dm" < "$T/m3.obj"
	cmp "$T/t7.obj" "$T/m3.obj"
	cmp "$T/t14.obj" "$T/last.obj"
}

@test "dmwarp: normals of moved faces are recomputed, area-weighted; negative indices" {
	# a flat square of two triangles, one normal each corner; the curve
	# lifts the corner at (0, 1) by 1
	printf 'curve p@0.5\ndegree 1\ncp 0 1 0\ncp 0 2 0\nend\n' > "$T/p.dm"
	awk '/^cp 0 1 0/ { $4 = 1 } { print }' "$T/p.dm" > "$T/q.dm"
	printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\nf -4//-4 -2//-2 -1//-1\n' > "$T/sq.obj"
	"$BIN/dmwarp" "$T/p.dm" "$T/q.dm" < "$T/sq.obj" > "$T/out.obj"
	[ "$(sed -n 4p "$T/out.obj")" = "v 0 1 1" ]
	# normal 2 belongs to the first face alone, which did not move
	[ "$(sed -n 6p "$T/out.obj")" = "vn 0 0 1" ]
	# normal 4: the second face alone: (1,1,0) x (0,1,1) from (0,0,0), = (1,-1,1)
	near "$(sed -n 8p "$T/out.obj" | cut -d' ' -f2-)" "0.5773502691896258 -0.5773502691896258 0.5773502691896258" 1e-15
	# normal 1: both faces, area 0.5 and sqrt(3)/2: (0,0,1) + (1,-1,1), over its length
	near "$(sed -n 5p "$T/out.obj" | cut -d' ' -f2-)" \
	    "$(awk 'BEGIN { l = sqrt(1 + 1 + 4); printf "%.17g %.17g %.17g", 1 / l, -1 / l, 2 / l }')" 1e-15
	# the same by positive indices
	sed 's#f -4//-4 -2//-2 -1//-1#f 1//1 3//3 4//4#' "$T/sq.obj" |
	    "$BIN/dmwarp" "$T/p.dm" "$T/q.dm" | sed '$d' | diff - <(sed '$d' "$T/out.obj")
}

@test "dmwarp: poses that do not match the rest, named" {
	sed 's/degree 3/degree 2/' "$T/rig.dm" > "$T/bad.dm"
	expect_bad_input "dmwarp: $T/bad.dm:2: " "curve line@2: degree 2, the rest curve's is 3" \
	    "$BIN/dmwarp" "$T/rig.dm" "$T/bad.dm" < "$T/two.obj"
	sed 's/^cp 3 0 0/&\ncp 4 0 0/' "$T/rig.dm" > "$T/bad.dm"
	expect_bad_input "dmwarp: $T/bad.dm:2: " "5 control points, the rest curve has 4" \
	    "$BIN/dmwarp" "$T/rig.dm" "$T/bad.dm" < "$T/two.obj"
	sed 's/^degree 3/&\nknots 0 0 0 0 2 2 2 2/' "$T/rig.dm" > "$T/bad.dm"
	expect_bad_input "dmwarp: $T/bad.dm:2: " "knot 4 is 2, the rest curve's is 1" \
	    "$BIN/dmwarp" "$T/rig.dm" "$T/bad.dm" < "$T/two.obj"
	sed 's/line@2/other@2/' "$T/rig.dm" > "$T/bad.dm"
	expect_bad_input "dmwarp: $T/bad.dm:2: " "curve other@2 is not in the rig" \
	    "$BIN/dmwarp" "$T/rig.dm" "$T/bad.dm" < "$T/two.obj"
	printf 'curve line@2\ndegree 3\ncp 0 0 0\ncp 1 0 0\ncp 2 0 0\ncp 3 0 0\nend\n' > "$T/one.dm"
	cat "$T/one.dm" > "$T/rig3.dm"
	sed 's/line@2/more@2/' "$T/one.dm" >> "$T/rig3.dm"
	expect_bad_input "dmwarp: $T/one.dm: " "curve more@2 of the rig is not in the pose" \
	    "$BIN/dmwarp" "$T/rig3.dm" "$T/one.dm" < "$T/two.obj"
	# the second pose is checked too, before anything is written
	expect_bad_input "dmwarp: $T/bad.dm:2: " "not in the rig" \
	    "$BIN/dmwarp" -n 2 -o "$T/k%d.obj" "$T/rig.dm" "$T/rig.dm" "$T/bad.dm" < "$T/two.obj"
	[ ! -e "$T/k0.obj" ]
}

@test "dmwarp: bad rigs, radii and memberships" {
	printf 'curve\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\n' > "$T/r.dm"
	expect_bad_input "dmwarp: $T/r.dm:1: " "without a name" "$BIN/dmwarp" "$T/r.dm" "$T/r.dm" < "$T/two.obj"
	for r in 0 -1 x; do
		sed "s/line@2/line@$r/" "$T/rig.dm" > "$T/r.dm"
		expect_bad_input "dmwarp: $T/r.dm:2: " "radius '$r' is not a number > 0" \
		    "$BIN/dmwarp" "$T/r.dm" "$T/r.dm" < "$T/two.obj"
	done
	sed 's/line@2/line/' "$T/rig.dm" > "$T/r.dm"
	expect_bad_input "dmwarp: $T/r.dm:2: " "no radius of influence" "$BIN/dmwarp" "$T/r.dm" "$T/r.dm" < "$T/two.obj"
	cat "$T/rig.dm" "$T/rig.dm" > "$T/r.dm"
	expect_bad_input "dmwarp: $T/r.dm:10: " "a second curve line@2" "$BIN/dmwarp" "$T/r.dm" "$T/r.dm" < "$T/two.obj"
	printf '1\n1\n' > "$T/m"
	expect_bad_input "dmwarp: $T/m: " "2 lines of memberships, the mesh has 3 vertices" \
	    "$BIN/dmwarp" -M "$T/m" "$T/rig.dm" "$T/rig.dm" < "$T/two.obj"
	printf '1\n1\n1\n1\n' > "$T/m"
	expect_bad_input "dmwarp: $T/m:4: " "more lines than the mesh's 3 vertices" \
	    "$BIN/dmwarp" -M "$T/m" "$T/rig.dm" "$T/rig.dm" < "$T/two.obj"
	printf '1\n2\n1\n' > "$T/m"
	expect_bad_input "dmwarp: $T/m:2: " "not a number from 0 to 1" \
	    "$BIN/dmwarp" -M "$T/m" "$T/rig.dm" "$T/rig.dm" < "$T/two.obj"
	printf '1\n1 1\n1\n' > "$T/m"
	expect_bad_input "dmwarp: $T/m:2: " "2 numbers, one for each of the 1 units" \
	    "$BIN/dmwarp" -M "$T/m" "$T/rig.dm" "$T/rig.dm" < "$T/two.obj"
}

@test "dmwarp: bad meshes, at their lines" {
	printf 'v 0 0 0\nv 1 0 0\nf 1 2\n' > "$T/m.obj"
	expect_bad_input "dmwarp: <stdin>:3: " "f with 2 vertices, needs 3" "$BIN/dmwarp" "$T/rig.dm" "$T/rig.dm" < "$T/m.obj"
	printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\nv 2 2 2\n' > "$T/m.obj"
	expect_bad_input "dmwarp: <stdin>:4: " "f: vertex 4 does not exist (3 defined so far)" "$BIN/dmwarp" "$T/rig.dm" "$T/rig.dm" < "$T/m.obj"
	printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nf -1 -2 -4\n' > "$T/m.obj"
	expect_bad_input "dmwarp: <stdin>:4: " "vertex -4 does not exist" "$BIN/dmwarp" "$T/rig.dm" "$T/rig.dm" < "$T/m.obj"
	printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nf 0 1 2\n' > "$T/m.obj"
	expect_bad_input "dmwarp: <stdin>:4: " "bad vertex index '0'" "$BIN/dmwarp" "$T/rig.dm" "$T/rig.dm" < "$T/m.obj"
	printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1//1 2//1 3//1\n' > "$T/m.obj"
	expect_bad_input "dmwarp: <stdin>:4: " "normal 1 does not exist (0 defined so far)" "$BIN/dmwarp" "$T/rig.dm" "$T/rig.dm" < "$T/m.obj"
	printf 'v 0 0\n' > "$T/m.obj"
	expect_bad_input "dmwarp: <stdin>:1: " "v with 2 numbers, needs 3" "$BIN/dmwarp" "$T/rig.dm" "$T/rig.dm" < "$T/m.obj"
	printf 'v 0 0 nan\n' > "$T/m.obj"
	expect_bad_input "dmwarp: <stdin>:1: " "v: not a number" "$BIN/dmwarp" "$T/rig.dm" "$T/rig.dm" < "$T/m.obj"
}

@test "dmwarp: a mesh of 10^7 vertices is refused at the limit, in bounded memory" {
	[ -n "${DM_SANITIZED:-}" ] || ulimit -v 1000000
	run_failing 1 sh -c "awk 'BEGIN { for (i = 0; i < 10000000; i++) print \"v 0 0 0\" }' |
	    '$BIN/dmwarp' '$T/rig.dm' '$T/rig.dm'"
	stderr_has "dmwarp: <stdin>:2000001: " "more than 2000000 v lines"
}

@test "dmwarp: usage: operands, -n, -R, -o patterns" {
	expect_usage "$BIN/dmwarp" "$T/rig.dm"
	run_failing 2 "$BIN/dmwarp" -R 0 "$T/rig.dm" "$T/rig.dm"
	[ "${stderr_lines[0]}" = "dmwarp: -R 0: not a radius above 0" ]
	run_failing 2 "$BIN/dmwarp" -n 0 "$T/rig.dm" "$T/rig.dm"
	[ "${stderr_lines[0]}" = "dmwarp: -n 0: not a count from 1 to 100000" ]
	run_failing 2 "$BIN/dmwarp" -n 2 "$T/rig.dm" "$T/rig.dm" "$T/rig.dm" < "$T/two.obj"
	[ "${stderr_lines[0]}" = "dmwarp: 3 frames: -o PATTERN names their files" ]
	for p in f.obj 'f%d%d.obj' 'f%s.obj' 'f%x.obj' 'f%%.obj' 'f%-3d'; do
		run_failing 2 "$BIN/dmwarp" -n 2 -o "$T/$p" "$T/rig.dm" "$T/rig.dm" "$T/rig.dm" < "$T/two.obj"
		[[ "${stderr_lines[0]}" == "dmwarp: -o $T/$p: not a file name pattern with one %d, %Nd or %0Nd" ]]
	done
	"$BIN/dmwarp" -n 1 -o "$T/a%%%d.obj" "$T/rig.dm" "$T/rig.dm" "$T/rig.dm" < "$T/two.obj"
	[ -f "$T/a%0.obj" ] && [ -f "$T/a%1.obj" ]
	# a single frame's -o is a file name, replaced only on success
	echo keep > "$T/one%d.obj"
	"$BIN/dmwarp" -o "$T/one%d.obj" "$T/rig.dm" "$T/rig.dm" < "$T/two.obj"
	cmp "$T/one%d.obj" "$T/two.obj"
	echo keep > "$T/keep"
	printf 'f 1 2 3\n' | run_failing 1 "$BIN/dmwarp" -o "$T/keep" "$T/rig.dm" "$T/rig.dm"
	[ "$(cat "$T/keep")" = keep ]
}

@test "dmwarp: make face-anim: the expressions and the sequence, the happy mouth dmsolve's" {
	BIN=$BIN sh "$BATS_TEST_DIRNAME/../data/face/anim.sh" "$T/out" 2> "$T/err"
	[ "$(ls "$T/out/face-anim"/frame*.obj | wc -l)" -eq 24 ]
	for p in happy angry sad; do
		! cmp -s "$T/out/face-anim/face.obj" "$T/out/face-anim/face-$p.obj"
	done
	[ "$(grep -c 'largest displacement' "$T/err")" -eq 4 ]
	# the pictures: each expression shaded and as a wireframe, under 160 KB,
	# the same triangles drawn as the neutral face's but moved
	a=$T/out/face-anim
	for p in neutral happy angry sad; do
		for f in "$a/face-$p.svg" "$a/face-$p-wire.svg"; do
			[ "$(wc -c < "$f")" -lt 160000 ]
			[ "$(grep -c '^<polygon' "$f")" -gt 1500 ]
		done
		grep -q 'id="layer-faces"' "$a/face-$p.svg"
		grep -q 'id="layer-edges"' "$a/face-$p-wire.svg"
		[ "$p" = neutral ] || ! cmp -s "$a/face-neutral.svg" "$a/face-$p.svg"
	done
	# and data/figures/ holds what make figures copies from them
	for f in "$BATS_TEST_DIRNAME"/../data/figures/face-*.svg; do
		case $f in */face.svg|*/face-reduce.svg) continue ;; esac
		cmp "$f" "$a/$(basename "$f")"
	done
}
