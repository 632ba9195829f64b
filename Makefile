# dm - direct manipulation of B-spline and NURBS curves.
#
# Layout (README, "Layout"): every src/dm*.c and src/*todm.c is a tool
# (bin/dmNAME, bin/NAMEtodm: writers and readers of foreign formats), linked
# with src/cli.c (the tools' shared layer) and the library build/libdm.a,
# which is every src/lib/LAYER/*.c.  tests/unit/test_*.c are C unit tests,
# tests/*.bats the tool tests.  New modules and tools need no edit here.
#
# The layers and what each may include (LAYER_USES): a file sees only the
# headers of its own layer and of the layers named here, by its include
# path, so an include against the direction of the layers fails to
# compile.  "make layers" proves it (part of make check).

CC	= cc
CFLAGS	= -std=c11 -O2 -Wall -Wextra -Wpedantic
CPPFLAGS = -D_POSIX_C_SOURCE=200809L
LDLIBS	= -lm
PREFIX	= /usr/local
BINDIR	= $(PREFIX)/bin
MANDIR	= $(PREFIX)/share/man
DATADIR	= $(PREFIX)/share/dm
EXAMPLEDIR = $(DATADIR)/examples
INSTALL	= install
B	= build
BIN	= bin
VERSION	= $(shell sed -n 's/^#define DM_VERSION "\(.*\)"/\1/p' src/dmversion.h)

LAYER_USES = base:base geom:geom,base model:model,geom,base \
	ops:ops,model,geom,base io:io,model,geom,base
comma	= ,
LAYERS	= $(foreach r, $(LAYER_USES), $(firstword $(subst :, ,$(r))))
uses	= $(subst $(comma), ,$(patsubst $(1):%,%,$(filter $(1):%,$(LAYER_USES))))
iquote	= $(foreach l, $(1), -iquote src/lib/$(l))
# The tools and the tests see every layer and src/ itself.
TOOLCPP	= $(CPPFLAGS) -iquote src $(call iquote, $(LAYERS))

TOOLSRC	= $(wildcard src/dm*.c src/*todm.c)
LIBSRC	= $(foreach l, $(LAYERS), $(wildcard src/lib/$(l)/*.c))
TOOLS	= $(patsubst src/%.c, $(BIN)/%, $(TOOLSRC))
LIBOBJ	= $(patsubst src/%.c, $(B)/%.o, $(LIBSRC))
CLIOBJ	= $(B)/cli.o
LIB	= $(B)/libdm.a
UNITSRC	= $(wildcard tests/unit/test_*.c)
UNITS	= $(patsubst tests/unit/%.c, $(B)/%, $(UNITSRC))
DEPS	= $(LIBOBJ:.o=.d) $(patsubst src/%.c, $(B)/%.d, $(TOOLSRC)) $(CLIOBJ:.o=.d) $(UNITS:=.d)

all: $(TOOLS)

# A library object: its layer is the first folder under src/lib/.
$(B)/lib/%.o: src/lib/%.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(call iquote, $(call uses,$(firstword $(subst /, ,$*)))) $(CFLAGS) -MMD -MP -c -o $@ $<

$(B)/%.o: src/%.c
	@mkdir -p $(@D)
	$(CC) $(TOOLCPP) $(CFLAGS) -MMD -MP -c -o $@ $<

$(LIB): $(LIBOBJ)
	rm -f $@
	ar rcs $@ $(LIBOBJ)

$(BIN)/%: $(B)/%.o $(CLIOBJ) $(LIB)
	@mkdir -p $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(CLIOBJ) $(LIB) $(LDLIBS)

$(B)/test_%: tests/unit/test_%.c $(CLIOBJ) $(LIB)
	$(CC) $(TOOLCPP) -iquote tests/unit $(CFLAGS) $(LDFLAGS) -MMD -MP -o $@ $< $(CLIOBJ) $(LIB) $(LDLIBS)

-include $(DEPS)

# The test suite: the layer rules, the C unit tests, then the bats tests
# of the tools; all run even when one fails, so one report shows every
# failure.  bats comes from the machine, or from tests/need-bats, which
# puts it into $(B)/bats without touching the system.
check: all $(UNITS)
	@st=0; $(MAKE) -s layers || st=1; \
	sh tests/run-units $(UNITS) || st=1; \
	bats=$$(sh tests/need-bats $(B)) && \
	BIN=$(CURDIR)/$(BIN) $$bats tests || st=1; exit $$st

# The layer rules, proved: tests/layers compiles every header of the
# library from every layer, with the layer's include path.
layers:
	@sh tests/layers "$(CC) $(CPPFLAGS) $(CFLAGS)" $(B)/layers $(LAYER_USES)

# What tests/fuzz/build and the benchmarks compile tools and tests with.
print-toolcpp:
	@echo $(TOOLCPP)

install: all
	$(INSTALL) -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5
	$(INSTALL) -m 755 $(TOOLS) $(DESTDIR)$(BINDIR)
	$(INSTALL) -m 644 man/*.1 $(DESTDIR)$(MANDIR)/man1
	$(INSTALL) -m 644 man/*.5 $(DESTDIR)$(MANDIR)/man5
	@set -e; cd data; for f in $$(find . -type f ! -path './figures/*' | sort); do \
		d='$(DESTDIR)$(EXAMPLEDIR)'/$$(dirname "$$f"); \
		$(INSTALL) -d "$$d"; $(INSTALL) -m 644 "$$f" "$$d"; \
	done

uninstall:
	rm -f $(patsubst $(BIN)/%, $(DESTDIR)$(BINDIR)/%, $(TOOLS))
	rm -f $(patsubst man/%, $(DESTDIR)$(MANDIR)/man1/%, $(wildcard man/*.1))
	rm -f $(patsubst man/%, $(DESTDIR)$(MANDIR)/man5/%, $(wildcard man/*.5))
	rm -rf '$(DESTDIR)$(EXAMPLEDIR)'

# A tarball of what git tracks at HEAD (commit first: the work tree's
# changes are not in it); make distcheck unpacks it and runs make check
# there, as CI does.
dist:
	@mkdir -p $(B)
	git archive --format=tar.gz --prefix=dm-$(VERSION)/ -o $(B)/dm-$(VERSION).tar.gz HEAD
	@echo $(B)/dm-$(VERSION).tar.gz

distcheck: dist
	rm -rf $(B)/distcheck && mkdir -p $(B)/distcheck
	tar -xzf $(B)/dm-$(VERSION).tar.gz -C $(B)/distcheck
	$(MAKE) -C $(B)/distcheck/dm-$(VERSION) check

lint:
	mandoc -Tlint -W warning man/*

# Regenerate the power-of-ten table of num.c (src/lib/base/gen/numtab.c makes it).
numtab:
	@mkdir -p $(B)
	$(CC) $(CFLAGS) -o $(B)/numtab src/lib/base/gen/numtab.c
	$(B)/numtab > src/lib/base/numtab.h

# Benchmarks (never timed tests): tests/bench/*.sh, figures on stdout.
bench: all
	@sh tests/bench/run

# The long version of the unit tests (10^7 numbers for the number I/O).
check-full: all $(UNITS)
	@DM_FULL=1 sh tests/run-units $(UNITS)

# The README's first command: the paper's Example 4, the pot, into out/.
demo: all
	@sh data/demo.sh

# The second source's face: .ibl sections -> curves -> surface -> DXF, SVG.
face: all
	@sh data/face/face.sh

# The source's tests a-d of its face: fewer points, fewer sections, into out/.
face-reduce: all
	@sh data/face/reduce.sh

# The face's expressions by its curves (dmwarp): OBJ meshes and frames, into out/.
face-anim: all
	@sh data/face/anim.sh

# Tests against real third-party readers (ezdxf, rsvg-convert).
interop: all
	@sh tests/interop/run

# The paper's figures, as SVG, from data/.
figures: all
	@sh data/figures.sh

clean:
	rm -rf build build-* bin out

.PHONY: numtab all check check-full layers print-toolcpp install uninstall dist distcheck lint bench demo face face-reduce face-anim interop figures clean
.SECONDARY: $(LIBOBJ) $(CLIOBJ) $(patsubst src/%.c, $(B)/%.o, $(TOOLSRC))

# Hardening.  make asan: the tools and unit tests built with
# AddressSanitizer and UBSan into build-asan/; make asan-check: the whole
# of make check against that build, halting on the first UBSan report
# and with leak detection on, then against clang's UBSan build (below).  DM_SANITIZED tells tests/hostile.bats not
# to set ulimit -v (ASan reserves terabytes of address space) and to give
# the slower build more time.
ASANFLAGS = -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g
ASANMAKE = $(MAKE) B=build-asan BIN=build-asan/bin CFLAGS="$(CFLAGS) $(ASANFLAGS)"

asan:
	$(ASANMAKE) all $(patsubst tests/unit/%.c, build-asan/%, $(UNITSRC))

# Then the same check once more built by clang with UBSan alone, into
# build-ubsan/: clang's float-cast-overflow (a double out of an int's
# range converted to it), which gcc's UBSan does not check, halting on
# the first report.  Both run even when the first fails.
UBSANFLAGS = -fsanitize=undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer -g
UBSANMAKE = $(MAKE) CC=clang B=build-ubsan BIN=build-ubsan/bin CFLAGS="$(CFLAGS) $(UBSANFLAGS)"

asan-check:
	@st=0; UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
	    DM_SANITIZED=1 $(ASANMAKE) check || st=1; \
	UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 $(UBSANMAKE) check || st=1; \
	exit $$st

# libFuzzer harnesses (tests/fuzz/), each run for FUZZ_SECONDS (default 60).
fuzz:
	@sh tests/fuzz/run

# The bats suite with every tool run under valgrind: tests/valgrind makes
# build-valgrind/bin, a script per tool that execs valgrind on bin/TOOL,
# and fails when any run reported an error or a leak.
valgrind: all
	@sh tests/valgrind

.PHONY: asan asan-check fuzz valgrind
