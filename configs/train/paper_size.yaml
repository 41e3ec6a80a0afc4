# The paper-size network (SalsaNext, base 32, full resolution, 6.7 M parameters) on the same data
# as deeporfield.yaml, with about the same wall-clock budget on 2 cores (0.09 samples/s:
# 60 iterations x 4 = 240 samples in about 45 min). `orfield train configs/train/paper_size.yaml`
name: paper_size
description: The paper-size DeepOrField network with a CPU budget.
seed: 0
network:
  architecture: salsanext           # base_channels 32, downsample 1, depth 4, context_blocks 3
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
  validation_samples: 8
  pool_frames: 128
  uses_per_frame: 8
  workers: 1
  full_scans: 6
  town_cache: ../../runs/train_towns   # recorded once, shared by every training config
labels:
  shift_m: 16.0
  p_augment: 0.5
optimiser:
  iterations: 60
  batch_size: 4
  lr: 1.0e-3
  head_lr: 1.0e-4
  weight_decay: 1.0e-4
  poly_power: 0.9
  grad_clip: 1.0
run:
  threads: 1
  log_every: 2
  validate_every: 10
  checkpoint_every: 2
