#!/usr/bin/env bash
# Issue 15 item 5: `orfield run` (the dry run) works on every shipped experiment config, wrappers
# and route/free-space fields included. Sim and training configs are not experiments: each is
# checked as what it is by `orfield config validate` (named, with the reason). A config that
# reads a dataset whose folder is absent is not skipped: it must then fail naming the folder.
# newcomer_dry_run_test.sh ORFIELD_BINARY (run from the source root).
set -uo pipefail
cli=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
kind_of() {  # experiment | sim | train, from the top-level keys (as config validate tells them)
  if grep -qE '^(driver|fields|planners|ablation):' "$1"; then echo experiment
  elif grep -qE '^(network|optimiser|labels|trajectory):' "$1"; then echo train
  else echo sim; fi
}
# The dataset root a replay driver names (relative to the config's folder), or empty.
data_root_of() {
  local root
  root=$(grep -oE '^\s*root:\s*[^ #]+' "$1" | head -1 | sed -E 's/^\s*root:\s*//')
  [ -n "$root" ] && (cd "$(dirname "$1")" && realpath -m "$root")
}

n=0 failed=0
while IFS= read -r f; do
  kind=$(kind_of "$f")
  if [ "$kind" != experiment ]; then
    echo "NOT A DRY RUN: $f is a $kind config; checked with \`orfield config validate\` instead"
    "$cli" config validate "$f" || { echo "FAIL: $f ($kind config) does not validate"; failed=$((failed + 1)); }
    continue
  fi
  n=$((n + 1))
  root=$(data_root_of "$f")
  out=$("$cli" run "$f" --out "$tmp/runs" --log-level warn 2>&1)
  rc=$?
  if [ -n "$root" ] && [ ! -d "$root" ]; then
    echo "DATA ABSENT: $f reads $root, which is missing here: the dry run must fail naming it"
    if [ "$rc" -ne 1 ] || ! grep -qF "$root" <<<"$out"; then
      echo "$out"; echo "FAIL: $f exited $rc without naming $root"; failed=$((failed + 1))
    fi
    continue
  fi
  if [ "$rc" -ne 0 ]; then
    echo "$out"; echo "FAIL: orfield run $f exited $rc"; failed=$((failed + 1)); continue
  fi
  csv="$tmp/runs/latest/results.csv"
  if grep -q ',failed,' "$csv" || ! grep -q '^planner,' "$csv"; then
    cat "$csv"; echo "FAIL: $f: results.csv has a failed row or no planner row"; failed=$((failed + 1))
    continue
  fi
  echo "ok: $f ($(grep -c '^planner,' "$csv") planner row(s), $(grep -c '^field,' "$csv") field row(s)${root:+, data $root})"
done < <(find configs -name '*.yaml' | sort)
[ "$n" -ge 10 ] || fail "only $n experiment configs found under configs/"
[ "$failed" -eq 0 ] || fail "$failed config(s) failed"
echo PASS
