#!/usr/bin/env bash
# Runs libFuzzer targets one after another, each for SECONDS, seeded by fuzz/corpus/<target>/
# (read only) and growing a working corpus in BUILD/fuzz-corpus/<target>/. A crash, sanitizer
# report, leak, out-of-memory (> 2 GB RSS or one 1 GB malloc) or slow input (> 10 s) stops that
# target with its input in BUILD/fuzz-artifacts/<target>-*; the script goes on with the next
# target and exits 1 if any target failed. The log of each is BUILD/fuzz-logs/<target>.log; the
# summary line (runs, seconds, corpus) of each is printed.
# The mutation sequence is seeded by FUZZ_SEED (default 1), so a run is a reproducible prefix of
# one sequence: a slower machine explores less of it, never something else, and a CI failure is
# reproduced by running the same target with the same seed (and `make fuzz FUZZ_SEED=0` draws a
# fresh seed for exploration). Every committed corpus file, past findings included, runs first.
# With FUZZ_SMOKE=1 (make fuzz-smoke, CI) each target also stops after its smokeRuns inputs: about
# what CI's machine executes in 30 s, and each count was run to the end with seed 1 from the
# committed corpus before it went in, so CI runs inputs that are known clean and still finds a
# regression any of them reaches.
# Usage: fuzz/run.sh BUILD SECONDS [TARGET...]   (default: every folder of fuzz/corpus)
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: fuzz/run.sh BUILD SECONDS [TARGET...]}
seconds=${2:?usage: fuzz/run.sh BUILD SECONDS [TARGET...]}
shift 2
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for d in fuzz/corpus/*/; do targets+=("$(basename "$d")"); done
fi
# Inputs per target in a smoke run (see above; CI's 30 s counts were 9 615 for osm_xml to
# 1 032 253 for velodyne_bin).
smokeRuns() {
  case $1 in
    osm_xml) echo 9000 ;;
    osm_pbf) echo 18000 ;;
    osm_opl) echo 6000 ;;
    osm_gz) echo 3500 ;;
    experiment) echo 800 ;;
    sim_config) echo 90000 ;;
    param_schema) echo 150000 ;;
    model_card) echo 180000 ;;
    sample_header) echo 350000 ;;
    poses) echo 400000 ;;
    velodyne_bin) echo 1000000 ;;
    labels) echo 700000 ;;
    *) echo 500000 ;;  # calib, times, guidance, gps_csv
  esac
}
mkdir -p "$build/fuzz-logs" "$build/fuzz-artifacts"
failed=()
for t in "${targets[@]}"; do
  bin="$build/bin/fuzz_$t"
  [ -x "$bin" ] || { echo "fuzz_$t: not built ($bin)"; failed+=("$t"); continue; }
  mkdir -p "$build/fuzz-corpus/$t"
  log="$build/fuzz-logs/$t.log"
  runs=-1
  [ "${FUZZ_SMOKE:-0}" = 1 ] && runs=$(smokeRuns "$t")
  nice -n 19 "$bin" -seed="${FUZZ_SEED:-1}" -runs="$runs" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t-" \
    "$build/fuzz-corpus/$t" "fuzz/corpus/$t" >"$log" 2>&1
  rc=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  secs=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o 'in [0-9]*' | grep -o '[0-9]*')
  echo "fuzz_$t: exit $rc, ${runs:-?} inputs, ${secs:-?} s, corpus $(ls "$build/fuzz-corpus/$t" | wc -l) files"
  if [ $rc -ne 0 ]; then
    failed+=("$t")
    grep -m3 -E 'ERROR|SUMMARY|Test unit written' "$log" | sed 's/^/  /'
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "FAILED: ${failed[*]} (logs in $build/fuzz-logs/, inputs in $build/fuzz-artifacts/)"
  exit 1
fi
echo "all ${#targets[@]} fuzz targets ran ${seconds} s each without a finding"
