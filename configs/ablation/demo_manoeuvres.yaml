# `make demo` (scripts/demo.sh): the demo ablation of configs/ablation/demo.yaml (every field
# source with every field planner, plus the Modular RRT* baseline, in one process) on a drive that
# tells the methods apart: a closed tour of a dense seeded town (configs/sim/demo_town.yaml, seed 3:
# 35 m blocks, a roundabout) instead of demo.yaml's first 300 frames of a long straight road.
# Frames 0-399 of the tour hold straight roads, a left turn (frame 66), a right turn (126-151) and
# the roundabout (381-398, uturn_left), so summary.md's per-category rows differ by method;
# demo.sh evaluates every second frame (--frames 0:400:2) to stay quick on 2 cores. uturn_right
# has no frames on this drive (its row shows 0): the roundabouts are counter-clockwise, a dead
# end's U-turn is cut out of the route window (observe/route_window.hpp), and no two right turns
# of these 400 frames fall into one window.
name: demo_manoeuvres
description: Dense seeded town, a closed tour through turns and a roundabout, every field source x planner, paper metrics at 10 m and 20 m.
seed: 7
driver: {plugin: sim, config: ../sim/demo_town.yaml, seed: 3, frames: 400, route: tour}
observation:
  free_space: labels        # the simulator labels every point (SemanticKITTI ids)
  route_alignment: causal
evaluation:
  metrics: paper
  time_budget_ms: 100
  viz_every: 65             # panels every 65th evaluated frame: frames 0, 130 (turn right),
  viz_max_frames: 4         # 260 and 390 (the roundabout: uturn_left) under --frames 0:400:2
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
