# The paper's input ablation (Table "ablations2": Full, -Distance, -Init, each with Field-RRT*
# and Field-Bezier, ids Full, NoDistance, NoInit) on the paper.yaml sequence. The three models (models/ablation/) were trained
# with the same budget by configs/train/inputs_{full,no_distance,no_initial}.yaml; the shipped
# DOr. of paper.yaml had a longer one. `orfield ablate configs/ablation/paper_inputs.yaml`
name: paper_inputs
description: The network-input ablation on the simulated suburban sequence of paper.yaml.
seed: 11
driver:
  plugin: sim
  config: ../sim/suburban.yaml
  seed: 11
  frames: 400
observation:
  free_space: labels
  route_alignment: causal
evaluation:
  metrics: paper
  time_budget_ms: 200
  viz_every: 100
  viz_max_frames: 4
fields:
  Full:      {plugin: deep, model: ../../models/ablation/inputs_full.pt}
  NoDistance: {plugin: deep, model: ../../models/ablation/inputs_no_distance.pt}
  NoInit:     {plugin: deep, model: ../../models/ablation/inputs_no_initial.pt}
planners:
  RRT: {plugin: field_rrt_star, profile: authors_exact}
  Bez: {plugin: field_bezier}
ablation:
  - [Full, RRT]
  - [NoDistance, RRT]
  - [NoInit, RRT]
  - [Full, Bez]
  - [NoDistance, Bez]
  - [NoInit, Bez]
