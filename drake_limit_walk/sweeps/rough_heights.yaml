# Terrain (docs/terrain.md, issue 24): how rough a floor the walker does walk. walk_rough (10 cm
# boards from x = 0.15 m, vx 0.08 m/s, refz 0.28) with the boards' heights within +/-2.5, 5 and
# 7.5 mm, 5 seeds each, 20 s (physics), not told and told (terrain.known).
name: rough_heights
description: "walk_rough with boards within +/-2.5 / 5 / 7.5 mm x 5 seeds, not told / told, 20 s (physics)"
base: walk_rough
set:
- stop_on_fall=true
axes:
  terrain.known: [false, true]
  terrain.rough.height_range: [0.0025, 0.005, 0.0075]
  terrain.rough.seed: [0, 1, 2, 3, 4]
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    terrain.known: [false]
    terrain.rough.height_range: [0.005]
    terrain.rough.seed: [0]
maps:
  x: terrain.rough.seed
  y: terrain.rough.height_range
  panels: terrain.known
  metrics: [fell, fall_time_s]
  success: fell
