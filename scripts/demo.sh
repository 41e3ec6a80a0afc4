#!/usr/bin/env bash
# `make demo`: the main job on an embedded default. Until the simulator and the ablation runner
# land it runs the template pipeline end to end: list the plugins, validate the shipped example
# config, and dry-run it into runs/latest/.
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/bin/orfield
[ -x "$cli" ] || { echo "demo: $cli is missing (run make build)" >&2; exit 1; }
config=configs/examples/template.yaml

echo "== plugins"
"$cli" plugins list
echo "== validate $config"
"$cli" config validate "$config"
echo "== run"
"$cli" run "$config" --out runs
echo "== results (runs/latest/)"
cat runs/latest/summary.md
