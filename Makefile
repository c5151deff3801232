# eslam front door. `make` builds the CLI at build/eslam; `make help` lists targets.
BUILD     ?= build
BUILD_TYPE ?= Release
JOBS      ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

# Debian 12 packages for everything the build, the tests and the tools use.
APT_PACKAGES := build-essential cmake pkg-config git curl python3 python3-matplotlib \
  verilator yosys \
  libopencv-dev libeigen3-dev libceres-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  clang libclang-rt-14-dev llvm \
  device-tree-compiler tcl cvc5

RTL_PKG   := rtl/eslam_pkg.sv
RTL_FILES := $(RTL_PKG) $(filter-out $(RTL_PKG),$(sort $(wildcard rtl/*.sv rtl/*.v)))
RTL_TOPS  := $(basename $(notdir $(filter-out $(RTL_PKG),$(RTL_FILES))))
# The one design source list (compile order, package first) that yosys, the
# Vivado flow and the verilated top read; '#' comments.
RTL_LIST  := rtl/sources.f
RTL_LISTED = $(shell sed -e 's/\#.*//' $(RTL_LIST))

.PHONY: all configure build setup test demo test-asan fuzz lint formal formal-mutants gen bench sim-regress synth-estimate timing-estimate rtl-equiv bitstream power clean help

all: build

help:
	@echo "make setup    install every dependency from Debian packages (apt-get)"
	@echo "make          build the CLI at $(BUILD)/eslam (and tests, tools)"
	@echo "make test     build, then run every test through ctest"
	@echo "make test-asan  the same tests built with ASan + UBSan in $(ASAN_BUILD)/ (ASAN_RTL_FRAMES, ASAN_RTL_SLAM_FRAMES: fewer RTL frames)"
	@echo "make fuzz     libFuzzer on every file parser, FUZZ_SECONDS (default $(FUZZ_SECONDS)) each, in $(FUZZ_BUILD)/"
	@echo "make demo     SLAM with the verilated accelerator: real fr1/rpy frames, else a synthetic sequence; ATE, plots"
	@echo "make lint     verilator --lint-only -Wall and yosys read on rtl/"
	@echo "make formal   formal proofs of the AXI masters, arbiter, register file (bounded check + k-induction; FORMAL_BLOCKS=...)"
	@echo "make formal-mutants  each listed RTL mutant must make make formal fail (FORMAL_MUTANTS=...)"
	@echo "make gen      regenerate the tables shared by RTL and software"
	@echo "make bench    golden-model extraction against cv::ORB (docs/performance.md)"
	@echo "make sim-regress  every real frame through the verilated accelerator, two seeds, JOBS shards (SIM_FRAMES=N)"
	@echo "make synth-estimate  yosys LUT/FF/DSP/BRAM estimate of the accelerator (SYNTH_TOP=..., SYNTH_PARAMS=Name=value)"
	@echo "make timing-estimate  yosys sta: the longest path in ns of cell delay, against TIMING_BAR_NS (SYNTH_TOP=... or TIMING_TOPS=...)"
	@echo "make rtl-equiv EQUIV_TOP=eslam_x  yosys proof that rtl/eslam_x.sv behaves as at EQUIV_BASE (HEAD) (SYNTH_PARAMS, EQUIV_BLACKBOX=1)"
	@echo "make bitstream  Vivado: ZC706 bitstream, .xsa/.hwh and reports in $(BUILD)/fpga (docs/fpga.md)"
	@echo "make power ACTIVITY=F.saif  Vivado: report_power and energy/frame of the routed design with eslam sim --activity F.saif (docs/fpga.md, Energy)"
	@echo "make clean    remove $(BUILD)/"

setup:
	@missing=""; for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -z "$$missing" ]; then echo "setup: all packages present"; exit 0; fi; \
	echo "setup: installing$$missing"; \
	SUDO=""; [ "$$(id -u)" -eq 0 ] || SUDO=sudo; \
	$$SUDO apt-get update && \
	DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y --no-install-recommends $$missing

# Configure when the build folder has no build files (a fresh clone, or a
# configure that failed, e.g. before `make setup`, and left only a
# CMakeCache.txt behind); an existing build reconfigures itself.
configure:
	@command -v cmake >/dev/null || { echo "cmake not found: run 'make setup' first"; exit 1; }
	@if [ ! -f $(BUILD)/Makefile ] && [ ! -f $(BUILD)/build.ninja ]; then \
	  echo "cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS)"; \
	  cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS) || \
	    { echo "configure failed: run 'make setup' (Debian packages), then make again"; exit 1; }; \
	fi

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# AddressSanitizer + UndefinedBehaviorSanitizer build of everything (the
# verilated models too), every test through ctest (docs/reliability.md).
# ASAN_RTL_FRAMES sets the frames per sequence and seed of the RTL-vs-golden
# test (empty: its own 3), ASAN_RTL_SLAM_FRAMES the frames of the rtl-SLAM
# test (empty: its own 30); under CI they are CI_ASAN_RTL_FRAMES and
# CI_ASAN_RTL_SLAM_FRAMES, to keep CI within its time. The random-initial-state
# runs of the RTL unit tests (rtl_*__randN) are left to `make test`: the
# verilated models are not instrumented, so they would repeat the same check.
ASAN_BUILD ?= build-asan
# The sanitizer build verilates the 1-lane accelerator (make test's is the
# default 4), so the two passes cover two configurations; the models are not
# instrumented, so the C++ checks are the same.
ASAN_CMAKE_FLAGS ?= -DESLAM_EXTRACT_LANES=1
CI_ASAN_RTL_FRAMES := 2
CI_ASAN_RTL_SLAM_FRAMES := 8
# Under CI as sw/io/data_root.cpp reads it: CI set to anything but false/0/no/off.
UNDER_CI := $(if $(filter-out false False FALSE 0 no No NO off Off OFF,$(CI)),true)
ASAN_RTL_FRAMES ?= $(if $(UNDER_CI),$(CI_ASAN_RTL_FRAMES))
ASAN_RTL_SLAM_FRAMES ?= $(if $(UNDER_CI),$(CI_ASAN_RTL_SLAM_FRAMES))
test-asan:
	@command -v cmake >/dev/null || { echo "cmake not found: run 'make setup' first"; exit 1; }
	cmake -S . -B $(ASAN_BUILD) -DESLAM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" $(ASAN_CMAKE_FLAGS) $(CMAKE_FLAGS)
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(if $(ASAN_RTL_FRAMES),ESLAM_RTL_FRAMES=$(ASAN_RTL_FRAMES)) \
	  $(if $(ASAN_RTL_SLAM_FRAMES),ESLAM_RTL_SLAM_FRAMES=$(ASAN_RTL_SLAM_FRAMES)) \
	  ctest --output-on-failure -j $(JOBS) -E '__rand[0-9]+$$'

# libFuzzer on every file parser (fuzz/entries.h), FUZZ_SECONDS each, seeds
# from fuzz/corpus/NAME and tests/fuzz_regressions/NAME, the dictionary
# fuzz/dict/NAME.dict where there is one; the growing corpus and
# any crash input (crash-*, to be kept in tests/fuzz_regressions/NAME/) land in
# $(FUZZ_BUILD)/. Needs clang++ and libclang-rt-14-dev (make setup).
FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 120
FUZZ_TARGETS ?= tum_list trajectory tum_sequence camera_settings feature_text records
# The file parsers read their input from scratch files: on tmpfs where there is one (4x faster).
FUZZ_TMPDIR  ?= $(if $(wildcard /dev/shm),/dev/shm,$(or $(TMPDIR),/tmp))
fuzz:
	@command -v clang++ >/dev/null || { echo "clang++ not found: run 'make setup' first"; exit 1; }
	cmake -S . -B $(FUZZ_BUILD) -DESLAM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) --target eslam_fuzzers -j $(JOBS)
	@failed=""; summary=""; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t $(FUZZ_BUILD)/crashes/$$t; \
	  seeds="fuzz/corpus/$$t"; [ -d tests/fuzz_regressions/$$t ] && seeds="$$seeds tests/fuzz_regressions/$$t"; \
	  dict=""; [ -f fuzz/dict/$$t.dict ] && dict="-dict=fuzz/dict/$$t.dict"; \
	  echo "== fuzz_$$t, $(FUZZ_SECONDS) s"; start=$$(date +%s); \
	  TMPDIR=$(FUZZ_TMPDIR) UBSAN_OPTIONS=print_stacktrace=1 $(FUZZ_BUILD)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) \
	    $$dict -timeout=10 -print_final_stats=1 -artifact_prefix=$(FUZZ_BUILD)/crashes/$$t/ \
	    $(FUZZ_BUILD)/corpus/$$t $$seeds > $(FUZZ_BUILD)/fuzz_$$t.log 2>&1 || failed="$$failed $$t"; \
	  runs=$$(sed -n 's/^stat::number_of_executed_units: *//p' $(FUZZ_BUILD)/fuzz_$$t.log); \
	  crashes=$$(find $(FUZZ_BUILD)/crashes/$$t -type f -newermt "@$$start" | wc -l); \
	  line="fuzz_$$t: $${runs:-?} executions in $$(( $$(date +%s) - start )) s, $$crashes new crash inputs in $(FUZZ_BUILD)/crashes/$$t"; \
	  echo "$$line"; summary="$$summary$$line\n"; \
	 done; printf "== summary\n$$summary"; \
	 [ -z "$$failed" ] || { echo "fuzz: crashes in$$failed (logs: $(FUZZ_BUILD)/fuzz_*.log)"; exit 1; }

# Verilator parses rtl/*.v (the Vivado top) as plain Verilog-2005. Yosys 0.23
# reads a struct access it does not support (a member of an array element, or
# of a typedef of a typedef) as a new implicit wire: that warning fails here.
lint:
	@command -v verilator >/dev/null || { echo "verilator not found: run 'make setup' first"; exit 1; }
	@command -v yosys >/dev/null || { echo "yosys not found: run 'make setup' first"; exit 1; }
	@missing="$(filter-out $(RTL_LISTED),$(RTL_FILES))"; [ -z "$$missing" ] || \
	  { echo "lint: not in $(RTL_LIST): $$missing (add them there)"; exit 1; }
	@set -e; for top in $(RTL_TOPS); do \
	  verilator --lint-only -Wall +1364-2005ext+v -Irtl rtl/lint/*.vlt $(RTL_FILES) --top-module $$top; \
	done
	@yosys -q -e 'is implicitly declared' -p 'read_verilog -sv $(RTL_LISTED); hierarchy -check'
	@echo "lint: clean ($(words $(RTL_FILES)) files, tops: $(RTL_TOPS))"

# Formal proofs (issue 21; docs/reliability.md, Formal; tests/formal/README.md):
# per block a property module bound into the RTL, a bounded check from reset
# and an unbounded proof by k-induction, with yosys and ABC (yosys-abc, in the
# yosys package). A counterexample's VCD is written with yosys-smtbmc and cvc5
# (cvc5 is a setup package). FORMAL_BLOCKS: a subset (tests/formal/formal.py
# --list); under CI the blocks of FORMAL_CI_BLOCKS (the two read-master proofs,
# about 8 minutes each, run in make formal only).
FORMAL_OUT ?= $(BUILD)/formal
FORMAL_CI_BLOCKS := axi_write_master axi_record_writer axi_arbiter axi_grant regfile
FORMAL_BLOCKS ?= $(if $(UNDER_CI),$(FORMAL_CI_BLOCKS))
FORMAL_MUTANTS ?=
formal:
	@command -v yosys-abc >/dev/null || { echo "yosys-abc not found: run 'make setup' (Debian package yosys)"; exit 1; }
	/usr/bin/python3 tests/formal/formal.py --out $(FORMAL_OUT) $(FORMAL_BLOCKS)

formal-mutants:
	@command -v yosys-abc >/dev/null || { echo "yosys-abc not found: run 'make setup' (Debian package yosys)"; exit 1; }
	/usr/bin/python3 tests/formal/mutants.py $(FORMAL_MUTANTS)

gen: configure
	cmake --build $(BUILD) --target eslam-gen
	$(BUILD)/eslam-gen .

bench: build
	$(BUILD)/eslam_bench --frames 25 --benchmark_min_time=0.5

# The first contact: SLAM with the verilated accelerator (`eslam run --backend
# rtl`) on the real fr1/rpy frames when they are there ($$ESLAM_DATA, else
# ../shared/data/tum), otherwise on a synthetic sequence generated first; then
# the ATE, the per-stage table, the accelerator's cycles and plots in
# $(DEMO_DIR). About 6 s a frame (the simulated accelerator).
ESLAM_DATA  ?= ../shared/data/tum
DEMO_FRAMES ?= 60
DEMO_DIR    ?= $(BUILD)/demo
demo: build
	@set -e; mkdir -p $(DEMO_DIR); \
	seq="$(ESLAM_DATA)/rgbd_dataset_freiburg1_rpy"; \
	if [ -f "$$seq/rgb.txt" ]; then \
	  echo "demo: real TUM frames: $$seq (the first $(DEMO_FRAMES); DEMO_FRAMES=250 for all)"; \
	else \
	  seq="$(DEMO_DIR)/synthetic"; \
	  echo "demo: no TUM data under $(ESLAM_DATA): generating a synthetic sequence in $$seq"; \
	  $(BUILD)/eslam synth --out "$$seq" --frames $(DEMO_FRAMES) --force; \
	fi; \
	$(BUILD)/eslam run --dataset "$$seq" --backend rtl --frames $(DEMO_FRAMES) --out $(DEMO_DIR)/trajectory.txt; \
	$(BUILD)/eslam eval --gt "$$seq/groundtruth.txt" --est $(DEMO_DIR)/trajectory.txt; \
	/usr/bin/python3 scripts/plot_trajectory.py --gt "$$seq/groundtruth.txt" --est $(DEMO_DIR)/trajectory.txt \
	  --out $(DEMO_DIR) --title "eslam run --backend rtl: $$(basename $$seq)"; \
	echo "demo: trajectory and plots in $(DEMO_DIR)/"

# Every real frame of every sequence under ../shared/data/tum (or $$ESLAM_DATA),
# through the verilated accelerator and the golden model, under two stall
# seeds. Each sequence and seed runs as JOBS shards at once (`eslam sim
# --shard I/N --record`), merged into one summary line (`eslam sim --merge`);
# logs and records in $(SIM_REGRESS_DIR)/. SIM_FRAMES=N: at most N frames a
# sequence. The same shards spread over machines: docs/testing.md.
SIM_REGRESS_DIR ?= $(BUILD)/sim-regress
SIM_SEEDS  ?= 1 2
SIM_FRAMES ?=
sim-regress: build
	@set -e; rm -rf $(SIM_REGRESS_DIR); mkdir -p $(SIM_REGRESS_DIR); failed=""; start=$$(date +%s); \
	for seed in $(SIM_SEEDS); do for seq in $(ESLAM_DATA)/*/; do \
	  [ -f "$$seq/rgb.txt" ] || continue; name=$$(basename $$seq); out=$(SIM_REGRESS_DIR)/$$name.seed$$seed; \
	  mkdir -p $$out; echo "== $$seq, seed $$seed, $(JOBS) shards (logs: $$out/)"; pids=""; \
	  frames=$$(grep -c -v '^[[:space:]]*\(#\|$$\)' $$seq/rgb.txt || true); \
	  $(if $(SIM_FRAMES),[ $$frames -le $(SIM_FRAMES) ] || frames=$(SIM_FRAMES);) \
	  for i in $$(seq 0 $$(( $(JOBS) - 1 ))); do \
	    $(BUILD)/eslam sim --dataset $$seq --seed $$seed $(if $(SIM_FRAMES),--frames $$frames) \
	      --shard $$i/$(JOBS) --record $$out/shard$$i.simrec > $$out/shard$$i.log 2>&1 & pids="$$pids $$!"; \
	  done; \
	  for p in $$pids; do wait $$p || true; done; \
	  if $(BUILD)/eslam sim --merge $$out > $$out/summary.txt 2>&1; then tail -1 $$out/summary.txt; \
	  else cat $$out/summary.txt; grep -h -A3 "MISMATCH\|error" $$out/shard*.log || true; failed="$$failed $$name/seed$$seed"; fi; \
	done; done; \
	echo "sim-regress: $$(( $$(date +%s) - start )) s with JOBS=$(JOBS)"; \
	[ -z "$$failed" ] || { echo "sim-regress: mismatches or errors in$$failed"; exit 1; }

SYNTH_TOP ?= eslam_top
# SYNTH_PARAMS="Name=value ...": the top's parameters (e.g. SYNTH_TOP=eslam_feature_pipeline
# SYNTH_PARAMS=Lanes=2), for synth-estimate and timing-estimate.
SYNTH_PARAMS ?=
export ESLAM_SYNTH_PARAMS = $(SYNTH_PARAMS)
synth-estimate:
	fpga/yosys/estimate.sh $(SYNTH_TOP) $(RTL_LIST)

# Proof that a rewrite of one RTL module changed no behaviour: rtl/EQUIV_TOP.sv
# of the working tree against the module at EQUIV_BASE (fpga/yosys/equiv.sh);
# SYNTH_PARAMS sets its parameters, EQUIV_BLACKBOX=1 keeps its submodules
# black boxes (large tops).
EQUIV_TOP ?=
EQUIV_BASE ?= HEAD
EQUIV_BLACKBOX ?= 0
rtl-equiv:
	@[ -n "$(EQUIV_TOP)" ] || { echo "make rtl-equiv EQUIV_TOP=eslam_<module> [EQUIV_BASE=rev] [SYNTH_PARAMS=Name=value] [EQUIV_BLACKBOX=1]"; exit 2; }
	ESLAM_EQUIV_BLACKBOX=$(EQUIV_BLACKBOX) fpga/yosys/equiv.sh $(EQUIV_TOP) $(EQUIV_BASE)

# Longest register-to-register path in ns of cell delay (yosys synth_xilinx +
# sta), against TIMING_BAR_NS (5.0); TIMING_TOPS: several tops in one go (the
# major blocks: docs/performance.md, Timing), a summary line each at the end.
TIMING_BAR_NS ?= 5.0
TIMING_TOPS ?= $(SYNTH_TOP)
timing-estimate:
	@mkdir -p $(BUILD); status=0; summary=""; for top in $(TIMING_TOPS); do \
	  rc=0; TIMING_BAR_NS=$(TIMING_BAR_NS) fpga/yosys/timing.sh $$top $(RTL_LIST) \
	    > $(BUILD)/timing-$$top.txt || rc=$$?; cat $(BUILD)/timing-$$top.txt; \
	  [ $$rc -eq 0 ] || [ $$rc -eq 3 ] || exit $$rc; [ $$rc -eq 0 ] || status=3; \
	  summary="$$summary  $$(tail -1 $(BUILD)/timing-$$top.txt)\n"; \
	done; printf "\ntiming-estimate:\n$$summary"; exit $$status

# Vivado non-project flow (fpga/vivado/build.tcl): IP package, block design,
# bitstream, .xsa/.hwh and reports under $(BUILD)/fpga. FPGA_PART/FPGA_BOARD
# pick another device (docs/fpga.md).
FPGA_PART  ?= xc7z045ffg900-2
FPGA_BOARD ?=
# Pixels a clock through the ORB Extractor (eslam_top's EXTRACT_LANES, build.tcl
# -extract_lanes): empty for the default 4; 1 or 2 for a Zynq-7020 board.
EXTRACT_LANES ?=
bitstream:
	@command -v vivado >/dev/null || { echo "vivado not found on PATH: install Vivado 2022.2 or later and source its settings64.sh (docs/fpga.md)"; exit 1; }
	mkdir -p $(BUILD)/fpga
	cd $(BUILD)/fpga && vivado -mode batch -nojournal -log vivado.log \
	  -source $(CURDIR)/fpga/vivado/build.tcl -tclargs -part $(FPGA_PART) \
	  $(if $(FPGA_BOARD),-board $(FPGA_BOARD)) $(if $(EXTRACT_LANES),-extract_lanes $(EXTRACT_LANES)) \
	  -out $(abspath $(BUILD))/fpga

# Power and energy per frame (fpga/vivado/power.tcl): the routed checkpoint of
# `make bitstream` with the switching activity of `eslam sim --activity F`.
ACTIVITY ?=
FPGA_DCP ?= $(BUILD)/fpga/checkpoints/post_route.dcp
power:
	@command -v vivado >/dev/null || { echo "vivado not found on PATH: make power needs Vivado 2022.2 or later (source its settings64.sh) and the routed checkpoint of make bitstream (docs/fpga.md, Energy)"; exit 1; }
	@test -n "$(ACTIVITY)" || { echo "make power needs ACTIVITY=F.saif, written by: eslam sim --dataset DIR --activity F.saif (docs/fpga.md, Energy)"; exit 1; }
	@test -f "$(FPGA_DCP)" || { echo "$(FPGA_DCP) not found: run make bitstream first, or pass FPGA_DCP=routed.dcp"; exit 1; }
	cd $(BUILD)/fpga && vivado -mode batch -nojournal -log power.log \
	  -source $(CURDIR)/fpga/vivado/power.tcl -tclargs -activity $(abspath $(ACTIVITY)) \
	  -checkpoint $(abspath $(FPGA_DCP)) -part $(FPGA_PART) -out $(abspath $(BUILD))/fpga

clean:
	rm -rf $(BUILD)
