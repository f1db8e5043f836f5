# JVRC-1's operating envelope (issue 25, docs/robots.md): the `envelope` sweep scaled to its size
# (Froude, x3 in length: refz 0.55 .. 0.95 m around its 0.883 m reach, vx -0.26 .. 0.26 m/s, its
# limiter's reach), proposed vs conventional, in physics. Each run stands (vx 0) for 2 s at the
# point's refz, then walks at its vx.
name: envelope_jvrc1
description: "JVRC-1: settle 2 s at refz 0.55..0.95 m, then walk at vx -0.26..0.26 m/s; proposed vs conventional (physics, 10 s)"
base: jvrc1_walk
set:
- duration=10.0
- stop_on_fall=true
- "walking.schedule=[{start: 0.0, vx: 0.0, refz: 0.80}, {start: 2.0, vx: 0.17, refz: 0.80}]"
axes:
  method: [proposed, conventional]
  refz:
    keys: ["walking.schedule[0].refz", "walking.schedule[1].refz"]
    values: {low: 0.55, high: 0.95, num: 5}
  vx:
    keys: ["walking.schedule[1].vx"]
    values: {low: -0.26, high: 0.26, num: 5}
timeout_s: 900
quick:
  set: [duration=3.0, "walking.schedule[1].start=0.5"]
  axes:
    refz: [0.80]
    vx: [0.0, 0.13]
maps:
  x: vx
  y: refz
  panels: method
  metrics: [fell, forward_tracking_ratio, max_com_gap_m, com_height_mean_m, zmp_outside_support_fraction]
  marks:
  - {x: 0.17, y: 0.95, label: "jvrc1_walk_limit"}
  - {x: 0.17, y: 0.80, label: "jvrc1_walk"}
