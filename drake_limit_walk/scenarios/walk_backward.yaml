name: walk_backward
description: "vx -0.1 m/s, refz 0.30 m, bounded + gap, 10 s"
controller: walking
duration: 10.0
initial_com_height: 0.27
walking:
  schedule:
  - {start: 0.0, vx: -0.1, refz: 0.30}
