name: deeporfield
description: CPU-lean DeepOrField, inputs bev + initial + distance.
seed: 10
network:
  architecture: salsanext_lean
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
  town_cache: ../../runs/train_towns
labels:
  shift_m: 16.0
  field: route_tangent
  p_augment: 0.5
optimiser:
  iterations: 24000
  batch_size: 8
  lr: 1.0e-3
  head_lr: 1.0e-4
  weight_decay: 1.0e-4
  poly_power: 0.9
  grad_clip: 1.0
  ego_weight: 4.0
  ego_radius_m: 20.0
run:
  threads: 1
  log_every: 20
  validate_every: 250
  checkpoint_every: 100
  keep_best: true
