# The Modular baseline (Mo.) on real KITTI 08 (issue 11, docs/fidelity.md): the authors' planner
# (rrt_star profile authors_exact: their RRT* in shortest-path mode, path to the node nearest the
# last local OSM point) and OMPL's RRT* to that point (profile ompl). The repository's 08 has
# poses and the route but no scans, so there is no road mask: both search everywhere and say so
# in each row's note; on a sequence with scans set `free_space: labels` to restrict the tree.
# Any KITTI-layout sequence: change `root:` and `sequence:`.
name: kitti08_modular
seed: 0
driver:
  plugin: replay
  root: ../../../shared/data/kitti
  sequence: "08"
  ground_truth: true
observation:
  free_space: none
  route_alignment: dtw
evaluation:
  metrics: paper
  time_budget_ms: 1000
  viz_every: 100000
  viz_max_frames: 0
planners:
  Mo:      {plugin: rrt_star}                 # profile authors_exact (the default)
  Mo-OMPL: {plugin: rrt_star, profile: ompl}
ablation:
  - [none, Mo]
  - [none, Mo-OMPL]
