# dessin — build, test, install, benchmark.
# Sources are picked up by folder: src/base (shared helpers), src/geom (the geometry kernel,
# no Lisp), src/lisp (the interpreter), src/bind (Lisp builtins over the kernel), src/view (the
# live viewer's server; its page, src/view/page, is embedded by the generator
# src/view/tool/embed.c), src/main.c.

CC      ?= cc
OPT     ?= -O2
CFLAGS  ?= $(OPT) -g
override CFLAGS  += -std=c11 -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Isrc
override LDLIBS  += -lm
PREFIX  ?= /usr/local
BUILD   ?= build

BASE_SRC := $(wildcard src/base/*.c)
GEOM_SRC := $(wildcard src/geom/*.c)
LISP_SRC := $(wildcard src/lisp/*.c)
BIND_SRC := $(wildcard src/bind/*.c)
VIEW_SRC := $(wildcard src/view/*.c)
VIEW_PAGE := $(sort $(wildcard src/view/page/*))
LIB_SRC  := $(BASE_SRC) $(GEOM_SRC) $(LISP_SRC) $(BIND_SRC) $(VIEW_SRC)
LIB_OBJ  := $(LIB_SRC:src/%.c=$(BUILD)/%.o) $(BUILD)/view/assets.o
KERNEL_OBJ := $(filter $(BUILD)/base/% $(BUILD)/geom/%,$(LIB_OBJ))
LISP_CORE_OBJ := $(filter $(BUILD)/base/% $(BUILD)/geom/% $(BUILD)/lisp/%,$(LIB_OBJ))

UNIT_SRC := $(wildcard tests/unit/test_*.c)
UNIT_BIN := $(UNIT_SRC:tests/unit/%.c=$(BUILD)/tests/%)
BENCH_SRC := $(wildcard tests/bench/bench_*.c)
BENCH_BIN := $(BENCH_SRC:tests/bench/%.c=$(BUILD)/bench/%)

# The library folder the binary looks in first; `make install` bakes in the installed one.
LISPDIR ?= $(CURDIR)/lisp

.PHONY: all test sanitize stress install bench clean fuzz

all: dessin

dessin: $(LIB_OBJ) $(BUILD)/main.o
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(BUILD)/main.o: src/main.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -DDESSIN_LISPDIR='"$(LISPDIR)"' -MMD -MP -c -o $@ $<

$(BUILD)/%.o: src/%.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -MMD -MP -c -o $@ $<

# The page's files become a C table at build time.
$(BUILD)/view/embed: src/view/tool/embed.c
	@mkdir -p $(dir $@)
	$(CC) -O1 -std=c11 -Wall -Wextra -o $@ $<

$(BUILD)/view/assets.c: $(BUILD)/view/embed $(VIEW_PAGE)
	$(BUILD)/view/embed $(VIEW_PAGE) > $@.tmp && mv $@.tmp $@

$(BUILD)/view/assets.o: $(BUILD)/view/assets.c src/view/assets.h
	$(CC) $(CFLAGS) -c -o $@ $<

# Unit tests named test_geom_* link the kernel alone (proof it needs no interpreter);
# test_lisp_* link the Lisp core without the builtin layer (src/bind, src/view) and start it
# with lisp_start; the others link the whole program but main.
$(BUILD)/tests/test_geom_%: tests/unit/test_geom_%.c $(KERNEL_OBJ)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests/unit -o $@ $^ $(LDLIBS)

$(BUILD)/tests/test_lisp_%: tests/unit/test_lisp_%.c $(LISP_CORE_OBJ)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests/unit -o $@ $^ $(LDLIBS)

$(BUILD)/tests/%: tests/unit/%.c $(LIB_OBJ)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests/unit -o $@ $^ $(LDLIBS)

$(BUILD)/bench/bench_geom_%: tests/bench/bench_geom_%.c $(KERNEL_OBJ)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests/unit -o $@ $^ $(LDLIBS)

$(BUILD)/bench/%: tests/bench/%.c $(LIB_OBJ)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests/unit -o $@ $^ $(LDLIBS)

test: dessin $(UNIT_BIN)
	@sh tests/run.sh ./dessin $(BUILD)/tests

# The whole suite under AddressSanitizer and UBSan, in its own build folder.
sanitize:
	$(MAKE) BUILD=build-san OPT=-O1 \
	  CFLAGS="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
	  LDFLAGS="-fsanitize=address,undefined" DESSIN_BIN=./dessin-san dessin-san-test

dessin-san-test: $(LIB_OBJ) $(BUILD)/main.o $(UNIT_BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o dessin-san $(LIB_OBJ) $(BUILD)/main.o $(LDLIBS)
	@ASAN_OPTIONS=detect_leaks=0 sh tests/run.sh ./dessin-san $(BUILD)/tests

# The whole suite with a collection at every allocation.
stress:
	$(MAKE) BUILD=build-stress CFLAGS="-O1 -g -DSTRESS_GC" dessin-stress-test

dessin-stress-test: $(LIB_OBJ) $(BUILD)/main.o $(UNIT_BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o dessin-stress $(LIB_OBJ) $(BUILD)/main.o $(LDLIBS)
	@sh tests/run.sh ./dessin-stress $(BUILD)/tests

# libFuzzer targets (Debian's clang): build/fuzz/fuzz-eval (reader and evaluator),
# fuzz-files (the OFF and OBJ parsers), fuzz-geom (sequences of geometry calls), fuzz-http
# (the viewer's HTTP request parser).
# Run one, e.g.: build-fuzz/fuzz-eval -max_total_time=300 CORPUS_DIR tests/conformance
FUZZ_SRC := $(wildcard tests/fuzz/fuzz_*.c)
FUZZ_CC  ?= clang
fuzz:
	@command -v $(FUZZ_CC) >/dev/null 2>&1 || { echo "make fuzz: $(FUZZ_CC) is missing (apt-get install -y clang libclang-rt-14-dev)"; exit 1; }
	$(MAKE) BUILD=build-fuzz CC=$(FUZZ_CC) \
	  CFLAGS="-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -DFUZZ_BUILD" \
	  $(FUZZ_SRC:tests/fuzz/fuzz_%.c=build-fuzz/fuzz-%)

build-fuzz/fuzz-files: tests/fuzz/fuzz_files.c $(KERNEL_OBJ)
	$(CC) $(CFLAGS) -fsanitize=fuzzer -Itests/fuzz -o $@ $^ $(LDLIBS)

build-fuzz/fuzz-http: tests/fuzz/fuzz_http.c $(BUILD)/view/http.o
	$(CC) $(CFLAGS) -fsanitize=fuzzer -o $@ $^ $(LDLIBS)

build-fuzz/fuzz-%: tests/fuzz/fuzz_%.c tests/fuzz/harness.h $(LIB_OBJ)
	$(CC) $(CFLAGS) -fsanitize=fuzzer -Itests/fuzz -o $@ $< $(LIB_OBJ) $(LDLIBS)

bench: dessin $(BENCH_BIN)
	@sh tests/bench/run.sh ./dessin $(BUILD)/bench

install:
	$(MAKE) LISPDIR=$(PREFIX)/share/dessin/lisp BUILD=build-install dessin-install

dessin-install: $(LIB_OBJ) $(BUILD)/main.o
	$(CC) $(CFLAGS) $(LDFLAGS) -o $(BUILD)/dessin $^ $(LDLIBS)
	mkdir -p $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/dessin/lisp
	cp $(BUILD)/dessin $(DESTDIR)$(PREFIX)/bin/dessin
	cp lisp/*.lisp $(DESTDIR)$(PREFIX)/share/dessin/lisp/

clean:
	rm -rf build build-san build-stress build-install build-fuzz dessin dessin-san dessin-stress

-include $(LIB_OBJ:.o=.d) $(BUILD)/main.d
