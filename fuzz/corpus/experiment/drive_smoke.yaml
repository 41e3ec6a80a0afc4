# The two-minute smoke version of configs/drive/paper.yaml (`make test` runs it): the small town,
# one start, IOr./Bez and DOr./Bez, 40 simulated seconds each: `orfield drive configs/drive/smoke.yaml`.
name: drive_smoke
description: "Two-minute smoke version of the online test (make test): the small town, one start, two methods, 40 s each."
seed: 7
driver: {plugin: sim}
observation:
  free_space: labels        # the simulator labels every point
  route_alignment: causal   # online: the route is localised from the past only
evaluation:
  metrics: none             # no open-loop metrics; the drive has its own
  time_budget_ms: 100
drive:
  scenes:
    - {id: small, sim: ../sim/drive_small.yaml}
  starts: 1
  time_limit_s: 40          # simulated seconds per drive
  cycle_budget_ms: 100      # 10 Hz scans: a longer cycle is late
  realtime_factor: 1.0      # the clock advances by the measured compute time
  tour_coverage: 0.8
fields:
  IOr: {plugin: initial}
  DOr: {plugin: deep}       # the learned field, shipped model
planners:
  Bez: {plugin: field_bezier}
ablation:
  - [IOr, Bez]
  - [DOr, Bez]
