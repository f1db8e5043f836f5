# JVRC-1 (issue 25): forward below its reach (refz 0.80 m; its reach is 0.883 m).
name: jvrc1_walk
description: "JVRC-1: vx 0.17 m/s, refz 0.80 m below its reach, bounded + gap, 10 s"
controller: walking
duration: 10.0
robot: {name: jvrc1}
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  schedule:
  - {start: 0.0, vx: 0.17, refz: 0.80}
