#!/usr/bin/env bash
# `make demo`: the main job on an embedded default. The sim driver builds a small seeded town
# (configs/sim/european.yaml, seed 7) and streams 300 simulated HDL-64E frames; every field
# source x planner pair of configs/ablation/demo.yaml runs over them in one process. Results and
# pictures land in runs/<time>_demo/, which runs/latest points at.
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/bin/orfield
[ -x "$cli" ] || { echo "demo: $cli is missing (run make build)" >&2; exit 1; }
config=configs/ablation/demo.yaml

echo "== validate $config"
"$cli" config validate "$config"
echo "== ablate (simulated town, every field x planner)"
start=$(date +%s)
"$cli" ablate "$config" --log-level warn
echo "== done in $(( $(date +%s) - start )) s; results in runs/latest/"
ls runs/latest/
echo
sed -n '1,40p' runs/latest/summary.md
echo "... (full tables: runs/latest/summary.md, pictures: runs/latest/viz/)"
