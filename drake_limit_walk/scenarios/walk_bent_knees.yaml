# The conservative baseline: conventional controller, but a reachable height (bent knees).
name: walk_bent_knees
description: "vx 0.1 m/s, refz 0.25 m (reachable), naive integrator, no mitigation"
controller: walking
duration: 10.0
initial_com_height: 0.25
walking:
  integrator: {mode: naive}
  mitigation: {mode: none}
  task_weights: {gap_scaling: false}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.25}
