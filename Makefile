# vbi: exact vehicle-bridge interaction toolkit.
#
#   make          build build/vbi and build/libvbi.a
#   make demo     the main job on the built-in paper baseline
#   make test     the whole test suite (ends with "N passed, N failed")
#   make test-asan  the same suite under AddressSanitizer + UBSan
#   make bench    benchmarks (reports, not tests)
#   make tables   regenerate tables/ from the exact solution
#   make install PREFIX=/usr/local
#
# demo, test, test-asan and bench run scripts/deps first: it installs the
# Debian packages the toolkit needs and is quick when they are present.

BUILD   ?= build
SAN     ?=
PREFIX  ?= /usr/local
CC      ?= cc
PKGS    := gsl fftw3

CFLAGS_BASE := -std=c11 -Wall -Wextra -Werror -O2 -D_DEFAULT_SOURCE -Iinclude
ifeq ($(SAN),1)
CFLAGS_BASE += -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g
LDSAN := -fsanitize=address,undefined
endif
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS))
PKG_LIBS   = $(shell pkg-config --libs $(PKGS))
ALL_CFLAGS = $(CFLAGS_BASE) -fopenmp $(PKG_CFLAGS) $(CFLAGS)
ALL_LIBS   = $(PKG_LIBS) -lm -fopenmp $(LDSAN)

MODULES  := common roots analytic ode fft study
LIB_SRC  := $(filter-out %/test.c,$(foreach m,$(MODULES),$(wildcard src/$(m)/*.c)))
CLI_SRC  := $(wildcard src/cli/*.c)
TEST_MOD := $(foreach m,$(MODULES),$(if $(wildcard src/$(m)/test.c),$(m)))
TEST_EXTRA := $(filter-out tests/harness.c,$(wildcard tests/*.c))
HDRS     := $(wildcard include/*.h include/vbi/*.h src/*/*.h tests/*.h)

LIB_OBJ  := $(LIB_SRC:%.c=$(BUILD)/obj/%.o)
CLI_OBJ  := $(CLI_SRC:%.c=$(BUILD)/obj/%.o)
HARNESS  := $(BUILD)/obj/tests/harness.o
TEST_BIN := $(TEST_MOD:%=$(BUILD)/test-%) $(TEST_EXTRA:tests/%.c=$(BUILD)/test-%)
BENCH_BIN := $(patsubst bench/%.c,$(BUILD)/bench-%,$(wildcard bench/*.c))

.SECONDARY:
.PHONY: all deps demo test check test-asan bench install clean tables
all: $(BUILD)/vbi $(BUILD)/libvbi.a

$(BUILD)/obj/%.o: %.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -c $< -o $@

# The grid kernel is the hot loop: -O3 lets GCC vectorise it.
$(BUILD)/obj/src/analytic/series.o: CFLAGS += -O3

$(BUILD)/libvbi.a: $(LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(BUILD)/vbi: $(CLI_OBJ) $(BUILD)/libvbi.a
	$(CC) $(ALL_CFLAGS) -o $@ $(CLI_OBJ) $(BUILD)/libvbi.a $(ALL_LIBS)

$(BUILD)/test-%: $(BUILD)/obj/src/%/test.o $(HARNESS) $(BUILD)/libvbi.a
	$(CC) $(ALL_CFLAGS) -o $@ $< $(HARNESS) $(BUILD)/libvbi.a $(ALL_LIBS)

$(BUILD)/test-%: $(BUILD)/obj/tests/%.o $(HARNESS) $(BUILD)/libvbi.a
	$(CC) $(ALL_CFLAGS) -o $@ $< $(HARNESS) $(BUILD)/libvbi.a $(ALL_LIBS)

$(BUILD)/bench-%: $(BUILD)/obj/bench/%.o $(BUILD)/libvbi.a
	$(CC) $(ALL_CFLAGS) -o $@ $< $(BUILD)/libvbi.a $(ALL_LIBS)

deps:
	@scripts/deps

demo: deps
	@$(MAKE) --no-print-directory all
	@scripts/demo $(BUILD)/vbi

test: deps
	@$(MAKE) --no-print-directory check

check: all $(TEST_BIN)
	@VBI=$(BUILD)/vbi BUILD=$(BUILD) SAN="$(SAN)" SANFLAGS="$(LDSAN)" tests/run $(TEST_BIN)

test-asan: deps
	@$(MAKE) --no-print-directory BUILD=build/asan SAN=1 check

# Regenerates the committed benchmark tables (the tests compare them).
tables: deps
	@$(MAKE) --no-print-directory all
	$(BUILD)/vbi tables -o tables

bench: deps
	@$(MAKE) --no-print-directory $(BENCH_BIN) all
	@for b in $(BENCH_BIN); do $$b || exit 1; done

VERSION := $(shell sed -n 's/^\#define VBI_VERSION "\(.*\)"/\1/p' include/vbi/common.h)

# make install PREFIX=/usr/local [DESTDIR=...]: the library, headers, CLI,
# man page and pkg-config file.
install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/lib/pkgconfig \
	  $(DESTDIR)$(PREFIX)/include/vbi $(DESTDIR)$(PREFIX)/share/man/man1
	install -m 755 $(BUILD)/vbi $(DESTDIR)$(PREFIX)/bin/vbi
	install -m 644 $(BUILD)/libvbi.a $(DESTDIR)$(PREFIX)/lib/libvbi.a
	install -m 644 include/vbi.h $(DESTDIR)$(PREFIX)/include/vbi.h
	install -m 644 include/vbi/*.h $(DESTDIR)$(PREFIX)/include/vbi/
	install -m 644 docs/vbi.1 $(DESTDIR)$(PREFIX)/share/man/man1/vbi.1
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(VERSION)|' vbi.pc.in \
	  > $(DESTDIR)$(PREFIX)/lib/pkgconfig/vbi.pc

clean:
	rm -rf build
