# Terrain (docs/terrain.md, issue 24): the five terrain built-ins, the terrain not told to the
# controller (the default) or told (terrain.known: level footholds, landings planned at the
# terrain's height); proposed defaults otherwise (physics, each at its own duration).
name: terrain_builtins
description: "walk_step_down, walk_step_up, walk_stairs_down, walk_slope, walk_rough x terrain known / not told (physics)"
set:
- stop_on_fall=true
axes:
  scenario: [walk_step_down, walk_step_up, walk_stairs_down, walk_slope, walk_rough]
  terrain.known: [false, true]
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    scenario: [walk_step_up]
    terrain.known: [true]
