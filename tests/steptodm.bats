#!/usr/bin/env bats
# steptodm end to end: dm -> STEP -> dm gives the same doubles, bit for
# bit (the same bytes where the input is dm's own text); files written
# here by hand as ISO 10303-21 says read as it says (simple and complex
# instances in any partial order, comments, strings with quotes, $ and
# *, forward references, the structure of a face, instances skipped with
# a warning each); every kind of broken file is an error at its line with
# nothing on standard output.

bats_require_minimum_version 1.5.0

load bats-helpers

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
}

@test "round trip: dm -> STEP -> dm gives the same numbers, bit for bit" {
	"$BIN/dmsolve" "$D/ex4" | "$BIN/dmrevolve" -a y > "$T/pot.dm"
	"$BIN/dmstep" "$T/pot.dm" | "$BIN/steptodm" | cmp - "$T/pot.dm"
	"$BIN/dmloft" "$D/face/sections.dm" > "$T/face.dm"
	"$BIN/dmstep" "$T/face.dm" | "$BIN/steptodm" | cmp - "$T/face.dm"
	for f in ex1 ex2 ex3 ex4; do
		"$BIN/dmsolve" "$D/$f" > "$T/$f.dm"
		"$BIN/dmstep" "$T/$f.dm" | "$BIN/steptodm" | numbers > "$T/b"
		numbers < "$T/$f.dm" | diff - "$T/b"
	done
	grep -v '^#' "$D/circle.dm" > "$T/circle.dm"
	"$BIN/dmstep" "$T/circle.dm" | "$BIN/steptodm" | numbers > "$T/b"
	numbers < "$T/circle.dm" | diff - "$T/b"
	for seed in 1 2 3 4 5; do
		random $seed > "$T/r.dm"
		"$BIN/dmstep" "$T/r.dm" | "$BIN/steptodm" | numbers > "$T/b"
		numbers < "$T/r.dm" | diff - "$T/b"
	done
	[ "$(grep -c '^cp' "$T/r.dm")" -gt 20 ]
	# a rational object with all weights 1 stays rational: its complex instance says so
	printf 'curve\ndegree 1\ncp 0 0 0 1\ncp 1 0 0 1\nend\n' | "$BIN/dmstep" | "$BIN/steptodm" | grep -qx 'cp 1 0 0 1'
	# the names, a quote and a backslash in them
	printf "curve it's\\\\x\ndegree 1\ncp 0 0 0\ncp 1 0 0\nend\n" | "$BIN/dmstep" | "$BIN/steptodm" | grep -qxF "curve it's\\x"
}

# stepfile: a STEP file of the instances on standard input, written here
# and not by dmstep
stepfile() {
	printf "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('by hand'),'2;1');\n"
	printf "FILE_NAME('h','2026-01-01T00:00:00',(''),(''),'','','');\nFILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\n"
	cat
	printf "ENDSEC;\nEND-ISO-10303-21;\n"
}

@test "the exchange structure: complex partials in any order, comments, strings, \$ and *, forward references" {
	stepfile > "$T/h.stp" <<-'EOF'
	#10=SHAPE_REPRESENTATION('',(#11),$);
	#11=GEOMETRIC_CURVE_SET('',(#20,
	  #30));
	/* a rational quadratic, its partials out of order, over lines */
	#20=(REPRESENTATION_ITEM('it''s /* no comment */') RATIONAL_B_SPLINE_CURVE((1.,2.,1.))
	  B_SPLINE_CURVE_WITH_KNOTS((3,3),(0.,1.),.UNSPECIFIED.)
	  B_SPLINE_CURVE(2,(#1,#2,#3),.UNSPECIFIED.,.F.,.F.) BOUNDED_CURVE() CURVE()
	  GEOMETRIC_REPRESENTATION_ITEM());
	#30 = B_SPLINE_CURVE_WITH_KNOTS ( '' , 1 , ( #1 , #3 ) , .POLYLINE_FORM. , .U. , $ ,
	  ( 2 , 2 ) , ( -1.5 , 2.E+00 ) , .UNSPECIFIED. ) ;
	#1=CARTESIAN_POINT('',(0.,0.,0.));
	#2=CARTESIAN_POINT('',(1.,1.,0.));
	#3=CARTESIAN_POINT('',(2,0.,0.5E1));
	#4=PRODUCT_DEFINITION_CONTEXT('',*,'');
	EOF
	run --separate-stderr "$BIN/steptodm" "$T/h.stp"
	[ "$status" -eq 0 ]
	[ "$stderr" = "steptodm: $T/h.stp:21: PRODUCT_DEFINITION_CONTEXT #4 skipped" ]
	[ "$output" = "$(printf 'dm 1\ncurve it'"'"'s_/*_no_comment_*/\ndegree 2\nknots 0 0 0 1 1 1\ncp 0 0 0 1\ncp 1 1 0 2\ncp 2 0 5 1\nend\ncurve\ndegree 1\nknots -1.5 -1.5 2 2\ncp 0 0 0\ncp 2 0 5\nend')" ]
}

@test "what is read: the faces' surfaces, the curves of sets and trimmed curves, the unreferred; edges and pcurves not" {
	stepfile > "$T/f.stp" <<-'EOF'
	#1=MANIFOLD_SURFACE_SHAPE_REPRESENTATION('',(#2,#90),#99);
	#2=SHELL_BASED_SURFACE_MODEL('',(#3));
	#3=OPEN_SHELL('',(#4,#60));
	#4=ADVANCED_FACE('',(#5),#40,.T.);
	#5=FACE_BOUND('',#6,.T.);
	#6=EDGE_LOOP('',(#7));
	#7=ORIENTED_EDGE('',*,*,#8,.T.);
	#8=EDGE_CURVE('',#9,#9,#10,.T.);
	#9=VERTEX_POINT('',#41);
	#10=SURFACE_CURVE('',#11,(#12),.PCURVE_S1.);
	#11=B_SPLINE_CURVE_WITH_KNOTS('edge',1,(#41,#42),.UNSPECIFIED.,.F.,.F.,(2,2),(0.,1.),.UNSPECIFIED.);
	#12=PCURVE('',#40,#13);
	#13=DEFINITIONAL_REPRESENTATION('',(#14,#16),#99);
	#14=LINE('',#15,#15);
	#15=CARTESIAN_POINT('',(0.,0.));
	#16=B_SPLINE_CURVE_WITH_KNOTS('',1,(#15,#17),.UNSPECIFIED.,.F.,.F.,(2,2),(0.,1.),.UNSPECIFIED.);
	#17=CARTESIAN_POINT('',(1.,0.));
	#40=B_SPLINE_SURFACE_WITH_KNOTS('face',1,1,((#41,#42),(#43,#44)),.UNSPECIFIED.,.F.,.F.,.F.,(2,2),(2,2),(0.,1.),(0.,1.),.UNSPECIFIED.);
	#41=CARTESIAN_POINT('',(0.,0.,0.));
	#42=CARTESIAN_POINT('',(0.,1.,0.));
	#43=CARTESIAN_POINT('',(1.,0.,0.));
	#44=CARTESIAN_POINT('',(1.,1.,1.));
	#60=FACE_SURFACE('',(),#61,.T.);
	#61=PLANE('',#62);
	#62=AXIS2_PLACEMENT_3D('',#41,$,$);
	#90=GEOMETRIC_SET('',(#91,#41));
	#91=TRIMMED_CURVE('',#92,(PARAMETER_VALUE(0.)),(PARAMETER_VALUE(0.5)),.T.,.PARAMETER.);
	#92=B_SPLINE_CURVE_WITH_KNOTS('set',1,(#43,#44),.UNSPECIFIED.,.F.,.F.,(2,2),(0.,1.),.UNSPECIFIED.);
	#93=B_SPLINE_CURVE_WITH_KNOTS('lone',1,(#41,#44),.UNSPECIFIED.,.F.,.F.,(2,2),(0.,1.),.UNSPECIFIED.);
	#94=B_SPLINE_CURVE_WITH_KNOTS('flat',1,(#15,#17),.UNSPECIFIED.,.F.,.F.,(2,2),(0.,1.),.UNSPECIFIED.);
	#95=CIRCLE('',#62,1.);
	#99=(GEOMETRIC_REPRESENTATION_CONTEXT(3) REPRESENTATION_CONTEXT('',''));
	EOF
	run --separate-stderr "$BIN/steptodm" "$T/f.stp"
	[ "$status" -eq 0 ]
	[ "$(echo "$output" | grep -E '^(curve|surface)' | tr '\n' ' ')" = "surface face curve set curve lone " ]
	# one line each: what a set or a face holds and is not read, and the unreferred
	[ "${#stderr_lines[@]}" -eq 4 ]
	[ "${stderr_lines[0]}" = "steptodm: $T/f.stp:26: CARTESIAN_POINT #41 skipped" ]
	[ "${stderr_lines[1]}" = "steptodm: $T/f.stp:31: PLANE #61 skipped" ]
	[ "${stderr_lines[2]}" = "steptodm: $T/f.stp:37: B_SPLINE_CURVE_WITH_KNOTS #94 skipped: a curve in a surface's parameter space" ]
	[ "${stderr_lines[3]}" = "steptodm: $T/f.stp:38: CIRCLE #95 skipped" ]
}

# bad NAME LINE WORD < file: steptodm fails at LINE, the message has WORD
bad() {
	cat > "$T/$1.stp"
	expect_bad_input "steptodm: $T/$1.stp:$2: " "$3" "$BIN/steptodm" "$T/$1.stp"
}

@test "bad input: the exchange structure" {
	printf 'curve line\ndegree 1\ncp 0 0 0\ncp 4 0 0\nend\n' | "$BIN/dmstep" > "$T/l.stp"
	L=$T/l.stp
	n=$(wc -l < "$L")
	head -n 10 "$L" | bad trunc 10 "the file ends before END-ISO-10303-21;"
	head -c 400 "$L" | bad trunc2 "$(head -c 400 "$L" | wc -l | awk '{ print $1 + 1 }')" "ends before"
	sed '$d' "$L" | bad noend $((n - 1)) "ends before END-ISO-10303-21;"
	: > "$T/empty.stp"
	expect_bad_input "steptodm: $T/empty.stp:1: " "ends before" "$BIN/steptodm" "$T/empty.stp"
	sed 1d "$L" | bad nostart 1 "does not begin with ISO-10303-21;"
	sed '8s/^#1=/#2=/' "$L" | bad twice 9 "#2 is defined twice (first at line 8)"
	sed '9s/#2=CARTESIAN_POINT/#99=CARTESIAN_POINT/' "$L" | bad missing 10 "#3 refers to #2, which is not in the file"
	{ head -n 8 "$L"; printf "#9=PRODUCT('it''s\n\n"; } | bad string 9 "a string that does not end"
	sed '8s/^/\/* open /' "$L" | bad comment 8 "a comment that does not end"
	sed '8s/^#1=/#1=@/' "$L" | bad char 8 "character '@'"
	sed '8s/(0\.,/(0.;/' "$L" | bad semi 8 "';' where a parameter list wants ',' or ')'"
	sed '8s/(0\.,/(0.,,/' "$L" | bad comma 8 "',' where a parameter list wants a parameter"
	sed '8s/(0\.,/(0.5.5,/' "$L" | bad num 8 "'0.5.5' is not a number"
	sed '8s/(0\.,/(0x,/' "$L" | bad numkw 8 "a keyword where a parameter list wants ',' or ')'"
	sed '8s/^#1=CARTESIAN_POINT(/#1=(/' "$L" | bad complex 8 "where a complex instance wants a partial type"
	sed '8s/CARTESIAN_POINT(/CARTESIAN_POINT;(/' "$L" | bad noparams 8 "';' where an instance wants '('"
	sed '8s/^#1=CARTESIAN_POINT/#1=CARTESIAN_POINT()/' "$L" | bad point0 8 "CARTESIAN_POINT #1: its parameters are not a name and 1 to 3 coordinates"
	sed '8s/0\.,0\.,0\./0.,(((((((((((((((((((((((((((((((((0.)))))))))))))))))))))))))))))))),0./' "$L" |
	    bad deep 8 "nested more than 32 deep"
	sed '8s/(0\.,0\.,0\.)/(0.,0.,0.,0.)/' "$L" | bad point4 8 "not a name and 1 to 3 coordinates"
	sed '8s/^#1/#/' "$L" | bad noid 8 "'#' without an instance number"
}

@test "bad input: B-splines, references, cycles" {
	P="#1=CARTESIAN_POINT('',(0.,0.,0.));#2=CARTESIAN_POINT('',(1.,0.,0.));#3=CARTESIAN_POINT('',(2.,1.,0.));"
	C="#9=B_SPLINE_CURVE_WITH_KNOTS('',2,(#1,#2,#3),.UNSPECIFIED.,.F.,.F.,(3,3),(0.,1.),.UNSPECIFIED.);"
	echo "$P$C" | stepfile | "$BIN/steptodm" | grep -qx 'knots 0 0 0 1 1 1'
	echo "$P${C/(3,3)/(3,2)}" | stepfile | bad msum 8 "B_SPLINE_CURVE_WITH_KNOTS #9: the knot multiplicities sum to 5, where 3 control points of degree 2 need 6"
	echo "$P${C/(3,3),(0.,1.)/(3,1,3),(0.,1.,2.)}" | stepfile | bad msum2 8 "sum to 7"
	echo "$P${C/(3,3)/(3,3,1)}" | stepfile | bad mcount 8 "3 multiplicities for 2 knots"
	echo "$P${C/(3,3),(0.,1.)/(2,1,3),(0.,1.,0.5)}" | stepfile | bad kdec 8 "knots do not increase: 0.5 after 1"
	echo "$P${C/(3,3)/(0,6)}" | stepfile | bad m0 8 "knot multiplicity 0, not a whole number from 1 to 6"
	echo "$P${C/(3,3),(0.,1.)/(4,2),(0.,1.)}" | stepfile | bad kend 8 "B_SPLINE_CURVE_WITH_KNOTS #9: empty domain"
	echo "$P${C/,2,(/,0,(}" | stepfile | bad deg 8 "degree 0, not a whole number from 1 to 24"
	echo "$P${C/(#1,#2,#3)/(#1,#2,#4)}" | stepfile | bad nopoint 8 "#9 refers to #4, which is not in the file"
	echo "$P${C/(#1,#2,#3)/(#1,#2,#9)}" | stepfile | bad selfref 8 "control point #9 is a B_SPLINE_CURVE_WITH_KNOTS, not a CARTESIAN_POINT"
	echo "$P${C/,.UNSPECIFIED.);/);}" | stepfile | bad count 8 "#9: 8 parameters, not 9"
	R="#9=(BOUNDED_CURVE()B_SPLINE_CURVE(2,(#1,#2,#3),.UNSPECIFIED.,.F.,.F.)B_SPLINE_CURVE_WITH_KNOTS((3,3),(0.,1.),.UNSPECIFIED.)CURVE()GEOMETRIC_REPRESENTATION_ITEM()RATIONAL_B_SPLINE_CURVE((1.,0.5,1.))REPRESENTATION_ITEM(''));"
	echo "$P$R" | stepfile | "$BIN/steptodm" | grep -qx 'cp 1 0 0 0.5'
	echo "$P${R/(1.,0.5,1.)/(1.,0.,1.)}" | stepfile | bad w0 8 "#9: weight 0 <= 0"
	echo "$P${R/(1.,0.5,1.)/(1.,-2.,1.)}" | stepfile | bad wneg 8 "weight -2 <= 0"
	echo "$P${R/(1.,0.5,1.)/(1.,0.5)}" | stepfile | bad wcount 8 "the weights are not a list of 3"
	echo "$P${R/B_SPLINE_CURVE(2,(#1,#2,#3),.UNSPECIFIED.,.F.,.F.)/}" | stepfile | bad nobsc 8 "a complex instance without B_SPLINE_CURVE"
	S="#9=B_SPLINE_SURFACE_WITH_KNOTS('',1,1,((#1,#2),(#3,#1)),.UNSPECIFIED.,.F.,.F.,.F.,(2,2),(2,2),(0.,1.),(0.,1.),.UNSPECIFIED.);"
	echo "$P$S" | stepfile | "$BIN/steptodm" | grep -qx 'size 2 2'
	echo "$P${S/(#3,#1)/(#3)}" | stepfile | bad row 8 "control point row 2 is not a list of 2"
	echo "$P${S/(2,2),(2,2)/(2,2),(2,3)}" | stepfile | bad vsum 8 "B_SPLINE_SURFACE_WITH_KNOTS #9: the knot multiplicities sum to 5"
	# cycles among what holds geometry
	echo "$P$C#5=GEOMETRIC_SET('',(#9,#6));#6=GEOMETRIC_SET('',(#5));#7=SHAPE_REPRESENTATION('',(#5),\$);" |
	    stepfile | bad cycle 8 "#6 refers to #5, which holds it: a cycle of references"
	echo "$P#5=TRIMMED_CURVE('',#5,(),(),.T.,.PARAMETER.);#7=SHAPE_REPRESENTATION('',(#5),\$);" |
	    stepfile | bad cycle1 8 "#5 refers to #5, which holds it"
}

@test "bounded memory and time: 100 MB in one instance skipped, a long comment, a long string" {
	[ -n "$DM_SANITIZED" ] || LIMIT="ulimit -v 131072;"
	awk 'BEGIN { printf "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n#1=CARTESIAN_POINT(%s,(0.,0.,0.));\n", "\047\047"
		printf "/* "; for (i = 0; i < 100000; i++) printf "a comment line of the file %d\n", i; print "*/"
		printf "#2=POLYLINE(\047"; for (i = 0; i < 100000; i++) printf "a long string %d ", i; printf "\047,("
		for (i = 0; i < 3800000; i++) printf "#1,1.2345678901234567E-05,\n"; print "#1));"
		print "ENDSEC;"; print "END-ISO-10303-21;" }' > "$T/big.stp"
	[ "$(wc -c < "$T/big.stp")" -gt 100000000 ]
	run --separate-stderr sh -c "$LIMIT exec timeout 60 '$BIN/steptodm' '$T/big.stp'"
	[ "$status" -eq 0 ]
	[ "$stderr" = "steptodm: $T/big.stp:100007: POLYLINE #2 skipped" ]
	[ "$output" = "dm 1" ]
}
