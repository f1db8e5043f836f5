# What the laws read while pushed: walk_forward at refz 0.30 (the limit) pushed on the torso for
# 0.1 s, with the laws reading the IK's COM (the default) or the IK's plus the measured deviation
# (the balance feedback, ours: position gain 1, velocity gain 0.3), and S from the corners in
# contact (the paper's reading) or from the whole soles that touch (ours, the default).
# docs/balance.md.
name: balance_pushes
description: "0.1 s torso pushes 6..12 N x 4 directions x 3 start times at refz 0.30, balance feedback off / on, S of corners / soles"
base: walk_forward
set:
- duration=7.0
- stop_on_fall=true
- walking.balance.velocity_gain=0.3
- "disturbances=[{start: 4.1, duration: 0.1, magnitude: 1.0, direction_deg: 0.0, frame: heading}]"
axes:
  walking.balance.enabled: [false, true]
  walking.controller.support_region: [corners, soles]
  disturbances[0].start: [4.0, 4.1, 4.2]
  disturbances[0].direction_deg: [0.0, 90.0, 180.0, 270.0]
  disturbances[0].magnitude: [6.0, 8.0, 10.0, 12.0]
timeout_s: 900
quick:
  set: [duration=5.0]
  axes:
    disturbances[0].start: [4.1]
    disturbances[0].direction_deg: [90.0]
    disturbances[0].magnitude: [8.0]
maps:
  x: disturbances[0].magnitude
  y: disturbances[0].direction_deg
  panels: walking.balance.enabled
  metrics: [push_recovered, fell, push_max_tilt_deg]
  success: push_recovered
