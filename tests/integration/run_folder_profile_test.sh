#!/usr/bin/env bash
# A run folder records what ran (issue 15 item 2): the parameters a planner profile sets (schema
# `sets:`) appear in the run's config.yaml and in `orfield config print`, a key the chosen profile
# sets cannot be given another value, and run.json records the --frames / --only selection that a
# re-run of the folder's config.yaml names in its log.
# Usage: run_folder_profile_test.sh ORFIELD_BINARY (run from the source root).
set -uo pipefail
cli=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect "haystack" "needle"
  grep -qF -- "$2" <<<"$1" || { echo "$1"; fail "expected output to contain: $2"; }
}
reject() {  # reject "haystack" "needle"
  if grep -qF -- "$2" <<<"$1"; then echo "$1"; fail "expected output not to contain: $2"; fi
}

cat >"$tmp/exp.yaml" <<YAML
name: profile_test
seed: 3
driver: {plugin: sim, config: $PWD/configs/sim/european.yaml, seed: 3, frames: 20}
evaluation: {metrics: paper, time_budget_ms: 100}
fields:
  IOr: {plugin: initial}
planners:
  Own: {plugin: field_rrt_star, profile: authors_code, iterations: 200}
  Exact: {plugin: field_rrt_star, profile: authors_exact, iterations: 200}
ablation:
  - [IOr, Own]
  - [IOr, Exact]
YAML

# `config print` shows what the profiles set; authors_exact leaves the own tree's keys out.
printed=$("$cli" config print "$tmp/exp.yaml") || fail "config print exited $?"
keys() {  # keys PLANNER_ID < yaml: "key=value" lines of planners.PLANNER_ID
  /usr/bin/python3 -c 'import sys, yaml
for k, v in yaml.safe_load(sys.stdin)["planners"][sys.argv[1]].items():
    print(f"{k}={str(v).lower() if isinstance(v, bool) else v}")' "$1"
}
own=$(keys Own <<<"$printed") || fail "config print is not YAML"
expect "$own" "step_m=1.984"
expect "$own" "neighbour_radius_m=3.968"
expect "$own" "radius_m=19.84"
expect "$own" "downsample=true"
reject "$own" "exact_sampler="
exact=" $(keys Exact <<<"$printed" | cut -d= -f1 | tr '\n' ' ') "
for key in step_m neighbour_radius_m radius_m downsample root_cone_deg; do
  reject "$exact" " $key "
done
expect "$exact" " exact_sampler "

# The run's config.yaml is the same effective config; run.json records the selection.
"$cli" ablate "$tmp/exp.yaml" --frames 0:4 --only Own --out "$tmp/run" --no-progress \
  --log-level warn >/dev/null || fail "ablate exited $?"
recorded=$(cat "$tmp/run/config.yaml")
expect "$recorded" "step_m: 1.984"
expect "$recorded" "downsample: true"
sel=$(jq -c .selection "$tmp/run/run.json") || fail "run.json is not JSON"
[ "$sel" = '{"frames":"0:4:1","only":["Own"],"shard":"0/1"}' ] || fail "run.json selection is $sel"

# Re-running the folder's config.yaml: accepted (the recorded values are the profile's), and the
# log names the recorded selection when this one differs.
log=$("$cli" ablate "$tmp/run/config.yaml" --frames 0:2 --out "$tmp/rerun" --no-progress \
  --log-level info 2>&1) || { echo "$log"; fail "re-running the recorded config.yaml failed"; }
expect "$log" "its run used --frames 0:4:1 --shard 0/1 --only Own, this one --frames 0:2:1"

# A key the named profile sets, given another value: an error naming the key and the profile.
sed 's/profile: authors_code, iterations: 200/profile: authors_code, step_m: 0.5/' \
  "$tmp/exp.yaml" >"$tmp/bad.yaml"
out=$("$cli" config validate "$tmp/bad.yaml" 2>&1) && fail "step_m with profile authors_code validated"
expect "$out" "planners.Own.step_m: set to 1.984 by profile authors_code; use profile: custom to choose it"
expect "$out" "bad.yaml:8:"
sed 's/profile: authors_exact, iterations: 200/profile: authors_exact, radius_m: 30/' \
  "$tmp/exp.yaml" >"$tmp/bad2.yaml"
out=$("$cli" config validate "$tmp/bad2.yaml" 2>&1) && fail "radius_m with profile authors_exact validated"
expect "$out" "planners.Exact.radius_m: not used by profile authors_exact"
# custom chooses them.
sed 's/profile: authors_code, iterations: 200/profile: custom, step_m: 0.5/' \
  "$tmp/exp.yaml" >"$tmp/custom.yaml"
printed=$("$cli" config print "$tmp/custom.yaml") || fail "config print of profile custom exited $?"
expect "$printed" "step_m: 0.5"
echo "ok"
