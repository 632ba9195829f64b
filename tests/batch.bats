#!/usr/bin/env bats
# Batch use, as the README's Scale-out section shows it: the design job
# of data/batch/Makefile over a folder of sections under make -j, and
# GNU parallel running the same steps over the same files.  Each must
# give, file for file, the bytes of the pipeline run by hand, and a bad
# section must leave no drawing behind.

bats_require_minimum_version 1.5.0

setup() {
	: "${BIN:=$BATS_TEST_DIRNAME/../bin}"
	BIN=$(cd "$BIN" && pwd)
	T=$BATS_TEST_TMPDIR
	D=$BATS_TEST_DIRNAME/../data
	mkdir "$T/in"
	# six pots of Example 4, the belly's radius from 2.1 to 2.6
	for i in 1 2 3 4 5 6; do
		sed "s/^point 0.45 2.6 2.4 0$/point 0.45 2.$i 2.4 0/" "$D/ex4" > "$T/in/pot$i.dm"
	done
	for i in 1 2 3 4 5 6; do
		"$BIN/dmsolve" "$T/in/pot$i.dm" | "$BIN/dmrevolve" -a y | "$BIN/dmdxf" > "$T/want$i.dxf"
	done
	# the sections differ, so the drawings do
	! cmp -s "$T/want1.dxf" "$T/want2.dxf"
}

@test "batch: make -j over a folder gives each section's drawing, byte for byte the pipeline's" {
	PATH="$BIN:$PATH" make -s -f "$D/batch/Makefile" -j 2 IN="$T/in" OUT="$T/out"
	for i in 1 2 3 4 5 6; do
		cmp "$T/want$i.dxf" "$T/out/pot$i.dxf"
	done
	# nothing to do the second time
	run env PATH="$BIN:$PATH" make -f "$D/batch/Makefile" -j 2 IN="$T/in" OUT="$T/out"
	[ "$status" -eq 0 ]
	[[ "$output" == *"Nothing to be done"* ]]
}

@test "batch: a bad section fails the job and leaves no drawing; make -k makes the others" {
	printf 'curve\ndegree 3\ncp 0 0 0\nend\n' > "$T/in/bad.dm"
	run env PATH="$BIN:$PATH" make -s -k -f "$D/batch/Makefile" -j 2 IN="$T/in" OUT="$T/out"
	[ "$status" -ne 0 ]
	[[ "$output" == *"dmsolve: $T/in/bad.dm:"* ]]
	[ ! -e "$T/out/bad.dxf" ] && [ ! -e "$T/out/bad.section.dm" ]
	for i in 1 2 3 4 5 6; do
		cmp "$T/want$i.dxf" "$T/out/pot$i.dxf"
	done
}

@test "batch: GNU parallel runs the steps over the files, the same bytes (when parallel is installed)" {
	command -v parallel >/dev/null || skip "GNU parallel is not installed (Debian: parallel)"
	mkdir "$T/par" && cd "$T"
	PATH="$BIN:$PATH" parallel --will-cite --halt now,fail=1 \
	    'f=par/{/.}; dmsolve -o $f.section.dm {} && dmrevolve -a y -o $f.pot.dm $f.section.dm && dmdxf -o $f.dxf $f.pot.dm' \
	    ::: in/*.dm
	for i in 1 2 3 4 5 6; do
		cmp "$T/want$i.dxf" "$T/par/pot$i.dxf"
	done
	# a bad file: parallel's status says so, and no drawing is left
	printf 'curve\ndegree 3\ncp 0 0 0\nend\n' > "$T/in/bad.dm"
	run env PATH="$BIN:$PATH" parallel --will-cite \
	    'f=par/{/.}; dmsolve -o $f.section.dm {} && dmrevolve -a y -o $f.pot.dm $f.section.dm && dmdxf -o $f.dxf $f.pot.dm' \
	    ::: in/bad.dm
	[ "$status" -ne 0 ]
	[ ! -e "$T/par/bad.dxf" ]
}
