# Parameters of the `masked` field source (FS-): another source with length 0 outside free space.
parameters:
  source:
    type: string
    required: true
    description: Id of the wrapped field source in the same experiment (e.g. DOr).
  observation:
    type: string
    default: partial
    enum: [partial, full]
    description: Which free space masks the field.
  uniform_filter_size:
    type: int
    default: 1
    min: 1
    max: 99
    description: Post-step, the planners' uniform filter (mean over N x N cells, not renormalised; the paper uses 15). 1 = off, must be odd.
