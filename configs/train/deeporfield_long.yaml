# The shipped DeepOrField model (models/deeporfield.pt): configs/train/deeporfield.yaml trained to
# 8000 iterations, then continued from that checkpoint to 14000 with this config (the poly
# schedule re-stretched to 14000, so the learning rate rises once at 8000). Same network, towns
# and validation town as deeporfield.yaml; only the iteration count differs. The two steps:
#   orfield train configs/train/deeporfield.yaml --out runs/train_deeporfield        (44 min)
#   mkdir runs/train_deeporfield_long
#   cp runs/train_deeporfield/{checkpoint.pt,train.jsonl} runs/train_deeporfield_long/
#   orfield train configs/train/deeporfield_long.yaml --out runs/train_deeporfield_long --resume
# (32 min on 2 cores; docs/deep-field.md has the losses and results).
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
  iterations: 14000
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
