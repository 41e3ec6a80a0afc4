# The paper's main table (Table "Trajectory planning comparisons": Se., En., RRT., Bez.; ADE, FDE,
# HitRate and Coverage at 10 m and 20 m) on a simulated sequence no model was trained on: the
# suburban town of paper.yaml (seed 11, 400 frames). Se. is the segmentation baseline (planner
# `segmentation` on the observation's free space), En. the end-to-end baseline (planner
# `end_to_end`, models/end_to_end.pt), RRT./Bez. the learned field (DOr.) with Field-RRT* and
# Field-Bezier, and the initial field (IOr.) with both beside them. summary.tex has the paper's
# layout, summary.md the per-category rows (straight, turns, ...). docs/baselines.md has results.
# `orfield ablate configs/ablation/paper_main.yaml`
name: paper_main
description: The paper's main table (Se., En., RRT., Bez.) on a simulated suburban sequence.
seed: 11
driver:
  plugin: sim
  config: ../sim/suburban.yaml
  seed: 11
  frames: 400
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
