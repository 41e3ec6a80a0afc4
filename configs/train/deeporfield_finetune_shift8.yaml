# Recipe v2, variant B (docs/deep-field.md): deeporfield_finetune.yaml with the route noise of
# a realistic OSM error instead of the paper's U(-16, 16) m per axis: U(-8, 8) m and a rotation of
# U(-5, 5) deg about the ego. Trained beside variant A with the same budget; the model-selection
# towns (configs/validation/) decide.
#   orfield train configs/train/deeporfield_finetune_shift8.yaml --out runs/train_finetune_shift8
name: deeporfield
description: CPU-lean DeepOrField, inputs bev + initial + distance; route noise U(-8, 8) m and U(-5, 5) deg.
seed: 4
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
  shift_m: 8.0
  rotation_noise_deg: 5.0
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
