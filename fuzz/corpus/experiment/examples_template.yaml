# The smallest experiment: one planner, no driver. `orfield run` plans once on a synthetic frame.
name: template
description: Smoke test of the plugin pipeline with the template planner.
seed: 0
planners:
  Straight: {plugin: template, length_m: 20.0}
  Short: {plugin: template, length_m: 5.0, step_m: 0.25}
