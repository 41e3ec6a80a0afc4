# The shipped end-to-end baseline (En., models/end_to_end.pt): a CNN over the BEV of the current
# scan and the OSM route rasters (initial field, distance map) that predicts 20 waypoints of the
# driven future (every 1.25 m, 25 m ahead), supervised by the driven trajectories of the eight
# simulated training towns of the learned field (which never sees them) and four more, validated
# on a ninth; the weights of the lowest validation loss are the model (run.keep_best: a first run
# of 6000 iterations on the eight towns overfit, docs/baselines.md).
# `orfield train configs/train/end_to_end.yaml --out runs/train_end_to_end`
# (docs/baselines.md gives the time and loss it reached on a 2-core machine).
name: end_to_end
description: End-to-end trajectory baseline (after Xu et al. 2022), inputs bev + initial + distance.
seed: 0
network:
  architecture: trajectory_cnn      # base 16, downsample 8, depth 3, 20 waypoints every 1.25 m
  dropout: 0.2
  inputs: full                      # bev, initial (route tangents), distance (route raster)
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
    - {config: ../sim/european.yaml, seed: 109, frames: 400}
    - {config: ../sim/european.yaml, seed: 110, frames: 400, lidar: livox_mid360}
    - {config: ../sim/suburban.yaml, seed: 111, frames: 400}
    - {config: ../sim/suburban.yaml, seed: 112, frames: 400, lidar: livox_mid360}
  validation: {config: ../sim/suburban.yaml, seed: 201, frames: 200}
  validation_samples: 128
  pool_frames: 256
  uses_per_frame: 4
  workers: 1
  town_cache: ../../runs/train_towns   # recorded once, shared by every training config
trajectory:
  mirror_probability: 0.5
  route_shift_m: 2.0
  route_rotate_deg: 3.0
  min_future_m: 10.0
optimiser:
  iterations: 2500
  batch_size: 16
  lr: 1.0e-3
  head_lr: 1.0e-3
  weight_decay: 1.0e-3
  poly_power: 0.9
  grad_clip: 5.0
run:
  threads: 1
  log_every: 20
  validate_every: 100
  checkpoint_every: 100
  keep_best: true
