# The README's `make demo`: a small seeded town from our simulator (configs/sim/european.yaml),
# every field source with every field planner, plus the Modular RRT* baseline, in one process.
# `orfield ablate configs/ablation/demo.yaml` writes runs/<time>_demo/ and points runs/latest at it.
name: demo
description: Seeded simulated town, every field source x planner, paper metrics at 10 m and 20 m.
seed: 7
driver: {plugin: sim, config: ../sim/european.yaml, seed: 7, frames: 300}
observation:
  free_space: labels        # the simulator labels every point (SemanticKITTI ids)
  route_alignment: causal
evaluation:
  metrics: paper
  time_budget_ms: 100
  viz_every: 100            # field and plan panels every 100th frame
  viz_max_frames: 3
  fusion: {lookahead_m: 10.0, window_steps: 3}
fields:
  Ne:  {plugin: nearest}
  IOr: {plugin: initial}
  Di:  {plugin: dijkstra, observation: partial}
  Gr:  {plugin: gradient, observation: partial}
  FS-IOr: {plugin: masked, source: IOr}   # IOr with length 0 outside the observed free space
  DOr: {plugin: deep}                     # the learned field, shipped model (no training here)
planners:
  RRT: {plugin: field_rrt_star, profile: authors_exact}  # the authors' Field-RRT* to the letter
  Bez: {plugin: field_bezier}
  Mo:  {plugin: rrt_star}                 # the authors' Modular: shortest path on free space
  Smooth: {plugin: ceres_smoothed, base: Bez}
ablation:
  - [none, Mo]
  - [Di, RRT]
  - [Gr, RRT]
  - [Ne, RRT]
  - [IOr, RRT]
  - [FS-IOr, RRT]
  - [Ne, Bez]
  - [IOr, Bez]
  - [Gr, Bez]
  - [IOr, Smooth]
  - [DOr, RRT]
  - [DOr, Bez]
