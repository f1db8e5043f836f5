# The two crossings on the told steps (docs/terrain.md, "The static crossing", issue 24): the
# told step sweep's proposed runs with the dynamic crossing and with the static one (ours), for
# 20 s, since the static crossing stops at the edge for some seconds (physics).
name: terrain_crossing_modes
description: "a step of -3 .. +3 cm at x = 0.35 m (told: terrain.known) x vx 0.05 / 0.1 m/s x refz 0.25 / 0.30 m x the dynamic / static crossing, proposed (physics, 20 s)"
base: walk_step_down
set:
- duration=20.0
- stop_on_fall=true
- terrain.ground_z=-0.03
- terrain.known=true
axes:
  step_cm:
    options:
      "-3": ["terrain.boxes=[{centre: [-0.325, 0.0, -0.5], size: [1.35, 1.0, 1.0]}, {centre: [1.175, 0.0, -0.53], size: [1.65, 1.0, 1.0]}]"]
      "-2": ["terrain.boxes=[{centre: [-0.325, 0.0, -0.5], size: [1.35, 1.0, 1.0]}, {centre: [1.175, 0.0, -0.52], size: [1.65, 1.0, 1.0]}]"]
      "-1": ["terrain.boxes=[{centre: [-0.325, 0.0, -0.5], size: [1.35, 1.0, 1.0]}, {centre: [1.175, 0.0, -0.51], size: [1.65, 1.0, 1.0]}]"]
      "0": ["terrain.boxes=[{centre: [-0.325, 0.0, -0.5], size: [1.35, 1.0, 1.0]}, {centre: [1.175, 0.0, -0.50], size: [1.65, 1.0, 1.0]}]"]
      "+1": ["terrain.boxes=[{centre: [-0.325, 0.0, -0.5], size: [1.35, 1.0, 1.0]}, {centre: [1.175, 0.0, -0.49], size: [1.65, 1.0, 1.0]}]"]
      "+2": ["terrain.boxes=[{centre: [-0.325, 0.0, -0.5], size: [1.35, 1.0, 1.0]}, {centre: [1.175, 0.0, -0.48], size: [1.65, 1.0, 1.0]}]"]
      "+3": ["terrain.boxes=[{centre: [-0.325, 0.0, -0.5], size: [1.35, 1.0, 1.0]}, {centre: [1.175, 0.0, -0.47], size: [1.65, 1.0, 1.0]}]"]
  walking.schedule[0].vx: [0.05, 0.1]
  walking.schedule[0].refz: [0.25, 0.30]
  walking.controller.terrain_crossing_mode: [dynamic, static]
  method: [proposed]
timeout_s: 900
quick:
  set: [duration=1.5]
  axes:
    step_cm: ["-1"]
    walking.schedule[0].vx: [0.1]
    walking.schedule[0].refz: [0.30]
    walking.controller.terrain_crossing_mode: [static]
    method: [proposed]
maps:
  x: step_cm
  y: walking.schedule[0].vx
  panels: walking.controller.terrain_crossing_mode
  metrics: [fell, fall_time_s, max_com_gap_m]
  success: fell
