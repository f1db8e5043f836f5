# The standing recovery step (issue "Balance that sees the robot"): the walking loop standing
# still (no velocity command) at refz 0.30 (beyond reach) and 0.27, pushed on the torso for 0.1 s
# by 1-2 N s in 4 directions, with the standing step (ours, `walking.controller.
# standing_step_threshold`, 4 cm) off and on: where the robot steps and where the ankles alone
# hold (docs/balance.md, beside the model's ankle-only limit).
name: pushes_standing_step
description: "standing, 0.1 s torso pushes of 1..2 N s x 4 directions at refz 0.30 and 0.27, the standing step off / on"
base: stand_limit
set:
- duration=5.0
- stop_on_fall=true
- "disturbances=[{start: 2.0, duration: 0.1, impulse: 1.0, direction_deg: 0.0, frame: heading}]"
axes:
  walking.controller.standing_step_threshold: [0.0, 0.04]
  walking.schedule[0].refz: [0.30, 0.27]
  disturbances[0].direction_deg: [0.0, 90.0, 180.0, 270.0]
  disturbances[0].impulse: [1.0, 1.25, 1.5, 1.75, 2.0]
timeout_s: 900
quick:
  set: [duration=3.5]
  axes:
    walking.controller.standing_step_threshold: [0.04]
    walking.schedule[0].refz: [0.30]
    disturbances[0].direction_deg: [0.0]
    disturbances[0].impulse: [1.0]
maps:
  x: disturbances[0].impulse
  y: disturbances[0].direction_deg
  panels: walking.controller.standing_step_threshold
  metrics: [push_recovered, fell, push_recovery_steps]
  success: push_recovered
