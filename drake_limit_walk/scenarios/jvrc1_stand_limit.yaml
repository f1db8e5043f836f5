# JVRC-1 (issue 25) standing with a referential height above its reach: refz 0.95 m, its COM
# reaches 0.883 m with the soles flat. Its sizes: models/jvrc1/robot.yaml (scenario_defaults).
name: jvrc1_stand_limit
description: "JVRC-1: stand, refz 0.95 m above its 0.883 m reach, bounded + gap, 5 s"
controller: walking
duration: 5.0
robot: {name: jvrc1}
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  schedule:
  - {start: 0.0, vx: 0.0, refz: 0.95}
