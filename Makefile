# whisker toolkit - plain Makefile.
#   make            library (static, shared, pkg-config) and programs
#   make check      every test; ends with "N passed, N failed"
#   make check SANITIZE=1   the same under ASan + UBSan (separate build dir)
#   make check-valgrind     the CLI tests of the input paths under valgrind
#   make deps       Debian packages the build and tests need (deps-bench: peers)
#   make demo       the main job on the shipped data
#   make bench      benchmarks;  make figures  the README's figures (gnuplot)
#   make fuzz       libFuzzer on every input path (FUZZ_SECONDS=60 each)
#   make coverage   the ring-down fit's coverage study (tests/stat; 2000 records a corner, minutes)
#   make protocols  release detection over the seeded bench protocols (tests/stat)
#   make install PREFIX=...;  make uninstall;  make clean
#   make V=1        print the full commands (default: "CC src/lib/model.c")

PREFIX  ?= /usr/local
DESTDIR ?=
CC      ?= cc
SANITIZE ?=

VERSION := 0.1.0
ifeq ($(SANITIZE),1)
B       := build-san
SANFLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
OPT     := -O1 -g
else
B       := build
SANFLAGS :=
OPT     := -O2 -g
endif

NLOPT_CFLAGS := $(shell pkg-config --cflags nlopt 2>/dev/null)
NLOPT_LIBS   := $(shell pkg-config --libs nlopt 2>/dev/null || echo -lnlopt)
FFTW_CFLAGS := $(shell pkg-config --cflags fftw3 2>/dev/null)
FFTW_LIBS   := $(shell pkg-config --libs fftw3 2>/dev/null || echo -lfftw3)
SUNDIALS_LIBS := -lsundials_cvode -lsundials_nvecserial -lsundials_sunmatrixdense -lsundials_sunlinsoldense

CFLAGS  ?= $(OPT)
CFLAGS  += -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Wall -Wextra -Wshadow -Wno-unused-parameter -fPIC $(SANFLAGS)
CPPFLAGS += -Iinclude -Isrc/lib -I$(B)/gen $(NLOPT_CFLAGS) $(FFTW_CFLAGS) -DWHISKER_DATADIR='"$(PREFIX)/share/whisker"'
LDFLAGS += $(SANFLAGS)
# programs record only the shared libraries they use (SUNDIALS: whisker-sim)
PROG_LDFLAGS := -Wl,--as-needed
LIBS    := -lcsv -ludunits2 $(NLOPT_LIBS) $(FFTW_LIBS) $(SUNDIALS_LIBS) -lpthread -lm

LIB_SRC := $(sort $(wildcard src/lib/*.c))
LIB_OBJ := $(LIB_SRC:src/lib/%.c=$(B)/obj/lib/%.o)
CLI_SRC := $(filter-out src/cli/whisker-%.c,$(wildcard src/cli/*.c))
CLI_COMMON := $(CLI_SRC:src/cli/%.c=$(B)/obj/cli/%.o)
PROGS   := $(patsubst src/cli/%.c,%,$(wildcard src/cli/whisker-*.c))
BINS    := $(PROGS:%=$(B)/bin/%)
TEST_SRC := $(sort $(wildcard tests/unit/test_*.c))
TESTS   := $(TEST_SRC:tests/unit/%.c=$(B)/tests/%)
MANS    := $(wildcard man/*.[137])

# quiet build: one "CC file" line per step; V=1 prints the full commands
V ?= 0
ifeq ($(V),1)
say :=
else ifneq ($(findstring s,$(firstword -$(MAKEFLAGS))),)
say :=
else
say = @printf '  %-6s %s\n' '$(1)' '$(2)';
endif

.SECONDARY:
.PHONY: all check check-valgrind deps deps-bench demo bench install uninstall clean lint figures fuzz coverage protocols
all: $(B)/libwhisker.a $(B)/libwhisker.so $(B)/whisker.pc $(BINS)

$(B)/obj/lib/%.o: src/lib/%.c include/whisker.h $(wildcard include/*.h src/lib/*.h)
	@mkdir -p $(@D)
	$(call say,CC,$<)$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<
# the presets come from the shipped data/modules.csv (single source)
$(B)/gen/presets.inc: data/modules.csv tools/gen-presets.awk
	@mkdir -p $(@D)
	$(call say,GEN,$@)awk -f tools/gen-presets.awk data/modules.csv > $@.tmp && mv $@.tmp $@
$(B)/obj/lib/params.o: $(B)/gen/presets.inc
$(B)/obj/cli/%.o: src/cli/%.c include/whisker.h $(wildcard src/cli/*.h)
	@mkdir -p $(@D)
	$(call say,CC,$<)$(CC) $(CPPFLAGS) -Isrc/cli $(CFLAGS) -c -o $@ $<
$(B)/libwhisker.a: $(LIB_OBJ)
	@rm -f $@
	$(call say,AR,$@)ar rcs $@ $^
$(B)/libwhisker.so: $(LIB_OBJ)
	$(call say,LD,$@)$(CC) -shared -Wl,-soname,libwhisker.so.0 $(LDFLAGS) -o $@ $^ $(LIBS)
# PREFIX is compiled in (the materials library's directory) and written into
# whisker.pc: a changed PREFIX rebuilds what depends on it (materials.o,
# then the library and the programs that link it, and whisker.pc) and
# nothing else.  The stamp $(B)/prefix holds the PREFIX of the build; it is
# out of date only when it differs from the PREFIX of this run, so that
# "make -q" is 0 when everything is up to date.
$(B)/prefix: $(if $(filter-out $(file <$(B)/prefix),$(PREFIX))$(filter-out $(PREFIX),$(file <$(B)/prefix)),FORCE)
	@mkdir -p $(@D)
	@echo '$(PREFIX)' > $@
$(B)/obj/lib/materials.o: $(B)/prefix
.PHONY: FORCE
FORCE:
$(B)/whisker.pc: whisker.pc.in Makefile $(B)/prefix
	@mkdir -p $(@D)
	$(call say,GEN,$@)sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@VERSION@|$(VERSION)|g' whisker.pc.in > $@
$(B)/bin/%: $(B)/obj/cli/%.o $(CLI_COMMON) $(B)/libwhisker.a
	@mkdir -p $(@D)
	$(call say,LD,$@)$(CC) $(LDFLAGS) $(PROG_LDFLAGS) -o $@ $< $(CLI_COMMON) $(B)/libwhisker.a $(LIBS)
$(B)/tests/%: tests/unit/%.c tests/unit/tap.h $(B)/libwhisker.a $(wildcard include/*.h) $(wildcard tests/gen/*.h) $(wildcard tests/stat/*.h) $(wildcard src/cli/*.h)
	@mkdir -p $(@D)
	$(call say,CC,$<)$(CC) $(CPPFLAGS) $(CFLAGS) $(LDFLAGS) -o $@ $< $(B)/libwhisker.a $(LIBS) $(SUNDIALS_LIBS)

BENCH_SRC := $(wildcard bench/bench_*.c)
BENCHES := $(BENCH_SRC:bench/%.c=$(B)/bench/%)
$(B)/bench/%: bench/%.c $(B)/libwhisker.a
	@mkdir -p $(@D)
	$(call say,CC,$<)$(CC) $(CPPFLAGS) $(CFLAGS) $(LDFLAGS) -o $@ $< $(B)/libwhisker.a $(LIBS)
# seeded generator of the synthetic logs (closed forms, no libwhisker)
$(B)/bin/whisker-gen: tests/gen/whisker-gen.c $(wildcard tests/gen/*.h)
	@mkdir -p $(@D)
	$(call say,CC,$<)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< -lm

check: all $(TESTS) $(B)/bin/whisker-gen
	@sh tests/run.sh $(B)

# The CLI tests of every input path, -o and the streams, with each program
# under valgrind (memcheck, full leak check: tests/cli/lib.sh; CI:
# .ci/run).  A subset, as valgrind runs the programs some 30 times slower:
# test_inputs runs every program over the bad inputs of each input path,
# test_output the -o, signal and fault paths, test_stream a failure after
# rows went out, test_domains the refused values; the other tests repeat
# these code paths with numerical checks and would take half an hour more
# (test_sweep alone: 48 s plain).
VALGRIND_TESTS ?= tests/cli/test_inputs.sh tests/cli/test_output.sh \
	tests/cli/test_stream.sh tests/cli/test_domains.sh
check-valgrind: all $(B)/bin/whisker-gen
	@WHISKER_VALGRIND=1 sh tests/run.sh $(B) $(VALGRIND_TESTS)

# the full coverage study of the ring-down fit's 95 % intervals (2000
# records a corner: about 7 minutes; the fast part runs in make check)
$(B)/stat/rd_coverage: tests/stat/rd_coverage.c tests/stat/rd_coverage.h $(B)/libwhisker.a $(wildcard tests/gen/*.h)
	@mkdir -p $(@D)
	$(call say,CC,$<)$(CC) $(CPPFLAGS) $(CFLAGS) $(LDFLAGS) -o $@ $< $(B)/libwhisker.a $(LIBS)
coverage: $(B)/stat/rd_coverage
	nice -n 10 $(B)/stat/rd_coverage
# release detection over the seeded bench protocols at 10, 20, 40 dB
$(B)/stat/rd_protocols: tests/stat/rd_protocols.c tests/stat/rd_protocols.h $(B)/libwhisker.a $(wildcard tests/gen/*.h)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(LDFLAGS) -o $@ $< $(B)/libwhisker.a $(LIBS)
protocols: $(B)/stat/rd_protocols
	nice -n 10 $(B)/stat/rd_protocols

lint:
	mandoc -Tlint -W warning $(MANS)

# Debian packages, installed only when missing (root or sudo).
DEB_PKGS := build-essential pkg-config libnlopt-dev libsundials-dev libfftw3-dev libcsv-dev \
	libudunits2-dev mandoc parallel gnuplot-nox clang valgrind
BENCH_PKGS := python3-numpy python3-scipy python3-pandas time
deps:
	@sh tools/deps.sh $(DEB_PKGS)
deps-bench:
	@sh tools/deps.sh $(BENCH_PKGS)

demo: all
	@sh examples/demo.sh $(B)/bin

bench: all $(BENCHES) $(B)/bin/whisker-gen deps-bench
	@sh bench/run.sh $(B)

# libFuzzer, one harness per input path (tests/fuzz/fuzz_*.c, clang): the
# CSV and log readers and the number parser (csv), option values and units
# of every dimension through the programs' frame (options), the materials
# library (materials), whisker-calib's record, bench, tow, apply stream and
# report inputs (calib), sim's force and flow records (sim), batch column
# mapping and row checks (design), whisker-fit's impulse, scale, module and
# n paths end to end (fit) and the csv, tsv and json writers (writer).
# make fuzz FUZZ_SECONDS=600 runs each that long; FUZZERS=fuzz_sim runs one.
# Crashes land in build-fuzz/ as crash-*.  ASan's quarantine of freed
# blocks (256 MB by default) made fuzz_options, which allocates much per
# input (udunits parses every line as a quantity of 21 dimensions), grow to
# 560 MB while a plain build replaying its corpus stays at 3.3 MB: 64 MB
# keeps use-after-free detection within an input at a third of the RSS
# (182 MB).
FUZZ_SECONDS ?= 60
FUZZERS ?= $(patsubst tests/fuzz/%.c,%,$(wildcard tests/fuzz/fuzz_*.c))
FUZZ_CC := clang -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -O1 -g
fuzz: $(B)/gen/presets.inc
	@mkdir -p build-fuzz/obj build-fuzz/obj-cli
	@for f in $(LIB_SRC); do $(FUZZ_CC) -fsanitize=fuzzer-no-link,address,undefined \
		-Iinclude -Isrc/lib -I$(B)/gen -c $$f -o build-fuzz/obj/$$(basename $$f .c).o || exit 1; done
	@for f in $(CLI_SRC); do $(FUZZ_CC) -fsanitize=fuzzer-no-link,address,undefined \
		-Iinclude -Isrc/lib -Isrc/cli -c $$f -o build-fuzz/obj-cli/$$(basename $$f .c).o || exit 1; done
	@for h in $(FUZZERS); do \
		cli=; case $$h in fuzz_options|fuzz_fit|fuzz_calib) cli="build-fuzz/obj-cli/*.o" ;; esac; \
		echo "clang ... tests/fuzz/$$h.c -o build-fuzz/$$h"; \
		$(FUZZ_CC) -fsanitize=fuzzer,address,undefined -Iinclude -Isrc/cli tests/fuzz/$$h.c \
			build-fuzz/obj/*.o $$cli $(LIBS) -o build-fuzz/$$h || exit 1; \
		mkdir -p build-fuzz/corpus-$$h; \
		case $$h in \
		fuzz_csv) cp tests/bad/*.csv tests/data/*.csv build-fuzz/corpus-$$h/ ;; \
		fuzz_materials) cp data/materials.csv tests/bad/*.csv build-fuzz/corpus-$$h/ ;; \
		fuzz_calib) d=build-fuzz/corpus-$$h; \
			build/bin/whisker-calib tow --preset EF10 --bench data/bench-ef10.csv data/tow-ef10.csv \
				>build-fuzz/cal.csv 2>/dev/null; \
			build/bin/whisker-calib tow --preset EF10 --format json --bench data/bench-ef10.csv \
				data/tow-ef10.csv >build-fuzz/cal.json 2>/dev/null; \
			{ printf '\000'; cat build-fuzz/cal.csv; } >$$d/cal.csv; { printf '\000'; cat build-fuzz/cal.json; } >$$d/cal.json; \
			{ printf '\001'; cat data/bench-ef10.csv; } >$$d/bench; { printf '\002'; cat data/tow-ef10.csv; } >$$d/tow; \
			{ printf '\002'; cat data/tow-ef10.csv; printf '\f'; cat data/bench-ef10.csv; } >$$d/tow-bench; \
			{ printf '\002'; awk 'NR < 6 || NR % 40 == 0' data/tow-raw-ef10.csv; } >$$d/tow-raw; \
			{ printf '\003'; cat build-fuzz/cal.csv; printf '\f'; head -n 60 data/stream-ef10.csv; } >$$d/apply; \
			{ printf '\023'; cat build-fuzz/cal.csv; printf '\f'; head -n 60 data/stream-ef10.csv; } >$$d/apply-lp; \
			{ printf '\004'; cat build-fuzz/cal.csv; printf '\f'; head -n 60 data/still-ef10.csv; } >$$d/report; \
			for f in tests/bad/*.csv; do { printf '\001'; cat $$f; } >$$d/bad-$$(basename $$f); done ;; \
		fuzz_design) cp examples/designs.csv tests/bad/design/*.csv build-fuzz/corpus-$$h/; \
			printf 'preset,length[mm],u_modulus[kPa],medium\nEF10,170,1,water\nMM30,150,2,air\n' \
				>build-fuzz/corpus-$$h/u.csv ;; \
		fuzz_fit) d=build-fuzz/corpus-$$h; \
			{ printf '\014'; head -n 80 data/impulse-ef10.csv; } >$$d/impulse; \
			{ printf '\005'; cat data/scale-ef10.csv; } >$$d/scale; \
			{ printf '\016'; cat data/scale-ef10.csv; printf '\f'; head -n 80 data/impulse-ef10.csv; } >$$d/module; \
			{ printf '\003'; cat data/table1.csv; } >$$d/n; \
			for f in tests/bad/fit/*.csv; do case $$f in *impulse-*) b='\014' ;; *scale-*) b='\005' ;; *) b='\003' ;; esac; \
				{ printf "$$b"; head -c 4000 $$f; } >$$d/$$(basename $$f); done ;; \
		fuzz_writer) d=build-fuzz/corpus-$$h; \
			printf '\006\000\000name\000\000t[s]\000\001 5.\000\000a,"b"\n\000\003\000\001x\000\000\377\376' >$$d/a; \
			printf '\005\021\000k\000\000caf\303\251\000\001.5\000\002\000\000\000\000\000\000\360\077' >$$d/b; \
			printf '\004\003\000a\000\000b\000\000\t tab\r\000\001-1e-5' >$$d/c ;; \
		fuzz_sim) for f in tests/bad/sim/*.csv; do { printf '\000'; head -c 3000 $$f; } \
				>build-fuzz/corpus-$$h/F-$$(basename $$f); { printf '\001'; head -c 3000 $$f; } \
				>build-fuzz/corpus-$$h/U-$$(basename $$f); done; \
			{ printf '\001'; head -20 data/flow-cylinder.csv; } >build-fuzz/corpus-$$h/flow.csv ;; \
		fuzz_options) printf 'Alength=0.1:0.3:5\nDlog:1e5:1e7:3\n' >build-fuzz/corpus-$$h/a; \
			printf 'D3/8\nE4\nF6\n\200170mm\n\2013psi\n\20212Hz\n\20315deg\n' >build-fuzz/corpus-$$h/b ;; \
		esac; \
	done
	@for h in $(FUZZERS); do \
		echo "== $$h, $(FUZZ_SECONDS) s"; \
		(cd build-fuzz && ASAN_OPTIONS=$${ASAN_OPTIONS:-quarantine_size_mb=64} \
			./$$h -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -close_fd_mask=2 \
			-print_final_stats=1 corpus-$$h) || exit 1; \
	done

# The README's figures (tools/figures.sh: the paper's Table I and Figs 5-7,
# the fits, a design map, a flow response; data tables NAME.dat, NAME.png,
# NAME.svg; needs gnuplot), then the programs' own --plot pictures of the
# shipped (synthetic) logs.  Committed copies: examples/figures/.
figures: all $(B)/bin/whisker-gen
	@sh tools/figures.sh $(B)/bin $(B)/figures
	$(B)/bin/whisker-fit scale --preset EF10 --plot $(B)/figures/scale-ef10.svg -o /dev/null data/scale-ef10.csv
	$(B)/bin/whisker-fit impulse --preset EF10 --medium water --plot $(B)/figures/impulse-ef10.svg -o /dev/null data/impulse-ef10.csv
	$(B)/bin/whisker-fit module --preset EF10 --medium water --scale data/scale-ef10.csv \
		--impulse data/impulse-ef10.csv --plot $(B)/figures/module-ef10.png -o /dev/null
	$(B)/bin/whisker-calib bench --preset EF10 --plot $(B)/figures/bench-ef10.svg -o /dev/null data/bench-ef10.csv
	$(B)/bin/whisker-calib tow --preset EF10 --bench data/bench-ef10.csv --plot $(B)/figures/tow-ef10.svg -o /dev/null data/tow-ef10.csv
	@echo "figures in $(B)/figures/"

install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/lib/pkgconfig \
		$(DESTDIR)$(PREFIX)/include $(DESTDIR)$(PREFIX)/share/man/man1 \
		$(DESTDIR)$(PREFIX)/share/man/man3 $(DESTDIR)$(PREFIX)/share/man/man7 \
		$(DESTDIR)$(PREFIX)/share/whisker
	install -m 755 $(BINS) $(DESTDIR)$(PREFIX)/bin
	install -m 644 $(B)/libwhisker.a $(DESTDIR)$(PREFIX)/lib
	install -m 755 $(B)/libwhisker.so $(DESTDIR)$(PREFIX)/lib/libwhisker.so.0
	ln -sf libwhisker.so.0 $(DESTDIR)$(PREFIX)/lib/libwhisker.so
	install -m 644 $(B)/whisker.pc $(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 644 include/whisker.h $(DESTDIR)$(PREFIX)/include
	for m in $(MANS); do s=$${m##*.}; install -m 644 $$m $(DESTDIR)$(PREFIX)/share/man/man$$s; done
	install -m 644 data/*.csv $(DESTDIR)$(PREFIX)/share/whisker

uninstall:
	rm -f $(PROGS:%=$(DESTDIR)$(PREFIX)/bin/%) \
		$(DESTDIR)$(PREFIX)/lib/libwhisker.a $(DESTDIR)$(PREFIX)/lib/libwhisker.so \
		$(DESTDIR)$(PREFIX)/lib/libwhisker.so.0 $(DESTDIR)$(PREFIX)/lib/pkgconfig/whisker.pc \
		$(DESTDIR)$(PREFIX)/include/whisker.h
	for m in $(MANS); do s=$${m##*.}; rm -f $(DESTDIR)$(PREFIX)/share/man/man$$s/$${m##*/}; done
	rm -rf $(DESTDIR)$(PREFIX)/share/whisker

clean:
	rm -rf build build-san build-fuzz
