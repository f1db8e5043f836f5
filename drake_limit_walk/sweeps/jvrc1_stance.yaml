# JVRC-1's walking stance, two derivations (issue 25, docs/robots.md): the model's sole spacing
# (the default, 0.192 m) or mighty's gap between the inner sole edges scaled by its size (the
# soles 2 x 0.05 m wide plus 0.012 m x lambda 3.007: 0.136 m; the smallest separation 4 mm x
# lambda less: 0.124 m). The lift-off rule reads the gap (a foot lifts when the ZMP crosses the
# other sole's inner edge). Each of the claims' walks above its reach and the walk below it,
# physics, proposed.
name: jvrc1_stance
description: "JVRC-1: the walking stance from the sole spacing or the scaled sole gap x its walks (physics, proposed)"
set:
- stop_on_fall=true
axes:
  scenario: [jvrc1_walk_limit]
  walk:
    options:
      forward: ["walking.schedule=[{start: 0.0, vx: 0.17, refz: 0.95}]"]
      backward: ["walking.schedule=[{start: 0.0, vx: -0.17, refz: 0.95}]"]
      sideward: ["walking.schedule=[{start: 0.0, vy: 0.087, refz: 0.95}, {start: 5.0, vy: -0.087, refz: 0.95}]"]
      turning: ["walking.schedule=[{start: 0.0, vx: 0.087, yaw_rate: 0.115, refz: 0.95}]"]
      below_reach: ["walking.schedule=[{start: 0.0, vx: 0.17, refz: 0.80}]"]
  stance:
    options:
      sole_spacing: []
      sole_gap: [walking.controller.foot_distance=0.1361, walking.controller.min_foot_separation=0.1241]
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    scenario: [jvrc1_walk_limit]
    walk: [forward]
    stance: [sole_gap]
