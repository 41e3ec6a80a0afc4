# Parameters of the `gradient` field source (Gr. / Gr.'): perpendicular of the free-space EDT
# gradient, signed by the Dijkstra direction towards the local target.
parameters:
  observation:
    type: string
    default: partial
    enum: [partial, full]
    description: Free space of the current observation (Gr.) or of the full one (Gr.', an oracle).
  fill_ridges:
    type: bool
    default: true
    description: Cells where the EDT gradient vanishes (medial ridges) take the Dijkstra direction.
  uniform_filter_size:
    type: int
    default: 1
    min: 1
    max: 99
    description: Post-step, the planners' uniform filter (mean over N x N cells, not renormalised; the paper uses 15). 1 = off, must be odd.
