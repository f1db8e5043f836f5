name: start_walk_stop
description: "stand 1 s, vx 0.1 m/s for 6 s, stop, stand 3 s (refz 0.30 m)"
controller: walking
duration: 10.0
initial_com_height: 0.27
walking:
  schedule:
  - {start: 0.0, refz: 0.30}
  - {start: 1.0, vx: 0.1, refz: 0.30}
  - {start: 7.0, refz: 0.30}
