# `orfield serve` on the simulator in closed loop (docs/closed-loop.md, "serve"): the small town's
# tour, driven by one method per invocation, each scan planned within the 100 ms deadline:
#   orfield serve configs/serve/sim.yaml --method IOr/Bez --max-cycles 300 --out /tmp/serve_ior
#   orfield serve configs/serve/sim.yaml --method DOr/Bez --max-cycles 300 --out /tmp/serve_dor
# The simulated clock advances by the measured cycle time (the path's stamp), as `orfield drive`
# with realtime_factor 1. A vehicle's config names its own driver here (e.g. the ros1 driver).
name: serve_sim
description: "Online loop on the simulator in closed loop: the small town's tour, IOr./Bez or DOr./Bez."
seed: 7
driver:
  plugin: sim
  config: ../sim/drive_small.yaml
  closed_loop: true         # the car drives the paths serve sends
  route: tour
  tour_coverage: 0.8
  map_frame: town
  ground_truth: false       # online: no future is known
  frames: 100000            # --max-cycles or Ctrl-C ends it, or the end of the tour
observation:
  free_space: labels        # the simulator labels every point
  route_alignment: causal   # online: the route is localised from the past only
evaluation:
  metrics: none
  time_budget_ms: 100
fields:
  IOr: {plugin: initial}
  DOr: {plugin: deep}       # the learned field, shipped model
planners:
  Bez: {plugin: field_bezier}
ablation:
  - [IOr, Bez]
  - [DOr, Bez]
