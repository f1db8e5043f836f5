# A foot target that jumps (docs/abrupt_changes.md): walk_forward, and every swing lifting off
# from 3 s on is planned to land at z = 0.01 m. On the physics robot's flat floor that is landing
# on a floor 1 cm lower than planned; on the kinematic robot the high-priority target itself jumps.
name: walk_floor_lower
description: "vx 0.1 m/s, refz 0.30 m; from 3 s the feet are planned to land at z = 0.01 m (a floor 1 cm lower than planned), 8 s"
controller: walking
duration: 8.0
initial_com_height: 0.27
walking:
  integrator: {mode: bounded}
  mitigation: {mode: gap}
  ik: {foot_task: corners}
  controller: {landing_height: 0.01, landing_height_time: 3.0}
  schedule:
  - {start: 0.0, vx: 0.1, refz: 0.30}
