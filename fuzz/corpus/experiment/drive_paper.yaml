# The paper's online test in simulation (`orfield drive configs/drive/paper.yaml`): every method
# drives three towns (large, medium, small) in closed loop, each from three starting positions
# along a tour that drives 90 % of the town's roads (dead ends in and out) and returns to its
# start, following the noisy OSM route of the tour. Reported per method: Coverage(r) of the
# reference (the perfect manual drive) for r = 2..5 m and the Interventions (docs/closed-loop.md).
name: drive_paper
description: Closed-loop online test, three simulated towns x three starts, every method.
seed: 7
driver: {plugin: sim}
observation:
  free_space: labels        # the simulator labels every point
  route_alignment: causal   # online: the route is localised from the past only
evaluation:
  metrics: none             # no open-loop metrics; the drive has its own
  time_budget_ms: 100
drive:
  scenes:
    - {id: large, sim: ../sim/drive_large.yaml}
    - {id: medium, sim: ../sim/drive_medium.yaml}
    - {id: small, sim: ../sim/drive_small.yaml}
  starts: 3
  time_limit_s: 180         # simulated seconds per drive (the large tour needs more: see docs)
  cycle_budget_ms: 100      # 10 Hz scans: a longer cycle is late
  realtime_factor: 1.0      # the clock advances by the measured compute time
  tour_coverage: 0.8
fields:
  Gr:  {plugin: gradient, observation: partial}
  IOr: {plugin: initial}
  DOr: {plugin: deep}       # the learned field, shipped model
planners:
  RRT: {plugin: field_rrt_star, profile: authors_exact}
  Bez: {plugin: field_bezier}
  Mo:  {plugin: rrt_star}   # the authors' Modular: shortest path on free space
  Se:  {plugin: segmentation}  # the segmentation baseline (docs/baselines.md)
  En:  {plugin: end_to_end}    # the end-to-end baseline, models/end_to_end.pt
ablation:                   # the methods, by id: later plugins join by adding a pair here
  - [none, Mo]
  - [none, Se]
  - [none, En]
  - [Gr, RRT]
  - [IOr, RRT]
  - [IOr, Bez]
  - [DOr, RRT]
  - [DOr, Bez]
