# Parameters of the `replay` driver: streams a sequence of the SemanticKITTI layout
# (ROOT/sequences/NN/), with or without scans.
parameters:
  root:
    type: string
    required: true
    path: true
    description: Dataset root holding sequences/NN/ (relative paths resolve against the experiment's folder).
  sequence:
    type: string
    default: "00"
    description: Sequence id, the folder name under sequences/.
  start_frame:
    type: int
    default: 0
    min: 0
    max: 1000000
    description: First frame streamed.
  max_frames:
    type: int
    default: -1
    min: -1
    max: 1000000
    description: Frames streamed at most (-1 = to the end).
  stride:
    type: int
    default: 1
    min: 1
    max: 1000
    description: Stream every n-th frame.
  ground_truth:
    type: bool
    default: true
    description: Attach the ground truth (future trajectory, full observation) for oracles and the evaluator.
  future_length_m:
    type: double
    default: 60.0
    min: 1.0
    max: 1000.0
    description: Length of the driven future attached as ground truth [m].
  full_observation_frames:
    type: int
    default: 0
    min: 0
    max: 200
    description: Scans before and after the frame aggregated into the full observation (0 = none).
  full_observation_step:
    type: int
    default: 5
    min: 1
    max: 100
    description: Use every n-th scan inside that window.
