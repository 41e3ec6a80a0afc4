# Parameters of the `sim` driver: generates a procedural town and streams simulated frames, open
# loop along the planned ego route or closed loop (pure pursuit on a kinematic bicycle).
parameters:
  config:
    type: string
    default: ""
    path: true
    description: Simulator config (configs/sim/*.yaml; relative to the experiment's folder). Empty = built-in defaults.
  seed:
    type: int
    default: -1
    min: -1
    max: 2000000000
    description: Town and noise seed (-1 = the config's).
  frames:
    type: int
    default: -1
    min: -1
    max: 100000
    description: Frames streamed at most (-1 = the config's).
  closed_loop:
    type: bool
    default: false
    description: Drive the commanded trajectories (the sim config's vehicle, pure pursuit) instead of the planned route; a safety driver (interventions) resets failures.
  route:
    type: string
    default: ego
    enum: [ego, tour]
    description: "ego: start -> (dead end) -> farthest junction; tour: a closed tour of the town (docs/closed-loop.md)."
  start:
    type: int
    default: 0
    min: 0
    max: 99
    description: Tour start k of `starts` (the same tour begun k/starts of its legs later).
  starts:
    type: int
    default: 1
    min: 1
    max: 100
    description: Starting positions the tour is divided into.
  tour_coverage:
    type: double
    default: 0.9
    min: 0.05
    max: 1.0
    description: Share of the town's roads the tour drives.
  map_frame:
    type: string
    default: first_pose
    enum: [first_pose, town]
    description: "first_pose: poses and route in the LiDAR frame of frame 0 (as replay); town: the town's ENU frame."
  ground_truth:
    type: bool
    default: true
    description: Attach the driven/planned future as ground truth.
  future_length_m:
    type: double
    default: 60.0
    min: 1.0
    max: 1000.0
    description: Length of the future attached as ground truth [m].
  full_observation_scans:
    type: int
    default: 0
    min: 0
    max: 20
    description: Simulated scans before and after each frame aggregated into the ground truth's full observation (for the oracle fields Di', Gr'); 0 = none. Each costs one LiDAR simulation.
  full_observation_step:
    type: int
    default: 5
    min: 1
    max: 100
    description: Route poses between those scans.
