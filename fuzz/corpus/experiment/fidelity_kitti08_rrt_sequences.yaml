# Field-RRT* on real KITTI 08 (issue 11, docs/fidelity.md): the authors' planner to the letter
# (authors_exact) with ten fixed random sequences, std::srand(0) (theirs) and srand(2..10), each
# the same for every frame, and the per-frame seeded sampler: how much of the result is the draw. Same observation and
# metric as configs/ablation/kitti08_osm_only.yaml (route only, no scans, DTW alignment).
# The paper, 08, Field-RRT*: Ne. ADE 0.61 / 1.10 and IOr. 0.62 / 1.19 at 10 / 20 m.
# Any KITTI-layout sequence: change `root:` and `sequence:`.
name: kitti08_rrt_sequences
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
  S0:  {plugin: field_rrt_star, profile: authors_exact}
  S2:  {plugin: field_rrt_star, profile: authors_exact, exact_srand_seed: 2}
  S3:  {plugin: field_rrt_star, profile: authors_exact, exact_srand_seed: 3}
  S4:  {plugin: field_rrt_star, profile: authors_exact, exact_srand_seed: 4}
  S5:  {plugin: field_rrt_star, profile: authors_exact, exact_srand_seed: 5}
  S6:  {plugin: field_rrt_star, profile: authors_exact, exact_srand_seed: 6}
  S7:  {plugin: field_rrt_star, profile: authors_exact, exact_srand_seed: 7}
  S8:  {plugin: field_rrt_star, profile: authors_exact, exact_srand_seed: 8}
  S9:  {plugin: field_rrt_star, profile: authors_exact, exact_srand_seed: 9}
  S10:  {plugin: field_rrt_star, profile: authors_exact, exact_srand_seed: 10}
  Seeded: {plugin: field_rrt_star, profile: authors_exact, exact_sampler: seeded}
ablation: all
