# What each technique buys (docs/ablation.md): every combination of the paper's three techniques
# and the feet task of its section 4 on six scenarios (the mitigation as eq. 12 "gap", with eq.
# 10's dp[k-1] the integrator's output, and the baseline "recompute"; our "lead" form is compared
# in the abrupt_* sweeps and docs/mitigation.md; technique 3 in both readings of the text), in the
# paper's kinematic setting and in physics. `drake-limit-walk ablate` runs it and
# writes the ablation table and picture; `drake-limit-walk sweep ablation` runs the bare sweep.
# The setting is applied first, then the four axes on top of it:
# - paper: the `paper` preset (kinematic robot, two-level IK, all corners high, no stabilizer).
# - physics: the physics robot with the package's defaults (ours: COM x-y multipliers, swing
#   foot weight 0.3 with ramps, torso stabilizer), i.e. the `proposed` preset before the axes.
name: ablation
description: "integrator x mitigation x feet x weight manipulation (2 readings), on 6 scenarios, paper setting and physics"
set:
- stop_on_fall=true
axes:
  scenario: [stand_limit, walk_forward, walk_crouched, walk_backward, walk_sideward, walk_turn]
  setting:
    options:
      paper: [preset=paper]
      physics: [preset=proposed]
  integrator:
    keys: [walking.integrator.mode]
    values: [naive, bounded]
  mitigation:
    keys: [walking.mitigation.mode]
    values: [none, gap, recompute]
  feet:
    keys: [walking.ik.foot_task]
    values: [attitude, corners]
  weights:  # technique 3: neither reading, the COM weight, the contact points' weights
    options:
      none: [preset=technique3_none]
      com_weight: [preset=technique3_com_weight]
      contact_weights: [preset=technique3_contact_weights]
timeout_s: 900
quick:
  set: [duration=1.5]
  axes:
    scenario: [stand_limit]
    mitigation: [gap]
    feet: [corners]
    weights: [com_weight]
