# Parameters of the `nearest` field source (Ne.): direction of the nearest raw route segment.
parameters:
  uniform_filter_size:
    type: int
    default: 1
    min: 1
    max: 99
    description: Post-step, the planners' uniform filter (mean over N x N cells, not renormalised; the paper uses 15). 1 = off, must be odd.
