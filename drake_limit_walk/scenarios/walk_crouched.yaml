# Paper Fig. 9: crouched walk, referential height below the lowest reachable (~0.22 m).
name: walk_crouched
description: "vx 0.1 m/s, refz 0.20 m (below reach), bounded + gap, 10 s"
controller: walking
duration: 10.0
initial_com_height: 0.24
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.20}
