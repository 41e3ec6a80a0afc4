#!/usr/bin/env bash
# Issue 15 item 4: `orfield config validate` checks what the run will need, so that OK means
# `orfield ablate` starts. newcomer_validate_test.sh CASE ORFIELD_BINARY (run from the source root).
set -uo pipefail
case_name=$1
cli=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect "haystack" "needle"
  grep -qF -- "$2" <<<"$1" || { echo "$1"; fail "expected output to contain: $2"; }
}
# validate_fails FILE: runs validate, which must exit 1; its stderr+stdout in $out.
validate_fails() {
  out=$("$cli" config validate "$1" 2>&1)
  local rc=$?
  [ "$rc" -eq 1 ] || { echo "$out"; fail "validate $1 exited $rc, expected 1"; }
}
src=$(pwd)

case "$case_name" in
  missing_data)
    # A replay root that does not exist, a sequence that does not, a model file that does not.
    cat >"$tmp/replay.yaml" <<YAML
driver: {plugin: replay, root: ../no_such_dataset, sequence: "08"}
fields:
  Ne: {plugin: nearest}
planners:
  Bez: {plugin: field_bezier}
YAML
    validate_fails "$tmp/replay.yaml"
    expect "$out" "replay.yaml:1:"
    expect "$out" "driver.root: '$(dirname "$tmp")/no_such_dataset' does not exist"
    mkdir -p "$tmp/data/sequences/00"
    sed 's|../no_such_dataset|data|' "$tmp/replay.yaml" >"$tmp/seq.yaml"
    validate_fails "$tmp/seq.yaml"
    expect "$out" "driver"
    expect "$out" "sequences/08"
    cat >"$tmp/model.yaml" <<YAML
fields:
  DOr: {plugin: deep, model: models/missing.pt}
planners:
  Bez: {plugin: field_bezier}
  En: {plugin: end_to_end, model: no_model.pt}
YAML
    validate_fails "$tmp/model.yaml"
    expect "$out" "2 problem(s)"
    expect "$out" "model.yaml:2:"
    expect "$out" "fields.DOr.model: '$tmp/models/missing.pt' does not exist"
    expect "$out" "planners.En.model: '$tmp/no_model.pt' does not exist"
    ;;
  sim_configs)
    # The sim config a driver names is validated as one; a sim config given to validate is
    # validated as one and the command that takes it is named.
    printf 'town: {size_m: -5}\n' >"$tmp/bad_sim.yaml"
    cat >"$tmp/exp.yaml" <<YAML
driver: {plugin: sim, config: bad_sim.yaml, frames: 3}
fields:
  Ne: {plugin: nearest}
planners:
  Bez: {plugin: field_bezier}
YAML
    validate_fails "$tmp/exp.yaml"
    expect "$out" "exp.yaml:1:"
    expect "$out" "driver.config: not a valid sim config"
    expect "$out" "size_m"
    out=$("$cli" config validate configs/sim/european.yaml 2>&1) || { echo "$out"; fail "a shipped sim config must validate"; }
    expect "$out" "configs/sim/european.yaml: OK (a sim config"
    expect "$out" "orfield simulate configs/sim/european.yaml"
    # orfield drive's scenes are sim configs too.
    cat >"$tmp/drive.yaml" <<YAML
driver: {plugin: sim, closed_loop: true}
fields:
  Ne: {plugin: nearest}
planners:
  Bez: {plugin: field_bezier}
drive:
  scenes:
    - {id: bad, sim: bad_sim.yaml}
YAML
    validate_fails "$tmp/drive.yaml"
    expect "$out" "drive.yaml:8:"
    expect "$out" "drive.scenes[0].sim: not a valid sim config"
    validate_fails "$tmp/bad_sim.yaml"
    expect "$out" "a sim config"
    expect "$out" "size_m"
    out=$("$cli" config validate configs/train/deeporfield.yaml 2>&1) || { echo "$out"; fail "a shipped training config must validate"; }
    expect "$out" "a training config"
    expect "$out" "orfield train configs/train/deeporfield.yaml"
    ;;
  wrapper_ids)
    # A masked field or a smoothing planner naming an id that does not exist, with file:line.
    cat >"$tmp/wrap.yaml" <<YAML
fields:
  Ne: {plugin: nearest}
  FS:
    plugin: masked
    source: DOr
planners:
  Bez: {plugin: field_bezier}
  Smooth: {plugin: ceres_smoothed, base: RRT}
ablation: [[Ne, Bez], [FS, Smooth]]
YAML
    validate_fails "$tmp/wrap.yaml"
    expect "$out" "wrap.yaml:5:13: fields.FS.source: field id 'DOr' is not defined under fields: (defined: Ne, FS)"
    expect "$out" "wrap.yaml:8:"
    expect "$out" "planners.Smooth.base: planner id 'RRT' is not defined under planners: (defined: Bez, Smooth)"
    ;;
  plugin_checks)
    # A value the schema accepts but the plugin's own validate() refuses (an even filter size)
    # is found at validate time, not when ablate starts; every problem is listed at once.
    cat >"$tmp/even.yaml" <<YAML
fields:
  Ne: {plugin: nearest, uniform_filter_size: 4}
  In: {plugin: initial, uniform_filter_size: 6}
planners:
  Bez: {plugin: field_bezier}
YAML
    validate_fails "$tmp/even.yaml"
    expect "$out" "2 problem(s)"
    expect "$out" "fields.Ne"
    expect "$out" "uniform_filter_size = 4 must be an odd number"
    expect "$out" "fields.In"
    expect "$out" "uniform_filter_size = 6 must be an odd number"
    expect "$out" "even.yaml:2:"
    # The same config without the problem passes, and --schema-only creates no plugin.
    sed -i 's/uniform_filter_size: [46]/uniform_filter_size: 5/' "$tmp/even.yaml"
    out=$("$cli" config validate "$tmp/even.yaml" 2>&1) || { echo "$out"; fail "the fixed config must validate"; }
    expect "$out" "OK (2 field source(s), 1 planner(s), 2 ablation pair(s), no driver"
    "$cli" config validate 2>/dev/null; [ $? -eq 2 ] || fail "a missing FILE must be exit 2"
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo PASS
