#!/bin/sh
# Example 3: drag a straight line into a face silhouette, one drag at a
# time, each step a dmsolve of the previous step's output (rest mode, so
# each drag changes the shape it is given instead of re-fairing it, with an
# elastic foundation that keeps the edit local).
#	sh ex3.sh [DIR]		(default DIR: ex3, in the current directory)
# writes DIR/step-NN.dm (the curve after NN drags) and DIR/ex3.dat (the
# last one sampled, ready to plot), and prints the name of ex3.dat.  The
# data (ex3, ex3-drags) are read from beside this script, the tools from
# PATH (or BIN when set); on failure DIR is left as it was.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
tool() { "${BIN:+$BIN/}$@"; }
dir=${1:-ex3}
G=${G:-1e4}
mkdir -p "$dir"
tmp=$(mktemp -d "$dir/.ex3.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT PIPE TERM
cp "$here/ex3" "$tmp/step-00.dm"
i=0
grep '^drag' "$here/ex3-drags" > "$tmp/drags"
while read -r drag; do
	prev=$(printf '%s/step-%02d.dm' "$tmp" "$i")
	i=$((i + 1))
	printf '%s\n' "$drag" > "$tmp/drag.dm"
	tool dmsolve -r -g "$G" -c "$tmp/drag.dm" "$prev" > "$(printf '%s/step-%02d.dm' "$tmp" "$i")"
done < "$tmp/drags"
tool dmeval -n 400 "$(printf '%s/step-%02d.dm' "$tmp" "$i")" > "$tmp/ex3.dat"
rm -f "$tmp/drag.dm" "$tmp/drags"
for f in "$tmp"/*; do
	mv -f "$f" "$dir/"
done
echo "$dir/ex3.dat"
