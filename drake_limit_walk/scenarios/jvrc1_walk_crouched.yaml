# JVRC-1 (issue 25): a crouched walk, refz 0.40 m below its lowest standing COM (0.45-0.47 m),
# from a COM at 0.60 m.
name: jvrc1_walk_crouched
description: "JVRC-1: vx 0.1 m/s, refz 0.40 m below its lowest COM, bounded + gap, 10 s"
controller: walking
duration: 10.0
initial_com_height: 0.60
robot: {name: jvrc1}
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.40}
