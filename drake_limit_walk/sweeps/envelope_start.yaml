# The envelope with everything commanded at t = 0 from the standing posture at 0.27 m: the
# height change and the walk start together (compare `envelope`, which settles first).
name: envelope_start
description: "From standing at 0.27 m, vx -0.2..0.2 m/s and refz 0.18..0.32 m at once, proposed vs conventional (physics, 10 s)"
base: walk_forward
set:
- duration=10.0
- stop_on_fall=true
axes:
  method: [proposed, conventional]
  walking.schedule[0].refz: {low: 0.18, high: 0.32, num: 8}
  walking.schedule[0].vx: {low: -0.2, high: 0.2, num: 9}
timeout_s: 900
quick:
  set: [duration=2.0]
  axes:
    walking.schedule[0].refz: [0.25, 0.30]
    walking.schedule[0].vx: [0.0, 0.1]
maps:
  x: walking.schedule[0].vx
  y: walking.schedule[0].refz
  panels: method
  metrics: [fell, forward_tracking_ratio, max_com_gap_m, com_height_mean_m, zmp_outside_support_fraction]
  marks:
  - {x: 0.1, y: 0.30, label: "walk_forward (Figs. 5-8)"}
  - {x: 0.1, y: 0.20, label: "walk_crouched (Fig. 9)"}
  - {x: -0.1, y: 0.30, label: "walk_backward"}
