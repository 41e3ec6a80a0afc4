# Parameters of the `end_to_end` planner (En.): the end-to-end trajectory baseline.
parameters:
  model:
    type: string
    default: ""
    path: true
    description: Weights file (.pt) of a trajectory_cnn with its card (.json) beside it; relative to the experiment's folder. Empty = the shipped model (share/orfield/models/end_to_end.pt of the build or install tree).
  threads:
    type: int
    default: 1
    min: 1
    max: 64
    description: LibTorch threads for inference (end_to_end_bench gives the time per frame for 1 and 2).
