# JVRC-1 (issue 25): turning in place below its reach (refz 0.80 m; its reach is 0.883 m).
name: jvrc1_walk_turn
description: "JVRC-1: yaw 0.17 rad/s in place, refz 0.80 m below its reach, bounded + gap, 10 s"
controller: walking
duration: 10.0
robot: {name: jvrc1}
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  schedule:
  - {start: 0.0, vx: 0.0, yaw_rate: 0.17, refz: 0.80}
