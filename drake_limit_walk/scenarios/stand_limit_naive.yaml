# Paper Fig. 3(a, c): the same stand with the naive integrator (integrates its own state): wind-up.
name: stand_limit_naive
description: "stand, refz 0.30 m, naive integrator (wind-up), 5 s"
controller: walking
duration: 5.0
initial_com_height: 0.27
walking:
  integrator: {mode: naive}
  mitigation: {mode: none}
  task_weights: {gap_scaling: false}
  schedule:
  - {start: 0.0, refz: 0.30}
