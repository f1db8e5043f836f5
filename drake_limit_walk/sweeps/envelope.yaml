# The operating envelope: forward speed x referential height, proposed vs conventional, in physics.
# Each run stands (stepping in place, vx 0) for 2 s at the point's refz, then walks at its vx; the
# mean velocities are taken over the last 6 s. (`envelope_start` commands both at t = 0.)
name: envelope
description: "Settle 2 s at refz 0.18..0.32 m, then walk at vx -0.2..0.2 m/s; proposed vs conventional (physics, 10 s)"
base: walk_forward
set:
- duration=10.0
- stop_on_fall=true
- "walking.schedule=[{start: 0.0, vx: 0.0, refz: 0.30}, {start: 2.0, vx: 0.1, refz: 0.30}]"
axes:
  method: [proposed, conventional]
  refz:
    keys: ["walking.schedule[0].refz", "walking.schedule[1].refz"]
    values: {low: 0.18, high: 0.32, num: 8}
  vx:
    keys: ["walking.schedule[1].vx"]
    values: {low: -0.2, high: 0.2, num: 9}
timeout_s: 900
quick:
  set: [duration=3.0, "walking.schedule[1].start=0.5"]
  axes:
    refz: [0.25, 0.30]
    vx: [0.0, 0.1]
maps:
  x: vx
  y: refz
  panels: method
  metrics: [fell, forward_tracking_ratio, max_com_gap_m, com_height_mean_m, zmp_outside_support_fraction]
  marks:
  - {x: 0.1, y: 0.30, label: "walk_forward (Figs. 5-8)"}
  - {x: 0.1, y: 0.20, label: "walk_crouched (Fig. 9)"}
  - {x: -0.1, y: 0.30, label: "walk_backward"}
