# Commands in the plane: forward x sideward velocity at refz 0.30 and 0.25 m (proposed, physics).
name: directions
description: "vx -0.12..0.12 m/s x vy -0.05..0.05 m/s at refz 0.30 and 0.25 m, proposed (physics, 10 s)"
base: walk_forward
set:
- duration=10.0
- stop_on_fall=true
- preset=proposed
axes:
  refz:
    keys: ["walking.schedule[0].refz"]
    values: [0.30, 0.25]
  walking.schedule[0].vy: {low: -0.05, high: 0.05, num: 5}
  walking.schedule[0].vx: {low: -0.12, high: 0.12, num: 7}
timeout_s: 900
quick:
  set: [duration=2.0]
  axes:
    refz: [0.30]
    walking.schedule[0].vy: [0.0, 0.05]
    walking.schedule[0].vx: [0.0]
maps:
  x: walking.schedule[0].vx
  y: walking.schedule[0].vy
  panels: refz
  metrics: [fell, forward_tracking_ratio, sideward_tracking_ratio, max_com_gap_m, zmp_outside_support_fraction]
  marks:
  - {x: 0.1, y: 0.0, label: "walk_forward"}
  - {x: 0.0, y: 0.05, label: "walk_sideward"}
