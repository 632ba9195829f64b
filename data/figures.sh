#!/bin/sh
# make figures: the pictures of the paper's Examples 1-4 and of the bundled
# scan, rendered from the data in data/ by the toolchain itself, into
# data/figures/*.svg (kept in the repository, shown by the README).  Each
# picture of an example overlays the curve before the manipulation and
# after it, with the constraints: squares at the curve points before,
# circles at the targets (dmsvg(1)), on axes in the model's units, the
# legend beside the plot.  An example whose data is not there is skipped,
# and said so.
set -eu
cd "$(dirname "$0")/.." || exit 1
BIN=${BIN:-$(pwd)/bin}
out=data/figures
mkdir -p "$out"
made=0 skipped=0

tmp=$(mktemp -d "${TMPDIR:-/tmp}/dm-figures.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# The first curve of a stream without the records after it: the curve as
# the example starts, before any manipulation.
original() {
	awk '{ print } $1 == "end" { exit }' "$1"
}

have() {
	if [ ! -e "$1" ]; then
		echo "figures: skipped: no $1" >&2
		skipped=$((skipped + 1))
		return 1
	fi
	return 0
}

# solve FILE OUT [DMSOLVE OPTIONS]: the manipulated curve, into a file
# first (a POSIX pipeline hides the status of all but its last stage).
solve() {
	f=$1 o=$2
	shift 2
	"$BIN/dmsolve" "$@" "$f" > "$o" || { echo "figures: dmsolve $* $f failed" >&2; exit 1; }
}

# stream NAME FILE SOLVED: the example's curve before and after the
# manipulation, with the constraints, into $tmp/NAME.dm.
stream() {
	{ original "$2"; cat "$3"; } > "$tmp/$1.dm"
}

# draw NAME [DMSVG OPTIONS]: the picture of $tmp/NAME.dm
draw() {
	name=$1
	shift
	"$BIN/dmsvg" "$@" -o "$out/$name.svg" "$tmp/$name.dm" ||
	    { echo "figures: dmsvg $* failed" >&2; exit 1; }
	echo "figures: $out/$name.svg"
}

# figure NAME FILE SOLVED [DMSVG OPTIONS]: stream and draw.
figure() {
	name=$1
	stream "$1" "$2" "$3"
	shift 3
	draw "$name" "$@"
	made=$((made + 1))
}

# union NAME... [DMSVG OPTIONS]: the window that shows every one of the
# pictures of $tmp/NAME.dm drawn with the options (dmsvg -w), so that
# drawn in it (-b) they share one scale and can be compared side by side.
union() {
	names=
	while [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; do
		names="$names $1"
		shift
	done
	for n in $names; do
		"$BIN/dmsvg" -w "$@" "$tmp/$n.dm" || exit 1
	done | awk -F, 'NR == 1 || $1 < a { a = $1 } NR == 1 || $2 < b { b = $2 }
	    NR == 1 || $3 > c { c = $3 } NR == 1 || $4 > d { d = $4 }
	    END { printf "%.17g,%.17g,%.17g,%.17g\n", a, b, c, d }'
}

# Example 1: a cubic B-spline, five point constraints.
if have data/ex1; then
	solve data/ex1 "$tmp/ex1"
	figure ex1 data/ex1 "$tmp/ex1" -s 640x400 -l curve,polygon,constraints,legend,axes \
	    -T "Example 1: a cubic B-spline, five point constraints"
fi

# Example 2: a cubic NURBS, the same constraints with the default weights
# (the paper's Fig. 12b) and with the third one's raised from 1.492517 to
# 3.900495 (Fig. 12c); both in the window that holds the two, so that
# they compare side by side at one scale.
if have data/ex2; then
	solve data/ex2 "$tmp/ex2"
	solve data/ex2 "$tmp/ex2w" -W 3=3.900495
	stream ex2-default data/ex2 "$tmp/ex2"
	stream ex2-weight data/ex2 "$tmp/ex2w"
	set -- -s 640x400 -l curve,polygon,constraints,legend,axes
	box=$(union ex2-default ex2-weight "$@")
	draw ex2-default "$@" -b "$box" -T "Example 2: default weights (Fig. 12b)"
	draw ex2-weight "$@" -b "$box" -T "Example 2: the third weight raised (Fig. 12c)"
	made=$((made + 1))
fi

# Example 3: a straight line of 18 control points dragged, one drag at a
# time, into a face silhouette (data/ex3.sh, the drags in data/ex3-drags).
# The start and the end with the pins and the drags: each drag's square
# at the start's point nearest the point it picked, its grey line from
# that point to its target (dmsolve writes the drags out as point
# constraints, which have lost the points picked, so the end's records
# are replaced by the drags themselves); then the start and every second
# step, curves only.
if have data/ex3 && have data/ex3.sh && have data/ex3-drags; then
	BIN=$BIN sh data/ex3.sh "$tmp/ex3" > /dev/null ||
	    { echo "figures: data/ex3.sh failed" >&2; exit 1; }
	last=$(ls "$tmp"/ex3/step-*.dm | tail -n 1)
	{ original "$last"; grep '^pin' data/ex3; grep '^drag' data/ex3-drags; } > "$tmp/ex3-end.dm"
	figure ex3 data/ex3 "$tmp/ex3-end.dm" -s 360x640 -T "Example 3: eight drags"
	for f in "$tmp"/ex3/step-*.dm; do
		n=$(basename "$f" .dm)
		n=${n#step-}
		n=${n#0}
		[ $((n % 2)) -eq 0 ] || continue
		[ "$n" -eq 0 ] && name=start || name=drags-$n
		original "$f" | awk -v name="$name" '$1 == "curve" { $0 = "curve " name } { print }'
	done > "$tmp/ex3-steps.dm"
	"$BIN/dmsvg" -s 360x640 -l curve,legend,axes -T "Example 3: every second drag" \
	    -o "$out/ex3-steps.svg" "$tmp/ex3-steps.dm"
	echo "figures: $out/ex3-steps.svg"
	made=$((made + 1))
fi

# Example 4: the pot.  Its section (a straight cubic NURBS line, x the
# radius and y the height, and five constraints), then the section
# revolved about y into the pot's surface with the section on it, seen
# from 25 degrees above
# (elevation 90 + 25 puts the y axis up: dmsvg(1)).
if have data/ex4; then
	solve data/ex4 "$tmp/ex4"
	figure ex4-section data/ex4 "$tmp/ex4" -s 400x640 -T "Example 4: the pot's section"
	"$BIN/dmrevolve" -a y -o "$tmp/pot.dm" "$tmp/ex4"
	# the section drawn over the surface it makes
	original "$tmp/ex4" | awk '$1 == "curve" { $0 = "curve section" } { print }' |
	    cat - "$tmp/pot.dm" > "$tmp/pot-section.dm"
	"$BIN/dmsvg" -v 0,115 -s 640x640 -l surface,curve,legend,scale -T "Example 4: the pot" \
	    -o "$out/ex4-pot.svg" \
	    "$tmp/pot-section.dm"
	echo "figures: $out/ex4-pot.svg"
	made=$((made + 1))
fi

# The bundled scan (data/scan.xyz): each section fitted within 0.05 cm by
# dmfit -e, with its control points, named by its y, seen from a little
# to the side and above.
if have data/scan.xyz; then
	"$BIN/dmfit" -e 0.05 -o "$tmp/scan.dm" data/scan.xyz
	awk '$1 == "curve" { $0 = "curve y=" (++n + 6) } { print }' "$tmp/scan.dm" |
	    "$BIN/dmsvg" -v 15,25 -s 640x400 -l curve,polygon,points,legend,scale \
	    -T "The scan's sections fitted within 0.05 cm" -o "$out/scan.svg"
	echo "figures: $out/scan.svg"
	made=$((made + 1))
fi

# The face of the second source (make face): its .ibl sections lofted.
if have data/face/face.ibl; then
	sh data/face/face.sh "$tmp/face" > /dev/null || { echo "figures: make face failed" >&2; exit 1; }
	cp "$tmp/face/face.svg" "$out/face.svg"
	echo "figures: $out/face.svg"
	sh data/face/reduce.sh "$tmp/face" > /dev/null || { echo "figures: make face-reduce failed" >&2; exit 1; }
	cp "$tmp/face/face-reduce.svg" "$out/face-reduce.svg"
	echo "figures: $out/face-reduce.svg"
	made=$((made + 1))
fi

# The face's expressions by its rig (make face-anim): neutral, happy,
# angry and sad, shaded and as wireframes.
if have data/face/rig.dm; then
	sh data/face/anim.sh "$tmp/anim" > /dev/null || { echo "figures: make face-anim failed" >&2; exit 1; }
	for p in neutral happy angry sad; do
		for f in face-$p.svg face-$p-wire.svg; do
			cp "$tmp/anim/face-anim/$f" "$out/$f"
			echo "figures: $out/$f"
		done
	done
	made=$((made + 1))
fi

echo "figures: $made made in $out, $skipped examples skipped"
