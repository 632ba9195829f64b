# occt.bash: what the Open CASCADE interop tests (iges.bats, step.bats)
# share.  Debian's occt-draw installs OCCT's Draw test harness (DRAWEXE)
# as occt-draw.  Draw is slow to start, so each test builds one script of
# many commands and runs it once.

# occt_setup: BIN, T, D and DRAW set, the test skipped without Draw
occt_setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../../data
	DRAW=$(command -v DRAWEXE || command -v occt-draw) || skip "Open CASCADE's Draw is not installed (Debian: occt-draw)"
	# pload opens the plugins by their unversioned names, which only the
	# -dev packages link: link them here when they are missing
	mkdir -p "$T/lib"
	for l in TKTopTest TKXSDRAW TKXDEDRAW TKViewerTest TKDCAF TKDraw; do
		f=$(ldconfig -p | awk -v l="lib$l.so" '$1 ~ "^" l { print $NF; exit }')
		if [ -n "$f" ] && [ ! -e "$(dirname "$f")/lib$l.so" ]; then
			ln -sf "$f" "$T/lib/lib$l.so"
		fi
	done
	export LD_LIBRARY_PATH="$T/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
}

# draw SCRIPT: run the Tcl script in Draw's batch mode; its lines "= ..."
# on standard output, the last "= done" (a failing command stops the
# script without a word)
draw() {
	printf '%s\nputs "= done"\nexit\n' "$(cat "$1")" > "$1.tcl"
	"$DRAW" -b -f "$1.tcl" 2>&1 | sed -n 's/^= //p' > "$1.out"
	[ "$(tail -n 1 "$1.out")" = done ] || { echo "draw stopped: $(cat "$1.out")"; cat "$1.tcl"; return 1; }
	sed -i '$d' "$1.out"
}

# kinds FILE.dm: "curve" or "surface" for each object, in order
kinds() {
	awk '$1 == "curve" || $1 == "surface" { print $1 }' "$1"
}

# mkshapes FILE.dm TAG PREFIX: Draw commands making TAGoK the curve or
# surface of the shape PREFIXK, for the k-th object of FILE.dm
mkshapes() {
	kinds "$1" | awk -v t="$2" -v p="$3" '{ printf "%s %so%d %s%d\n", ($1 == "curve" ? "mkcurve" : "mksurface"), t, NR, p, NR }'
}

# values FILE.dm TAG N: Draw commands evaluating TAGoK at the parameters
# dmeval -u -n N gives for the k-th object of FILE.dm, printing
# "= x y z"; dmeval's points appended to $T/want
values() {
	"$BIN/dmeval" -u -n "$3" "$1" > "$1.u"
	awk -v t="$2" 'BEGIN { k = 1 } /^$/ { blank++; next }
	    { if (blank >= 2) k++; blank = 0
	    if (NF == 4) printf "cvalue %so%d %s x y z\n", t, k, $1
	    else printf "svalue %so%d %s %s x y z\n", t, k, $1, $2
	    print "puts \"= [dval x] [dval y] [dval z]\"" }' "$1.u"
	awk 'NF { print $(NF - 2), $(NF - 1), $NF }' "$1.u" >> "$T/want"
}

# agree A B: files of "x y z" lines, equal line for line to 1e-12 of the
# largest coordinate; prints how many points and the largest difference
agree() {
	paste -d ' ' "$1" "$2" | awk 'function abs(a) { return a < 0 ? -a : a }
	    { for (i = 1; i <= 3; i++) { s = abs($i) > s ? abs($i) : s; d = abs($i - $(i + 3)); m = d > m ? d : m }
	      if (NF != 6) bad = 1; n++ }
	    END { printf "%d points, largest difference %.3g of size %.3g\n", n, m, s
		exit bad || n == 0 || m > 1e-12 * s }'
	[ "$(wc -l < "$1")" -eq "$(wc -l < "$2")" ]
}

# models: $T/{pot,face,ex,circle,random}.dm, the files written for OCCT
# to read: the pot, the face, the paper's Examples 1-4, the rational
# circle, and random NURBS (rational, uneven knots, unclamped for the curve)
models() {
	"$BIN/dmsolve" "$D/ex4" | "$BIN/dmrevolve" -a y > "$T/pot.dm"
	"$BIN/dmloft" "$D/face/sections.dm" > "$T/face.dm"
	for f in ex1 ex2 ex3 ex4; do "$BIN/dmsolve" "$D/$f"; done | grep -v '^dm' > "$T/ex.dm"
	grep -v '^#' "$D/circle.dm" > "$T/circle.dm"
	awk 'BEGIN { srand(7); print "curve open"; print "degree 3"
		printf "knots"; for (i = 0; i < 12; i++) printf " %.17g", i + rand() / 2; print ""
		for (i = 0; i < 8; i++) printf "cp %.17g %.17g %.17g %.17g\n", rand() * 10, rand() * 10, rand() * 10, 0.2 + rand()
		print "end"; print "surface"; print "degree 3 2"; print "size 6 5"
		printf "uknots 0 0 0 0 %.17g %.17g 1 1 1 1\n", 0.2 + rand() / 4, 0.6 + rand() / 4
		printf "vknots 0 0 0 %.17g %.17g 1 1 1\n", 0.1 + rand() / 4, 0.5 + rand() / 4
		for (i = 0; i < 30; i++) printf "cp %.17g %.17g %.17g %.17g\n", i % 5 + rand() / 3, int(i / 5) + rand() / 3, rand(), 0.3 + rand()
		print "end" }' > "$T/random.dm"
}

# OCCT_SHAPES: the Draw commands that build the B-splines OCCT writes
# for the readers: a circle converted (bc), a non-rational cubic with an
# inner double knot (bs), a rational quadratic (br), a rational surface (su)
OCCT_SHAPES='circle ci 1 2 3 0 0 1 2.5
convert bc ci
bsplinecurve bs 3 4 0 4 0.3 1 0.7 1 1 4 0 0 0 1 1 2 0 1 2 -1 1 1 3 0 2 1 4 1 0 1 5 0 1 1
bsplinecurve br 2 2 0 3 1 3 0 0 0 1 1 1 0 0.5 2 0 1 1
bsplinesurf su 2 2 0 3 1 3 3 2 0 4 1 4 0 0 0 1 0 1 0 1 0 2 0.5 1 0 3 0 1 1 0 0 1 1 1 1 2 1 2 0 0.5 1 3 0 1 2 0 0 1 2 1 0 1 2 2 1 1 2 3 0 1
mkedge e1 bc
mkedge e2 bs
mkedge e3 br
mkface f4 su'

# circle FILE.dm TOL: the converted circle read back is radius 2.5 about
# (1, 2, 3) in the plane z = 3, to TOL
circle() {
	"$BIN/dmeval" -n 50 "$1" | awk -v tol="$2" '{ d = sqrt(($1 - 1)^2 + ($2 - 2)^2) - 2.5; d = d < 0 ? -d : d
	    if (d > tol || $3 - 3 > 1e-14 || 3 - $3 > 1e-14) exit 1 }'
}
