# Parameters of the `ceres_smoothed` planner: a base planner's path optimised with Ceres.
parameters:
  base:
    type: string
    required: true
    description: Id of the planner (in the same experiment) whose path is smoothed, e.g. Bez.
  spacing_m:
    type: double
    default: 1.0
    min: 0.1
    max: 10.0
    description: Waypoint spacing of the optimised path [m].
  field_weight:
    type: double
    default: 4.0
    min: 0.0
    max: 1000.0
    description: Weight of the field alignment residuals (field sampled bicubically).
  curvature_weight:
    type: double
    default: 1.0
    min: 0.0
    max: 1000.0
    description: Weight of the curvature cost, in the optimisation and in the acceptance test.
  spacing_weight:
    type: double
    default: 1.0
    min: 0.0
    max: 1000.0
    description: Keeps waypoints spacing_m apart (stops the path from shrinking).
  heading_weight:
    type: double
    default: 10.0
    min: 0.0
    max: 1000.0
    description: Keeps the first segment along the start heading (the start point is fixed).
  obstacle_weight:
    type: double
    default: 1.0
    min: 0.0
    max: 1000.0
    description: Weight of the obstacle distance residuals (only when the observation has free space).
  safety_distance_m:
    type: double
    default: 1.0
    min: 0.0
    max: 20.0
    description: Waypoints closer than this to a non-drivable cell are pushed away [m].
  max_iterations:
    type: int
    default: 30
    min: 1
    max: 1000
    description: Ceres iterations.
