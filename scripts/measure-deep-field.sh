#!/usr/bin/env bash
# The measurements of docs/deep-field.md, "The shipped model since 2026-12-22": the shipped
# DeepOrField model (models/deeporfield.pt) against an older one (default: the 14000-iteration
# model in models/checkpoints/) on the evaluation configs, DOr. pairs only, one after the other
# in the same binary; the classic rows (IOr., Gr.'), robustness on three frames and the closed
# loop with compute time not counted. Every result lands under OUT_DIR (about 1 h on 2 cores).
# Usage: scripts/measure-deep-field.sh OUT_DIR [OLD_MODEL.pt]
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/bin/orfield
[ -x "$cli" ] || { echo "measure-deep-field: $cli is missing (run make build)" >&2; exit 1; }
[ $# -ge 1 ] || { echo "usage: $0 OUT_DIR [OLD_MODEL.pt]" >&2; exit 2; }
out="$1"
old=$(realpath "${2:-models/checkpoints/deeporfield_14000.pt}")
[ -f "$old" ] || { echo "measure-deep-field: $old does not exist" >&2; exit 1; }
mkdir -p "$out/old"
sim=$(realpath configs/sim)

# Runs "$@" with its output in $out/NAME.log, printing the name, exit status and seconds.
step() {
  local name="$1" t0=$SECONDS
  shift
  echo "== $(date +%T) $name"
  "$@" > "$out/$name.log" 2>&1 || { echo "   failed: see $out/$name.log" >&2; return 1; }
  echo "   $((SECONDS - t0)) s"
}

# The config with absolute sim paths and the deep source reading the old model.
oldConfig() {
  sed -e "s|config: \.\./sim/|config: $sim/|g" \
      -e "s|^  DOr: *{plugin: deep}|  DOr: {plugin: deep, model: $old}|" "configs/ablation/$1.yaml" \
      > "$out/old/$1.yaml"
  grep -q "model: $old" "$out/old/$1.yaml" ||
    { echo "measure-deep-field: configs/ablation/$1.yaml has no 'DOr: {plugin: deep}' line" >&2; exit 1; }
  echo "$out/old/$1.yaml"
}

for n in paper paper_main paper_kitti demo_manoeuvres; do
  step "${n}_new" "$cli" ablate "configs/ablation/$n.yaml" --only DOr --out "$out/${n}_new" --no-progress
  step "${n}_old" "$cli" ablate "$(oldConfig "$n")" --only DOr --out "$out/${n}_old" --no-progress
done
step paper_classic "$cli" ablate configs/ablation/paper.yaml --only IOr "Gr.'" --out "$out/paper_classic" --no-progress
step paper_kitti_classic "$cli" ablate configs/ablation/paper_kitti.yaml --only IOr "Gr.'" \
  --out "$out/paper_kitti_classic" --no-progress
step demo_manoeuvres_classic "$cli" ablate configs/ablation/demo_manoeuvres.yaml --only IOr/Bez Ne/Bez \
  --out "$out/demo_manoeuvres_classic" --no-progress
for case in demo:20 paper:100 demo_manoeuvres:114; do
  n=${case%%:*} frame=${case#*:}
  step "robustness_${n}_new" "$cli" robustness "configs/ablation/$n.yaml" --frame "$frame" --only DOr IOr \
    --out "$out/robustness_${n}_new"
  step "robustness_${n}_old" "$cli" robustness "$(oldConfig "$n")" --frame "$frame" --only DOr \
    --out "$out/robustness_${n}_old"
done
step drive "$cli" drive configs/drive/paper.yaml --only DOr IOr En --starts 1 --realtime-factor 0 \
  --out "$out/drive" --no-progress
echo "measure-deep-field: done; summaries in $out/*/summary.md and $out/robustness_*/robustness.md"
