# Real KITTI check: SemanticKITTI sequence 08 replayed from its poses and the registered OSM route
# (guidance_osm.txt), no scans. Nearest (Ne) and InitialOrField (IOr) fields with Field-RRT*
# (RRT) and Field-Bezier (Bez), the paper's metric and the paper's DTW route alignment (which
# uses the whole trajectory, future included: evaluation only). The paper's Ne. and IOr. columns
# for 08 are ADE 0.61 / 0.62 at 10 m and 1.10 / 1.19 at 20 m (with Field-RRT*).
# Any KITTI-layout sequence: change `root:` and `sequence:`.
name: kitti08_osm_only
seed: 0
driver:
  plugin: replay
  root: ../../../shared/data/kitti   # ROOT/sequences/08/{poses.txt,times.txt,calib.txt,guidance_osm.txt}
  sequence: "08"
  ground_truth: true
observation:
  free_space: none         # no scans: route-only fields
  route_alignment: dtw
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
