# Parameters of the `field_bezier` planner (Field-Bezier, method-reference §5.3).
parameters:
  radius_m:
    type: double
    default: 20.0
    min: 0.5
    max: 200.0
    description: Planning circle radius; one candidate curve ends in each of its cells [m].
  control_ratio:
    type: double
    default: 0.3333333333333333
    min: 0.0
    max: 1.0
    description: Distance of both control points from their end point, as a fraction of the chord.
  segments:
    type: int
    default: 32
    min: 1
    max: 4096
    description: Straight pieces per candidate curve; the energy is exact on this polyline.
  use_start_heading:
    type: bool
    default: true
    description: Start tangent = the vehicle heading (false = straight ahead +x, as the reference code).
  obstacle_weight:
    type: double
    default: 0.0
    min: 0.0
    max: 100.0
    description: Energy added per crossed non-drivable cell when the observation has free space (0 = off, as the paper).
  record_candidates:
    type: bool
    default: true
    description: Keep every candidate curve in the debug record (for pictures).
