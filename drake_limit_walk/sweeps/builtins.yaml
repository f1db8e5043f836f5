# Every built-in scenario at its package defaults (physics unless the scenario says otherwise), at
# its own duration: the table "The built-in scenarios" of docs/results.md, and the check that a
# change which should not move behaviour moves no metric (compare two runs' sweep.csv).
name: builtins
description: "every built-in scenario at its defaults"
axes:
  scenario: [stand, stand_limit, stand_limit_naive, stand_height_jumps, walk_forward, walk_forward_attitude,
             walk_crouched, walk_backward, walk_sideward, walk_turn, walk_conventional, walk_bent_knees,
             start_walk_stop, walk_height_jumps, walk_floor_higher, walk_floor_lower]
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    scenario: [stand, walk_forward]
