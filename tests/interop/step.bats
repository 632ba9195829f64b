#!/usr/bin/env bats
# STEP read and written by Open CASCADE (Debian occt-draw: its Draw test
# harness).  dmstep's files for the pot, the face, the paper's Examples
# 1-4, the rational circle and random NURBS are read by OCCT's STEP
# reader (stepread), and the curves and surfaces it makes are evaluated
# by OCCT (cvalue, svalue) at the parameters dmeval gives, agreeing to
# 1e-12 of the model's size; the other way, B-splines that Draw builds
# (bsplinecurve, bsplinesurf, a circle converted) are written by OCCT
# (stepwrite), read by OCCT again and by steptodm, and evaluated by both
# at the same parameters.  One Draw run per file set: Draw is slow to
# start.

bats_require_minimum_version 1.5.0

load occt

setup() {
	occt_setup
}

# evalscript FILE.dm FILE.stp N TAG [TYPE]: Draw commands that read
# FILE.stp and evaluate its k-th shape at the parameters dmeval -u -n N
# gives for the k-th object of FILE.dm, printing "= x y z" (Draw names
# prefixed TAG); dmeval's points appended to $T/want.  The shapes are the
# parts of the one root shape stepread makes (dmstep's compound), or its
# sub-shapes of TYPE (e, f: the edge or the face of OCCT's own file).
evalscript() {
	echo "stepread $2 $4 *"
	echo "explode $4_1 $5"
	mkshapes "$1" "$4" "$4_1_"
	values "$1" "$4" "$3"
}

@test "step interop: OCCT reads dmstep's files and evaluates them as dmeval does" {
	models
	echo "pload MODELING DATAEXCHANGE" > "$T/r.draw"
	for f in pot face ex circle random; do
		"$BIN/dmstep" -o "$T/$f.stp" "$T/$f.dm"
		evalscript "$T/$f.dm" "$T/$f.stp" 9 "$f" >> "$T/r.draw"
	done
	draw "$T/r.draw"
	agree "$T/want" "$T/r.draw.out" >&3
}

@test "step interop: steptodm reads what OCCT writes and evaluates it as OCCT does" {
	printf 'pload MODELING DATAEXCHANGE\n%s\n' "$OCCT_SHAPES" > "$T/w.draw"
	# one file a shape: stepwrite adds each shape to the session's model
	for s in e1 e2 e3 f4; do
		printf 'newmodel\nstepwrite a %s %s\n' "$s" "$T/o${s#?}.stp" >> "$T/w.draw"
	done
	draw "$T/w.draw"
	echo "pload MODELING DATAEXCHANGE" > "$T/r.draw"
	for k in 1 2 3 4; do
		run --separate-stderr "$BIN/steptodm" "$T/o$k.stp"
		[ "$status" -eq 0 ]
		[ -z "$stderr" ]
		echo "$output" > "$T/o$k.dm"
		evalscript "$T/o$k.dm" "$T/o$k.stp" 17 "o$k" "$([ $k -eq 4 ] && echo f || echo e)" >> "$T/r.draw"
	done
	[ "$(cat "$T"/o[1-4].dm | kinds /dev/stdin | tr '\n' ' ')" = "curve curve curve surface " ]
	grep -qx 'cp 1 1 1 2' "$T/o4.dm"
	draw "$T/r.draw"
	agree "$T/want" "$T/r.draw.out" >&3
	circle "$T/o1.dm" 1e-12
}
