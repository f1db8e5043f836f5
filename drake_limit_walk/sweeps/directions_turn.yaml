# Turning commands: forward velocity x yaw rate at refz 0.30 and 0.25 m (proposed, physics).
name: directions_turn
description: "vx -0.12..0.12 m/s x yaw rate -0.3..0.3 rad/s at refz 0.30 and 0.25 m, proposed (physics, 10 s)"
base: walk_forward
set:
- duration=10.0
- stop_on_fall=true
- preset=proposed
axes:
  refz:
    keys: ["walking.schedule[0].refz"]
    values: [0.30, 0.25]
  walking.schedule[0].yaw_rate: {low: -0.3, high: 0.3, num: 5}
  walking.schedule[0].vx: {low: -0.12, high: 0.12, num: 7}
timeout_s: 900
quick:
  set: [duration=2.0]
  axes:
    refz: [0.30]
    walking.schedule[0].yaw_rate: [0.2]
    walking.schedule[0].vx: [0.05]
maps:
  x: walking.schedule[0].vx
  y: walking.schedule[0].yaw_rate
  panels: refz
  metrics: [fell, forward_tracking_ratio, yaw_tracking_ratio, max_com_gap_m, zmp_outside_support_fraction]
  marks:
  - {x: 0.05, y: 0.2, label: "walk_turn"}
