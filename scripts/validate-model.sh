#!/usr/bin/env bash
# Model selection for the learned field: runs every configs/validation/*.yaml (towns that no
# training config trains on and no ablation config evaluates on) with the `deep` field source
# reading MODEL instead of the shipped model, and prints each town's ADE/FDE rows at 10 m and
# 20 m. Choose between trained models on these rows, never on configs/ablation/.
# Usage: scripts/validate-model.sh MODEL.pt OUT_DIR [extra `orfield ablate` flags, e.g. --only DOr]
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/bin/orfield
[ -x "$cli" ] || { echo "validate-model: $cli is missing (run make build)" >&2; exit 1; }
[ $# -ge 2 ] || { echo "usage: $0 MODEL.pt OUT_DIR [ablate flags...]" >&2; exit 2; }
model=$(realpath "$1")
out="$2"
shift 2
[ -f "$model" ] || { echo "validate-model: $model does not exist" >&2; exit 1; }
mkdir -p "$out"
sim=$(realpath configs/sim)
for config in configs/validation/*.yaml; do
  name=$(basename "$config" .yaml)
  # The config with absolute sim paths and the deep source reading MODEL.
  sed -e "s|config: \.\./sim/|config: $sim/|" \
      -e "s|^  DOr: *{plugin: deep}|  DOr: {plugin: deep, model: $model}|" "$config" > "$out/$name.yaml"
  grep -q "model: $model" "$out/$name.yaml" ||
    { echo "validate-model: $config has no 'DOr: {plugin: deep}' line to point at the model" >&2; exit 1; }
  "$cli" ablate "$out/$name.yaml" --out "$out/$name" --no-progress --log-level warn "$@" > "$out/$name.log"
  echo "== $name ($model)"
  sed -n '/^## ADE at 10 m/,/^## FDE at 10 m/p;/^## ADE at 20 m/,/^## FDE at 20 m/p' "$out/$name/summary.md" |
    grep -E '^\| (sequence|all) '
done
