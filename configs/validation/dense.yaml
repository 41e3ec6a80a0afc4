# Model selection for the learned field (docs/deep-field.md): a dense town of the demo's style
# (configs/sim/demo_town.yaml: short blocks, diagonal roads, two roundabouts) on a seed that no
# training config trains on and no ablation config evaluates on (test
# TrainConfig.ValidationTownsAreNeitherTrainingNorEvaluationTowns), a closed tour through every
# manoeuvre. Choices of the training recipe are made on these rows, never on configs/ablation/.
# `orfield ablate configs/validation/dense.yaml --out runs/val_dense` (about 2 min on 2 cores).
name: val_dense
description: Validation town (dense, demo style, seed 211), the rows that select a learned-field model.
seed: 211
driver: {plugin: sim, config: ../sim/demo_town.yaml, seed: 211, frames: 400, route: tour}
observation:
  free_space: labels
  route_alignment: causal
evaluation:
  metrics: paper
  time_budget_ms: 10000     # the planners stop at their iterations, not at a loaded clock
  viz_every: 100
  viz_max_frames: 4
fields:
  Ne:  {plugin: nearest}
  IOr: {plugin: initial}
  Gr:  {plugin: gradient, observation: partial}
  DOr: {plugin: deep}
planners:
  RRT: {plugin: field_rrt_star, profile: authors_exact}
  Bez: {plugin: field_bezier}
ablation:
  - [Ne, Bez]
  - [Gr, RRT]
  - [IOr, RRT]
  - [IOr, Bez]
  - [DOr, RRT]
  - [DOr, Bez]
