# Recipe v2, variant A (docs/deep-field.md, experiment log; not shipped): the shipped
# 14000-iteration model of deeporfield.yaml + deeporfield_long.yaml, fine-tuned with:
#   * eight more training towns, four of them dense (configs/sim/demo_town.yaml style: short
#     blocks, diagonal roads, roundabouts, acute junctions), none an evaluation or model-selection
#     town (tests TrainConfig.*Town*);
#   * 256 validation samples (was 32) and the weights of the lowest validation loss (keep_best).
# `scripts/train-deeporfield.sh OUT --finetune configs/train/deeporfield_finetune.yaml` runs it
# on top of a from-scratch reproduction of the shipped model.
#   orfield train configs/train/deeporfield_finetune.yaml --out runs/train_deeporfield_finetune
name: deeporfield
description: CPU-lean DeepOrField, inputs bev + initial + distance.
seed: 3
network:
  architecture: salsanext_lean      # base_channels 16, downsample 8, depth 1, context_blocks 2
  inputs: full                      # bev, initial, distance
data:
  towns:
    - {config: ../sim/european.yaml, seed: 101, frames: 400}
    - {config: ../sim/european.yaml, seed: 102, frames: 400}
    - {config: ../sim/european.yaml, seed: 103, frames: 400, lidar: livox_mid360}
    - {config: ../sim/european.yaml, seed: 104, frames: 400}
    - {config: ../sim/suburban.yaml, seed: 105, frames: 400}
    - {config: ../sim/suburban.yaml, seed: 106, frames: 400}
    - {config: ../sim/suburban.yaml, seed: 107, frames: 400, lidar: livox_mid360}
    - {config: ../sim/suburban.yaml, seed: 108, frames: 400}
    - {config: ../sim/demo_town.yaml, seed: 111, frames: 300}
    - {config: ../sim/demo_town.yaml, seed: 112, frames: 300}
    - {config: ../sim/demo_town.yaml, seed: 113, frames: 300, lidar: livox_mid360}
    - {config: ../sim/demo_town.yaml, seed: 114, frames: 300}
    - {config: ../sim/european.yaml, seed: 121, frames: 300}
    - {config: ../sim/european.yaml, seed: 122, frames: 300}
    - {config: ../sim/suburban.yaml, seed: 123, frames: 300}
    - {config: ../sim/suburban_kitti.yaml, seed: 124, frames: 300}
  validation: {config: ../sim/suburban.yaml, seed: 201, frames: 200}
  validation_samples: 256
  pool_frames: 160
  uses_per_frame: 8
  workers: 1
  full_scans: 6
  town_cache: ../../runs/train_towns   # recorded once, shared by every training config
labels:
  shift_m: 16.0
  p_augment: 0.5
optimiser:
  init_from: ../../models/checkpoints/deeporfield_14000.pt   # the 14000-iteration model (step 2)
  iterations: 3000
  batch_size: 8
  lr: 5.0e-4
  head_lr: 5.0e-5
  weight_decay: 1.0e-4
  poly_power: 0.9
  grad_clip: 1.0
run:
  threads: 1
  log_every: 20
  validate_every: 250
  checkpoint_every: 100
  keep_best: true
