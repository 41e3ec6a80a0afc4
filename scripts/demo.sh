#!/usr/bin/env bash
# `make demo`: the main job on an embedded default. The sim driver builds a dense seeded town
# (configs/sim/demo_town.yaml, seed 7) and streams 600 simulated HDL-64E frames of a closed tour
# through straight roads, turns, a sharp junction and a roundabout; every field source x planner
# pair of configs/ablation/demo_manoeuvres.yaml runs on every frame in one process, so the
# summary's per-category rows tell the methods apart. Results, pictures and report.html (open it
# in a browser) land in runs/<time>_demo_manoeuvres/, which runs/latest points at.
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/bin/orfield
[ -x "$cli" ] || { echo "demo: $cli is missing (run make build)" >&2; exit 1; }
config=configs/ablation/demo_manoeuvres.yaml
frames=0:600  # the first 600 frames: every manoeuvre category

echo "== validate $config"
"$cli" config validate "$config"
echo "== ablate (simulated town, every field x planner, frames $frames)"
start=$(date +%s)
"$cli" ablate "$config" --frames "$frames" --log-level warn
echo "== done in $(( $(date +%s) - start )) s; results in runs/latest/"
ls runs/latest/
echo
sed -n '1,12p' runs/latest/summary.md
echo "..."
sed -n '/^## By category/,/^## Both/p' runs/latest/summary.md | sed '$d'
echo "... (full tables: runs/latest/summary.md, pictures: runs/latest/viz/;"
echo "     everything on one page: file://$PWD/runs/latest/report.html)"
