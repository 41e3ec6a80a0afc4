#!/usr/bin/env bash
# `orfield serve` end to end on the sim driver in closed loop, one case per ctest test:
# serve_test.sh CASE ORFIELD_BINARY
#   closed_loop: a bounded run (--max-cycles) writes one record per cycle, ends with a final stop
#                and a summary, exit 0
#   sigterm:     SIGTERM mid-run ends with exit 130, a final stop record and the summary
#   bad_input:   an unknown method and an ambiguous config are clear errors (exit 1)
set -uo pipefail
case_name=$1
cli=$2
tmp=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect "haystack" "needle"
  grep -qF -- "$2" <<<"$1" || { echo "$1"; fail "expected output to contain: $2"; }
}
field() {  # field JSON_LINE KEY: the value of a top-level key of a one-line JSON object
  python3 -c 'import json,sys; v=json.loads(sys.argv[1])[sys.argv[2]]; print(v if not isinstance(v,bool) else str(v).lower())' "$1" "$2"
}

# A small town (fast scans) and a config with two methods.
cat > "$tmp/tiny.yaml" <<'YAML'
seed: 3
town: {size_m: 150.0, block_m: 60.0}
lidar: {model: livox_mid360, livox_points: 8000}
YAML
# The deadline and the planning budget, in ms: 100 for release code, times ORFIELD_TEST_TIME_SCALE
# in the asan build (its code runs about three times slower).
budget=$((100 * ${ORFIELD_TEST_TIME_SCALE:-1}))
cat > "$tmp/serve.yaml" <<YAML
name: serve_tiny
seed: 1
driver: {plugin: sim, config: tiny.yaml, closed_loop: true, route: tour, map_frame: town,
         ground_truth: false, frames: 100000}
observation: {free_space: labels, route_alignment: causal}
evaluation: {metrics: none, time_budget_ms: $budget}
fields: {IOr: {plugin: initial}}
planners: {Bez: {plugin: field_bezier}, Str: {plugin: template}}
ablation: [[IOr, Bez], [none, Str]]
YAML

case "$case_name" in
  closed_loop)
    out=$("$cli" serve "$tmp/serve.yaml" --method IOr/Bez --max-cycles 20 --deadline-ms "$budget" \
      --out "$tmp/run" 2>&1)
    rc=$?
    [ "$rc" -eq 0 ] || { echo "$out"; fail "serve exited $rc"; }
    expect "$out" "run folder: $tmp/run"
    expect "$out" "ended: max_cycles"
    for f in serve.jsonl serve_summary.json config.yaml run.json; do
      [ -s "$tmp/run/$f" ] || fail "no $f in the run folder"
    done
    [ "$(wc -l < "$tmp/run/serve.jsonl")" -eq 21 ] || fail "expected 20 cycles + the final stop"
    last=$(tail -n 1 "$tmp/run/serve.jsonl")
    [ "$(field "$last" outcome)" = end ] || fail "last record: $last"
    [ "$(field "$last" sent)" = stop ] || fail "the final record must be a stop: $last"
    first=$(head -n 1 "$tmp/run/serve.jsonl")
    [ "$(field "$first" frame)" = 0 ] || fail "first record: $first"
    # every frame cycle sent something, and most of them a path (a loaded machine may make a few
    # late: those re-send or stop, never nothing)
    python3 - "$tmp/run" <<'PY' || fail "records"
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1] + "/serve.jsonl")]
frames = [r for r in rows if r["frame"] >= 0]
assert len(frames) == 20, len(frames)
assert [r["frame"] for r in frames] == list(range(20)), "frames in order, none dropped"
assert all(r["sent"] != "none" for r in frames), "a cycle that sent nothing"
paths = [r for r in frames if r["sent"] == "path"]
assert len(paths) >= 10, "only %d paths in 20 cycles" % len(paths)
assert all(r["path_points"] >= 2 for r in paths)
assert all(r["cycle_ms"] > 0 for r in frames)
s = json.load(open(sys.argv[1] + "/serve_summary.json"))
assert s["end"] == "max_cycles" and s["method"] == "IOr/Bez", s
assert s["frames"] == 20 and s["cycles"] == 21 and s["paths"] == len(paths), s
assert 0 < s["cycle_ms"]["median"] <= s["cycle_ms"]["p95"] <= s["cycle_ms"]["max"], s
PY
    ;;
  sigterm)
    "$cli" serve "$tmp/serve.yaml" --method IOr/Bez --out "$tmp/run" > "$tmp/out.txt" 2>&1 &
    pid=$!
    for _ in $(seq 1 600); do  # until five cycles are recorded (at most 60 s)
      [ -f "$tmp/run/serve.jsonl" ] && [ "$(wc -l < "$tmp/run/serve.jsonl")" -ge 5 ] && break
      kill -0 "$pid" 2>/dev/null || { cat "$tmp/out.txt"; fail "serve ended by itself"; }
      sleep 0.1
    done
    kill -TERM "$pid"
    wait "$pid"
    rc=$?
    pid=
    [ "$rc" -eq 130 ] || { cat "$tmp/out.txt"; fail "SIGTERM must exit 130, got $rc"; }
    last=$(tail -n 1 "$tmp/run/serve.jsonl")
    [ "$(field "$last" outcome)" = end ] || fail "last record: $last"
    [ "$(field "$last" sent)" = stop ] || fail "no final stop: $last"
    [ "$(field "$last" stop_reason)" = "stopped by signal" ] || fail "reason: $last"
    summary=$(python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print(s["end"], s["frames"])' \
              "$tmp/run/serve_summary.json") || fail "no summary"
    expect "$summary" "signal"
    expect "$(cat "$tmp/out.txt")" "ended: signal"
    ;;
  bad_input)
    out=$("$cli" serve "$tmp/serve.yaml" --out "$tmp/run" 2>&1) && fail "two methods must exit non-zero"
    expect "$out" "serve runs one method"
    expect "$out" "IOr/Bez, Str"
    expect "$out" "--method"
    out=$("$cli" serve "$tmp/serve.yaml" --method Nope/Bez --out "$tmp/run2" 2>&1) &&
      fail "an unknown method must exit non-zero"
    expect "$out" "--method 'Nope/Bez' matches no"
    out=$("$cli" serve "$tmp/serve.yaml" --method IOr/Bez --deadline-ms 0 2>&1) &&
      fail "a zero deadline must exit non-zero"
    expect "$out" "--deadline-ms must be > 0"
    ;;
  *)
    fail "unknown case $case_name"
    ;;
esac
echo PASS
