# The conventional method at the limit: naive integrator, no mitigation, no weight manipulation.
name: walk_conventional
description: "vx 0.1 m/s, refz 0.30 m, naive integrator, no mitigation (the paper: fails)"
controller: walking
duration: 10.0
initial_com_height: 0.27
walking:
  integrator: {mode: naive}
  mitigation: {mode: none}
  task_weights: {gap_scaling: false}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.30}
