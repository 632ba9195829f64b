#!/usr/bin/env bats
# IGES read and written by Open CASCADE (Debian occt-draw: its Draw test
# harness, DRAWEXE, installed as occt-draw).  dmiges's files for the pot,
# the face, the paper's Examples 1-4, the rational circle and random
# NURBS are read by OCCT's IGES reader (igesread), and the curves and
# surfaces it makes are evaluated by OCCT (cvalue, svalue) at the
# parameters dmeval gives, agreeing to 1e-12 of the model's size; the
# other way, B-splines that Draw builds (bsplinecurve, bsplinesurf, a
# circle converted) are written by OCCT (brepiges), read by OCCT again
# and by igestodm, and evaluated by both at the same parameters.  One
# Draw run per file set: Draw is slow to start.
#
# OCCT's reader is told to keep each B-spline as it is
# (read.iges.bspline.continuity 0): by default it splits a curve at
# knots where it is only C0 (the circle's double knots) into several
# edges, each the same curve on a part of its domain.

bats_require_minimum_version 1.5.0

load occt

setup() {
	occt_setup
}

# evalscript FILE.dm FILE.igs N TAG: Draw commands that read FILE.igs and
# evaluate its k-th shape at the parameters dmeval -u -n N gives for the
# k-th object of FILE.dm, printing "= x y z" (Draw names prefixed TAG);
# dmeval's points appended to $T/want
evalscript() {
	echo "igesread $2 $4 *"
	if [ "$(kinds "$1" | wc -l)" -eq 1 ]; then echo "copy $4 $4_1"; else echo "explode $4"; fi
	mkshapes "$1" "$4" "$4_"
	values "$1" "$4" "$3"
}

# header: the start of every Draw script here
header() {
	echo "pload MODELING DATAEXCHANGE"
	echo "param read.iges.bspline.continuity 0"
}

@test "iges interop: OCCT reads dmiges's files and evaluates them as dmeval does" {
	models
	header > "$T/r.draw"
	for f in pot face ex circle random; do
		"$BIN/dmiges" -o "$T/$f.igs" "$T/$f.dm"
		evalscript "$T/$f.dm" "$T/$f.igs" 9 "$f" >> "$T/r.draw"
	done
	draw "$T/r.draw"
	agree "$T/want" "$T/r.draw.out" >&3
}

@test "iges interop: igestodm reads what OCCT writes and evaluates it as OCCT does" {
	printf 'pload MODELING DATAEXCHANGE\n%s\n' "$OCCT_SHAPES" > "$T/w.draw"
	for s in e1 e2 e3 f4; do
		echo "brepiges $s $T/o${s#?}.igs" >> "$T/w.draw"
	done
	draw "$T/w.draw"
	header > "$T/r.draw"
	for k in 1 2 3 4; do
		"$BIN/igestodm" "$T/o$k.igs" > "$T/o$k.dm"
		evalscript "$T/o$k.dm" "$T/o$k.igs" 17 "o$k" >> "$T/r.draw"
	done
	[ "$(cat "$T"/o[1-4].dm | kinds /dev/stdin | tr '\n' ' ')" = "curve curve curve surface " ]
	draw "$T/r.draw"
	agree "$T/want" "$T/r.draw.out" >&3
	# the circle, to the 10 digits OCCT writes
	circle "$T/o1.dm" 1e-8
}
