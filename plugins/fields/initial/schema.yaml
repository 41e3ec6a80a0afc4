# Parameters of the `initial` field source (IOr.): tangent of the nearest curve point.
parameters:
  curve:
    type: string
    default: observation
    enum: [observation, paper_quadratic, piecewise_cubic]
    description: Which curve; observation = the observation's own initial field (its curve setting).
  uniform_filter_size:
    type: int
    default: 1
    min: 1
    max: 99
    description: Post-step, the planners' uniform filter (mean over N x N cells, not renormalised; the paper uses 15). 1 = off, must be odd.
