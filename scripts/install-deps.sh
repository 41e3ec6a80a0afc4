#!/usr/bin/env bash
# Installs the Debian 12 packages an orfield make target needs. Idempotent: when all packages of
# the profile are already present it does nothing (no apt-get update, no root needed).
# Non-interactive.
#
# Usage: scripts/install-deps.sh [demo|test]   (default: test)
#   demo  what `make demo` needs: the toolchain and the libraries the CLI, liborfield* and the
#         bundled plugins link (GoogleTest and Google Benchmark too: configure finds them).
#   test  everything (`make test`, `make deps`, CI): demo plus the tools the test suite runs
#         (python3-yaml, ctags), Slurm, ROS 1 (the ros1 driver), clang (fuzzing) and Chromium.
set -euo pipefail

profile="${1:-test}"
case "$profile" in
  demo | test) ;;
  *)
    echo "install-deps: unknown profile '$profile' (demo or test)" >&2
    exit 2
    ;;
esac

DEMO_PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # maths, planning, optimisation, perception
  libeigen3-dev libompl-dev libceres-dev libopencv-dev libpcl-dev
  # plugin host, logging, config, CLI, output
  libboost-dev libboost-filesystem-dev libspdlog-dev libfmt-dev libyaml-cpp-dev libcli11-dev
  nlohmann-json3-dev
  # geodesy and OSM
  libgeographiclib-dev libosmium2-dev libprotozero-dev libexpat1-dev zlib1g-dev libbz2-dev
  # ray casting and learning; OpenBLAS (serial) becomes the system BLAS that LibTorch calls, in
  # place of ATLAS: 1.3x faster training and inference here (docs/deep-field.md, Speed)
  libembree-dev libtorch-dev libjemalloc-dev libopenblas0-serial
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
)

TEST_PACKAGES=(
  # tools used by the test suite
  python3 python3-yaml universal-ctags
  # the Slurm integration test (tests/integration/slurm_test.sh runs its own one-node cluster;
  # Debian may also enable the packages' system services, which need /etc/slurm/slurm.conf)
  slurm-wlm munge
  # the ros1 driver plugin and its integration test (rosmaster from ros-core); the plugin is
  # skipped with a message where these are absent
  libroscpp-dev librosbag-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
  libvisualization-msgs-dev libtf2-ros-dev libtf2-geometry-msgs-dev ros-core
  # fuzzing (libFuzzer) and the sanitizer build: Debian's clang with its runtime
  clang libclang-rt-14-dev
  # the run report's headless-browser check (tests open report.html in Chromium)
  chromium
)

PACKAGES=("${DEMO_PACKAGES[@]}")
if [ "$profile" = test ]; then PACKAGES+=("${TEST_PACKAGES[@]}"); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps ($profile): all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps ($profile): installing ${#missing[@]} package(s): ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
