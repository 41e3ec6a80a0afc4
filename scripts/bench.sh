#!/usr/bin/env bash
# Runs every benchmark program of the build and writes build/bench/<program>.json.
# Usage: scripts/bench.sh [BUILD_DIR] [extra Google Benchmark flags...]
set -euo pipefail
build="${1:-build}"
shift || true
mkdir -p "$build/bench"
shopt -s nullglob
progs=("$build"/bench/bin/*_bench)
if [ ${#progs[@]} -eq 0 ]; then
  echo "bench: no benchmark programs in $build/bench/bin (build first: make build)" >&2
  exit 1
fi
for prog in "${progs[@]}"; do
  name=$(basename "$prog")
  echo "== $name"
  "$prog" --benchmark_out="$build/bench/$name.json" --benchmark_out_format=json "$@"
done
echo "bench: results in $build/bench/*.json"
