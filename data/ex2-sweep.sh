#!/bin/sh
# Example 2's "Weight" command as a sweep: the paper drags the mouse to
# raise or lower a constraint's weight and watches the curve change (Figs.
# 8-9, 12); here the third constraint's weight runs over a range and each
# value gives one curve, sampled as plain columns ready to plot:
#	sh ex2-sweep.sh [DIR]		(default DIR: ex2-sweep, here)
#	gnuplot -p -e "plot for [f in system('ls ex2-sweep/*.dat')] f with lines"
# Every curve passes through all five constraint points; a higher weight
# pulls the curve near the third one towards it.  Past about 7 (or below
# 0.2) a control weight is driven to zero and dmsolve says so.  The data
# (ex2) are read from beside this script, the tools from PATH (or BIN
# when set); on failure DIR is left as it was.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
tool() { "${BIN:+$BIN/}$@"; }
dir=${1:-ex2-sweep}
mkdir -p "$dir"
tmp=$(mktemp -d "$dir/.sweep.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT PIPE TERM
ws="0.25 0.5 0.75 1 1.492517 2 2.5 3 3.900495 5 6"
for w in $ws; do
	tool dmsolve -x -W 3="$w" "$here/ex2" > "$tmp/w$w.dm"
	tool dmeval -n 201 "$tmp/w$w.dm" > "$tmp/w$w.dat"
	rm -f "$tmp/w$w.dm"
done
for w in $ws; do
	mv -f "$tmp/w$w.dat" "$dir/"
done
for w in $ws; do
	echo "$dir/w$w.dat"
done
