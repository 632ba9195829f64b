# dm - direct manipulation of B-spline and NURBS curves.
#
# Every src/dm*.c is a tool (bin/dmNAME); every other src/*.c belongs to
# the internal library build/libdm.a.  tests/unit/test_*.c are C unit tests,
# tests/*.bats the tool tests.  New modules and tools need no edit here.

CC	= cc
CFLAGS	= -std=c11 -O2 -Wall -Wextra -Wpedantic
CPPFLAGS = -D_POSIX_C_SOURCE=200809L -iquote src
LDLIBS	= -lm
PREFIX	= /usr/local
MANDIR	= $(PREFIX)/share/man
B	= build
BIN	= bin

TOOLSRC	= $(wildcard src/dm*.c)
LIBSRC	= $(filter-out $(TOOLSRC), $(wildcard src/*.c))
TOOLS	= $(patsubst src/%.c, $(BIN)/%, $(TOOLSRC))
LIBOBJ	= $(patsubst src/%.c, $(B)/%.o, $(LIBSRC))
LIB	= $(B)/libdm.a
UNITSRC	= $(wildcard tests/unit/test_*.c)
UNITS	= $(patsubst tests/unit/%.c, $(B)/%, $(UNITSRC))
HDR	= $(wildcard src/*.h) $(wildcard tests/unit/*.h)

all: $(TOOLS)

$(B)/%.o: src/%.c $(HDR)
	@mkdir -p $(B)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

$(LIB): $(LIBOBJ)
	rm -f $@
	ar rcs $@ $(LIBOBJ)

$(BIN)/%: $(B)/%.o $(LIB)
	@mkdir -p $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS)

$(B)/test_%: tests/unit/test_%.c $(LIB) $(HDR)
	$(CC) $(CPPFLAGS) -iquote tests/unit $(CFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LDLIBS)

# The test suite: C unit tests, then the bats tests of the tools; both
# run even when the first fails, so one report shows every failure.
check: all $(UNITS)
	@sh tests/need-bats
	@st=0; sh tests/run-units $(UNITS) || st=1; \
	BIN=$(CURDIR)/$(BIN) bats tests || st=1; exit $$st

install: all
	mkdir -p $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5
	cp $(TOOLS) $(DESTDIR)$(PREFIX)/bin/
	cp man/*.1 $(DESTDIR)$(MANDIR)/man1/
	cp man/*.5 $(DESTDIR)$(MANDIR)/man5/

lint:
	mandoc -Tlint -W warning man/*

# Regenerate the power-of-ten table of num.c (src/gen/numtab.c makes it).
numtab:
	@mkdir -p $(B)
	$(CC) $(CFLAGS) -o $(B)/numtab src/gen/numtab.c
	$(B)/numtab > src/numtab.h

# Benchmarks (never timed tests): tests/bench/*.sh, figures on stdout.
bench: all
	@sh tests/bench/run

# The long version of the unit tests (10^7 numbers for the number I/O).
check-full: all $(UNITS)
	@DM_FULL=1 sh tests/run-units $(UNITS)

# The README's first command: the paper's Example 4, the pot, into out/.
demo: all
	@sh data/demo.sh

# Tests against real third-party readers (ezdxf, rsvg-convert).
interop: all
	@sh tests/interop/run

# The paper's figures, as SVG, from data/.
figures: all
	@sh data/figures.sh

clean:
	rm -rf build build-* bin out

.PHONY: numtab all check check-full install lint bench demo interop figures clean
.SECONDARY: $(LIBOBJ)

# Hardening (issue 7).  make asan: the tools and unit tests built with
# AddressSanitizer and UBSan into build-asan/; make asan-check: the whole
# of make check against that build, halting on the first UBSan report
# and with leak detection on.  DM_SANITIZED tells tests/hostile.bats not
# to set ulimit -v (ASan reserves terabytes of address space) and to give
# the slower build more time.
ASANFLAGS = -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g
ASANMAKE = $(MAKE) B=build-asan BIN=build-asan/bin CFLAGS="$(CFLAGS) $(ASANFLAGS)"

asan:
	$(ASANMAKE) all $(patsubst tests/unit/%.c, build-asan/%, $(UNITSRC))

asan-check:
	UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
	    DM_SANITIZED=1 $(ASANMAKE) check

# libFuzzer harnesses (tests/fuzz/), each run for FUZZ_SECONDS (default 60).
fuzz:
	@sh tests/fuzz/run

# The bats suite with every tool run under valgrind: tests/valgrind makes
# build-valgrind/bin, a script per tool that execs valgrind on bin/TOOL,
# and fails when any run reported an error or a leak.
valgrind: all
	@sh tests/valgrind

.PHONY: asan asan-check fuzz valgrind
