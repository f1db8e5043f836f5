# Terrain told, longer (docs/terrain.md, issue 24): the told step sweep's proposed runs for 12 s
# instead of 8 s, so that a walk at 0.05 m/s, which meets the edge at about 6.5 s, is judged
# some steps after its crossing too (physics).
name: terrain_told_long
description: "a step of -3 .. +3 cm at x = 0.35 m (told: terrain.known) x vx 0.05 / 0.1 m/s x refz 0.25 / 0.30 m, proposed (physics, 12 s)"
base: walk_step_down
set:
- duration=12.0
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
  method: [proposed]
timeout_s: 900
quick:
  set: [duration=1.5]
  axes:
    step_cm: ["-1"]
    walking.schedule[0].vx: [0.1]
    walking.schedule[0].refz: [0.30]
    method: [proposed]
maps:
  x: step_cm
  y: walking.schedule[0].vx
  panels: method
  metrics: [fell, fall_time_s, max_com_gap_m]
  success: fell
