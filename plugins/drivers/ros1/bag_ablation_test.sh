#!/usr/bin/env bash
# The ros1 driver's bag mode gives the ablation rows of the sequence the bag came from:
#   bag_ablation_test.sh ORFIELD_CLI ORFIELD_BAG
# `orfield simulate` writes 8 frames of the small European town, `orfield-bag write` converts
# them, and `orfield ablate` runs the same methods (IOr./Bez, Ne./Bez, Mo.) with the replay driver
# on the sequence and the ros1 driver on the bag. The rows must be equal except the times (numbers
# to 1e-6: the poses go through tf quaternions). Every step has a timeout; the temporary folder
# is removed on exit.
set -uo pipefail
cli=$(realpath "$1")
bagtool=$(realpath "$2")
src_dir=$(cd "$(dirname "$0")/../../.." && pwd)
tmp=$(mktemp -d /tmp/orfield_ros1_bag.XXXXXX)
[ "${ORFIELD_KEEP_TMP:-0}" = 1 ] || trap 'rm -rf "$tmp"' EXIT  # ORFIELD_KEEP_TMP=1 keeps it
fail() { echo "FAIL: $*"; exit 1; }

timeout 120 "$cli" simulate "$src_dir/configs/sim/european.yaml" --out "$tmp/sim" --frames 8 \
  >"$tmp/sim.txt" 2>&1 || { cat "$tmp/sim.txt"; fail "orfield simulate exited non-zero"; }
timeout 60 "$bagtool" write "$tmp/sim/sequences/00" "$tmp/00.bag" >"$tmp/bag.txt" 2>&1 ||
  { cat "$tmp/bag.txt"; fail "orfield-bag write exited non-zero"; }
cat "$tmp/bag.txt"

write_config() {  # NAME DRIVER
  cat >"$tmp/$1.yaml" <<YAML
name: $1
seed: 7
driver: $2
observation: {free_space: labels, route_alignment: causal}
evaluation: {metrics: paper, time_budget_ms: 100, viz_every: 0}
fields:
  IOr: {plugin: initial}
  Ne: {plugin: nearest}
planners:
  Bez: {plugin: field_bezier}
  Mo: {plugin: rrt_star}
ablation: [[IOr, Bez], [Ne, Bez], [none, Mo]]
YAML
}
write_config replay "{plugin: replay, root: $tmp/sim, sequence: \"00\"}"
write_config ros1 "{plugin: ros1, bag: $tmp/00.bag, sequence: \"00\"}"
for name in replay ros1; do
  timeout 300 "$cli" ablate "$tmp/$name.yaml" --out "$tmp/run_$name" --no-progress --log-level warn \
    >"$tmp/$name.txt" 2>&1 || { cat "$tmp/$name.txt"; fail "orfield ablate ($name) exited non-zero"; }
done

python3 - "$tmp/run_replay/metrics.jsonl" "$tmp/run_ros1/metrics.jsonl" <<'PY' || fail "rows differ"
import json, math, sys
def rows(path):
    out = []
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            r.pop("times", None)
            out.append(r)
    return sorted(out, key=lambda r: (r["sequence"], r["frame"], r["pair"]))
def same(a, b, where):
    if isinstance(a, float) or isinstance(b, float):
        if isinstance(a, (int, float)) and isinstance(b, (int, float)):
            if (math.isnan(a) and math.isnan(b)) or math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-6):
                return True
        sys.exit(f"{where}: {a!r} (replay) vs {b!r} (ros1 bag)")
    if isinstance(a, dict) and isinstance(b, dict):
        if a.keys() != b.keys():
            sys.exit(f"{where}: keys {sorted(a)} vs {sorted(b)}")
        return all(same(a[k], b[k], f"{where}.{k}") for k in a)
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            sys.exit(f"{where}: {len(a)} vs {len(b)} items")
        return all(same(x, y, f"{where}[{i}]") for i, (x, y) in enumerate(zip(a, b)))
    if a != b:
        sys.exit(f"{where}: {a!r} (replay) vs {b!r} (ros1 bag)")
    return True
a, b = rows(sys.argv[1]), rows(sys.argv[2])
if not a:
    sys.exit("no rows from the replay run")
if len(a) != len(b):
    sys.exit(f"{len(a)} replay rows vs {len(b)} ros1 bag rows")
for ra, rb in zip(a, b):
    same(ra, rb, f"frame {ra['frame']} {ra['pair']}")
planned = sum(1 for r in a if r.get("path"))
if planned == 0:
    sys.exit("no row has a path: the comparison would be vacuous")
statuses = sorted({r.get("status", "?") for r in a})
print(f"rows equal (times aside): {len(a)} rows, {planned} with a path, statuses {statuses}")
PY
echo "PASS"
