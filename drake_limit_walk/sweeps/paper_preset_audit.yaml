# What the paper preset still has that the paper does not (docs/paper_setting.md): each of our
# remaining additions switched off, one at a time, on top of `preset=paper` (the kinematic robot,
# the paper's method alone), on the stand at the limit and the five walks at their own
# durations. An addition the walks do without is switched off in the preset; one they need is
# kept and listed as ours with what breaks without it.
name: paper_preset_audit
description: "the paper preset with each remaining addition of ours switched off, one at a time"
set:
- preset=paper
- stop_on_fall=true
axes:
  scenario: [stand_limit, walk_forward, walk_backward, walk_sideward, walk_turn, walk_crouched]
  variant:
    options:
      preset: []
      torso_task_off: [walking.ik.torso_weight=0]
      landing_lead_off: [walking.controller.sideward_landing_lead=false]
      stance_widening_off: [walking.controller.sideward_width_gain=0]
      yaw_aware_separation_off: [walking.controller.yaw_aware_separation=false]
      foot_separation_off: [walking.controller.min_foot_separation=0, walking.controller.yaw_aware_separation=false]
      landing_yaw_rate_off: [walking.controller.max_target_yaw_speed=1000]
      multipliers_reset: [walking.ik.warm_start_multipliers=false]
      multipliers_unclamped: [walking.ik.multiplier_limit=1000]
      iterations_converged: [walking.ik.max_iterations=200, walking.ik.predict_convergence=false]
      gravity_9_8: [walking.gravity=9.8]
timeout_s: 900
quick:
  set: [duration=1.0]
  axes:
    scenario: [walk_forward]
    variant: [preset, gravity_9_8]
