# A design job over a folder of sections: every IN/NAME.dm (a curve with
# its constraints, as data/ex4) is solved, revolved about y and written
# as OUT/NAME.dxf.  Run from anywhere, with the tools on PATH:
#
#	make -f data/batch/Makefile IN=sections OUT=pots -j 4
#
# Each step writes its own file with -o, which dm(1) tools replace only
# when they succeed, so a failed section leaves no DXF (a pipeline
# "dmsolve | dmrevolve | dmdxf" would hand an empty stream on, and an
# empty stream is a valid, empty drawing), and make stops on it (or goes
# on with the others under -k).  The middle files are kept, so that a
# section edited again is the only one made again.
IN = .
OUT = out

SRC = $(wildcard $(IN)/*.dm)
DXF = $(patsubst $(IN)/%.dm, $(OUT)/%.dxf, $(SRC))

all: $(DXF)

$(OUT)/%.section.dm: $(IN)/%.dm
	@mkdir -p $(OUT)
	dmsolve -o $@ $<

$(OUT)/%.pot.dm: $(OUT)/%.section.dm
	dmrevolve -a y -o $@ $<

$(OUT)/%.dxf: $(OUT)/%.pot.dm
	dmdxf -o $@ $<

clean:
	rm -f $(DXF) $(DXF:.dxf=.pot.dm) $(DXF:.dxf=.section.dm)

.PHONY: all clean
.SECONDARY:
