#!/bin/sh
# Example 3: drag a straight line into a face silhouette, one drag at a
# time, each step a dmsolve of the previous step's output (rest mode, so
# each drag changes the shape it is given instead of re-fairing it, with an
# elastic foundation that keeps the edit local).
#	sh data/ex3.sh [DIR]		(default DIR: out/ex3)
# writes DIR/step-NN.dm (the curve after NN drags) and DIR/ex3.dat (the
# last one sampled, ready to plot).
set -e
cd "$(dirname "$0")/.."
BIN=${BIN:-bin}
dir=${1:-out/ex3}
mkdir -p "$dir"
G=${G:-1e4}
cp data/ex3 "$dir/step-00.dm"
i=0
grep '^drag' data/ex3-drags > "$dir/drags"
while read -r drag; do
	prev=$(printf '%s/step-%02d.dm' "$dir" "$i")
	i=$((i + 1))
	printf '%s\n' "$drag" > "$dir/drag.dm"
	"$BIN/dmsolve" -r -g "$G" -c "$dir/drag.dm" "$prev" > "$(printf '%s/step-%02d.dm' "$dir" "$i")"
done < "$dir/drags"
rm -f "$dir/drag.dm" "$dir/drags"
"$BIN/dmeval" -n 400 "$(printf '%s/step-%02d.dm' "$dir" "$i")" > "$dir/ex3.dat"
echo "$dir/ex3.dat"
