# Field-RRT* fidelity on real KITTI 08 (issue 11, docs/fidelity.md): the authors' planner to the
# letter (authors_exact) and, one at a time, each of its choices turned back to the own compact
# tree's, plus the own tree itself with the authors' sizes (authors_code). Same observation and
# metric as configs/ablation/kitti08_osm_only.yaml (route only, no scans, DTW alignment).
# The paper, 08, Field-RRT*: Ne. ADE 0.61 / 1.10 and IOr. 0.62 / 1.19 at 10 / 20 m.
# Any KITTI-layout sequence: change `root:` and `sequence:`.
name: kitti08_rrt_suspects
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
fields:
  Ne:  {plugin: nearest}
  IOr: {plugin: initial}
planners:
  Own:      {plugin: field_rrt_star, profile: authors_code}
  Exact:    {plugin: field_rrt_star, profile: authors_exact}
  Seeded:   {plugin: field_rrt_star, profile: authors_exact, exact_sampler: seeded}
  NoBonus:  {plugin: field_rrt_star, profile: authors_exact, exact_same_cell_bonus: false}
  ExactCells: {plugin: field_rrt_star, profile: authors_exact, exact_edge_cells: exact}
  NoJoin:   {plugin: field_rrt_star, profile: authors_exact, exact_targets_join_tree: false}
  Cone90:   {plugin: field_rrt_star, profile: authors_exact, exact_root_cone_deg: 90}
  FullRes:  {plugin: field_rrt_star, profile: authors_exact, exact_downsample: false}
ablation: all
