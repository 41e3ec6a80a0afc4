#!/usr/bin/env bash
# Reproduces the shipped DeepOrField model (models/deeporfield.pt + .json, also kept as
# models/checkpoints/deeporfield_14000.*) from scratch, in the two steps docs/deep-field.md
# describes, into runs/repro_deeporfield/ (about 76 min of training on 2 cores):
#   1. configs/train/deeporfield.yaml        8000 iterations from random weights
#   2. configs/train/deeporfield_long.yaml   the same run continued to 14000 (--resume)
# With --finetune CONFIG, a third step trains CONFIG (a recipe-v2 config of configs/train/) from
# this run's step 2 instead of the committed checkpoint its init_from names. Every step resumes
# when its folder holds a checkpoint, so a killed run goes on where it stopped.
# Usage: scripts/train-deeporfield.sh [OUT_DIR] [--finetune CONFIG]
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/bin/orfield
[ -x "$cli" ] || { echo "train-deeporfield: $cli is missing (run make build)" >&2; exit 1; }
out="${1:-runs/repro_deeporfield}"
finetune=""
if [ "${2:-}" = "--finetune" ]; then finetune="${3:?--finetune needs a config}"; fi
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

echo "train-deeporfield: the shipped model is $out/step2/model.pt (+ model.json)"
[ -n "$finetune" ] || exit 0

# Step 3 from this run's step 2: the config with init_from pointing at it (absolute paths).
step3_config="$out/$(basename "$finetune")"
sed -e "s|^  init_from: .*|  init_from: $(realpath "$out/step2/model.pt")|" \
    -e "s|\.\./sim/|$(realpath configs/sim)/|" \
    -e "s|town_cache: \.\./\.\./runs/train_towns|town_cache: $(realpath -m runs/train_towns)|" \
    "$finetune" > "$step3_config"
train "$step3_config" "$out/step3"
echo "train-deeporfield: the fine-tuned model is $out/step3/model.pt (+ model.json)"
