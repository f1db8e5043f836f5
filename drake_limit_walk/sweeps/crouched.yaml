# Crouched walking: refz 0.20 m (below what the robot reaches, ~0.22 m), forward/backward x yaw rate.
name: crouched
description: "refz 0.20 m: vx -0.1..0.1 m/s x yaw rate -0.3..0.3 rad/s, proposed (physics, 10 s)"
base: walk_crouched
set:
- duration=10.0
- stop_on_fall=true
- preset=proposed
axes:
  walking.schedule[0].yaw_rate: {low: -0.3, high: 0.3, num: 5}
  walking.schedule[0].vx: {low: -0.1, high: 0.1, num: 5}
timeout_s: 900
quick:
  set: [duration=2.0]
  axes:
    walking.schedule[0].yaw_rate: [0.15]
    walking.schedule[0].vx: [-0.05]
maps:
  x: walking.schedule[0].vx
  y: walking.schedule[0].yaw_rate
  metrics: [fell, forward_tracking_ratio, yaw_tracking_ratio, com_height_mean_m, zmp_outside_support_fraction]
  marks:
  - {x: 0.1, y: 0.0, label: "walk_crouched (Fig. 9)"}
