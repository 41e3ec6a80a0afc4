# The paper's ablation table (Table "ablations": Mo., Di., Di.', Gr., Gr.', Ne., IOr., FS-DOr. and
# DOr. with Field-RRT*, DOr. with Field-Bezier; IOr. with Field-Bezier and Mo. on OMPL beside them,
# Field-RRT* and Mo. as the authors ran them, docs/fidelity.md) on a simulated
# sequence never trained on: the suburban town, 400 frames, with a full observation (3 scans before and
# after each frame, every 5th route pose) for the oracle fields Di.' and Gr.'.
# `orfield ablate configs/ablation/paper.yaml` (about 5 min on 2 cores, most of it simulating the
# full-observation scans, which every frame needs even when --frames skips it).
name: paper
description: The paper's ablation columns, on a simulated suburban sequence (no training town).
seed: 11
driver:
  plugin: sim
  config: ../sim/suburban.yaml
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
