# The Modular baseline on the demo town (issue 11, docs/fidelity.md): the authors' Mo.
# (rrt_star profile authors_exact) and OMPL's RRT* (profile ompl), same town and seed as
# configs/ablation/demo.yaml, free space from the simulator's labels.
name: demo_modular
seed: 7
driver: {plugin: sim, config: ../sim/european.yaml, seed: 7, frames: 300}
observation:
  free_space: labels
  route_alignment: causal
evaluation:
  metrics: paper
  time_budget_ms: 100
  viz_every: 100
  viz_max_frames: 3
  fusion: {lookahead_m: 10.0, window_steps: 3}
planners:
  Mo:      {plugin: rrt_star}
  Mo-OMPL: {plugin: rrt_star, profile: ompl}
ablation:
  - [none, Mo]
  - [none, Mo-OMPL]
