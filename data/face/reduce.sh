#!/bin/sh
# make face-reduce: the second source's tests of its face surface (20
# sections x 29 points), a-d, each reduced by dmreduce and by the naive way
# (-s: keep every other, or every third, point or section and loft again),
# with the deviation from the full surface measured (dmreduce -v):
#
#	a) control points reduced by about 1/3:	dmreduce -D u -n 67%
#	b) control points reduced by about 1/2:	dmreduce -D u -n 50%
#	c) sections reduced by about 1/3:	dmreduce -D v -n 67%
#	d) sections reduced by about 1/2:	dmreduce -D v -n 50%
#
# Into out/ (or the directory given): face-X.dm, face-X.dxf and face-X.svg
# (the original and the reduced side by side, the same view, the deviation
# in the caption) for X = a b c d and their naive variants as-bs-cs-ds,
# face-reduce.svg (the original and a-d in a row), and face-reduce.txt, the
# table of the README (test, net, largest and root mean square distance
# from the full surface in cm, seconds for the reduction).
set -eu
cd "$(dirname "$0")/../.." || exit 1
BIN=${BIN:-$(pwd)/bin}
out=${1:-out}

fail() {
	echo "face-reduce: $*" >&2
	exit 1
}

for t in ibltodm dmloft dmreduce dmdxf dmsvg; do
	[ -x "$BIN/$t" ] || fail "$BIN/$t is not built (run make)"
done
mkdir -p "$out"
"$BIN/ibltodm" -S -o "$out/face-sections.dm" data/face/face.ibl || fail "ibltodm failed"
"$BIN/dmloft" -o "$out/face.dm" "$out/face-sections.dm" || fail "dmloft failed"

VIEW="-v 0,55 -s 320x320 -l surface"
"$BIN/dmsvg" $VIEW -o "$out/face-full.svg" "$out/face.dm"

# now: seconds since the epoch, to the nanosecond where date(1) can
now() {
	date +%s.%N 2> /dev/null | sed 's/\.N$/.0/'
}

# panel SVG X CAPTION: the picture SVG as a panel at x = X, its caption above
panel() {
	printf '<text x="%d" y="18" font-family="sans-serif" font-size="13">%s</text>\n' $(($2 + 8)) "$3"
	sed -e '/^<?xml/d' -e "s/^<svg xmlns=\"http:\/\/www.w3.org\/2000\/svg\" version=\"1.1\" /<svg x=\"$2\" y=\"24\" /" "$1"
}

# side OUT PANEL... : panels of 320 x 320 in a row
side() {
	o=$1
	shift
	n=$(($# / 2))
	{
		printf '<?xml version="1.0" encoding="UTF-8" standalone="no"?>\n'
		printf '<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="%d" height="344" viewBox="0 0 %d 344">\n' \
		    $((n * 320)) $((n * 320))
		printf '<rect x="0" y="0" width="100%%" height="100%%" fill="#ffffff"/>\n'
		x=0
		while [ $# -ge 2 ]; do
			panel "$1" $x "$2"
			x=$((x + 320))
			shift 2
		done
		printf '</svg>\n'
	} > "$o"
}

printf '| test | dmreduce | net | max (cm) | rms (cm) | bound (cm) | s |\n' > "$out/face-reduce.txt"
printf '|---|---|---|---|---|---|---|\n' >> "$out/face-reduce.txt"
row="$out/face-full.svg|the full surface: 29 x 20"
for t in a b c d as bs cs ds; do
	case $t in
	a*) opts="-D u -n 67%" ;;
	b*) opts="-D u -n 50%" ;;
	c*) opts="-D v -n 67%" ;;
	d*) opts="-D v -n 50%" ;;
	esac
	case $t in ?s) opts="-s $opts" ;; esac
	t0=$(now)
	"$BIN/dmreduce" $opts -o "$out/face-$t.dm" "$out/face.dm" || fail "dmreduce $opts failed"
	t1=$(now)
	"$BIN/dmreduce" -v $opts "$out/face.dm" 2> "$out/face-$t.txt" > /dev/null
	"$BIN/dmdxf" -o "$out/face-$t.dxf" "$out/face-$t.dm"
	"$BIN/dmsvg" $VIEW -o "$out/face-$t.svg.tmp" "$out/face-$t.dm"
	# "... now NU x NV; deviation at most B; at M points: max X, rms Y"
	set -- $(sed 's/.*now \([0-9]*\) x \([0-9]*\); deviation at most \([^;]*\); at [0-9]* points: max \([^,]*\), rms \(.*\)/\1 \2 \3 \4 \5/' "$out/face-$t.txt")
	awk -v t="$t" -v o="$opts" -v nu="$1" -v nv="$2" -v b="$3" -v mx="$4" -v rms="$5" -v t0="$t0" -v t1="$t1" \
	    'BEGIN { printf "| %s | `%s` | %d x %d | %.3f | %.3f | %.3f | %.3f |\n", t, o, nu, nv, mx, rms, b, t1 - t0 }' \
	    >> "$out/face-reduce.txt"
	cap=$(printf '%s) %s x %s: max %.2f cm, rms %.2f cm' "$t" "$1" "$2" "$4" "$5")
	side "$out/face-$t.svg" "$out/face-full.svg" "the full surface: 29 x 20" "$out/face-$t.svg.tmp" "$cap"
	case $t in ?s) ;; *) row="$row
$out/face-$t.svg.tmp|$cap" ;; esac
done
# the original and a-d in a row
IFS='
'
set --
for p in $row; do
	set -- "$@" "${p%%|*}" "${p#*|}"
done
unset IFS
side "$out/face-reduce.svg" "$@"
rm -f "$out"/face-*.svg.tmp
cat "$out/face-reduce.txt"
echo "face-reduce: $out/face-{a,b,c,d}{,s}.{dm,dxf,svg}, $out/face-reduce.svg"
