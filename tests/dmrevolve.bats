#!/usr/bin/env bats
# dmrevolve: every point of the surface, sampled by dmeval, lies at the
# distance from the axis and the height along it of the profile point of
# the same u (sampled by dmeval too), for a rational and a non-rational
# profile, four axes and the angles 90, 180, 270, 360 and 137; v = 0 is
# the profile and v = 1 the profile turned by the angle (Rodrigues'
# formula, written here in awk); a full turn closes.

bats_require_minimum_version 1.5.0

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	# a non-planar cubic with uneven knots, one control point on the y axis
	cat > "$T/cubic.dm" <<-'EOF'
	dm 1
	curve vase
	degree 3
	knots 0 0 0 0 0.3 0.5 1 1 1 1
	cp 1 0 0
	cp 0 0.5 0
	cp 2 1 1
	cp 1.5 2 -1
	cp 0.5 3 0.2
	cp 3 4 0.1
	end
	EOF
	# the rational quadratic quarter circle of radius 2 in the xy-plane
	cat > "$T/quarter.dm" <<-'EOF'
	curve quarter
	degree 2
	cp 2 0 0 1
	cp 2 2 0 0.70710678118654757
	cp 0 2 0 1
	end
	EOF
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
	for prof in "$T/cubic.dm" "$T/quarter.dm"; do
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
	"$BIN/dmrevolve" -a z -t 137 "$T/cubic.dm" > "$T/s.dm"
	"$BIN/dmeval" -n 17,29 "$T/s.dm" > "$T/s.txt"
	"$BIN/dmeval" -n 17 "$T/cubic.dm" > "$T/c.txt"
	run check "$T/cubic.dm" "-a z" 0 0 0 0 1 0 137
	[[ "$output" != "bad 0 of"* ]]
}

@test "dmrevolve: the quarter circle about y makes the sphere of radius 2" {
	"$BIN/dmrevolve" "$T/quarter.dm" | "$BIN/dmeval" -n 21,41 > "$T/s.txt"
	run awk 'NF { n++; r = sqrt($1^2 + $2^2 + $3^2); if (r - 2 > 1e-14 || 2 - r > 1e-14) bad++ }
	    END { print n, bad + 0 }' "$T/s.txt"
	[ "$output" = "861 0" ]
}

@test "dmrevolve: the net is A8.1's: degree 2 in v, arcs of at most 90 degrees, exact quarter points" {
	run "$BIN/dmrevolve" -a z -t 270 "$T/quarter.dm"
	[ "$status" -eq 0 ]
	[[ "$output" == *"surface quarter"* ]]
	[[ "$output" == *"degree 2 2"* ]]
	[[ "$output" == *"size 3 7"* ]]
	# the corner of the first arc of the first profile point (2, 0, 0)
	[ "$(echo "$output" | grep '^cp' | sed -n 2p)" = "cp 2 2 0 0.7071067811865476" ]
	run "$BIN/dmrevolve" -t 90 "$T/quarter.dm"
	[[ "$output" == *"size 3 3"* ]]
	run "$BIN/dmrevolve" -t 90.5 "$T/quarter.dm"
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
	cat "$T/cubic.dm" > "$T/two.dm"
	cat >> "$T/two.dm" <<-'EOF'
	point 0.5 1 2 0
	pin 0.2
	stiffness
	alpha 1
	beta 0
	band 6 3
	row 0 1 0 0 0
	row 1 1 0 0 0
	row 2 1 0 0 0
	row 3 1 0 0
	row 4 1 0
	row 5 1
	end
	EOF
	grep -v '^dm' "$T/quarter.dm" >> "$T/two.dm"
	"$BIN/dmrevolve" "$T/two.dm" > "$T/two.out"
	{ "$BIN/dmrevolve" "$T/cubic.dm"; "$BIN/dmrevolve" "$T/quarter.dm" | grep -v '^dm'; } > "$T/apart.out"
	cmp "$T/two.out" "$T/apart.out"
	[ "$(grep -c '^surface' "$T/two.out")" -eq 2 ]
	! grep -q '^point\|^pin\|^stiffness' "$T/two.out"
}

@test "dmrevolve: output is deterministic and -o writes the same bytes" {
	"$BIN/dmrevolve" -A 1,2,3,0.3,0.4,0.5 -t 200 "$T/cubic.dm" > "$T/a"
	"$BIN/dmrevolve" -A 1,2,3,0.3,0.4,0.5 -t 200 -o "$T/b" < "$T/cubic.dm"
	cmp "$T/a" "$T/b"
}

@test "dmrevolve: bad angles and a zero axis exit 1 with one line, nothing on stdout" {
	for args in "-t 0" "-t -90" "-t 360.5" "-t 1e-400" "-A 1,1,1,0,0,0"; do
		run --separate-stderr "$BIN/dmrevolve" $args "$T/cubic.dm"
		[ "$status" -eq 1 ] || { echo "$args: $status"; false; }
		[ -z "$output" ]
		[ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
		[[ "$stderr" == "dmrevolve: "* ]]
	done
	run --separate-stderr "$BIN/dmrevolve" -t 400 "$T/cubic.dm"
	[ "$stderr" = "dmrevolve: angle 400 is outside (0, 360] degrees" ]
	run --separate-stderr "$BIN/dmrevolve" -A 0,0,0,0,0,0 "$T/cubic.dm"
	[[ "$stderr" == *"zero length"* ]]
}

@test "dmrevolve: a surface in the input, a bad record: exit 1, FILE:LINE, nothing on stdout" {
	"$BIN/dmrevolve" "$T/quarter.dm" > "$T/s.dm"
	run --separate-stderr "$BIN/dmrevolve" "$T/s.dm"
	[ "$status" -eq 1 ]
	[ -z "$output" ]
	[ "$stderr" = "dmrevolve: $T/s.dm:2: a surface cannot be swept: only curves can" ]
	printf 'curve\ndegree 1\ncp 0 0 0\ncp 1 x 0\nend\n' > "$T/bad.dm"
	run --separate-stderr "$BIN/dmrevolve" "$T/bad.dm"
	[ "$status" -eq 1 ]
	[ -z "$output" ]
	[[ "$stderr" == "dmrevolve: $T/bad.dm:4: "* ]]
	[ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
}

@test "dmrevolve: -o FILE is left alone when the run fails" {
	echo keep > "$T/out"
	run "$BIN/dmrevolve" -o "$T/out" -t 0 "$T/cubic.dm"
	[ "$status" -eq 1 ]
	[ "$(cat "$T/out")" = keep ]
}

@test "dmrevolve: usage errors exit 2, -h exits 0" {
	run "$BIN/dmrevolve" -a w "$T/cubic.dm"
	[ "$status" -eq 2 ]
	run "$BIN/dmrevolve" -a x -a y "$T/cubic.dm"
	[ "$status" -eq 2 ]
	run "$BIN/dmrevolve" -A 1,2,3 "$T/cubic.dm"
	[ "$status" -eq 2 ]
	run "$BIN/dmrevolve" -t abc "$T/cubic.dm"
	[ "$status" -eq 2 ]
	run "$BIN/dmrevolve" -t 1e400 "$T/cubic.dm"
	[ "$status" -eq 2 ]
	run "$BIN/dmrevolve" "$T/cubic.dm" "$T/cubic.dm"
	[ "$status" -eq 2 ]
	run "$BIN/dmrevolve" -h
	[ "$status" -eq 0 ]
	[[ "$output" == "usage: dmrevolve"* ]]
}
