# Parameters of the `rrt_star` planner (the paper's Modular baseline Mo., method-reference §5.4).
parameters:
  profile:
    type: string
    default: authors_exact
    enum: [authors_exact, ompl]
    description: >-
      authors_exact - the authors' Modular (their RRT* in shortest-path mode on 2x2 block means,
      std::srand(0)'s samples, tree restricted to drivable cells, path to the node nearest the last
      local OSM point; method-reference §5.4). ompl - OMPL's RRT* to that point (capped at
      max_target_distance_m) with the parameters below. authors_exact uses only iterations: it
      leaves the others out of the effective config (a run's config.yaml), and setting one to
      another value than its default is an error.
    sets:
      authors_exact: {range_m: ~, goal_tolerance_m: ~, goal_bias: ~, max_target_distance_m: ~,
                      rewire_factor: ~}
  iterations:
    type: int
    default: 1000
    min: 1
    max: 1000000
    description: RRT* iterations (the time budget may stop it earlier).
  range_m:
    type: double
    default: 1.0
    min: 0.05
    max: 100.0
    description: Longest motion added to the tree in one step [m].
  goal_tolerance_m:
    type: double
    default: 1.0
    min: 0.01
    max: 50.0
    description: A node within this distance of the local target solves the problem [m].
  goal_bias:
    type: double
    default: 0.05
    min: 0.0
    max: 1.0
    description: Probability of sampling the local target instead of a random state.
  max_target_distance_m:
    type: double
    default: 20.0
    min: 0.5
    max: 500.0
    description: A local target farther away is pulled back along its bearing to this distance [m].
  rewire_factor:
    type: double
    default: 1.1
    min: 1.0
    max: 10.0
    description: OMPL RRT* rewiring radius factor.
