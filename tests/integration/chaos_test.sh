#!/usr/bin/env bash
# Chaos test (issue 16): an ablation killed with SIGKILL at random moments loses and duplicates
# nothing. The demo ablation (configs/ablation/demo.yaml, 12 pairs) on its first 40 frames runs
# once uninterrupted; a second run in another folder is killed (kill -9, by its own pid) three
# times, each a random 0-2.5 s after that run completed its first new frame (so every kill lands
# after progress, however loaded the machine), and resumed with the same --out each time, then
# run to its end. metrics.jsonl of both must hold the same rows apart from the `times` object,
# every (frame, pair) exactly once. Bounded: every run is under `timeout`, the whole test under
# ctest's TIMEOUT. The planners' time budget is raised so that the rows depend on the frames only,
# not on the machine's load (below). Usage: chaos_test.sh ORFIELD_BINARY
set -uo pipefail
cli=$1
config=configs/ablation/demo.yaml
frames=0:40
tmp=$(mktemp -d)
pid=
cleanup() {
  [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v jq > /dev/null || fail "jq is needed (apt-get install jq)"

ablate() {  # ablate OUT: one run to its end
  local log="$tmp/log_$(basename "$1")" rc
  timeout 300 "$cli" ablate "$config" --out "$1" --frames "$frames" --no-progress > "$log" 2>&1
  rc=$?
  [ "$rc" -eq 0 ] || { tail -5 "$log"; fail "ablate $1 exited $rc"; }
}
rows() { [ -f "$1/metrics.jsonl" ] && wc -l < "$1/metrics.jsonl" || echo 0; }

# Rows must not depend on the machine's load: every planner stops at its iterations or at
# evaluation.time_budget_ms, whichever comes first, and a loaded machine reaches the demo's 100 ms
# (a CI run did: one FS-IOr/RRT row differed). So both runs use the demo's own run-folder config
# (absolute paths, every default merged) with a 10 s budget: the iterations always bind.
timeout 300 "$cli" ablate "$config" --out "$tmp/probe" --frames 0:1 --no-progress --log-level warn \
  > "$tmp/log_probe" 2>&1 || { tail -5 "$tmp/log_probe"; fail "the one-frame probe run failed"; }
sed 's/^\(  time_budget_ms:\) 100$/\1 10000/' "$tmp/probe/config.yaml" > "$tmp/demo.yaml"
grep -qx "  time_budget_ms: 10000" "$tmp/demo.yaml" || fail "no 'time_budget_ms: 100' in the probe's config.yaml"
config=$tmp/demo.yaml

ablate "$tmp/whole"
expected=$(rows "$tmp/whole")
[ "$expected" -eq 480 ] || fail "the uninterrupted run wrote $expected rows, not 40 frames x 12 pairs"
pairs=12

killed_mid_run=0
for round in 1 2 3; do
  # One more whole frame than the folder holds now (a resume drops a partial frame's rows).
  target=$(( ($(rows "$tmp/chaos") / pairs + 1) * pairs ))
  "$cli" ablate "$config" --out "$tmp/chaos" --frames "$frames" --no-progress \
      > "$tmp/log_chaos_$round" 2>&1 &
  pid=$!
  # The kill moment is counted from this run's first new whole frame, not from a clock: on a
  # loaded machine setup and the first frame take seconds, and a kill before any progress proves
  # nothing.
  for _ in $(seq 1 1200); do  # setup (plugins, the deep model) and one frame within 120 s
    [ "$(rows "$tmp/chaos")" -ge "$target" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  ms=$((RANDOM % 2501))
  sleep "$((ms / 1000)).$(printf '%03d' $((ms % 1000)))"
  if kill -9 "$pid" 2>/dev/null; then
    wait "$pid" 2>/dev/null
    n=$(rows "$tmp/chaos")
    echo "round $round: killed $ms ms after its first new frame, $n of $expected rows in the folder"
    [ "$n" -lt "$expected" ] && killed_mid_run=$((killed_mid_run + 1))
  else
    wait "$pid"; rc=$?
    echo "round $round: the run ended (exit $rc) before the kill at $ms ms"
    [ "$rc" -eq 0 ] || { tail -5 "$tmp/log_chaos_$round"; fail "round $round exited $rc"; }
  fi
  pid=
done
[ "$killed_mid_run" -gt 0 ] || fail "no kill hit a running ablation (more frames needed)"
ablate "$tmp/chaos"
grep -q "resumed: [1-9]" "$tmp/log_chaos" || { cat "$tmp/log_chaos"; fail "the last run resumed nothing"; }

key='"\(.frame) \(.pair)"'
dups=$(jq -r "$key" "$tmp/chaos/metrics.jsonl" | sort | uniq -d | head -3)
[ -z "$dups" ] || fail "(frame, pair) written more than once: $dups"
[ "$(rows "$tmp/chaos")" -eq "$expected" ] || fail "$(rows "$tmp/chaos") rows after the kills, expected $expected"
jq -cS 'del(.times)' "$tmp/whole/metrics.jsonl" | sort > "$tmp/whole.rows"
jq -cS 'del(.times)' "$tmp/chaos/metrics.jsonl" | sort > "$tmp/chaos.rows"
if ! cmp -s "$tmp/whole.rows" "$tmp/chaos.rows"; then
  python3 - "$tmp/whole.rows" "$tmp/chaos.rows" <<'PY'  # the first differing rows, key by key
import json, sys
def leaves(x, path=""):
    if isinstance(x, dict):
        for k, v in x.items():
            yield from leaves(v, path + "." + k)
    else:
        yield path, x
a, b = ([json.loads(l) for l in open(f)] for f in sys.argv[1:3])
key = lambda r: (r["frame"], r["pair"])
b_by = {key(r): r for r in b}
shown = 0
for r in a:
    o = b_by.get(key(r))
    if o == r:
        continue
    print("frame %s pair %s:" % key(r), "missing" if o is None else "")
    if o is not None:
        la, lb = dict(leaves(r)), dict(leaves(o))
        for k in sorted(set(la) | set(lb)):
            if la.get(k) != lb.get(k):
                print("  %s: %s (uninterrupted) vs %s" % (k, str(la.get(k))[:80], str(lb.get(k))[:80]))
    shown += 1
    if shown == 3:
        break
PY
  fail "rows differ from the uninterrupted run"
fi
echo "PASS: $killed_mid_run of 3 kills mid-run, $expected rows identical to the uninterrupted run apart from times"
