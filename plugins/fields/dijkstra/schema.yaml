# Parameters of the `dijkstra` field source (Di. / Di.'): 8-connected Dijkstra from the local
# target over free space.
parameters:
  observation:
    type: string
    default: partial
    enum: [partial, full]
    description: Free space of the current observation (Di.) or of the full, past-and-future one (Di.', an oracle).
  outside_back_in:
    type: bool
    default: true
    description: Outside free space point back to the nearest free cell (false = length 0).
  uniform_filter_size:
    type: int
    default: 1
    min: 1
    max: 99
    description: Post-step, the planners' uniform filter (mean over N x N cells, not renormalised; the paper uses 15). 1 = off, must be odd.
