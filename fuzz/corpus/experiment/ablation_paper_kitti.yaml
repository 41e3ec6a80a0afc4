# The paper's ablation columns (as paper.yaml) on the KITTI-like suburban town
# (configs/sim/suburban_kitti.yaml: KITTI-wide streets, OSM error matched to KITTI 08), where the
# free-space baselines order as on KITTI at 20 m (docs/sim-ordering.md). Seed 11, 400 frames, not
# a training town. `orfield ablate configs/ablation/paper_kitti.yaml` (about 5 min on 2 cores).
name: paper_kitti
description: The paper's ablation columns on the KITTI-like suburban town (no training town).
seed: 11
driver:
  plugin: sim
  config: ../sim/suburban_kitti.yaml
  seed: 11
  frames: 400
  full_observation_scans: 3
  full_observation_step: 5
observation:
  free_space: labels
  route_alignment: causal
evaluation:
  metrics: paper
  time_budget_ms: 200
  viz_every: 100
  viz_max_frames: 4
fields:
  Di:    {plugin: dijkstra, observation: partial}
  Di.':  {plugin: dijkstra, observation: full}
  Gr:    {plugin: gradient, observation: partial}
  Gr.':  {plugin: gradient, observation: full}
  Ne:    {plugin: nearest}
  IOr:   {plugin: initial}
  DOr:   {plugin: deep}                  # the shipped model (models/deeporfield.pt)
  FS-DOr: {plugin: masked, source: DOr}  # DOr. with length 0 outside the observed free space
planners:
  Mo:  {plugin: rrt_star}                          # the authors' Modular (profile authors_exact)
  Mo-OMPL: {plugin: rrt_star, profile: ompl}       # OMPL's RRT* to the same point
  RRT: {plugin: field_rrt_star, profile: authors_exact}  # the authors' Field-RRT* (docs/fidelity.md)
  Bez: {plugin: field_bezier}
ablation:
  - [none, Mo]
  - [none, Mo-OMPL]
  - [Di, RRT]
  - [Di.', RRT]
  - [Gr, RRT]
  - [Gr.', RRT]
  - [Ne, RRT]
  - [IOr, RRT]
  - [FS-DOr, RRT]
  - [DOr, RRT]
  - [IOr, Bez]
  - [DOr, Bez]
