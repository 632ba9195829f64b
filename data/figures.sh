#!/bin/sh
# make figures: the pictures of the paper's Examples 1-4, rendered from the
# data in data/ by the toolchain itself, into data/figures/*.svg (kept in
# the repository, shown by the README).  Each picture overlays the curve
# before the manipulation and after it, with the constraints: squares at
# the curve points before, circles at the targets (dmsvg(1)).  An example
# whose data is not there is skipped, and said so.
set -eu
cd "$(dirname "$0")/.." || exit 1
BIN=${BIN:-$(pwd)/bin}
out=data/figures
mkdir -p "$out"
made=0 skipped=0

# The first curve of a stream without the records after it: the curve as
# the example starts, before any manipulation.
original() {
	awk '{ print } $1 == "end" { exit }' "$1"
}

have() {
	for f in "$@"; do
		if [ ! -e "$f" ]; then
			echo "figures: skipped: no $f" >&2
			skipped=$((skipped + 1))
			return 1
		fi
	done
	return 0
}

done_fig() {
	echo "figures: $1"
	made=$((made + 1))
}

# Example 1: a cubic B-spline, five point constraints.
if have data/ex1; then
	{ original data/ex1; "$BIN/dmsolve" data/ex1; } |
	    "$BIN/dmsvg" -s 640x400 -l curve,polygon,constraints,legend -o "$out/ex1.svg"
	done_fig "$out/ex1.svg"
fi

# Example 2: a cubic NURBS, the same constraints with the default weights
# (the paper's Fig. 12b) and with the third one's raised to 3.900495
# (Fig. 12c).
if have data/ex2; then
	{
		original data/ex2
		"$BIN/dmsolve" data/ex2
	} | "$BIN/dmsvg" -s 640x400 -o "$out/ex2-default.svg"
	done_fig "$out/ex2-default.svg"
	{
		original data/ex2
		"$BIN/dmsolve" -W 2=3.900495 data/ex2
	} | "$BIN/dmsvg" -s 640x400 -o "$out/ex2-weight.svg"
	done_fig "$out/ex2-weight.svg"
fi

# Example 3: a straight line of 18 control points, dragged step by step
# into a face silhouette; data/ex3 is the line followed by its drags.
if have data/ex3; then
	{ original data/ex3; "$BIN/dmsolve" data/ex3; } |
	    "$BIN/dmsvg" -s 480x640 -o "$out/ex3.svg"
	done_fig "$out/ex3.svg"
fi

# Example 4: the pot.  Its section (a straight cubic NURBS line and five
# constraints), then the section revolved into the pot's surface.
if have data/ex4; then
	{ original data/ex4; "$BIN/dmsolve" data/ex4; } |
	    "$BIN/dmsvg" -s 480x640 -o "$out/ex4-section.svg"
	done_fig "$out/ex4-section.svg"
	"$BIN/dmsolve" data/ex4 | "$BIN/dmrevolve" |
	    "$BIN/dmsvg" -v 20,25 -s 640x640 -o "$out/ex4-pot.svg"
	done_fig "$out/ex4-pot.svg"
fi

echo "figures: $made made in $out, $skipped examples skipped"
