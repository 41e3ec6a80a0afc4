#!/usr/bin/env bash
# Reproduces the shipped DeepOrField model (models/deeporfield.pt + .json, also kept as
# models/checkpoints/deeporfield_14000.*) from scratch, in the two steps docs/deep-field.md
# describes, into runs/repro_deeporfield/ (about 76 min of training on 2 cores):
#   1. configs/train/deeporfield.yaml        8000 iterations from random weights
#   2. configs/train/deeporfield_long.yaml   the same run continued to 14000 (--resume)
# Each --finetune CONFIG (a recipe-v2 config of configs/train/, repeatable) adds a step that
# trains CONFIG from the previous step's model instead of the committed checkpoint its init_from
# names: step 3 from step 2, step 4 from step 3, ... Every step resumes when its folder holds a
# checkpoint, so a killed run goes on where it stopped.
# Usage: scripts/train-deeporfield.sh [OUT_DIR] [--finetune CONFIG]...
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/bin/orfield
[ -x "$cli" ] || { echo "train-deeporfield: $cli is missing (run make build)" >&2; exit 1; }
out="runs/repro_deeporfield"
if [ $# -gt 0 ] && [ "$1" != "--finetune" ]; then out="$1"; shift; fi
finetune=()
while [ $# -gt 0 ]; do
  [ "$1" = "--finetune" ] || { echo "train-deeporfield: unknown argument '$1'" >&2; exit 2; }
  [ -f "${2:-}" ] || { echo "train-deeporfield: --finetune needs a config file, got '${2:-}'" >&2; exit 2; }
  finetune+=("$2")
  shift 2
done
mkdir -p "$out"

# Trains CONFIG into DIR, resuming when DIR already holds a checkpoint.
train() {
  local config="$1" dir="$2"
  if [ -f "$dir/model.pt" ]; then echo "== $dir: done"; return; fi
  local resume=()
  [ -f "$dir/checkpoint.pt" ] && resume=(--resume)
  echo "== $config -> $dir ${resume[*]}"
  "$cli" train "$config" --out "$dir" --no-progress "${resume[@]}"
}

train configs/train/deeporfield.yaml "$out/step1"
if [ ! -f "$out/step2/checkpoint.pt" ]; then  # step 2 continues step 1's checkpoint
  mkdir -p "$out/step2"
  cp "$out/step1/checkpoint.pt" "$out/step1/train.jsonl" "$out/step2/"
fi
train configs/train/deeporfield_long.yaml "$out/step2"

echo "train-deeporfield: the 14000-iteration model is $out/step2/model.pt (+ model.json)"

# Steps 3, 4, ...: each config with init_from pointing at the previous step (absolute paths).
prev="$out/step2/model.pt"
step=3
for config in "${finetune[@]}"; do
  step_config="$out/step${step}_$(basename "$config")"
  sed -e "s|^  init_from: .*|  init_from: $(realpath "$prev")|" \
      -e "s|\.\./sim/|$(realpath configs/sim)/|" \
      -e "s|town_cache: \.\./\.\./runs/train_towns|town_cache: $(realpath -m runs/train_towns)|" \
      "$config" > "$step_config"
  grep -q "^  init_from: $(realpath "$prev")" "$step_config" ||
    { echo "train-deeporfield: $config has no optimiser.init_from line to point at $prev" >&2; exit 1; }
  train "$step_config" "$out/step$step"
  prev="$out/step$step/model.pt"
  step=$((step + 1))
done
echo "train-deeporfield: the last model is $prev (+ model.json)"
