# The first 8000 iterations of the shipped DeepOrField model (models/deeporfield.pt, continued to
# 14000 by deeporfield_long.yaml): the CPU-lean SalsaNext (16 channels on an
# 8x coarser internal grid, 74 k parameters) with all three inputs, trained on eight simulated
# towns of seeds no ablation config uses (both styles, HDL-64E and Livox Mid-360), validated on a
# ninth. `orfield train configs/train/deeporfield.yaml --out runs/train_deeporfield`
# (docs/deep-field.md gives the time and loss it reached on a 2-core machine).
name: deeporfield
description: CPU-lean DeepOrField, inputs bev + initial + distance.
seed: 0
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
  validation: {config: ../sim/suburban.yaml, seed: 201, frames: 200}
  validation_samples: 32
  pool_frames: 128
  uses_per_frame: 8
  workers: 1
  full_scans: 6
  town_cache: ../../runs/train_towns   # recorded once, shared by every training config
labels:
  shift_m: 16.0
  p_augment: 0.5
optimiser:
  iterations: 8000
  batch_size: 8
  lr: 1.0e-3
  head_lr: 1.0e-4
  weight_decay: 1.0e-4
  poly_power: 0.9
  grad_clip: 1.0
run:
  threads: 1
  log_every: 20
  validate_every: 200
  checkpoint_every: 100
