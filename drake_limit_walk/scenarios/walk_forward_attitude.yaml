# Paper Figs. 5(a)-8(a): the same walk with sole position + attitude tasks instead of corners.
name: walk_forward_attitude
description: "vx 0.1 m/s, refz 0.30 m, feet position + attitude tasks, bounded + gap, 10 s"
controller: walking
duration: 10.0
initial_com_height: 0.27
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: attitude}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.30}
