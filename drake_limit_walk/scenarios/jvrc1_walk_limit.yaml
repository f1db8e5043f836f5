# JVRC-1 (issue 25): the paper's walk at the limit, forward with refz 0.95 m above its 0.883 m reach.
name: jvrc1_walk_limit
description: "JVRC-1: vx 0.17 m/s, refz 0.95 m above its reach, bounded + gap, 10 s"
controller: walking
duration: 10.0
robot: {name: jvrc1}
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  schedule:
  - {start: 0.0, vx: 0.17, refz: 0.95}
