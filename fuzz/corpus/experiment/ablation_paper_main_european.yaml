# paper_main.yaml on a second simulated sequence with more turns: the demo's European town
# (configs/sim/european.yaml, seed 7, 300 frames; no model was trained on it).
# `orfield ablate configs/ablation/paper_main_european.yaml`
name: paper_main_european
description: The paper's main table (Se., En., RRT., Bez.) on the demo's simulated European town.
seed: 7
driver:
  plugin: sim
  config: ../sim/european.yaml
  seed: 7
  frames: 300
observation:
  free_space: labels        # what Se. plans on (the simulator labels every point)
  route_alignment: causal
evaluation:
  metrics: paper
  time_budget_ms: 200
  viz_every: 100
  viz_max_frames: 4
fields:
  IOr: {plugin: initial}
  DOr: {plugin: deep}       # the shipped model (models/deeporfield.pt)
planners:
  Se:  {plugin: segmentation}   # Gao et al. 2024, the authors' skeleton_scoring
  En:  {plugin: end_to_end}     # after Xu et al. 2022, the shipped models/end_to_end.pt
  RRT: {plugin: field_rrt_star, profile: authors_exact}
  Bez: {plugin: field_bezier}
ablation:
  - [none, Se]
  - [none, En]
  - [DOr, RRT]
  - [DOr, Bez]
  - [IOr, RRT]
  - [IOr, Bez]
