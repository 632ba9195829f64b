#!/bin/sh
# Example 2's "Weight" command as a sweep: the paper drags the mouse to
# raise or lower a constraint's weight and watches the curve change (Figs.
# 8-9, 12); here the third constraint's weight runs over a range and each
# value gives one curve, sampled as plain columns ready to plot:
#	sh data/ex2-sweep.sh [DIR]		(default DIR: out/ex2-sweep)
#	gnuplot -p -e "plot for [f in system('ls out/ex2-sweep/*.dat')] f with lines"
# Every curve passes through all five constraint points; a higher weight
# pulls the curve near the third one towards it.  Past about 7 (or below
# 0.2) a control weight is driven to zero and dmsolve says so.
set -e
cd "$(dirname "$0")/.."
BIN=${BIN:-bin}
dir=${1:-out/ex2-sweep}
mkdir -p "$dir"
for w in 0.25 0.5 0.75 1 1.492517 2 2.5 3 3.900495 5 6; do
	"$BIN/dmsolve" -x -W 3="$w" data/ex2 | "$BIN/dmeval" -n 201 > "$dir/w$w.dat"
	echo "$dir/w$w.dat"
done
