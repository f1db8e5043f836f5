# Terrain (docs/terrain.md, "The static crossing", issue 24): the five terrain built-ins told
# the terrain, with the dynamic and the static crossing (ours), 30 s each, since a static
# crossing stops at the edge for some seconds (physics).
name: terrain_builtins_crossing_modes
description: "walk_step_down, walk_step_up, walk_stairs_down, walk_slope, walk_rough told x the dynamic / static crossing, 30 s (physics)"
set:
- stop_on_fall=true
- terrain.known=true
- duration=30.0
axes:
  scenario: [walk_step_down, walk_step_up, walk_stairs_down, walk_slope, walk_rough]
  walking.controller.terrain_crossing_mode: [dynamic, static]
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    scenario: [walk_step_up]
    walking.controller.terrain_crossing_mode: [static]
