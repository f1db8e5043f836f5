name: walk_turn
description: "vx 0.05 m/s, yaw rate 0.2 rad/s, refz 0.30 m, 10 s"
controller: walking
duration: 10.0
initial_com_height: 0.27
walking:
  schedule:
  - {start: 0.0, vx: 0.05, yaw_rate: 0.2, refz: 0.30}
