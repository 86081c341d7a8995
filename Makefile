# cscene: settings may be overridden in config.mk or on the command line; do
# not edit them here (musl).
PREFIX  ?= /usr/local
BINDIR  ?= $(PREFIX)/bin
MANDIR  ?= $(PREFIX)/share/man
# stdlib/ installs in DATADIR, the last directory of the include path.
DATADIR ?= $(PREFIX)/share/cscene
CC      ?= cc
BISON   ?= bison
FLEX    ?= flex
CFLAGS  ?= -O2 -g
# Where objects go; the sanitizer build uses its own folder.
BUILD   ?= build
# Lua's warning list, trimmed
WARN     = -std=c11 -Wall -Wextra -Wshadow -Wundef -Wwrite-strings \
           -Wmissing-prototypes -Wstrict-prototypes -Wdouble-promotion
PKG_CONFIG ?= pkg-config
# libpng and OpenEXR as their .pc files describe them.  OpenEXR.pc lists
# the C++ libraries too; cscene calls only the C API, OpenEXRCore, so
# only that library (and any -L) is kept of its --libs.
PKG_CFLAGS := $(shell $(PKG_CONFIG) --cflags OpenEXR libpng freetype2)
EXR_LIBS   := $(filter -L% -lOpenEXRCore%,$(shell $(PKG_CONFIG) --libs OpenEXR))
PNG_LIBS   := $(shell $(PKG_CONFIG) --libs libpng)
# FreeType reads the fonts of text objects (image/font.c)
FT_LIBS    := $(shell $(PKG_CONFIG) --libs freetype2)
# libjpeg and giflib read a scene's JPEG and GIF images (image/jpeg.c, gif.c)
PKG_CFLAGS += $(shell $(PKG_CONFIG) --cflags libjpeg libgif)
PIC_LIBS   := $(shell $(PKG_CONFIG) --libs libjpeg libgif)
CPPFLAGS += -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE \
            -DCSCENE_DATADIR='"$(DATADIR)"' -DCSCENE_SRCDIR='"$(CURDIR)"' \
            -Isrc -I$(BUILD)
# MPI (issue 17): on when Open MPI's ompi-c.pc is there, off with MPI=no.
# Its headers are -isystem, outside the house warnings.
MPI ?= $(shell $(PKG_CONFIG) --exists ompi-c && echo yes)
ifeq ($(MPI),yes)
PKG_CFLAGS += $(patsubst -I%,-isystem %,$(shell $(PKG_CONFIG) --cflags ompi-c))
MPI_LIBS   := $(shell $(PKG_CONFIG) --libs ompi-c)
CLUSTER_UNUSED = src/base/cluster_single.c
else
CLUSTER_UNUSED = src/base/cluster_mpi.c
endif
LDLIBS   = $(PNG_LIBS) $(EXR_LIBS) $(FT_LIBS) $(PIC_LIBS) $(MPI_LIBS) -lpthread -lm
-include config.mk

# Every src/STAGE/*.c is part of the library but main.c (and the cluster
# not built), so adding a file needs no edit here.
MAIN_SRC = src/cli/main.c
LIB_SRC  = $(filter-out $(MAIN_SRC) $(CLUSTER_UNUSED),$(wildcard src/*/*.c))
GEN_SRC  = $(BUILD)/scene.tab.c $(BUILD)/scene.lex.c
LIB_OBJ  = $(LIB_SRC:src/%.c=$(BUILD)/obj/%.o) $(GEN_SRC:.c=.o)
UNIT_SRC = $(wildcard tests/unit/t_*.c)
UNIT_BIN = $(UNIT_SRC:tests/unit/%.c=$(BUILD)/tests/%)
TOOL_SRC = $(wildcard tests/tools/*.c)
TOOL_BIN = $(TOOL_SRC:tests/tools/%.c=$(BUILD)/tools/%)

all: cscene

ifeq ($(BUILD),build)
# replaced by rename, so a render still running the old binary is no obstacle
cscene: $(BUILD)/cscene
	cp $< $@.tmp && mv -f $@.tmp $@
endif

$(BUILD)/cscene: $(BUILD)/obj/cli/main.o $(BUILD)/libcscene.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(BUILD)/libcscene.a: $(LIB_OBJ)
	rm -f $@
	ar rcs $@ $^

# a grouped target (GNU make 4.3): bison runs once for both files
$(BUILD)/scene.tab.c $(BUILD)/scene.tab.h &: grammar/scene.y
	@mkdir -p $(BUILD)
	$(BISON) -Wall -Werror --header=$(BUILD)/scene.tab.h -o $(BUILD)/scene.tab.c grammar/scene.y
$(BUILD)/scene.lex.c $(BUILD)/scene.lex.h &: grammar/scene.l $(BUILD)/scene.tab.h
	$(FLEX) --header-file=$(BUILD)/scene.lex.h -o $(BUILD)/scene.lex.c grammar/scene.l

# Generated code is not held to the house warnings.
$(GEN_SRC:.c=.o): %.o: %.c
	$(CC) $(CPPFLAGS) -std=c11 $(CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/obj/%.o: src/%.c | $(BUILD)/scene.tab.h $(BUILD)/scene.lex.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(PKG_CFLAGS) $(WARN) $(CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/tests/%: tests/unit/%.c $(BUILD)/libcscene.a
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(PKG_CFLAGS) -Itests/unit $(WARN) -Wno-missing-prototypes $(CFLAGS) -o $@ $< $(BUILD)/libcscene.a -lcmocka $(LDLIBS)

$(BUILD)/tools/%: tests/tools/%.c $(BUILD)/libcscene.a
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(PKG_CFLAGS) $(WARN) $(CFLAGS) -o $@ $< $(BUILD)/libcscene.a $(LDLIBS)

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)

# bench/lighttrace is also the tests' check of the reference it computes.
test-programs: $(BUILD)/cscene $(UNIT_BIN) $(TOOL_BIN) $(BUILD)/bench/lighttrace

# The whole suite, quick.
test: test-programs
	tests/run --build $(BUILD)

# The README's test command and CI's: the suite, then the same suite under
# the sanitizers (after, not beside it: both use the two cores).  The
# sanitizer and clang builds run beside the plain suite, in the time that
# its POV-Ray renders and signal tests leave a core idle.
check: test asan-programs check-clang
	$(MAKE) --no-print-directory test-asan

# The program built by clang with the house warnings as errors: the second
# compiler catches what gcc lets through (-Wdouble-promotion above all).
# clang's warnings come from its front end, so -O0 finds the same ones in
# half the CPU time (27 s against 48 s).
check-clang:
	$(MAKE) --no-print-directory BUILD=build-clang CC=clang CFLAGS="-O0 -Werror" build-clang/cscene

# The same suite under AddressSanitizer and UndefinedBehaviorSanitizer.
SAN = -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
SAN_MAKE = $(MAKE) --no-print-directory BUILD=build-asan CFLAGS="-O1 -g $(SAN)" LDFLAGS="$(SAN)"
asan-programs:
	$(SAN_MAKE) test-programs
test-asan:
	TEST_SANITIZED=1 $(SAN_MAKE) test

check-heavy: test-programs
	tests/run --build $(BUILD) --heavy

BENCH_SRC = $(wildcard bench/*.c)
BENCH_BIN = $(BENCH_SRC:bench/%.c=$(BUILD)/bench/%)
$(BUILD)/bench/%: bench/%.c $(BUILD)/libcscene.a
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(PKG_CFLAGS) $(WARN) -Wno-missing-prototypes $(CFLAGS) -o $@ $< $(BUILD)/libcscene.a $(BENCH_LIBS_$*) $(LDLIBS)
BENCH_LIBS_bvh_bench = -lembree3
bench: $(BENCH_BIN) $(BUILD)/cscene
	bench/run --build $(BUILD)

# mandoc's lint, and cscene.5 against the parameters cscene accepts
lint-man: $(BUILD)/cscene
	mandoc -Tlint -Wwarning man/*.[157]
	CSCENE=$(CURDIR)/$(BUILD)/cscene sh tests/cli/man_params.sh

install: $(BUILD)/cscene
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5 \
	    $(DESTDIR)$(MANDIR)/man7 $(DESTDIR)$(DATADIR)
	install -m 755 $(BUILD)/cscene $(DESTDIR)$(BINDIR)/cscene
	for f in man/*.1; do install -m 644 $$f $(DESTDIR)$(MANDIR)/man1/; done
	for f in man/*.5; do [ -e $$f ] && install -m 644 $$f $(DESTDIR)$(MANDIR)/man5/; done; true
	for f in man/*.7; do [ -e $$f ] && install -m 644 $$f $(DESTDIR)$(MANDIR)/man7/; done; true
	for f in stdlib/*; do install -m 644 $$f $(DESTDIR)$(DATADIR)/; done

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/cscene $(DESTDIR)$(MANDIR)/man1/cscene.1 \
	    $(DESTDIR)$(MANDIR)/man5/cscene.5 $(DESTDIR)$(MANDIR)/man7/cscene-stdlib.7
	rm -rf $(DESTDIR)$(DATADIR)

clean:
	rm -rf build build-asan build-clang cscene

.PHONY: all test check test-asan asan-programs check-clang check-heavy test-programs bench lint-man install uninstall clean

# The libFuzzer harness of tests/fuzz (clang; tests/fuzz/README runs it).
FUZZ_SAN = -fsanitize=address,undefined -fno-sanitize-recover=all
fuzz:
	$(MAKE) BUILD=build-fuzz CC=clang WARN=-std=c11 CFLAGS="-g -O1 -fsanitize=fuzzer-no-link $(FUZZ_SAN)" build-fuzz/libcscene.a
	for h in fuzz_eval fuzz_render; do \
	    clang $(CPPFLAGS) -g -O1 -fsanitize=fuzzer $(FUZZ_SAN) -o build-fuzz/$$h \
	        tests/fuzz/$$h.c build-fuzz/libcscene.a $(LDLIBS) || exit 1; done
.PHONY: fuzz

# The example scenes of scenes/ as gallery/index.html and gallery/contact.png,
# each beside POV-Ray's render of its export (scenes/gallery): QUALITY=draft
# by default, QUALITY=high for the real thing.
QUALITY ?= draft
gallery: $(BUILD)/cscene
	CSCENE=$(BUILD)/cscene scenes/gallery -q $(QUALITY) gallery
.PHONY: gallery
