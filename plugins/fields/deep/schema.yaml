# Parameters of the `deep` field source (DOr.): the learned orientation field (DeepOrField).
parameters:
  model:
    type: string
    default: ""
    path: true
    description: Weights file (.pt) with its card (.json) beside it; relative to the experiment's folder. Empty = the shipped model (share/orfield/models/deeporfield.pt of the build or install tree).
  threads:
    type: int
    default: 1
    min: 1
    max: 64
    description: LibTorch threads for inference. 1 is the fastest for the shipped model on the 2-core development machine (deep_field_bench, 9.8 ms vs 24.6 ms with 2 threads).
  strength:
    type: string
    default: unit
    enum: [unit, distance]
    description: Field length before the filter. unit = 1 everywhere (the authors' DOr.); distance = the observation's distance map (1 on the route curve, falling to 0 half a grid side away).
  uniform_filter_size:
    type: int
    default: 15
    min: 1
    max: 99
    description: Post-step, the planners' uniform filter (mean over N x N cells, not renormalised; the paper uses 15 for DOr.). 1 = off, must be odd.
