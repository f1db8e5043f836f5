# Standing pushes (issue "Balance that sees the robot"): the walking loop standing still (no
# velocity command) at refz 0.30 (beyond reach: the knees stretched) and 0.27, pushed on the
# torso for 0.1 s by an impulse of 0.25-2 N s in 4 directions, with the laws reading the IK's COM
# (the default) or the balance feedback (ours), and S of the corners or of the whole soles in
# contact. There is no recovery step: this maps where the ankles alone hold (docs/balance.md,
# beside the model's ankle-only limit).
name: pushes_standing
description: "standing, 0.1 s torso pushes of 0.25..2 N s x 4 directions at refz 0.30 and 0.27, balance feedback off / on, S of corners / soles"
base: stand_limit
set:
- duration=5.0
- stop_on_fall=true
- walking.balance.velocity_gain=0.3
- "disturbances=[{start: 2.0, duration: 0.1, impulse: 0.5, direction_deg: 0.0, frame: heading}]"
axes:
  walking.balance.enabled: [false, true]
  walking.controller.support_region: [corners, soles]
  walking.schedule[0].refz: [0.30, 0.27]
  disturbances[0].direction_deg: [0.0, 90.0, 180.0, 270.0]
  disturbances[0].impulse: [0.25, 0.5, 0.75, 1.0, 1.5, 2.0]
timeout_s: 900
quick:
  set: [duration=3.5]
  axes:
    walking.balance.enabled: [false]
    walking.schedule[0].refz: [0.30]
    disturbances[0].direction_deg: [90.0]
    disturbances[0].impulse: [0.5]
maps:
  x: disturbances[0].impulse
  y: disturbances[0].direction_deg
  panels: walking.balance.enabled
  metrics: [push_recovered, fell, push_max_tilt_deg]
  success: push_recovered
