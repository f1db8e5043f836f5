# Terrain (docs/terrain.md, "The static crossing", issue 24): walk_rough (10 cm boards +/-1 cm
# from x = 0.15 m, vx 0.08 m/s, refz 0.28) on 20 seeds of the boards, 20 s each (physics), told
# the terrain, with the dynamic and the static crossing (ours).
name: rough_seeds_crossing_modes
description: "walk_rough on 20 seeds of the boards (+/-1 cm), told, the dynamic / static crossing, 20 s (physics)"
base: walk_rough
set:
- stop_on_fall=true
- terrain.known=true
axes:
  walking.controller.terrain_crossing_mode: [dynamic, static]
  terrain.rough.seed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    walking.controller.terrain_crossing_mode: [static]
    terrain.rough.seed: [0]
maps:
  x: terrain.rough.seed
  y: walking.controller.terrain_crossing_mode
  metrics: [fell, fall_time_s]
  success: fell
