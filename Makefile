# Thin front door: every target delegates to CMake presets (see CMakePresets.json).
# `make test` and `make demo` work alone on a fresh Debian 12 machine: they install missing
# packages first (scripts/install-deps.sh is idempotent and does nothing when all are present).

PRESET ?= release
PREFIX ?=
JOBS   ?= $(shell nproc)
BUILD  := build

# ccache: rewrite absolute paths under the checkout, so another clone of the same commit (a CI
# run, a second worktree) reuses this one's objects.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := 1

.PHONY: all deps configure build test demo bench install format clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake --preset $(PRESET) $(if $(PREFIX),-DCMAKE_INSTALL_PREFIX=$(PREFIX))

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

demo: build
	@bash scripts/demo.sh

bench: build
	@bash scripts/bench.sh $(BUILD)

install: build
	@cmake --install $(BUILD) $(if $(PREFIX),--prefix $(PREFIX))

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD)
