name: walk_sideward
description: "vy +0.05 m/s for 5 s, then -0.05 m/s for 5 s, refz 0.30 m"
controller: walking
duration: 10.0
initial_com_height: 0.27
walking:
  schedule:
  - {start: 0.0, vy: 0.05, refz: 0.30}
  - {start: 5.0, vy: -0.05, refz: 0.30}
