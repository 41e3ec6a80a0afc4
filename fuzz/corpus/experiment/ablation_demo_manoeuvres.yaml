# `make demo` (scripts/demo.sh): the demo ablation of configs/ablation/demo.yaml (every field
# source with every field planner, plus the Modular RRT* baseline, in one process) on a drive that
# tells the methods apart: a closed tour of a dense seeded town (configs/sim/demo_town.yaml, seed 7:
# 30 m blocks, diagonal roads, two roundabouts) instead of demo.yaml's first 300 frames of a long
# straight road. Frames 0-599 of the tour hold every manoeuvre category of the summary: right turns
# (0-32, 192-203, 333-389, 447-452, 462-491, 507-578), a left turn (33-116), straight roads
# (117-191, 204-332, 492-506, 579-599), a roundabout (390-446: uturn_left) and a sharp right turn
# at an acute junction (453-461: uturn_right), so summary.md's per-category rows differ by method;
# demo.sh evaluates all 600 frames (about 2 minutes on 2 cores).
# (The frame ranges are those of this town, tour and route noise; cli.demo_covers_every_category
# checks that every category keeps frames.)
name: demo_manoeuvres
description: Dense seeded town, a closed tour through turns and a roundabout, every field source x planner, paper metrics at 10 m and 20 m.
seed: 7
driver: {plugin: sim, config: ../sim/demo_town.yaml, seed: 7, frames: 600, route: tour}
observation:
  free_space: labels        # the simulator labels every point (SemanticKITTI ids)
  route_alignment: causal
evaluation:
  metrics: paper
  time_budget_ms: 100
  viz_every: 114            # panels every 114th evaluated frame: frames 0 (turn right), 114
  viz_max_frames: 5         # (turn left), 228 (straight), 342 (turn right), 456 (uturn_right)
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
