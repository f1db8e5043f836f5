# Paper Fig. 9: crouched walk, the referential height 0.20 m below the lowest COM the legs reach
# while stepping (0.226-0.230 m; standing, soles flat: 0.204 m, docs/robot.md).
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
