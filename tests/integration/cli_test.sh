#!/usr/bin/env bash
# CLI checks, one case per ctest test: cli_test.sh CASE ORFIELD_BINARY
set -uo pipefail
case_name=$1
cli=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect "haystack" "needle"
  grep -qF -- "$2" <<<"$1" || { echo "$1"; fail "expected output to contain: $2"; }
}

case "$case_name" in
  plugins_list)
    out=$("$cli" plugins list) || fail "plugins list exited $?"
    expect "$out" "planner"
    expect "$out" "template"
    expect "$out" "$(cd "$(dirname "$cli")/.." && pwd)/lib/orfield/plugins/orfield_plugin_template.so"
    ;;
  plugins_info)
    out=$("$cli" plugins info template) || fail "plugins info exited $?"
    expect "$out" "length_m"
    expect "$out" "[0.5, 200]"
    expect "$out" "defaults (YAML):"
    expect "$out" "step_m: 0.5"
    out=$("$cli" plugins info no_such_type 2>&1) && fail "unknown type must exit non-zero"
    expect "$out" "unknown plugin type 'no_such_type'"
    ;;
  validate_misspelled)
    printf 'planners:\n  Straight:\n    plugin: template\n    lenght_m: 3\n' > "$tmp/bad.yaml"
    out=$("$cli" config validate "$tmp/bad.yaml" 2>&1) && fail "validate must exit non-zero"
    expect "$out" "$tmp/bad.yaml:4:5: planners.Straight.lenght_m: unknown key (did you mean 'length_m'?)"
    printf 'planners: [' > "$tmp/broken.yaml"
    out=$("$cli" config validate "$tmp/broken.yaml" 2>&1) && fail "broken YAML must exit non-zero"
    expect "$out" "malformed YAML"
    ;;
  validate_duplicate_key)
    printf 'planners:\n  Bez: {plugin: field_bezier}\n  Bez: {plugin: template}\n' > "$tmp/dup.yaml"
    out=$("$cli" config validate "$tmp/dup.yaml" 2>&1) && fail "a repeated id must exit non-zero"
    expect "$out" "$tmp/dup.yaml:3: duplicate key 'Bez' (first at line 2)"
    ;;
  shipped_configs)
    # Experiment configs; configs/train/*.yaml are training configs (learn_test TrainConfig.ShippedConfigsLoad).
    # A config whose replay root (../shared/data) is absent here is not skipped: validate must
    # then fail naming the folder (issue 15 item 4: validate checks the data the run reads).
    n=0
    while IFS= read -r f; do
      n=$((n + 1))
      root=$(grep -oE '^\s*root:\s*[^ #]+' "$f" | head -1 | sed -E 's/^\s*root:\s*//')
      [ -n "$root" ] && root=$(cd "$(dirname "$f")" && realpath -m "$root")
      if [ -n "$root" ] && [ ! -d "$root" ]; then
        echo "DATA ABSENT: $f reads $root, which is missing here: validate must fail naming it"
        out=$("$cli" config validate "$f" 2>&1)
        rc=$?
        [ "$rc" -eq 1 ] && grep -qF "$root" <<<"$out" || fail "$f exited $rc without naming $root: $out"
        continue
      fi
      "$cli" config validate "$f" || fail "$f does not validate"
    done < <(find configs -name '*.yaml' -not -path 'configs/sim/*' -not -path 'configs/train/*' | sort)
    [ "$n" -gt 0 ] || fail "no configs found"
    ;;
  run)
    "$cli" run configs/examples/template.yaml --out "$tmp/runs" --log-level warn || fail "run exited $?"
    for f in config.yaml results.csv summary.md; do
      [ -s "$tmp/runs/latest/$f" ] || fail "missing $f in the run folder"
    done
    expect "$(cat "$tmp/runs/latest/results.csv")" "planner,Straight,template,exact_solution,41,20"
    ;;
  help)
    for sub in "" "plugins" "plugins list" "plugins info" "config" "config validate" "config print" \
               "osm" "osm info" "osm register" "dataset" "dataset build" "run" "ablate" "merge" \
               "route-error" "drive" "slurm" "render" "simulate" "robustness" "train"; do
      # shellcheck disable=SC2086
      out=$("$cli" $sub --help) || fail "--help of '$sub' exited $?"
      expect "$out" "Examples:"
    done
    ;;
  ablate)
    out=$("$cli" ablate configs/ablation/demo.yaml --frames 0:30:10 --out "$tmp/run" --no-progress \
          --log-level warn) || fail "ablate exited $?"
    expect "$out" "frames evaluated: 3"
    for f in results.csv metrics.jsonl summary.md summary.tex timing.md config.yaml viz/fused_00.png; do
      [ -s "$tmp/run/$f" ] || fail "missing $f in the run folder"
    done
    expect "$(head -1 "$tmp/run/results.csv")" "sequence,frame,field,planner,category,status,ade_10m"
    [ "$(wc -l < "$tmp/run/results.csv")" -eq 37 ] || fail "expected 36 rows (3 frames x 12 pairs)"
    expect "$(cat "$tmp/run/summary.md")" "| sequence | Mo | Di/RRT |"
    # Again with the same --out: everything is resumed, nothing duplicated.
    out=$("$cli" ablate configs/ablation/demo.yaml --frames 0:30:10 --out "$tmp/run" --no-progress \
          --log-level warn) || fail "resume exited $?"
    expect "$out" "frames evaluated: 0 (resumed: 3), rows: 36"
    ;;
  ablate_bad_input)
    printf 'driver: {plugin: sim, frames: 2}\nfields:\n  Ne: {plugin: nearest}\nplanners:\n  Bez: {plugin: field_bezier}\nablation: [[Nee, Bez]]\n' > "$tmp/bad.yaml"
    out=$("$cli" ablate "$tmp/bad.yaml" --out "$tmp/r" 2>&1) && fail "a missing field id must fail"
    expect "$out" "field id 'Nee' is not defined under fields:"
    out=$("$cli" ablate configs/ablation/demo.yaml --only Nope --out "$tmp/r2" 2>&1) && fail "--only Nope must fail"
    expect "$out" "--only 'Nope' matches no field id, planner id or method"
    [ ! -e "$tmp/r2" ] || fail "a refused run must not create its folder"
    out=$("$cli" ablate configs/ablation/demo.yaml --frames 5:2 --out "$tmp/r3" 2>&1) && fail "--frames 5:2 must fail"
    expect "$out" "--frames '5:2'"
    # Nothing done is no success: frames past the end, with the default folder, leave no folder
    # and no runs/latest behind.
    cfg="$PWD/configs/ablation/demo.yaml"
    out=$(cd "$tmp" && "$cli" ablate "$cfg" --frames 99999: --no-progress 2>&1) && fail "--frames past the end must fail"
    expect "$out" "no frame was evaluated: --frames 99999:"
    [ -z "$(ls -A "$tmp/runs" 2>/dev/null)" ] || fail "a run that evaluated nothing left $(ls "$tmp/runs")"
    printf 'driver: {plugin: sim, frames: 2}\nfields:\n  Ne: {plugin: nearest}\nplanners:\n  Bez: {plugin: field_bezier}\nablation: [[none, Bez]]\n' > "$tmp/allfail.yaml"
    out=$("$cli" ablate "$tmp/allfail.yaml" --out "$tmp/allfail" --no-progress 2>&1) && fail "a run whose every row failed must fail"
    expect "$out" "every row failed"
    out=$("$cli" simulate configs/sim/european.yaml --out "$tmp/sim0" --frames 0 2>&1) && fail "simulate --frames 0 must fail"
    expect "$out" "--frames '0': a single number N is the first N frames (0:N) and must be >= 1"
    out=$("$cli" merge "$tmp" --out "$tmp/m" 2>&1) && fail "merging a non-run folder must fail"
    expect "$out" "run.json: missing"
    ;;
  drive_smoke)
    # The online test's smoke version: the small town, two methods, 20 simulated seconds each.
    out=$("$cli" drive configs/drive/smoke.yaml --time-limit 20 --out "$tmp/drive" --no-progress \
          --log-level warn) || fail "drive exited $?"
    expect "$out" "drives: 2 run, 0 resumed, 0 failed, 2 in the folder"
    for f in drive.csv drive.jsonl summary.md coverage_small.png map_small.png config.yaml run.json; do
      [ -s "$tmp/drive/$f" ] || fail "missing $f in the drive folder"
    done
    [ "$(wc -l < "$tmp/drive/drive.csv")" -eq 3 ] || fail "expected 2 drives in drive.csv"
    expect "$(head -1 "$tmp/drive/drive.csv")" "method,scene,start,status,end,distance_m"
    expect "$(cat "$tmp/drive/summary.md")" "IOr/Bez"
    # Again with the same --out: both drives are resumed, none repeated.
    out=$("$cli" drive configs/drive/smoke.yaml --time-limit 20 --out "$tmp/drive" --no-progress \
          --log-level warn) || fail "resume exited $?"
    expect "$out" "drives: 0 run, 2 resumed, 0 failed, 2 in the folder"
    # The recorded config re-runs from another folder (absolute scene paths).
    (cd "$tmp" && "$cli" config validate "$tmp/drive/config.yaml" >/dev/null) || fail "config.yaml does not validate elsewhere"
    ;;
  rerun_from_anywhere)
    # A run folder is self-describing: its config.yaml re-runs from any folder and gives the
    # same rows; run.json names the plugin libraries that ran and the source revision.
    "$cli" ablate configs/ablation/demo.yaml --frames 0:6 --out "$tmp/run" --no-progress \
      --log-level warn >/dev/null || fail "ablate exited $?"
    cfg=$(cat "$tmp/run/config.yaml")
    expect "$cfg" "config: $PWD/configs/sim/european.yaml"    # absolute driver config
    expect "$cfg" "sensor_height_m: "                          # observation: defaults merged
    expect "$cfg" "window_half_m: "                            # evaluation: defaults merged
    expect "$cfg" "prior_variance_m2: "                        # evaluation.fusion defaults too
    run_json="$tmp/run/run.json"
    rev=$(jq -r .source_revision "$run_json")
    if [ "$rev" != unknown ]; then
      git cat-file -e "$rev^{commit}" 2>/dev/null || fail "source_revision '$rev' is not a commit here"
    fi
    for type in sim field_rrt_star field_bezier rrt_star deep masked; do
      lib=$(jq -r --arg t "$type" '.plugins[] | select(.type == $t) | .library' "$run_json")
      [ -f "$lib" ] || fail "run.json names no library file for $type: '$lib'"
      sha=$(jq -r --arg t "$type" '.plugins[] | select(.type == $t) | .sha256' "$run_json")
      [ "$sha" = "$(sha256sum "$lib" | cut -d' ' -f1)" ] || fail "sha256 of $lib: run.json has $sha"
      [ -n "$(jq -r --arg t "$type" '.plugins[] | select(.type == $t) | .fingerprint' "$run_json")" ] \
        || fail "no fingerprint for $type"
    done
    # The same rows need the planners' iterations to bind, not evaluation.time_budget_ms (100 ms,
    # which a loaded machine reaches): the compared pair of runs gets a 10 s budget.
    sed 's/^\(  time_budget_ms:\) 100$/\1 10000/' "$tmp/run/config.yaml" > "$tmp/unbounded.yaml"
    grep -qx "  time_budget_ms: 10000" "$tmp/unbounded.yaml" || fail "no 'time_budget_ms: 100' in config.yaml"
    "$cli" ablate "$tmp/unbounded.yaml" --frames 0:6 --out "$tmp/run_a" --no-progress \
      --log-level error >/dev/null || fail "ablate of the unbounded config exited $?"
    mkdir "$tmp/elsewhere"
    (cd "$tmp/elsewhere" && "$cli" ablate "$tmp/run_a/config.yaml" --frames 0:6 --out "$tmp/rerun" \
      --no-progress --log-level warn >/dev/null) || fail "re-running the run's config.yaml from another folder failed"
    strip='del(.times) | del(.. | .time_ms?, .iterations?)'
    a=$(jq -cS "$strip" "$tmp/run_a/metrics.jsonl" | sort)
    b=$(jq -cS "$strip" "$tmp/rerun/metrics.jsonl" | sort)
    [ "$(wc -l <<<"$a")" -eq 72 ] || fail "expected 72 rows (6 frames x 12 pairs)"
    [ "$a" = "$b" ] || { diff <(echo "$a") <(echo "$b") | head -20; fail "the re-run's rows differ"; }
    ;;
  cli_rough_edges)
    # One set of exit codes: 2 for every bad command line, whichever layer notices it.
    out=$("$cli" abalte configs/ablation/demo.yaml 2>&1); rc=$?
    [ "$rc" -eq 2 ] || fail "unknown command exited $rc, not 2"
    expect "$out" "unknown command 'abalte' (did you mean 'ablate'?)"
    out=$("$cli" config valdate x.yaml 2>&1); rc=$?
    [ "$rc" -eq 2 ] || fail "unknown nested command exited $rc, not 2"
    expect "$out" "orfield config: unknown command 'valdate' (did you mean 'validate'?)"
    for args in "ablate" "ablate a.yaml --no-such-option" "merge" "plugins info a b c" \
                "--log-level loud plugins list"; do
      # shellcheck disable=SC2086
      out=$("$cli" $args 2>&1); rc=$?
      [ "$rc" -eq 2 ] || { echo "$out"; fail "'orfield $args' exited $rc, not 2"; }
    done
    out=$("$cli" render --sequence "$tmp" --frame -1 2>&1); rc=$?
    [ "$rc" -eq 2 ] || fail "render --frame -1 exited $rc, not 2"
    expect "$out" "--frame"
    grep -q 18446744073709551615 <<<"$out" && fail "render --frame -1 printed a wrapped-around index"
    # --frames N is the first N frames everywhere (ablate as simulate).
    out=$("$cli" ablate configs/ablation/demo.yaml --only Ne/Bez --frames 2 --out "$tmp/f2" \
          --no-progress --log-level warn) || fail "ablate --frames 2 exited $?"
    expect "$out" "frames evaluated: 2"
    out=$("$cli" simulate configs/sim/european.yaml --out "$tmp/sim" --frames 10:20 2>&1); rc=$?
    [ "$rc" -eq 2 ] || fail "simulate --frames 10:20 exited $rc, not 2"
    expect "$out" "only 0:N or N"
    # The group commands' and osm info's examples run as written, from any folder (with the
    # repository's configs beside it): the file osm info names is one an example writes.
    for group in osm config plugins dataset; do
      expect "$("$cli" $group --help)" "Examples:"
    done
    ln -s "$PWD/configs" "$tmp/configs"
    while IFS= read -r line; do
      # shellcheck disable=SC2086
      (cd "$tmp" && "$cli" ${line#orfield } >/dev/null) || fail "the example '$line' failed"
    done < <("$cli" osm info --help | sed -n 's/^  \(orfield .*\)$/\1/p')
    ;;
  demo_categories)
    # Issue 15 item 9: the demo's drive holds every manoeuvre category, so its summary's
    # per-category rows tell the methods apart. One cheap method on every third frame of the
    # demo's selection (scripts/demo.sh: --frames 0:600) is enough to see the categories.
    config=configs/ablation/demo_manoeuvres.yaml
    grep -q '^frames=0:600 ' scripts/demo.sh || fail "scripts/demo.sh no longer runs --frames 0:600"
    "$cli" ablate "$config" --only IOr/Bez --frames 0:600:3 --out "$tmp/demo" --log-level warn \
      >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "the demo config did not run"; }
    table=$(sed -n '/^## By category at 20 m/,/^| all /p' "$tmp/demo/summary.md")
    for c in keep_straight turn_left turn_right uturn_left uturn_right; do
      n=$(awk -F'|' -v c=" $c " '$2 == c {gsub(/ /, "", $3); print $3}' <<<"$table")
      echo "$c: ${n:-missing} frames"
      [ -n "$n" ] && [ "$n" -gt 0 ] || { echo "$table"; fail "the demo has no $c frame"; }
    done
    ;;
  no_march_native)
    [ -f "$cli" ] || fail "no $cli"
    flag="-march=""native"  # spelled in two parts so that repository greps for the flag stay clean
    if grep -q -- "$flag" "$cli"; then fail "$flag in the build: it breaks the plugin ABI"; fi
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "PASS: $case_name"
