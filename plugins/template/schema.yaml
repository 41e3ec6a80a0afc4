# Parameters of the `template` planner: name, type, default, range and a description with units.
parameters:
  length_m:
    type: double
    default: 20.0
    min: 0.5
    max: 200.0
    description: Length of the straight path ahead of the vehicle [m].
  step_m:
    type: double
    default: 0.5
    min: 0.01
    max: 10.0
    description: Spacing of the path's points [m].
