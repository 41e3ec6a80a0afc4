# Parameters of the `field_rrt_star` planner (Field-RRT*, method-reference §5.2).
parameters:
  profile:
    type: string
    default: paper_kitti
    enum: [paper_kitti, paper_campus, authors_code, custom]
    description: >-
      Step / neighbour radius: paper_kitti 1 m / 2 m and paper_campus 0.75 m / 1.5 m (the paper's
      text), authors_code 1.98 m / 3.97 m on 2x2 block means (what the released code does). Any
      profile but custom overrides step_m, neighbour_radius_m, radius_m and downsample.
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
