# Real KITTI check with causal route alignment: as kitti08_osm_only.yaml, but the ego is placed on
# the route by the causal localiser a vehicle can run (nearest heading-gated route point, monotone
# progress, no future poses) instead of the paper's whole-sequence DTW.
name: kitti08_osm_only_causal
seed: 0
driver:
  plugin: replay
  root: ../../../shared/data/kitti   # ROOT/sequences/08/{poses.txt,times.txt,calib.txt,guidance_osm.txt}
  sequence: "08"
  ground_truth: true
observation:
  free_space: none         # no scans: route-only fields
  route_alignment: causal   # the localiser a vehicle can run (no future poses)
evaluation:
  metrics: paper
  time_budget_ms: 200
  viz_every: 1000
  viz_max_frames: 4
fields:
  Ne:  {plugin: nearest}
  IOr: {plugin: initial}
planners:
  RRT: {plugin: field_rrt_star, profile: authors_exact}  # the authors' planner to the letter (docs/fidelity.md)
  Bez: {plugin: field_bezier}
ablation: all
