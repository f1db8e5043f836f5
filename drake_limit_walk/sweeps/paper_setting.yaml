# The paper's own setting (docs/paper_setting.md): every built-in walk and the stand at the limit
# with `preset=paper` (the kinematic robot and the paper's method alone), at their own durations.
# The naive-integrator cells of the paper setting are the ablation's (docs/ablation.md).
name: paper_setting
description: "the built-in stand at the limit and walks in the paper preset (kinematic robot)"
set:
- preset=paper
axes:
  scenario: [stand_limit, walk_forward, walk_forward_attitude, walk_crouched, walk_backward, walk_sideward,
             walk_turn]
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    scenario: [walk_forward]
