#!/usr/bin/env bats
# dmrevolve: every point of the surface, sampled by dmeval, lies at the
# distance from the axis and the height along it of the profile point of
# the same u (sampled by dmeval too), for a rational and a non-rational
# profile, four axes and the angles 90, 180, 270, 360 and 137; v = 0 is
# the profile and v = 1 the profile turned by the angle (Rodrigues'
# formula, written here in awk); a full turn closes.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	# vase.dm: a non-planar cubic, one control point on the y axis;
	# quarter.dm: the rational quarter circle of radius 2
	S=$BATS_TEST_DIRNAME/sweep
}

# check PROFILE AXIS-OPTION OX OY OZ DX DY DZ DEGREES
# Revolves, samples 17 x 29, and prints "bad N of M; end bad K; seam S".
check() {
	local prof=$1 opt=$2 ox=$3 oy=$4 oz=$5 dx=$6 dy=$7 dz=$8 deg=$9
	"$BIN/dmrevolve" $opt -t "$deg" "$prof" > "$T/s.dm"
	"$BIN/dmeval" -n 17,29 "$T/s.dm" > "$T/s.txt"
	"$BIN/dmeval" -n 17 "$prof" > "$T/c.txt"
	awk -v ox="$ox" -v oy="$oy" -v oz="$oz" -v dx="$dx" -v dy="$dy" -v dz="$dz" \
	    -v deg="$deg" -v nv=29 '
	function cyl(x, y, z) {	# sets H (height) and R (radius)
		x -= ox; y -= oy; z -= oz
		H = x * tx + y * ty + z * tz
		x -= H * tx; y -= H * ty; z -= H * tz
		R = sqrt(x * x + y * y + z * z)
	}
	function abs(a) { return a < 0 ? -a : a }
	BEGIN {
		l = sqrt(dx * dx + dy * dy + dz * dz); tx = dx / l; ty = dy / l; tz = dz / l
		a = deg * atan2(0, -1) / 180; ca = cos(a); sa = sin(a)
	}
	NR == FNR { cx[FNR] = $1; cy[FNR] = $2; cz[FNR] = $3; next }
	NF == 0 { if (j > 0) { row++; j = 0 }; next }
	{
		i = row + 1; j++; n++
		cyl(cx[i], cy[i], cz[i]); ch = H; cr = R
		cyl($1, $2, $3)
		if (abs(H - ch) > 1e-12 * 8 || abs(R - cr) > 1e-12 * 8) bad++
		if (j == 1) { fx = $1; fy = $2; fz = $3
			if (abs($1 - cx[i]) + abs($2 - cy[i]) + abs($3 - cz[i]) > 1e-12 * 8) endbad++ }
		if (j == nv) {
			# Rodrigues: the profile point turned by deg about t through o
			rx = cx[i] - ox; ry = cy[i] - oy; rz = cz[i] - oz
			d = rx * tx + ry * ty + rz * tz
			qx = ox + rx * ca + (ty * rz - tz * ry) * sa + tx * d * (1 - ca)
			qy = oy + ry * ca + (tz * rx - tx * rz) * sa + ty * d * (1 - ca)
			qz = oz + rz * ca + (tx * ry - ty * rx) * sa + tz * d * (1 - ca)
			if (abs($1 - qx) + abs($2 - qy) + abs($3 - qz) > 1e-12 * 8) endbad++
			if (abs($1 - fx) + abs($2 - fy) + abs($3 - fz) > 1e-12 * 8) open++
		}
	}
	END { printf "bad %d of %d; end bad %d; seam %s\n", bad, n, endbad,
		open ? "open" : "closed" }' "$T/c.txt" "$T/s.txt"
}

@test "dmrevolve: radius and height kept about x, y, z and a skew axis, 5 angles, two profiles" {
	for prof in "$S/vase.dm" "$S/quarter.dm"; do
		for deg in 90 180 270 360 137; do
			for axis in "-a x|0 0 0 1 0 0" "-a y|0 0 0 0 1 0" "-a z|0 0 0 0 0 1" \
			    "-A 1,2,-1,1,1,2|1 2 -1 1 1 2" "|0 0 0 0 1 0"; do
				opt=${axis%%|*}
				run check "$prof" "$opt" ${axis#*|} "$deg"
				[ "$status" -eq 0 ]
				case $deg in
				360) want="bad 0 of 493; end bad 0; seam closed" ;;
				*) want="bad 0 of 493; end bad 0; seam open" ;;
				esac
				[ "$output" = "$want" ] || { echo "$prof $opt $deg: $output"; false; }
			done
		done
	done
}

@test "dmrevolve: the check itself fails on a surface that is not the revolution" {
	# a wrong axis must show: revolve about z, check about y
	"$BIN/dmrevolve" -a z -t 137 "$S/vase.dm" > "$T/s.dm"
	"$BIN/dmeval" -n 17,29 "$T/s.dm" > "$T/s.txt"
	"$BIN/dmeval" -n 17 "$S/vase.dm" > "$T/c.txt"
	run check "$S/vase.dm" "-a z" 0 0 0 0 1 0 137
	[[ "$output" != "bad 0 of"* ]]
}

@test "dmrevolve: the quarter circle about y makes the sphere of radius 2" {
	"$BIN/dmrevolve" "$S/quarter.dm" | "$BIN/dmeval" -n 21,41 > "$T/s.txt"
	run awk 'NF { n++; r = sqrt($1^2 + $2^2 + $3^2); if (r - 2 > 1e-14 || 2 - r > 1e-14) bad++ }
	    END { print n, bad + 0 }' "$T/s.txt"
	[ "$output" = "861 0" ]
}

@test "dmrevolve: the net is A8.1's: degree 2 in v, arcs of at most 90 degrees, exact quarter points" {
	run "$BIN/dmrevolve" -a z -t 270 "$S/quarter.dm"
	[ "$status" -eq 0 ]
	[[ "$output" == *"surface quarter"* ]]
	[[ "$output" == *"degree 2 2"* ]]
	[[ "$output" == *"size 3 7"* ]]
	# the corner of the first arc of the first profile point (2, 0, 0)
	[ "$(echo "$output" | grep '^cp' | sed -n 2p)" = "cp 2 2 0 0.7071067811865476" ]
	run "$BIN/dmrevolve" -t 90 "$S/quarter.dm"
	[[ "$output" == *"size 3 3"* ]]
	run "$BIN/dmrevolve" -t 90.5 "$S/quarter.dm"
	[[ "$output" == *"size 3 5"* ]]
}

@test "dmrevolve: a profile crossing the axis and one touching it are revolved" {
	cat > "$T/cross.dm" <<-'EOF'
	curve
	degree 1
	cp -1 0 0
	cp 0 1 0
	cp 2 3 0
	end
	EOF
	run check "$T/cross.dm" "-a y" 0 0 0 0 1 0 360
	[ "$output" = "bad 0 of 493; end bad 0; seam closed" ]
	run check "$T/cross.dm" "-a y" 0 0 0 0 1 0 137
	[ "$output" = "bad 0 of 493; end bad 0; seam open" ]
}

@test "dmrevolve: several curves give several surfaces, constraints and stiffness dropped" {
	grep -v '^dm' "$S/vase.dm" > "$T/two.dm"
	cat >> "$T/two.dm" <<-'EOF'
	point 0.5 1 2 0
	pin 0.2
	stiffness
	alpha 1
	beta 0
	band 7 3
	row 0 1 0 0 0
	row 1 1 0 0 0
	row 2 1 0 0 0
	row 3 1 0 0 0
	row 4 1 0 0
	row 5 1 0
	row 6 1
	end
	EOF
	grep -v '^dm' "$S/quarter.dm" >> "$T/two.dm"
	"$BIN/dmrevolve" "$T/two.dm" > "$T/two.out"
	{ "$BIN/dmrevolve" "$S/vase.dm"; "$BIN/dmrevolve" "$S/quarter.dm" | grep -v '^dm'; } > "$T/apart.out"
	cmp "$T/two.out" "$T/apart.out"
	[ "$(grep -c '^surface' "$T/two.out")" -eq 2 ]
	! grep -q '^point\|^pin\|^stiffness' "$T/two.out"
}

@test "dmrevolve: output is deterministic and -o writes the same bytes" {
	# the surface of stdout is the revolution (check leaves it in s.dm)
	run check "$S/vase.dm" "-A 1,2,3,0.3,0.4,0.5" 1 2 3 0.3 0.4 0.5 200
	[ "$output" = "bad 0 of 493; end bad 0; seam open" ]
	"$BIN/dmrevolve" -A 1,2,3,0.3,0.4,0.5 -t 200 "$S/vase.dm" > "$T/a"
	"$BIN/dmrevolve" -A 1,2,3,0.3,0.4,0.5 -t 200 -o "$T/b" < "$S/vase.dm"
	cmp "$T/s.dm" "$T/a"
	cmp "$T/a" "$T/b"
}

@test "dmrevolve: bad angles and a zero axis exit 1 with one line, nothing on stdout" {
	for t in 0 -90 360.5 1e-400; do
		expect_bad_input "dmrevolve: angle " "outside (0, 360]" "$BIN/dmrevolve" -t "$t" "$S/vase.dm"
	done
	expect_bad_input "dmrevolve: angle 400 is outside (0, 360] degrees" "" \
	    "$BIN/dmrevolve" -t 400 "$S/vase.dm"
	expect_bad_input "dmrevolve: axis direction has zero length" "" \
	    "$BIN/dmrevolve" -A 1,1,1,0,0,0 "$S/vase.dm"
}

@test "dmrevolve: a surface in the input, a bad record: exit 1, FILE:LINE, nothing on stdout" {
	"$BIN/dmrevolve" "$S/quarter.dm" > "$T/s.dm"
	expect_bad_input "dmrevolve: $T/s.dm:2: a surface cannot be swept: only curves can" "" \
	    "$BIN/dmrevolve" "$T/s.dm"
	printf 'curve\ndegree 1\ncp 0 0 0\ncp 1 x 0\nend\n' > "$T/bad.dm"
	expect_bad_input "dmrevolve: $T/bad.dm:4: " "" "$BIN/dmrevolve" "$T/bad.dm"
}

@test "dmrevolve: -o FILE is left alone when the run fails" {
	echo keep > "$T/out"
	run "$BIN/dmrevolve" -o "$T/out" -t 0 "$S/vase.dm"
	[ "$status" -eq 1 ]
	[ "$(cat "$T/out")" = keep ]
}

@test "dmrevolve: usage errors exit 2, -h exits 0" {
	for args in "-a w" "-a x -a y" "-A 1,2,3" "-t abc" "-t 1e400" "-q"; do
		expect_usage "$BIN/dmrevolve" $args "$S/vase.dm"
	done
	expect_usage "$BIN/dmrevolve" "$S/vase.dm" "$S/vase.dm"
	run "$BIN/dmrevolve" -h
	[ "$status" -eq 0 ]
	[[ "$output" == "usage: dmrevolve"* ]]
}
