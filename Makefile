# Thin front door: every target delegates to CMake presets (see CMakePresets.json).
# `make test` and `make demo` work alone on a fresh Debian 12 machine: they install missing
# packages first (scripts/install-deps.sh is idempotent and does nothing when all are present).
#
# What each target installs and builds (docs/building.md has the measured times):
#   make deps        installs every package (install-deps.sh test): what test/CI need;
#                    make deps DEPS=demo: only what make demo needs
#   make demo        installs the demo profile (no Chromium, Slurm, ROS, clang), builds
#                    orfield_runtime (the CLI, liborfield, liborfield_learn, the bundled
#                    plugins, the models), runs scripts/demo.sh; no tests, no benchmarks
#   make runtime     the same build without running the demo
#   make build       installs everything, builds every target of $(PRESET) in build/
#                    (tests and benchmarks included)
#   make test        make build, then the whole ctest suite
#   make bench       make build, then every benchmark program (scripts/bench.sh)
#   make install     make build, then cmake --install
#   make asan-build  build-asan/: the asan preset (framework, plugins, CLI, tests; no benchmarks)
#   make asan-test   asan-build, then the suites under ASan + UBSan (below)
#   make fuzz-build  build-fuzz/: the libFuzzer targets only (fuzz preset)
#   make fuzz-smoke  fuzz-build, then each target for its smoke count (CI); make fuzz: longer

SHELL  := bash
PRESET ?= release
PREFIX ?=
JOBS   ?= $(shell nproc)
BUILD  := build

# ccache: rewrite absolute paths under the checkout, so another clone of the same commit (a CI
# run, a second worktree) reuses this one's objects.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := 1
# Precompiled headers (ORFIELD_PCH, cmake/OrfieldCompilerOptions.cmake): ccache caches the
# files that use one only with this sloppiness (the ccache manual, "Precompiled headers"); the
# .gch is built in the same build, so it is always newer than the compiler's start.
export CCACHE_SLOPPINESS := pch_defines,time_macros,include_file_mtime,include_file_ctime

.PHONY: all deps configure build runtime test demo bench install format clean asan-build \
        asan-test fuzz-build fuzz fuzz-smoke

all: build

# The install-deps.sh profile: everything, except for what `make demo` / `make runtime` need
# (a target-specific value, inherited by their prerequisites configure and deps).
DEPS ?= test
demo runtime: DEPS := demo

deps:
	@bash scripts/install-deps.sh $(DEPS)

configure: deps
	@cmake --preset $(PRESET) $(if $(PREFIX),-DCMAKE_INSTALL_PREFIX=$(PREFIX))

# PRESET=ci: the release flags (shared ccache entries), warnings fail the build afterwards
# (scripts/check-warnings.sh on the build's log).
ifeq ($(PRESET),ci)
build: configure
	@set -o pipefail; cmake --build $(BUILD) -j $(JOBS) 2>&1 | tee $(BUILD)/build.log
	@bash scripts/check-warnings.sh $(BUILD)/build.log
else
build: configure
	@cmake --build $(BUILD) -j $(JOBS)
endif

runtime: configure
	@cmake --build $(BUILD) -j $(JOBS) --target orfield_runtime

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

demo: runtime
	@bash scripts/demo.sh

bench: build
	@bash scripts/bench.sh $(BUILD)

install: build
	@cmake --install $(BUILD) $(if $(PREFIX),--prefix $(PREFIX))

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD)

# Sanitizers (docs/reliability.md): the asan preset (gcc, ASan + UBSan, -fno-sanitize-recover) in
# build-asan/, no benchmarks; the unit, conformance and integration suites run under it, except
# the tests listed in ASAN_EXCLUDE (each with its reason in docs/reliability.md).
ASAN_EXCLUDE ?= ^(cli\.out_of_memory_is_a_message_and_exit_3_not_an_abort|cmake_export\..*|slurm\..*)$$
ASAN_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1 \
            UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

asan-build: deps
	@cmake --preset asan
	@nice -n 19 cmake --build build-asan -j $(JOBS)

asan-test: asan-build
	@$(ASAN_ENV) ctest --test-dir build-asan --output-on-failure -j $(JOBS) -LE style -E '$(ASAN_EXCLUDE)'

# Fuzzing (docs/reliability.md): one libFuzzer target per parser (fuzz/), built by the fuzz preset
# (clang, ASan + UBSan) in build-fuzz/. `make fuzz` runs each for FUZZ_SECONDS; `make fuzz-smoke`
# 30 s each (CI). Findings: build-fuzz/fuzz-artifacts/, logs: build-fuzz/fuzz-logs/.
FUZZ_SECONDS ?= 600

fuzz-build: deps
	@cmake --preset fuzz
	@nice -n 19 cmake --build build-fuzz -j $(JOBS)

fuzz: fuzz-build
	@bash fuzz/run.sh build-fuzz $(FUZZ_SECONDS)

fuzz-smoke: fuzz-build
	@FUZZ_SMOKE=1 bash fuzz/run.sh build-fuzz 30
