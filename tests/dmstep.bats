#!/usr/bin/env bats
# dmstep end to end.  The file is taken apart here in awk from what ISO
# 10303-21 says of it (statements end in ';' outside strings, a quote in
# a string is doubled, line breaks and spaces between tokens mean
# nothing), independently of the writer's code; the numbers are compared
# with the input's as doubles (awk's %.17g of both).

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
	"$BIN/dmsolve" "$D/ex4" | "$BIN/dmrevolve" -a y > "$T/pot.dm"
	grep -v '^#' "$D/circle.dm" > "$T/circle.dm"
	# a non-rational curve and a 3 x 4 rational surface of degrees 2 and 1
	# whose points say where they are in the net, its weights 1 + i + j / 10
	cat > "$T/mix.dm" <<-'EOF2'
	curve twist
	degree 2
	knots 0 0 0 0.4 1 1 1
	cp 0 0 0
	cp 1 2 3
	cp 2 -1 1
	cp 3 0 -2
	end
	surface net
	degree 2 1
	size 3 4
	EOF2
	awk 'BEGIN { for (i = 0; i < 3; i++) for (j = 0; j < 4; j++) print "cp", i, j, i + j / 10, 1 + i + j / 10; print "end" }' >> "$T/mix.dm"
}

# stmts < file.stp: its statements, one a line, without the ';' and
# without the spaces and line breaks outside strings
stmts() {
	awk 'BEGIN { RS = "\001" } { n = length($0); s = ""; q = 0
		for (i = 1; i <= n; i++) { c = substr($0, i, 1)
			if (c == "\n" || c == "\r") continue
			if (c == "\047") q = !q
			if (!q && (c == " " || c == "\t")) continue
			if (!q && c == ";") { print s; s = ""; continue }
			s = s c }
		if (s != "") print s }'
}

# inst N < file.stp: the right side of instance #N
inst() {
	stmts | awk -v id="#$1=" 'index($0, id) == 1 { print substr($0, length(id) + 1) }'
}

# of TYPE < file.stp: the instances of TYPE (simple, or a complex one's partial)
of() {
	stmts | grep -E "^#[0-9]+=(\(.*)?$1\("
}

@test "layout: the sections, instances #1 to #N in order, no forward reference, 80 columns" {
	for f in pot mix circle; do
		"$BIN/dmstep" "$T/$f.dm" > "$T/$f.stp"
		awk 'length($0) > 80 { print "line " NR " has " length($0); bad = 1 } END { exit bad }' "$T/$f.stp"
		stmts < "$T/$f.stp" > "$T/s"
		[ "$(sed -n 1,2p "$T/s" | tr '\n' ' ')" = "ISO-10303-21 HEADER " ]
		[ "$(sed -n 3,5p "$T/s" | cut -d '(' -f 1 | tr '\n' ' ')" = "FILE_DESCRIPTION FILE_NAME FILE_SCHEMA " ]
		[ "$(sed -n 6,7p "$T/s" | tr '\n' ' ')" = "ENDSEC DATA " ]
		[ "$(tail -n 2 "$T/s" | tr '\n' ' ')" = "ENDSEC END-ISO-10303-21 " ]
		sed -n '8,$p' "$T/s" | sed '$d' | sed '$d' | awk '
		    { if (!match($0, /^#[0-9]+=/)) { print "not an instance: " $0; bad = 1; next }
		      id = substr($0, 2, RLENGTH - 2) + 0
		      if (id != NR) { print "id " id " at " NR; bad = 1 }
		      rest = substr($0, RLENGTH + 1); gsub(/\047[^\047]*\047/, "", rest)
		      while (match(rest, /#[0-9]+/)) { r = substr(rest, RSTART + 1, RLENGTH - 1) + 0
			if (r >= id) { print "#" id " refers to #" r; bad = 1 }
			rest = substr(rest, RSTART + RLENGTH) } }
		    END { exit bad || NR < 20 }'
	done
	grep -qx "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));" "$T/pot.stp"
}

@test "reals: every one has its point, the numbers are the input's doubles" {
	printf 'curve\ndegree 1\ncp 1e-06 1e+17 -0\ncp 2.5e-300 12345678901234568 0.1\nend\n' > "$T/n.dm"
	"$BIN/dmstep" "$T/n.dm" | of CARTESIAN_POINT > "$T/p"
	[ "$(sed -n 1p "$T/p")" = "#1=CARTESIAN_POINT('',(1.E-06,1.E+17,-0.))" ]
	[ "$(sed -n 2p "$T/p")" = "#2=CARTESIAN_POINT('',(2.5E-300,12345678901234568.,0.1))" ]
	# the pot: the control points, in order, are the input's, each with a point
	"$BIN/dmstep" "$T/pot.dm" | of CARTESIAN_POINT | sed '$d' |
	    sed 's/.*(\(.*\)))$/\1/' | tr ',' '\n' > "$T/x"
	! grep -v '\.' "$T/x"
	awk '{ printf "%.17g\n", $1 }' "$T/x" > "$T/got"
	awk '$1 == "cp" { for (i = 2; i <= 4; i++) printf "%.17g\n", $i }' "$T/pot.dm" > "$T/want"
	[ "$(wc -l < "$T/want")" -eq 270 ]
	diff "$T/want" "$T/got"
	# the weights and knots too
	"$BIN/dmstep" "$T/pot.dm" | stmts | grep RATIONAL_B_SPLINE_SURFACE |
	    sed 's/.*RATIONAL_B_SPLINE_SURFACE((\(.*\)))REPRESENTATION_ITEM.*/\1/' | tr -d '()' | tr ',' '\n' > "$T/w"
	! grep -v '\.' "$T/w"
	awk '{ printf "%.17g\n", $1 }' "$T/w" > "$T/got"
	awk '$1 == "cp" { printf "%.17g\n", $5 }' "$T/pot.dm" > "$T/want"
	diff "$T/want" "$T/got"
}

@test "curves: B_SPLINE_CURVE_WITH_KNOTS, the rational complex instance, knots as distinct values and multiplicities" {
	"$BIN/dmstep" "$T/mix.dm" | of B_SPLINE_CURVE_WITH_KNOTS | head -n 1 > "$T/c"
	[ "$(cat "$T/c")" = "#5=B_SPLINE_CURVE_WITH_KNOTS('twist',2,(#1,#2,#3,#4),.UNSPECIFIED.,.F.,.U.,(3,1,3),(0.,0.4,1.),.UNSPECIFIED.)" ]
	"$BIN/dmstep" "$T/circle.dm" | of RATIONAL_B_SPLINE_CURVE > "$T/r"
	[ "$(cat "$T/r")" = "#10=(BOUNDED_CURVE()B_SPLINE_CURVE(2,(#1,#2,#3,#4,#5,#6,#7,#8,#9),.UNSPECIFIED.,.T.,.U.)B_SPLINE_CURVE_WITH_KNOTS((3,2,2,2,3),(0.,0.25,0.5,0.75,1.),.UNSPECIFIED.)CURVE()GEOMETRIC_REPRESENTATION_ITEM()RATIONAL_B_SPLINE_CURVE((1.,0.7071067811865476,1.,0.7071067811865476,1.,0.7071067811865476,1.,0.7071067811865476,1.))REPRESENTATION_ITEM('circle'))" ]
	# the partial types (at depth 1), in alphabetical order as Part 21 wants them
	awk '{ d = 0; w = ""; for (i = 1; i <= length($0); i++) { c = substr($0, i, 1)
		if (c == "(") { if (d == 1) print w; d++; w = "" }
		else if (c == ")") d--
		else if (d == 1 && c ~ /[A-Z_]/) w = w c
		else w = "" } }' "$T/r" > "$T/parts"
	[ "$(tr '\n' ' ' < "$T/parts")" = "BOUNDED_CURVE B_SPLINE_CURVE B_SPLINE_CURVE_WITH_KNOTS CURVE GEOMETRIC_REPRESENTATION_ITEM RATIONAL_B_SPLINE_CURVE REPRESENTATION_ITEM " ]
	LC_ALL=C sort -c "$T/parts"
	# curves only: a GEOMETRIC_CURVE_SET in a wireframe representation
	"$BIN/dmstep" "$T/circle.dm" | stmts > "$T/s"
	grep -qx '#11=GEOMETRIC_CURVE_SET(.*(#10))' "$T/s"
	grep -qx "#[0-9]*=GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION('',(#15,#11),#20)" "$T/s"
}

@test "surfaces: the net as u rows of v points, weights alike, closed flags, a GEOMETRIC_SET" {
	"$BIN/dmstep" "$T/mix.dm" | stmts > "$T/s"
	grep 'B_SPLINE_SURFACE(' "$T/s" > "$T/f"
	grep -qxF "#18=(BOUNDED_SURFACE()B_SPLINE_SURFACE(2,1,((#6,#7,#8,#9),(#10,#11,#12,#13),(#14,#15,#16,#17)),.UNSPECIFIED.,.F.,.F.,.U.)B_SPLINE_SURFACE_WITH_KNOTS((3,3),(2,1,1,2),(0.,1.),(0.,0.3333333333333333,0.6666666666666666,1.),.UNSPECIFIED.)GEOMETRIC_REPRESENTATION_ITEM()RATIONAL_B_SPLINE_SURFACE(((1.,1.1,1.2,1.3),(2.,2.1,2.2,2.3),(3.,3.1,3.2,3.3)))REPRESENTATION_ITEM('net')SURFACE())" "$T/f"
	# point #(6 + 4 i + j) is net point (i, j)
	grep -qxF "#7=CARTESIAN_POINT('',(0.,1.,0.1))" "$T/s"
	grep -qxF "#10=CARTESIAN_POINT('',(1.,0.,1.))" "$T/s"
	grep -qxF "#17=CARTESIAN_POINT('',(2.,3.,2.3))" "$T/s"
	grep -qx "#19=GEOMETRIC_SET('',(#5,#18))" "$T/s"
	grep -q "^#[0-9]*=GEOMETRICALLY_BOUNDED_SURFACE_SHAPE_REPRESENTATION('',(#[0-9]*,#19)," "$T/s"
	# the pot: open in u (the section), closed in v (the revolution)
	"$BIN/dmstep" "$T/pot.dm" | stmts | grep -q 'B_SPLINE_SURFACE(3,2,.*,.UNSPECIFIED.,.F.,.T.,.U.)'
	# a non-rational surface: the simple instance, named
	printf 'surface sq\ndegree 1 1\nsize 2 2\ncp 0 0 0\ncp 0 1 0\ncp 1 0 0\ncp 1 1 1\nend\n' | "$BIN/dmstep" | stmts |
	    grep -qx "#5=B_SPLINE_SURFACE_WITH_KNOTS('sq',1,1,((#1,#2),(#3,#4)),.UNSPECIFIED.,.F.,.F.,.U.,(2,2),(2,2),(0.,1.),(0.,1.),.UNSPECIFIED.)"
}

@test "the product, its shape, the representation's context: -U's unit and the uncertainty" {
	for u in "mm:SI_UNIT(.MILLI.,.METRE.)" "cm:SI_UNIT(.CENTI.,.METRE.)" "m:SI_UNIT(\$,.METRE.)"; do
		"$BIN/dmstep" -U "${u%%:*}" "$T/pot.dm" | stmts > "$T/s"
		grep -qxF "#97=(LENGTH_UNIT()NAMED_UNIT(*)${u#*:})" "$T/s"
	done
	"$BIN/dmstep" -U in "$T/pot.dm" | stmts > "$T/s"
	grep -qxF "#98=LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(25.4),#97)" "$T/s"
	grep -qxF "#100=(CONVERSION_BASED_UNIT('INCH',#98)LENGTH_UNIT()NAMED_UNIT(#99))" "$T/s"
	grep -qxF "#103=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(6.000000000557131E-10),#100,'distance_accuracy_value','1e-10 of the largest coordinate')" "$T/s"
	grep -qxF "#104=(GEOMETRIC_REPRESENTATION_CONTEXT(3)GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#103))GLOBAL_UNIT_ASSIGNED_CONTEXT((#100,#101,#102))REPRESENTATION_CONTEXT('3D','dm'))" "$T/s"
	grep -qxF "#105=GEOMETRICALLY_BOUNDED_SURFACE_SHAPE_REPRESENTATION('',(#96,#92),#104)" "$T/s"
	# the chain a reader follows from the shape to the product
	grep -qxF "#115=SHAPE_DEFINITION_REPRESENTATION(#114,#105)" "$T/s"
	grep -qxF "#114=PRODUCT_DEFINITION_SHAPE('','',#113)" "$T/s"
	grep -qxF "#113=PRODUCT_DEFINITION('design','',#111,#112)" "$T/s"
	grep -qxF "#111=PRODUCT_DEFINITION_FORMATION('','',#109)" "$T/s"
	grep -qxF "#109=PRODUCT('pot.dm','pot.dm','',(#108))" "$T/s"
}

@test "FILE_NAME: the output's name, the time stamp of SOURCE_DATE_EPOCH; byte for byte the same run to run" {
	SOURCE_DATE_EPOCH=1765800000 "$BIN/dmstep" -o "$T/x.step" "$T/pot.dm"
	stmts < "$T/x.step" | grep -qxF "FILE_NAME('x.step','2025-12-15T12:00:00',(''),(''),'dmstep','dm','')"
	"$BIN/dmstep" "$T/pot.dm" | stmts | grep -qxF "FILE_NAME('-','1970-01-01T00:00:00',(''),(''),'dmstep','dm','')"
	"$BIN/dmstep" "$T/pot.dm" > "$T/1.stp"
	"$BIN/dmstep" "$T/pot.dm" > "$T/2.stp"
	cmp "$T/1.stp" "$T/2.stp"
	SOURCE_DATE_EPOCH=86400 "$BIN/dmstep" "$T/pot.dm" > "$T/3.stp"
	[ "$(diff "$T/1.stp" "$T/3.stp" | grep -c '^>')" -eq 1 ]
}

@test "names: a quote and a backslash doubled; an empty document" {
	printf "curve it's\\\\x\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\n" > "$T/q.dm"
	"$BIN/dmstep" "$T/q.dm" | stmts | grep -qF "#3=B_SPLINE_CURVE_WITH_KNOTS('it''s\\\\x',"
	: > "$T/empty.dm"
	"$BIN/dmstep" "$T/empty.dm" | stmts > "$T/s"
	! grep -q 'GEOMETRIC_CURVE_SET\|B_SPLINE' "$T/s"
	grep -qxF "#10=GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION('',(#4),#9)" "$T/s"
}

@test "bad input: dm(5) errors, a bad SOURCE_DATE_EPOCH, a bad -U" {
	printf 'curve\ndegree 2\ncp 0 0 0\nend\n' > "$T/bad.dm"
	expect_bad_input "dmstep: $T/bad.dm:1: " "control points" "$BIN/dmstep" "$T/bad.dm"
	SOURCE_DATE_EPOCH=yesterday expect_bad_input "dmstep: " "SOURCE_DATE_EPOCH" "$BIN/dmstep" "$T/pot.dm"
	SOURCE_DATE_EPOCH=253402300800 expect_bad_input "dmstep: " "SOURCE_DATE_EPOCH" "$BIN/dmstep" "$T/pot.dm"
	expect_usage "$BIN/dmstep" -U ft "$T/pot.dm"
	echo keep > "$T/out.stp"
	run "$BIN/dmstep" -o "$T/out.stp" "$T/bad.dm"
	[ "$status" -eq 1 ]
	[ "$(cat "$T/out.stp")" = keep ]
}
