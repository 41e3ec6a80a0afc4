# Model selection for the learned field (docs/deep-field.md): the suburban town that the training
# configs validate on (seed 201, never trained on, never an ablation town), its ego route. With
# dense.yaml, the rows that select a learned-field model; never configs/ablation/.
# `orfield ablate configs/validation/suburban.yaml --out runs/val_suburban` (about 2 min).
name: val_suburban
description: Validation town (suburban, seed 201, the training configs' validation town), the rows that select a learned-field model.
seed: 201
driver: {plugin: sim, config: ../sim/suburban.yaml, seed: 201, frames: 300}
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
