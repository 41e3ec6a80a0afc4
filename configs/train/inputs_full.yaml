# The paper's input ablation (Table "ablations2"): Full (bev, initial, distance), trained with the same short budget
# and the shipped model's labels and loss (recipe v2 E) as the other two inputs_*.yaml models (models/ablation/, configs/ablation/paper_inputs.yaml).
# `orfield train configs/train/inputs_full.yaml --out runs/train_inputs_full`
name: inputs_full
description: Input ablation, Full (bev, initial, distance).
seed: 0
network:
  architecture: salsanext_lean      # base_channels 16, downsample 8, depth 1, context_blocks 2
  inputs: full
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
  field: route_tangent      # the shipped model's recipe (v2 E, docs/deep-field.md)
  p_augment: 0.5
optimiser:
  iterations: 1500
  batch_size: 8
  lr: 1.0e-3
  head_lr: 1.0e-4
  weight_decay: 1.0e-4
  poly_power: 0.9
  grad_clip: 1.0
  ego_weight: 4.0           # as the shipped model: the loss x4 within 20 m of the ego
  ego_radius_m: 20.0
run:
  threads: 1
  log_every: 20
  validate_every: 100
  checkpoint_every: 100
