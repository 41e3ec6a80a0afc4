# Parameters of the `field_rrt_star` planner (Field-RRT*, method-reference §5.2).
parameters:
  profile:
    type: string
    default: paper_kitti
    enum: [paper_kitti, paper_campus, authors_code, authors_exact, custom]
    description: >-
      Step / neighbour radius of the own compact tree: paper_kitti 1 m / 2 m and paper_campus
      0.75 m / 1.5 m (the paper's text), authors_code 1.98 m / 3.97 m on 2x2 block means (the
      released code's sizes). authors_exact runs the authors' planner to the letter
      (method-reference §5.2: their random sequence, nearest rule, Bresenham edges, pseudo targets
      joining the tree, output selection), set by the exact_* switches below and ignoring the
      own tree's parameters. Any profile but custom sets step_m, neighbour_radius_m, radius_m and
      downsample (`sets` below; a run's config.yaml shows them, and writing another value is an
      error); authors_exact leaves the own tree's keys out, the others the exact_* keys.
      plugin_test FieldRrtStarPlugin.SchemaSetsAreTheProfiles keeps `sets` equal to the code.
    sets:
      paper_kitti: {step_m: 1.0, neighbour_radius_m: 2.0, radius_m: 20.0, downsample: false,
                    exact_sampler: ~, exact_srand_seed: ~, exact_same_cell_bonus: ~,
                    exact_edge_cells: ~, exact_targets_join_tree: ~, exact_root_cone_deg: ~,
                    exact_downsample: ~}
      paper_campus: {step_m: 0.75, neighbour_radius_m: 1.5, radius_m: 20.0, downsample: false,
                     exact_sampler: ~, exact_srand_seed: ~, exact_same_cell_bonus: ~,
                     exact_edge_cells: ~, exact_targets_join_tree: ~, exact_root_cone_deg: ~,
                     exact_downsample: ~}
      authors_code: {step_m: 1.984, neighbour_radius_m: 3.968, radius_m: 19.84, downsample: true,
                     exact_sampler: ~, exact_srand_seed: ~, exact_same_cell_bonus: ~,
                     exact_edge_cells: ~, exact_targets_join_tree: ~, exact_root_cone_deg: ~,
                     exact_downsample: ~}
      authors_exact: {step_m: ~, neighbour_radius_m: ~, radius_m: ~, downsample: ~,
                      root_cone_deg: ~, obstacle_weight: ~, target_phase_share: ~}
      custom: {exact_sampler: ~, exact_srand_seed: ~, exact_same_cell_bonus: ~,
               exact_edge_cells: ~, exact_targets_join_tree: ~, exact_root_cone_deg: ~,
               exact_downsample: ~}
  iterations:
    type: int
    default: 1000
    min: 0
    max: 1000000
    description: Random samples drawn in the planning disc.
  radius_m:
    type: double
    default: 20.0
    min: 0.5
    max: 200.0
    description: Planning disc and circle radius (custom profile) [m].
  step_m:
    type: double
    default: 1.0
    min: 0.01
    max: 100.0
    description: Steer step (custom profile) [m].
  neighbour_radius_m:
    type: double
    default: 2.0
    min: 0.01
    max: 100.0
    description: Choose-parent and rewire radius (custom profile) [m].
  downsample:
    type: bool
    default: false
    description: Search on 2x2 block means of the field (custom profile; the authors' ScaleRRT).
  root_cone_deg:
    type: double
    default: 90.0
    min: 1.0
    max: 180.0
    description: Edges leaving the start pose stay within this angle of the vehicle heading [deg].
  obstacle_weight:
    type: double
    default: 0.0
    min: 0.0
    max: 100.0
    description: Energy added per crossed non-drivable cell when the observation has free space (0 = off, as the paper).
  target_phase_share:
    type: double
    default: 0.25
    min: 0.0
    max: 0.9
    description: Share of time_budget_ms kept for connecting the pseudo targets.
  record_tree:
    type: bool
    default: true
    description: Keep the tree edges in the debug record (for pictures).
  exact_sampler:
    type: string
    default: glibc_srand0
    enum: [glibc_srand0, seeded]
    description: >-
      authors_exact only. glibc_srand0 replays std::srand(0) on [0,1]^2 with rejection to the disc
      (the same sequence every frame, as the authors); seeded draws from the experiment and frame
      seed, as the own tree.
  exact_srand_seed:
    type: int
    default: 0
    min: 0
    max: 2147483647
    description: >-
      authors_exact with exact_sampler glibc_srand0 only. The std::srand argument (the authors' 0;
      glibc treats 0 as 1): another fixed sequence, the same for every frame.
  exact_same_cell_bonus:
    type: bool
    default: true
    description: authors_exact only. Nearest node - a node in the sample's cell wins (the authors' -1 bonus).
  exact_edge_cells:
    type: string
    default: bresenham
    enum: [bresenham, exact]
    description: >-
      authors_exact only. Cells an edge's energy sums over - Bresenham from end cell to end cell,
      both counted (the authors'), or every cell the segment crosses (the own tree's).
  exact_targets_join_tree:
    type: bool
    default: true
    description: >-
      authors_exact only. Pseudo targets become tree nodes with choose-parent and rewire, and the
      path ends at the least-energy node on the circle (the authors'); false connects each target
      without adding it (the own tree's).
  exact_root_cone_deg:
    type: double
    default: 180.0
    min: 1.0
    max: 180.0
    description: authors_exact only. Edges leaving the start stay within this angle of the heading [deg] (180 = none, the authors').
  exact_downsample:
    type: bool
    default: true
    description: authors_exact only. Search on 2x2 block means (the authors' ScaleRRT).
