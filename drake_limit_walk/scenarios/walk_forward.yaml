# Paper Figs. 5(b)-8(b): forward walk with stretched knees, corner tasks, bounded + gap mitigation.
name: walk_forward
description: "vx 0.1 m/s, refz 0.30 m, corners, bounded + gap, 10 s"
controller: walking
duration: 10.0
initial_com_height: 0.27
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.30}
