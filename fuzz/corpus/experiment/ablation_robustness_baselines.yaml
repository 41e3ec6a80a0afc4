# The paper's robustness figure for the baselines: the OSM route rotated about the ego at the demo
# town's junction (frame 20 of configs/ablation/demo.yaml's sequence), 60 rotations, the share of
# each method's planned points inside the free space. The paper compares En. with the learned
# field there; Se. and IOr./Bez stand beside them.
# `orfield robustness configs/ablation/robustness_baselines.yaml --frame 20`
name: robustness_baselines
description: Route-rotation robustness of Se., En. and the learned field at the demo junction.
seed: 7
driver: {plugin: sim, config: ../sim/european.yaml, seed: 7, frames: 21}
observation:
  free_space: labels
  route_alignment: causal
evaluation:
  metrics: paper
  time_budget_ms: 100
fields:
  IOr: {plugin: initial}
  DOr: {plugin: deep}
planners:
  Se:  {plugin: segmentation}
  En:  {plugin: end_to_end}
  RRT: {plugin: field_rrt_star, profile: authors_exact}
  Bez: {plugin: field_bezier}
ablation:
  - [none, Se]
  - [none, En]
  - [DOr, RRT]
  - [DOr, Bez]
  - [IOr, Bez]
