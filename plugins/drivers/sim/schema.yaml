# Parameters of the `sim` driver: generates a procedural town and streams simulated frames, open
# loop along the planned ego route or closed loop (pure pursuit on a kinematic bicycle).
parameters:
  config:
    type: string
    default: ""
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
    description: Drive the commanded trajectories (pure pursuit) instead of the planned route.
  lookahead_m:
    type: double
    default: 6.0
    min: 1.0
    max: 30.0
    description: Pure-pursuit look-ahead distance [m].
  wheelbase_m:
    type: double
    default: 2.7
    min: 1.0
    max: 6.0
    description: Kinematic bicycle wheelbase [m].
  max_steer_deg:
    type: double
    default: 35.0
    min: 5.0
    max: 60.0
    description: Steering limit [deg].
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
